/* report: for each span with passages in a period, its assessment (stored in the
 * archive, as assess does) and the figures of its condition report — PNG and vector
 * PDF charts, the rendered 3-D girder — in OUT/<bridge>/span-<n>/<period>/, and the
 * paged condition report laid out from a template (report.pdf, page-N.png) with
 * those charts as vector drawings — written into a temporary folder that replaces
 * the final one only when complete. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "pipeline-private.h"
#include "sw_report.h"

#define REPORT_PATH_MAX 4096
/* room for a file name after a folder path (checked to leave it) */
#define REPORT_FILE_MAX (REPORT_PATH_MAX + 512)

typedef struct report_opts {
  int w_px, h_px, dpi;
  double pdf_w_pt, pdf_h_pt;
  FILE *out;         /* the paths written */
  const sw_tr_t *tr; /* the report's language (NULL: English) */
} report_opts_t;

/* most figures of one span's report: 9 charts and the girder, and one calibration
 * chart per finding */
#define REPORT_FIGS_MAX (16 + SW_LOCATE_MAX_SENSORS)

/* The figures of a span kept for its paged report: charts owned (destroyed with the
 * table), the girder's pixels copied. */
typedef struct fig_table {
  sw_report_figure_t f[REPORT_FIGS_MAX];
  size_t n;
  unsigned char *pixels;
} fig_table_t;

static void fig_table_clear(fig_table_t *t) {
  for (size_t i = 0; i < t->n; i++)
    sw_chart_destroy(t->f[i].chart);
  free(t->pixels);
  memset(t, 0, sizeof *t);
}

/* Removes a folder of files (the report folders hold no subfolders). */
static void remove_dir(const char *path) {
  DIR *d = opendir(path);
  if (!d) return;
  struct dirent *e;
  char p[REPORT_FILE_MAX];
  while ((e = readdir(d)))
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
      snprintf(p, sizeof p, "%s/%s", path, e->d_name);
      remove(p);
    }
  closedir(d);
  rmdir(path);
}

/* Removes what a killed report left next to final_dir: "<period>.tmp-PID" and
 * "<period>.old-PID" folders of processes that no longer run. */
static void remove_stale(const char *final_dir) {
  char parent[REPORT_PATH_MAX];
  snprintf(parent, sizeof parent, "%s", final_dir);
  char *slash = strrchr(parent, '/');
  if (!slash) return;
  *slash = '\0';
  const char *base = slash + 1;
  size_t nb = strlen(base);
  DIR *d = opendir(parent);
  if (!d) return;
  struct dirent *e;
  char p[REPORT_FILE_MAX];
  while ((e = readdir(d))) {
    const char *n = e->d_name;
    if (strncmp(n, base, nb) != 0 || (strncmp(n + nb, ".tmp-", 5) != 0 && strncmp(n + nb, ".old-", 5) != 0))
      continue;
    char *end;
    long pid = strtol(n + nb + 5, &end, 10);
    if (*end || pid <= 0 || (kill((pid_t)pid, 0) == 0 || errno != ESRCH)) continue;
    snprintf(p, sizeof p, "%s/%s", parent, n);
    remove_dir(p);
  }
  closedir(d);
}

/* Writes chart c as DIR/NAME.png and DIR/NAME.pdf, prints the paths and hands the
 * chart to figs as figure fig (destroys it on failure). */
