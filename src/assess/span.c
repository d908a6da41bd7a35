/* One span for one monitoring period against its healthy baseline: the pieces of
 * the assessment (matching, frequency, deflection from strain, code checks,
 * location, β, condition) put together. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"
#include "sw_signal.h"

/* sensors nearer than this to a flagged one do not serve as the β reference */
#define REF_GAP_M 3.0
#define DEFLECTION_TERMS 8
/* z-score from which a change of f1 is significant */
#define F1_Z 3.0

size_t sw_profile_gauges(const sw_span_model_t *sp, const sw_passage_features_t *p, size_t k, double *x,
                         double *z, double *g, double *e) {
  size_t n = 0;
  for (size_t j = 0; j < p->n_sensors; j++) {
    double v = p->profile_ue[k * p->n_sensors + j];
    int m = sw_span_sensor_index(sp, p->sensor[j].id);
    if (m < 0 || p->sensor[j].faulty || !isfinite(v)) continue;
    const sw_sensor_model_t *s = sp->sensors[m];
    x[n] = s->x_m;
    z[n] = sp->healthy.z_na_m - s->fibre_z_m;
    g[n] = s->gauge_m;
    e[n] = v * 1e-6;
    n++;
  }
  return n;
}

/* The largest mid-span deflection (m) over the reference positions of a passage,
 * from the strain there (paper Eqs. 8-9), for archives without the passage's own
 * d_max; NAN when too few sensors carry strain. Workspaces of n_sensors + 1: x, z,
 * gauge, strain. */
static double passage_dmax(const sw_span_model_t *sp, const sw_passage_features_t *p, double *x, double *z,
                           double *g, double *e) {
  double best = NAN;
  for (size_t k = 0; k < p->n_ref; k++) {
    size_t n = sw_profile_gauges(sp, p, k, x, z, g, e);
    unsigned terms = n / 2 < DEFLECTION_TERMS ? (unsigned)(n / 2) : DEFLECTION_TERMS;
    if (terms < 1) continue;
    sw_deflection_t d;
    if (sw_deflection_fit(NULL, x, z, g, e, n, sp->span_m, terms, false, &d) != SW_OK) continue;
    double w = sw_deflection_eval(&d, 0.5 * sp->span_m);
    if (isfinite(w) && !(w <= best)) best = w;
  }
  return best;
}

/* Median over passages of the strain-mode ratio amp_j / amp_b (of the trusted free
 * vibrations, or of all when weak_too) and its standard error (1.2533 σ/√n, the
 * median's efficiency under normal scatter). */
static double mode_ratio(const sw_passage_features_t *const *p, size_t n, size_t j, size_t b, bool weak_too,
                         double *work, double *se) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if ((!weak_too && p[i]->free_weak) || j >= p[i]->n_sensors || b >= p[i]->n_sensors) continue;
    double a = p[i]->sensor[j].mode_amp, r = p[i]->sensor[b].mode_amp;
    if (isfinite(a) && isfinite(r) && r != 0) work[k++] = a / r;
  }
  *se = NAN;
  if (!k) return NAN;
  double m = sw_median_sort(work, k);
  *se = k > 1 ? 1.2533 * sw_mad_sigma(work, k, m) / sqrt((double)k) : NAN;
  return m;
}

/* The location index of the sensor named id, or SIZE_MAX. */
static size_t location_index(const sw_location_t *loc, const char *id) {
  for (size_t i = 0; i < loc->n_sensors; i++)
    if (strcmp(loc->sensor[i].id, id) == 0) return i;
  return SIZE_MAX;
}

/* α at finding d from the calibration: through β(α) when β was computed, and
 * through the strain change in every case; the reported one and whether they
 * disagree. */
static void estimate_degree(const sw_span_calibration_t *cal, const sw_location_sensor_t *ls,
                            sw_damage_finding_t *d) {
  const sw_degree_estimate_t none = {NAN, NAN, NAN, false};
  d->alpha_beta = d->alpha_strain = none;
  d->alpha_pct = d->alpha_lo_pct = d->alpha_hi_pct = NAN;
  d->alpha_basis = "not calibrated";
  const sw_degree_curve_t *c = cal ? sw_span_calibration_curve(cal, ls->id) : NULL;
  if (!c || c->n == 0) return;
  double hi = c->alpha_pct[c->n - 1];
  /* the change's standard error is the change over its z-score */
  double sig = isfinite(ls->z) && ls->z > 0 ? 100 * ls->change / ls->z : 0, sm = cal->model_sigma_pct;
  d->alpha_strain = sw_degree_estimate(&c->change_fit, 100 * ls->change, sqrt(sig * sig + sm * sm), hi);
  if (isfinite(d->beta_pct) && strcmp(d->beta_reference, c->reference) == 0) {
    double sb = isfinite(d->beta_sigma_pct) ? d->beta_sigma_pct : 0;
    d->alpha_beta = sw_degree_estimate(&c->beta_fit, d->beta_pct, sqrt(sb * sb + sm * sm), hi);
  }
  const sw_degree_estimate_t *e = NULL;
  if (isfinite(d->alpha_beta.alpha_pct)) {
    e = &d->alpha_beta;
    d->alpha_basis = "strain mode";
  } else if (isfinite(d->alpha_strain.alpha_pct)) {
    e = &d->alpha_strain;
    d->alpha_basis = "quasi-static strain";
  }
  if (!e) return;
  d->alpha_pct = e->alpha_pct;
  d->alpha_lo_pct = e->lo_pct;
  d->alpha_hi_pct = e->hi_pct;
  d->disagree =
      isfinite(d->alpha_beta.alpha_pct) && isfinite(d->alpha_strain.alpha_pct) &&
      (d->alpha_beta.lo_pct > d->alpha_strain.hi_pct || d->alpha_strain.lo_pct > d->alpha_beta.hi_pct);
}

