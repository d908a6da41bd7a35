/* The night's summary of run (issue 24): what was ingested (files, passages per
 * span and period), rejected (with the reasons), assessed, changed, notified, what
 * waits for a calibration and the errors, written as JSON into the output folder
 * (README, "The night's summary"). Deterministic apart from "generated"
 * (SOURCE_DATE_EPOCH when set). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pipeline-private.h"

/* the version of the summary's keys */
#define PL_SUMMARY_SCHEMA 1

sw_status_t pl_summary_init(sw_ctx_t *ctx, pl_summary_t *s) {
  memset(s, 0, sizeof *s);
  s->root = json_object();
  s->spans = json_array(), s->rejected = json_array(), s->assessed = json_array(), s->changed = json_array();
  s->notified = json_array(), s->waiting = json_array(), s->errors = json_array();
  if (!s->root || !s->spans || !s->rejected || !s->assessed || !s->changed || !s->notified || !s->waiting ||
      !s->errors) {
    pl_summary_free(s);
    return sw_fail(ctx, SW_ENOMEM, "out of memory");
  }
  return SW_OK;
}

void pl_summary_free(pl_summary_t *s) {
  json_decref(s->root), json_decref(s->spans), json_decref(s->rejected), json_decref(s->assessed);
  json_decref(s->changed), json_decref(s->notified), json_decref(s->waiting), json_decref(s->errors);
  memset(s, 0, sizeof *s);
}

json_t *pl_json_text(const char *s) {
  json_t *j = json_string(s ? s : "");
  if (j) return j;
  /* not UTF-8 (a file name in another encoding): each byte outside ASCII as '?' */
  char *c = strdup(s);
  if (!c) return NULL;
  for (unsigned char *p = (unsigned char *)c; *p; p++)
    if (*p >= 0x80) *p = '?';
  j = json_string(c);
  free(c);
  return j;
}

void pl_summary_error(pl_summary_t *s, const char *msg) {
  if (s && s->errors) json_array_append_new(s->errors, pl_json_text(msg));
}

/* ---- what an ingest added: the archive before and after ---- */

sw_status_t pl_ingest_mark(sw_ctx_t *ctx, const char *archive, pl_ingest_mark_t *m) {
  memset(m, 0, sizeof *m);
  if (access(archive, F_OK) != 0) return SW_OK; /* a new archive: everything is new */
  sw_archive_t *a = NULL;
  char **p = NULL, **r = NULL;
  size_t n = 0;
  sw_status_t st = sw_archive_open(ctx, archive, &a);
  if (st == SW_OK) st = sw_archive_list_periods(ctx, a, &m->periods, &m->n_periods);
  if (st == SW_OK) st = sw_archive_rejections_after(ctx, a, -1, &m->last_rejection, &p, &r, &n);
  sw_archive_close(a);
  return st;
}

void pl_ingest_mark_free(pl_ingest_mark_t *m) {
  free(m->periods);
  memset(m, 0, sizeof *m);
}

static long long passages_at(const pl_ingest_mark_t *m, unsigned span, const char *period) {
  for (size_t i = 0; i < m->n_periods; i++)
    if (m->periods[i].span == span && strcmp(m->periods[i].id, period) == 0) return m->periods[i].passages;
  return 0;
}

sw_status_t pl_ingest_since(sw_ctx_t *ctx, const char *archive, const char *bridge, const pl_ingest_mark_t *m,
                            const sw_ingest_stats_t *stats, pl_summary_t *s) {
  s->files += stats->files, s->passages += stats->ingested, s->duplicates += stats->duplicates;
  s->n_rejected += stats->rejected, s->skipped += stats->skipped;
  if (access(archive, F_OK) != 0) return SW_OK;
  sw_archive_t *a = NULL;
  sw_period_info_t *pi = NULL;
  size_t np = 0, nr = 0;
  char **paths = NULL, **reasons = NULL;
  long long last = 0;
  sw_status_t st = sw_archive_open(ctx, archive, &a);
  if (st == SW_OK) st = sw_archive_list_periods(ctx, a, &pi, &np);
  if (st == SW_OK) st = sw_archive_rejections_after(ctx, a, m->last_rejection, &last, &paths, &reasons, &nr);
  sw_archive_close(a);
  for (size_t i = 0; st == SW_OK && i < np; i++) {
    long long added = pi[i].passages - passages_at(m, pi[i].span, pi[i].id);
    if (added > 0)
      json_array_append_new(s->spans, json_pack("{s:s, s:I, s:s, s:I}", "bridge", bridge, "span",
                                                (json_int_t)pi[i].span, "period", pi[i].id, "passages",
                                                (json_int_t)added));
  }
  for (size_t i = 0; st == SW_OK && i < nr; i++)
    json_array_append_new(s->rejected, json_pack("{s:s, s:o, s:o}", "bridge", bridge, "path",
                                                 pl_json_text(paths[i]), "reason", pl_json_text(reasons[i])));
  free(pi);
  sw_archive_free_strings(paths, nr);
  sw_archive_free_strings(reasons, nr);
  return st;
}

