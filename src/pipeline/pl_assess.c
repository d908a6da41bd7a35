/* assess: one monitoring period of every span against the healthy baseline —
 * frequency, deflection from strain, code checks, degradation located and indexed,
 * the condition — as the assessment JSON of the README. */
#include <jansson.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pipeline-private.h"

/* The fatigue of span sp's configured details over period (and since the first
 * period) from the archive's sums into sa->fatigue; the condition raised to watch by
 * it. cur: the period's passages, for the stress paths. */
static sw_status_t assess_fatigue(sw_ctx_t *ctx, sw_archive_t *a, const sw_config_t *cfg,
                                  const sw_sn_table_t *sn, const sw_span_model_t *sp, const char *period,
                                  const sw_passage_features_t *const *cur, size_t nc,
                                  sw_span_assessment_t *sa) {
  const sw_cfg_fatigue_t *fc = &cfg->fatigue;
  sw_fatigue_assessment_t *fa = &sa->fatigue;
  fa->n = 0;
  long long p0, p1;
  sw_period_unit_t unit;
  sw_status_t st = sw_period_parse(ctx, period, &p0, &p1, &unit);
  double period_s = (double)(p1 - p0);
  for (unsigned k = 0; st == SW_OK && k < fc->details_count && fa->n < SW_MAX_FATIGUE_DETAILS; k++) {
    const sw_cfg_fatigue_detail_t *d = &fc->details[k];
    if (d->span != sp->number) continue;
    const sw_cfg_sn_curve_t *curve = sw_sn_curve_find(sn, fc, d->curve);
    if (!curve) /* validation refuses it: a table changed under a configuration */
      return sw_fail(ctx, SW_ECONFIG, "fatigue detail %s: no S-N curve %s", d->name, d->curve);
    sw_fatigue_sum_t *ps = malloc(2 * sizeof *ps);
    if (!ps) return sw_fail(ctx, SW_ENOMEM, "out of memory summing fatigue counts");
    st = sw_archive_fatigue_sum(ctx, a, sp->number, d->name, period, false, &ps[0]);
    if (st == SW_OK) st = sw_archive_fatigue_sum(ctx, a, sp->number, d->name, period, true, &ps[1]);
    if (st == SW_OK) {
      sw_fatigue_detail_result_t *r = &fa->detail[fa->n++];
      sw_fatigue_assess_detail(fc, d, curve, &ps[0], &ps[1], period_s, r);
      /* the path of the latest passage that lists the detail, counted ones first */
      snprintf(r->path, sizeof r->path, "no passage of the period was counted for it");
      for (int want = 1; want >= 0 && !strncmp(r->path, "no passage", 10); want--)
        for (size_t i = nc; i-- > 0;) {
          const sw_passage_features_t *f = cur[i];
          size_t j = 0;
          while (j < f->n_fatigue && strcmp(f->fatigue[j].detail, d->name) != 0)
            j++;
          if (j == f->n_fatigue || f->fatigue[j].counted != (want == 1)) continue;
          snprintf(r->path, sizeof r->path, "%s", f->fatigue[j].path);
          break;
        }
    }
    free(ps);
  }
  if (st != SW_OK || !fa->n) return st;
  sw_fatigue_govern(fc, fa, period_s);
  if (fa->watch) {
    if (sa->condition == SW_CONDITION_GOOD) sa->condition = SW_CONDITION_WATCH;
    size_t len = strlen(sa->why);
    snprintf(sa->why + len, sizeof sa->why - len, "%s%s", len ? "; " : "", fa->why);
  }
  return SW_OK;
}

/* The earlier periods' gauge values of span sp against baseline from their stored
 * assessments (before period; those without the gauges' health left out) into *out
 * (malloc'd, caller frees) of *n. */
