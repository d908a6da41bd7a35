/* strainwatch configuration: the YAML file (or built-in preset) loaded through
 * libcyaml into plain structs, validated with FILE:LINE:COLUMN messages, documented
 * defaults filled in, and printed back as YAML ("config show"). */
#ifndef SW_CONFIG_H
#define SW_CONFIG_H

#include <stdbool.h>
#include <stdio.h>

#include "sw_core.h"

/* Name of the built-in preset used when no -c is given. */
#define SW_CONFIG_DEFAULT_PRESET "yang-zhuang"

typedef enum sw_bearing { SW_BEARING_FIXED, SW_BEARING_SLIDING } sw_bearing_t;

typedef enum sw_plate_role {
  SW_PLATE_TOP,    /* top slab (deck) */
  SW_PLATE_WEB,    /* webs */
  SW_PLATE_BOTTOM, /* bottom slab: the flange that damage zones degrade */
  SW_PLATE_OTHER,
} sw_plate_role_t;

/* One plate of the layered box section: a rectangle width_m wide (horizontal) and
 * thickness_m tall (vertical), centroid z_m above the soffit, Young's modulus E_Pa.
 * Webs are one plate of the summed web width. */
typedef struct sw_cfg_plate {
  char *name;
  sw_plate_role_t role;
  double width_m;
  double thickness_m;
  double z_m;
  double E_Pa;
} sw_cfg_plate_t;

typedef struct sw_cfg_section {
  sw_cfg_plate_t *plates;
  unsigned plates_count;
  double mass_kg_m;        /* total mass per metre: girder, track, fittings */
  double damping_ratio;    /* modal damping ratio of every mode */
  double stiffness_factor; /* effective-stiffness calibration factor on EI */
} sw_cfg_section_t;

typedef struct sw_cfg_bearings {
  sw_bearing_t start; /* at x = 0 of the span (the end a train in the "up" direction reaches first) */
  sw_bearing_t end;
} sw_cfg_bearings_t;

/* A simply supported girder. Per-span overrides of the section's mass, damping and
 * stiffness factor are used when set (has_* flags) — model updating sets them. */
typedef struct sw_cfg_span {
  double length_m; /* girder length */
  double span_m;   /* calculation span, bearing to bearing */
  sw_cfg_bearings_t bearings;
  double stiffness_factor;
  double mass_kg_m;
  double damping_ratio;
  bool has_stiffness_factor, has_mass, has_damping;
} sw_cfg_span_t;

typedef struct sw_cfg_bridge {
  char *name;
  double joint_gap_m; /* gap between the ends of neighbouring girders */
  sw_cfg_section_t section;
  sw_cfg_span_t *spans;
  unsigned spans_count;
} sw_cfg_bridge_t;

/* What a sensor measures (the record's channel kinds, sw_io.h), or for a column of
 * a logger's export: SW_CFG_KIND_IGNORE, skipped. */
typedef enum sw_cfg_kind {
  SW_CFG_KIND_STRAIN,
  SW_CFG_KIND_DISPLACEMENT,
  SW_CFG_KIND_TEMPERATURE,
  SW_CFG_KIND_ACCELERATION,
  SW_CFG_KIND_IGNORE
} sw_cfg_kind_t;

/* A sensor: a strain gauge (kind strain, the default) or a displacement, temperature
 * or acceleration sensor. x_m from the fixed bearing of its span; for a strain
 * gauge fibre "bottom" (the soffit) or a height above the soffit in metres and
 * gauge_m its gauge length (neither for the other kinds). Only strain gauges make
 * the model's span sensors. */
typedef struct sw_cfg_sensor {
  char *id;
  unsigned span; /* 1-based */
  double x_m;
  char *fibre;
  double gauge_m;
  sw_cfg_kind_t kind;
  double fibre_z_m; /* derived: height above the soffit (0 for "bottom") */
} sw_cfg_sensor_t;

/* A zone of the bottom flange whose modulus is reduced by the fraction alpha. */
typedef struct sw_cfg_damage {
  unsigned span;
  double x_m; /* centre, from the fixed bearing */
  double length_m;
  double alpha; /* in [0, 0.95] */
} sw_cfg_damage_t;

typedef struct sw_cfg_mesh {
  double max_element_m; /* longest finite element */
  unsigned modes;       /* modes computed per span */
} sw_cfg_mesh_t;

