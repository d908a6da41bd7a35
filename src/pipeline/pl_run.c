/* The nightly run. Ingests what is new in the inbox, then reports every span
 * period that received passages since its last report (the archive's reports table
 * says which: a run killed at any point leaves them due, and the rerun writes
 * them), printing the paths written and a summary line.
 *
 * With a line the work is a railway line of several bridges, split into units of
 * one span each with an archive of its own (ARCHIVE_DIR/<bridge>/span-<n>.sqlite):
 * ingest of that span's records, calibration against the configured baseline once
 * it is over, reports of the periods that changed. A shard I/N does a deterministic
 * share of the units, so tasks on many nodes never write the same file;
 * sw_pipeline_index then builds the overviews. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pipeline-private.h"

/* How the reports of one archive went. */
typedef sw_run_result_t run_tally_t;

/* An error of the run: logged, and in the summary's errors. */
static void run_error(sw_ctx_t *ctx, pl_summary_t *sum, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void run_error(sw_ctx_t *ctx, pl_summary_t *sum, const char *fmt, ...) {
  char msg[SW_MSG_MAX + 256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, sw_msg(fmt), ap);
  va_end(ap);
  sw_log(ctx, SW_LOG_ERROR, "%s", msg);
  pl_summary_error(sum, msg);
}

/* The exit code a failure is named with (a failed step's code; 1 is not a failure's). */
static int exit_of(sw_status_t st) {
  int rc = sw_status_exit_code(st);
  return rc == 1 ? 70 : rc;
}

/* A failed step reports its failure as the command would. */
static void report_failure(sw_ctx_t *ctx, sw_status_t st, pl_summary_t *sum) {
  run_error(ctx, sum, "%s", ctx->msg[0] ? ctx->msg : sw_status_text(st));
}

/* The reasons of a gauge's attention in the assessment's sensors[]: a string, or a
 * list of them joined by "; ". */
static void gauge_reasons(const json_t *r, char *buf, size_t n) {
  buf[0] = '\0';
  if (json_is_string(r)) {
    snprintf(buf, n, "%s", json_string_value(r));
    return;
  }
  size_t i, used = 0;
  const json_t *e;
  json_array_foreach(r, i, e) {
    if (!json_is_string(e) || used >= n) continue;
    int k = snprintf(buf + used, n - used, "%s%s", used ? "; " : "", json_string_value(e));
    used += k > 0 ? (size_t)k : 0;
  }
}

/* The span period d was reported: in the summary's assessed, its condition compared
 * with the one before and told about when it changed, each gauge the assessment's
 * sensors[] says needs attention told about. Before the report is recorded, so a
 * run killed in between tells on its rerun (what was told is in the archive). */
static sw_status_t after_report(sw_ctx_t *ctx, const sw_run_options_t *o, sw_notifier_t *nt,
                                const sw_report_due_t *d, pl_summary_t *sum) {
  char path[4600], pdf[4600];
  snprintf(path, sizeof path, "%s/%s/span-%u/%s/assessment.json", o->out_dir, d->bridge, d->span, d->period);
  snprintf(pdf, sizeof pdf, "%s/%s/span-%u/%s/report.pdf", o->out_dir, d->bridge, d->span, d->period);
  json_error_t je;
  json_t *j = json_load_file(path, 0, &je);
  if (!j) return sw_fail(ctx, SW_EIO, "%s: cannot be read back: %s", path, je.text);
  const char *cond = json_string_value(json_object_get(j, "condition"));
  const char *why = json_string_value(json_object_get(j, "condition_reasons"));
  if (!cond) cond = "good";
  if (!why) why = "";
  json_array_append_new(sum->assessed,
                        json_pack("{s:s, s:I, s:s, s:s, s:o, s:o}", "bridge", d->bridge, "span",
                                  (json_int_t)d->span, "period", d->period, "condition", cond, "reasons",
                                  pl_json_text(why), "report", pl_json_text(pdf)));
  bool changed = false;
  char old[16];
  sw_status_t st =
      sw_notify_condition(ctx, nt, d->bridge, d->span, d->period, cond, why, &changed, old, sizeof old);
  if (st == SW_OK && changed)
    json_array_append_new(sum->changed, json_pack("{s:s, s:I, s:s, s:o, s:s, s:o}", "bridge", d->bridge,
                                                  "span", (json_int_t)d->span, "period", d->period,
                                                  "old_condition", old[0] ? json_string(old) : json_null(),
                                                  "new_condition", cond, "reasons", pl_json_text(why)));
  /* the gauge health's sensors[] (issue 24): a gauge with "attention" true */
  size_t i;
  const json_t *g;
  json_array_foreach(json_object_get(j, "sensors"), i, g) {
    const char *id = json_string_value(json_object_get(g, "id"));
    if (st != SW_OK || !id || !json_is_true(json_object_get(g, "attention"))) continue;
    char reasons[1024];
    gauge_reasons(json_object_get(g, "reasons"), reasons, sizeof reasons);
    st = sw_notify_gauge(ctx, nt, d->bridge, d->span, d->period, id, reasons);
  }
  json_decref(j);
  return st;
}

static void progress(sw_progress_t mode, size_t i, size_t n, const char *bridge, unsigned span,
                     const char *period) {
  if (mode == SW_PROGRESS_NONE) return;
  if (mode == SW_PROGRESS_TTY) {
    fputc('\r', stderr);
    fprintf(stderr, sw_msg("strainwatch run: [%zu/%zu] span %u, %s, %s "), i + 1, n, span, period, bridge);
  } else
    fprintf(stderr, sw_msg("strainwatch run: %zu/%zu span %u period %s, bridge %s\n"), i + 1, n, span, period,
            bridge);
}

/* Reports the span periods of archive that are due (only span only_span when not
 * 0), recording each written one; with_index: also the bridge's overview. */
static sw_status_t report_due(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_config_t *cfg,
                              const char *cfg_path, const char *archive, unsigned only_span, bool with_index,
                              run_tally_t *t, pl_summary_t *sum) {
  const char *bridge = cfg->bridge.name;
  sw_archive_t *a = NULL;
  sw_report_due_t *due = NULL;
  size_t n_due = 0;
  /* the connection stays open (holding no transaction between statements) to
   * record each report as it is written */
  sw_status_t st = sw_archive_open(ctx, archive, &a);
  sw_notifier_t nt = {&cfg->notify, a, o->out_dir, sum->notified, sum->errors, 0, 0};
  if (st == SW_OK) st = sw_archive_stale_reports(ctx, a, &due, &n_due);
  for (size_t i = 0; st == SW_OK && i < n_due; i++) {
    const sw_report_due_t *d = &due[i];
    if (only_span && d->span != only_span) continue;
    t->due++;
    progress(o->progress, i, n_due, bridge, d->span, d->period);
    sw_report_options_t ro;
    sw_report_options_init(&ro);
    ro.config_path = cfg_path, ro.archive = archive, ro.period = d->period, ro.out_dir = o->out_dir;
    ro.span = d->span, ro.index = with_index, ro.out = o->out, ro.lang = o->lang;
    /* no calibration yet: the span waits for one (not a failure) */
    bool calibrated = false;
    char cb[16], *params = NULL;
    st = sw_archive_get_calibration(ctx, a, bridge, d->span, NULL, &calibrated, cb, sizeof cb, &params);
    free(params);
    if (st) break;
    if (!calibrated) {
      t->uncalibrated++;
      json_array_append_new(sum->waiting, json_pack("{s:s, s:I, s:s}", "bridge", bridge, "span",
                                                    (json_int_t)d->span, "period", d->period));
      run_error(
          ctx, sum,
          "bridge %s, span %u, period %s: not reported: no calibrated baseline yet ('strainwatch calibrate', "
          "or assessment.baseline in the configuration); it stays due",
          bridge, d->span, d->period);
      continue;
    }
    if (o->out) fflush(o->out);
    sw_status_t rs = sw_pipeline_report(ctx, &ro, NULL);
    if (o->out) fflush(o->out);
    if (rs != SW_OK) {
      report_failure(ctx, rs, sum);
      t->failed++;
      if (!t->worst) t->worst = rs;
      run_error(ctx, sum, "bridge %s, span %u, period %s: not reported (exit %d); it stays due", bridge,
                d->span, d->period, exit_of(rs));
      continue;
    }
    st = after_report(ctx, o, &nt, d, sum);
    if (st == SW_OK) st = sw_archive_put_report(ctx, a, d);
    if (st == SW_OK) t->written++;
  }
  t->notified += nt.sent, t->notify_failed += nt.failed;
  sw_archive_close(a);
  free(due);
  return st;
}

/* Calibrates span of archive against the configuration's assessment.baseline when
 * it has none yet and a later period has passages (the baseline period is over).
 * False when the calibration failed (counted in t and logged, naming the span). */
static bool calibrate_if_due(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_config_t *cfg,
                             const char *cfg_path, const char *archive, unsigned span, long jobs,
                             run_tally_t *t, pl_summary_t *sum) {
  const char *base = cfg->assessment.baseline, *bridge = cfg->bridge.name;
  if (!base || access(archive, F_OK) != 0) return true;
  sw_archive_t *a = NULL;
  bool have = false, later = false, in_base = false;
  char cb[SW_ID_MAX], *params = NULL;
  sw_period_info_t *pi = NULL;
  size_t np = 0, ntr = 0;
  sw_time_range_t tr[SW_BASELINE_MAX_RANGES];
  sw_status_t st = sw_archive_open(ctx, archive, &a);
  if (st == SW_OK) st = sw_archive_get_calibration(ctx, a, bridge, span, base, &have, cb, sizeof cb, &params);
  if (st == SW_OK) st = sw_archive_list_periods(ctx, a, &pi, &np);
  if (st == SW_OK) st = sw_baseline_parse(ctx, base, tr, SW_BASELINE_MAX_RANGES, &ntr);
  /* due once the span has passages in the baseline and a period after all of it */
  for (size_t i = 0; st == SW_OK && i < np; i++) {
    if (pi[i].span != span) continue;
    for (size_t k = 0; k < ntr; k++)
      if (pi[i].first_start_s >= tr[k].start_s && pi[i].first_start_s < tr[k].end_s) in_base = true;
    if (ntr && pi[i].first_start_s >= tr[ntr - 1].end_s) later = true;
  }
  free(pi);
  free(params);
  sw_archive_close(a);
  sw_status_t rs = st;
  if (st == SW_OK && !have && later && in_base) {
    sw_calibrate_options_t co;
    sw_calibrate_options_init(&co);
    co.config_path = cfg_path, co.archive = archive, co.baseline = base, co.span = span, co.jobs = jobs;
    co.progress = o->progress, co.out = ctx->verbosity >= SW_NORMAL ? stderr : NULL;
    if (ctx->verbosity >= SW_NORMAL)
      fprintf(stderr, sw_msg("strainwatch run: %s span %u: calibrating against baseline %s\n"), bridge, span,
              base);
    rs = sw_pipeline_calibrate(ctx, &co, NULL);
    if (rs != SW_OK) report_failure(ctx, rs, sum);
  }
  if (rs == SW_OK) return true;
  int rc = exit_of(rs);
  t->failed++;
  if (!t->worst) t->worst = rs;
  run_error(ctx, sum, "bridge %s, span %u: calibration against %s failed (exit %d)%s%s", bridge, span, base,
            rc, st ? ": " : "", st ? ctx->msg : "");
  sw_ctx_clear(ctx);
  return false;
}

/* ---- a whole line ---- */

typedef struct unit_claim {
  const sw_line_t *line;
  char **roots; /* per bridge: the inbox folder its spans read */
  size_t unit;
} unit_claim_t;

static bool inside(const char *path, const char *root) {
  size_t n = strlen(root);
  return strncmp(path, root, n) == 0 && (path[n] == '/' || path[n] == '\0');
}

/* A record belongs to the unit of its bridge and span when it lies in that
 * bridge's inbox folder. What belongs to nobody (unreadable, a bridge or span not
 * in the line, a record outside its bridge's folder) is kept by the first unit
 * whose folder holds it, so it is rejected exactly once over the whole line. */
static sw_ingest_claim_t unit_claim(void *user, const char *path, const char *bridge, unsigned span,
                                    char *why, size_t n) {
  const unit_claim_t *c = user;
  const sw_line_t *L = c->line;
  size_t owner = L->n_units;
  for (size_t v = 0; v < L->n_units && owner == L->n_units; v++)
    if (inside(path, c->roots[L->units[v].bridge])) owner = v;
  if (!bridge) return owner == c->unit ? SW_CLAIM_TAKE : SW_CLAIM_SKIP;
  for (size_t v = 0; v < L->n_units; v++) {
    const sw_line_unit_t *u = &L->units[v];
    if (u->span != span || strcmp(L->cfg[u->bridge]->bridge.name, bridge) != 0) continue;
    if (inside(path, c->roots[u->bridge])) return v == c->unit ? SW_CLAIM_TAKE : SW_CLAIM_SKIP;
    if (owner != c->unit) return SW_CLAIM_SKIP;
    snprintf(why, n, "a record of bridge %s, span %u outside that bridge's inbox folder %s", bridge, span,
             c->roots[u->bridge]);
    return SW_CLAIM_REJECT;
  }
  if (owner != c->unit) return SW_CLAIM_SKIP;
  snprintf(why, n, "bridge '%s', span %u is not a span with sensors of line %s (%s)", bridge, span,
           L->file->name, L->source);
  return SW_CLAIM_REJECT;
}

/* One unit: ingest, calibration once the baseline is over, reports. Failures are
 * counted in t and logged naming the span; the other units go on. */
static void run_unit(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_line_t *line, char **roots, size_t u,
                     const char *adir, long jobs, bool *rejected, run_tally_t *t, pl_summary_t *sum) {
  const sw_line_unit_t *un = &line->units[u];
  const sw_config_t *cfg = line->cfg[un->bridge];
  const char *bridge = cfg->bridge.name, *cfg_path = line->config_path[un->bridge];
  char archive[4200], dir[4200];
  sw_status_t st = sw_pipeline_unit_archive(ctx, archive, sizeof archive, adir, bridge, un->span);
  if (st == SW_OK && snprintf(dir, sizeof dir, "%s/%s", adir, bridge) >= (int)sizeof dir)
    st = sw_fail(ctx, SW_ECANTCREAT, "%.80s...: path too long", adir);
  if (st == SW_OK) st = sw_mkdir_p(ctx, dir);
  /* one run at a time on an archive: another on this span stops it here */
  sw_lock_t lock = {-1};
  char lock_path[4300];
  snprintf(lock_path, sizeof lock_path, "%s.run-lock", archive);
  if (st == SW_OK) st = sw_lock_take(ctx, lock_path, archive, &lock);
  /* 1. what is new in the bridge's inbox folder */
  if (st == SW_OK && access(roots[un->bridge], R_OK | X_OK) == 0) {
    unit_claim_t c = {line, roots, u};
    sw_ingest_filter_t f = {unit_claim, &c};
    sw_ingest_stats_t stats;
    const char *paths[1] = {roots[un->bridge]};
    sw_ingest_options_t io;
    sw_ingest_options_init(&io);
    io.config = cfg, io.archive = archive, io.paths = paths, io.n_paths = 1, io.jobs = jobs, io.filter = &f;
    pl_ingest_mark_t mark;
    st = pl_ingest_mark(ctx, archive, &mark);
    if (st == SW_OK) st = sw_pipeline_ingest(ctx, &io, &stats);
    if (st == SW_OK) st = pl_ingest_since(ctx, archive, bridge, &mark, &stats, sum);
    pl_ingest_mark_free(&mark);
    if (st == SW_OK && stats.rejected) *rejected = true;
    if (st == SW_OK && ctx->verbosity >= SW_NORMAL)
      fprintf(stderr, sw_msg("strainwatch run: %s span %u: ingested=%zu duplicates=%zu rejected=%zu\n"),
              bridge, un->span, stats.ingested, stats.duplicates, stats.rejected);
  } else if (st == SW_OK) {
    sw_log(ctx, SW_LOG_INFO, "bridge %s: no inbox folder %s yet", bridge, roots[un->bridge]);
  }
  /* 2. the baseline's calibration, once a later period has passages */
  if (st == SW_OK && !calibrate_if_due(ctx, o, cfg, cfg_path, archive, un->span, jobs, t, sum)) {
    sw_lock_release(&lock);
    return;
  }
  /* 3. the reports of the periods that changed; the overviews come from 'index' */
  if (st == SW_OK && access(archive, F_OK) == 0)
    st = report_due(ctx, o, cfg, cfg_path, archive, un->span, false, t, sum);
  if (st != SW_OK) {
    t->failed++;
    if (!t->worst) t->worst = st;
    run_error(ctx, sum, "bridge %s, span %u: %s", bridge, un->span, ctx->msg);
    sw_ctx_clear(ctx);
  }
  sw_lock_release(&lock);
}

static sw_status_t run_line(sw_ctx_t *ctx, const sw_run_options_t *o, run_tally_t *result,
                            pl_summary_t *sum) {
  const char *adir = o->archive, *inbox = o->inbox, *out = o->out_dir;
  const sw_shard_t *sh = &o->shard;
  bool sharded = o->sharded;
  long jobs = o->jobs;
  sw_line_t *line = NULL;
  sw_status_t st = sw_line_load_file(ctx, o->line_path, &line);
  if (st) return st;
  snprintf(sum->name, sizeof sum->name, "%s", line->file->name);
  unsigned nb = line->file->bridges_count;
  char **roots = sw_calloc(ctx, nb, sizeof *roots);
  for (unsigned b = 0; roots && b < nb; b++) {
    const char *sub = line->file->bridges[b].inbox;
    size_t need = strlen(inbox) + (sub ? strlen(sub) : 0) + 2;
    roots[b] = sw_calloc(ctx, need, 1);
    if (!roots[b]) break;
    if (sub)
      snprintf(roots[b], need, "%s/%s", inbox, sub);
    else
      snprintf(roots[b], need, "%s", inbox);
  }
  bool ok = roots && (nb == 0 || roots[nb - 1]);
  if (ok) st = sw_mkdir_p(ctx, adir);
  size_t mine = 0;
  for (size_t u = 0; u < line->n_units; u++)
    mine += sw_shard_has(sh, u);
  if (ok && st == SW_OK && ctx->verbosity >= SW_NORMAL)
    fprintf(stderr, sw_msg("strainwatch run: line %s, shard %u/%u: %zu of %zu span(s), %ld thread(s)\n"),
            line->file->name, sh->index + 1, sh->count, mine, line->n_units, jobs);
  run_tally_t t = {0};
  bool rejected = false;
  for (size_t u = 0; ok && st == SW_OK && u < line->n_units; u++) {
    if (!sw_shard_has(sh, u)) continue;
    run_tally_t tu = {0};
    run_unit(ctx, o, line, roots, u, adir, jobs, &rejected, &tu, sum);
    if (tu.failed) {
      const sw_line_unit_t *un = &line->units[u];
      fprintf(stderr,
              sharded
                  ? sw_msg("strainwatch run: FAILED bridge %s span %u (exit %d): rerun with --shard %u/%u\n")
                  : sw_msg("strainwatch run: FAILED bridge %s span %u (exit %d): rerun with --shard %u/%u or "
                           "without --shard\n"),
              line->cfg[un->bridge]->bridge.name, un->span, exit_of(tu.worst), sh->index + 1, sh->count);
    }
    t.due += tu.due, t.written += tu.written, t.failed += tu.failed, t.uncalibrated += tu.uncalibrated;
    t.notified += tu.notified, t.notify_failed += tu.notify_failed;
    if (!t.worst) t.worst = tu.worst;
  }
  if (!ok) st = SW_ENOMEM;
  /* one process doing the whole line builds the overviews itself */
  if (st == SW_OK && !sharded) st = sw_pipeline_line_index(ctx, line, adir, out, o->lang, o->out);
  for (unsigned b = 0; roots && b < nb; b++)
    free(roots[b]);
  free(roots);
  sw_line_destroy(line);
  t.rejected = rejected;
  *result = t;
  if (st != SW_OK) return st;
  if (ctx->verbosity >= SW_NORMAL)
    fprintf(
        stderr,
        sw_msg("strainwatch run: %zu span period(s) due, %zu reported, %zu waiting for a calibration, %zu "
               "failed%s\n"),
        t.due, t.written, t.uncalibrated, t.failed,
        rejected ? sw_msg("; some records were rejected (see above)") : "");
  return SW_OK;
}

static sw_status_t run_bridge(sw_ctx_t *ctx, const sw_run_options_t *o, run_tally_t *result,
                              pl_summary_t *sum) {
  const char *cfg_path = o->config_path, *archive = o->archive;
  long jobs = o->jobs;
  sw_ingest_options_t io;
  sw_ingest_options_init(&io);
  io.archive = archive, io.paths = &o->inbox, io.n_paths = 1;
  if (jobs) io.jobs = jobs;
  sw_ingest_stats_t stats;
  sw_config_t *cfg = NULL;
  pl_ingest_mark_t mark;
  sw_status_t st = sw_pipeline_load_config(ctx, cfg_path, &cfg);
  if (st == SW_OK) snprintf(sum->name, sizeof sum->name, "%s", cfg->bridge.name);
  io.config = cfg;
  if (st == SW_OK) st = pl_ingest_mark(ctx, archive, &mark);
  if (st == SW_OK) st = sw_pipeline_ingest(ctx, &io, &stats);
  if (st == SW_OK) st = pl_ingest_since(ctx, archive, cfg->bridge.name, &mark, &stats, sum);
  pl_ingest_mark_free(&mark);
  if (st != SW_OK) {
    sw_config_destroy(cfg);
    return st;
  }
  /* run's stdout carries the paths of the reports only: ingest's line goes to stderr */
  fprintf(stderr, "ingested=%zu duplicates=%zu rejected=%zu skipped=%zu\n", stats.ingested, stats.duplicates,
          stats.rejected, stats.skipped);
  bool rejected = stats.rejected != 0;
  run_tally_t t = {0};
  long cal_jobs = jobs ? jobs : sysconf(_SC_NPROCESSORS_ONLN);
  for (unsigned s = 1; st == SW_OK && s <= cfg->bridge.spans_count; s++)
    if (sw_config_span_sensed(cfg, s))
      calibrate_if_due(ctx, o, cfg, cfg_path, archive, s, cal_jobs < 1 ? 1 : cal_jobs, &t, sum);
  if (st == SW_OK) st = report_due(ctx, o, cfg, cfg_path, archive, 0, true, &t, sum);
  sw_config_destroy(cfg);
  if (o->progress == SW_PROGRESS_TTY && t.due) fputc('\n', stderr);
  t.rejected = rejected;
  *result = t;
  if (st) return st;
  if (ctx->verbosity >= SW_NORMAL)
    fprintf(stderr, sw_msg("strainwatch run: %zu span period(s) due, %zu reported, %zu not%s\n"), t.due,
            t.written, t.failed + t.uncalibrated,
            rejected ? sw_msg("; some records were rejected (see above)") : "");
  return SW_OK;
}

/* The night's summary written, with the failure that stopped the run among its
 * errors; that failure stays the run's status (a summary that cannot be written is
 * one when the run went well). */
static sw_status_t summary_done(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_run_result_t *r,
                                pl_summary_t *sum, sw_status_t st) {
  if (st != SW_OK) pl_summary_error(sum, ctx->msg[0] ? ctx->msg : sw_status_text(st));
  sw_ctx_t c;
  sw_ctx_init(&c);
  c.verbosity = ctx->verbosity, c.log = ctx->log;
  sw_status_t ws = pl_summary_write(&c, o, r, sum);
  pl_summary_free(sum);
  if (ws != SW_OK && st == SW_OK) return sw_fail(ctx, ws, "%s", c.msg);
  if (ws != SW_OK) sw_log(ctx, SW_LOG_ERROR, "%s", c.msg);
  return st;
}

void sw_run_options_init(sw_run_options_t *o) {
  memset(o, 0, sizeof *o);
  o->shard = (sw_shard_t){0, 1};
}

sw_status_t sw_pipeline_run(sw_ctx_t *ctx, const sw_run_options_t *o, sw_run_result_t *result) {
  sw_run_result_t dummy;
  if (!result) result = &dummy;
  memset(result, 0, sizeof *result);
  if (access(o->inbox, R_OK) != 0) return sw_fail(ctx, SW_ENOINPUT, "%s: the inbox cannot be read", o->inbox);
  pl_summary_t sum;
  sw_status_t st = pl_summary_init(ctx, &sum);
  if (st) return st;
  if (o->line_path) {
    st = run_line(ctx, o, result, &sum);
    return summary_done(ctx, o, result, &sum, st);
  }
  /* one bridge, one archive, one run at a time on it */
  sw_lock_t lock = {-1};
  char lock_path[4200];
  if (snprintf(lock_path, sizeof lock_path, "%s.run-lock", o->archive) >= (int)sizeof lock_path) {
    pl_summary_free(&sum);
    return sw_fail(ctx, SW_EUSAGE, "-a %.80s...: path too long", o->archive);
  }
  st = sw_lock_take(ctx, lock_path, o->archive, &lock);
  if (st != SW_OK) {
    pl_summary_free(&sum);
    return st;
  }
  st = run_bridge(ctx, o, result, &sum);
  st = summary_done(ctx, o, result, &sum, st);
  sw_lock_release(&lock);
  return st;
}