/* ---- the file ---- */

/* The summary's object: the run's facts, then the lists in the order of the night. */
static json_t *summary_json(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_run_result_t *r,
                            pl_summary_t *s) {
  const char *name = s->name[0] ? s->name : NULL;
  char gen[64];
  if (sw_pipeline_generated_time(ctx, gen, sizeof gen) != SW_OK) return NULL;
  json_t *j = s->root;
  json_object_set_new(j, "schema", json_integer(PL_SUMMARY_SCHEMA));
  json_object_set_new(j, "program_version", json_string(sw_version()));
  json_object_set_new(j, "generated", json_string(gen));
  json_object_set_new(j, o->line_path ? "line" : "bridge", name ? json_string(name) : json_null());
  if (o->line_path) {
    char sh[32];
    snprintf(sh, sizeof sh, "%u/%u", o->shard.index + 1, o->shard.count);
    json_object_set_new(j, "shard", json_string(sh));
  }
  json_object_set_new(j, "archive", pl_json_text(o->archive));
  json_object_set_new(j, "inbox", pl_json_text(o->inbox));
  json_object_set_new(j, "output", pl_json_text(o->out_dir));
  json_t *ing = json_pack("{s:I, s:I, s:I, s:I, s:I}", "files", (json_int_t)s->files, "passages",
                          (json_int_t)s->passages, "duplicates", (json_int_t)s->duplicates, "rejected",
                          (json_int_t)s->n_rejected, "skipped", (json_int_t)s->skipped);
  if (ing) json_object_set(ing, "spans", s->spans);
  json_object_set_new(j, "ingested", ing);
  json_object_set(j, "rejected", s->rejected);
  json_object_set(j, "assessed", s->assessed);
  json_object_set(j, "changed", s->changed);
  json_object_set(j, "notified", s->notified);
  json_object_set(j, "waiting", s->waiting);
  json_object_set_new(j, "reports",
                      json_pack("{s:I, s:I, s:I, s:I}", "due", (json_int_t)r->due, "written",
                                (json_int_t)r->written, "failed", (json_int_t)r->failed, "uncalibrated",
                                (json_int_t)r->uncalibrated));
  json_object_set_new(
      j, "notifications",
      json_pack("{s:I, s:I}", "sent", (json_int_t)r->notified, "failed", (json_int_t)r->notify_failed));
  json_object_set(j, "errors", s->errors);
  return j;
}

sw_status_t pl_summary_path(sw_ctx_t *ctx, const sw_run_options_t *o, char *buf, size_t n) {
  int k;
  if (o->summary_path)
    k = snprintf(buf, n, "%s", o->summary_path);
  else if (o->line_path && o->sharded)
    k = snprintf(buf, n, "%s/run-summary-%u-of-%u.json", o->out_dir, o->shard.index + 1, o->shard.count);
  else
    k = snprintf(buf, n, "%s/run-summary.json", o->out_dir);
  if (k < 0 || (size_t)k >= n) return sw_fail(ctx, SW_ECANTCREAT, "%.80s...: path too long", o->out_dir);
  return SW_OK;
}

sw_status_t pl_summary_write(sw_ctx_t *ctx, const sw_run_options_t *o, const sw_run_result_t *r,
                             pl_summary_t *s) {
  char path[4200];
  sw_status_t st = pl_summary_path(ctx, o, path, sizeof path);
  if (st == SW_OK && !o->summary_path) st = sw_mkdir_p(ctx, o->out_dir);
  if (st) return st;
  json_t *j = summary_json(ctx, o, r, s);
  if (!j) return ctx->status ? ctx->status : sw_fail(ctx, SW_ENOMEM, "out of memory");
  sw_file_tmp_t f = {0};
  st = sw_file_tmp_open(ctx, path, &f);
  if (st == SW_OK &&
      (json_dumpf(j, f.f, JSON_INDENT(2) | JSON_REAL_PRECISION(15)) != 0 || fputc('\n', f.f) == EOF))
    st = sw_fail(ctx, SW_EIO, "%s: cannot write", path);
  if (st == SW_OK) st = sw_file_tmp_commit(ctx, &f);
  sw_file_tmp_abort(&f);
  return st;
}