/* Traffic mix of simulated periods (filled by the simulator issue). */
typedef struct sw_cfg_train_share {
  char *name;
  double share;
} sw_cfg_train_share_t;

typedef struct sw_cfg_traffic {
  sw_cfg_train_share_t *trains;
  unsigned trains_count;
  double speed_min_mps;
  double speed_max_mps;
  sw_cfg_train_share_t *loads; /* passenger load classes and their shares */
  unsigned loads_count;
} sw_cfg_traffic_t;

typedef enum sw_track_model { SW_TRACK_CRTS3 } sw_track_model_t;
typedef enum sw_contact { SW_CONTACT_ELASTIC, SW_CONTACT_RIGID } sw_contact_t;

typedef struct sw_cfg_track {
  sw_track_model_t model; /* "crts3": CRTS III slab track (paper Table 3) */
  sw_contact_t contact;   /* "elastic" (visco-elastic element) or "rigid" */
} sw_cfg_track_t;

typedef enum sw_spectrum {
  SW_SPECTRUM_TBT3352,     /* Chinese ballastless track, TB/T 3352-2014 */
  SW_SPECTRUM_GERMAN_LOW,  /* German high-speed, low interference */
  SW_SPECTRUM_GERMAN_HIGH, /* German high-speed, high interference */
  SW_SPECTRUM_NONE,
} sw_spectrum_t;

typedef struct sw_cfg_irregularity {
  sw_spectrum_t spectrum;
  double min_wavelength_m;
  double max_wavelength_m;
} sw_cfg_irregularity_t;

typedef struct sw_cfg_records {
  double rate_hz;
  double window_s;
  double trigger_distance_m;
  double noise_ue;
  double drift_ue;
  double offset_ue; /* standard deviation of the sensors' zero offsets in simulated records */
  char *dialect;    /* "strainwatch-record 1" */
} sw_cfg_records_t;

/* Time integration of the simulator. */
typedef struct sw_cfg_simulation {
  double step_s;       /* Newmark step; 0: a quarter of the record's sample interval */
  double approach_m;   /* cars start in static equilibrium this far before the bridge */
  double modes_max_hz; /* bridge modes integrated; the rest added quasi-statically */
} sw_cfg_simulation_t;

typedef enum sw_period_kind { SW_PERIOD_MONTH, SW_PERIOD_WEEK, SW_PERIOD_DAY } sw_period_kind_t;

/* Degradation calibration (strainwatch calibrate): degrees simulated at every sensor. */
typedef struct sw_cfg_calibration {
  double alpha_min_pct, alpha_max_pct, alpha_step_pct; /* 5, 50, 5 */
  double zone_length_m;   /* length of the simulated degradation zone, centred on the sensor (1.0) */
  unsigned fit_degree;    /* of the least-squares beta(alpha) polynomial: 1 or 2 (2, as the paper) */
  double model_sigma_pct; /* what the calibrated model leaves out (drift removal, dynamics), as a standard
                             uncertainty of the index in percentage points, added to every interval (0.5) */
} sw_cfg_calibration_t;

typedef struct sw_cfg_assessment {
  sw_period_kind_t period;       /* how passages are grouped into monitoring periods */
  double alert_alpha_pct;        /* condition alert when some degradation degree reaches this (25) */
  double watch_alpha_pct;        /* condition watch when some degree reaches this (10) */
  bool watch_on_f1_drop;         /* condition watch when f1 dropped significantly (true) */
  double beta_max_halfwidth_pct; /* α from the strain mode is given when its 95 % interval's half-width is at
                                    most this (percentage points of α; 7.5, half the gap watch to alert) */
  double fault_separation_z;     /* a line of evidence tells degradation from a gauge fault when their
                                    predictions lie this many standard errors apart (3.92 = 2 × 1.96) */
  double redundant_within_m;     /* two gauges this close along the span watch the same section (0.1) */
  sw_cfg_calibration_t calibration;
  char *
      baseline; /* the healthy baseline period ("2026-10"), calibrated by 'run' once it is over; NULL: none */
} sw_cfg_assessment_t;

/* A fatigue resistance (S-N) curve of steel (assets/codes/fatigue-sn.yaml, or the
 * configuration's fatigue.curves): through (N_ref, delta_sigma_ref_MPa) with slope m1
 * (delta_sigma^m1 N constant) up to N_knee, m2 from there to N_cutoff, no damage below
 * the cut-off's range; N_knee 0: one slope; N_cutoff 0: no cut-off. gamma_M divides the
 * resistance, gamma_F multiplies the measured ranges (1 when not given). */