static sw_status_t gauge_history(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                 const char *baseline, const char *period, sw_gauge_history_t **out,
                                 size_t *n) {
  *out = NULL;
  *n = 0;
  char **periods = NULL, **results = NULL;
  size_t np = 0, cap = 0;
  sw_status_t st =
      sw_archive_get_assessments(ctx, a, bridge, span, baseline, period, &periods, &results, &np);
  for (size_t i = 0; st == SW_OK && i < np; i++) {
    if (strcmp(periods[i], period) == 0) continue;
    sw_stored_assessment_t sa;
    sw_ctx_t rctx;
    sw_ctx_init(&rctx);
    if (sw_assessment_from_json(&rctx, results[i], periods[i], &sa) != SW_OK) continue;
    if (sa.has_health && *n + sa.n_sensors > cap) {
      cap = 2 * (*n + sa.n_sensors);
      sw_gauge_history_t *g = realloc(*out, cap * sizeof *g);
      if (!g) st = sw_fail(ctx, SW_ENOMEM, "out of memory reading the gauges' history");
      if (g) *out = g;
    }
    for (size_t k = 0; st == SW_OK && sa.has_health && k < sa.n_sensors; k++) {
      const sw_stored_sensor_t *s = &sa.sensor[k];
      sw_gauge_history_t *h = &(*out)[(*n)++];
      snprintf(h->id, sizeof h->id, "%s", s->id);
      h->time_s = sa.health_time_s;
      h->usable_share = s->usable_share;
      h->offset_ue = s->offset_ue;
      h->noise_ue = s->noise_ue;
      h->sensitivity_model = s->sensitivity_model;
      h->sensitivity_neighbours = s->sensitivity_neighbours;
    }
    sw_stored_assessment_free(&sa);
  }
  sw_archive_free_strings(periods, np);
  sw_archive_free_strings(results, np);
  return st;
}

/* The gauges' health of span sp in the period (issue 24) into sa->health, with the
 * train library lib (NULL: loaded here) and the earlier periods' stored values. */
static sw_status_t assess_health(sw_ctx_t *ctx, sw_archive_t *a, const sw_config_t *cfg,
                                 const sw_train_library_t *lib, const sw_span_model_t *sp, const char *bridge,
                                 const char *period, const char *baseline, const sw_span_calibration_t *cal,
                                 const sw_passage_features_t *const *base, size_t nb,
                                 const sw_passage_features_t *const *cur, size_t nc,
                                 sw_span_assessment_t *sa) {
  sw_train_library_t *own = NULL;
  sw_status_t st = lib ? SW_OK : sw_train_library_load(ctx, &own);
  sw_gauge_history_t *hist = NULL;
  size_t nh = 0;
  if (st == SW_OK) st = gauge_history(ctx, a, bridge, sp->number, baseline, period, &hist, &nh);
  sw_health_rules_t rules;
  sw_health_rules_from_config(cfg, &rules);
  if (st == SW_OK)
    st = sw_span_health_assess(ctx, sp, cfg, lib ? lib : own, cal, &rules, base, nb, cur, nc, hist, nh,
                               &sa->health);
  if (st == SW_OK) sw_span_health_explain(&sa->health, sa);
  free(hist);
  sw_train_library_destroy(own);
  return st;
}

/* Assesses one span: its baseline (given, or that of its latest calibration), the
 * calibration against it if any, the passages of both periods. *js NULL when the
 * span has no passages in the period. */
