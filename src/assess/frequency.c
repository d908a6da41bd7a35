/* The first frequency of a monitoring period: a stiffness loss lowers it, but so
 * little (a percent for a local degradation) that it counts only against the
 * passage-to-passage scatter of the healthy baseline. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"
#include "sw_signal.h"

/* The passage has a free-vibration frequency that counts: a trusted one, or any
 * when weak_too. */
static bool has_f1(const sw_passage_features_t *p, bool weak_too) {
  return (weak_too || !p->free_weak) && isfinite(p->f1_hz) && p->f1_hz > 0;
}

static size_t count_f1(const sw_passage_features_t *const *p, size_t n, bool weak_too) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    k += has_f1(p[i], weak_too);
  return k;
}

/* Values of f1 (what = 0) or damping (what = 1) into v of the passages that count;
 * their number. */
static size_t values(const sw_passage_features_t *const *p, size_t n, int what, bool weak_too, double *v) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    double x = what ? p[i]->damping_ratio : p[i]->f1_hz;
    if (has_f1(p[i], weak_too) && isfinite(x)) v[k++] = x;
  }
  return k;
}

/* The weak free vibrations are used when fewer than this many are trusted. */
#define MIN_TRUSTED 3

/* median and scatter of the values */
static size_t summarise(const sw_passage_features_t *const *p, size_t n, int what, bool weak_too, double *v,
                        double *med, double *sigma) {
  size_t k = values(p, n, what, weak_too, v);
  *med = k ? sw_median_sort(v, k) : NAN;
  *sigma = k ? sw_mad_sigma(v, k, *med) : NAN;
  return k;
}

sw_status_t sw_frequency_summary(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                                 const sw_passage_features_t *const *cur, size_t nc, double z_threshold,
                                 sw_frequency_summary_t *out) {
  memset(out, 0, sizeof *out);
  out->base_f1_hz = out->base_spread_hz = out->change = out->z = NAN;
  size_t nmax = nb > nc ? nb : nc;
  double *v = sw_calloc(ctx, nmax ? nmax : 1, sizeof *v);
  if (!v) return SW_ENOMEM;
  /* weak free vibrations are used when too few are trusted, in both periods alike:
   * their median is still sound, the scatter says how much */
  size_t trusted = count_f1(cur, nc, false);
  out->from_weak = trusted < MIN_TRUSTED || (nb && count_f1(base, nb, false) < MIN_TRUSTED);
  out->n_weak = count_f1(cur, nc, true) - trusted;
  out->n_used = summarise(cur, nc, 0, out->from_weak, v, &out->f1_hz, &out->f1_spread_hz);
  summarise(cur, nc, 1, out->from_weak, v, &out->damping, &out->damping_spread);
  if (nb) out->base_n = summarise(base, nb, 0, out->from_weak, v, &out->base_f1_hz, &out->base_spread_hz);
  free(v);
  if (!out->n_used)
    return sw_fail(ctx, SW_EDATA, "frequency: none of the %zu passages has a free vibration with a frequency",
                   nc);
  if (out->base_n) {
    out->change = (out->f1_hz - out->base_f1_hz) / out->base_f1_hz;
    /* standard error of a median: √(π/2) σ/√n; the baseline's scatter also stands
     * for the current period's when that has a single passage */
    double sb = out->base_spread_hz, sc = out->n_used > 1 ? out->f1_spread_hz : sb;
    double se = sqrt(SW_PI / 2 * (sb * sb / (double)out->base_n + sc * sc / (double)out->n_used));
    double d = out->f1_hz - out->base_f1_hz;
    out->z = se > 0 ? d / se : (d == 0 ? 0 : copysign(INFINITY, d));
    out->significant = out->base_n >= 3 && fabs(out->z) >= z_threshold;
  }
  return SW_OK;
}
