/* The degradation calibration of a span (strainwatch calibrate, after the model
 * updating of update.c): the paper's Eq. (10) computed on the updated model —
 * degradation of each degree at each sensor, the strain-mode index β and the
 * quasi-static strain change there, fitted against the degree — and its JSON. */
#include <jansson.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"
#include "sw_signal.h"

/* sensors nearer than this to the degraded one do not serve as the β reference
 * (the same gap as the assessment's) */
#define CAL_REF_GAP_M 3.0

/* ---- degradation calibration ---- */

/* What one model of a span gives: its first strain mode and its static strain under
 * a uniform load at every sensor (the span is statically determinate, so the strain
 * ratio at a degraded section does not depend on where the load is), and, for the
 * evidence of issue 24, its first frequency (the eigen solve of the model) and its
 * mid-span deflection under that load: glob[0], glob[1]. */
static sw_status_t span_response(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *zone,
                                 unsigned span, double *mode, double *qs, double *glob) {
  sw_bridge_model_t *m = NULL;
  sw_status_t st = sw_bridge_model_create_span(ctx, cfg, zone, zone ? 1 : 0, span, &m);
  if (st) return st;
  const sw_span_model_t *sp = &m->spans[span - 1];
  double *u = sw_calloc(ctx, sp->n_dof, sizeof *u);
  if (!u) {
    sw_bridge_model_destroy(m);
    return SW_ENOMEM;
  }
  sw_span_add_uniform_load(sp, 1e5, u);
  sw_span_static(sp, u, u);
  for (size_t j = 0; j < sp->n_sensors; j++) {
    mode[j] = sp->mode_strain[j * sp->n_modes];
    qs[j] = 1e6 * sw_span_sensor_strain(sp, j, u);
  }
  glob[0] = sp->n_modes ? sp->freq_hz[0] : NAN;
  glob[1] = sw_span_deflection(sp, u, 0.5 * sp->span_m);
  free(u);
  sw_bridge_model_destroy(m);
  return SW_OK;
}

typedef struct cal_job {
  const sw_config_t *cfg;
  unsigned span;
  size_t ns, na;
  const double *alpha_pct;
  double zone_m;
  const sw_sensor_model_t *const *sensors;
  double *mode, *qs;    /* (ns · na) × ns: the responses, job-major */
  double *glob;         /* (ns · na) × 2: f1 and the mid-span deflection */
  pthread_mutex_t lock; /* the progress count and callback */
  size_t done;
  sw_progress_fn_t progress;
  void *user;
} cal_job_t;

static sw_status_t cal_worker_init(void *arg, sw_pool_worker_t *w) {
  (void)arg;
  w->ctx->verbosity = SW_QUIET;
  return SW_OK;
}

/* Job k: degree k % na in the zone around sensor k / na. */
static sw_status_t cal_worker(void *arg, sw_pool_worker_t *w, size_t k) {
  cal_job_t *J = arg;
  const sw_sensor_model_t *s = J->sensors[k / J->na];
  sw_cfg_damage_t z = {J->span, s->x_fixed_m, J->zone_m, J->alpha_pct[k % J->na] / 100.0};
  sw_status_t st =
      span_response(w->ctx, J->cfg, &z, J->span, J->mode + k * J->ns, J->qs + k * J->ns, J->glob + 2 * k);
  pthread_mutex_lock(&J->lock);
  size_t done = ++J->done;
  if (J->progress && st == SW_OK) J->progress(J->user, done, J->ns * J->na);
  pthread_mutex_unlock(&J->lock);
  return st;
}

/* The strain change (percent) at sensor j of a degraded response against the
 * healthy one, the global factor (the median ratio over the sensors carrying at
 * least min_level of the peak) removed, as sw_locate_damage does. */
static double strain_change_pct(const double *qs_h, const double *qs_d, size_t n, size_t j, double min_level,
                                double *work) {
  double peak = 0;
  for (size_t i = 0; i < n; i++)
    peak = fmax(peak, fabs(qs_h[i]));
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (fabs(qs_h[i]) >= min_level * peak && qs_h[i] != 0) work[m++] = qs_d[i] / qs_h[i];
  if (!m || qs_h[j] == 0) return NAN;
  double g = sw_median_sort(work, m);
  return (qs_d[j] / qs_h[j] / g - 1) * 100.0;
}

