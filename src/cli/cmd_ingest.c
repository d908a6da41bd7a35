/* strainwatch ingest: records in, features out, kept in the SQLite archive. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_pipeline.h"

int cli_cmd_ingest(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"jobs", required_argument, NULL, 'j'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL;
  long jobs = sysconf(_SC_NPROCESSORS_ONLN);
  int c;
  char *end;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'j':
      jobs = strtol(optarg, &end, 10);
      if (end == optarg || *end || jobs < 1 || jobs > SW_INGEST_MAX_WORKERS)
        return cli_usage_error(g, "ingest", "--jobs %s: expected 1 to %d", optarg, SW_INGEST_MAX_WORKERS);
      break;
    case 'h':
      printf(sw_msg("usage: strainwatch ingest [-c CONFIG] -a ARCHIVE [--jobs N] PATH...\n"
                    "       (-c, -a are also --config, --archive)\n"
                    "Reads every record at PATH (a file, or a folder searched recursively: CSV records\n"
                    "of the configured dialects and HDF5 files), checks it, extracts the passage's\n"
                    "features and stores them in the SQLite archive ARCHIVE (created if missing), one\n"
                    "transaction per passage. A record already in the archive (by content, even renamed)\n"
                    "is skipped; a bad one is named on stderr with the reason, kept in the archive's\n"
                    "rejections, and the others still go in. Truth files of 'simulate --truth' are\n"
                    "recognised and skipped. Exit 1 if any record was rejected. --jobs: worker threads\n"
                    "(default: the machine's cores); the archive is the same for any number.\n"
                    "stdout: ingested=N duplicates=N rejected=N skipped=N\n"));
      return 0;
    default: return cli_option_error(g, "ingest", c, argv);
    }
  }
  if (!archive) return cli_usage_error(g, "ingest", "-a ARCHIVE is required");
  if (optind >= argc) return cli_usage_error(g, "ingest", "no PATH given, expected record files or folders");
  sw_ingest_options_t o;
  sw_ingest_options_init(&o);
  o.config_path = cfg_path, o.archive = archive, o.jobs = jobs;
  o.paths = (const char *const *)(argv + optind), o.n_paths = (size_t)(argc - optind);
  sw_ingest_stats_t stats;
  sw_status_t st = sw_pipeline_ingest(&g->ctx, &o, &stats);
  int rc = 0;
  if (st == SW_OK) {
    printf("ingested=%zu duplicates=%zu rejected=%zu skipped=%zu\n", stats.ingested, stats.duplicates,
           stats.rejected, stats.skipped);
    if (stats.rejected) rc = 1;
  }
  if (st != SW_OK) rc = cli_fail(g, st);
  if (fflush(stdout) != 0 && rc == 0) rc = cli_fail(g, sw_fail(&g->ctx, SW_EIO, "cannot write to stdout"));
  return rc;
}
