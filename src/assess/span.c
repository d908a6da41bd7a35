/* One span for one monitoring period against its healthy baseline: the pieces of
 * the assessment (matching, frequency, deflection from strain, code checks,
 * location, β, condition) put together. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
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

/* The median over passages p of their largest mid-span deflection (NAN: none), its
 * scatter (1.4826 MAD) into *spread and how many into *n. buf: 4 (n_sensors + 1),
 * work: n. */
static double median_dmax(const sw_span_model_t *sp, const sw_passage_features_t *const *p, size_t np,
                          double *buf, double *work, double *spread, size_t *n) {
  size_t ns = sp->n_sensors, nd = 0;
  double *x = buf, *z = buf + ns + 1, *g = buf + 2 * (ns + 1), *e = buf + 3 * (ns + 1);
  for (size_t i = 0; i < np; i++) {
    if (p[i]->n_sensors > ns) continue; /* more sensors than the span has: not this span's */
    /* from the strain history at ingest; archives before schema 2: at the reference positions */
    double d = isfinite(p[i]->d_max_m) ? p[i]->d_max_m : passage_dmax(sp, p[i], x, z, g, e);
    if (isfinite(d)) work[nd++] = d;
  }
  *n = nd;
  *spread = NAN;
  if (!nd) return NAN;
  double m = sw_median_sort(work, nd);
  for (size_t i = 0; i < nd; i++)
    work[i] = fabs(work[i] - m);
  *spread = 1.4826 * sw_median_sort(work, nd);
  return m;
}

/* The index of sensor id among passage p's sensors, or SIZE_MAX. */
static size_t passage_sensor(const sw_passage_features_t *p, const char *id) {
  for (size_t c = 0; c < p->n_sensors; c++)
    if (strcmp(p->sensor[c].id, id) == 0) return c;
  return SIZE_MAX;
}

/* The first strain mode of the baseline and of the period, each fitted jointly to
 * all its passages (sw_modeshape_fit), into mh and md; β of every sensor against the
 * sensor of largest healthy |φ| into m, with the healthy band. m->fitted false and
 * m->why set when either fit fails (mh and md then empty). */
