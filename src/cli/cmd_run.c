/* strainwatch run: the nightly job. Ingests what is new in the inbox, then reports
 * every span period that received passages since its last report (the archive's
 * reports table says which: a run killed at any point leaves them due, and the
 * rerun writes them), printing the paths written on stdout and a summary line.
 *
 * With --line the work is a railway line of several bridges, split into units of
 * one span each with an archive of its own (ARCHIVE_DIR/<bridge>/span-<n>.sqlite):
 * ingest of that span's records, calibration against the configured baseline once
 * it is over, reports of the periods that changed. --shard I/N (or a Slurm array
 * task's environment) does a deterministic share of the units, so tasks on many
 * nodes never write the same file; 'strainwatch index' then builds the overviews. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

/* How the reports of one archive went. */
typedef struct run_tally {
  size_t due, written, failed, uncalibrated;
  int worst; /* the exit code of a failure (not 0 or 1), else 0 */
} run_tally_t;

static void progress(cli_globals_t *g, size_t i, size_t n, const char *bridge, unsigned span, const char *period) {
  bool tty = g->progress == CLI_PROGRESS_ALWAYS || (g->progress == CLI_PROGRESS_AUTO && isatty(2));
  if (g->ctx.verbosity < SW_NORMAL || g->progress == CLI_PROGRESS_NEVER) return;
  if (tty)
    fprintf(stderr, "\rstrainwatch run: [%zu/%zu] span %u, %s, %s ", i + 1, n, span, period, bridge);
  else
    fprintf(stderr, "strainwatch run: %zu/%zu span %u period %s, bridge %s\n", i + 1, n, span, period, bridge);
}

/* Reports the span periods of archive that are due (only span only_span when not
 * 0), recording each written one. extra: report options added (NULL-terminated). */
static sw_status_t report_due(cli_globals_t *g, const char *cfg_path, const char *bridge, const char *archive,
                              const char *out, unsigned only_span, char *const *extra, run_tally_t *t) {
  sw_archive_t *a = NULL;
  sw_report_due_t *due = NULL;
  size_t n_due = 0;
  /* the connection stays open (holding no transaction between statements) to
   * record each report as it is written */
  sw_status_t st = sw_archive_open(&g->ctx, archive, &a);
  if (st == SW_OK) st = sw_archive_stale_reports(&g->ctx, a, &due, &n_due);
  for (size_t i = 0; st == SW_OK && i < n_due; i++) {
    const sw_report_due_t *d = &due[i];
    if (only_span && d->span != only_span) continue;
    t->due++;
    progress(g, i, n_due, bridge, d->span, d->period);
    char span_s[16];
    snprintf(span_s, sizeof span_s, "%u", d->span);
    char *rep[24] = {"report", "-a", (char *)archive, "--period", (char *)d->period, "-o", (char *)out,
                     "--span", span_s, NULL};
    int k = 9;
    if (cfg_path) rep[k++] = "-c", rep[k++] = (char *)cfg_path;
    for (size_t e = 0; extra && extra[e] && k < 23; e++) rep[k++] = extra[e];
    rep[k] = NULL;
    /* no calibration yet: the span waits for one (not a failure) */
    bool calibrated = false;
    char cb[16], *params = NULL;
    st = sw_archive_get_calibration(&g->ctx, a, bridge, d->span, NULL, &calibrated, cb, sizeof cb, &params);
    free(params);
    if (st) break;
    if (!calibrated) {
      t->uncalibrated++;
      sw_log(&g->ctx, SW_LOG_ERROR,
             "bridge %s, span %u, period %s: not reported: no calibrated baseline yet ('strainwatch calibrate', "
             "or assessment.baseline in the configuration); it stays due",
             bridge, d->span, d->period);
      continue;
    }
    int rc = cli_run_command(g, cli_cmd_report, rep, 1);
    if (rc != 0) {
      t->failed++;
      if (!t->worst) t->worst = rc == 1 ? 70 : rc;
      sw_log(&g->ctx, SW_LOG_ERROR, "bridge %s, span %u, period %s: not reported (exit %d); it stays due", bridge,
             d->span, d->period, rc);
      continue;
    }
    st = sw_archive_put_report(&g->ctx, a, d);
    if (st == SW_OK) t->written++;
  }
  sw_archive_close(a);
  free(due);
  return st;
}

