/* strainwatch demo: the whole pipeline on the built-in bridge and nothing else — a
 * healthy baseline month and a later month with degradation on span 2 simulated,
 * ingested, calibrated, assessed and reported — by running the commands themselves
 * in order, so the demo shows exactly what they do. */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

#define DEMO_PATH_MAX 4096

/* The scenario: the paper's working-condition style, on the preset. */
#define DEMO_BASELINE "2026-09"
#define DEMO_PERIOD "2026-11"
#define DEMO_PASSAGES "30"
static const char *const demo_damage[] = {"span=2,x=16.3,length=1,alpha=0.30", "span=2,x=4.3,length=1,alpha=0.15"};

/* Runs one command with its stdout sent to /dev/null (the demo prints its own
 * summary). Returns its exit code. */
static int step(cli_globals_t *g, const char *what, cli_handler_t fn, char **argv) {
  if (g->ctx.verbosity >= SW_NORMAL) fprintf(stderr, "strainwatch demo: %s\n", what);
  int rc = cli_run_command(g, fn, argv, -1);
  if (rc != 0) fprintf(stderr, "strainwatch demo: step '%s' failed (exit %d)\n", what, rc);
  return rc;
}

static int dir_is_empty_or_absent(const char *path) {
  struct stat st;
  if (stat(path, &st) != 0) return errno == ENOENT;
  if (!S_ISDIR(st.st_mode)) return 0;
  char probe[DEMO_PATH_MAX + 16];
  snprintf(probe, sizeof probe, "%s/archive.db", path);
  /* an empty folder, or one without a demo's archive, is used */
  return access(probe, F_OK) != 0;
}

int cli_cmd_demo(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"output", required_argument, NULL, 'o'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *out = "strainwatch-demo";
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'o': out = optarg; break;
    case 'h':
      printf("usage: strainwatch demo [-o DIR]\n"
             "       (-o is also --output)\n"
             "The whole pipeline on the built-in bridge (yang-zhuang), nothing else needed:\n"
             "simulates a healthy month (%s) and a later one (%s) with degradation on span 2 —\n"
             "30 %% over 1 m at 16.3 m (mid-span sensor S17) and 15 %% at 4.3 m — %s passages\n"
             "each, then ingests, calibrates on the healthy month, and assesses and reports both\n"
             "months. Writes DIR/records/, DIR/archive.db and DIR/reports/ (default DIR:\n"
             "./strainwatch-demo; a folder holding an earlier demo's archive is refused) and\n"
             "prints where the reports are.\n",
             DEMO_BASELINE, DEMO_PERIOD, DEMO_PASSAGES);
      return 0;
    case ':': return cli_usage_error(g, "demo", "option '%s' needs a value", argv[optind - 1]);
    default: return cli_usage_error(g, "demo", "unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind < argc) return cli_usage_error(g, "demo", "unexpected argument '%s'", argv[optind]);
  if (strlen(out) > DEMO_PATH_MAX - 64) return cli_usage_error(g, "demo", "-o: path too long");
  if (!dir_is_empty_or_absent(out))
    return cli_fail(g, sw_fail(&g->ctx, SW_ECANTCREAT,
                               "%s: holds an earlier demo (archive.db) or is not a folder; remove it or give "
                               "another -o DIR",
                               out));
  if (mkdir(out, 0777) != 0 && errno != EEXIST)
    return cli_fail(g, sw_fail(&g->ctx, SW_ECANTCREAT, "%s: cannot create: %s", out, strerror(errno)));

  char rec_b[DEMO_PATH_MAX], rec_c[DEMO_PATH_MAX], arch[DEMO_PATH_MAX], rec[DEMO_PATH_MAX], rep[DEMO_PATH_MAX];
  snprintf(rec, sizeof rec, "%s/records", out);
  snprintf(rec_b, sizeof rec_b, "%s/records/%s", out, DEMO_BASELINE);
  snprintf(rec_c, sizeof rec_c, "%s/records/%s", out, DEMO_PERIOD);
  snprintf(arch, sizeof arch, "%s/archive.db", out);
  snprintf(rep, sizeof rep, "%s/reports", out);
  char *sim_b[] = {"simulate", "-o", rec_b, "--period", DEMO_BASELINE, "--passages", DEMO_PASSAGES, "--seed", "1",
                   NULL};
  char *sim_c[] = {"simulate",       "-o",          rec_c,    "--period", DEMO_PERIOD, "--passages", DEMO_PASSAGES,
                   "--seed",         "2",           "--damage", (char *)demo_damage[0], "--damage",
                   (char *)demo_damage[1], NULL};
  char *ingest[] = {"ingest", "-a", arch, rec, NULL};
  char *calibrate[] = {"calibrate", "-a", arch, "--baseline", DEMO_BASELINE, NULL};
  char *report_b[] = {"report", "-a", arch, "--period", DEMO_BASELINE, "-o", rep, NULL};
  char *report_c[] = {"report", "-a", arch, "--period", DEMO_PERIOD, "-o", rep, NULL};
  int rc = step(g, "simulating the healthy month " DEMO_BASELINE, cli_cmd_simulate, sim_b);
  if (!rc) rc = step(g, "simulating " DEMO_PERIOD ", degraded: 30 % at 16.3 m, 15 % at 4.3 m", cli_cmd_simulate, sim_c);
  if (!rc) rc = step(g, "ingesting the records", cli_cmd_ingest, ingest);
  if (!rc) rc = step(g, "calibrating span 2 on " DEMO_BASELINE, cli_cmd_calibrate, calibrate);
  if (!rc) rc = step(g, "assessing and reporting " DEMO_BASELINE, cli_cmd_report, report_b);
  if (!rc) rc = step(g, "assessing and reporting " DEMO_PERIOD, cli_cmd_report, report_c);
  if (rc) return rc;
  printf("%s/yang-zhuang/span-2/%s/\n%s/yang-zhuang/span-2/%s/\n", rep, DEMO_BASELINE, rep, DEMO_PERIOD);
  if (g->ctx.verbosity >= SW_NORMAL)
    fprintf(stderr,
            "strainwatch demo: done. The reports are in %s/yang-zhuang/span-2/ (%s healthy, %s degraded);\n"
            "  start with report.pdf of %s.\n",
            rep, DEMO_BASELINE, DEMO_PERIOD, DEMO_PERIOD);
  return 0;
}