typedef struct sw_cfg_sn_curve {
  char *id, *name, *source;
  double N_ref, delta_sigma_ref_MPa, m1, N_knee, m2, N_cutoff;
  double gamma_M, gamma_F;
} sw_cfg_sn_curve_t;

/* A fatigue detail of a span (issue 20): a prestressing tendon, a reinforcing bar, a
 * steel detail. Its stress is E_Pa times the strain either of a gauge on the detail
 * itself (gauge) or, without one, at (x_m, z_m) by plane sections through the span's
 * strain distribution (curvatures of the span's usable gauges, interpolated along the
 * span to x_m, zero at the bearings, times the distance of z_m from the neutral axis). */
typedef struct sw_cfg_fatigue_detail {
  char *name;
  unsigned span;           /* 1-based */
  double x_m;              /* from the fixed bearing of its span, as a sensor's x_m; NAN with gauge */
  double z_m;              /* height above the soffit (m); NAN with gauge */
  char *gauge;             /* a strain gauge of the span on the detail, or NULL */
  double E_Pa;             /* the detail's steel modulus */
  char *curve;             /* an S-N curve: an id of assets/codes/fatigue-sn.yaml or of fatigue.curves */
  double gamma_M, gamma_F; /* partial factors replacing the curve's (0: the curve's) */
} sw_cfg_fatigue_detail_t;

/* Fatigue of the configured details (issue 20); no details: nothing counted. */
typedef struct sw_cfg_fatigue {
  sw_cfg_sn_curve_t *curves; /* user-defined S-N curves, beside the asset's ids */
  unsigned curves_count;
  sw_cfg_fatigue_detail_t *details;
  unsigned details_count;
  double traffic_growth;   /* yearly growth of the traffic and so of the damage rate (0; 0.02: 2 % a year) */
  double trains_per_day;   /* the line's traffic when the archive holds only a sample of it (0: the
                              archived passages are all the period's traffic) */
  double damage_before;    /* Miner's sum done before the first archived period (0) */
  double damage_watch;     /* condition watch when a detail's cumulative damage reaches this (0.5) */
  double life_watch_years; /* condition watch when a detail's remaining life falls below this (20) */
  double life_cap_years;   /* remaining lives beyond this are reported as "more than" it (1000) */
  double gate_noise;       /* reversals smaller than this many noise levels of the detail's stress are not
                              counted (4: the hysteresis filter that keeps noise out of the cycles) */
} sw_cfg_fatigue_t;

/* How the assessment scales a passage's strain to its load (issue 21). */
typedef enum sw_load_norm {
  SW_LOAD_NORM_MEDIAN_RATIO, /* by the median ratio of the passage's strain to the baseline's (default) */
  SW_LOAD_NORM_WEIGHED,      /* by the weighed train mass over the speed, where every weighing is trusted */
} sw_load_norm_t;

/* The weighing's model uncertainty by default (weighing.model_u_pct, %): the wheels'
 * dynamic forces on the default track irregularity (0.10 % of the train mass: its
 * scatter on simulated passages with irregularity against without) and the bias
 * nothing explains (0.10 %), in quadrature (README, Weighing). */
#define SW_WEIGH_MODEL_U_PCT 0.15
/* A weighing is trusted, by default, when the train mass's standard uncertainty is at
 * most this share of it (weighing.trusted_u_pct, %). */
#define SW_WEIGH_TRUSTED_U_PCT 1.0

/* Weighing every passage (issue 21): the flags and limits on the weighed loads, and
 * the load normalisation of the assessment. */
typedef struct sw_cfg_weighing {
  double heavy_bogie_pct;   /* a bogie carrying this much more than its vehicle's others is flagged (7) */
  double imbalance_pct;     /* an axle carrying this much more than the other axles of its bogie is
                               flagged, where the data separate them (15) */
  double axle_limit_kN;     /* axles weighed above this are listed (0: no limit) */
  double vehicle_limit_t;   /* vehicles weighed above this mass are listed (0: no limit) */
  double trusted_u_pct;     /* a weighing is trusted when the train mass's standard uncertainty is at most
                               this share of it (1) */
  double model_u_pct;       /* what the moving-force model leaves out, as a standard uncertainty of every
                               load, fully correlated, beside the fit's (SW_WEIGH_MODEL_U_PCT) */
  sw_load_norm_t normalise; /* median_ratio (default) or weighed */
} sw_cfg_weighing_t;

