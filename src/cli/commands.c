/* Global options, the command table and dispatch. */
#include <libintl.h>
#include <locale.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "cli.h"

static const cli_command_t commands[] = {
    {"demo", "[-o DIR]",
     SW_N_(
         "whole pipeline on the built-in bridge: healthy and degraded periods simulated, assessed, reported"),
     cli_cmd_demo, NULL},
    {"modes", "[-c CONFIG] [--json]",
     SW_N_("natural frequencies, mode shapes and section properties per span"), cli_cmd_modes, NULL},
    {"simulate",
     "[-c CONFIG] -o DIR [--period ID] [--passages N] [--seed S] [--train NAME] [--speed MPS]\n"
     "             [--load CLASS] [--damage SPEC]... [--noise SIGMA_UE] [--irregularity SPECTRUM|none]\n"
     "             [--drift UE] [--offset UE] [--truth] [--format csv|hdf5] [--jobs N]",
     SW_N_("simulate train passages and write strain records as a monitoring system would"), cli_cmd_simulate,
     NULL},
    {"ingest", "[-c CONFIG] -a ARCHIVE [--jobs N] PATH...",
     SW_N_("validate records, extract features, store them"), cli_cmd_ingest, NULL},
    {"calibrate", "[-c CONFIG] -a ARCHIVE --baseline ID [--span N] [--jobs N]",
     SW_N_("model updating to the healthy baseline and the degradation curve beta(alpha)"), cli_cmd_calibrate,
     NULL},
    {"assess", "[-c CONFIG] -a ARCHIVE --period ID [--baseline ID] [-o FILE.json]",
     SW_N_("assess each span for a monitoring period"), cli_cmd_assess, NULL},
    {"report",
     "[-c CONFIG] -a ARCHIVE --period ID -o DIR [--baseline ID] [--span N] [--dpi D]\n"
     "             [--render-threads N] [--template FILE | --lang LANG] [--page-dpi D] [--no-index]",
     SW_N_("assess a period and write each span's condition report (PDF, page PNGs), figures and JSON"),
     cli_cmd_report, NULL},
    {"run",
     "[-c CONFIG] -a ARCHIVE --inbox DIR -o DIR [--jobs N]\n"
     "             | --line LINE -a ARCHIVE_DIR --inbox DIR -o DIR [--shard I/N] [--jobs N]",
     SW_N_("the nightly job: ingest what is new, calibrate, assess, report"), cli_cmd_run, NULL},
    {"index", "--line LINE -a ARCHIVE_DIR -o DIR",
     SW_N_("the overviews of a line run in shards (every bridge's and the line's)"), cli_cmd_index, NULL},
    {"passages", "-a ARCHIVE [--period ID] [--span N] [--json]",
     SW_N_("the archived passages of a period: train, speed, axles, weighed mass, flags (a table or JSON)"),
     cli_cmd_passages, NULL},
    {"trains", "learn -a ARCHIVE --passage ID --name NAME [--span N] [-o FILE]",
     SW_N_(
         "a custom train (YAML for the configuration) from a passage of a train in no library, as measured"),
     cli_cmd_trains, NULL},
    {"config", "show [-c CONFIG]", SW_N_("print the effective configuration as YAML"), cli_cmd_config, NULL},
};
#define N_COMMANDS (sizeof commands / sizeof commands[0])

static void print_help(FILE *f) {
  fprintf(
      f,
      sw_msg("strainwatch %s: condition assessment of high-speed railway bridges from train-induced strain\n"
             "\n"
             "usage: strainwatch [-q|-v] [--progress=auto|always|never] COMMAND [options]\n"
             "       strainwatch --help | --version\n"
             "\n"
             "commands:\n"),
      sw_version());
  for (size_t i = 0; i < N_COMMANDS; i++) {
    fprintf(f, "  %-10s %s\n  %-10s   %s%s\n", commands[i].name, commands[i].args, "",
            sw_msg(commands[i].summary), commands[i].run ? "" : sw_msg(" (not in this version yet)"));
  }
  fprintf(f,
          sw_msg("\n"
                 "Without -c the built-in preset '%s' (the paper's Yang Zhuang bridge) is used.\n"
                 "Options of a command: strainwatch COMMAND --help.\n"
                 "\n"
                 "exit codes: 0 success, 1 finished but some inputs were rejected, 64 usage error,\n"
                 "65 bad data, 66 missing input, 69 command not in this version, 70 internal error,\n"
                 "73 cannot create output, 74 I/O error (disk full), 75 archive busy (another run),\n"
                 "78 bad configuration\n"),
          SW_CONFIG_DEFAULT_PRESET);
}

int cli_fail(cli_globals_t *g, sw_status_t st) {
  fprintf(stderr, sw_msg("strainwatch: error: %s\n"), g->ctx.msg[0] ? g->ctx.msg : sw_status_text(st));
  return sw_status_exit_code(st);
}

int cli_usage_error(cli_globals_t *g, const char *command, const char *fmt, ...) {
  (void)g;
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "strainwatch%s%s: ", command ? " " : "", command ? command : "");
  vfprintf(stderr, sw_msg(fmt), ap);
  va_end(ap);
  /* TRANSLATORS: %s is "COMMAND " (a command's own help) or nothing (the program's) */
  fprintf(stderr, sw_msg("\n(see 'strainwatch %s--help')\n"), command ? "COMMAND " : "");
  return sw_status_exit_code(SW_EUSAGE);
}

