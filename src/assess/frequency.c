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
  out->reference_c = out->f1_normalised_hz = out->base_f1_normalised_hz = NAN;
  out->t_min_c = out->t_median_c = out->t_max_c = out->base_t_min_c = out->base_t_max_c = NAN;
  out->raw_change = out->raw_z = out->extrapolation_u_hz = out->change_se = NAN;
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
    out->change_se = se / out->base_f1_hz;
    out->significant = out->base_n >= 3 && fabs(out->z) >= z_threshold;
  }
  return SW_OK;
}

/* The median f1 at the reference temperature of the passages that count (weak_too
 * as in the summary) with a temperature, line l of model tm; their number into *n.
 * The temperatures' range and median into t (min, median, max) when t is given; the
 * median of the correction beyond the baseline's range into *beyond. */
static double normalised_median(const sw_temperature_model_t *tm, const sw_temp_line_t *l,
                                const sw_passage_features_t *const *p, size_t np, bool weak_too, double *work,
                                size_t *n, size_t *n_without, double t[3], double *beyond) {
  size_t k = 0, m = 0;
  *n_without = 0;
  for (size_t i = 0; i < np; i++) {
    if (!has_f1(p[i], weak_too)) continue;
    double T = p[i]->temperature_c;
    if (!isfinite(T)) {
      (*n_without)++;
      continue;
    }
    work[k++] = p[i]->f1_hz - sw_temp_correction(tm, l, T);
  }
  *n = k;
  double med = k ? sw_median_sort(work, k) : NAN;
  if (!t) return med;
  t[0] = t[1] = t[2] = NAN;
  for (size_t i = 0; i < np; i++) {
    double T = p[i]->temperature_c;
    if (!has_f1(p[i], weak_too) || !isfinite(T)) continue;
    t[0] = m ? fmin(t[0], T) : T;
    t[2] = m ? fmax(t[2], T) : T;
    double Tc = fmin(fmax(T, tm->t_min_c), tm->t_max_c);
    work[m++] = sw_temp_correction(tm, l, T) - sw_temp_correction(tm, l, Tc);
  }
  *beyond = m ? sw_median_sort(work, m) : 0;
  m = 0;
  for (size_t i = 0; i < np; i++)
    if (has_f1(p[i], weak_too) && isfinite(p[i]->temperature_c)) work[m++] = p[i]->temperature_c;
  t[1] = m ? sw_median_sort(work, m) : NAN;
  return med;
}

void sw_frequency_normalise(const sw_temperature_model_t *tm, const sw_passage_features_t *const *base,
                            size_t nb, const sw_passage_features_t *const *cur, size_t nc, double z_threshold,
                            double *work, sw_frequency_summary_t *s) {
  if (!tm || !tm->n || !s->base_n || !s->n_used) return;
  const sw_temp_line_t *l = s->from_weak ? &tm->f1_weak : &tm->f1;
  if (!l->n || !isfinite(l->sigma)) return;
  size_t n_c, n_b, without, without_b;
  double t[3], beyond = 0, unused;
  double fc = normalised_median(tm, l, cur, nc, s->from_weak, work, &n_c, &without, t, &beyond);
  double fb = normalised_median(tm, l, base, nb, s->from_weak, work, &n_b, &without_b, NULL, &unused);
  if (!n_c || !n_b) return;
  s->normalised = true;
  s->reference_c = tm->reference_c;
  s->f1_normalised_hz = fc;
  s->base_f1_normalised_hz = fb;
  s->t_min_c = t[0], s->t_median_c = t[1], s->t_max_c = t[2];
  s->base_t_min_c = tm->t_min_c, s->base_t_max_c = tm->t_max_c;
  s->n_no_temperature = without;
  s->extrapolated = t[0] < tm->t_min_c - tm->margin_c || t[2] > tm->t_max_c + tm->margin_c;
  s->raw_change = s->change;
  s->raw_z = s->z;
  /* the correction beyond the baseline rests on coefficients it could not check:
   * half of it is taken as their uncertainty (an assumption, README) */
  s->extrapolation_u_hz = 0.5 * fabs(beyond);
  /* the medians' scatter, what the baseline leaves unknown of the correction at the
   * period's temperature, and the extrapolation */
  double se2 = SW_PI / 2 * l->sigma * l->sigma * (1.0 / (double)l->n + 1.0 / (double)n_c) +
               sw_temp_correction_var(tm, l, t[1]) + s->extrapolation_u_hz * s->extrapolation_u_hz;
  double d = fc - fb, se = sqrt(se2);
  s->change = d / fb;
  s->change_se = se / fb;
  s->z = se > 0 ? d / se : (d == 0 ? 0 : copysign(INFINITY, d));
  s->significant = s->base_n >= 3 && fabs(s->z) >= z_threshold;
}
