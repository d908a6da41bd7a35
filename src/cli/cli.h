/* Private to the CLI: global options, the command table and shared helpers. */
#ifndef SW_CLI_H
#define SW_CLI_H

#include <jansson.h>

#include "sw_assess.h"
#include "sw_config.h"
#include "sw_core.h"
#include "sw_io.h"

typedef enum cli_progress { CLI_PROGRESS_AUTO, CLI_PROGRESS_ALWAYS, CLI_PROGRESS_NEVER } cli_progress_t;

typedef struct cli_globals {
  sw_ctx_t ctx;
  cli_progress_t progress;
  const char *argv0;
} cli_globals_t;

typedef int (*cli_handler_t)(cli_globals_t *g, int argc, char **argv);

typedef struct cli_command {
  const char *name;
  const char *args;    /* usage after the name */
  const char *summary; /* one line */
  cli_handler_t run;   /* NULL: not in this version yet */
  const char *arrives; /* for commands not yet built: what brings them */
} cli_command_t;

/* Library-global state of a thread that works: HDF5's error printing off. */
void cli_thread_setup(void);

/* Entry point of the program (main.c calls it). */
int sw_cli_main(int argc, char **argv);

/* Loads -c PATH, or the built-in preset when path is NULL. */
sw_status_t cli_load_config(cli_globals_t *g, const char *path, sw_config_t **out);
/* The time printed as "generated" in reports: SOURCE_DATE_EPOCH when set (the same
 * bytes on a rerun), otherwise now; "2026-11-30 06:00 UTC". SW_EUSAGE if malformed. */
sw_status_t cli_generated_time(sw_ctx_t *ctx, char *buf, size_t n);
/* Reports the recorded failure on stderr and returns its exit code. */
int cli_fail(cli_globals_t *g, sw_status_t st);
/* Reports a usage error for a command and returns 64. */
int cli_usage_error(cli_globals_t *g, const char *command, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The checks a command on an existing archive makes before any work: the period ids
 * (either may be NULL) are well formed (else a usage error, 64) and the archive can
 * be opened for reading (else 66, "no such archive"). Returns 0 or the exit code. */
int cli_check_request(cli_globals_t *g, const char *command, const char *period, const char *baseline,
                      const char *archive);

/* Runs command fn with the NULL-terminated argv (argv[0] its name), getopt reset,
 * its stdout sent to descriptor stdout_fd for the time (1: left alone; -1:
 * /dev/null). Returns its exit code. */
int cli_run_command(cli_globals_t *g, cli_handler_t fn, char **argv, int stdout_fd);

int cli_cmd_modes(cli_globals_t *g, int argc, char **argv);
int cli_cmd_config(cli_globals_t *g, int argc, char **argv);
int cli_cmd_simulate(cli_globals_t *g, int argc, char **argv);
int cli_cmd_ingest(cli_globals_t *g, int argc, char **argv);
/* Ingests the records at paths into archive (created if missing) with jobs workers;
 * filter as sw_ingest_paths. The statistics are logged. */
sw_status_t cli_ingest(cli_globals_t *g, const sw_config_t *cfg, const char *archive, const char *const *paths,
                       size_t n_paths, long jobs, const sw_ingest_filter_t *filter, sw_ingest_stats_t *stats);
/* One span's assessment for a period (cmd_assess.c): its JSON, the assessment, the
 * baseline used and the rejections counted; with keep set before the call, also the
 * passages and calibration it was made from (for the report's figures). */
typedef struct cli_span_result {
  bool keep;
  json_t *json; /* NULL: the span has no passages in the period */
  sw_span_assessment_t *assessment;
  char baseline[16];
  long long rejected;
  sw_span_calibration_t cal;
  bool have_cal;
  sw_passage_features_t **cur, **base;
  size_t nc, nb;
} cli_span_result_t;

sw_status_t cli_assess_span(cli_globals_t *g, sw_archive_t *a, const sw_config_t *cfg,
                            const sw_bridge_model_t *model, const sw_code_table_t *codes, const sw_span_model_t *sp,
                            const char *period, const char *baseline, cli_span_result_t *res);
/* Stores it in the archive's assessments. */
sw_status_t cli_store_assessment(cli_globals_t *g, sw_archive_t *a, const char *bridge, unsigned span,
                                 const char *period, const cli_span_result_t *res);
void cli_span_result_free(cli_span_result_t *res);

int cli_cmd_report(cli_globals_t *g, int argc, char **argv);
int cli_cmd_demo(cli_globals_t *g, int argc, char **argv);
int cli_cmd_run(cli_globals_t *g, int argc, char **argv);
int cli_cmd_index(cli_globals_t *g, int argc, char **argv);
/* The archive of one span of a line: ADIR/<bridge>/span-<n>.sqlite. */
sw_status_t cli_unit_archive(sw_ctx_t *ctx, char *buf, size_t n, const char *adir, const char *bridge, unsigned span);
/* The overviews of a line from its span archives under adir: OUT/<bridge>/index.json
 * and index.pdf for every bridge, OUT/index.json and index.pdf; prints the paths. */
sw_status_t cli_line_index(cli_globals_t *g, const sw_line_t *line, const char *adir, const char *out);
int cli_cmd_calibrate(cli_globals_t *g, int argc, char **argv);
int cli_cmd_assess(cli_globals_t *g, int argc, char **argv);

#endif