int cli_option_error(cli_globals_t *g, const char *command, int c, char **argv) {
  if (c == ':') return cli_usage_error(g, command, "option '%s' needs a value", argv[optind - 1]);
  return cli_usage_error(g, command, "unknown option '%s'", argv[optind - 1]);
}

int cli_extra_argument(cli_globals_t *g, const char *command, const char *arg) {
  return cli_usage_error(g, command, "unexpected argument '%s'", arg);
}

sw_status_t cli_load_config(cli_globals_t *g, const char *path, sw_config_t **out) {
  return sw_pipeline_load_config(&g->ctx, path, out);
}

sw_progress_t cli_progress_mode(const cli_globals_t *g) {
  if (g->ctx.verbosity < SW_NORMAL || g->progress == CLI_PROGRESS_NEVER) return SW_PROGRESS_NONE;
  bool tty = g->progress == CLI_PROGRESS_ALWAYS || (g->progress == CLI_PROGRESS_AUTO && isatty(2));
  return tty ? SW_PROGRESS_TTY : SW_PROGRESS_LINES;
}

void cli_thread_setup(void) {
  /* HDF5 prints its error stack on stderr by default, per thread; strainwatch
   * reports errors itself */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

int sw_cli_main(int argc, char **argv) {
  /* a file size limit (ulimit -f) then fails the write with EFBIG, reported like a
   * full disk, instead of killing the process halfway through */
  signal(SIGXFSZ, SIG_IGN);
  /* the messages on stderr in the user's language (LANGUAGE, LC_MESSAGES), as UTF-8
   * whatever LC_CTYPE; only that category: numbers keep the C locale's decimal point
   * everywhere. The report's language is --lang's, by its own catalogue (sw_tr_open). */
  setlocale(LC_MESSAGES, "");
  char localedir[4096];
  sw_locale_dir(localedir, sizeof localedir);
  bindtextdomain(SW_TEXTDOMAIN, localedir);
  bind_textdomain_codeset(SW_TEXTDOMAIN, "UTF-8");
  textdomain(SW_TEXTDOMAIN);
  cli_thread_setup();
  cli_globals_t g;
  sw_ctx_init(&g.ctx);
  g.progress = CLI_PROGRESS_AUTO;
  g.argv0 = argv[0];

  /* global options stand before the command */
  int i = 1;
  for (; i < argc && argv[i][0] == '-'; i++) {
    const char *a = argv[i];
    if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
      g.ctx.verbosity = SW_QUIET;
    } else if (strcmp(a, "-v") == 0 || strcmp(a, "--verbose") == 0) {
      g.ctx.verbosity = SW_VERBOSE;
    } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      print_help(stdout);
      return 0;
    } else if (strcmp(a, "--version") == 0) {
      printf("strainwatch %s\n", sw_version());
      return 0;
    } else if (strncmp(a, "--progress=", 11) == 0) {
      const char *v = a + 11;
      if (strcmp(v, "auto") == 0)
        g.progress = CLI_PROGRESS_AUTO;
      else if (strcmp(v, "always") == 0)
        g.progress = CLI_PROGRESS_ALWAYS;
      else if (strcmp(v, "never") == 0)
        g.progress = CLI_PROGRESS_NEVER;
      else
        return cli_usage_error(&g, NULL, "--progress=%s: expected auto, always or never", v);
    } else {
      return cli_usage_error(&g, NULL, "unknown option '%s'", a);
    }
  }
  if (i >= argc) {
    print_help(stderr);
    return sw_status_exit_code(SW_EUSAGE);
  }
  const char *name = argv[i];
  for (size_t k = 0; k < N_COMMANDS; k++) {
    if (strcmp(commands[k].name, name) != 0) continue;
    if (!commands[k].run) {
      fprintf(stderr, sw_msg("strainwatch: '%s' is not in this version yet (it arrives with %s)\n"), name,
              commands[k].arrives);
      return sw_status_exit_code(SW_EUNAVAILABLE);
    }
    return commands[k].run(&g, argc - i, argv + i);
  }
  return cli_usage_error(&g, NULL, "unknown command '%s'", name);
}

int cli_check_request(cli_globals_t *g, const char *command, const char *period, const char *baseline,
                      const char *archive) {
  long long t0, t1;
  sw_period_unit_t u;
  sw_time_range_t tr[SW_BASELINE_MAX_RANGES];
  size_t ntr;
  if ((period && sw_period_parse(&g->ctx, period, &t0, &t1, &u) != SW_OK) ||
      (baseline && sw_baseline_parse(&g->ctx, baseline, tr, SW_BASELINE_MAX_RANGES, &ntr) != SW_OK))
    return cli_usage_error(g, command, "%s", g->ctx.msg);
  FILE *probe = fopen(archive, "rb");
  if (!probe)
    return cli_fail(g, sw_fail(&g->ctx, SW_ENOINPUT, "%s: no such archive (ingest creates it)", archive));
  fclose(probe);
  return 0;
}