/* β at every flagged sensor — against the calibration's reference for that sensor
 * when it is usable (so β(α) applies), else the one of largest healthy mode
 * amplitude away from the flagged ones — and α from the calibration. */
static sw_status_t index_findings(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_span_calibration_t *cal,
                                  const sw_passage_features_t *const *base, size_t nb,
                                  const sw_passage_features_t *const *cur, size_t nc, double *work,
                                  sw_span_assessment_t *a) {
  const sw_location_t *loc = &a->location;
  size_t n = loc->n_sensors;
  bool weak_too = a->beta_from_weak;
  bool *flag = sw_calloc(ctx, n, sizeof *flag), *faulty = sw_calloc(ctx, n, sizeof *faulty);
  double *amp = sw_calloc(ctx, n, sizeof *amp), *xs = sw_calloc(ctx, n, sizeof *xs);
  sw_status_t st = flag && faulty && amp && xs ? SW_OK : SW_ENOMEM;
  for (size_t j = 0; st == SW_OK && j < n; j++) {
    int m = sw_span_sensor_index(sp, loc->sensor[j].id);
    flag[j] = loc->sensor[j].flagged;
    faulty[j] = loc->sensor[j].faulty;
    xs[j] = m >= 0 ? sp->sensors[m]->x_m : NAN;
    /* the healthy mode's size at j: the median |amp| of the baseline */
    size_t k = 0;
    for (size_t i = 0; i < nb; i++)
      if ((weak_too || !base[i]->free_weak) && j < base[i]->n_sensors &&
          isfinite(base[i]->sensor[j].mode_amp))
        work[k++] = fabs(base[i]->sensor[j].mode_amp);
    amp[j] = k ? sw_median_sort(work, k) : NAN;
  }
  size_t b0 = st == SW_OK ? sw_beta_reference(amp, xs, flag, faulty, n, REF_GAP_M) : SIZE_MAX;
  a->beta_ref = b0;
  for (size_t j = 0; st == SW_OK && j < n; j++) {
    if (!flag[j]) continue;
    sw_damage_finding_t *d = &a->finding[a->n_findings++];
    memset(d, 0, sizeof *d);
    d->sensor = j;
    d->x_m = xs[j];
    d->beta_pct = d->beta_sigma_pct = NAN;
    const sw_degree_curve_t *c = cal ? sw_span_calibration_curve(cal, loc->sensor[j].id) : NULL;
    size_t b = c ? location_index(loc, c->reference) : SIZE_MAX;
    if (b == SIZE_MAX || flag[b] || faulty[b]) b = b0;
    if (b != SIZE_MAX) snprintf(d->beta_reference, sizeof d->beta_reference, "%s", loc->sensor[b].id);
    /* β from weak free vibrations is noise (a sign flip is common): not given */
    if (b != SIZE_MAX && !weak_too) {
      double seh, sed;
      double ph[2] = {1, mode_ratio(base, nb, j, b, weak_too, work, &seh)},
             pd[2] = {1, mode_ratio(cur, nc, j, b, weak_too, work, &sed)};
      d->beta_pct = sw_beta_index(ph, pd, 0, 1);
      /* β = (pd/ph − 1)·100: the relative errors of the two medians add */
      double r = pd[1] / ph[1];
      d->beta_sigma_pct = 100 * fabs(r) * sqrt(pow(sed / pd[1], 2) + pow(seh / ph[1], 2));
    }
    estimate_degree(cal, &loc->sensor[j], d);
  }
  free(flag);
  free(faulty);
  free(amp);
  free(xs);
  return st;
}

