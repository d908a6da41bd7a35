/* calibrate: marks a period as the healthy baseline of every span that has
 * passages in it, updates the span's model to it (effective stiffness, mass) and
 * computes the degradation curves beta(alpha) and strain change (alpha) on the
 * updated model, storing all of it in the archive. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pipeline-private.h"

#define CAL_MAX_JOBS 64

typedef struct cal_progress {
  unsigned span;
  int last_pct;
} cal_progress_t;

static void show_progress(void *user, size_t done, size_t total) {
  cal_progress_t *p = user;
  int pct = (int)(100 * done / (total ? total : 1));
  if (pct == p->last_pct) return;
  p->last_pct = pct;
  fputc('\r', stderr);
  fprintf(stderr, sw_msg("strainwatch: calibrating span %u: %zu/%zu degraded models (%d %%)"), p->span, done,
          total, pct);
  if (done == total) fputc('\n', stderr);
}

/* The baseline's features against the girder's temperature (sw_temperature_fit),
 * with the configured coefficients for what the baseline cannot show. */
static sw_status_t calibrate_temperature(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_span_model_t *sp,
                                         const sw_passage_features_t *const *bp, size_t nb,
                                         sw_temperature_model_t *tm) {
  const sw_cfg_environment_t *env = &cfg->environment;
  sw_temperature_options_t to;
  sw_temperature_options_default(&to);
  to.reference_c = env->reference_c;
  to.E_per_c = env->E_per_c;
  to.knee_c = env->frozen_below_c;
  to.ramp_c = env->freeze_ramp_c;
  to.load_norm = cfg->weighing.normalise;
  to.trusted_u = cfg->weighing.trusted_u_pct / 100;
  /* the freezing on the updated model (cfg is updated), in the baseline's sensor order */
  size_t ns = sp->n_sensors, nbs = nb ? bp[0]->n_sensors : 0;
  double *model_share = sw_calloc(ctx, ns ? ns : 1, sizeof *model_share);
  double *share = sw_calloc(ctx, nbs ? nbs : 1, sizeof *share);
  sw_status_t st = model_share && share ? SW_OK : SW_ENOMEM;
  if (st == SW_OK)
    st = sw_temperature_freeze_effect(ctx, cfg, sp->number, env->frozen_restraint, &to.f1_freeze_gain,
                                      model_share, ns);
  for (size_t j = 0; st == SW_OK && j < nbs; j++) {
    int m = sw_span_sensor_index(sp, bp[0]->sensor[j].id);
    share[j] = m >= 0 ? model_share[m] : 0;
  }
  to.share_freeze = share;
  if (st == SW_OK) st = sw_temperature_fit(ctx, bp, nb, &to, tm);
  free(model_share);
  free(share);
  return st;
}

/* One temperature line for the calibration's summary. */
static void print_line(FILE *out, const char *what, const char *unit, double scale, const sw_temp_line_t *l) {
  if (!l->n) return;
  fprintf(out,
          "    %s: %.5g %s at the reference, %+.4g %s/degC (%s), %+.4g %s/degC below the knee (%s), "
          "scatter %.3g %s, %zu passages\n",
          what, scale * l->c0, unit, scale * l->c1, unit, l->slope_fitted ? "fitted" : "configured",
          scale * l->c2, unit, l->freeze_fitted ? "fitted" : "configured", scale * l->sigma, unit, l->n);
}

/* What the temperature model says, for the calibration's output. */
static void print_temperature(FILE *out, const sw_temperature_model_t *tm) {
  if (!tm->n) {
    fprintf(out, "  temperature: the baseline's passages carry none: not normalised\n");
    return;
  }
  fprintf(out,
          "  temperature: %zu passages from %.1f to %.1f degC; reference %.1f degC, freezing knee %.1f degC "
          "(%s), ramp %.1f degC\n",
          tm->n, tm->t_min_c, tm->t_max_c, tm->reference_c, tm->knee_c,
          tm->knee_fitted ? "fitted" : "configured", tm->ramp_c);
  print_line(out, "f1", "Hz", 1, &tm->f1);
  print_line(out, "f1 (weak free vibrations too)", "Hz", 1, &tm->f1_weak);
  print_line(out, "damping", "%", 100, &tm->damping);
  size_t fitted = 0;
  double worst = 0;
  for (size_t j = 0; j < tm->n_sensors; j++) {
    fitted += tm->share[j].slope_fitted || tm->share[j].freeze_fitted;
    if (isfinite(tm->share[j].sigma)) worst = fmax(worst, tm->share[j].sigma);
  }
  fprintf(out,
          "    strain shares: %zu sensors, %zu with a fitted temperature term, largest scatter %.2f %%\n",
          tm->n_sensors, fitted, 100 * worst);
}

/* The weighing's influence lines of span sp0 of the configured model from the
 * baseline's influence sums, against the updated model's (up). */
