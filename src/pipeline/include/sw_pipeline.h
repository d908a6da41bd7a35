/* The pipeline: every stage of strainwatch as a C function — simulate, ingest,
 * calibrate, assess, report, the nightly run (one archive, a line, a shard), the
 * line's overviews, the demo and the list of archived passages. Each takes an
 * options struct (set up by its _init function) and returns a status with the
 * message on the context, as the rest of the library does; the command line
 * (src/cli) only parses options into these structs, calls one of them and maps the
 * status to an exit code.
 *
 * The stages that write files print the paths written, one a line, on the stream
 * `out` of their options (NULL: not printed); log and progress lines go to the
 * context's log at its verbosity. Library-global state (HDF5's error printing, the
 * Mesa driver's environment) is the caller's: stages that start threads call the
 * options' thread_init in each of them. Only src/cli uses this module. */
#ifndef SW_PIPELINE_H
#define SW_PIPELINE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include <jansson.h>

#include "sw_assess.h"
#include "sw_config.h"
#include "sw_core.h"
#include "sw_io.h"
#include "sw_model.h"

/* How progress is shown on stderr: not at all, as a line redrawn in place (a
 * terminal), or one line per step (a log file). */
typedef enum sw_progress { SW_PROGRESS_NONE, SW_PROGRESS_TTY, SW_PROGRESS_LINES } sw_progress_t;

/* Called first in every thread a stage starts (library-global per-thread state). */
typedef void (*sw_thread_init_fn)(void);

/* Loads the configuration at path, or the built-in preset when path is NULL. */
sw_status_t sw_pipeline_load_config(sw_ctx_t *ctx, const char *path, sw_config_t **out);
/* The time printed as "generated" in reports: SOURCE_DATE_EPOCH when set (the same
 * bytes on a rerun), otherwise now; "2026-11-30 06:00 UTC". SW_EUSAGE if malformed. */
sw_status_t sw_pipeline_generated_time(sw_ctx_t *ctx, char *buf, size_t n);

/* ---- trains learn: a custom train from a passage measured at ingest ---- */

/* The longest train name of a configuration (config/validate.c's rule). */
#define SW_TRAINS_LEARN_MAX_NAME 32
/* A train of one measured vehicle has no gap to a neighbour that would say where its
 * ends are: they are put this far beyond its outer axles (m), about the distance from
 * the coupler to the first axle of the library's passenger cars (2.5-3.2 m). */
#define SW_TRAINS_LEARN_END_M 2.5

typedef struct sw_trains_learn_options {
  const char *archive; /* required; must exist */
  const char *passage; /* the passage id, required */
  unsigned span;       /* the passage's span when it was recorded on several (0: its only one) */
  const char *name;    /* the new train's name, required (letters, digits, '_', '-', '.') */
  const char *output;  /* the YAML written there atomically, its path printed on out; NULL: on out */
  FILE *out;
} sw_trains_learn_options_t;

void sw_trains_learn_options_init(sw_trains_learn_options_t *o);

/* The YAML of a configuration's trains: list with one train, name, made from the
 * measured layout of passage f (README, "trains learn"): one car per measured
 * vehicle, axle positions from the car front rounded to millimetres, its measured
 * static axle loads (N); each car ends halfway across the gap to the next vehicle's
 * axles, the outer ends of the train as far beyond the outer axles as the half gap
 * next to them (SW_TRAINS_LEARN_END_M for one vehicle), so the cars' lengths and
 * positions give back the measured axle spacings. The source says where the train
 * was measured. *yaml malloc'd, the caller frees. SW_EUSAGE: a bad name; SW_EDATA:
 * f is of a known train (named in the message), not identified, without a measured
 * layout, or with an axle load not measured. */
sw_status_t sw_trains_learn_yaml(sw_ctx_t *ctx, const sw_passage_features_t *f, const char *name,
                                 char **yaml);

/* Finds the passage in the archive and writes its train's YAML (sw_trains_learn_yaml).
 * SW_ENOINPUT: no archive; SW_EDATA: no such passage (on the span asked), and the
 * errors of sw_trains_learn_yaml; SW_EUSAGE: a bad name, or the passage is on
 * several spans and no span was given; SW_ECANTCREAT, SW_EIO: the output. */
sw_status_t sw_pipeline_trains_learn(sw_ctx_t *ctx, const sw_trains_learn_options_t *o);

/* ---- passages: the archived passages of a period, listed ---- */

