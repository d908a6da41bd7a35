/* strainwatch calibrate: marks a period as the healthy baseline of every span that
 * has passages in it, updates the span's model to it (effective stiffness, mass) and
 * computes the degradation curves β(α) and strain change (α) on the updated model,
 * storing all of it in the archive. */
#include <getopt.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_assess.h"
#include "sw_io.h"
#include "sw_model.h"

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
  fprintf(stderr, "\rstrainwatch: calibrating span %u: %zu/%zu degraded models (%d %%)", p->span, done, total, pct);
  if (done == total) fputc('\n', stderr);
}

/* Calibrates one span; SW_EDATA (logged, the others go on) when its baseline
 * cannot update the model. */
static sw_status_t calibrate_span(cli_globals_t *g, sw_config_t *cfg, const sw_train_library_t *lib,
                                  sw_archive_t *a, const char *bridge, const sw_span_model_t *sp0,
                                  const char *baseline, size_t jobs, bool progress, bool *had_passages) {
  sw_passage_features_t **base = NULL;
  size_t nb = 0;
  *had_passages = false;
  sw_status_t st = sw_archive_get_passages(&g->ctx, a, sp0->number, baseline, &base, &nb);
  if (st || nb == 0) return st;
  *had_passages = true;
  const sw_passage_features_t *const *bp = (const sw_passage_features_t *const *)base;
  sw_span_calibration_t cal = {0};
  sw_model_update_t up;
  st = sw_model_update(&g->ctx, cfg, lib, sp0->number, bp, nb, &up);
  cal_progress_t pr = {sp0->number, -1};
  if (st == SW_OK)
    st = sw_calibrate_degrees(&g->ctx, cfg, sp0->number, &cfg->assessment.calibration, jobs,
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
    if (!json) st = sw_fail(&g->ctx, SW_ENOMEM, "out of memory writing the calibration");
  }
  if (st == SW_OK) st = sw_archive_begin(&g->ctx, a);
  if (st == SW_OK) {
    st = sw_archive_put_baseline(&g->ctx, a, baseline, bridge, sp0->number, (long long)nb,
                                 have_f ? fq.f1_hz : NAN, have_f ? fq.damping : NAN, up.note);
    if (st == SW_OK)
      st = sw_archive_put_calibration(&g->ctx, a, baseline, bridge, sp0->number,
                                      "stiffness+mass updating; beta(alpha) and strain change(alpha) per sensor",
                                      json, up.shape_residual);
    if (st == SW_OK)
      st = sw_archive_commit(&g->ctx, a);
    else
      sw_archive_rollback(a);
  }
  if (st == SW_OK) {
    /* the curve nearest mid-span (curves are in the span's sensor order): the paper's Eq. 10 */
    size_t jm = sw_span_mid_sensor(sp0);
    const sw_degree_curve_t *c = jm < cal.n_curves ? &cal.curve[jm] : NULL;
    printf("span %u: baseline %s, %zu passages (%zu compared with the model)\n", sp0->number, baseline, nb,
           up.n_passages);
    printf("  stiffness factor %.4f -> %.4f (strain measured/model %.4f, scatter %.4f, shape residual %.1f %%)\n",
           up.stiffness_factor_before, up.stiffness_factor, up.strain_scale, up.strain_scale_spread,
           100 * up.shape_residual);
    if (up.mass_updated)
      printf("  mass %.0f -> %.0f kg/m; f1 measured %.4f Hz, model %.4f -> %.4f Hz\n", up.mass_before_kg_m,
             up.mass_kg_m, up.f1_measured_hz, up.f1_model_before_hz, up.f1_model_hz);
    else
      printf("  mass %.0f kg/m kept; f1 model %.4f Hz\n", up.mass_kg_m, up.f1_model_hz);
    if (up.note[0]) printf("  note: %s\n", up.note);
    if (c)
      printf("  %zu sensor curves over alpha %g..%g %%, zone %.2f m; at %s (x %.2f m): beta = %.4g + %.4g a + %.4g a^2 "
             "(r %.5f), strain change = %.4g + %.4g a + %.4g a^2 (r %.5f)\n",
             cal.n_curves, c->alpha_pct[0], c->alpha_pct[c->n - 1], cal.zone_length_m, c->sensor, c->x_m,
             c->beta_fit.c[0], c->beta_fit.c[1], c->beta_fit.c[2], c->beta_fit.correlation, c->change_fit.c[0],
             c->change_fit.c[1], c->change_fit.c[2], c->change_fit.correlation);
  }
  free(json);
  sw_span_calibration_free(&cal);
  sw_archive_free_passages(base, nb);
  return st;
}