sw_status_t sw_calibrate_degrees(sw_ctx_t *ctx, const sw_config_t *cfg, unsigned span,
                                 const sw_cfg_calibration_t *opt, size_t n_threads, sw_progress_fn_t progress,
                                 void *user, sw_span_calibration_t *cal) {
  memset(cal, 0, sizeof *cal);
  cal->span = span;
  cal->zone_length_m = opt->zone_length_m;
  cal->degree = opt->fit_degree;
  cal->model_sigma_pct = opt->model_sigma_pct;
  if (span < 1 || span > cfg->bridge.spans_count)
    return sw_fail(ctx, SW_EUSAGE, "calibration: span %u, the bridge has %u", span, cfg->bridge.spans_count);
  double alpha[SW_CAL_MAX_DEGREES];
  size_t na = 0;
  for (double a = opt->alpha_min_pct; a <= opt->alpha_max_pct + 1e-9 && na < SW_CAL_MAX_DEGREES;
       a = opt->alpha_min_pct + opt->alpha_step_pct * (double)na)
    alpha[na++] = a;
  if (na < opt->fit_degree + 2)
    return sw_fail(ctx, SW_ECONFIG, "calibration: %zu degrees from %g to %g %%, a degree-%u fit needs %u", na,
                   opt->alpha_min_pct, opt->alpha_max_pct, opt->fit_degree, opt->fit_degree + 2);

  sw_bridge_model_t *m = NULL;
  sw_status_t st = sw_bridge_model_create(ctx, cfg, NULL, 0, &m);
  if (st) return st;
  const sw_span_model_t *sp = &m->spans[span - 1];
  size_t ns = sp->n_sensors;
  if (!ns) {
    sw_bridge_model_destroy(m);
    return sw_fail(ctx, SW_EDATA, "calibration: span %u has no sensors", span);
  }
  cal_job_t J = {.cfg = cfg,
                 .span = span,
                 .ns = ns,
                 .na = na,
                 .alpha_pct = alpha,
                 .zone_m = opt->zone_length_m,
                 .sensors = sp->sensors,
                 .progress = progress,
                 .user = user};
  double *mode_h = sw_calloc(ctx, ns, sizeof *mode_h), *qs_h = sw_calloc(ctx, ns, sizeof *qs_h);
  double *work = sw_calloc(ctx, ns, sizeof *work), *xs = sw_calloc(ctx, ns, sizeof *xs);
  bool *flag = sw_calloc(ctx, ns, sizeof *flag);
  J.mode = sw_calloc(ctx, ns * na * ns, sizeof *J.mode);
  J.qs = sw_calloc(ctx, ns * na * ns, sizeof *J.qs);
  J.glob = sw_calloc(ctx, 2 * ns * na, sizeof *J.glob);
  cal->curve = sw_calloc(ctx, ns, sizeof *cal->curve);
  st = mode_h && qs_h && work && xs && flag && J.mode && J.qs && J.glob && cal->curve ? SW_OK : SW_ENOMEM;
  double glob_h[2];
  if (st == SW_OK) st = span_response(ctx, cfg, NULL, span, mode_h, qs_h, glob_h);
  if (st == SW_OK) {
    sw_pool_task_t task = {ns * na, cal_worker, cal_worker_init, NULL, &J};
    pthread_mutex_init(&J.lock, NULL);
    st = sw_pool_run(ctx, &task, n_threads > SW_POOL_MAX_THREADS ? SW_POOL_MAX_THREADS : (long)n_threads);
    pthread_mutex_destroy(&J.lock);
    if (st != SW_OK) sw_fail_prefix(ctx, "calibration of span %u", span);
  }
  sw_locate_options_t lo;
  sw_locate_options_default(&lo);
  for (size_t j = 0; j < ns; j++)
    xs[j] = sp->sensors[j]->x_m;
  for (size_t j = 0; st == SW_OK && j < ns; j++) {
    sw_degree_curve_t *c = &cal->curve[j];
    snprintf(c->sensor, sizeof c->sensor, "%s", sp->sensors[j]->id);
    c->x_m = xs[j];
    for (size_t i = 0; i < ns; i++)
      flag[i] = i == j;
    size_t b = sw_beta_reference(mode_h, xs, flag, NULL, ns, CAL_REF_GAP_M);
    if (b != SIZE_MAX) snprintf(c->reference, sizeof c->reference, "%s", sp->sensors[b]->id);
    c->n = na;
    for (size_t k = 0; k < na; k++) {
      const double *md = J.mode + (j * na + k) * ns, *qd = J.qs + (j * na + k) * ns;
      c->alpha_pct[k] = alpha[k];
      c->beta_pct[k] = b != SIZE_MAX ? sw_beta_index(mode_h, md, b, j) : NAN;
      c->change_pct[k] = strain_change_pct(qs_h, qd, ns, j, lo.min_level, work);
      const double *gd = J.glob + 2 * (j * na + k);
      c->f1_change_pct[k] = 100 * (gd[0] / glob_h[0] - 1);
      c->dmax_change_pct[k] = 100 * (gd[1] / glob_h[1] - 1);
    }
    c->n_global = na;
    sw_ctx_t fctx;
    sw_ctx_init(&fctx);
    if (b == SIZE_MAX ||
        sw_beta_fit(&fctx, c->alpha_pct, c->beta_pct, na, opt->fit_degree, &c->beta_fit) != SW_OK)
      memset(&c->beta_fit, 0, sizeof c->beta_fit);
    if (sw_beta_fit(&fctx, c->alpha_pct, c->change_pct, na, opt->fit_degree, &c->change_fit) != SW_OK)
      memset(&c->change_fit, 0, sizeof c->change_fit);
  }
  cal->n_curves = st == SW_OK ? ns : 0;
  free(mode_h);
  free(qs_h);
  free(work);
  free(xs);
  free(flag);
  free(J.mode);
  free(J.qs);
  free(J.glob);
  sw_bridge_model_destroy(m);
  if (st) sw_span_calibration_free(cal);
  return st;
}

