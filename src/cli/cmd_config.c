/* strainwatch config show: the effective configuration as YAML. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

int cli_cmd_config(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {
      {"config", required_argument, NULL, 'c'}, {"help", no_argument, NULL, 'h'}, {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'h':
      printf(sw_msg("usage: strainwatch config show [-c CONFIG]\n"
                    "       (-c is also --config)\n"
                    "Prints the effective configuration (the file or the built-in preset, with every\n"
                    "default filled in) as YAML, to start a configuration of your own from.\n"));
      return 0;
    default: return cli_option_error(g, "config", c, argv);
    }
  }
  if (optind >= argc || strcmp(argv[optind], "show") != 0)
    return cli_usage_error(g, "config", "expected 'show'");
  if (optind + 1 < argc) return cli_extra_argument(g, "config", argv[optind + 1]);
  sw_config_t *cfg = NULL;
  sw_status_t st = cli_load_config(g, cfg_path, &cfg);
  if (st != SW_OK) return cli_fail(g, st);
  sw_config_write(cfg, stdout);
  sw_config_destroy(cfg);
  if (fflush(stdout) != 0) return cli_fail(g, sw_fail(&g->ctx, SW_EIO, "cannot write to stdout"));
  return 0;
}