static sw_status_t write_chart(sw_ctx_t *ctx, sw_chart_t *c, const char *dir, const char *final_dir,
                               const char *name, const report_opts_t *o, size_t *n_written, fig_table_t *figs,
                               const char *fig) {
  char p[REPORT_FILE_MAX];
  snprintf(p, sizeof p, "%s/%s.png", dir, name);
  sw_status_t st = sw_chart_write_png(ctx, c, p, o->w_px, o->h_px, o->dpi);
  if (st == SW_OK) {
    snprintf(p, sizeof p, "%s/%s.pdf", dir, name);
    st = sw_chart_write_pdf(ctx, c, p, o->pdf_w_pt, o->pdf_h_pt);
  }
  if (st != SW_OK || figs->n == REPORT_FIGS_MAX) {
    sw_chart_destroy(c);
  } else {
    figs->f[figs->n++] = (sw_report_figure_t){.name = fig, .chart = c};
  }
  if (st == SW_OK) {
    if (o->out) fprintf(o->out, "%s/%s.png\n%s/%s.pdf\n", final_dir, name, final_dir, name);
    *n_written += 2;
  }
  return st;
}

/* A figure that cannot be drawn from this period's data (no free vibration, no
 * calibration, record file gone) is left out with a warning; other failures stop. */
static sw_status_t figure_done(sw_ctx_t *ctx, sw_status_t st, sw_ctx_t *fctx, unsigned span,
                               const char *name) {
  if (st == SW_EDATA || st == SW_ENOINPUT) {
    sw_log(ctx, SW_LOG_WARN, "span %u: figure %s left out: %s", span, name, fctx->msg);
    return SW_OK;
  }
  if (st != SW_OK) return sw_fail(ctx, st, "span %u: figure %s: %s", span, name, fctx->msg);
  return SW_OK;
}

/* Reads the record of passage f from its source file (CSV in the built-in dialect). */
static sw_status_t read_record(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge,
                               const sw_passage_features_t *f, sw_record_t **out) {
  *out = NULL;
  char path[REPORT_PATH_MAX];
  bool found = false;
  sw_status_t st = sw_archive_passage_source(ctx, a, bridge, f->span, f->passage, &found, path, sizeof path);
  if (st) return st;
  if (!found) return sw_fail(ctx, SW_EDATA, "passage %s is not in the archive", f->passage);
  char *data = NULL;
  size_t len = 0;
  st = sw_file_read_all(ctx, path, SW_RECORD_MAX_BYTES, &data, &len);
  if (st)
    return sw_fail(ctx, SW_ENOINPUT, "the record of passage %s (%s) cannot be read again: %s", f->passage,
                   path, ctx->msg);
  sw_dialect_t d;
  sw_dialect_default(&d);
  st = sw_record_parse_csv(ctx, data, len, path, &d, NULL, 0, out);
  free(data);
  if (st)
    return sw_fail(ctx, SW_EDATA, "the record of passage %s is not a strainwatch CSV record: %s", f->passage,
                   ctx->msg);
  return SW_OK;
}

/* The strictest normative deflection limit of the checks (m), its label in lab. */
static double deflection_limit(const sw_span_assessment_t *a, const sw_tr_t *tr, char *lab, size_t n) {
  double lim = NAN;
  for (size_t i = 0; i < a->n_checks; i++) {
    const sw_code_check_t *c = &a->checks[i];
    if (c->quantity != SW_CHECK_DEFLECTION || c->informative || !(c->limit < lim || isnan(lim))) continue;
    lim = c->limit;
    snprintf(lab, n, "%s %s", c->code, sw_tr(tr, c->name));
  }
  return lim;
}

/* A figure over the stored assessments of the span up to this period: 8, the trends,
 * or (fatigue) 11, the governing detail's S-N diagram over every detail's damage. */
