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
#include "sw_pipeline.h"

#define CAL_MAX_JOBS 64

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
      if (*end || only_span < 1)
        return cli_usage_error(g, "calibrate", "--span %s: expected a span number", optarg);
      break;
    case 'j':
      jobs = strtol(optarg, &end, 10);
      if (*end || jobs < 1 || jobs > CAL_MAX_JOBS)
        return cli_usage_error(g, "calibrate", "--jobs %s: expected 1 to %d", optarg, CAL_MAX_JOBS);
      break;
    case 'h':
      printf(
          sw_msg("usage: strainwatch calibrate [-c CONFIG] -a ARCHIVE --baseline ID [--span N] [--jobs N]\n"
                 "       (-c, -a are also --config, --archive)\n"
                 "Marks the monitoring period ID as the healthy baseline of every span with passages in\n"
                 "it (or of span N) and calibrates the span to it. ID may be a range of periods\n"
                 "(2026-01..2026-12, both ends included) or a list (2026-01..2026-03,2026-07): a\n"
                 "baseline over the seasons lets the assessment tell temperature from damage. The\n"
                 "calibration: the effective stiffness factor from\n"
                 "the quasi-static strain of the identified trains (nominal loads), the mass per metre\n"
                 "from the baseline's median f1, then degradation zones of degree alpha (assessment.\n"
                 "calibration: 5..50 %% by 5, 1.0 m) at every sensor of the updated model, giving the\n"
                 "strain-mode index beta(alpha) (paper Eq. 10) and the strain change(alpha), each\n"
                 "fitted by least squares. Stored in the archive; assess then uses the latest\n"
                 "calibration of each span. --jobs: threads (default: the processors).\n"));
      return 0;
    default: return cli_option_error(g, "calibrate", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "calibrate", argv[optind]);
  if (!archive) return cli_usage_error(g, "calibrate", "-a ARCHIVE is required");
  if (!baseline)
    return cli_usage_error(g, "calibrate",
                           "--baseline ID is required (a monitoring period, or a range 2026-01..2026-12)");
  int rc = cli_check_request(g, "calibrate", NULL, baseline, archive);
  if (rc) return rc;

  sw_calibrate_options_t o;
  sw_calibrate_options_init(&o);
  o.config_path = cfg_path, o.archive = archive, o.baseline = baseline, o.span = (unsigned)only_span;
  o.jobs = jobs, o.progress = cli_progress_mode(g), o.out = stdout;
  sw_status_t st = sw_pipeline_calibrate(&g->ctx, &o, NULL);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