/* The gauges' health (issue 24, README "The gauges' health"): when a gauge needs
 * attention. */
typedef struct sw_cfg_health {
  double min_usable_pct;        /* usable in fewer than this share of the period's passages (80 %) */
  double noise_factor;          /* quiet-record noise above this times the baseline's (2) ... */
  double noise_floor_ue;        /* ... and above this (0.1 µε: below it no noise matters) */
  double offset_drift_ue_month; /* zero level walking faster than this apart from the span's other
                                   gauges (15 µε a month) */
  double sensitivity_pct;       /* sensitivity against the model or the neighbours changed by more than
                                   this from the baseline's (10 %) */
  unsigned min_passages;        /* a statistic from fewer passages is not judged (5) */
} sw_cfg_health_t;

/* The health section's defaults, the values in brackets above: what validation fills
 * in for a key not given, and what the assessment uses without a configuration. */
void sw_cfg_health_default(sw_cfg_health_t *h);

/* Vertical suspension of a 10-DOF car (both rails summed), shared by cars of a kind. */
typedef struct sw_cfg_suspension {
  char *name;
  double wheelset_kg;
  double bogie_kg;
  double bogie_pitch_kgm2;
  double body_pitch_radius_m; /* radius of gyration of the car body in pitch: J = m r² */
  double k1_N_m, c1_Ns_m;     /* primary, per wheelset */
  double k2_N_m, c2_Ns_m;     /* secondary, per bogie */
} sw_cfg_suspension_t;

/* A car: axle positions from the car front and either a suspension (10-DOF car, 4
 * axles in two bogies, mass from curb_kg and passengers) or plain axle forces. */
typedef struct sw_cfg_car {
  char *name;
  double length_m;
  double *axles_m;
  unsigned axles_m_count;
  double curb_kg;
  unsigned seats;
  char *suspension;
  double *axle_loads_N;
  unsigned axle_loads_N_count;
} sw_cfg_car_t;

/* Passengers aboard per seat for each load class. */
typedef struct sw_cfg_load_factors {
  double empty, partial, normal, full;
} sw_cfg_load_factors_t;

typedef struct sw_cfg_train {
  char *name;
  char *source; /* where the numbers come from */
  double passenger_kg;
  sw_cfg_load_factors_t load_factors;
  sw_cfg_suspension_t *suspensions;
  unsigned suspensions_count;
  sw_cfg_car_t *cars;
  unsigned cars_count;
} sw_cfg_train_t;

/* An HSLM-A train of EN 1991-2 Annex E, generated from its table row. */
typedef struct sw_cfg_hslm {
  char *name;
  unsigned coaches;
  double coach_m;      /* D */
  double bogie_axle_m; /* d */
  double axle_kN;      /* P */
} sw_cfg_hslm_t;

/* The built-in train library (assets/trains/library.yaml). */
typedef struct sw_train_library {
  sw_cfg_train_t *trains;
  unsigned trains_count;
  sw_cfg_hslm_t *hslm;
  unsigned hslm_count;
  char *hslm_source;
} sw_train_library_t;

/* How a strain gauge bridge is wired (sw_bridge_t of sw_io.h, same order). */
typedef enum sw_cfg_gauge_bridge {
  SW_CFG_GAUGE_BRIDGE_NONE,
  SW_CFG_GAUGE_BRIDGE_QUARTER,
  SW_CFG_GAUGE_BRIDGE_HALF_BENDING,
  SW_CFG_GAUGE_BRIDGE_HALF_POISSON,
  SW_CFG_GAUGE_BRIDGE_FULL_BENDING,
  SW_CFG_GAUGE_BRIDGE_FULL_POISSON
} sw_cfg_gauge_bridge_t;

/* A logger's CSV export (ingest). */
typedef struct sw_cfg_column {
  char *column;       /* name in the file, with its unit or with the unit cut off (unit_in_names) */
  unsigned index;     /* instead of column: 1-based position in a file without a column line */
  char *id;           /* sensor id of the configuration (NULL: given as sensor, or an ignored column) */
  char *sensor;       /* the same, the older key: exactly one of id and sensor */
  sw_cfg_kind_t kind; /* strain (default) ... acceleration, or ignore: the column is skipped */
  char *unit;         /* the column's unit (NULL: its name's or the dialect's) */
  sw_cfg_gauge_bridge_t bridge; /* a bridge output ratio (unit V/V, mV/V) into strain */
  double gauge_factor, poisson;
  bool linearised, invert;
} sw_cfg_column_t;

