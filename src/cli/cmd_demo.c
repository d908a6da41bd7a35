/* strainwatch demo: the whole pipeline on the built-in bridge and nothing else — a
 * healthy baseline month and a later month with degradation on span 2 simulated,
 * ingested, calibrated, assessed and reported — sw_pipeline_demo, which runs the
 * stages themselves in order, so the demo shows exactly what they do. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sw_pipeline.h"
#include "sw_render.h"

#define DEMO_PATH_MAX 4096

int cli_cmd_demo(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {
      {"output", required_argument, NULL, 'o'}, {"help", no_argument, NULL, 'h'}, {NULL, 0, NULL, 0}};
  const char *out = "strainwatch-demo";
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'o': out = optarg; break;
    case 'h':
      printf(sw_msg("usage: strainwatch demo [-o DIR]\n"
                    "       (-o is also --output)\n"
                    "The whole pipeline on the built-in bridge (yang-zhuang), nothing else needed:\n"
                    "simulates a healthy month (%s) and a later one (%s) with degradation on span 2 —\n"
                    "30 %% over 1 m at 16.3 m (mid-span sensor S17) and 15 %% at 4.3 m — %d passages\n"
                    "each, then ingests, calibrates on the healthy month, and assesses and reports both\n"
                    "months. Writes DIR/records/, DIR/archive.db and DIR/reports/ (default DIR:\n"
                    "./strainwatch-demo; a folder holding an earlier demo's archive is refused) and\n"
                    "prints where the reports are.\n"),
             SW_DEMO_BASELINE, SW_DEMO_PERIOD, SW_DEMO_PASSAGES);
      return 0;
    default: return cli_option_error(g, "demo", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "demo", argv[optind]);
  if (strlen(out) > DEMO_PATH_MAX - 64) return cli_usage_error(g, "demo", "-o: path too long");
  /* library-global state: the Mesa driver, before any renderer */
  if (sw_render_setup_env(&g->ctx, 1) != SW_OK) return cli_fail(g, g->ctx.status);
  sw_demo_options_t o;
  sw_demo_options_init(&o);
  o.out_dir = out, o.progress = cli_progress_mode(g), o.thread_init = cli_thread_setup, o.out = stdout;
  sw_demo_result_t r;
  sw_status_t st = sw_pipeline_demo(&g->ctx, &o, &r);
  if (!r.failed_step[0]) return st == SW_OK ? 0 : cli_fail(g, st);
  /* a step failed: its failure as the command of the step reports it, then which step */
  int rc = r.rejected ? 1 : cli_fail(g, st);
  fprintf(stderr, sw_msg("strainwatch demo: step '%s' failed (exit %d)\n"), r.failed_step, rc);
  return rc;
}
