/* strainwatch trains learn: the options of sw_pipeline_trains_learn, the train's YAML
 * on stdout or in FILE. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sw_pipeline.h"

static void usage(void) {
  printf(sw_msg("usage: strainwatch trains learn -a ARCHIVE --passage ID --name NAME [--span N] [-o FILE]\n"
                "       (-a, -o are also --archive, --output)\n"
                "Writes a custom train for the configuration's trains: list from a passage whose train\n"
                "was in no library (train 'unknown'), as measured at ingest: one car per measured\n"
                "vehicle with its axle positions from the car front and its measured static axle\n"
                "loads; car ends halfway between neighbouring vehicles' axles. --span chooses the\n"
                "passage's span when it was recorded on several. Writes the YAML to FILE (atomically;\n"
                "its path is printed) or stdout. Exit 65: no such passage, a passage of a known train,\n"
                "or axle loads not measured.\n"));
}

int cli_cmd_trains(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"archive", required_argument, NULL, 'a'},
                                       {"passage", required_argument, NULL, 'p'},
                                       {"name", required_argument, NULL, 'n'},
                                       {"span", required_argument, NULL, 's'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *archive = NULL, *passage = NULL, *name = NULL, *output = NULL;
  unsigned span = 0;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":a:o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'a': archive = optarg; break;
    case 'p': passage = optarg; break;
    case 'n': name = optarg; break;
    case 'o': output = optarg; break;
    case 's': {
      char *end;
      long v = strtol(optarg, &end, 10);
      if (*optarg == '\0' || *end || v < 1 || v > 9999)
        return cli_usage_error(g, "trains", "--span '%s': expected a span number from 1", optarg);
      span = (unsigned)v;
      break;
    }
    case 'h': usage(); return 0;
    default: return cli_option_error(g, "trains", c, argv);
    }
  }
  if (optind >= argc || strcmp(argv[optind], "learn") != 0)
    return cli_usage_error(g, "trains", "expected 'learn'");
  if (optind + 1 < argc) return cli_extra_argument(g, "trains", argv[optind + 1]);
  if (!archive) return cli_usage_error(g, "trains", "-a ARCHIVE is required");
  if (!passage) return cli_usage_error(g, "trains", "--passage ID is required");
  if (!name) return cli_usage_error(g, "trains", "--name NAME is required");
  int rc = cli_check_request(g, "trains", NULL, NULL, archive);
  if (rc) return rc;

  sw_trains_learn_options_t o;
  sw_trains_learn_options_init(&o);
  o.archive = archive, o.passage = passage, o.name = name, o.span = span, o.output = output, o.out = stdout;
  sw_status_t st = sw_pipeline_trains_learn(&g->ctx, &o);
  if (st == SW_EUSAGE) return cli_usage_error(g, "trains", "%s", g->ctx.msg);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