void sw_span_calibration_free(sw_span_calibration_t *cal) {
  if (!cal) return;
  free(cal->curve);
  cal->curve = NULL;
  cal->n_curves = 0;
  sw_temperature_model_free(&cal->temperature);
  sw_infl_calibration_free(&cal->infl);
}

const sw_degree_curve_t *sw_span_calibration_curve(const sw_span_calibration_t *cal, const char *sensor) {
  for (size_t i = 0; i < cal->n_curves; i++)
    if (strcmp(cal->curve[i].sensor, sensor) == 0) return &cal->curve[i];
  return NULL;
}

sw_degree_estimate_t sw_degree_estimate(const sw_beta_fit_t *fit, double y_pct, double sigma_pct,
                                        double hi_pct) {
  sw_degree_estimate_t e = {NAN, NAN, NAN, false};
  if (!fit || fit->n == 0 || !isfinite(y_pct)) return e;
  double s = 1.96 * sqrt((isfinite(sigma_pct) ? sigma_pct * sigma_pct : 0) + fit->rms * fit->rms);
  e.alpha_pct = sw_beta_invert(fit, y_pct, 0, hi_pct);
  if (!isfinite(e.alpha_pct)) return e;
  e.lo_pct = sw_beta_invert(fit, y_pct - s, 0, hi_pct);
  e.hi_pct = sw_beta_invert(fit, y_pct + s, 0, hi_pct);
  e.beyond = y_pct > sw_beta_eval(fit, hi_pct);
  return e;
}

/* ---- JSON ---- */

static const char *jstr(const json_t *o, const char *k) {
  const char *s = json_string_value(json_object_get(o, k));
  return s ? s : "";
}

static json_t *fit_json(const sw_beta_fit_t *f) {
  json_t *o = json_object();
  json_object_set_new(o, "degree", json_integer(f->degree));
  json_object_set_new(o, "c", json_pack("[fff]", f->c[0], f->c[1], f->c[2]));
  json_object_set_new(o, "correlation", assess_json_num(f->correlation));
  json_object_set_new(o, "rms_pct", assess_json_num(f->rms));
  json_object_set_new(o, "n", json_integer((json_int_t)f->n));
  return o;
}

static void fit_from_json(const json_t *o, sw_beta_fit_t *f) {
  memset(f, 0, sizeof *f);
  const json_t *c = json_object_get(o, "c");
  if (!json_is_object(o) || !json_is_array(c) || json_array_size(c) != 3) return;
  f->degree = (unsigned)json_integer_value(json_object_get(o, "degree"));
  for (size_t i = 0; i < 3; i++)
    f->c[i] = json_number_value(json_array_get(c, i));
  f->correlation = assess_num_of(o, "correlation");
  f->rms = assess_num_of(o, "rms_pct");
  f->n = (size_t)json_integer_value(json_object_get(o, "n"));
}