static sw_status_t calibrate_infl(sw_ctx_t *ctx, sw_archive_t *a, const sw_bridge_model_t *model,
                                  const sw_span_model_t *sp0, const char *baseline,
                                  const sw_model_update_t *up, sw_infl_calibration_t *ic) {
  sw_infl_sums_t **sums = NULL;
  size_t ns = 0;
  sw_status_t st = sw_archive_get_baseline_infl_sums(ctx, a, sp0->number, baseline, &sums, &ns);
  double ratio = up->stiffness_updated && up->stiffness_factor > 0
                     ? up->stiffness_factor_before / up->stiffness_factor
                     : 1.0;
  if (st == SW_OK)
    st = sw_infl_calibrate(ctx, model, sp0->number, ratio, (const sw_infl_sums_t *const *)sums, ns, ic);
  sw_archive_free_infl_sums(sums, ns);
  return st;
}

/* The line of the calibration's summary on the influence lines: which were chosen
 * and why (their held-out residuals). */
static void print_infl(FILE *out, const sw_infl_calibration_t *ic) {
  if (!ic->n_lines) return;
  if (ic->note[0]) {
    fprintf(out, "  influence lines (weighing): %s\n", ic->note);
    return;
  }
  size_t nc = 0, nm = 0;
  double cc = 0, cm = 0, mc = 0, mm = 0, sc = 0;
  char ids[256] = "";
  for (size_t j = 0; j < ic->n_lines; j++) {
    const sw_infl_line_t *l = &ic->line[j];
    if (l->calibrated) {
      nc++, cc += l->cv_cal_ue, cm += l->cv_model_ue, sc += l->scale_ratio;
      size_t len = strlen(ids);
      if (len + SW_ID_MAX + 2 < sizeof ids)
        snprintf(ids + len, sizeof ids - len, "%s%s", len ? " " : "", l->sensor);
    } else if (isfinite(l->cv_model_ue)) {
      nm++, mm += l->cv_model_ue, mc += isfinite(l->cv_cal_ue) ? l->cv_cal_ue : l->cv_model_ue;
    }
  }
  fprintf(out, "  influence lines (weighing): %zu passages; calibrated at %zu of %zu sensors", ic->n_passages,
          nc, ic->n_lines);
  if (nc)
    fprintf(out, " (%s: held-out rms %.3f vs the model's %.3f ue, scale %.3f)", ids, cc / (double)nc,
            cm / (double)nc, sc / (double)nc);
  fprintf(out, ", the updated model's at %zu", nm);
  if (nm) fprintf(out, " (held-out rms %.3f vs calibrated %.3f ue)", mm / (double)nm, mc / (double)nm);
  fprintf(out, "\n");
}

/* Calibrates one span; SW_EDATA (logged, the others go on) when its baseline
 * cannot update the model. */
static sw_status_t calibrate_span(sw_ctx_t *ctx, sw_config_t *cfg, const sw_train_library_t *lib,
                                  sw_archive_t *a, const sw_bridge_model_t *model, const sw_span_model_t *sp0,
                                  const char *baseline, size_t jobs, bool progress, FILE *out,
                                  bool *had_passages) {
  const char *bridge = model->name;
  sw_passage_features_t **base = NULL;
  size_t nb = 0;
  *had_passages = false;
  sw_status_t st = sw_archive_get_baseline_passages(ctx, a, sp0->number, baseline, &base, &nb);
  if (st || nb == 0) return st;
  *had_passages = true;
  const sw_passage_features_t *const *bp = (const sw_passage_features_t *const *)base;
  sw_span_calibration_t cal = {0};
  sw_model_update_t up;
  st = sw_model_update(ctx, cfg, lib, sp0->number, bp, nb, &up);
  cal_progress_t pr = {sp0->number, -1};
  if (st == SW_OK)
    st = sw_calibrate_degrees(ctx, cfg, sp0->number, &cfg->assessment.calibration, jobs,
                              progress ? show_progress : NULL, &pr, &cal);
  sw_frequency_summary_t fq;
  sw_ctx_t fctx;
  sw_ctx_init(&fctx);
  bool have_f = sw_frequency_summary(&fctx, NULL, 0, bp, nb, 3.0, &fq) == SW_OK;
  if (st == SW_OK) st = calibrate_temperature(ctx, cfg, sp0, bp, nb, &cal.temperature);
  if (st == SW_OK) st = calibrate_infl(ctx, a, model, sp0, baseline, &up, &cal.infl);
  char *json = NULL;
  if (st == SW_OK) {
    cal.update = up;
    snprintf(cal.baseline, sizeof cal.baseline, "%s", baseline);
    json = sw_span_calibration_to_json(&cal);
    if (!json) st = sw_fail(ctx, SW_ENOMEM, "out of memory writing the calibration");
  }
  if (st == SW_OK) st = sw_archive_begin(ctx, a);
  if (st == SW_OK) {
    st = sw_archive_put_baseline(ctx, a, baseline, bridge, sp0->number, (long long)nb,
                                 have_f ? fq.f1_hz : NAN, have_f ? fq.damping : NAN, up.note);
    if (st == SW_OK)
      st = sw_archive_put_calibration(
          ctx, a, baseline, bridge, sp0->number,
          "stiffness+mass updating; beta(alpha) and strain change(alpha) per sensor", json,
          up.shape_residual);
    if (st == SW_OK)
      st = sw_archive_commit(ctx, a);
    else
      sw_archive_rollback(a);
  }
  if (st == SW_OK && out) {
    /* the curve nearest mid-span (curves are in the span's sensor order): the paper's Eq. 10 */
    size_t jm = sw_span_mid_sensor(sp0);
    const sw_degree_curve_t *c = jm < cal.n_curves ? &cal.curve[jm] : NULL;
    fprintf(out, "span %u: baseline %s, %zu passages (%zu compared with the model)\n", sp0->number, baseline,
            nb, up.n_passages);
    fprintf(out,
            "  stiffness factor %.4f -> %.4f (strain measured/model %.4f, scatter %.4f, shape residual %.1f "
            "%%)\n",
            up.stiffness_factor_before, up.stiffness_factor, up.strain_scale, up.strain_scale_spread,
            100 * up.shape_residual);
    if (up.mass_updated)
      fprintf(out, "  mass %.0f -> %.0f kg/m; f1 measured %.4f Hz, model %.4f -> %.4f Hz\n",
              up.mass_before_kg_m, up.mass_kg_m, up.f1_measured_hz, up.f1_model_before_hz, up.f1_model_hz);
    else
      fprintf(out, "  mass %.0f kg/m kept; f1 model %.4f Hz\n", up.mass_kg_m, up.f1_model_hz);
    if (up.note[0]) fprintf(out, "  note: %s\n", up.note);
    print_temperature(out, &cal.temperature);
    print_infl(out, &cal.infl);
    if (c)
      fprintf(out,
              "  %zu sensor curves over alpha %g..%g %%, zone %.2f m; at %s (x %.2f m): beta = %.4g + %.4g a "
              "+ %.4g a^2 "
              "(r %.5f), strain change = %.4g + %.4g a + %.4g a^2 (r %.5f)\n",
              cal.n_curves, c->alpha_pct[0], c->alpha_pct[c->n - 1], cal.zone_length_m, c->sensor, c->x_m,
              c->beta_fit.c[0], c->beta_fit.c[1], c->beta_fit.c[2], c->beta_fit.correlation,
              c->change_fit.c[0], c->change_fit.c[1], c->change_fit.c[2], c->change_fit.correlation);
  }
  free(json);
  sw_span_calibration_free(&cal);
  sw_archive_free_passages(base, nb);
  return st;
}

