/* strainwatch run: the nightly job. Ingests what is new in the inbox, then reports
 * every span period that received passages since its last report (the archive's
 * reports table says which: a run killed at any point leaves them due, and the
 * rerun writes them), printing the paths written on stdout and a summary line. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

int cli_cmd_run(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"inbox", required_argument, NULL, 'i'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL, *inbox = NULL, *out = NULL;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'i': inbox = optarg; break;
    case 'o': out = optarg; break;
    case 'h':
      printf("usage: strainwatch run [-c CONFIG] -a ARCHIVE --inbox DIR -o DIR\n"
             "The nightly job: ingests the records in the inbox that the archive does not have\n"
             "yet (by content), then assesses and reports every span period that received\n"
             "passages since its last report, into DIR as 'report' does. Spans without a\n"
             "calibrated baseline are named and left due. Prints the paths written on stdout\n"
             "and a summary line on stderr; a second run with nothing new writes nothing. A run\n"
             "killed at any point is completed by the next. Exit 1 when records were rejected\n"
             "or a span could not be reported.\n");
      return 0;
    case ':': return cli_usage_error(g, "run", "option '%s' needs a value", argv[optind - 1]);
    default: return cli_usage_error(g, "run", "unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind < argc) return cli_usage_error(g, "run", "unexpected argument '%s'", argv[optind]);
  if (!archive) return cli_usage_error(g, "run", "-a ARCHIVE is required");
  if (!inbox) return cli_usage_error(g, "run", "--inbox DIR is required");
  if (!out) return cli_usage_error(g, "run", "-o DIR is required");
  if (access(inbox, R_OK) != 0)
    return cli_fail(g, sw_fail(&g->ctx, SW_ENOINPUT, "%s: the inbox cannot be read", inbox));

  /* 1. what is new */
  char *ing[8] = {"ingest", "-a", (char *)archive, NULL};
  int k = 3;
  if (cfg_path) ing[k++] = "-c", ing[k++] = (char *)cfg_path;
  ing[k++] = (char *)inbox;
  ing[k] = NULL;
  /* run's stdout carries the paths of the reports only: ingest's goes to stderr */
  int rc_ingest = cli_run_command(g, cli_cmd_ingest, ing, 2);
  if (rc_ingest != 0 && rc_ingest != 1) return rc_ingest;

  /* 2. the span periods due; the connection stays open (holding no transaction
   * between statements) to record each report as it is written */
  sw_archive_t *a = NULL;
  sw_report_due_t *due = NULL;
  size_t n_due = 0;
  sw_status_t st = sw_archive_open(&g->ctx, archive, &a);
  if (st == SW_OK) st = sw_archive_stale_reports(&g->ctx, a, &due, &n_due);
  if (st) {
    sw_archive_close(a);
    return cli_fail(g, st);
  }
  bool tty = g->progress == CLI_PROGRESS_ALWAYS || (g->progress == CLI_PROGRESS_AUTO && isatty(2));
  bool show = g->ctx.verbosity >= SW_NORMAL && g->progress != CLI_PROGRESS_NEVER;
  size_t n_written = 0, n_failed = 0;
  for (size_t i = 0; i < n_due; i++) {
    const sw_report_due_t *d = &due[i];
    if (show) {
      if (tty)
        fprintf(stderr, "\rstrainwatch run: [%zu/%zu] span %u, %s ", i + 1, n_due, d->span, d->period);
      else
        fprintf(stderr, "strainwatch run: %zu/%zu span %u period %s\n", i + 1, n_due, d->span, d->period);
    }
    char span_s[16];
    snprintf(span_s, sizeof span_s, "%u", d->span);
    char *rep[16] = {"report", "-a", (char *)archive, "--period", (char *)d->period, "-o", (char *)out,
                     "--span", span_s, NULL};
    k = 9;
    if (cfg_path) rep[k++] = "-c", rep[k++] = (char *)cfg_path;
    rep[k] = NULL;
    int rc = cli_run_command(g, cli_cmd_report, rep, 1);
    if (rc != 0) {
      n_failed++;
      sw_log(&g->ctx, SW_LOG_ERROR, "span %u, period %s: not reported (exit %d); it stays due", d->span, d->period,
             rc);
      continue;
    }
    st = sw_archive_put_report(&g->ctx, a, d);
    if (st) {
      sw_archive_close(a);
      free(due);
      return cli_fail(g, st);
    }
    n_written++;
  }
  sw_archive_close(a);
  if (show && tty && n_due) fputc('\n', stderr);
  if (g->ctx.verbosity >= SW_NORMAL)
    fprintf(stderr, "strainwatch run: %zu span period(s) due, %zu reported, %zu not%s\n", n_due, n_written, n_failed,
            rc_ingest == 1 ? "; some records were rejected (see above)" : "");
  free(due);
  return n_failed || rc_ingest == 1 ? 1 : 0;
}