static void strain_modes(const sw_span_model_t *sp, const sw_passage_features_t *const *base, size_t nb,
                         const sw_passage_features_t *const *cur, size_t nc, sw_modeshape_t *mh,
                         sw_modeshape_t *md, sw_strain_mode_t *m) {
  memset(mh, 0, sizeof *mh);
  memset(md, 0, sizeof *md);
  sw_modeshape_options_t o;
  sw_modeshape_options_default(&o);
  sw_ctx_t c;
  sw_ctx_init(&c);
  const char *what = "baseline";
  bool ok = nb && nc && sw_modeshape_fit(&c, base, nb, &o, mh) == SW_OK;
  if (ok) {
    what = "period";
    ok = sw_modeshape_fit(&c, cur, nc, &o, md) == SW_OK;
  }
  size_t ns = ok ? base[0]->n_sensors : 0;
  for (size_t j = 0; ok && j < ns; j++)
    ok = cur[0]->n_sensors == ns && strcmp(cur[0]->sensor[j].id, base[0]->sensor[j].id) == 0;
  if (!ok) {
    if (!nb || !nc)
      snprintf(m->why, sizeof m->why, "no %s passages", nb ? "period" : "baseline");
    else if (c.status)
      snprintf(m->why, sizeof m->why, "%s: %.180s", what, c.msg);
    else
      snprintf(m->why, sizeof m->why, "the period's sensors differ from the baseline's");
    sw_modeshape_free(mh);
    sw_modeshape_free(md);
    return;
  }
  m->fitted = true;
  size_t b = mh->ref;
  snprintf(m->reference, sizeof m->reference, "%s", base[0]->sensor[b].id);
  m->n_base = mh->n_passages, m->n_period = md->n_passages;
  m->n_base_left_out = mh->n_left_out, m->n_period_left_out = md->n_left_out;
  m->mac = sw_mac(mh->phi, md->phi, ns);
  m->n_sensors = ns < SW_LOCATE_MAX_SENSORS ? ns : SW_LOCATE_MAX_SENSORS;
  size_t n_beta = 0;
  for (size_t j = 0; j < m->n_sensors; j++) {
    sw_strain_mode_sensor_t *e = &m->sensor[j];
    snprintf(e->id, sizeof e->id, "%s", base[0]->sensor[j].id);
    int k = sw_span_sensor_index(sp, e->id);
    e->x_m = k >= 0 ? sp->sensors[k]->x_m : NAN;
    double v;
    sw_modeshape_ratio(mh, j, b, &e->phi_base, &v);
    e->phi_base_sigma = sqrt(v);
    sw_modeshape_ratio(md, j, b, &e->phi_period, &v);
    e->phi_period_sigma = sqrt(v);
    e->beta_pct = e->beta_sigma_pct = e->z = NAN;
    if (j != b && sw_modeshape_beta(mh, md, j, b, &e->beta_pct, &e->beta_sigma_pct, NULL) &&
        e->beta_sigma_pct > 0) {
      e->z = e->beta_pct / e->beta_sigma_pct;
      n_beta++;
    }
  }
  /* every sensor within the band 95 % of the time on a healthy span */
  m->z_family = n_beta ? sw_normal_quantile(1 - 0.025 / (double)n_beta) : NAN;
  for (size_t j = 0; j < m->n_sensors; j++)
    if (fabs(m->sensor[j].z) > m->z_family) m->n_beyond++;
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
static void estimate_degree(const sw_span_calibration_t *cal, double max_halfwidth_pct,
                            const sw_location_sensor_t *ls, sw_damage_finding_t *d) {
  const sw_degree_estimate_t none = {NAN, NAN, NAN, false};
  d->alpha_beta = d->alpha_strain = none;
  d->beta_reported = false;
  d->beta_alpha_halfwidth_pct = NAN;
  d->alpha_pct = d->alpha_lo_pct = d->alpha_hi_pct = NAN;
  d->alpha_basis = "not calibrated";
  const sw_degree_curve_t *c = cal ? sw_span_calibration_curve(cal, ls->id) : NULL;
  if (!c || c->n == 0) return;
  double hi = c->alpha_pct[c->n - 1];
  /* the change's standard error is the change over its z-score */
  double sig = isfinite(ls->z) && ls->z > 0 ? 100 * ls->change / ls->z : 0, sm = cal->model_sigma_pct;
  d->alpha_strain = sw_degree_estimate(&c->change_fit, 100 * ls->change, sqrt(sig * sig + sm * sm), hi);
  if (isfinite(d->beta_pct) && strcmp(d->beta_reference, c->reference) == 0) {
    double sb = isfinite(d->beta_sigma_pct) ? d->beta_sigma_pct : 0, rms = c->beta_fit.rms;
    /* the interval t_ν √(σβ² + model² + fit²): σβ's variance rests on ν degrees of
     * freedom (the passages' jackknife), the rest on many; sw_degree_estimate takes
     * 1.96 √(σ² + fit²), so σ carries the factor t/1.96 */
    double tot = sb * sb + sm * sm + rms * rms;
    double nu = isfinite(d->beta_dof) && sb > 0 ? tot * tot / (pow(sb, 4) / d->beta_dof) : INFINITY;
    double k = sw_student_quantile(0.975, nu) / sw_normal_quantile(0.975);
    double s_eff = sqrt(fmax(k * k * tot - rms * rms, 0.0));
    sw_degree_estimate_t eb = sw_degree_estimate(&c->beta_fit, d->beta_pct, s_eff, hi);
    /* the rule: α from β only when its interval is narrow enough to tell watch from alert */
    d->beta_alpha_halfwidth_pct = 0.5 * (eb.hi_pct - eb.lo_pct);
    d->beta_reported = isfinite(eb.alpha_pct) && d->beta_alpha_halfwidth_pct <= max_halfwidth_pct;
    if (d->beta_reported) d->alpha_beta = eb;
  }
  /* the reported α: the narrower interval of the two */
  const sw_degree_estimate_t *e = NULL;
  double wb = d->alpha_beta.hi_pct - d->alpha_beta.lo_pct,
         ws = d->alpha_strain.hi_pct - d->alpha_strain.lo_pct;
  if (isfinite(d->alpha_beta.alpha_pct) && !(ws < wb)) {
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

/* β at every flagged sensor from the joint shapes — against the calibration's
 * reference for that sensor when it is usable (so β(α) applies), else the one of
 * largest healthy mode amplitude away from the flagged ones — and α from the
 * calibration. */
static sw_status_t index_findings(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_span_calibration_t *cal,
                                  double max_halfwidth_pct, const sw_passage_features_t *p0,
                                  const sw_modeshape_t *mh, const sw_modeshape_t *md,
                                  sw_span_assessment_t *a) {
  const sw_location_t *loc = &a->location;
  size_t n = loc->n_sensors;
  bool *flag = sw_calloc(ctx, n, sizeof *flag), *faulty = sw_calloc(ctx, n, sizeof *faulty);
  double *amp = sw_calloc(ctx, n, sizeof *amp), *xs = sw_calloc(ctx, n, sizeof *xs);
  size_t *col = sw_calloc(ctx, n, sizeof *col);
  sw_status_t st = flag && faulty && amp && xs && col ? SW_OK : SW_ENOMEM;
  for (size_t j = 0; st == SW_OK && j < n; j++) {
    int m = sw_span_sensor_index(sp, loc->sensor[j].id);
    flag[j] = loc->sensor[j].flagged;
    faulty[j] = loc->sensor[j].faulty;
    xs[j] = m >= 0 ? sp->sensors[m]->x_m : NAN;
    /* the healthy mode's size at j: the baseline's joint shape */
    col[j] = p0 ? passage_sensor(p0, loc->sensor[j].id) : SIZE_MAX;
    amp[j] = mh->phi && col[j] != SIZE_MAX ? fabs(mh->phi[col[j]]) : NAN;
  }
  size_t b0 = st == SW_OK ? sw_beta_reference(amp, xs, flag, faulty, n, REF_GAP_M) : SIZE_MAX;
  a->beta_ref = b0;
  for (size_t j = 0; st == SW_OK && j < n; j++) {
    if (!flag[j]) continue;
    sw_damage_finding_t *d = &a->finding[a->n_findings++];
    memset(d, 0, sizeof *d);
    d->sensor = j;
    d->x_m = xs[j];
    d->beta_pct = d->beta_sigma_pct = d->beta_dof = NAN;
    const sw_degree_curve_t *c = cal ? sw_span_calibration_curve(cal, loc->sensor[j].id) : NULL;
    size_t b = c ? location_index(loc, c->reference) : SIZE_MAX;
    if (b == SIZE_MAX || flag[b] || faulty[b]) b = b0;
    if (b != SIZE_MAX) snprintf(d->beta_reference, sizeof d->beta_reference, "%s", loc->sensor[b].id);
    if (b != SIZE_MAX && a->mode.fitted && col[j] != SIZE_MAX && col[b] != SIZE_MAX)
      sw_modeshape_beta(mh, md, col[j], col[b], &d->beta_pct, &d->beta_sigma_pct, &d->beta_dof);
    estimate_degree(cal, max_halfwidth_pct, &loc->sensor[j], d);
  }
  free(flag);
  free(faulty);
  free(amp);
  free(xs);
  free(col);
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
  sw_condition_rules_t def;
  sw_condition_rules_default(&def);
  if (!rules) rules = &def;
  sw_match_options_t mo;
  sw_match_options_default(&mo);
  mo.load_norm = rules->load_norm;
  mo.trusted_u = rules->trusted_u;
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
  double sd_c, sd_b;
  size_t nd_c, nd_b;
  a->d_max_m = median_dmax(sp, cu, ncu, buf, work, &sd_c, &nd_c);
  /* and the baseline's, for the evidence of a finding (issue 24): the standard error
   * of the difference of the two medians, √(π/2) σ/√n each */
  a->d_max_base_m = median_dmax(sp, base, nb, buf, work, &sd_b, &nd_b);
  a->d_max_se = nd_c > 1 && nd_b > 1
                    ? sqrt(SW_PI / 2 * (sd_c * sd_c / (double)nd_c + sd_b * sd_b / (double)nd_b))
                    : NAN;

  a->n_checks = sw_code_checks(codes, sp->span_m, f1, a->d_max_m, a->checks, SW_MAX_CODE_CHECKS);

  /* degradation: located against the matched baseline, indexed by the strain mode */
  if (nmb >= 3 && a->n_used >= 1) {
    sw_locate_options_t lo;
    sw_locate_options_default(&lo);
    lo.temperature = tm;
    lo.load_norm = rules->load_norm;
    lo.trusted_u = rules->trusted_u;
    lo.E_per_c = rules->E_per_c;
    lo.reference_c = rules->reference_c;
    sw_ctx_t lctx;
    sw_ctx_init(&lctx);
    a->located = sw_locate_damage(&lctx, mb, nmb, mc, a->n_used, &lo, &a->location) == SW_OK;
    if (!a->located) sw_log(ctx, SW_LOG_WARN, "span %u: degradation not located: %s", sp->number, lctx.msg);
  }
  /* the first strain modes of the baseline (all its passages) and of the period */
  sw_modeshape_t mh, md;
  strain_modes(sp, base, nb, cu, ncu, &mh, &md, &a->mode);
  a->mode.max_halfwidth_pct = rules->beta_max_halfwidth_pct;
  a->fault_separation_z = rules->fault_separation_z;
  if (a->located && a->location.n_flagged)
    st = index_findings(ctx, sp, cal, rules->beta_max_halfwidth_pct, nb ? base[0] : NULL, &mh, &md, a);
  sw_modeshape_free(&mh);
  sw_modeshape_free(&md);
  /* gauge fault or degradation: what each finding's α and zone must also do */
  for (size_t i = 0; st == SW_OK && i < a->n_findings; i++)
    assess_fault_evidence(sp, cal, rules, a, &a->finding[i]);

  /* condition: from the degrees where the calibration gave them and the findings' classes */
  a->condition = sw_condition_of_span(rules, a, NULL, a->why, sizeof a->why);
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

void sw_span_condition_reasons(const sw_condition_rules_t *rules, const sw_span_assessment_t *a,
                               const sw_tr_t *tr, char *why, size_t n) {
  sw_condition_of_span(rules, a, tr, why, n);
  if (a->fatigue.n && a->fatigue.watch) {
    size_t len = strlen(why);
    if (len + 3 < n) {
      if (len) len += (size_t)snprintf(why + len, n - len, "; ");
      sw_fatigue_reasons(&a->fatigue, tr, why + len, n - len);
    }
  }
}
