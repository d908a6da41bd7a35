/* Matching passages by identified train, speed band and load band: every rule of
 * sw_match_passages checked on hand-made features, the edges of the bands included. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

#define NB 6

static sw_passage_features_t *mk(sw_ctx_t *ctx, const char *train, unsigned span, double v, double load) {
  sw_passage_features_t *f = NULL;
  if (sw_features_create(ctx, 2, 1, &f) != SW_OK) return NULL;
  snprintf(f->train, sizeof f->train, "%s", train);
  f->span = span;
  f->speed_mps = v;
  f->load_index = load;
  return f;
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_match_options_t o;
  sw_match_options_default(&o);
  CHECK_ABS(o.speed_band, 0.05, 0);
  CHECK_ABS(o.load_band, 0.10, 0);
  CHECK(o.min_base == 3);

  /* baseline: four CRH2 at 80 m/s, load 1.0 (one of them 1.2), one CRH380A, one
   * on another span */
  sw_passage_features_t *b[NB] = {mk(&ctx, "CRH2", 2, 80, 1.0),    mk(&ctx, "CRH2", 2, 78, 1.05),
                                  mk(&ctx, "CRH2", 2, 82, 0.95),   mk(&ctx, "CRH2", 2, 80, 1.2),
                                  mk(&ctx, "CRH380A", 2, 80, 1.0), mk(&ctx, "CRH2", 3, 80, 1.0)};
  enum { NC = 8 };
  sw_passage_features_t *c[NC] = {
      mk(&ctx, "CRH2", 2, 80, 1.0),    /* 0: matches b0 b1 b2 (b3's load is 20 % off) */
      mk(&ctx, "CRH2", 2, 80, 1.2),    /* 1: matches b3 only (b1 1.05: 14.3 % off) -> too few */
      mk(&ctx, "CRH380A", 2, 80, 1.0), /* 2: one baseline CRH380A -> too few */
      mk(&ctx, "", 2, 80, 1.0),        /* 3: not recognised -> nothing */
      mk(&ctx, "CRH2", 2, 86.2, 1.0),  /* 4: 86.2 is 7.75 % above 80, 5.1 % above 82 -> none */
      mk(&ctx, "CRH2", 2, NAN, 1.0),   /* 5: no speed -> nothing */
      mk(&ctx, "CRH2", 2, 81, 1.04),   /* 6: b0 (1.3 %, 4 %), b1 (3.8 %, 1 %), b2 (1.2 %, 9.5 %) in */
      mk(&ctx, "CRH2", 2, 80, 1.09)};  /* 7: loads: b0 9 %, b1 3.8 %, b3 9.2 % in, b2 14.7 % out */
  for (size_t i = 0; i < NB; i++)
    CHECK(b[i] != NULL);
  for (size_t i = 0; i < NC; i++)
    CHECK(c[i] != NULL);
  bool m[NC * NB];
  size_t n[NC];
  memset(m, 1, sizeof m);
  size_t got = sw_match_passages((const sw_passage_features_t *const *)b, NB,
                                 (const sw_passage_features_t *const *)c, NC, &o, m, n);
  static const bool want[NC][NB] = {{1, 1, 1, 0, 0, 0}, {0}, {0}, {0}, {0}, {0}, {1, 1, 1, 0, 0, 0},
                                    {1, 1, 0, 1, 0, 0}};
  static const size_t want_n[NC] = {3, 0, 0, 0, 0, 0, 3, 3};
  for (size_t i = 0; i < NC; i++) {
    CHECK(n[i] == want_n[i]);
    for (size_t j = 0; j < NB; j++)
      CHECK(m[i * NB + j] == want[i][j]);
  }
  CHECK(got == 3);

  /* with min_base 1 the lone matches count */
  o.min_base = 1;
  got = sw_match_passages((const sw_passage_features_t *const *)b, NB,
                          (const sw_passage_features_t *const *)c, NC, &o, m, n);
  CHECK(n[1] == 1 && m[1 * NB + 3]);
  CHECK(n[2] == 1 && m[2 * NB + 4]);
  CHECK(n[3] == 0 && n[4] == 0 && n[5] == 0);
  CHECK(got == 5);

  /* a wider speed band takes passage 4 in against b2 (5.1 %) only */
  o.speed_band = 0.06;
  sw_match_passages((const sw_passage_features_t *const *)b, NB, (const sw_passage_features_t *const *)c, NC,
                    &o, m, n);
  CHECK(n[4] == 1 && m[4 * NB + 2]);

  for (size_t i = 0; i < NB; i++)
    sw_features_destroy(b[i]);
  for (size_t i = 0; i < NC; i++)
    sw_features_destroy(c[i]);
  return check_summary();
}