static sw_status_t history_figure(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge,
                                  const sw_span_model_t *sp, const char *period, const sw_span_result_t *res,
                                  bool fatigue, const char *dir, const char *final_dir,
                                  const report_opts_t *o, size_t *n_written, fig_table_t *figs) {
  const sw_span_assessment_t *sa = res->assessment;
  /* a span without fatigue details has no figure 11 and needs no warning: its report
   * says "No fatigue details configured." */
  if (fatigue && sa->fatigue.n == 0) {
    sw_log(ctx, SW_LOG_DEBUG, "span %u: no fatigue details, no figure 11", sp->number);
    return SW_OK;
  }
  char **per = NULL, **txt = NULL;
  size_t n = 0;
  sw_chart_t *c = NULL;
  sw_ctx_t f;
  sw_ctx_init(&f);
  sw_status_t rs =
      sw_archive_get_assessments(&f, a, bridge, sp->number, res->baseline, period, &per, &txt, &n);
  char title[320];
  if (fatigue) {
    bool g = sa->fatigue.governing < sa->fatigue.n;
    snprintf(title, sizeof title, sw_tr(o->tr, "Span %u: fatigue of %s"), sp->number,
             g ? sa->fatigue.detail[sa->fatigue.governing].name : sw_tr(o->tr, "its details"));
    if (rs == SW_OK)
      rs = sw_fig_fatigue(&f, o->tr, sa, (const char *const *)per, (const char *const *)txt, n, title, &c);
    if (rs == SW_OK) rs = write_chart(&f, c, dir, final_dir, "fig-11-fatigue", o, n_written, figs, "fatigue");
  } else {
    snprintf(title, sizeof title, sw_tr(o->tr, "Span %u across monitoring periods (baseline %s)"), sp->number,
             res->baseline);
    /* the reference temperature of f1 normalised: this assessment's, else the calibration's */
    double ref_c = sa->freq.normalised                           ? sa->freq.reference_c
                   : res->have_cal && res->cal.temperature.n > 0 ? res->cal.temperature.reference_c
                                                                 : NAN;
    if (rs == SW_OK)
      rs = sw_fig_trends_tr(&f, o->tr, (const char *const *)per, (const char *const *)txt, n, title, ref_c,
                            &c);
    if (rs == SW_OK) rs = write_chart(&f, c, dir, final_dir, "fig-8-trends", o, n_written, figs, "trends");
  }
  sw_status_t st = figure_done(ctx, rs, &f, sp->number, fatigue ? "11 (fatigue)" : "8 (trends)");
  sw_archive_free_strings(per, n);
  sw_archive_free_strings(txt, n);
  return st;
}

/* Figures 12 to 14 of span sp: the period's train masses, the weighing's influence
 * lines and the gauges' health. */
static sw_status_t load_and_gauge_figures(sw_ctx_t *ctx, const sw_span_model_t *sp, const char *period,
                                          const sw_span_result_t *res, const char *dir, const char *final_dir,
                                          const report_opts_t *o, size_t *n_written, fig_table_t *figs) {
  const sw_span_assessment_t *sa = res->assessment;
  sw_status_t st = SW_OK, rs;
  sw_chart_t *c = NULL;
  sw_ctx_t f;
  char name[SW_ID_MAX + 160];
  /* 12: the period's train masses per train type */
  if (st == SW_OK) {
    sw_ctx_init(&f);
    snprintf(name, sizeof name, sw_tr(o->tr, "Span %u: train masses, %s"), sp->number, period);
    rs = sw_fig_loads(&f, o->tr, sa, name, &c);
    if (rs == SW_OK) rs = write_chart(&f, c, dir, final_dir, "fig-12-loads", o, n_written, figs, "loads");
    st = figure_done(ctx, rs, &f, sp->number, "12 (loads)");
  }
  /* 13: the weighing's influence lines of the calibration */
  if (st == SW_OK) {
    sw_ctx_init(&f);
    char title[320];
    snprintf(title, sizeof title, sw_tr(o->tr, "Span %u: the weighing's influence lines, baseline %s"),
             sp->number, res->baseline);
    rs = res->have_cal ? sw_fig_infl(&f, o->tr, sp, &res->cal, title, &c)
                       : sw_fail(&f, SW_EDATA, "the span is not calibrated");
    if (rs == SW_OK)
      rs =
          write_chart(&f, c, dir, final_dir, "fig-13-influence-lines", o, n_written, figs, "influence-lines");
    st = figure_done(ctx, rs, &f, sp->number, "13 (influence lines)");
  }
  /* 14: the gauges' health (issue 24) */
  if (st == SW_OK) {
    sw_ctx_init(&f);
    snprintf(name, sizeof name, sw_tr(o->tr, "Span %u: the gauges' health, %s"), sp->number, period);
    rs = sw_fig_health(&f, o->tr, sa, name, &c);
    if (rs == SW_OK) rs = write_chart(&f, c, dir, final_dir, "fig-14-health", o, n_written, figs, "health");
    st = figure_done(ctx, rs, &f, sp->number, "14 (gauge health)");
  }
  return st;
}