void sw_calibrate_options_init(sw_calibrate_options_t *o) {
  memset(o, 0, sizeof *o);
  long jobs = sysconf(_SC_NPROCESSORS_ONLN);
  if (jobs < 1) jobs = 1;
  if (jobs > CAL_MAX_JOBS) jobs = CAL_MAX_JOBS;
  o->jobs = jobs;
}

sw_status_t sw_pipeline_calibrate(sw_ctx_t *ctx, const sw_calibrate_options_t *o,
                                  sw_calibrate_result_t *result) {
  /* the model updating changes the configuration: the caller's, or the one loaded here */
  pl_setup_t set;
  sw_archive_t *a = NULL;
  sw_status_t st = pl_setup_open(ctx, &set, o->config, o->config_path, PL_TRAINS | PL_MODEL);
  sw_config_t *cfg = o->config ? o->config : set.own;
  const sw_train_library_t *lib = set.lib;
  const sw_bridge_model_t *model = set.model;
  if (st == SW_OK && o->span && o->span > model->n_spans)
    st = sw_fail(ctx, SW_EUSAGE, "--span %u: the bridge %s has %zu spans", o->span, model->name,
                 model->n_spans);
  if (st == SW_OK) st = sw_archive_open(ctx, o->archive, &a);
  bool progress = o->progress == SW_PROGRESS_TTY;
  size_t n_done = 0, n_failed = 0;
  long jobs = o->jobs < 1 ? 1 : o->jobs > CAL_MAX_JOBS ? CAL_MAX_JOBS : o->jobs;
  for (size_t i = 0; st == SW_OK && model && i < model->n_spans; i++) {
    const sw_span_model_t *sp = &model->spans[i];
    if (!sp->n_sensors || (o->span && sp->number != o->span)) continue;
    bool had = false;
    sw_status_t s =
        calibrate_span(ctx, cfg, lib, a, model, sp, o->baseline, (size_t)jobs, progress, o->out, &had);
    if (s == SW_EDATA) {
      sw_log(ctx, SW_LOG_ERROR, "span %u: not calibrated: %s", sp->number, ctx->msg);
      n_failed++;
    } else if (s != SW_OK) {
      st = s;
    } else if (had) {
      n_done++;
    }
  }
  if (st == SW_OK && n_done == 0 && n_failed == 0)
    st = sw_fail(ctx, SW_EDATA, "%s: no passages of period %s in the archive to calibrate against",
                 o->archive, o->baseline);
  if (st == SW_OK && n_failed)
    st = sw_fail(ctx, SW_EDATA, "%zu span(s) not calibrated (see above)", n_failed);
  if (result) result->n_calibrated = n_done, result->n_failed = n_failed;
  sw_archive_close(a);
  pl_setup_close(&set);
  return st;
}