char *sw_span_calibration_to_json(const sw_span_calibration_t *cal) {
  const sw_model_update_t *u = &cal->update;
  json_t *root = json_object();
  json_object_set_new(root, "span", json_integer(cal->span));
  json_object_set_new(root, "baseline", json_string(cal->baseline));
  json_t *ju = json_object();
  json_object_set_new(ju, "passages", json_integer((json_int_t)u->n_passages));
  json_object_set_new(ju, "stiffness_factor_before", assess_json_num(u->stiffness_factor_before));
  json_object_set_new(ju, "stiffness_factor", assess_json_num(u->stiffness_factor));
  json_object_set_new(ju, "stiffness_updated", json_boolean(u->stiffness_updated));
  json_object_set_new(ju, "mass_before_kg_m", assess_json_num(u->mass_before_kg_m));
  json_object_set_new(ju, "mass_kg_m", assess_json_num(u->mass_kg_m));
  json_object_set_new(ju, "mass_updated", json_boolean(u->mass_updated));
  json_object_set_new(ju, "strain_scale", assess_json_num(u->strain_scale));
  json_object_set_new(ju, "strain_scale_spread", assess_json_num(u->strain_scale_spread));
  json_object_set_new(ju, "shape_residual", assess_json_num(u->shape_residual));
  json_object_set_new(ju, "f1_measured_hz", assess_json_num(u->f1_measured_hz));
  json_object_set_new(ju, "f1_model_before_hz", assess_json_num(u->f1_model_before_hz));
  json_object_set_new(ju, "f1_model_hz", assess_json_num(u->f1_model_hz));
  json_object_set_new(ju, "note", json_string(u->note));
  json_object_set_new(root, "model_update", ju);
  json_object_set_new(root, "zone_length_m", json_real(cal->zone_length_m));
  json_object_set_new(root, "fit_degree", json_integer(cal->degree));
  json_object_set_new(root, "model_sigma_pct", json_real(cal->model_sigma_pct));
  json_t *jc = json_array();
  for (size_t i = 0; i < cal->n_curves; i++) {
    const sw_degree_curve_t *c = &cal->curve[i];
    json_t *o = json_object(), *a = json_array(), *b = json_array(), *q = json_array();
    json_t *f = json_array(), *d = json_array();
    json_object_set_new(o, "sensor", json_string(c->sensor));
    json_object_set_new(o, "x_m", assess_json_num(c->x_m));
    json_object_set_new(o, "reference", json_string(c->reference));
    for (size_t k = 0; k < c->n; k++) {
      json_array_append_new(a, json_real(c->alpha_pct[k]));
      json_array_append_new(b, assess_json_num(c->beta_pct[k]));
      json_array_append_new(q, assess_json_num(c->change_pct[k]));
    }
    for (size_t k = 0; k < c->n_global; k++) {
      json_array_append_new(f, assess_json_num(c->f1_change_pct[k]));
      json_array_append_new(d, assess_json_num(c->dmax_change_pct[k]));
    }
    json_object_set_new(o, "alpha_pct", a);
    json_object_set_new(o, "beta_pct", b);
    json_object_set_new(o, "strain_change_pct", q);
    json_object_set_new(o, "f1_change_pct", f);
    json_object_set_new(o, "dmax_change_pct", d);
    json_object_set_new(o, "beta_fit", fit_json(&c->beta_fit));
    json_object_set_new(o, "strain_change_fit", fit_json(&c->change_fit));
    json_array_append_new(jc, o);
  }
  json_object_set_new(root, "curves", jc);
  json_object_set_new(root, "temperature",
                      cal->temperature.n ? sw_temperature_to_json(&cal->temperature) : json_null());
  json_object_set_new(root, "influence_lines", assess_infl_to_json(&cal->infl));
  char *s = json_dumps(root, JSON_COMPACT | JSON_REAL_PRECISION(17));
  json_decref(root);
  return s;
}