typedef struct sw_passages_options {
  const sw_config_t *config; /* borrowed; or NULL: config_path's, when given */
  const char *config_path;   /* NULL with config NULL: no configuration, the flags' default levels */
  const char *archive;       /* required; must exist */
  const char *period;        /* NULL: every period */
  unsigned span;             /* 0: every span */
  bool json;                 /* a JSON array instead of the table */
  FILE *out;                 /* where the list goes (NULL: nowhere) */
} sw_passages_options_t;

void sw_passages_options_init(sw_passages_options_t *o);
/* Lists the archived passages of the period and span, ordered by start time (README,
 * "passages"): a table, one line a passage, and a summary line, or a JSON array of
 * objects with their axles and vehicles. No passages is no error: an empty list, and
 * a note on the context's log naming the periods the archive has. SW_EUSAGE: a
 * malformed period; SW_ENOINPUT: no archive; SW_EIO: the output. */
sw_status_t sw_pipeline_passages(sw_ctx_t *ctx, const sw_passages_options_t *o);

/* ---- simulate: a period of passages written as record files ---- */

/* Whether the simulated world has seasons: as the configuration's environment
 * says, or never (simulate --environment none). */
typedef enum sw_environment_mode { SW_ENVIRONMENT_CONFIG, SW_ENVIRONMENT_NONE } sw_environment_mode_t;

typedef struct sw_simulate_options {
  const char *config_path; /* NULL: the built-in preset */
  const char *out_dir;     /* required */
  const char *period;      /* NULL: the month of SOURCE_DATE_EPOCH, else the current month */
  size_t passages;         /* 30 */
  unsigned long long seed; /* 1 */
  const char *train;       /* pins, NULL / NAN / -1: the configuration's traffic mix */
  double speed_mps;
  int load;                  /* sw_load_class_t or -1 */
  const char *const *damage; /* n_damage damage specs "span=S,x=X,length=L,alpha=A" */
  size_t n_damage;
  double noise_ue, drift_ue, offset_ue; /* NAN: the configuration's */
  const char *const *sensor_fault;      /* n_sensor_fault gauge faults "S16:gain=1.25[,from=2026-11]" */
  size_t n_sensor_fault;                /* (sw_sensor_fault_parse; README, simulate) */
  const char *irregularity;             /* tbt3352|german-low|german-high|none; NULL: the configuration's */
  double temperature_c; /* NAN: the environment's; else the girder pinned here (-80 to 100 degC) */
  sw_environment_mode_t environment; /* SW_ENVIRONMENT_CONFIG; a pinned temperature applies either way */
  bool truth;                        /* also the truth files */
  bool hdf5;                         /* records as HDF5 instead of CSV */
  long jobs;                         /* threads (the processors) */
  sw_progress_t progress;
  sw_thread_init_fn thread_init;
  FILE *out; /* the paths written */
} sw_simulate_options_t;

#define SW_SIMULATE_MAX_DAMAGE 64
#define SW_SIMULATE_MAX_FAULTS 64

void sw_simulate_options_init(sw_simulate_options_t *o);
/* Simulates and writes the passages. SW_EUSAGE: the options are wrong (nothing
 * written), the message saying which. */
sw_status_t sw_pipeline_simulate(sw_ctx_t *ctx, const sw_simulate_options_t *o);

/* ---- ingest: files in, features and rejections into the archive (ingest.c) ---- */

typedef struct sw_ingest_stats {
  size_t files;      /* record files seen */
  size_t ingested;   /* passages added */
  size_t duplicates; /* files already in the archive */
  size_t rejected;   /* files turned away (each logged and archived with its reason) */
  size_t skipped;    /* truth files and files that are not records */
  size_t bytes;      /* bytes of record files read */
} sw_ingest_stats_t;

/* the most workers (and extractors) of sw_ingest_paths: the pool's maximum */
#define SW_INGEST_MAX_WORKERS SW_POOL_MAX_THREADS

/* Whose a record is when the archives of several spans share an inbox (a line run
 * with an archive per span): asked for every record read with its bridge and span,
 * and with bridge NULL for a file that could not be read as a record. */
typedef enum sw_ingest_claim {
  SW_CLAIM_TAKE,   /* this archive's: ingested (or rejected for what is wrong with it) */
  SW_CLAIM_SKIP,   /* another archive's: left alone, counted as skipped */
  SW_CLAIM_REJECT, /* nobody's, and this archive keeps such: rejected with the reason written into why */
} sw_ingest_claim_t;