sw_status_t sw_pipeline_assess_span(sw_ctx_t *ctx, sw_archive_t *a, const sw_config_t *cfg,
                                    const sw_bridge_model_t *model, const sw_code_table_t *codes,
                                    const sw_sn_table_t *sn, const sw_span_model_t *sp, const char *period,
                                    const char *baseline, sw_span_result_t *res) {
  bool keep = res->keep;
  const sw_train_library_t *lib = res->lib;
  memset(res, 0, sizeof *res);
  res->keep = keep;
  res->lib = lib;
  json_t **js = &res->json;
  sw_span_assessment_t **sa = &res->assessment;
  char *used_baseline = res->baseline;
  size_t ub_len = sizeof res->baseline;
  long long *rejected = &res->rejected;
  sw_passage_features_t **cur = NULL, **base = NULL;
  size_t nc = 0, nb = 0;
  sw_span_calibration_t cal = {0};
  bool have_cal = false;
  char *text = NULL;
  sw_status_t st = sw_archive_get_passages(ctx, a, sp->number, period, &cur, &nc);
  if (st || nc == 0) goto done;
  st = sw_archive_get_calibration(ctx, a, model->name, sp->number, baseline, &have_cal, used_baseline, ub_len,
                                  &text);
  if (st == SW_OK && have_cal) st = sw_span_calibration_from_json(ctx, text, &cal);
  if (st == SW_OK && !have_cal) {
    if (!baseline) {
      st = sw_fail(ctx, SW_EDATA,
                   "span %u: no baseline: run 'strainwatch calibrate --baseline ID' first or give --baseline",
                   sp->number);
      goto done;
    }
    snprintf(used_baseline, ub_len, "%s", baseline);
    sw_log(ctx, SW_LOG_WARN, "span %u: not calibrated against %s: degradation degrees not estimated",
           sp->number, baseline);
  }
  if (st == SW_OK) st = sw_archive_get_baseline_passages(ctx, a, sp->number, used_baseline, &base, &nb);
  if (st == SW_OK && !nb)
    sw_log(ctx, SW_LOG_WARN, "span %u: no passages in the baseline %s; nothing compared", sp->number,
           used_baseline);
  sw_condition_rules_t rules;
  sw_condition_rules_from_config(cfg, &rules);
  if (st == SW_OK)
    st = sw_assess_span(ctx, sp, codes, have_cal ? &cal : NULL, &rules,
                        (const sw_passage_features_t *const *)base, nb,
                        (const sw_passage_features_t *const *)cur, nc, sa);
  if (st == SW_OK)
    st = assess_fatigue(ctx, a, cfg, sn, sp, period, (const sw_passage_features_t *const *)cur, nc, *sa);
  if (st == SW_OK) { /* the period's weighed loads (issue 21) */
    sw_load_stats((const sw_passage_features_t *const *)cur, nc, &cfg->weighing, &(*sa)->loads);
    (*sa)->have_loads = true;
  }
  if (st == SW_OK)
    st = assess_health(ctx, a, cfg, res->lib, sp, model->name, period, used_baseline, have_cal ? &cal : NULL,
                       (const sw_passage_features_t *const *)base, nb,
                       (const sw_passage_features_t *const *)cur, nc, *sa);
  char **rp = NULL, **rr = NULL;
  size_t nr = 0;
  if (st == SW_OK) st = sw_archive_get_rejections(ctx, a, sp->number, period, &rp, &rr, &nr);
  *rejected = (long long)nr;
  if (st == SW_OK) {
    *js = sw_assessment_to_json(*sa, used_baseline, have_cal ? &cal : NULL, *rejected);
    json_t *jr = json_array();
    for (size_t i = 0; i < nr; i++)
      json_array_append_new(jr, json_pack("{s:s,s:s}", "path", rp[i], "reason", rr[i]));
    json_object_set_new(*js, "rejections", jr);
  }
  sw_archive_free_strings(rp, nr);
  sw_archive_free_strings(rr, nr);
done:
  free(text);
  if (st == SW_OK && res->keep) { /* the report's figures need them */
    res->cal = cal;
    res->have_cal = have_cal;
    res->cur = cur, res->nc = nc, res->base = base, res->nb = nb;
    return st;
  }
  sw_span_calibration_free(&cal);
  sw_archive_free_passages(cur, nc);
  sw_archive_free_passages(base, nb);
  return st;
}

