/* strainwatch run: the nightly job. Ingests what is new in the inbox, then reports
 * every span period that received passages since its last report (the archive's
 * reports table says which: a run killed at any point leaves them due, and the
 * rerun writes them), printing the paths written on stdout and a summary line.
 *
 * With --line the work is a railway line of several bridges, split into units of
 * one span each with an archive of its own (ARCHIVE_DIR/<bridge>/span-<n>.sqlite):
 * ingest of that span's records, calibration against the configured baseline once
 * it is over, reports of the periods that changed. --shard I/N (or a Slurm array
 * task's environment) does a deterministic share of the units, so tasks on many
 * nodes never write the same file; 'strainwatch index' then builds the overviews. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_pipeline.h"
#include "sw_render.h"

int cli_cmd_run(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"inbox", required_argument, NULL, 'i'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"line", required_argument, NULL, 'l'},
                                       {"shard", required_argument, NULL, 's'},
                                       {"jobs", required_argument, NULL, 'j'},
                                       {"summary", required_argument, NULL, 'S'},
                                       {"lang", required_argument, NULL, 'L'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL, *inbox = NULL, *out = NULL, *line_path = NULL, *lang = NULL;
  const char *shard_s = NULL, *summary = NULL;
  long jobs = 0;
  char *end;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:o:l:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'i': inbox = optarg; break;
    case 'o': out = optarg; break;
    case 'l': line_path = optarg; break;
    case 'L': lang = optarg; break;
    case 's': shard_s = optarg; break;
    case 'S': summary = optarg; break;
    case 'j':
      jobs = strtol(optarg, &end, 10);
      if (end == optarg || *end || jobs < 1 || jobs > 64)
        return cli_usage_error(g, "run", "--jobs %s: expected 1 to 64 threads", optarg);
      break;
    case 'h':
      printf(sw_msg(
          "usage: strainwatch run [-c CONFIG] -a ARCHIVE --inbox DIR -o DIR [--jobs N] [--summary FILE]\n"
          "                       [--lang LANG]\n"
          "       strainwatch run --line LINE -a ARCHIVE_DIR --inbox DIR -o DIR [--shard I/N] [--jobs N]\n"
          "                       [--summary FILE] [--lang LANG]\n"
          "       (-c, -a, -o, -l are also --config, --archive, --output, --line)\n"
          "The nightly job: ingests the records in the inbox that the archive does not have\n"
          "yet (by content), then assesses and reports every span period that received\n"
          "passages since its last report, into DIR as 'report' does. Spans without a\n"
          "calibrated baseline are named and left due. Prints the paths written on stdout\n"
          "and a summary line on stderr; a second run with nothing new writes nothing. A run\n"
          "killed at any point is completed by the next.\n"
          "--line: a railway line (a file listing the bridges' configurations); every span\n"
          "has its own archive ARCHIVE_DIR/<bridge>/span-<n>.sqlite, is calibrated against\n"
          "the configuration's assessment.baseline once a later period has passages, and is\n"
          "reported; then the overviews DIR/<bridge>/index.* and DIR/index.* are built.\n"
          "--shard I/N: only the I-th of N shares of the spans (round robin in line order),\n"
          "no overviews (run 'strainwatch index' after all shards). Inside a Slurm array job\n"
          "the share comes from SLURM_ARRAY_TASK_ID/_COUNT/_MIN/_MAX when --shard is not given.\n"
          "--jobs: threads for ingest, calibration and rendering (default: SLURM_CPUS_PER_TASK\n"
          "in a Slurm job, 1 in a shard, else the machine's cores).\n"
          "--summary: the night's summary (JSON: ingested, rejected, assessed, changed,\n"
          "notified, errors) goes there instead of DIR/run-summary.json (a shard's:\n"
          "DIR/run-summary-I-of-N.json).\n"
          "The configuration's notify section runs a command and sends mail when a span's\n"
          "condition changes or a gauge needs attention, once per change; their failures\n"
          "are logged and do not change the exit code.\n"
          "Exit 0: all reported; 1: records were rejected or spans wait for a calibration;\n"
          "another code: a span failed (named on stderr with the shard to rerun).\n"));
      return 0;
    default: return cli_option_error(g, "run", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "run", argv[optind]);
  if (!archive)
    return cli_usage_error(g, "run", line_path ? "-a ARCHIVE_DIR is required" : "-a ARCHIVE is required");
  if (!inbox) return cli_usage_error(g, "run", "--inbox DIR is required");
  if (!out) return cli_usage_error(g, "run", "-o DIR is required");
  if (line_path && cfg_path)
    return cli_usage_error(g, "run",
                           "--line and -c: give one (the line file names each bridge's configuration)");
  if (!line_path && shard_s)
    return cli_usage_error(g, "run", "--shard needs --line (each span then has an archive of its own)");
  if (access(inbox, R_OK) != 0)
    return cli_fail(g, sw_fail(&g->ctx, SW_ENOINPUT, "%s: the inbox cannot be read", inbox));

  sw_run_options_t o;
  sw_run_options_init(&o);
  o.config_path = cfg_path, o.archive = archive, o.inbox = inbox, o.out_dir = out, o.line_path = line_path;
  o.lang = lang;
  o.progress = cli_progress_mode(g), o.out = stdout, o.summary_path = summary;
  if (line_path) {
    sw_status_t st = SW_OK;
    if (shard_s) {
      st = sw_shard_parse(&g->ctx, shard_s, &o.shard);
      o.sharded = true;
    } else {
      st = sw_shard_from_env(&g->ctx, &o.shard, &o.sharded);
    }
    if (st) return cli_usage_error(g, "run", "%s", g->ctx.msg);
    if (!jobs) {
      const char *cpt = getenv("SLURM_CPUS_PER_TASK");
      long v = cpt ? strtol(cpt, &end, 10) : 0;
      jobs = cpt && *end == '\0' && v >= 1 && v <= 64 ? v : o.sharded ? 1 : sysconf(_SC_NPROCESSORS_ONLN);
      if (jobs < 1) jobs = 1;
      if (jobs > 64) jobs = 64;
    }
  } else {
    char lock_path[4200];
    if (snprintf(lock_path, sizeof lock_path, "%s.run-lock", archive) >= (int)sizeof lock_path)
      return cli_usage_error(g, "run", "-a %.80s...: path too long", archive);
  }
  o.jobs = jobs;
  /* library-global state: the Mesa driver and its threads (a line's reports render
   * with the jobs, one archive's with one thread), before any renderer */
  long render_threads = line_path ? (jobs < SW_RENDER_THREADS_MAX ? jobs : SW_RENDER_THREADS_MAX) : 1;
  if (sw_render_setup_env(&g->ctx, (int)render_threads) != SW_OK) return cli_fail(g, g->ctx.status);
  sw_run_result_t r;
  sw_status_t st = sw_pipeline_run(&g->ctx, &o, &r);
  if (st != SW_OK) return cli_fail(g, st);
  if (r.worst) {
    int rc = sw_status_exit_code(r.worst);
    return rc == 1 ? 70 : rc;
  }
  return r.failed || r.uncalibrated || r.rejected ? 1 : 0;
}