typedef struct sw_ingest_filter {
  sw_ingest_claim_t (*claim)(void *user, const char *path, const char *bridge, unsigned span, char *why,
                             size_t n);
  void *user;
} sw_ingest_filter_t;

/* Ingests the records at paths (files, or folders searched recursively in name
 * order) into the archive: each record in one transaction, a file already
 * archived (by content) skipped as a duplicate, a bad record logged on ctx->log,
 * archived with its reason and counted, never stopping the others. Files are read
 * and reduced to features by n_workers threads, one extractor each (x[0..n-1]),
 * and archived in file order, so the archive does not depend on n_workers.
 * With a filter (NULL: every record is this archive's) only the records it claims
 * are taken. Returns SW_OK when every file was handled (even if some were
 * rejected), an error only when the archive itself fails. */
sw_status_t sw_ingest_paths(sw_ctx_t *ctx, sw_archive_t *a, sw_extractor_t *const *x, size_t n_workers,
                            const sw_config_t *cfg, const sw_ingest_filter_t *filter,
                            const char *const *paths, size_t n_paths, sw_ingest_stats_t *stats);

/* ---- ingest: records in, features out, into the archive ---- */

typedef struct sw_ingest_options {
  const char *config_path;   /* NULL: the built-in preset (unless config) */
  const sw_config_t *config; /* used instead of config_path when set */
  const char *archive;       /* created if missing */
  const char *const *paths;  /* files or folders */
  size_t n_paths;
  long jobs;                        /* worker threads (the processors), at most SW_INGEST_MAX_WORKERS */
  const sw_ingest_filter_t *filter; /* NULL: every record */
} sw_ingest_options_t;

void sw_ingest_options_init(sw_ingest_options_t *o);
/* Ingests; the statistics are logged and returned. */
sw_status_t sw_pipeline_ingest(sw_ctx_t *ctx, const sw_ingest_options_t *o, sw_ingest_stats_t *stats);

/* ---- calibrate: model updating to a baseline period and beta(alpha) ---- */

typedef struct sw_calibrate_options {
  const char *config_path;
  sw_config_t *config; /* used instead of config_path when set (e.g. fewer degrees) */
  const char *archive;
  const char *baseline;   /* the period */
  unsigned span;          /* 0: every span with passages in it */
  long jobs;              /* threads (the processors, at most 64) */
  sw_progress_t progress; /* shown when SW_PROGRESS_TTY */
  FILE *out;              /* each span's summary */
} sw_calibrate_options_t;

typedef struct sw_calibrate_result {
  size_t n_calibrated, n_failed;
} sw_calibrate_result_t;

void sw_calibrate_options_init(sw_calibrate_options_t *o);
/* SW_EDATA when no span had passages of the baseline or some could not be
 * calibrated (each logged). result may be NULL. */
sw_status_t sw_pipeline_calibrate(sw_ctx_t *ctx, const sw_calibrate_options_t *o,
                                  sw_calibrate_result_t *result);

/* ---- assess: a span, a period ---- */

/* One span's assessment for a period: its JSON, the assessment, the baseline used
 * and the rejections counted; with keep set before the call, also the passages and
 * calibration it was made from (for the report's figures). */
typedef struct sw_span_result {
  bool keep;
  const sw_train_library_t *lib; /* given: the train library for the gauges' sensitivities (NULL: loaded
                                    for the call) */
  json_t *json;                  /* NULL: the span has no passages in the period */
  sw_span_assessment_t *assessment;
  char baseline[SW_ID_MAX]; /* a period, or ranges and lists of them (sw_baseline_parse) */
  long long rejected;
  sw_span_calibration_t cal;
  bool have_cal;
  sw_passage_features_t **cur, **base;
  size_t nc, nb;
} sw_span_result_t;

/* Assesses span sp for period against baseline (NULL: that of its latest
 * calibration). */
sw_status_t sw_pipeline_assess_span(sw_ctx_t *ctx, sw_archive_t *a, const sw_config_t *cfg,
                                    const sw_bridge_model_t *model, const sw_code_table_t *codes,
                                    const sw_sn_table_t *sn, const sw_span_model_t *sp, const char *period,
                                    const char *baseline, sw_span_result_t *res);
/* Stores it in the archive's assessments. */
sw_status_t sw_pipeline_store_assessment(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                         const char *period, const sw_span_result_t *res);
void sw_span_result_free(sw_span_result_t *res);