/* Where a MATLAB file holds the record (sw_mat_layout_t of sw_io.h). */
typedef struct sw_cfg_matlab {
  char *labels, *data, *rate, *time, *start;
} sw_cfg_matlab_t;

typedef enum sw_cfg_format { SW_CFG_FORMAT_CSV, SW_CFG_FORMAT_MATLAB } sw_cfg_format_t;

/* Most time-stamp columns of a dialect (SW_DIALECT_MAX_TIME_COLUMNS of the reader). */
#define SW_CFG_MAX_TIME_COLUMNS 4

typedef struct sw_cfg_dialect_keys {
  char *start_utc, *passage, *train, *speed_mps, *span, *rate_hz, *bridge, *temperature_c;
} sw_cfg_dialect_keys_t;

typedef enum sw_cfg_unit {
  SW_CFG_UNIT_MICROSTRAIN,
  SW_CFG_UNIT_STRAIN,
  SW_CFG_UNIT_NANOSTRAIN
} sw_cfg_unit_t;

typedef struct sw_cfg_dialect {
  char *name;
  char *files;     /* file-name pattern (fnmatch) that selects it */
  char *delimiter; /* ",", ";", "tab" or "whitespace" */
  char *decimal;   /* "." or "," */
  unsigned header_lines;
  char *comment_prefix; /* "" for none */
  bool unit_in_names;   /* columns named "name [unit]" */
  sw_cfg_unit_t unit;
  char *time_column;   /* "" for none */
  char **time_columns; /* time-stamp columns, joined by one blank (instead of time_column) */
  unsigned time_columns_count;
  char *time_format;     /* strptime-like; "": ISO 8601 */
  char *time_zone;       /* "UTC", "Z" or a fixed offset "+08:00" */
  double time_tolerance; /* uneven stamps: fraction of the sample interval (0.1) */
  bool ignore_unknown_columns;
  double rate_hz; /* 0: from the file */
  unsigned span;  /* 0: from the file */
  char *bridge;   /* "": the configuration's bridge */
  sw_cfg_dialect_keys_t keys;
  char *sidecar; /* "": none; else the extension of a sidecar file with "key: value" lines */
  sw_cfg_column_t *columns;
  unsigned columns_count;
  unsigned time_index;     /* files without a column line: the time column's position (0: none) */
  char *rate_from;         /* "at %f Hz": the sample rate from a header line (NULL: none) */
  sw_cfg_format_t format;  /* csv (default) or matlab */
  sw_cfg_matlab_t *matlab; /* format matlab: the variables */
} sw_cfg_dialect_t;

/* The simulated world's seasons (sw_environment_at, sw_sim.h): air temperature
 * from the time stamp (yearly and daily cosines, seeded day-to-day weather), the
 * girder's effective temperature lagging it, the concrete modulus and, below
 * freezing, rotational restraint at the bearings following the girder. Defaults:
 * the README's Configuration reference and "The temperature model". */
typedef struct sw_cfg_environment {
  bool enabled;                    /* seasons in the simulated world */
  double annual_mean_c;            /* air, yearly mean */
  double annual_amplitude_c;       /* half the spread between the warmest and coldest day of the mean year */
  double coldest_day;              /* day of the year (1-365) of the mean year's coldest point */
  double daily_amplitude_c;        /* half the mean daily range */
  double warmest_hour_utc;         /* hour (UTC) of the daily maximum */
  double weather_sd_c;             /* day-to-day departures from the mean year: standard deviation */
  double weather_correlation_days; /* their correlation time (AR(1): exp(-1/days) from day to day) */
  double girder_lag_h;     /* the girder's effective temperature follows the air with this first-order lag */
  double reference_c;      /* the modulus' reference temperature (E factor 1) */
  double E_per_c;          /* relative change of the concrete modulus per degC (negative) */
  double frozen_below_c;   /* below this girder temperature bearings and track start to freeze */
  double freeze_ramp_c;    /* the restraint ramps in fully over this many degrees below it */
  double frozen_restraint; /* rotational restraint at each end at full freeze, k_rot L / EI (dimensionless) */
  double temperature_noise_c;         /* noise of the measured girder temperature (record header) */
  double temperature_channel_noise_c; /* per-sample noise of temperature channels */
} sw_cfg_environment_t;

