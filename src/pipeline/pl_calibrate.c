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
  fprintf(stderr, "\rstrainwatch: calibrating span %u: %zu/%zu degraded models (%d %%)", p->span, done, total,
          pct);
  if (done == total) fputc('\n', stderr);
}

/* Calibrates one span; SW_EDATA (logged, the others go on) when its baseline
 * cannot update the model. */
static sw_status_t calibrate_span(sw_ctx_t *ctx, sw_config_t *cfg, const sw_train_library_t *lib,
                                  sw_archive_t *a, const char *bridge, const sw_span_model_t *sp0,
                                  const char *baseline, size_t jobs, bool progress, FILE *out,
                                  bool *had_passages) {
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
        calibrate_span(ctx, cfg, lib, a, model->name, sp, o->baseline, (size_t)jobs, progress, o->out, &had);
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