typedef struct sw_assess_options {
  const char *config_path;
  const sw_config_t *config; /* used instead of config_path when set */
  const char *archive;
  const char *period;
  const char *baseline; /* NULL: each span's latest calibration */
  const char *output;   /* the JSON written there atomically; NULL: not written */
} sw_assess_options_t;

void sw_assess_options_init(sw_assess_options_t *o);
/* Assesses every span with passages in the period, stores the assessments and
 * returns the assessment JSON (README, "assess") in *result (json_decref it; may be
 * NULL). SW_EDATA when no span has passages in the period. */
sw_status_t sw_pipeline_assess(sw_ctx_t *ctx, const sw_assess_options_t *o, json_t **result);

/* ---- report: a span-period or a period's spans ---- */

typedef struct sw_report_options {
  const char *config_path;
  const char *archive;
  const char *period;
  const char *baseline;      /* NULL: each span's latest calibration */
  const char *out_dir;       /* OUT/<bridge>/span-<n>/<period>/ */
  unsigned span;             /* 0: every span with passages in the period */
  int dpi;                   /* of the PNG figures (150) */
  int page_dpi;              /* of the page PNGs (100) */
  const char *template_path; /* NULL: the built-in template of lang */
  const char *lang;          /* NULL: en */
  bool index;                /* also the bridge's overview (true) */
  FILE *out;                 /* the paths written */
} sw_report_options_t;

typedef struct sw_report_result {
  size_t n_spans, n_written;
} sw_report_result_t;

void sw_report_options_init(sw_report_options_t *o);
/* The caller has set up the renderer's environment (sw_render_setup_env). result
 * may be NULL. */
sw_status_t sw_pipeline_report(sw_ctx_t *ctx, const sw_report_options_t *o, sw_report_result_t *result);

/* ---- the overviews of a line ---- */

/* The archive of one span of a line: ADIR/<bridge>/span-<n>.sqlite. */
sw_status_t sw_pipeline_unit_archive(sw_ctx_t *ctx, char *buf, size_t n, const char *adir, const char *bridge,
                                     unsigned span);
/* OUT/<bridge>/index.json and index.pdf for every bridge, OUT/index.json and
 * index.pdf, from the span archives under adir, and the static site in language lang
 * (NULL: en; the built-in template of lang with its catalogue's labels); the paths
 * printed on out. */
sw_status_t sw_pipeline_line_index(sw_ctx_t *ctx, const sw_line_t *line, const char *adir,
                                   const char *out_dir, const char *lang, FILE *out);

typedef struct sw_index_options {
  const char *line_path;
  const char *archive_dir;
  const char *out_dir;
  const char *lang; /* the site's language (NULL: en) */
  FILE *out;
} sw_index_options_t;

void sw_index_options_init(sw_index_options_t *o);
sw_status_t sw_pipeline_index(sw_ctx_t *ctx, const sw_index_options_t *o);

/* ---- telling someone: the notify command and mail (issue 24, pl_notify.c) ---- */

/* One event: a span's condition changed (old "" when the span had no assessment
 * before), or a gauge needs attention (sensor; the conditions ""). reasons is one
 * line, '; '-separated. The paths NULL: those of the report in the notifier's
 * out_dir (OUT/<bridge>/span-<n>/<period>/report.pdf, assessment.json). */
typedef struct sw_notify_event {
  sw_notify_on_t kind;
  const char *bridge;
  unsigned span;
  const char *period;
  const char *old_condition, *new_condition;
  const char *sensor;
  const char *reasons;
  const char *report_pdf, *assessment_json;
} sw_notify_event_t;

/* Where a run's notifications go: a bridge's notify section, the archive that keeps
 * what was told (NULL: nothing kept, nothing looked up), the output folder of the
 * reports, and the summary's arrays each notification and failure is appended to
 * (borrowed; NULL: none). sent and failed count. */
typedef struct sw_notifier {
  const sw_cfg_notify_t *cfg;
  sw_archive_t *archive;
  const char *out_dir;
  json_t *notified, *errors;
  size_t sent, failed;
} sw_notifier_t;

