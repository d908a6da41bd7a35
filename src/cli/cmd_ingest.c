/* strainwatch ingest: records in, features out, kept in the SQLite archive. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_assess.h"
#include "sw_io.h"
#include "sw_model.h"

sw_status_t cli_ingest(cli_globals_t *g, const sw_config_t *cfg, const char *archive, const char *const *paths,
                       size_t n_paths, long jobs, const sw_ingest_filter_t *filter, sw_ingest_stats_t *stats) {
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *model = NULL;
  sw_extractor_t *x[SW_INGEST_MAX_WORKERS] = {NULL};
  if (jobs < 1) jobs = 1;
  if (jobs > SW_INGEST_MAX_WORKERS) jobs = SW_INGEST_MAX_WORKERS;
  sw_archive_t *a = NULL;
  sw_status_t st = sw_train_library_load(&g->ctx, &lib);
  if (st == SW_OK) st = sw_bridge_model_create(&g->ctx, cfg, NULL, 0, &model);
  if (st == SW_OK) {
    sw_feature_options_t fo;
    sw_feature_options_default(&fo);
    /* records of up to ten minutes at the configured rate */
    size_t max_samples = (size_t)(cfg->records.rate_hz * 600.0);
    /* one extractor per worker, made here: their FFTW plans must not be made in threads */
    for (long k = 0; st == SW_OK && k < jobs; k++) st = sw_extractor_create(&g->ctx, model, lib, &fo, max_samples, &x[k]);
  }
  if (st == SW_OK) st = sw_archive_open(&g->ctx, archive, &a);
  if (st == SW_OK) st = sw_ingest_paths(&g->ctx, a, x, (size_t)jobs, cfg, filter, paths, n_paths, stats);
  if (st == SW_OK)
    sw_log(&g->ctx, SW_LOG_INFO, "%zu record files (%.1f MB): %zu passages ingested, %zu already archived, %zu rejected",
           stats->files, (double)stats->bytes / 1e6, stats->ingested, stats->duplicates, stats->rejected);
  sw_archive_close(a);
  for (long k = 0; k < jobs; k++) sw_extractor_destroy(x[k]);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  return st;
}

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
      printf("usage: strainwatch ingest [-c CONFIG] -a ARCHIVE [--jobs N] PATH...\n"
             "       (-c, -a are also --config, --archive)\n"
             "Reads every record at PATH (a file, or a folder searched recursively: CSV records\n"
             "of the configured dialects and HDF5 files), checks it, extracts the passage's\n"
             "features and stores them in the SQLite archive ARCHIVE (created if missing), one\n"
             "transaction per passage. A record already in the archive (by content, even renamed)\n"
             "is skipped; a bad one is named on stderr with the reason, kept in the archive's\n"
             "rejections, and the others still go in. Truth files of 'simulate --truth' are\n"
             "recognised and skipped. Exit 1 if any record was rejected. --jobs: worker threads\n"
             "(default: the machine's cores); the archive is the same for any number.\n"
             "stdout: ingested=N duplicates=N rejected=N skipped=N\n");
      return 0;
    case ':': return cli_usage_error(g, "ingest", "option '%s' needs a value", argv[optind - 1]);
    default: return cli_usage_error(g, "ingest", "unknown option '%s'", argv[optind - 1]);
    }
  }
  if (!archive) return cli_usage_error(g, "ingest", "-a ARCHIVE is required");
  if (optind >= argc) return cli_usage_error(g, "ingest", "no PATH given, expected record files or folders");
  sw_config_t *cfg = NULL;
  sw_status_t st = cli_load_config(g, cfg_path, &cfg);
  int rc = 0;
  if (st == SW_OK) {
    sw_ingest_stats_t stats;
    st = cli_ingest(g, cfg, archive, (const char *const *)(argv + optind), (size_t)(argc - optind), jobs, NULL,
                    &stats);
    if (st == SW_OK) {
      printf("ingested=%zu duplicates=%zu rejected=%zu skipped=%zu\n", stats.ingested, stats.duplicates,
             stats.rejected, stats.skipped);
      if (stats.rejected) rc = 1;
    }
  }
  if (st != SW_OK) rc = cli_fail(g, st);
  sw_config_destroy(cfg);
  if (fflush(stdout) != 0 && rc == 0) rc = cli_fail(g, sw_fail(&g->ctx, SW_EIO, "cannot write to stdout"));
  return rc;
}