/* What the nightly run tells someone about (notify.events, issue 24). */
typedef enum sw_notify_on {
  SW_NOTIFY_ON_CONDITION, /* a span's condition changed */
  SW_NOTIFY_ON_GAUGE,     /* a gauge needs attention */
} sw_notify_on_t;

/* The longest notify.command and the most notify.mail.to entries. */
#define SW_CFG_NOTIFY_MAX_ARGS 64
#define SW_CFG_NOTIFY_MAX_RECIPIENTS 100
/* The default of notify.mail.sendmail. */
#define SW_CFG_SENDMAIL "/usr/sbin/sendmail"

/* E-mail through the system's sendmail (notify.mail): none without recipients. */
typedef struct sw_cfg_mail {
  char **to; /* addresses */
  unsigned to_count;
  char *from;     /* the From: address; NULL: sendmail's default (the user running strainwatch) */
  char *sendmail; /* its path, run as "sendmail -t -oi" with the message on stdin */
} sw_cfg_mail_t;

/* Telling someone (README, "Telling someone"): a command run and mail sent by run
 * when a span's condition changes or a gauge needs attention. */
typedef struct sw_cfg_notify {
  char **command; /* argv, run without a shell; none: no command */
  unsigned command_count;
  sw_notify_on_t *events; /* which; default both */
  unsigned events_count;
  double timeout_s; /* the command (and sendmail) is killed after this (s) */
  sw_cfg_mail_t mail;
} sw_cfg_notify_t;

/* Whether notify tells about events of kind on (notify.events lists it). */
bool sw_config_notify_on(const sw_cfg_notify_t *n, sw_notify_on_t on);

typedef struct sw_config {
  sw_cfg_bridge_t bridge;
  sw_cfg_sensor_t *sensors;
  unsigned sensors_count;
  sw_cfg_damage_t *damage;
  unsigned damage_count;
  sw_cfg_mesh_t mesh;
  sw_cfg_traffic_t traffic;
  sw_cfg_track_t track;
  sw_cfg_irregularity_t irregularity;
  sw_cfg_records_t records;
  sw_cfg_simulation_t simulation;
  sw_cfg_environment_t environment;
  sw_cfg_assessment_t assessment;
  sw_cfg_fatigue_t fatigue;
  sw_cfg_weighing_t weighing;
  sw_cfg_notify_t notify;
  sw_cfg_health_t health;
  sw_cfg_train_t *trains; /* custom trains of this configuration */
  unsigned trains_count;
  sw_cfg_dialect_t *dialects; /* CSV exports of loggers, tried before "strainwatch-record 1" */
  unsigned dialects_count;
  char *source; /* where it came from, for messages: a path or "preset yang-zhuang" */
} sw_config_t;

/* Loads and validates a YAML configuration file. On success *out is the caller's,
 * freed with sw_config_destroy. Errors: SW_ENOINPUT (cannot read), SW_ECONFIG with
 * "FILE:LINE:COLUMN: field: what is wrong, what was expected". */
sw_status_t sw_config_load_file(sw_ctx_t *ctx, const char *path, sw_config_t **out);
/* Loads a built-in preset by name ("yang-zhuang"). */
sw_status_t sw_config_load_preset(sw_ctx_t *ctx, const char *name, sw_config_t **out);
/* Loads from memory; label names the source in messages. */
sw_status_t sw_config_load_string(sw_ctx_t *ctx, const char *yaml, size_t len, const char *label,
                                  sw_config_t **out);
/* Whether span (1-based) has at least one strain gauge (a sensor of kind strain). */
bool sw_config_span_sensed(const sw_config_t *cfg, unsigned span);
/* Frees a configuration; accepts NULL. */
void sw_config_destroy(sw_config_t *cfg);

/* Writes the effective configuration (defaults filled in) as YAML that loads back
 * to the same values. */
void sw_config_write(const sw_config_t *cfg, FILE *f);

/* Names of the built-in presets, NULL-terminated. */
const char *const *sw_config_presets(void);

/* Parses a damage SPEC "span=2,x=16.0,length=1.0,alpha=0.30" (README, A tour) and checks
 * it against the bridge of cfg. */
sw_status_t sw_config_parse_damage(sw_ctx_t *ctx, const sw_config_t *cfg, const char *spec,
                                   sw_cfg_damage_t *out);

