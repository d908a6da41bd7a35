/* Private to the CLI: global options, the command table and shared helpers. */
#ifndef SW_CLI_H
#define SW_CLI_H

#include "sw_config.h"
#include "sw_core.h"
#include "sw_pipeline.h"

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
/* How the pipeline shows progress on stderr, from --progress, -q and whether stderr
 * is a terminal. */
sw_progress_t cli_progress_mode(const cli_globals_t *g);
/* Reports the recorded failure on stderr and returns its exit code. */
int cli_fail(cli_globals_t *g, sw_status_t st);
/* The usage error (64) of an option getopt_long did not take, its answer c: ':' a
 * missing value, anything else an unknown option. */
int cli_option_error(cli_globals_t *g, const char *command, int c, char **argv);
/* The usage error (64) of a word after the options of a command that takes none. */
int cli_extra_argument(cli_globals_t *g, const char *command, const char *arg);
/* Reports a usage error for a command and returns 64. */
int cli_usage_error(cli_globals_t *g, const char *command, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The checks a command on an existing archive makes before any work: the period ids
 * (either may be NULL) are well formed (else a usage error, 64) and the archive can
 * be opened for reading (else 66, "no such archive"). Returns 0 or the exit code. */
int cli_check_request(cli_globals_t *g, const char *command, const char *period, const char *baseline,
                      const char *archive);

int cli_cmd_modes(cli_globals_t *g, int argc, char **argv);
int cli_cmd_config(cli_globals_t *g, int argc, char **argv);
int cli_cmd_simulate(cli_globals_t *g, int argc, char **argv);
int cli_cmd_ingest(cli_globals_t *g, int argc, char **argv);
int cli_cmd_report(cli_globals_t *g, int argc, char **argv);
int cli_cmd_demo(cli_globals_t *g, int argc, char **argv);
int cli_cmd_run(cli_globals_t *g, int argc, char **argv);
int cli_cmd_index(cli_globals_t *g, int argc, char **argv);
int cli_cmd_calibrate(cli_globals_t *g, int argc, char **argv);
int cli_cmd_assess(cli_globals_t *g, int argc, char **argv);
int cli_cmd_trains(cli_globals_t *g, int argc, char **argv);
int cli_cmd_passages(cli_globals_t *g, int argc, char **argv);

#endif