/* Tells about ev, as configured: the command run with the event in its environment
 * (SW_EVENT, SW_BRIDGE, SW_SPAN, SW_PERIOD, SW_OLD_CONDITION, SW_NEW_CONDITION,
 * SW_SENSOR, SW_REASONS, SW_REASON_COUNT, SW_REPORT, SW_ASSESSMENT; README, "Telling
 * someone"), killed after notify.timeout_s, and the mail through sendmail -t -oi;
 * then the notification recorded in the archive. Nothing when the configuration
 * tells nobody or not about events of this kind. The command's or the mail's failure
 * (not found, an exit status other than 0, a timeout) is logged and counted, not
 * returned; only the archive's failures and SW_ENOMEM are. No check of what was told
 * before: sw_notify_condition and sw_notify_gauge decide that. */
sw_status_t sw_notify_event(sw_ctx_t *ctx, sw_notifier_t *n, const sw_notify_event_t *ev);

/* The span's assessment of period has come to new_condition: compared with what was
 * last told about this period, else with the latest stored assessment of an earlier
 * period (a first assessment is a change unless good); when it differs (*changed)
 * sw_notify_event tells about it. old_condition gets the condition compared with
 * ("" none). Call it after the assessment is stored. */
sw_status_t sw_notify_condition(sw_ctx_t *ctx, sw_notifier_t *n, const char *bridge, unsigned span,
                                const char *period, const char *new_condition, const char *reasons,
                                bool *changed, char *old_condition, size_t old_len);

/* A gauge of the span needs attention in period, for reasons ('; '-separated): told
 * once per gauge and period (the archive's notifications say whether it was). */
sw_status_t sw_notify_gauge(sw_ctx_t *ctx, sw_notifier_t *n, const char *bridge, unsigned span,
                            const char *period, const char *sensor, const char *reasons);

/* ---- the nightly run ---- */

typedef struct sw_run_options {
  const char *config_path; /* one archive: the bridge's configuration */
  const char *archive;     /* one archive; with line_path the folder of the span archives */
  const char *inbox;
  const char *out_dir;
  const char *line_path; /* NULL: one archive */
  sw_shard_t shard;      /* with line_path: the share of the spans ({0, 1}: all) */
  bool sharded;          /* no overviews (they come from sw_pipeline_index) */
  long jobs;             /* threads; 0 (one archive only): the processors */
  const char *lang;      /* the reports' and the site's language (NULL: en) */
  sw_progress_t progress;
  FILE *out;                /* the paths of the reports (and overviews) */
  const char *summary_path; /* the night's summary; NULL: OUT/run-summary.json (a shard's:
                               OUT/run-summary-I-of-N.json) */
} sw_run_options_t;

/* How the reports went. */
typedef struct sw_run_result {
  size_t due, written, failed, uncalibrated;
  sw_status_t worst;              /* the status of the first failure, else SW_OK */
  bool rejected;                  /* records were rejected */
  size_t notified, notify_failed; /* events told about; failed commands and mails among them */
} sw_run_result_t;

void sw_run_options_init(sw_run_options_t *o);
/* Ingests what is new, calibrates what is due, reports what changed, tells about
 * the changes (the configuration's notify section: sw_notify_condition) and writes
 * the night's summary (summary_path). A failure of
 * one span (logged and counted in result) does not stop the others; a failure
 * returned stops the run. The caller has set up the renderer's environment. */
sw_status_t sw_pipeline_run(sw_ctx_t *ctx, const sw_run_options_t *o, sw_run_result_t *result);

/* ---- the demo ---- */

typedef struct sw_demo_options {
  const char *out_dir; /* strainwatch-demo */
  sw_progress_t progress;
  sw_thread_init_fn thread_init;
  FILE *out; /* where the reports are */
} sw_demo_options_t;

#define SW_DEMO_STEP_MAX 160 /* a step's name, as shown */
typedef struct sw_demo_result {
  char failed_step[SW_DEMO_STEP_MAX]; /* "", or the step that failed, in the messages' language (the
                                          status and message are its own) */
  bool rejected;                      /* the step failed as records were rejected (the status is SW_OK) */
} sw_demo_result_t;

void sw_demo_options_init(sw_demo_options_t *o);
/* The whole pipeline on the built-in bridge: a healthy month and a degraded one
 * simulated into OUT/records/, ingested into OUT/archive.db, calibrated, assessed
 * and reported into OUT/reports/. The caller has set up the renderer's environment. */
sw_status_t sw_pipeline_demo(sw_ctx_t *ctx, const sw_demo_options_t *o, sw_demo_result_t *result);

/* The demo's scenario (its help text names them). */
#define SW_DEMO_BASELINE "2026-09"
#define SW_DEMO_PERIOD "2026-11"
#define SW_DEMO_PASSAGES 30

#endif