sw_status_t sw_span_calibration_from_json(sw_ctx_t *ctx, const char *text, sw_span_calibration_t *cal) {
  memset(cal, 0, sizeof *cal);
  json_error_t err;
  json_t *root = json_loads(text, 0, &err);
  const json_t *ju = json_object_get(root, "model_update"), *jc = json_object_get(root, "curves");
  if (!json_is_object(root) || !json_is_object(ju) || !json_is_array(jc)) {
    json_decref(root);
    return sw_fail(ctx, SW_EDATA, "calibration in the archive is not readable (%s)",
                   root ? sw_msg("model_update or curves missing") : err.text);
  }
  cal->span = (unsigned)json_integer_value(json_object_get(root, "span"));
  snprintf(cal->baseline, sizeof cal->baseline, "%s", jstr(root, "baseline"));
  sw_model_update_t *u = &cal->update;
  u->n_passages = (size_t)json_integer_value(json_object_get(ju, "passages"));
  u->stiffness_factor_before = assess_num_of(ju, "stiffness_factor_before");
  u->stiffness_factor = assess_num_of(ju, "stiffness_factor");
  u->stiffness_updated = json_is_true(json_object_get(ju, "stiffness_updated"));
  u->mass_before_kg_m = assess_num_of(ju, "mass_before_kg_m");
  u->mass_kg_m = assess_num_of(ju, "mass_kg_m");
  u->mass_updated = json_is_true(json_object_get(ju, "mass_updated"));
  u->strain_scale = assess_num_of(ju, "strain_scale");
  u->strain_scale_spread = assess_num_of(ju, "strain_scale_spread");
  u->shape_residual = assess_num_of(ju, "shape_residual");
  u->f1_measured_hz = assess_num_of(ju, "f1_measured_hz");
  u->f1_model_before_hz = assess_num_of(ju, "f1_model_before_hz");
  u->f1_model_hz = assess_num_of(ju, "f1_model_hz");
  snprintf(u->note, sizeof u->note, "%s", jstr(ju, "note"));
  cal->zone_length_m = assess_num_of(root, "zone_length_m");
  cal->degree = (unsigned)json_integer_value(json_object_get(root, "fit_degree"));
  cal->model_sigma_pct = assess_num_of(root, "model_sigma_pct");
  if (!isfinite(cal->model_sigma_pct)) cal->model_sigma_pct = 0;
  size_t n = json_array_size(jc);
  cal->curve = n ? sw_calloc(ctx, n, sizeof *cal->curve) : NULL;
  if (n && !cal->curve) {
    json_decref(root);
    return SW_ENOMEM;
  }
  for (size_t i = 0; i < n; i++) {
    const json_t *o = json_array_get(jc, i);
    sw_degree_curve_t *c = &cal->curve[i];
    snprintf(c->sensor, sizeof c->sensor, "%s", jstr(o, "sensor"));
    snprintf(c->reference, sizeof c->reference, "%s", jstr(o, "reference"));
    c->x_m = assess_num_of(o, "x_m");
    const json_t *a = json_object_get(o, "alpha_pct"), *b = json_object_get(o, "beta_pct"),
                 *q = json_object_get(o, "strain_change_pct");
    c->n = json_array_size(a) < SW_CAL_MAX_DEGREES ? json_array_size(a) : SW_CAL_MAX_DEGREES;
    for (size_t k = 0; k < c->n; k++) {
      const json_t *vb = json_array_get(b, k), *vq = json_array_get(q, k);
      c->alpha_pct[k] = json_number_value(json_array_get(a, k));
      c->beta_pct[k] = json_is_number(vb) ? json_number_value(vb) : NAN;
      c->change_pct[k] = json_is_number(vq) ? json_number_value(vq) : NAN;
    }
    /* calibrations before issue 24 have no frequency and deflection predictions */
    const json_t *f = json_object_get(o, "f1_change_pct"), *d = json_object_get(o, "dmax_change_pct");
    c->n_global = json_array_size(f) == c->n && json_array_size(d) == c->n ? c->n : 0;
    for (size_t k = 0; k < c->n_global; k++) {
      const json_t *vf = json_array_get(f, k), *vd = json_array_get(d, k);
      c->f1_change_pct[k] = json_is_number(vf) ? json_number_value(vf) : NAN;
      c->dmax_change_pct[k] = json_is_number(vd) ? json_number_value(vd) : NAN;
    }
    fit_from_json(json_object_get(o, "beta_fit"), &c->beta_fit);
    fit_from_json(json_object_get(o, "strain_change_fit"), &c->change_fit);
  }
  cal->n_curves = n;
  /* calibrations before issue 17 have no temperature model */
  sw_status_t st = sw_temperature_from_json(ctx, json_object_get(root, "temperature"), &cal->temperature);
  /* calibrations before the influence-line calibration have none */
  if (st == SW_OK) st = assess_infl_from_json(ctx, json_object_get(root, "influence_lines"), &cal->infl);
  json_decref(root);
  if (st != SW_OK) sw_span_calibration_free(cal);
  return st;
}