sw_status_t sw_assess_span(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_code_table_t *codes,
                           const sw_span_calibration_t *cal, const sw_condition_rules_t *rules,
                           const sw_passage_features_t *const *base, size_t nb,
                           const sw_passage_features_t *const *cur, size_t nc, sw_span_assessment_t **out) {
  *out = NULL;
  size_t ns = sp->n_sensors, nmax = (nc > nb ? nc : nb) + ns + 1;
  sw_span_assessment_t *a = sw_calloc(ctx, 1, sizeof *a);
  bool *match = sw_calloc(ctx, nc * (nb ? nb : 1), sizeof *match);
  size_t *n_match = sw_calloc(ctx, nc ? nc : 1, sizeof *n_match);
  double *work = sw_calloc(ctx, nmax, sizeof *work);
  double *buf = sw_calloc(ctx, 4 * (ns + 1), sizeof *buf);
  const sw_passage_features_t **mc = sw_calloc(ctx, nc ? nc : 1, sizeof *mc);
  const sw_passage_features_t **mb = sw_calloc(ctx, nb ? nb : 1, sizeof *mb);
  const sw_passage_features_t **cu = sw_calloc(ctx, nc ? nc : 1, sizeof *cu);
  sw_status_t st = a && match && n_match && work && buf && mc && mb && cu ? SW_OK : SW_ENOMEM;
  if (st != SW_OK) goto done;
  a->span = sp->number;
  a->n_passages = nc;
  a->n_base = nb;
  a->beta_ref = SIZE_MAX;

  /* matching: the current passages with similar baseline excitations, and the
   * baseline passages some current passage matched */
  sw_match_options_t mo;
  sw_match_options_default(&mo);
  size_t nmb = 0;
  a->n_used = sw_match_passages(base, nb, cur, nc, &mo, match, n_match);
  /* the current passages used: every one of a library train; one of a measured
   * train only with baseline passages of its layout (the rest is left out) */
  size_t ncu = 0;
  for (size_t i = 0, k = 0; i < nc; i++) {
    if (n_match[i]) mc[k++] = cur[i];
    if (n_match[i] || !sw_match_is_unknown(cur[i]))
      cu[ncu++] = cur[i];
    else
      a->n_left_out++;
  }
  for (size_t j = 0; j < nb; j++) {
    bool any = false;
    for (size_t i = 0; i < nc && !any; i++)
      any = match[i * nb + j];
    if (any) mb[nmb++] = base[j];
  }

  /* frequency */
  sw_ctx_t fctx;
  sw_ctx_init(&fctx);
  a->have_frequency = sw_frequency_summary(&fctx, base, nb, cu, ncu, F1_Z, &a->freq) == SW_OK;
  const sw_temperature_model_t *tm = cal && cal->temperature.n ? &cal->temperature : NULL;
  if (a->have_frequency) sw_frequency_normalise(tm, base, nb, cu, ncu, F1_Z, work, &a->freq);
  double f1 = a->have_frequency ? a->freq.f1_hz : NAN;

  /* deflection from strain: the median over the period's passages of their largest */
  double *x = buf, *z = buf + ns + 1, *g = buf + 2 * (ns + 1), *e = buf + 3 * (ns + 1);
  size_t nd = 0;
  for (size_t i = 0; i < ncu; i++) {
    if (cu[i]->n_sensors > ns) continue; /* more sensors than the span has: not this span's */
    /* from the strain history at ingest; archives before schema 2: at the reference positions */
    double d = isfinite(cu[i]->d_max_m) ? cu[i]->d_max_m : passage_dmax(sp, cu[i], x, z, g, e);
    if (isfinite(d)) work[nd++] = d;
  }
  a->d_max_m = nd ? sw_median_sort(work, nd) : NAN;

  a->n_checks = sw_code_checks(codes, sp->span_m, f1, a->d_max_m, a->checks, SW_MAX_CODE_CHECKS);

  /* degradation: located against the matched baseline, indexed by the strain mode */
  if (nmb >= 3 && a->n_used >= 1) {
    sw_locate_options_t lo;
    sw_locate_options_default(&lo);
    lo.temperature = tm;
    sw_ctx_t lctx;
    sw_ctx_init(&lctx);
    a->located = sw_locate_damage(&lctx, mb, nmb, mc, a->n_used, &lo, &a->location) == SW_OK;
    if (!a->located) sw_log(ctx, SW_LOG_WARN, "span %u: degradation not located: %s", sp->number, lctx.msg);
  }
  a->beta_from_weak = !a->have_frequency || a->freq.from_weak;
  if (a->located && a->location.n_flagged) st = index_findings(ctx, sp, cal, base, nb, cu, ncu, work, a);

  /* condition: from the degrees where the calibration gave them */
  sw_condition_rules_t def;
  sw_condition_rules_default(&def);
  double alpha[SW_LOCATE_MAX_SENSORS];
  size_t n_alpha = 0;
  for (size_t i = 0; i < a->n_findings; i++)
    if (isfinite(a->finding[i].alpha_pct)) alpha[n_alpha++] = a->finding[i].alpha_pct;
  a->condition = sw_condition_decide(rules ? rules : &def, a->checks, a->n_checks, alpha, n_alpha,
                                     a->n_findings - n_alpha, a->have_frequency ? &a->freq : NULL, a->why,
                                     sizeof a->why);
done:
  free(match);
  free(n_match);
  free(work);
  free(buf);
  free(mc);
  free(mb);
  free(cu);
  if (st == SW_OK)
    *out = a;
  else
    free(a);
  return st;
}