static sw_status_t span_figures(sw_ctx_t *ctx, sw_archive_t *a, const sw_bridge_model_t *model,
                                const sw_train_library_t *lib, const sw_span_model_t *sp, const char *period,
                                sw_span_result_t *res, sw_renderer_t **rdr, const char *dir,
                                const char *final_dir, const report_opts_t *o, size_t *n_written,
                                fig_table_t *figs) {
  const sw_span_assessment_t *sa = res->assessment;
  const sw_passage_features_t *const *cur = (const sw_passage_features_t *const *)res->cur;
  const sw_passage_features_t *const *base = (const sw_passage_features_t *const *)res->base;
  sw_status_t st = SW_OK;
  sw_chart_t *c = NULL;
  sw_ctx_t f;
  char name[SW_ID_MAX + 160];
  const sw_passage_features_t *rep = sw_report_median_passage(cur, res->nc);
  /* 1, 2: a representative passage's record, at the sensor nearest mid-span */
  sw_record_t *r = NULL;
  size_t jm = sw_span_mid_sensor(sp);
  const char *mid = jm != SIZE_MAX ? sp->sensors[jm]->id : "";
  sw_ctx_init(&f);
  sw_status_t rs =
      rep ? read_record(&f, a, model->name, rep, &r)
          : sw_fail(&f, SW_EDATA, "no passage of the period has an identified train and a deflection");
  if (rs == SW_OK) {
    sw_ctx_init(&f);
    rs = sw_fig_history(&f, o->tr, sp, r, rep, mid, &c);
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-1-strain-history", o, n_written, figs, "strain-history");
    st = figure_done(ctx, rs, &f, sp->number, "1 (strain history)");
    sw_feature_options_t fo;
    sw_feature_options_default(&fo);
    sw_ctx_init(&f);
    rs = st ? st : sw_fig_spectrum(&f, o->tr, r, rep, &fo, mid, &c);
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-2-spectrum", o, n_written, figs, "spectrum");
    if (st == SW_OK) st = figure_done(ctx, rs, &f, sp->number, "2 (spectrum)");
  } else {
    st = figure_done(ctx, rs, &f, sp->number, "1, 2 (strain history, spectrum)");
  }
  sw_record_destroy(r);
  /* 3: deflection from strain */
  char lab[160] = "";
  double lim = deflection_limit(sa, o->tr, lab, sizeof lab);
  if (st == SW_OK) {
    sw_ctx_init(&f);
    rs = rep ? sw_fig_deflection(&f, o->tr, sp, rep, lim, lab, &c)
             : sw_fail(&f, SW_EDATA, "no representative passage");
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-3-deflection", o, n_written, figs, "deflection");
    st = figure_done(ctx, rs, &f, sp->number, "3 (deflection)");
  }
  /* 4, 5, 6 */
  if (st == SW_OK) {
    sw_ctx_init(&f);
    rs = sw_fig_envelope(&f, o->tr, sp, base, res->nb, cur, res->nc, res->baseline, period, &c);
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-4-strain-envelope", o, n_written, figs, "strain-envelope");
    st = figure_done(ctx, rs, &f, sp->number, "4 (strain envelope)");
  }
  if (st == SW_OK) {
    sw_locate_options_t lo;
    sw_locate_options_default(&lo);
    sw_ctx_init(&f);
    rs = sw_fig_degradation(&f, o->tr, sp, sa, lo.z_threshold, &c);
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-5-degradation", o, n_written, figs, "degradation");
    st = figure_done(ctx, rs, &f, sp->number, "5 (degradation map)");
  }
  if (st == SW_OK) {
    sw_ctx_init(&f);
    rs = sw_fig_modes(&f, o->tr, sp, sa, res->baseline, period, &c);
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-6-strain-modes", o, n_written, figs, "strain-modes");
    st = figure_done(ctx, rs, &f, sp->number, "6 (strain mode shapes)");
  }
  /* 7: one calibration figure per finding */
  for (size_t i = 0; st == SW_OK && i < sa->n_findings; i++) {
    sw_ctx_init(&f);
    rs = res->have_cal ? sw_fig_calibration(&f, o->tr, &res->cal, sa, i, &c)
                       : sw_fail(&f, SW_EDATA, "the span is not calibrated");
    snprintf(name, sizeof name, "fig-7-calibration-%s", sa->location.sensor[sa->finding[i].sensor].id);
    if (rs == SW_OK) rs = write_chart(&f, c, dir, final_dir, name, o, n_written, figs, "calibration");
    st = figure_done(ctx, rs, &f, sp->number, "7 (calibration)");
  }
  /* 8: trends over the stored assessments up to this period */
  if (st == SW_OK)
    st = history_figure(ctx, a, model->name, sp, period, res, false, dir, final_dir, o, n_written, figs);
  /* 9: the girder */
  if (st == SW_OK) {
    sw_ctx_init(&f);
    rs = SW_OK;
    if (!*rdr) {
      sw_render_opts_t ro;
      sw_render_opts_default(&ro);
      rs = sw_renderer_create(&f, (size_t)o->w_px, (size_t)o->h_px, &ro, rdr);
    }
    if (rs == SW_OK)
      rs = rep ? sw_fig_render(&f, o->tr, *rdr, model, lib, sp, rep, sa,
                               model->cfg->assessment.calibration.zone_length_m, period)
               : sw_fail(&f, SW_EDATA, "no representative passage");
    char p[REPORT_FILE_MAX];
    snprintf(p, sizeof p, "%s/fig-9-girder.png", dir);
    if (rs == SW_OK) rs = sw_render_write_png(&f, *rdr, p);
    if (rs == SW_OK && o->out) fprintf(o->out, "%s/fig-9-girder.png\n", final_dir);
    if (rs == SW_OK) (*n_written)++;
    size_t w, h, stride;
    const unsigned char *px = rs == SW_OK ? sw_renderer_pixels(*rdr, &w, &h, &stride) : NULL;
    if (px && figs->n < REPORT_FIGS_MAX && (figs->pixels = malloc(h * stride))) {
      memcpy(figs->pixels, px, h * stride);
      figs->f[figs->n++] = (sw_report_figure_t){
          .name = "girder", .argb = figs->pixels, .w_px = w, .h_px = h, .stride = stride};
    }
    st = figure_done(ctx, rs, &f, sp->number, "9 (3-D girder)");
  }
  /* 10: f1 against the girder's temperature with the calibration's model */
  if (st == SW_OK) {
    sw_ctx_init(&f);
    rs = res->have_cal ? sw_fig_temperature(&f, o->tr, sp->number, &res->cal, sa, base, res->nb, cur, res->nc,
                                            res->baseline, period, &c)
                       : sw_fail(&f, SW_EDATA, "the span is not calibrated");
    if (rs == SW_OK)
      rs = write_chart(&f, c, dir, final_dir, "fig-10-temperature", o, n_written, figs, "temperature");
    st = figure_done(ctx, rs, &f, sp->number, "10 (f1 against temperature)");
  }
  /* 11: fatigue of the governing detail, and every detail's damage so far */
  if (st == SW_OK)
    st = history_figure(ctx, a, model->name, sp, period, res, true, dir, final_dir, o, n_written, figs);
  if (st == SW_OK) st = load_and_gauge_figures(ctx, sp, period, res, dir, final_dir, o, n_written, figs);
  return st;
}

