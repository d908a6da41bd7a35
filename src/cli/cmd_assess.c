/* strainwatch assess: the options of sw_pipeline_assess, the JSON on stdout or in FILE. */
#include <getopt.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sw_pipeline.h"

int cli_cmd_assess(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"period", required_argument, NULL, 'p'},
                                       {"baseline", required_argument, NULL, 'b'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL, *period = NULL, *baseline = NULL, *output = NULL;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'p': period = optarg; break;
    case 'b': baseline = optarg; break;
    case 'o': output = optarg; break;
    case 'h':
      printf(sw_msg(
          "usage: strainwatch assess [-c CONFIG] -a ARCHIVE --period ID [--baseline ID] [-o FILE.json]\n"
          "       (-c, -a, -o are also --config, --archive, --output)\n"
          "Assesses every span for the monitoring period ID against its healthy baseline (the\n"
          "one of its latest 'calibrate', or --baseline): first frequency and damping with the\n"
          "change and its significance, mid-span deflection from strain, design-code checks,\n"
          "degradation located sensor by sensor (matched passages, load and speed removed),\n"
          "its strain-mode index beta and degree alpha with a 95 %% interval from the\n"
          "calibration (alpha also from the quasi-static strain change, and whether the two\n"
          "disagree), and the condition good/watch/alert with its reasons (rules: the\n"
          "configuration's assessment section). Writes the assessment JSON to FILE.json\n"
          "(atomically) or stdout and stores each span's in the archive.\n"));
      return 0;
    default: return cli_option_error(g, "assess", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "assess", argv[optind]);
  if (!archive) return cli_usage_error(g, "assess", "-a ARCHIVE is required");
  if (!period) return cli_usage_error(g, "assess", "--period ID is required");
  int rc = cli_check_request(g, "assess", period, baseline, archive);
  if (rc) return rc;

  sw_assess_options_t o;
  sw_assess_options_init(&o);
  o.config_path = cfg_path, o.archive = archive, o.period = period, o.baseline = baseline, o.output = output;
  json_t *root = NULL;
  sw_status_t st = sw_pipeline_assess(&g->ctx, &o, &root);
  if (st == SW_OK && !output &&
      (json_dumpf(root, stdout, JSON_INDENT(2) | JSON_REAL_PRECISION(15)) != 0 || fputc('\n', stdout) == EOF))
    st = sw_fail(&g->ctx, SW_EIO, "%s: cannot write the assessment", "stdout");
  json_decref(root);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
