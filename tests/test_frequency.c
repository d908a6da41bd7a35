/* Period frequency against the baseline: medians, scatters, the change and its
 * significance, on hand-made passages with every value worked out by hand here. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_signal.h"

static sw_passage_features_t *mk(sw_ctx_t *ctx, double f1, double zeta, bool weak) {
  sw_passage_features_t *f = NULL;
  if (sw_features_create(ctx, 1, 1, &f) != SW_OK) return NULL;
  f->f1_hz = f1;
  f->damping_ratio = zeta;
  f->free_weak = weak;
  return f;
}

#define CP(a) ((const sw_passage_features_t *const *)(a))

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);

  /* robust statistics */
  double v[] = {5, 1, 4, 2, 3};
  CHECK_ABS(sw_median_sort(v, 5), 3, 0);
  CHECK(v[0] == 1 && v[4] == 5);
  double w[] = {4, 1, 3, 2};
  CHECK_ABS(sw_median_sort(w, 4), 2.5, 0);
  double u[] = {1, 2, 3, 4, 100}; /* |dev| from 3: 2 1 0 1 97 -> MAD 1 */
  CHECK_ABS(sw_mad_sigma(u, 5, 3), 1.482602218505602, 1e-15);
  double one[] = {7};
  CHECK_ABS(sw_mad_sigma(one, 1, 7), 0, 0);

  /* baseline 8.10 … 8.18 (median 8.14, |dev| 0.04 0.02 0 0.02 0.04 -> MAD 0.02) */
  enum { NB = 5, NC = 7 };
  sw_passage_features_t *b[NB], *c[NC];
  for (int i = 0; i < NB; i++)
    b[i] = mk(&ctx, 8.10 + 0.02 * i, 0.010 + 0.001 * i, false);
  /* current 8.00 … 8.08, damping 0.02 … 0.024, one weak passage, one without f1 */
  for (int i = 0; i < 5; i++)
    c[i] = mk(&ctx, 8.00 + 0.02 * i, 0.020 + 0.001 * i, false);
  c[5] = mk(&ctx, 9.0, 0.5, true);
  c[6] = mk(&ctx, NAN, NAN, false);
  for (int i = 0; i < NB; i++)
    CHECK(b[i] != NULL);
  for (int i = 0; i < NC; i++)
    CHECK(c[i] != NULL);

  sw_frequency_summary_t s;
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(c), NC, 3.0, &s) == SW_OK);
  double sigma = 1.482602218505602 * 0.02;
  CHECK(s.n_used == 5 && s.n_weak == 1 && s.base_n == 5 && !s.from_weak);
  CHECK_ABS(s.f1_hz, 8.04, 1e-12);
  CHECK_ABS(s.f1_spread_hz, sigma, 1e-12);
  CHECK_ABS(s.base_f1_hz, 8.14, 1e-12);
  CHECK_ABS(s.base_spread_hz, sigma, 1e-12);
  CHECK_ABS(s.damping, 0.022, 1e-15);
  CHECK_ABS(s.damping_spread, 1.482602218505602 * 0.001, 1e-15);
  CHECK_ABS(s.change, -0.1 / 8.14, 1e-12);
  /* se = √(π/2 · (σ²/5 + σ²/5)) = σ √(π/5) */
  double z = -0.1 / (sigma * sqrt(3.14159265358979323846 / 5));
  CHECK_ABS(s.z, z, 1e-9);
  CHECK(s.z < -4.2 && s.z > -4.3);
  CHECK(s.significant);
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(c), NC, 4.3, &s) == SW_OK && !s.significant);

  /* an outlier passage moves the median by one step at most */
  c[5]->free_weak = false; /* 9.0 Hz now counts: values 8.00 … 8.08, 9.0 -> median (8.04 + 8.06)/2 */
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(c), NC, 3.0, &s) == SW_OK);
  CHECK(s.n_used == 6);
  CHECK_ABS(s.f1_hz, 8.05, 1e-12);
  c[5]->free_weak = true;

  /* the same period against itself: no change, not significant */
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(b), NB, 3.0, &s) == SW_OK);
  CHECK_ABS(s.change, 0, 0);
  CHECK_ABS(s.z, 0, 0);
  CHECK(!s.significant);

  /* no baseline: the period's figures only */
  CHECK(sw_frequency_summary(&ctx, NULL, 0, CP(c), NC, 3.0, &s) == SW_OK);
  CHECK(s.base_n == 0 && isnan(s.change) && !s.significant);
  CHECK_ABS(s.f1_hz, 8.04, 1e-12);

  /* two baseline passages are too few to call a change significant (and to stand
   * alone: the weak 9.0 Hz passage counts, z ≈ −2.3) */
  CHECK(sw_frequency_summary(&ctx, CP(b), 2, CP(c), NC, 2.0, &s) == SW_OK);
  CHECK(s.base_n == 2 && s.from_weak && !s.significant && s.z < -2);

  /* too few trusted: the weak ones count too, in both periods */
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(c + 4), 3, 3.0, &s) == SW_OK);
  CHECK(s.from_weak && s.n_used == 2 && s.n_weak == 1);
  CHECK_ABS(s.f1_hz, 0.5 * (8.08 + 9.0), 1e-12);
  for (int i = 0; i < NB; i++)
    b[i]->free_weak = true;
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(c), NC, 3.0, &s) == SW_OK);
  CHECK(s.from_weak && s.n_used == 6 && s.base_n == 5);
  CHECK_ABS(s.base_f1_hz, 8.14, 1e-12);
  CHECK_ABS(s.f1_hz, 8.05, 1e-12);
  for (int i = 0; i < NB; i++)
    b[i]->free_weak = false;

  /* no frequency at all: a clear failure */
  CHECK(sw_frequency_summary(&ctx, CP(b), NB, CP(c + 6), 1, 3.0, &s) == SW_EDATA);
  CHECK(strstr(ctx.msg, "free vibration with a frequency") != NULL);

  for (int i = 0; i < NB; i++)
    sw_features_destroy(b[i]);
  for (int i = 0; i < NC; i++)
    sw_features_destroy(c[i]);
  return check_summary();
}