int cli_cmd_calibrate(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"baseline", required_argument, NULL, 'b'},
                                       {"span", required_argument, NULL, 's'},
                                       {"jobs", required_argument, NULL, 'j'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL, *baseline = NULL;
  long jobs = sysconf(_SC_NPROCESSORS_ONLN), only_span = 0;
  if (jobs < 1) jobs = 1;
  if (jobs > CAL_MAX_JOBS) jobs = CAL_MAX_JOBS;
  int c;
  char *end;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:j:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'b': baseline = optarg; break;
    case 's':
      only_span = strtol(optarg, &end, 10);
      if (*end || only_span < 1) return cli_usage_error(g, "calibrate", "--span %s: expected a span number", optarg);
      break;
    case 'j':
      jobs = strtol(optarg, &end, 10);
      if (*end || jobs < 1 || jobs > CAL_MAX_JOBS)
        return cli_usage_error(g, "calibrate", "--jobs %s: expected 1 to %d", optarg, CAL_MAX_JOBS);
      break;
    case 'h':
      printf("usage: strainwatch calibrate [-c CONFIG] -a ARCHIVE --baseline ID [--span N] [--jobs N]\n"
             "       (-c, -a are also --config, --archive)\n"
             "Marks the monitoring period ID as the healthy baseline of every span with passages in\n"
             "it (or of span N) and calibrates the span to it: the effective stiffness factor from\n"
             "the quasi-static strain of the identified trains (nominal loads), the mass per metre\n"
             "from the baseline's median f1, then degradation zones of degree alpha (assessment.\n"
             "calibration: 5..50 %% by 5, 1.0 m) at every sensor of the updated model, giving the\n"
             "strain-mode index beta(alpha) (paper Eq. 10) and the strain change(alpha), each\n"
             "fitted by least squares. Stored in the archive; assess then uses the latest\n"
             "calibration of each span. --jobs: threads (default: the processors).\n");
      return 0;
    case ':': return cli_usage_error(g, "calibrate", "option '%s' needs a value", argv[optind - 1]);
    default: return cli_usage_error(g, "calibrate", "unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind < argc) return cli_usage_error(g, "calibrate", "unexpected argument '%s'", argv[optind]);
  if (!archive) return cli_usage_error(g, "calibrate", "-a ARCHIVE is required");
  if (!baseline) return cli_usage_error(g, "calibrate", "--baseline ID is required (a monitoring period)");
  int rc = cli_check_request(g, "calibrate", NULL, baseline, archive);
  if (rc) return rc;

  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *model = NULL;
  sw_archive_t *a = NULL;
  sw_status_t st = cli_load_config(g, cfg_path, &cfg);
  if (st == SW_OK) st = sw_train_library_load(&g->ctx, &lib);
  if (st == SW_OK) st = sw_bridge_model_create(&g->ctx, cfg, NULL, 0, &model);
  if (st == SW_OK && only_span && (unsigned long)only_span > model->n_spans)
    st = sw_fail(&g->ctx, SW_EUSAGE, "--span %ld: the bridge %s has %zu spans", only_span, model->name,
                 model->n_spans);
  if (st == SW_OK) st = sw_archive_open(&g->ctx, archive, &a);
  bool progress = g->ctx.verbosity >= SW_NORMAL &&
                  (g->progress == CLI_PROGRESS_ALWAYS || (g->progress == CLI_PROGRESS_AUTO && isatty(2)));
  size_t n_done = 0, n_failed = 0;
  for (size_t i = 0; st == SW_OK && model && i < model->n_spans; i++) {
    const sw_span_model_t *sp = &model->spans[i];
    if (!sp->n_sensors || (only_span && sp->number != (unsigned)only_span)) continue;
    bool had = false;
    sw_status_t s = calibrate_span(g, cfg, lib, a, model->name, sp, baseline, (size_t)jobs, progress, &had);
    if (s == SW_EDATA) {
      sw_log(&g->ctx, SW_LOG_ERROR, "span %u: not calibrated: %s", sp->number, g->ctx.msg);
      n_failed++;
    } else if (s != SW_OK) {
      st = s;
    } else if (had) {
      n_done++;
    }
  }
  if (st == SW_OK && n_done == 0 && n_failed == 0)
    st = sw_fail(&g->ctx, SW_EDATA, "%s: no passages of period %s in the archive to calibrate against", archive,
                 baseline);
  if (st == SW_OK && n_failed) st = sw_fail(&g->ctx, SW_EDATA, "%zu span(s) not calibrated (see above)", n_failed);
  sw_archive_close(a);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
