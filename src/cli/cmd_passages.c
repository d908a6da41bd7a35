/* strainwatch passages: the options of sw_pipeline_passages, the list on stdout. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sw_pipeline.h"

static void usage(void) {
  printf(sw_msg("usage: strainwatch passages [-c CONFIG] -a ARCHIVE [--period ID] [--span N] [--json]\n"
                "       (-c, -a are also --config, --archive)\n"
                "Lists the archived passages of the period ID (every period without --period), of\n"
                "span N (every span without --span), ordered by start time: a table, one line a\n"
                "passage (start UTC, passage id, span, train with the declared one in brackets when\n"
                "they disagree, speed m/s with its uncertainty, direction, axles, vehicles, the\n"
                "weighed train mass in t with its uncertainty, flags), then a summary line (passages,\n"
                "trains and their counts, mean train mass per train). --json: a JSON array, one\n"
                "object a passage, with its axles (position, bogie, vehicle, load) and vehicles\n"
                "(mass). A period without passages is an empty list and a note on stderr (exit 0).\n"
                "The heavy-bogie flag's level is CONFIG's weighing.heavy_bogie_pct (7 %% without -c).\n"));
}

int cli_cmd_passages(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"period", required_argument, NULL, 'p'},
                                       {"span", required_argument, NULL, 's'},
                                       {"json", no_argument, NULL, 'j'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *archive = NULL, *period = NULL, *cfg_path = NULL;
  unsigned span = 0;
  bool json = false;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'p': period = optarg; break;
    case 'j': json = true; break;
    case 's': {
      char *end;
      long v = strtol(optarg, &end, 10);
      if (*optarg == '\0' || *end || v < 1 || v > 9999)
        return cli_usage_error(g, "passages", "--span '%s': expected a span number from 1", optarg);
      span = (unsigned)v;
      break;
    }
    case 'h': usage(); return 0;
    default: return cli_option_error(g, "passages", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "passages", argv[optind]);
  if (!archive) return cli_usage_error(g, "passages", "-a ARCHIVE is required");
  int rc = cli_check_request(g, "passages", period, NULL, archive);
  if (rc) return rc;

  sw_passages_options_t o;
  sw_passages_options_init(&o);
  o.config_path = cfg_path, o.archive = archive, o.period = period, o.span = span, o.json = json,
  o.out = stdout;
  sw_status_t st = sw_pipeline_passages(&g->ctx, &o);
  if (st == SW_EUSAGE) return cli_usage_error(g, "passages", "%s", g->ctx.msg);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