static int exit_code(const run_tally_t *t, bool rejected) {
  if (t->worst) return t->worst;
  return t->failed || t->uncalibrated || rejected ? 1 : 0;
}

/* Calibrates span of archive against the configuration's assessment.baseline when
 * it has none yet and a later period has passages (the baseline period is over).
 * False when the calibration failed (counted in t and logged, naming the span). */
static bool calibrate_if_due(cli_globals_t *g, const sw_config_t *cfg, const char *cfg_path, const char *archive,
                             unsigned span, long jobs, run_tally_t *t) {
  const char *base = cfg->assessment.baseline, *bridge = cfg->bridge.name;
  if (!base || access(archive, F_OK) != 0) return true;
  sw_archive_t *a = NULL;
  bool have = false, later = false, in_base = false;
  char cb[16], *params = NULL;
  sw_period_info_t *pi = NULL;
  size_t np = 0;
  long long b0, b1;
  sw_period_unit_t pu;
  sw_status_t st = sw_archive_open(&g->ctx, archive, &a);
  if (st == SW_OK) st = sw_archive_get_calibration(&g->ctx, a, bridge, span, base, &have, cb, sizeof cb, &params);
  if (st == SW_OK) st = sw_archive_list_periods(&g->ctx, a, &pi, &np);
  if (st == SW_OK) st = sw_period_parse(&g->ctx, base, &b0, &b1, &pu);
  for (size_t i = 0; st == SW_OK && i < np; i++) {
    if (pi[i].span != span) continue;
    if (strcmp(pi[i].id, base) == 0) in_base = true;
    if (pi[i].first_start_s >= b1) later = true;
  }
  free(pi);
  free(params);
  sw_archive_close(a);
  int rc = st == SW_OK ? 0 : sw_status_exit_code(st);
  if (st == SW_OK && !have && later && in_base) {
    char span_s[16], jobs_s[16];
    snprintf(span_s, sizeof span_s, "%u", span);
    snprintf(jobs_s, sizeof jobs_s, "%ld", jobs);
    char *cal[14] = {"calibrate", "-a", (char *)archive, "--baseline", (char *)base, "--span", span_s,
                     "--jobs", jobs_s, NULL};
    if (cfg_path) cal[9] = "-c", cal[10] = (char *)cfg_path, cal[11] = NULL;
    if (g->ctx.verbosity >= SW_NORMAL)
      fprintf(stderr, "strainwatch run: %s span %u: calibrating against baseline %s\n", bridge, span, base);
    rc = cli_run_command(g, cli_cmd_calibrate, cal, g->ctx.verbosity >= SW_NORMAL ? 2 : -1);
  }
  if (rc == 0) return true;
  t->failed++;
  if (!t->worst) t->worst = rc == 1 ? 70 : rc;
  sw_log(&g->ctx, SW_LOG_ERROR, "bridge %s, span %u: calibration against %s failed (exit %d)%s%s", bridge, span, base,
         rc, st ? ": " : "", st ? g->ctx.msg : "");
  sw_ctx_clear(&g->ctx);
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
static sw_ingest_claim_t unit_claim(void *user, const char *path, const char *bridge, unsigned span, char *why,
                                    size_t n) {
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
  snprintf(why, n, "bridge '%s', span %u is not a span with sensors of line %s (%s)", bridge, span, L->file->name,
           L->source);
  return SW_CLAIM_REJECT;
}

/* One unit: ingest, calibration once the baseline is over, reports. Failures are
 * counted in t and logged naming the span; the other units go on. */
static void run_unit(cli_globals_t *g, const sw_line_t *line, char **roots, size_t u, const char *adir,
                     const char *out, long jobs, bool *rejected, run_tally_t *t) {
  const sw_line_unit_t *un = &line->units[u];
  const sw_config_t *cfg = line->cfg[un->bridge];
  const char *bridge = cfg->bridge.name, *cfg_path = line->config_path[un->bridge];
  char archive[4200], dir[4200];
  sw_status_t st = cli_unit_archive(&g->ctx, archive, sizeof archive, adir, bridge, un->span);
  if (st == SW_OK && snprintf(dir, sizeof dir, "%s/%s", adir, bridge) >= (int)sizeof dir)
    st = sw_fail(&g->ctx, SW_ECANTCREAT, "%.80s...: path too long", adir);
  if (st == SW_OK) st = sw_mkdir_p(&g->ctx, dir);
  /* one run at a time on an archive: another on this span stops it here */
  sw_lock_t lock = {-1};
  char lock_path[4300];
  snprintf(lock_path, sizeof lock_path, "%s.run-lock", archive);
  if (st == SW_OK) st = sw_lock_take(&g->ctx, lock_path, archive, &lock);
  /* 1. what is new in the bridge's inbox folder */
  if (st == SW_OK && access(roots[un->bridge], R_OK | X_OK) == 0) {
    unit_claim_t c = {line, roots, u};
    sw_ingest_filter_t f = {unit_claim, &c};
    sw_ingest_stats_t stats;
    const char *paths[1] = {roots[un->bridge]};
    st = cli_ingest(g, cfg, archive, paths, 1, jobs, &f, &stats);
    if (st == SW_OK && stats.rejected) *rejected = true;
    if (st == SW_OK && g->ctx.verbosity >= SW_NORMAL)
      fprintf(stderr, "strainwatch run: %s span %u: ingested=%zu duplicates=%zu rejected=%zu\n", bridge, un->span,
              stats.ingested, stats.duplicates, stats.rejected);
  } else if (st == SW_OK) {
    sw_log(&g->ctx, SW_LOG_INFO, "bridge %s: no inbox folder %s yet", bridge, roots[un->bridge]);
  }
  /* 2. the baseline's calibration, once a later period has passages */
  if (st == SW_OK && !calibrate_if_due(g, cfg, cfg_path, archive, un->span, jobs, t)) {
    sw_lock_release(&lock);
    return;
  }
  /* 3. the reports of the periods that changed; the overviews come from 'index' */
  char threads[16];
  snprintf(threads, sizeof threads, "%ld", jobs);
  char *extra[] = {"--no-index", "--render-threads", threads, NULL};
  if (st == SW_OK && access(archive, F_OK) == 0)
    st = report_due(g, cfg_path, bridge, archive, out, un->span, extra, t);
  if (st != SW_OK) {
    t->failed++;
    if (!t->worst) t->worst = sw_status_exit_code(st);
    sw_log(&g->ctx, SW_LOG_ERROR, "bridge %s, span %u: %s", bridge, un->span, g->ctx.msg);
    sw_ctx_clear(&g->ctx);
  }
  sw_lock_release(&lock);
}

static int run_line(cli_globals_t *g, const char *line_path, const char *adir, const char *inbox, const char *out,
                    const sw_shard_t *sh, bool sharded, long jobs) {
  sw_line_t *line = NULL;
  sw_status_t st = sw_line_load_file(&g->ctx, line_path, &line);
  if (st) return cli_fail(g, st);
  unsigned nb = line->file->bridges_count;
  char **roots = sw_calloc(&g->ctx, nb, sizeof *roots);
  for (unsigned b = 0; roots && b < nb; b++) {
    const char *sub = line->file->bridges[b].inbox;
    size_t need = strlen(inbox) + (sub ? strlen(sub) : 0) + 2;
    roots[b] = sw_calloc(&g->ctx, need, 1);
    if (!roots[b]) break;
    if (sub)
      snprintf(roots[b], need, "%s/%s", inbox, sub);
    else
      snprintf(roots[b], need, "%s", inbox);
  }
  bool ok = roots && (nb == 0 || roots[nb - 1]);
  if (ok) st = sw_mkdir_p(&g->ctx, adir);
  size_t mine = 0;
  for (size_t u = 0; u < line->n_units; u++) mine += sw_shard_has(sh, u);
  if (ok && st == SW_OK && g->ctx.verbosity >= SW_NORMAL)
    fprintf(stderr, "strainwatch run: line %s, shard %u/%u: %zu of %zu span(s), %ld thread(s)\n", line->file->name,
            sh->index + 1, sh->count, mine, line->n_units, jobs);
  run_tally_t t = {0};
  bool rejected = false;
  for (size_t u = 0; ok && st == SW_OK && u < line->n_units; u++) {
    if (!sw_shard_has(sh, u)) continue;
    run_tally_t tu = {0};
    run_unit(g, line, roots, u, adir, out, jobs, &rejected, &tu);
    if (tu.failed) {
      const sw_line_unit_t *un = &line->units[u];
      fprintf(stderr, "strainwatch run: FAILED bridge %s span %u (exit %d): rerun with --shard %u/%u%s\n",
              line->cfg[un->bridge]->bridge.name, un->span, tu.worst, sh->index + 1, sh->count,
              sharded ? "" : " or without --shard");
    }
    t.due += tu.due, t.written += tu.written, t.failed += tu.failed, t.uncalibrated += tu.uncalibrated;
    if (!t.worst) t.worst = tu.worst;
  }
  if (!ok) st = SW_ENOMEM;
  /* one process doing the whole line builds the overviews itself */
  if (st == SW_OK && !sharded) st = cli_line_index(g, line, adir, out);
  for (unsigned b = 0; roots && b < nb; b++) free(roots[b]);
  free(roots);
  sw_line_destroy(line);
  if (st != SW_OK) return cli_fail(g, st);
  if (g->ctx.verbosity >= SW_NORMAL)
    fprintf(stderr, "strainwatch run: %zu span period(s) due, %zu reported, %zu waiting for a calibration, %zu failed%s\n",
            t.due, t.written, t.uncalibrated, t.failed, rejected ? "; some records were rejected (see above)" : "");
  return exit_code(&t, rejected);
}

static int run_bridge(cli_globals_t *g, const char *cfg_path, const char *archive, const char *inbox, const char *out,
                      long jobs);

int cli_cmd_run(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"inbox", required_argument, NULL, 'i'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"line", required_argument, NULL, 'l'},
                                       {"shard", required_argument, NULL, 's'},
                                       {"jobs", required_argument, NULL, 'j'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL, *inbox = NULL, *out = NULL, *line_path = NULL;
  const char *shard_s = NULL;
  long jobs = 0;
  char *end;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:o:l:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'i': inbox = optarg; break;
    case 'o': out = optarg; break;
    case 'l': line_path = optarg; break;
    case 's': shard_s = optarg; break;
    case 'j':
      jobs = strtol(optarg, &end, 10);
      if (end == optarg || *end || jobs < 1 || jobs > 64)
        return cli_usage_error(g, "run", "--jobs %s: expected 1 to 64 threads", optarg);
      break;
    case 'h':
      printf("usage: strainwatch run [-c CONFIG] -a ARCHIVE --inbox DIR -o DIR [--jobs N]\n"
             "       strainwatch run --line LINE -a ARCHIVE_DIR --inbox DIR -o DIR [--shard I/N] [--jobs N]\n"
             "       (-c, -a, -o, -l are also --config, --archive, --output, --line)\n"
             "The nightly job: ingests the records in the inbox that the archive does not have\n"
             "yet (by content), then assesses and reports every span period that received\n"
             "passages since its last report, into DIR as 'report' does. Spans without a\n"
             "calibrated baseline are named and left due. Prints the paths written on stdout\n"
             "and a summary line on stderr; a second run with nothing new writes nothing. A run\n"
             "killed at any point is completed by the next.\n"
             "--line: a railway line (a file listing the bridges' configurations); every span\n"
             "has its own archive ARCHIVE_DIR/<bridge>/span-<n>.sqlite, is calibrated against\n"
             "the configuration's assessment.baseline once a later period has passages, and is\n"
             "reported; then the overviews DIR/<bridge>/index.* and DIR/index.* are built.\n"
             "--shard I/N: only the I-th of N shares of the spans (round robin in line order),\n"
             "no overviews (run 'strainwatch index' after all shards). Inside a Slurm array job\n"
             "the share comes from SLURM_ARRAY_TASK_ID/_COUNT/_MIN/_MAX when --shard is not given.\n"
             "--jobs: threads for ingest, calibration and rendering (default: SLURM_CPUS_PER_TASK\n"
             "in a Slurm job, 1 in a shard, else the machine's cores).\n"
             "Exit 0: all reported; 1: records were rejected or spans wait for a calibration;\n"
             "another code: a span failed (named on stderr with the shard to rerun).\n");
      return 0;
    case ':': return cli_usage_error(g, "run", "option '%s' needs a value", argv[optind - 1]);
    default: return cli_usage_error(g, "run", "unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind < argc) return cli_usage_error(g, "run", "unexpected argument '%s'", argv[optind]);
  if (!archive) return cli_usage_error(g, "run", line_path ? "-a ARCHIVE_DIR is required" : "-a ARCHIVE is required");
  if (!inbox) return cli_usage_error(g, "run", "--inbox DIR is required");
  if (!out) return cli_usage_error(g, "run", "-o DIR is required");
  if (line_path && cfg_path)
    return cli_usage_error(g, "run", "--line and -c: give one (the line file names each bridge's configuration)");
  if (!line_path && shard_s)
    return cli_usage_error(g, "run", "--shard needs --line (each span then has an archive of its own)");
  if (access(inbox, R_OK) != 0)
    return cli_fail(g, sw_fail(&g->ctx, SW_ENOINPUT, "%s: the inbox cannot be read", inbox));

  if (line_path) {
    sw_shard_t sh = {0, 1};
    bool sharded = false;
    sw_status_t st = SW_OK;
    if (shard_s) {
      st = sw_shard_parse(&g->ctx, shard_s, &sh);
      sharded = true;
    } else {
      st = sw_shard_from_env(&g->ctx, &sh, &sharded);
    }
    if (st) return cli_usage_error(g, "run", "%s", g->ctx.msg);
    if (!jobs) {
      const char *cpt = getenv("SLURM_CPUS_PER_TASK");
      long v = cpt ? strtol(cpt, &end, 10) : 0;
      jobs = cpt && *end == '\0' && v >= 1 && v <= 64 ? v : sharded ? 1 : sysconf(_SC_NPROCESSORS_ONLN);
      if (jobs < 1) jobs = 1;
      if (jobs > 64) jobs = 64;
    }
    return run_line(g, line_path, archive, inbox, out, &sh, sharded, jobs);
  }

  /* one bridge, one archive, one run at a time on it */
  sw_lock_t lock = {-1};
  char lock_path[4200];
  if (snprintf(lock_path, sizeof lock_path, "%s.run-lock", archive) >= (int)sizeof lock_path)
    return cli_usage_error(g, "run", "-a %.80s...: path too long", archive);
  if (sw_lock_take(&g->ctx, lock_path, archive, &lock) != SW_OK) return cli_fail(g, g->ctx.status);
  int rc = run_bridge(g, cfg_path, archive, inbox, out, jobs);
  sw_lock_release(&lock);
  return rc;
}

static int run_bridge(cli_globals_t *g, const char *cfg_path, const char *archive, const char *inbox, const char *out,
                      long jobs) {
  char *ing[8] = {"ingest", "-a", (char *)archive, NULL};
  int k = 3;
  char jobs_s[16];
  if (cfg_path) ing[k++] = "-c", ing[k++] = (char *)cfg_path;
  if (jobs) snprintf(jobs_s, sizeof jobs_s, "%ld", jobs), ing[k++] = "--jobs", ing[k++] = jobs_s;
  ing[k++] = (char *)inbox;
  ing[k] = NULL;
  /* run's stdout carries the paths of the reports only: ingest's goes to stderr */
  int rc_ingest = cli_run_command(g, cli_cmd_ingest, ing, 2);
  if (rc_ingest != 0 && rc_ingest != 1) return rc_ingest;
  run_tally_t t = {0};
  sw_config_t *cfg = NULL;
  sw_status_t st = cli_load_config(g, cfg_path, &cfg);
  long cal_jobs = jobs ? jobs : sysconf(_SC_NPROCESSORS_ONLN);
  for (unsigned s = 1; st == SW_OK && s <= cfg->bridge.spans_count; s++)
    if (sw_config_span_sensed(cfg, s)) calibrate_if_due(g, cfg, cfg_path, archive, s, cal_jobs < 1 ? 1 : cal_jobs, &t);
  if (st == SW_OK) st = report_due(g, cfg_path, cfg->bridge.name, archive, out, 0, NULL, &t);
  sw_config_destroy(cfg);
  bool tty = g->progress == CLI_PROGRESS_ALWAYS || (g->progress == CLI_PROGRESS_AUTO && isatty(2));
  if (g->ctx.verbosity >= SW_NORMAL && g->progress != CLI_PROGRESS_NEVER && tty && t.due) fputc('\n', stderr);
  if (st) return cli_fail(g, st);
  if (g->ctx.verbosity >= SW_NORMAL)
    fprintf(stderr, "strainwatch run: %zu span period(s) due, %zu reported, %zu not%s\n", t.due, t.written,
            t.failed + t.uncalibrated, rc_ingest == 1 ? "; some records were rejected (see above)" : "");
  return exit_code(&t, rc_ingest == 1);
}