void sw_span_result_free(sw_span_result_t *res) {
  json_decref(res->json);
  free(res->assessment);
  sw_span_calibration_free(&res->cal);
  sw_archive_free_passages(res->cur, res->nc);
  sw_archive_free_passages(res->base, res->nb);
  memset(res, 0, sizeof *res);
}

sw_status_t sw_pipeline_store_assessment(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                         const char *period, const sw_span_result_t *res) {
  char *text = json_dumps(res->json, JSON_COMPACT | JSON_REAL_PRECISION(15));
  sw_status_t st = text ? sw_archive_put_assessment(ctx, a, bridge, span, period, res->baseline,
                                                    (long long)res->assessment->n_used, res->rejected,
                                                    sw_condition_name(res->assessment->condition), text)
                        : sw_fail(ctx, SW_ENOMEM, "out of memory writing the assessment");
  free(text);
  return st;
}

void sw_assess_options_init(sw_assess_options_t *o) { memset(o, 0, sizeof *o); }

sw_status_t sw_pipeline_assess(sw_ctx_t *ctx, const sw_assess_options_t *o, json_t **result) {
  if (result) *result = NULL;
  const char *archive = o->archive, *period = o->period, *baseline = o->baseline, *output = o->output;
  pl_setup_t s;
  sw_archive_t *a = NULL;
  json_t *root = NULL;
  sw_status_t st = pl_setup_open(ctx, &s, o->config, o->config_path, PL_TRAINS | PL_MODEL | PL_CODES);
  const sw_config_t *cfg = s.cfg;
  const sw_bridge_model_t *model = s.model;
  if (st == SW_OK) st = sw_archive_open(ctx, archive, &a);
  if (st == SW_OK) {
    root = json_object();
    json_object_set_new(root, "bridge", json_string(model->name));
    json_object_set_new(root, "period", json_string(period));
    json_t *spans = json_array();
    size_t n_any = 0;
    char first_base[SW_ID_MAX] = "";
    /* the spans' assessments go into the archive together or not at all */
    st = sw_archive_begin(ctx, a);
    for (size_t i = 0; st == SW_OK && i < model->n_spans; i++) {
      const sw_span_model_t *sp = &model->spans[i];
      if (!sp->n_sensors) continue;
      sw_span_result_t res = {.lib = s.lib};
      st = sw_pipeline_assess_span(ctx, a, cfg, model, s.codes, s.sn, sp, period, baseline, &res);
      if (st == SW_OK && res.json) {
        st = sw_pipeline_store_assessment(ctx, a, model->name, sp->number, period, &res);
        if (!first_base[0]) snprintf(first_base, sizeof first_base, "%s", res.baseline);
        json_array_append(spans, res.json);
        n_any++;
      }
      sw_span_result_free(&res);
    }
    if (st == SW_OK && !n_any)
      st = sw_fail(ctx, SW_EDATA, "%s: no passages of period %s in the archive", archive, period);
    if (st == SW_OK)
      st = sw_archive_commit(ctx, a);
    else
      sw_archive_rollback(a);
    json_object_set_new(root, "baseline", json_string(baseline ? baseline : first_base));
    json_object_set_new(root, "spans", spans);
  }
  if (st == SW_OK && output) {
    sw_file_tmp_t af = {0};
    st = sw_file_tmp_open(ctx, output, &af);
    if (st == SW_OK) {
      if (json_dumpf(root, af.f, JSON_INDENT(2) | JSON_REAL_PRECISION(15)) != 0 || fputc('\n', af.f) == EOF)
        st = sw_fail(ctx, SW_EIO, "%s: cannot write the assessment", output);
      if (st == SW_OK) st = sw_file_tmp_commit(ctx, &af);
      sw_file_tmp_abort(&af);
    }
  }
  if (st == SW_OK && result)
    *result = root;
  else
    json_decref(root);
  sw_archive_close(a);
  pl_setup_close(&s);
  return st;
}