/* The gauges' health in vars (the report's copy of the assessment) in tr's language:
 * the load basis and each gauge's reasons, re-worded from h. */
static void health_words(json_t *vars, const sw_span_health_t *h, const sw_tr_t *tr) {
  if (!h->assessed) return;
  json_t *hj = json_object_get(vars, "health");
  if (json_is_object(hj)) json_object_set_new(hj, "load_basis", json_string(sw_tr(tr, h->load_basis)));
  size_t k;
  json_t *g;
  json_array_foreach(json_object_get(vars, "sensors"), k, g) {
    const char *id = json_string_value(json_object_get(g, "id"));
    for (size_t m = 0; id && m < h->n; m++)
      if (h->gauge[m].attention && strcmp(h->gauge[m].id, id) == 0) {
        char why[512];
        sw_gauge_health_why(&h->gauge[m], &h->rules, tr, why, sizeof why);
        json_object_set_new(g, "attention_why", json_string(why));
        break;
      }
  }
}

/* The paged report of a span: template tmpl laid out over the span's assessment json
 * and its figures into DIR/report.pdf and DIR/page-N.png; prints the paths. */
static sw_status_t paged_report(sw_ctx_t *ctx, const sw_template_t *tmpl, const json_t *json,
                                const char *bridge, const char *period, const fig_table_t *figs,
                                const char *dir, const char *final_dir, double page_dpi, const char *reasons,
                                const sw_span_assessment_t *sa, const sw_tr_t *tr, FILE *out,
                                size_t *n_written) {
  char gen[64];
  sw_status_t st = sw_pipeline_generated_time(ctx, gen, sizeof gen);
  if (st) return st;
  json_t *vars = json_deep_copy(json); /* changed below: the stored assessment's own stays English */
  if (!vars) return sw_fail(ctx, SW_ENOMEM, "out of memory");
  json_object_set_new(vars, "bridge", json_string(bridge));
  json_object_set_new(vars, "period", json_string(period));
  json_object_set_new(vars, "program_version", json_string(sw_version()));
  json_object_set_new(vars, "generated", json_string(gen));
  /* the reasons and the fatigue's basis in the report's language (the stored
   * assessment keeps them in English) */
  if (reasons) json_object_set_new(vars, "condition_reasons", json_string(reasons));
  json_t *fj = json_object_get(vars, "fatigue");
  if (tr && sa && sa->fatigue.n && json_is_object(fj) &&
      json_is_string(json_object_get(fj, "traffic_basis"))) {
    char basis[sizeof sa->fatigue.basis * 2];
    sw_fatigue_basis(&sa->fatigue, tr, basis, sizeof basis);
    json_object_set_new(fj, "traffic_basis", json_string(basis));
  }
  if (tr && sa) health_words(vars, &sa->health, tr);
  if (tr && json_is_string(json_object_get(vars, "passages_left_out_reason"))) {
    char why[512];
    sw_left_out_reason(tr, why, sizeof why);
    json_object_set_new(vars, "passages_left_out_reason", json_string(why));
  }
  char pdf[REPORT_FILE_MAX];
  snprintf(pdf, sizeof pdf, "%s/report.pdf", dir);
  sw_report_layout_opts_t lo = {.pdf_path = pdf, .png_dir = dir, .png_dpi = page_dpi, .tr = tr};
  size_t pages = 0;
  st = sw_report_layout(ctx, tmpl, vars, figs->f, figs->n, &lo, &pages);
  json_decref(vars);
  if (st) return st;
  if (out) {
    fprintf(out, "%s/report.pdf\n", final_dir);
    for (size_t i = 1; i <= pages; i++)
      fprintf(out, "%s/page-%zu.png\n", final_dir, i);
  }
  *n_written += 1 + pages;
  return SW_OK;
}