/* ---- a railway line: several bridges, each with its own configuration ---- */

/* One bridge of a line file: its configuration file (relative to the line file's
 * folder) and, optionally, the inbox subfolder its records arrive in. */
typedef struct sw_cfg_line_bridge {
  char *config;
  char *inbox; /* relative to run's --inbox; NULL: the whole inbox */
} sw_cfg_line_bridge_t;

typedef struct sw_cfg_line {
  char *name;
  sw_cfg_line_bridge_t *bridges;
  unsigned bridges_count;
} sw_cfg_line_t;

/* A work unit of a line: one span with sensors of one bridge. */
typedef struct sw_line_unit {
  unsigned bridge; /* index into the line's bridges */
  unsigned span;   /* 1-based */
} sw_line_unit_t;

#define SW_LINE_MAX_BRIDGES 10000

typedef struct sw_line {
  sw_cfg_line_t *file;   /* as read */
  char *source;          /* the line file's path */
  char **config_path;    /* each bridge's configuration, resolved against the line file's folder */
  sw_config_t **cfg;     /* loaded and validated */
  sw_line_unit_t *units; /* bridge by bridge in file order, spans ascending */
  size_t n_units;
} sw_line_t;

/* Loads a line file ("line: {name, bridges: [{config, inbox}]}") and every bridge
 * configuration it names. Bridge names must differ, inbox subfolders stay inside
 * the inbox. Errors: SW_ENOINPUT, SW_ECONFIG located at FILE:LINE:COLUMN (a bridge
 * configuration's own errors name that file). *out freed with sw_line_destroy. */
sw_status_t sw_line_load_file(sw_ctx_t *ctx, const char *path, sw_line_t **out);
void sw_line_destroy(sw_line_t *line);

/* ---- design codes (assets/codes/design-codes.yaml) ---- */

/* a · L^b, applicable for spans in [min_span_m, max_span_m] (0 and 0: any span). */
typedef struct sw_cfg_power_law {
  double a, b, min_span_m, max_span_m;
} sw_cfg_power_law_t;

typedef struct sw_cfg_code {
  char *id, *name, *source;
  sw_cfg_power_law_t *frequency;       /* lower limit of f1 (NULL: none) */
  sw_cfg_power_law_t *frequency_short; /* lower limit for shorter spans (EN 1991-2) */
  sw_cfg_power_law_t *frequency_upper; /* upper limit of f1 */
  double deflection_ratio;             /* d_max ≤ L / ratio (0: none) */
  bool informative;                    /* reported, does not grade the bridge */
} sw_cfg_code_t;

typedef struct sw_code_table {
  sw_cfg_code_t *codes;
  unsigned codes_count;
} sw_code_table_t;

/* Loads a table of design codes from path, or the built-in one when path is NULL.
 * Caller frees with sw_code_table_destroy. */
sw_status_t sw_code_table_load(sw_ctx_t *ctx, const char *path, sw_code_table_t **out);
void sw_code_table_destroy(sw_code_table_t *t);

typedef struct sw_sn_table {
  sw_cfg_sn_curve_t *curves;
  unsigned curves_count;
} sw_sn_table_t;

/* Loads a table of S-N curves from path, or the built-in one when path is NULL; every
 * row checked (sw_sn_curve_check). Caller frees with sw_sn_table_destroy. */
sw_status_t sw_sn_table_load(sw_ctx_t *ctx, const char *path, sw_sn_table_t **out);
void sw_sn_table_destroy(sw_sn_table_t *t);
/* NULL if curve c is a usable S-N curve, else what is wrong with it ("m2 without
 * N_knee, ..."): positive reference point and slopes, a knee with its slope, a
 * cut-off beyond the knee and the reference, positive partial factors. */
const char *sw_sn_curve_check(const sw_cfg_sn_curve_t *c);

/* Loads the built-in train library. Caller frees with sw_train_library_destroy. */
sw_status_t sw_train_library_load(sw_ctx_t *ctx, sw_train_library_t **out);
void sw_train_library_destroy(sw_train_library_t *lib);

/* Effective per-span values (override or section default). */
double sw_config_span_stiffness_factor(const sw_config_t *cfg, unsigned span_index0);
double sw_config_span_mass(const sw_config_t *cfg, unsigned span_index0);
double sw_config_span_damping(const sw_config_t *cfg, unsigned span_index0);

#endif