void sw_report_options_init(sw_report_options_t *o) {
  memset(o, 0, sizeof *o);
  o->dpi = 150;
  o->page_dpi = 100;
  o->index = true;
}

sw_status_t sw_pipeline_report(sw_ctx_t *ctx, const sw_report_options_t *opt, sw_report_result_t *result) {
  const char *cfg_path = opt->config_path, *archive = opt->archive, *period = opt->period,
             *baseline = opt->baseline;
  const char *out = opt->out_dir, *tmpl_path = opt->template_path, *lang = opt->lang;
  unsigned only_span = opt->span;
  long dpi = opt->dpi, page_dpi = opt->page_dpi;
  bool with_index = opt->index;
  FILE *paths = opt->out;
  /* the template first: a broken one stops before any work */
  sw_template_t *tmpl = NULL;
  sw_status_t ts = tmpl_path ? sw_template_load(ctx, tmpl_path, &tmpl)
                             : sw_template_builtin(ctx, lang ? lang : "en", &tmpl);
  /* the words of the figures, tables and reasons: --lang's catalogue (an error when
   * there is none), or that of a given template's `lang` when there is one */
  sw_tr_t *tr = NULL;
  if (ts == SW_OK && !tmpl_path) ts = sw_tr_open(ctx, NULL, lang ? lang : "en", &tr);
  if (ts == SW_OK && tmpl_path) {
    sw_ctx_t tc;
    sw_ctx_init(&tc);
    if (sw_tr_open(&tc, NULL, tmpl->lang, &tr) != SW_OK)
      sw_log(ctx, SW_LOG_DEBUG, "template %s: its words in English (%s)", tmpl_path, tc.msg);
  }
  if (ts == SW_OK) ts = sw_template_translate(ctx, tmpl, tr);
  if (ts != SW_OK) {
    sw_template_destroy(tmpl);
    sw_tr_close(tr);
    return ts;
  }

  report_opts_t o = {1600, 1000, (int)dpi, 595.0 * 0.9, 595.0 * 0.9 * 0.625, paths, tr};
  o.w_px = (int)(1600 * dpi / 150), o.h_px = (int)(1000 * dpi / 150);
  pl_setup_t s;
  sw_archive_t *a = NULL;
  sw_renderer_t *rdr = NULL;
  sw_status_t st = pl_setup_open(ctx, &s, NULL, cfg_path, PL_TRAINS | PL_MODEL | PL_CODES);
  const sw_config_t *cfg = s.cfg;
  const sw_bridge_model_t *model = s.model;
  const sw_code_table_t *codes = s.codes;
  const sw_train_library_t *lib = s.lib;
  if (st == SW_OK) st = sw_archive_open(ctx, archive, &a);
  size_t n_spans = 0, n_written = 0;
  for (size_t i = 0; st == SW_OK && i < model->n_spans; i++) {
    const sw_span_model_t *sp = &model->spans[i];
    if (!sp->n_sensors || (only_span && sp->number != only_span)) continue;
    sw_span_result_t res = {.keep = true, .lib = lib};
    st = sw_pipeline_assess_span(ctx, a, cfg, model, codes, s.sn, sp, period, baseline, &res);
    if (st == SW_OK && res.json)
      st = sw_pipeline_store_assessment(ctx, a, model->name, sp->number, period, &res);
    char final_dir[REPORT_PATH_MAX], tmp[REPORT_PATH_MAX + 32], old[REPORT_PATH_MAX + 32];
    if (st == SW_OK && snprintf(final_dir, sizeof final_dir, "%s/%s/span-%u/%s", out, model->name, sp->number,
                                period) >= (int)sizeof final_dir - 256)
      st = sw_fail(ctx, SW_ECANTCREAT, "%.80s...: output path too long", out);
    snprintf(tmp, sizeof tmp, "%s.tmp-%ld", final_dir, (long)getpid());
    snprintf(old, sizeof old, "%s.old-%ld", final_dir, (long)getpid());
    if (st == SW_OK && res.json) {
      remove_stale(final_dir);
      remove_dir(tmp);
      st = sw_mkdir_p(ctx, tmp);
      if (st == SW_OK) {
        char p[REPORT_FILE_MAX];
        snprintf(p, sizeof p, "%s/assessment.json", tmp);
        sw_file_tmp_t af = {0};
        st = sw_file_tmp_open(ctx, p, &af);
        if (st == SW_OK && (json_dumpf(res.json, af.f, JSON_INDENT(2) | JSON_REAL_PRECISION(15)) != 0 ||
                            fputc('\n', af.f) == EOF))
          st = sw_fail(ctx, SW_EIO, "%s: cannot write", p);
        if (st == SW_OK) st = sw_file_tmp_commit(ctx, &af);
        sw_file_tmp_abort(&af);
        if (st == SW_OK && paths) fprintf(paths, "%s/assessment.json\n", final_dir);
        if (st == SW_OK) n_written++;
      }
      fig_table_t figs = {0};
      if (st == SW_OK)
        st = span_figures(ctx, a, model, lib, sp, period, &res, &rdr, tmp, final_dir, &o, &n_written, &figs);
      char why[2048];
      if (st == SW_OK && tr) {
        sw_condition_rules_t rules;
        sw_condition_rules_from_config(cfg, &rules);
        sw_span_condition_reasons(&rules, res.assessment, tr, why, sizeof why);
      }
      if (st == SW_OK)
        st = paged_report(ctx, tmpl, res.json, model->name, period, &figs, tmp, final_dir, (double)page_dpi,
                          tr ? why : NULL, res.assessment, tr, paths, &n_written);
      fig_table_clear(&figs);
      /* the complete folder takes the final name; an earlier one is removed after */
      if (st == SW_OK) {
        struct stat sb;
        bool had = stat(final_dir, &sb) == 0;
        if (had && rename(final_dir, old) != 0)
          st = sw_fail(ctx, SW_ECANTCREAT, "%s: cannot replace: %s", final_dir, strerror(errno));
        if (st == SW_OK && rename(tmp, final_dir) != 0)
          st = sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create: %s", final_dir, strerror(errno));
        if (had) remove_dir(st == SW_OK ? old : tmp);
        if (had && st != SW_OK) rename(old, final_dir);
      } else {
        remove_dir(tmp);
      }
      n_spans++;
    }
    sw_span_result_free(&res);
  }
  if (st == SW_OK && n_spans == 0)
    st = sw_fail(ctx, SW_EDATA, "%s: no passages of period %s in the archive", archive, period);
  /* the bridge's overview: every span's latest condition */
  if (st == SW_OK && with_index) {
    char bdir[REPORT_PATH_MAX], gen[64];
    snprintf(bdir, sizeof bdir, "%s/%s", out, model->name);
    st = sw_pipeline_generated_time(ctx, gen, sizeof gen);
    if (st == SW_OK) st = sw_report_line_index(ctx, a, model->name, bdir, gen, tr);
    if (st == SW_OK && paths) fprintf(paths, "%s/index.json\n%s/index.pdf\n", bdir, bdir);
    if (st == SW_OK) n_written += 2;
    /* the static site of the output folder, in the report's language */
    sw_site_stats_t ss;
    if (st == SW_OK) st = sw_report_site_write(ctx, out, NULL, tmpl, NULL, paths, &ss);
    if (st == SW_OK) n_written += ss.written;
  }
  if (st == SW_OK) sw_log(ctx, SW_LOG_INFO, "%zu span(s) reported, %zu files", n_spans, n_written);
  sw_renderer_destroy(rdr);
  sw_template_destroy(tmpl);
  sw_tr_close(tr);
  sw_archive_close(a);
  pl_setup_close(&s);
  if (result) result->n_spans = n_spans, result->n_written = n_written;
  return st;
}
