/* strainwatch assessment: passage features extracted from a record (this issue),
 * and later the assessment of a monitoring period. Depends on model, signal, io. */
#ifndef SW_ASSESS_H
#define SW_ASSESS_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "sw_config.h"
#include "sw_core.h"
#include "sw_io.h"
#include "sw_model.h"
#include "sw_signal.h"

/* Tunables of feature extraction, with documented defaults
 * (sw_feature_options_default). */
typedef struct sw_feature_options {
  double min_sensor_fraction; /* keep a passage when at least this share of its sensors is usable (0.5) */
  double flat_ue;             /* a channel whose sample-to-sample spread is below this is flat (1e-3 µε) */
  double clip_fraction; /* a channel with this share of samples at its extreme value is clipped (0.002) */
  double dropout_s;     /* a run of one repeated value this long is a dropout (0.05 s) */
  double max_abs_ue;    /* a channel whose median reads beyond ± this is out of range (5000 µε:
                           more than steel or concrete in a girder carries; a broken or unbalanced
                           gauge) */
  double detect_snr;    /* a passage must stand this many noise levels above the quiet record (8) */
  double edge_s;        /* a train within this of the record's start or end: record too short (0.25 s) */
  double kink_band_lo_hz, kink_band_hi_hz; /* band of the axle-kink signal (3, 25 Hz); a measured
                                              (unknown) train's band follows its speed instead */
  double speed_min_mps, speed_max_mps;     /* speeds searched (5, 150 m/s: from a freight train
                                              crawling over a bridge to high speed) */
  double axle_min_gap_m;                   /* axles closer than this are one (1.2 m) */
  double bogie_max_m;   /* measured layout: consecutive axles closer than this are one bogie (3.0 m) */
  double train_match_m; /* RMS mismatch of axle positions accepted as a train (0.25 m) */
  double
      train_max_resid; /* share of the strain a train's signature may leave unexplained beyond noise (0.05) */
  double lowpass_hz;   /* quasi-static strain for peaks and profiles (20 Hz) */
  double free_s;       /* free-vibration segment analysed after the train (4 s) */
  double free_skip_s;  /* skipped after the last axle leaves (0.1 s) */
  double free_min_snr; /* fitted first-mode amplitude (RSS over sensors) over the residual below which it is
                          weak (10) */
  size_t n_ref;        /* reference positions of the first axle past the entry bearing, in spans */
  double ref_pos[SW_MAX_REF_POSITIONS]; /* (0.5, 1.0, 1.5, ..., 4.0) */
} sw_feature_options_t;

void sw_feature_options_default(sw_feature_options_t *o);

typedef struct sw_extractor sw_extractor_t;
typedef struct sw_infl_calibration sw_infl_calibration_t; /* below, with the calibration */

/* A feature extractor for the bridge model (its spans, sensors and influence
 * lines) and the train library (the axle patterns it recognises; cfg's custom
 * trains first). Workspaces sized for records of up to max_samples samples. All
 * borrowed arguments must outlive the extractor. */
sw_status_t sw_extractor_create(sw_ctx_t *ctx, const sw_bridge_model_t *model, const sw_train_library_t *lib,
                                const sw_feature_options_t *opt, size_t max_samples, sw_extractor_t **out);
/* Another extractor like `like` (its model, options and record size) with its own
 * workspaces, sharing like's tables (the trains' patterns and templates, the influence
 * lines), which are read only: one per worker thread for a fraction of the set-up's
 * time and memory. like must outlive it; the weighing's lines are each extractor's
 * own (sw_extractor_set_weighing_lines). */
sw_status_t sw_extractor_create_like(sw_ctx_t *ctx, const sw_extractor_t *like, sw_extractor_t **out);
void sw_extractor_destroy(sw_extractor_t *x);
/* The weighing's influence lines of span `span` (1-based) from a calibration (issue 21):
 * per sensor the calibrated line where ic chose it, else the extractor's model line
 * times ic->model_ratio (the updated model's). Only the weighing uses them; the
 * recognition and the layout fit keep the model's. ic NULL or without lines: the
 * model's again. SW_EDATA when ic's lines are not the span's sensors. */
sw_status_t sw_extractor_set_weighing_lines(sw_ctx_t *ctx, sw_extractor_t *x, unsigned span,
                                            const sw_infl_calibration_t *ic);

/* Checks a record against the configuration and extracts its features. A record
 * that cannot be used is SW_EDATA with the reason in ctx (file-less: the caller
 * prefixes the file). Faulty channels are marked in the features, not rejected,
 * as long as enough sensors remain. *out is the caller's (sw_features_destroy). The
 * features' type is sw_io.h's: the archive (io, below assess) stores it. */
sw_status_t sw_extract_features(sw_ctx_t *ctx, sw_extractor_t *x, const sw_record_t *r,
                                sw_period_unit_t period_unit, sw_passage_features_t **out);

/* ---- long records of many passages ---- */

/* How a long record is split into passages (sw_record_split). */
typedef struct sw_split_options {
  double min_record_s; /* records up to this long are one passage, as today (120 s) */
  double detect_snr;   /* a second is active above the quiet level by this many spreads (8) */
  double min_share;    /* ... and by this share of the largest activity (0.02) */
  double min_rise;     /* ... and by this share of the quiet level itself (0.5): a record
                        * of steady noise has almost no spread */
  double gap_s;        /* quiet gaps up to this long do not separate passages (10 s) */
  double before_s;     /* quiet record kept before a passage (10 s) and after it (12 s), */
  double after_s;      /* at most up to the middle of the gap to the next */
  double base_s;       /* the quiet level is a running median over this long (61 s) */
} sw_split_options_t;

void sw_split_options_default(sw_split_options_t *o);

/* The passages of record r as sample ranges *out (the caller frees), *n_out of them,
 * in order: where the sign-free activity of the strain channels (the root mean
 * square, per second, of each channel less its quiet level: a running median of its
 * one-second means at first, then the level of the windows away from what stood out,
 * which follows a drift closely) stands out, grouped across short quiet gaps and
 * padded with quiet record. A record
 * no longer than min_record_s, or without any activity, is one range, the whole. A
 * passage cut by the record's start or end is a range at that edge: its extraction
 * turns it away as it does a short record. */
sw_status_t sw_record_split(sw_ctx_t *ctx, const sw_record_t *r, const sw_split_options_t *o,
                            sw_index_range_t **out, size_t *n_out);

/* ---- deflection from strain (paper §3.1, Eqs. 8-9) ---- */

#define SW_DEFLECTION_MAX_TERMS 16
/* Each refined wavenumber b_r stays within ±30 % of rπ/L, its half-wave count. */
#define SW_DEFLECTION_B_SPREAD 0.3
#define SW_DEFLECTION_FTOL 1e-10
#define SW_DEFLECTION_MAXEVAL 2000

typedef enum sw_deflection_stop {
  SW_DEFLECTION_LINEAR,          /* the sine-series least squares only (no refinement asked) */
  SW_DEFLECTION_CONVERGED,       /* NLopt converged (xtol or stopval) */
  SW_DEFLECTION_FTOL_REACHED,    /* NLopt stopped on ftol */
  SW_DEFLECTION_MAXEVAL_REACHED, /* NLopt stopped at its evaluation limit */
  SW_DEFLECTION_KEPT_LINEAR,     /* the refinement did not improve the start: kept it */
} sw_deflection_stop_t;

/* y(x) = C + Σ a_r sin(b_r x + c_r), x from the span's start bearing, m (downward). */
typedef struct sw_deflection {
  unsigned n_terms;
  double span_m;
  double C;
  double a[SW_DEFLECTION_MAX_TERMS], b[SW_DEFLECTION_MAX_TERMS], c[SW_DEFLECTION_MAX_TERMS];
  double rms_curvature; /* RMS misfit of the gauge-mean curvature at the sensors, 1/m */
  sw_deflection_stop_t stop;
} sw_deflection_t;

/* Fits the deflection curve of a simply supported span to the strain at n sensors
 * (x_m local from the start bearing, z_m the fibre's distance below the neutral
 * axis, gauge_m, strain dimensionless, tension positive): the sine-series least
 * squares, then (refine) NLopt SLSQP on all 3·n_terms + 1 parameters with zero
 * deflection at both bearings. */
sw_status_t sw_deflection_fit(sw_ctx_t *ctx, const double *x_m, const double *z_m, const double *gauge_m,
                              const double *strain, size_t n, double span_m, unsigned n_terms, bool refine,
                              sw_deflection_t *out);
/* The NLopt refinement of a fitted curve (what sw_deflection_fit does with refine). */
sw_status_t sw_deflection_refine(sw_ctx_t *ctx, sw_deflection_t *d, const double *x_m, const double *z_m,
                                 const double *gauge_m, const double *strain, size_t n);
/* Deflection at x (m, downward). */
double sw_deflection_eval(const sw_deflection_t *d, double x);
/* RMS misfit of the curve's gauge-mean curvature against −ε/z at the sensors. */
double sw_deflection_residual(const sw_deflection_t *d, const double *x_m, const double *z_m,
                              const double *gauge_m, const double *strain, size_t n);

/* ---- design-code checks (paper Table 5, EN 1991-2) ---- */

typedef enum sw_check_quantity { SW_CHECK_FREQUENCY, SW_CHECK_DEFLECTION } sw_check_quantity_t;
typedef enum sw_check_sense { SW_CHECK_AT_LEAST, SW_CHECK_AT_MOST } sw_check_sense_t;

typedef struct sw_code_check {
  const char *code, *name, *source; /* borrowed from the table */
  sw_check_quantity_t quantity;
  sw_check_sense_t sense; /* the value must be at least / at most the limit */
  double limit;           /* Hz or m */
  double value;           /* Hz or m; NAN when not measured */
  double margin;          /* share of the limit in hand: (value − limit)/limit or (limit − value)/limit */
  bool pass, evaluated, informative;
} sw_code_check_t;

/* Every check of the table that applies to a span of span_m with first frequency
 * f1_hz and mid-span deflection d_max_m (NAN: not measured, reported unevaluated).
 * Writes at most cap rows; returns how many. */
size_t sw_code_checks(const sw_code_table_t *t, double span_m, double f1_hz, double d_max_m,
                      sw_code_check_t *out, size_t cap);

/* ---- matching passages with "similar external excitations" (paper §3.2) ---- */

/* Two measured layouts (trains SW_TRAIN_UNKNOWN) are the same when they have as many
 * axles and every spacing between neighbouring axles agrees within this (m): about
 * a tenth of a 2.5-3 m bogie wheelbase and a quarter of the 1.2 m under which two
 * axles count as one (sw_feature_options_t.axle_min_gap_m), the order of the 0.25 m
 * RMS mismatch accepted for a library train (train_match_m); wagons of another
 * wheelbase or length differ by more. Or, where both passages measured the
 * spacing's standard uncertainty (axle_spacing_u_m), within SW_MATCH_LAYOUT_Z times
 * that of their difference when that is wider: on the preset's stiff 32 m girder the
 * spacings scatter 0.07-0.27 m (a standard uncertainty) about the truth, and two
 * passages of one freight train at 40 m/s had every spacing within 0.3 m of the
 * other's on none of 120 pairs (0 %; at 20 m/s 18 %, railcars 27-74 %), within the
 * uncertainties on all (98-100 %); where they are measured to a few centimetres (the
 * 16 m span of tests/test_unknown_train.c) the 0.3 m rules. Over 2 500 spacings on
 * either span the error over its uncertainty had an rms of 0.9-1.3 (1.6 for the
 * railcar at 40 m/s on the short span), so a 4-sigma difference of 61 spacings
 * parts a train from itself about once in 50 pairs. */
#define SW_MATCH_LAYOUT_TOL_M 0.3
#define SW_MATCH_LAYOUT_Z 4.0

typedef struct sw_match_options {
  double speed_band; /* a baseline passage matches when its speed is within this share (0.05) */
  double load_band;  /* ... and its load within this share (0.10): the weighed train mass where both
                        weighings are trusted and load_norm is SW_LOAD_NORM_WEIGHED, else the gross-load
                        index */
  sw_load_norm_t load_norm;
  double trusted_u;    /* as sw_locate_options_t's */
  size_t min_base;     /* a current passage with fewer matching baseline passages is unmatched (3) */
  double layout_tol_m; /* unknown trains: spacings within this (SW_MATCH_LAYOUT_TOL_M) */
} sw_match_options_t;

void sw_match_options_default(sw_match_options_t *o);

/* Whether the passage's train is one measured from the strain (SW_TRAIN_UNKNOWN). */
bool sw_match_is_unknown(const sw_passage_features_t *p);
/* Whether two passages have the same axle layout: as many axles (at least 2) and
 * every spacing of neighbouring axles within tol_m. */
bool sw_match_same_layout(const sw_passage_features_t *a, const sw_passage_features_t *b, double tol_m);

/* For each current passage, which baseline passages saw a similar excitation: the
 * same identified train (a passage whose train was not recognised matches nothing),
 * speed and load index within the bands. A train in no library (SW_TRAIN_UNKNOWN,
 * its layout measured) matches baseline passages of measured trains of the same
 * layout (sw_match_same_layout with layout_tol_m) within the speed band, and within
 * the load band when both have a load index. match[i * nb + j] is set when current
 * passage i matches baseline passage j; n_match[i] counts them, and is 0 when fewer
 * than min_base match (the passage is unmatched: counted, not used; a measured one
 * is left out of the whole assessment, see sw_span_assessment_t.n_left_out).
 * Returns the number of matched current passages. */
size_t sw_match_passages(const sw_passage_features_t *const *base, size_t nb,
                         const sw_passage_features_t *const *cur, size_t nc, const sw_match_options_t *o,
                         bool *match, size_t *n_match);

/* ---- the girder's temperature (issue 17) ----
 * A healthy span's features move with the girder's temperature: the modulus of the
 * concrete falls as it warms (every frequency with it), and below freezing the
 * bearings and the track stiffen into a restraint at the span's ends (f1 jumps up,
 * the strain shape changes). The calibration fits each feature y of the baseline's
 * passages against their measured temperature T:
 *   y(T) = c0 + c1 (T − ref) + c2 h(T),  h(T) = clamp(knee − T, 0, ramp),
 * a line above the knee, steeper below it while the ends freeze, level again at
 * full freeze; the assessment compares the residuals y − c1 (T − ref) − c2 h(T),
 * i.e. the feature at the reference temperature. */

/* One feature's model; the coefficients not fitted come from the configuration or
 * the updated model (slope_fitted, freeze_fitted false). */
typedef struct sw_temp_line {
  double c0, c1, c2;
  double sigma; /* residual scatter (1.4826 MAD) of the passages fitted */
  size_t n;     /* passages fitted (0: no model) */
  bool slope_fitted, freeze_fitted;
  double cov11, cov12, cov22; /* covariance of c1 and c2 (0 for a coefficient not fitted) */
  double x1_mean, x2_mean;    /* the fitted passages' mean T − ref and h(T) */
} sw_temp_line_t;

typedef struct sw_temperature_options {
  double reference_c; /* the features are normalised to this temperature (environment.reference_c) */
  double E_per_c;     /* relative change of the modulus per degC: f1's slope when not fitted, f1 E_per_c/2 */
  double knee_c,
      ramp_c; /* the configured freezing onset and ramp (environment.frozen_below_c, freeze_ramp_c) */
  double f1_freeze_gain;      /* f1 at full freeze over f1 unfrozen, less 1, on the updated model (0: none) */
  const double *share_freeze; /* per sensor of the baseline (its order): the location's deviation at full
                                 freeze on the updated model, NULL: none */
  double min_range_c;       /* a slope is fitted when the baseline's passages above the knee span this much */
  size_t min_side;          /* the freezing term is fitted with this many passages below the knee */
  double margin_c;          /* a period further than this outside the baseline's range is extrapolated */
  sw_load_norm_t load_norm; /* how the shares scale a passage to its load (as the location does) */
  double trusted_u; /* a weighing is trusted when the train mass's uncertainty is at most this share */
} sw_temperature_options_t;

/* reference 15 degC, E_per_c −0.002, knee 0 degC, ramp 3 degC, no model gains, slope
 * from 8 degC of range, freezing from 8 passages, margin 2 degC. */
void sw_temperature_options_default(sw_temperature_options_t *o);

typedef struct sw_temperature_model {
  size_t n; /* baseline passages with a temperature (0: no model) */
  double reference_c, knee_c, ramp_c, margin_c;
  bool knee_fitted;        /* the knee found from the data (else the configured one) */
  double t_min_c, t_max_c; /* the baseline's temperatures */
  sw_temp_line_t f1;       /* Hz, of the trusted free vibrations */
  sw_temp_line_t f1_weak;  /* Hz, of every free vibration with a frequency (the weak ones too) */
  sw_temp_line_t damping;  /* of the trusted free vibrations */
  size_t n_sensors;
  char (*sensor)[SW_ID_MAX]; /* n_sensors */
  sw_temp_line_t *share;     /* per sensor: the location's deviation (its strain area against the
                                baseline's mean, the passage's global factor removed) */
} sw_temperature_model_t;

/* Fits the model to the baseline's passages that have a temperature. tm->n 0 (and
 * SW_OK) when fewer than 3 have one; SW_ENOMEM. Free with sw_temperature_model_free. */
sw_status_t sw_temperature_fit(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                               const sw_temperature_options_t *o, sw_temperature_model_t *tm);
void sw_temperature_model_free(sw_temperature_model_t *tm);
/* The model's answer to a full freeze of span `span` (a rotational restraint κ =
 * restraint at both bearings, sw_model_conditions_t) against the free span, for the
 * freezing a baseline never saw: f1's relative rise into *f1_gain, and for each of
 * the span's n sensors (in the model's order) the location's deviation at full freeze
 * — its strain area under a load crossing the span (the influence line's area),
 * frozen over free, over the median of that ratio among the sensors carrying at
 * least a fifth of the largest area, less 1 — into share. */
sw_status_t sw_temperature_freeze_effect(sw_ctx_t *ctx, const sw_config_t *cfg, unsigned span,
                                         double restraint, double *f1_gain, double *share, size_t n);
/* The temperature part of a feature at T: y(T) − y(reference) (0 without a model or
 * a temperature). */
double sw_temp_correction(const sw_temperature_model_t *tm, const sw_temp_line_t *l, double T);
/* The variance of that correction at T against the fitted passages' mean, from the
 * coefficients' covariance: how well the baseline knows the difference. */
double sw_temp_correction_var(const sw_temperature_model_t *tm, const sw_temp_line_t *l, double T);
/* The index of sensor id in the model, or -1. */
int sw_temperature_sensor(const sw_temperature_model_t *tm, const char *id);
/* The model as JSON (a new reference) and back (SW_EDATA naming what is wrong); a
 * missing object reads as no model. */
void *sw_temperature_to_json(const sw_temperature_model_t *tm);
sw_status_t sw_temperature_from_json(sw_ctx_t *ctx, const void *json, sw_temperature_model_t *tm);

/* ---- frequency of a monitoring period against the baseline ---- */

typedef struct sw_frequency_summary {
  size_t n_used;                  /* current passages whose f1 went into the median */
  size_t n_weak;                  /* current passages with a weak free vibration (used only with from_weak) */
  bool from_weak;                 /* fewer than 3 trusted in a period: the weak ones were used too */
  double f1_hz, f1_spread_hz;     /* median first frequency, scatter (1.4826 MAD) */
  double damping, damping_spread; /* the same for the damping ratio */
  size_t base_n;                  /* baseline passages used (0: no baseline given) */
  double base_f1_hz, base_spread_hz;
  double change;    /* (f1 − base) / base */
  double z;         /* the change over its standard error from both scatters */
  bool significant; /* |z| ≥ the threshold */
  /* the girder's temperature (sw_frequency_normalise; before it: normalised false) */
  bool normalised;   /* change, z and significant are those of f1 at the reference temperature */
  bool extrapolated; /* the period's temperatures reach beyond the baseline's by more than its margin */
  double reference_c;
  double f1_normalised_hz, base_f1_normalised_hz; /* medians at the reference temperature */
  double t_min_c, t_median_c, t_max_c;            /* the period's passages' temperatures (NAN: none) */
  double base_t_min_c, base_t_max_c;
  size_t n_no_temperature;   /* period passages used without a temperature (taken as measured) */
  double change_se;          /* the standard error of change (a share of the baseline's f1; NAN: none) */
  double raw_change, raw_z;  /* change and z of the measured f1, before the normalisation */
  double extrapolation_u_hz; /* the uncertainty added for the temperature correction beyond the baseline */
} sw_frequency_summary_t;

/* Medians and scatters of f1 and damping over the passages whose free vibration is
 * trusted (not weak, finite) — over all with a finite f1 when either period has
 * fewer than 3 trusted (from_weak) — and the change against the baseline's
 * passages (base may be NULL with nb 0). The standard error of a median is taken as
 * √(π/2) σ / √n; with fewer than 3 baseline passages nothing is significant.
 * SW_EDATA when no current passage has a free-vibration frequency. */
sw_status_t sw_frequency_summary(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                                 const sw_passage_features_t *const *cur, size_t nc, double z_threshold,
                                 sw_frequency_summary_t *out);

/* The summary s (from sw_frequency_summary over the same passages) normalised to
 * the reference temperature with the calibration's model tm: each passage's f1 less
 * the model's temperature part (the trusted line, or the weak one when s used the
 * weak free vibrations), the medians of both periods, the change and its z from the
 * model's residual scatter (√(π/2) σ √(1/n_model + 1/n)), with half the correction
 * beyond the baseline's temperature range added as an uncertainty. Nothing changes
 * (normalised stays false) without a model, a baseline or temperatures. */
void sw_frequency_normalise(const sw_temperature_model_t *tm, const sw_passage_features_t *const *base,
                            size_t nb, const sw_passage_features_t *const *cur, size_t nc, double z_threshold,
                            double *work, sw_frequency_summary_t *s);

/* ---- degradation location (paper §3.2) ---- */

#define SW_LOCATE_MAX_SENSORS 1024
/* The configuration's default share (SW_WEIGH_TRUSTED_U_PCT) as a fraction. */
#define SW_TRUSTED_U (SW_WEIGH_TRUSTED_U_PCT / 100)

typedef struct sw_locate_options {
  double z_threshold; /* a sensor is flagged when its change stands this many scatters out (6) */
  double min_change;  /* ... and its strain grew by at least this share (0.02) */
  double min_level;   /* sensors carrying less than this share of the peak strain are not judged (0.2) */
  const struct sw_temperature_model *temperature; /* the shares' temperature lines to remove (NULL: none) */
  sw_load_norm_t load_norm;    /* SW_LOAD_NORM_WEIGHED: each passage's strain scaled by its weighed train
                                  mass over its speed where every weighing is trusted; else (and by default)
                                  by its median ratio to the baseline */
  double trusted_u;            /* a weighing is trusted when the train mass's standard uncertainty is at most
                                  this share of it (0.01) */
  double E_per_c, reference_c; /* the girder's modulus against its temperature (the configuration's
                                  environment; 0 and 15 °C: none): the weighed normalisation
                                  scales by the load as the strain sees it, mass / (1 + E_per_c (T −
                                  reference_c)) */
} sw_locate_options_t;

void sw_locate_options_default(sw_locate_options_t *o);
/* Whether passage p's weighing is trusted: its train mass and speed known, the mass's
 * standard uncertainty at most trusted_u of it. */
bool sw_weighing_trusted(const sw_passage_features_t *p, double trusted_u);

typedef struct sw_location_sensor {
  char id[SW_ID_MAX];
  double change;   /* relative change of the strain against the baseline, global factor removed */
  double delta_ue; /* the same in microstrain (of the profiles: mean over the reference positions; of areas:
                      µε·s) */
  double z;        /* the change over its standard error from the baseline's scatter */
  double se;       /* that standard error (a share, as change; NAN when not judged) */
  bool flagged, faulty;
} sw_location_sensor_t;

typedef struct sw_location {
  size_t n_sensors, n_flagged;
  bool by_area;         /* compared by strain areas (else by the profiles at the reference positions) */
  bool normalised;      /* the shares' temperature part removed (the calibration's temperature model) */
  bool by_weighed_load; /* every passage scaled by its weighed mass over its speed (else: by its median
                           ratio to the baseline) */
  char load_note[160];  /* why the weighed mass was not used, when it was asked for ("" otherwise) */
  sw_location_sensor_t sensor[SW_LOCATE_MAX_SENSORS];
} sw_location_t;

/* Compares current passages with baseline passages of the same span (similar
 * trains: the caller matches them), sensor by sensor at every reference position
 * of the first axle, each passage scaled by its median ratio to the baseline so a
 * heavier or faster train counts as the same excitation. A faulty sensor is never
 * flagged. */
sw_status_t sw_locate_damage(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                             const sw_passage_features_t *const *cur, size_t nc, const sw_locate_options_t *o,
                             sw_location_t *out);
/* The location's quantity of each of the n passages p against the mean strain area
 * of those same passages, the passage's global factor removed: D (n × n_sensors,
 * row-major; NAN where a sensor is faulty or carries too little). SW_EDATA when the
 * passages differ in their sensors or have no strain areas. */
sw_status_t sw_locate_deviations(sw_ctx_t *ctx, const sw_passage_features_t *const *p, size_t n,
                                 const sw_locate_options_t *o, double *D);

/* ---- degradation degree (paper §3.2, Eq. 10) ---- */

/* The reference sensor b of the strain-mode normalisation: the one of largest
 * healthy mode amplitude |phi_h| that is neither faulty nor flagged nor within
 * min_gap_m of a flagged sensor (its own strain must not carry the degradation).
 * faulty may be NULL. SIZE_MAX when none qualifies. */
size_t sw_beta_reference(const double *phi_h, const double *x_m, const bool *flagged, const bool *faulty,
                         size_t n, double min_gap_m);

/* The degradation index of sensor j in percent: β = (φ*_j/φ*_b − φ_j/φ_b) / (φ_j/φ_b) × 100,
 * φ healthy, φ* degraded, b the reference sensor. NAN if a ratio is undefined. */
double sw_beta_index(const double *phi_h, const double *phi_d, size_t b, size_t j);

/* β(α) = c[0] + c[1] α + c[2] α² (degree 2; degree 1 leaves c[2] = 0), α and β in
 * percent, fitted by least squares (LAPACK dgels). */
typedef struct sw_beta_fit {
  unsigned degree;
  double c[3];
  double correlation; /* between fitted and computed β (the paper's 0.9994) */
  double rms;         /* residual RMS of β (percentage points) */
  size_t n;
} sw_beta_fit_t;

/* SW_EDATA with fewer than degree + 2 points or a degree other than 1 or 2. */
sw_status_t sw_beta_fit(sw_ctx_t *ctx, const double *alpha, const double *beta, size_t n, unsigned degree,
                        sw_beta_fit_t *out);

/* The β of the fit at α. */
double sw_beta_eval(const sw_beta_fit_t *f, double alpha);

/* The α in [lo, hi] (percent) at which the fit gives β, where β(α) rises over
 * [lo, hi]; clamped to lo or hi when β lies beyond, NAN when the fit does not rise
 * there. */
double sw_beta_invert(const sw_beta_fit_t *f, double beta, double lo, double hi);

/* ---- the period's first strain mode: one shape from all its passages ---- */

/* Every passage's free vibration (stored as each sensor's mode_amp and phase at the
 * passage's own f1 and damping) is the complex amplitude Z_pc = u_p φ_c + noise: one
 * real shape φ shared by the passages, each with its own complex amplitude u_p. The
 * shape is the weighted least-squares rank-1 fit (alternating least squares from the
 * leading eigenvector of the weighted cross-product), every passage weighted by its
 * noise: w_p = E_p / σ_p², σ_p the passage's residual RMS (from free_snr_db) and E_p
 * the energy of a unit decay over the segment. Weak passages count with what they
 * carry (w_p |u_p|²). The covariance is the Fisher information of φ with the u_p
 * eliminated, scaled by the fit's χ²/dof. */
typedef struct sw_modeshape_options {
  double free_s;         /* the free-vibration segment the features were extracted over (4 s) */
  double f1_outlier_mad; /* passages whose f1 lies farther than this many robust standard
                            deviations from the median are left out (another mode; 5) */
} sw_modeshape_options_t;

void sw_modeshape_options_default(sw_modeshape_options_t *o);

typedef struct sw_modeshape {
  size_t n_sensors;  /* the passages' sensors, in their order */
  size_t ref;        /* the sensor of largest |φ|: φ[ref] = 1 */
  double *phi;       /* n_sensors; NAN where no passage had the sensor */
  double *cov;       /* n_sensors²: the covariance of φ (row and column ref zero; NAN rows where no data) */
  size_t n_passages; /* passages in the fit */
  size_t n_left_out; /* without a free-vibration fit, of another sensor set or another mode */
  double scale2;     /* χ²/dof of the fit, the weights E_p / σ_p² taken at a unit sample rate: (the
                        residual over what the passages' SNR implied)² / rate */
  double information; /* S = Σ_p w_p |u_p|² (per σ², the scale left out; at ref) */
  double n_effective; /* the passages the fit rests on, (Σ w|u|²)² / Σ (w|u|²)² (Kish) */
  double cov_dof;     /* the covariance's degrees of freedom: n_effective − 1 for the jackknife,
                         infinite for the white-noise model (fewer than 10 passages) */
  unsigned iterations;
} sw_modeshape_t;

/* The joint shape of the n passages p (their sensors in the same order; the first
 * passage's sensor ids decide). SW_EDATA naming why with fewer than 2 usable
 * passages or a shape without amplitude. *out is empty on failure;
 * sw_modeshape_free releases it. */
sw_status_t sw_modeshape_fit(sw_ctx_t *ctx, const sw_passage_features_t *const *p, size_t n,
                             const sw_modeshape_options_t *o, sw_modeshape_t *out);
void sw_modeshape_free(sw_modeshape_t *m);

/* The shape's ratio φ_j / φ_b and its variance (delta method on the covariance);
 * false when either is missing or φ_b is zero. */
bool sw_modeshape_ratio(const sw_modeshape_t *m, size_t j, size_t b, double *r, double *var);

/* β at j against b from a healthy and a current shape (percent), its standard
 * uncertainty σβ² = 100² (r_d/r_h)² (var r_d / r_d² + var r_h / r_h²) and that
 * variance's degrees of freedom (Welch–Satterthwaite over the two shapes' cov_dof;
 * dof may be NULL). false when a ratio is missing. */
bool sw_modeshape_beta(const sw_modeshape_t *h, const sw_modeshape_t *d, size_t j, size_t b, double *beta_pct,
                       double *sigma_pct, double *dof);

/* The modal assurance criterion of two shapes over the n entries finite in both. */
double sw_mac(const double *a, const double *b, size_t n);

/* The energy of a unit free decay sampled at rate_hz over T_s (the sum of
 * e^{−2ζωt} sin²(ω_d t + φ) over the samples, phase-averaged):
 * rate (1 − e^{−2ζωT}) / (4ζω); the information a quadrature carries per σ². */
double sw_free_energy(double f_hz, double zeta, double rate_hz, double T_s);

/* The Cramér–Rao bound of the ratio r = φ_j/φ_b of one shape fitted from passages
 * with information S = Σ_p |A_b,p|² E_p / σ² (A_b,p the decay's amplitude at b at
 * the segment's start): var r ≥ (1 + r²) / S, all sensors' channels present (the
 * fit's covariance for a complete mask). */
double sw_modeshape_ratio_bound(double r, double S);

/* The bound on σβ (percentage points) at healthy ratio r_h and current r_d from the
 * baseline's and the period's information S_h, S_d. */
double sw_beta_sigma_bound(double r_h, double r_d, double S_h, double S_d);

/* ---- fatigue: S-N curves and Miner's sum (issue 20) ----
 * A curve of sw_cfg_sn_curve_t (sw_config.h) with its partial factors: a measured
 * stress range Δσ acts as γF Δσ against the resistance curve divided by γM. Ranges
 * are in MPa. */

/* Cycles to failure under the measured range (MPa): N_ref (Δσ_R / (γF Δσ))^m1 above the
 * knee's range, N_knee (Δσ_knee / (γF Δσ))^m2 down to the cut-off's, INFINITY below
 * the cut-off (and for a range of 0), where Δσ_R = delta_sigma_ref_MPa / γM. */
double sw_sn_cycles(const sw_cfg_sn_curve_t *c, double range_MPa);

/* The measured range that N cycles take to failure (the inverse of sw_sn_cycles on
 * the curve; beyond the cut-off the last slope continued, which is what an
 * equivalent range below the cut-off means). */
double sw_sn_range(const sw_cfg_sn_curve_t *c, double N);

/* Miner's sum Σ count_i / N(range_i) of n ranges (MPa) and their counts. */
double sw_miner(const sw_cfg_sn_curve_t *c, const double *range_MPa, const double *count, size_t n);

/* The damage-equivalent range at N_eq cycles (2e6 in the codes): the measured range
 * N_eq cycles of which do the damage D on this curve; 0 for D = 0. */
double sw_sn_equivalent_range(const sw_cfg_sn_curve_t *c, double D, double N_eq);

/* Years until Miner's sum reaches 1 from damage_so_far, at damage_per_year now and a
 * yearly traffic growth g (0.02: 2 % a year; the damage rate grows with it):
 * ln(1 + (1 - D) ln(1 + g) / d) / ln(1 + g), (1 - D) / d without growth; capped at
 * cap_years (*capped set), 0 when the damage is already 1. */
double sw_fatigue_remaining_years(double damage_so_far, double damage_per_year, double g, double cap_years,
                                  bool *capped);

/* Miner's sum of a detail's range histogram (sw_io.h) on curve c: within a bin the
 * damage of a cycle taken linear in its range between the bin's edges (the curve's
 * secant over the bin's 6 % of range: above the exact damage by at most m (m - 1) h^2
 * / 8, h = ln 10 / 40, m the slope: 0.25 % for 3, 0.8 % for 5, 1.7 % for 7, 3 % for 9;
 * a cut-off inside a bin spread over it), so that the sum needs only each bin's count
 * and range sum and is exactly additive over passages and periods. */
double sw_fatigue_damage(const sw_cfg_sn_curve_t *c, const sw_fatigue_counts_t *h);

/* The cycles the equivalent range is given at (EN 1993-1-9's and EN 1992-1-1's 2e6). */
#define SW_FATIGUE_N_EQ 2e6
#define SW_MAX_FATIGUE_DETAILS 16

/* A detail's fatigue over a monitoring period and since the first archived one. */
typedef struct sw_fatigue_detail_result {
  char name[SW_ID_MAX];
  char curve[64], curve_name[128], curve_source[128];
  sw_cfg_sn_curve_t sn; /* the curve's numbers with the detail's partial factors (no strings) */
  double E_Pa;
  char path[192];                /* the strain-to-stress path of the period's latest counted passage, or why
                                    none was counted */
  size_t passages, counted;      /* the period's passages, and those whose stress was counted */
  size_t passages_total;         /* counted since the first archived period */
  double cycles, max_range_MPa;  /* the period's */
  double damage_period;          /* Miner's sum of the period */
  double damage_total;           /* since the first archived period, with fatigue.damage_before */
  double damage_per_year;        /* at the period's traffic */
  double equivalent_range_MPa;   /* the period's damage-equivalent range at SW_FATIGUE_N_EQ cycles */
  double remaining_life_years;   /* at the period's traffic, growing by fatigue.traffic_growth */
  bool life_capped;              /* beyond fatigue.life_cap_years: "more than" */
  sw_fatigue_counts_t histogram; /* the period's */
} sw_fatigue_detail_result_t;

typedef struct sw_fatigue_assessment {
  size_t n;
  sw_fatigue_detail_result_t detail[SW_MAX_FATIGUE_DETAILS];
  size_t governing;                        /* the detail of the shortest remaining life (SIZE_MAX: none) */
  char basis[160];                         /* the traffic the damage rate is taken at, in words */
  double basis_trains_per_day, basis_days; /* basis's numbers (sw_fatigue_basis) */
  double traffic_growth, life_cap_years;
  bool watch; /* a detail's damage or remaining life crossed the configured limits */
  char why[512];
  double damage_watch, life_watch_years; /* the watch levels why was decided by */
} sw_fatigue_assessment_t;

/* Detail d's result from its sums over the period and since the first period (the
 * archive's, sw_archive_fatigue_sum), on curve (its partial factors replaced by the
 * detail's where given); period_s the period's length in seconds. */
void sw_fatigue_assess_detail(const sw_cfg_fatigue_t *fc, const sw_cfg_fatigue_detail_t *d,
                              const sw_cfg_sn_curve_t *curve, const sw_fatigue_sum_t *period,
                              const sw_fatigue_sum_t *total, double period_s, sw_fatigue_detail_result_t *r);

/* The governing detail, the basis in words and the fatigue level (watch when a
 * detail's cumulative damage reaches fc->damage_watch or its life falls below
 * fc->life_watch_years) of fa's details. */
void sw_fatigue_govern(const sw_cfg_fatigue_t *fc, sw_fatigue_assessment_t *fa, double period_s);
/* A detail's strain-to-stress path as stored (English, sw_fatigue_counts_t's path)
 * in tr's language into buf (a path it does not know: as it is). */
void sw_fatigue_path_translate(const char *path, const sw_tr_t *tr, char *buf, size_t n);
/* fa's basis (fa->basis, in English) in tr's language into buf. */
void sw_fatigue_basis(const sw_fatigue_assessment_t *fa, const sw_tr_t *tr, char *buf, size_t n);
/* The reasons of fa's watch level (fa->why, in English) in tr's language into why. */
void sw_fatigue_reasons(const sw_fatigue_assessment_t *fa, const sw_tr_t *tr, char *why, size_t n);

/* The curve of id: the configuration's fatigue.curves first, then table's; NULL if
 * neither has it. */
const sw_cfg_sn_curve_t *sw_sn_curve_find(const sw_sn_table_t *table, const sw_cfg_fatigue_t *fc,
                                          const char *id);

/* ---- weighing (issue 21): what a passage's axle loads say ---- */

/* A bogie carrying more than the others of its vehicle: an overloaded or shifted
 * load, or a wheel flat's dynamic blows averaged in. */
typedef struct sw_weigh_flag {
  unsigned vehicle, bogie;   /* 0-based over the train */
  unsigned bogie_in_vehicle; /* 0-based within its vehicle */
  unsigned first_axle, n_axles;
  double excess; /* its load over the mean of its vehicle's other bogies, less 1 */
  double z;      /* that excess over its standard uncertainty */
} sw_weigh_flag_t;

/* The bogies of passage f whose load exceeds the mean of its vehicle's other bogies
 * by more than limit (0.07: 7 %) and by more than three standard uncertainties,
 * into out (room for cap); returns how many there are (maybe more than cap). A
 * passage not weighed, or of vehicles of one bogie, has none; nor has a train in no
 * library (SW_TRAIN_UNKNOWN: its axles measured, its bogie loads too uncertain). */
size_t sw_weigh_flags(const sw_passage_features_t *f, double limit, sw_weigh_flag_t *out, size_t cap);

/* ---- a period's load statistics (issue 21): what the weighed passages say ---- */

#define SW_LOADS_MAX_TYPES 16  /* train types of a period kept apart (the rest: types_left_out) */
#define SW_LOADS_MAX_BINS 20   /* of the train-mass histogram */
#define SW_LOADS_TOP 10        /* heaviest axles and vehicles listed */
#define SW_LOADS_MAX_LISTED 32 /* heavy-bogie flags and imbalanced axles listed (all counted) */
#define SW_LOADS_UNIDENTIFIED "unidentified" /* the group of passages whose train was not found */

/* One train type's passages: the train id (SW_TRAIN_UNKNOWN for trains in no library,
 * SW_LOADS_UNIDENTIFIED for none found), how many passed, were weighed and trusted, and
 * the weighed ones' train masses (t): mean, sample standard deviation (NAN below two),
 * min, max (NAN when none weighed), and their count in each bin of the shared histogram. */
typedef struct sw_load_type {
  char train[SW_ID_MAX];
  size_t passages, weighed, trusted;
  double mean_t, sd_t, min_t, max_t;
  size_t hist[SW_LOADS_MAX_BINS];
} sw_load_type_t;

/* An axle of the period (numbers 1-based over its train). */
typedef struct sw_load_axle {
  char passage[SW_ID_MAX], start_utc[32], train[SW_ID_MAX];
  unsigned axle, vehicle;
  double load_kN, load_u_kN;
  bool over_limit; /* above axle_limit_kN (never without a limit) */
} sw_load_axle_t;

/* A vehicle of the period (its number 1-based over its train). */
typedef struct sw_load_vehicle {
  char passage[SW_ID_MAX], start_utc[32], train[SW_ID_MAX];
  unsigned vehicle;
  double mass_t, mass_u_t;
  bool over_limit; /* above vehicle_limit_t (never without a limit) */
} sw_load_vehicle_t;

/* A heavy bogie (sw_weigh_flags) or an axle heavier than its bogie's others: where
 * (vehicle, bogie within it, axle over the train: 1-based; axle 0 for a bogie), by how
 * much (%) and that excess over its standard uncertainty. */
typedef struct sw_load_flag {
  char passage[SW_ID_MAX], start_utc[32], train[SW_ID_MAX];
  unsigned vehicle, bogie, axle;
  double excess_pct, z;
} sw_load_flag_t;

/* The load statistics of a period's passages (sw_load_stats). Masses in t, loads in
 * kN; the configuration's levels they were made with are kept beside them. */
typedef struct sw_load_stats {
  double heavy_bogie_pct, imbalance_pct, axle_limit_kN, vehicle_limit_t, trusted_u_pct; /* 0: no limit */
  size_t passages, weighed, trusted;       /* of the period; weighed: a train mass; trusted: its u within
                                              trusted_u_pct of it */
  size_t n_types, types_left_out;          /* types_left_out: passages of types beyond SW_LOADS_MAX_TYPES */
  sw_load_type_t type[SW_LOADS_MAX_TYPES]; /* by train id */
  size_t n_bins;                           /* 0: nothing weighed */
  double bin_lo_t, bin_width_t;            /* bin k is [lo + k w, lo + (k + 1) w), the last closed */
  size_t axles, vehicles;                  /* weighed ones */
  size_t axles_over_limit, vehicles_over_limit;
  size_t n_heaviest_axles, n_heaviest_vehicles;
  sw_load_axle_t heaviest_axle[SW_LOADS_TOP];       /* heaviest first */
  sw_load_vehicle_t heaviest_vehicle[SW_LOADS_TOP]; /* heaviest first */
  size_t heavy_bogies, passages_flagged;            /* heavy-bogie flags and the passages with one */
  sw_load_flag_t heavy_bogie[SW_LOADS_MAX_LISTED];  /* the first ones, in passage order */
  /* within a bogie: the axle pairs of bogies of weighed passages and those the data
   * could not separate (sw_passage_features_t.weigh_bogies_joined) */
  size_t axle_pairs, axle_pairs_joined;
  bool imbalance_observable;                     /* some pair was separated */
  size_t imbalanced;                             /* axles over imbalance_pct of their bogie's others */
  sw_load_flag_t imbalance[SW_LOADS_MAX_LISTED]; /* the first ones, in passage order */
  char imbalance_statement[200];                 /* what can be said, in words */
} sw_load_stats_t;

/* The load statistics of passages p[0..n) (a period's, in start order) with the
 * configuration's levels w into *out: per train type the passages, weighed, trusted and
 * the train masses (mean, standard deviation, min, max) of the weighed ones; their
 * histogram on bins shared by all types (a width of 1, 2 or 5 times a power of ten t,
 * the narrowest giving at most SW_LOADS_MAX_BINS bins over the range); the ten heaviest
 * axles and vehicles with the counts over the limits; the heavy-bogie flags at
 * heavy_bogie_pct; and the axles of separated bogies carrying more than imbalance_pct
 * over the mean of their bogie's other axles and by more than three standard
 * uncertainties — or, when the data separated no bogie's axles, that this is not
 * observable. A passage without a train mass is counted, not weighed. */
void sw_load_stats(const sw_passage_features_t *const *p, size_t n, const sw_cfg_weighing_t *w,
                   sw_load_stats_t *out);

/* The time (s, sw_clock_s) extractor x has spent weighing passages since it was
 * created: the weighing stage of sw_extract_features (its normal equations, the
 * girder's first mode, the solve), for the benchmarks to set against the whole
 * extraction's time. */
double sw_extractor_weigh_seconds(const sw_extractor_t *x);
/* ... and making the influence-line sums of identified trains' passages (sw_infl_sums_t). */
double sw_extractor_infl_seconds(const sw_extractor_t *x);

/* ---- calibration (strainwatch calibrate): model updating, then β(α) ---- */

/* Model updating of one span to its healthy baseline: the effective stiffness
 * factor from the quasi-static strain (measured profiles against the static strain
 * of the identified trains at their nominal "normal" loads — the median train of a
 * baseline is taken to carry them), then the mass per metre so the model's f1 equals
 * the baseline's median (when at least 3 passages gave one). */
typedef struct sw_model_update {
  size_t n_passages; /* baseline passages whose strain was compared */
  double stiffness_factor_before, stiffness_factor;
  double mass_before_kg_m, mass_kg_m;
  bool stiffness_updated, mass_updated;
  double strain_scale;        /* median over passages of measured / model strain, before updating */
  double strain_scale_spread; /* its passage-to-passage scatter (1.4826 MAD) */
  double shape_residual;      /* median over passages of the relative RMS misfit left after scaling */
  double f1_measured_hz;      /* baseline median; NAN if not measured */
  double f1_model_before_hz, f1_model_hz;
  char note[256]; /* what was not updated and why; "" if all was */
} sw_model_update_t;

/* Updates span `span` (1-based) of cfg — sets its per-span stiffness factor and mass
 * overrides — from the baseline passages, and rebuilds the model to report the
 * updated f1. lib gives the trains' nominal loads. SW_EDATA when no baseline passage
 * has an identified train. */
sw_status_t sw_model_update(sw_ctx_t *ctx, sw_config_t *cfg, const sw_train_library_t *lib, unsigned span,
                            const sw_passage_features_t *const *base, size_t nb, sw_model_update_t *out);

#define SW_CAL_MAX_DEGREES 200

/* The calibration at one sensor: degradation zones centred on it with degrees α,
 * the strain-mode index β (paper Eq. 10, against the reference sensor) and the
 * quasi-static strain change at the sensor with the global factor removed (as the
 * location computes it), each fitted by least squares. */
typedef struct sw_degree_curve {
  char sensor[SW_ID_MAX];
  double x_m;                /* local, from the start bearing */
  char reference[SW_ID_MAX]; /* β reference sensor */
  size_t n;
  double alpha_pct[SW_CAL_MAX_DEGREES], beta_pct[SW_CAL_MAX_DEGREES], change_pct[SW_CAL_MAX_DEGREES];
  /* what the zone also does (issue 24): the change of the model's first frequency and of its mid-span
     deflection under a uniform load, percent (n_global 0: a calibration from before, without them) */
  size_t n_global;
  double f1_change_pct[SW_CAL_MAX_DEGREES], dmax_change_pct[SW_CAL_MAX_DEGREES];
  sw_beta_fit_t beta_fit, change_fit;
} sw_degree_curve_t;

/* The weighing's influence lines calibrated from a baseline's passages of identified
 * trains (issue 21; README, "Weighing"): per sensor, the line that best explains the
 * baseline's quasi-static strain (hat functions on node_m, a second-difference
 * regulariser chosen by generalised cross-validation), compared with the updated
 * model's by leave-one-passage-out cross-validation; the weighing uses the one with
 * the smaller held-out residual. */
typedef struct sw_infl_line {
  char sensor[SW_ID_MAX];
  bool calibrated;     /* the calibrated line was chosen (else the updated model's) */
  double cv_model_ue;  /* held-out rms residual of the updated model's line (µε) */
  double cv_cal_ue;    /* ... of the calibrated line (µε); NAN: not calibrated */
  double scale_ratio;  /* least-squares scale of the calibrated line on the model's */
  double shape_pct;    /* rms of calibrated − scale·model over the model's peak (%) */
  double lambda;       /* the regularisation (GCV), in mean diagonals of A over R's */
  size_t n_passages;   /* passages in which the sensor was usable */
  double *g_ue_kN;     /* n_nodes: the calibrated line (µε per kN) at the nodes; NAN: none */
  double *model_ue_kN; /* n_nodes: the updated model's line at the nodes */
} sw_infl_line_t;

struct sw_infl_calibration {
  size_t n_passages;   /* baseline passages with influence sums */
  char load_basis[64]; /* what the axle loads were taken as */
  double model_ratio;  /* the updated model's line over the configured's (stiffness before/after) */
  /* the girder temperature its lines hold at (°C): the median of the baseline passages'
   * (the updated model's and the lines' scale are theirs); NAN: none measured, or a
   * calibration stored before it was kept (its weighing not corrected for temperature) */
  double lines_temperature_c;
  size_t n_nodes;
  double *node_m; /* local x from the start bearing */
  size_t n_lines; /* the span's sensors, in the model's order */
  sw_infl_line_t *line;
  /* n_nodes: the girder's share of the nominal wheel load at each node, common to every
   * gauge (the rail's hand-over near the ends, the wheels' mean dynamic load over the
   * track's profile); the weighing's calibrated line is g_ue_kN times it. 1: none */
  double *wheel_share;
  char note[160]; /* why nothing was calibrated ("" when calibrated) */
};

/* Calibrates the influence lines of span `span` of the configured model cfg (before its
 * updating; model_ratio: the updated model's strain over the configured's) from the
 * sums of the baseline's passages (sw_archive_get_baseline_infl_sums). *out is
 * allocated (sw_infl_calibration_free); with fewer than SW_INFL_MIN_PASSAGES passages
 * it holds no lines and a note. */
#define SW_INFL_MIN_PASSAGES 5
sw_status_t sw_infl_calibrate(sw_ctx_t *ctx, const sw_bridge_model_t *model, unsigned span,
                              double model_ratio, const sw_infl_sums_t *const *sums, size_t n,
                              sw_infl_calibration_t *out);
void sw_infl_calibration_free(sw_infl_calibration_t *ic);

typedef struct sw_span_calibration {
  unsigned span;
  char baseline[SW_ID_MAX]; /* a period, or ranges and lists of them (sw_baseline_parse) */
  sw_model_update_t update;
  double zone_length_m;
  unsigned degree;
  double model_sigma_pct; /* model uncertainty of the indices, added to every interval (configuration) */
  size_t n_curves;
  sw_degree_curve_t *curve;           /* one per sensor of the span, in the model's order */
  sw_temperature_model_t temperature; /* the baseline's features against its temperatures (n 0: none) */
  sw_infl_calibration_t infl;         /* the weighing's influence lines (n_lines 0: none) */
} sw_span_calibration_t;

/* Progress of a long computation: done of total units. */
typedef void (*sw_progress_fn_t)(void *user, size_t done, size_t total);

/* Simulates the degrees of opt (alpha_min_pct ... alpha_max_pct by alpha_step_pct)
 * over a zone of opt->zone_length_m centred on every sensor of span `span` of the
 * (updated) configuration cfg, on n_threads threads, and fits β(α) and the strain
 * change at each. cal->curve is allocated (free with sw_span_calibration_free);
 * cal->span, zone and degree are set, update and baseline are left to the caller. */
sw_status_t sw_calibrate_degrees(sw_ctx_t *ctx, const sw_config_t *cfg, unsigned span,
                                 const sw_cfg_calibration_t *opt, size_t n_threads, sw_progress_fn_t progress,
                                 void *user, sw_span_calibration_t *cal);
void sw_span_calibration_free(sw_span_calibration_t *cal);

/* The calibration as JSON text (malloc'd, caller frees; NULL when out of memory) and
 * back: SW_EDATA naming what is missing from a text that is not a calibration. */
char *sw_span_calibration_to_json(const sw_span_calibration_t *cal);
sw_status_t sw_span_calibration_from_json(sw_ctx_t *ctx, const char *text, sw_span_calibration_t *cal);

/* The curve of a sensor id, or NULL. */
const sw_degree_curve_t *sw_span_calibration_curve(const sw_span_calibration_t *cal, const char *sensor);

/* An estimate of the degree from a measured index: α at the fit's value y (percent)
 * with the interval of y ± 1.96 √(sigma² + fit rms²), inverted over [0, hi]; sigma
 * holds the measurement's and the model's uncertainty. */
typedef struct sw_degree_estimate {
  double alpha_pct, lo_pct, hi_pct; /* NAN when not estimated */
  bool beyond;                      /* the index lies beyond the calibrated range */
} sw_degree_estimate_t;

sw_degree_estimate_t sw_degree_estimate(const sw_beta_fit_t *fit, double y_pct, double sigma_pct,
                                        double hi_pct);

/* ---- condition of a span ---- */
/* (sw_condition_rules_t below; sw_condition_rules_from_config reads them from the
 * configuration's assessment section) */

typedef enum sw_condition { SW_CONDITION_GOOD, SW_CONDITION_WATCH, SW_CONDITION_ALERT } sw_condition_t;

typedef struct sw_condition_rules {
  double alert_alpha_pct;        /* alert when some degradation degree reaches this (25) */
  double watch_alpha_pct;        /* watch when some degree reaches this (10) */
  bool watch_on_f1_drop;         /* watch when f1 dropped significantly (true) */
  double beta_max_halfwidth_pct; /* α from β is given when its 95 % half-width is at most this (7.5) */
  double fault_separation_z;     /* a line of evidence tells degradation from a gauge fault when the two
                                    predictions lie this many standard errors apart (3.92 = 2 × 1.96) */
  double redundant_within_m;     /* two gauges this close along the span watch the same section (0.1) */
  sw_load_norm_t load_norm;      /* how matching and location scale a passage to its load (median ratio) */
  double trusted_u;              /* a weighing is trusted up to this train-mass uncertainty share (0.01) */
  double E_per_c, reference_c;   /* the girder's modulus against temperature (environment; 0, 15: none) */
} sw_condition_rules_t;

void sw_condition_rules_default(sw_condition_rules_t *r);
void sw_condition_rules_from_config(const sw_config_t *cfg, sw_condition_rules_t *r);

/* "good", "watch", "alert" */
const char *sw_condition_name(sw_condition_t c);

/* The condition from the code checks (an evaluated, normative check that fails
 * raises an alert; informative rows do not), the degrees found (NAN entries are
 * ignored), the number of degradations located but without a degree (watched at
 * least) and the frequency; why gets the deciding reasons in words. */
sw_condition_t sw_condition_decide(const sw_condition_rules_t *r, const sw_code_check_t *checks,
                                   size_t n_checks, const double *alpha_pct, size_t n_alpha,
                                   size_t n_unquantified, const sw_frequency_summary_t *freq,
                                   const sw_tr_t *tr, char *why, size_t why_len);

/* ---- the assessment of one span for a monitoring period ---- */

/* The gauges of passage p's healthy sensors with strain at reference position k, for
 * the deflection fit: x (local, m), z (neutral axis above the fibre, m), gauge (m)
 * and strain (dimensionless) into arrays of p->n_sensors; returns how many. */
size_t sw_profile_gauges(const sw_span_model_t *sp, const sw_passage_features_t *p, size_t k, double *x,
                         double *z, double *g, double *e);

#define SW_MAX_CODE_CHECKS 64

/* The period's and the baseline's first strain modes (sw_modeshape_fit), normalised
 * to one reference sensor, and β at every sensor against it: the check of a healthy
 * span (every |z| within z_family) and the shapes of the report's figure. */
typedef struct sw_strain_mode_sensor {
  char id[SW_ID_MAX];
  double x_m;                          /* NAN if not in the model */
  double phi_base, phi_base_sigma;     /* baseline's shape at the sensor, φ_ref = 1 */
  double phi_period, phi_period_sigma; /* the period's */
  double beta_pct, beta_sigma_pct, z;  /* β against the reference, its σ and β/σ (NAN at the reference) */
} sw_strain_mode_sensor_t;

typedef struct sw_strain_mode {
  bool fitted;               /* both shapes fitted */
  char why[200];             /* why not, when not */
  char reference[SW_ID_MAX]; /* the sensor of largest healthy |φ| */
  size_t n_base, n_period;   /* passages in the two fits */
  size_t n_base_left_out, n_period_left_out;
  double mac;               /* of the two shapes */
  double z_family;          /* the healthy band: the two-sided 95 % Bonferroni bound over the sensors */
  size_t n_beyond;          /* sensors with |z| beyond it */
  double max_halfwidth_pct; /* the rule α from β was reported by (the rules' beta_max_halfwidth_pct) */
  size_t n_sensors;
  sw_strain_mode_sensor_t sensor[SW_LOCATE_MAX_SENSORS];
} sw_strain_mode_t;

/* Student's t quantile at p for nu degrees of freedom (ν ≥ 1; infinite: the normal),
 * by the Cornish–Fisher expansion to 1/ν⁴: within 1e-4 from ν = 4 on. */
double sw_student_quantile(double p, double nu);

/* The standard normal quantile Φ⁻¹(p), 0 < p < 1 (bisection on erfc to the last
 * bit); NAN outside. */
double sw_normal_quantile(double p);

/* ---- gauge fault or degradation (issue 24; README, "Gauge fault or degradation") ---- */

typedef enum sw_finding_class {
  SW_FINDING_UNDECIDED,   /* no independent line of evidence resolves the two */
  SW_FINDING_DEGRADATION, /* the rest of the span changed as a stiffness loss of that α and zone must */
  SW_FINDING_GAUGE_FAULT  /* ... it did not: the gauge's own reading is the likelier cause */
} sw_finding_class_t;

/* "undecided", "degradation", "possible gauge fault" */
const char *sw_finding_class_name(sw_finding_class_t c);

/* One line of evidence on a finding, all in percent: what the degradation of the
 * finding's α and zone predicts, what a fault of the gauge alone predicts (alt), the
 * observation and its standard error; z_predicted = (observed − predicted)/σ with the
 * prediction's own uncertainty in σ, z_alt = (observed − alt)/sigma_obs. */
typedef struct sw_evidence_line {
  bool available;                  /* computed (the data and the calibration had what it needs) */
  bool independent;                /* not made of the finding gauge's own strain */
  bool resolvable;                 /* |predicted − alt| ≥ fault_separation_z · sigma_obs */
  bool weighed;                    /* available, independent and resolvable: it enters the class */
  double predicted, alt, observed; /* percent */
  double sigma_obs, sigma;         /* the observation's standard error; with the prediction's added */
  double z_predicted, z_alt;
} sw_evidence_line_t;

typedef struct sw_fault_evidence {
  sw_finding_class_t cls;
  sw_evidence_line_t frequency;   /* the first frequency's change (temperature-normalised when it is) */
  sw_evidence_line_t deflection;  /* the mid-span deflection's change (from the strain: not independent) */
  sw_evidence_line_t strain_mode; /* β against the strain change: a gain scales both alike */
  sw_evidence_line_t redundant;   /* the strain change of a second gauge at the same section */
  char redundant_id[SW_ID_MAX];   /* that gauge ("" when the layout has none) */
  double alpha_resolvable_pct;    /* the smallest α at this place whose f1 drop the period resolves
                                     (NAN: none within the calibrated degrees, or no f1) */
  double log_ratio;               /* Σ over the weighed lines of ½ (z_alt² − z_predicted²) */
} sw_fault_evidence_t;

/* The class from the lines' predictions, observations and standard errors (the
 * other fields of each line are set here): undecided when no line is weighed, else
 * degradation when the summed log-likelihood ratio favours the predicted change,
 * possible gauge fault when it favours the alternative. */
sw_finding_class_t sw_fault_classify(sw_fault_evidence_t *e, double separation_z);

/* The predicted first-frequency change (percent, negative for a loss) of curve c's
 * zone at degree alpha_pct: linear between the calibrated degrees and 0 at α 0; NAN
 * without frequency predictions or beyond the calibrated range. */
double sw_degree_curve_f1_change(const sw_degree_curve_t *c, double alpha_pct);
/* The same for the mid-span deflection's change (percent, positive for a loss). */
double sw_degree_curve_dmax_change(const sw_degree_curve_t *c, double alpha_pct);
/* The smallest α (percent) of curve c whose predicted f1 change reaches separation_z
 * standard errors sigma_pct; NAN when none up to the calibrated range. */
double sw_degree_curve_alpha_resolvable(const sw_degree_curve_t *c, double sigma_pct, double separation_z);

typedef struct sw_damage_finding {
  size_t sensor;                   /* index in the location's sensors */
  double x_m;                      /* local, from the start bearing (NAN if the sensor is not in the model) */
  double beta_pct;                 /* strain-mode index from the period's and the baseline's joint shapes;
                                      NAN when not computed */
  double beta_sigma_pct;           /* its standard uncertainty from the two shapes' covariances */
  double beta_dof;                 /* that variance's degrees of freedom (Welch–Satterthwaite) */
  char beta_reference[SW_ID_MAX];  /* the reference sensor of β ("" if none) */
  bool beta_reported;              /* α from β's 95 % half-width within the rule (rules'
                                      beta_max_halfwidth_pct): alpha_beta given */
  double beta_alpha_halfwidth_pct; /* that half-width (points of α), NAN when β or its curve is missing */
  sw_degree_estimate_t alpha_beta; /* α from β through the calibrated β(α); NAN when not reported */
  sw_degree_estimate_t alpha_strain;            /* α from the quasi-static strain change */
  double alpha_pct, alpha_lo_pct, alpha_hi_pct; /* the one reported: β's when computed, else the strain's */
  const char *alpha_basis;                      /* "strain mode", "quasi-static strain" or "not calibrated" */
  bool disagree;                                /* both estimated and their intervals do not overlap */
  sw_fault_evidence_t evidence;                 /* gauge fault or degradation (issue 24) */
} sw_damage_finding_t;

/* ---- the gauges' health over time (issue 24; README "The gauges' health") ---- */

/* When a gauge needs attention: the configuration's health section in the units the
 * statistics use (sw_health_rules_from_config; defaults those of the README). */
typedef struct sw_health_rules {
  double min_usable_share;      /* usable in fewer than this share of the passages (0.8) */
  double noise_factor;          /* noise above this times the baseline's ... (2) */
  double noise_floor_ue;        /* ... and above this (0.1 µε) */
  double offset_drift_ue_month; /* |zero level's drift apart from the span's other gauges| above this (15) */
  double sensitivity_share;     /* |sensitivity against the model or the neighbours over the baseline's − 1|
                                   above this (0.10) */
  size_t min_passages;          /* a statistic of fewer passages is not judged (5) */
} sw_health_rules_t;

void sw_health_rules_default(sw_health_rules_t *r);
void sw_health_rules_from_config(const sw_config_t *cfg, sw_health_rules_t *r);

/* Why a gauge needs attention (bits of sw_gauge_health_t.reasons). */
typedef enum sw_health_reason {
  SW_HEALTH_USABLE = 1,                 /* usable in too few passages */
  SW_HEALTH_NOISE = 2,                  /* noisier than the baseline */
  SW_HEALTH_OFFSET_DRIFT = 4,           /* zero level walking */
  SW_HEALTH_SENSITIVITY_MODEL = 8,      /* strain against the updated model changed */
  SW_HEALTH_SENSITIVITY_NEIGHBOURS = 16 /* strain against the other gauges' changed */
} sw_health_reason_t;
#define SW_HEALTH_N_REASONS 5
/* The reason's key in the JSON's attention_reasons[] ("usable_share", "noise", "offset_drift",
 * "sensitivity_model", "sensitivity_neighbours"); NULL for a bit that is none. */
const char *sw_health_reason_name(sw_health_reason_t r);

/* The kinds of a gauge's fault in a passage (sw_sensor_features_t.fault's first word:
 * flat, clipped, out of range, dropout, other). */
#define SW_HEALTH_FAULT_KINDS 5
const char *sw_health_fault_kind(size_t k);
/* The kind index of a fault text. */
size_t sw_health_fault_kind_of(const char *fault);

/* One gauge of a span over one period. A number that the period's passages cannot
 * give (too few, the gauge never usable, no train of the library) is NAN. */
typedef struct sw_gauge_health {
  char id[SW_ID_MAX];
  double x_m;
  size_t n_passages, n_usable;          /* the period's passages; those it was usable in */
  double usable_share;                  /* n_usable / n_passages */
  size_t faults[SW_HEALTH_FAULT_KINDS]; /* passages it was unusable in, by kind */
  double offset_ue;                     /* median zero level over the period (µε, as read) */
  double offset_baseline_ue;            /* ... over the baseline */
  double offset_drift_ue_per_month;     /* the median's walk from the previous stored period (the baseline
                                           when none) to this one, over the months between them */
  double offset_drift_rel_ue_per_month; /* the same less the span's median walk (what the rule judges:
                                           the girder's temperature moves every gauge's zero alike) */
  double noise_ue, noise_baseline_ue;   /* median quiet-record rms, the period's and the baseline's (µε) */
  double sensitivity_model;             /* median over the period's passages of library trains of the
                                           gauge's quasi-static strain over the updated model's with the
                                           train's loads (weighed, or nominal: sw_span_health_t.load_basis) */
  double sensitivity_model_baseline;
  double sensitivity_neighbours; /* median of its strain over what the model's strain distribution
                                    scaled to the OTHER gauges implies there (leave-one-out) */
  double sensitivity_neighbours_baseline;
  /* the trends over the stored periods and this one: least-squares slopes per month of the
   * periods' medians (NAN with fewer than two periods); n_periods counts them */
  size_t n_periods;
  double usable_trend_per_month, offset_trend_ue_per_month, noise_trend_ue_per_month,
      sensitivity_model_trend_per_month, sensitivity_neighbours_trend_per_month;
  bool attention;
  unsigned reasons; /* sw_health_reason_t bits */
  char why[256];    /* the reasons in words ("noise 1.51 ue, 3.0 x the baseline's 0.50") */
} sw_gauge_health_t;

/* A gauge's values of an earlier period (from its stored assessment). */
typedef struct sw_gauge_history {
  char id[SW_ID_MAX];
  long long time_s; /* the period's median passage time */
  double usable_share, offset_ue, noise_ue, sensitivity_model, sensitivity_neighbours;
} sw_gauge_history_t;

#define SW_HEALTH_MAX_GAUGES SW_LOCATE_MAX_SENSORS

typedef struct sw_span_health {
  bool assessed;
  sw_health_rules_t rules;
  long long time_s;    /* the period's median passage time */
  double model_ratio;  /* the updated model's strain over the configured model's (1: not calibrated) */
  char load_basis[64]; /* what the model's strain was computed with ("weighed loads", "nominal loads") */
  double span_drift_ue_per_month; /* the median walk of every gauge's zero level */
  size_t n_attention;
  size_t n;
  sw_gauge_health_t gauge[SW_HEALTH_MAX_GAUGES]; /* the span model's gauges, in its order */
} sw_span_health_t;

/* Per passage: each gauge's sensitivity against the model (sens_model: its strain at the
 * reference positions over the model's, least squares, E the model's strain at them,
 * n_ref × n_sensors in the passage's order, already in the updated model's scale and with
 * the train's loads) and against the neighbours (sens_loo: its strain over the model's
 * distribution scaled, at each position, to the passage's other usable gauges). use[j]:
 * the gauge is judged (usable, carries strain). NAN where it cannot be computed. */
void sw_health_passage_sensitivity(const sw_passage_features_t *p, const double *E, const bool *use,
                                   double *sens_model, double *sens_loo);

/* The least-squares slope of v against t (seconds) per month (the mean Gregorian month);
 * NAN with fewer than two distinct times. Points with a NAN value are left out. */
double sw_health_slope_per_month(const double *t_s, const double *v, size_t n);

/* The health of span sp's gauges in the period (cur, nc) against its baseline (base,
 * nb): usable share and its faults, zero level and its walk (from hist, the earlier
 * periods' values, nh of them, any order; the baseline's when none), noise, the two
 * sensitivities, the trends, and whether each needs attention by the rules. cfg and lib
 * build the library trains of the passages (nominal loads); cal (NULL: none) gives the
 * updated model's scale. Only SW_ENOMEM fails. */
sw_status_t sw_span_health_assess(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_config_t *cfg,
                                  const sw_train_library_t *lib, const sw_span_calibration_t *cal,
                                  const sw_health_rules_t *rules, const sw_passage_features_t *const *base,
                                  size_t nb, const sw_passage_features_t *const *cur, size_t nc,
                                  const sw_gauge_history_t *hist, size_t nh, sw_span_health_t *out);

typedef struct sw_span_assessment {
  unsigned span;
  size_t n_passages, n_used, n_base; /* current, current matched, baseline */
  size_t n_left_out; /* current passages of trains in no library (measured layouts) without at least
                        min_base baseline passages of their layout: left out of every part (frequency,
                        deflection, location), counted apart from the unmatched */
  bool have_frequency;
  sw_frequency_summary_t freq;
  double d_max_m; /* median over the passages of the largest mid-span deflection; NAN if none */
  double d_max_base_m, d_max_se; /* the baseline's median, and the standard error of d_max − d_max_base */
  size_t n_checks;
  sw_code_check_t checks[SW_MAX_CODE_CHECKS];
  bool located; /* the location ran (enough matched passages) */
  sw_location_t location;
  sw_strain_mode_t mode; /* the joint first strain modes and β at every sensor */
  size_t beta_ref;       /* reference sensor of β (index in the location), SIZE_MAX if none */
  size_t n_findings;
  sw_damage_finding_t finding[SW_LOCATE_MAX_SENSORS];
  double fault_separation_z; /* the rule the findings were classed by (rules' fault_separation_z) */
  sw_condition_t condition;
  char why[1024];
  sw_fatigue_assessment_t
      fatigue;             /* n 0: no fatigue details on the span (sw_pipeline_assess_span fills it) */
  bool have_loads;         /* loads filled (sw_pipeline_assess_span) */
  sw_load_stats_t loads;   /* the period's load statistics (issue 21) */
  sw_span_health_t health; /* the gauges' health (issue 24; sw_pipeline_assess_span fills it: assessed) */
} sw_span_assessment_t;

/* A gauge that needs attention only for its sensitivity, where a finding of assessment
 * a at that gauge is classed degradation, does not: the girder changed under it (the
 * fault-or-degradation evidence said so), and its why says it. */
void sw_span_health_explain(sw_span_health_t *h, const sw_span_assessment_t *a);
/* Gauge g's reasons (its reasons bits, by rules r) in words in tr's language (NULL:
 * English, the stored assessment's why) into why[n]. */
void sw_gauge_health_why(const sw_gauge_health_t *g, const sw_health_rules_t *r, const sw_tr_t *tr, char *why,
                         size_t n);

/* The reasons of assessment a's condition (a->why with the fatigue's, as
 * sw_pipeline_assess_span puts them together, in English) formatted again in tr's
 * language into why: the report shows these, the stored assessment keeps English. */
void sw_span_condition_reasons(const sw_condition_rules_t *rules, const sw_span_assessment_t *a,
                               const sw_tr_t *tr, char *why, size_t n);

/* Assesses span sp from its current and baseline passages: matching, frequency,
 * deflection from strain, code checks, degradation located with its β, condition.
 * *out is the caller's (free). Problems of one part (no frequency, too few
 * matches) leave that part empty; only SW_ENOMEM fails. */
sw_status_t sw_assess_span(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_code_table_t *codes,
                           const sw_span_calibration_t *cal, const sw_condition_rules_t *rules,
                           const sw_passage_features_t *const *base, size_t nb,
                           const sw_passage_features_t *const *cur, size_t nc, sw_span_assessment_t **out);

/* The span's condition from a's code checks, frequency and findings with their
 * classes (sw_condition_decide on the degrees of the findings not classed a possible
 * gauge fault; each of those raises the span to watch with the reason "check gauge
 * ID", never to alert; an undecided finding keeps its degree's grade with the caveat
 * in the reasons: README, "Gauge fault or degradation"). tr and why as
 * sw_condition_decide's. */
sw_condition_t sw_condition_of_span(const sw_condition_rules_t *r, const sw_span_assessment_t *a,
                                    const sw_tr_t *tr, char *why, size_t why_len);

/* ---- the stored assessment: its JSON, written and read here only ---- */

/* The version written into every stored assessment as "schema". 1 is the JSON of
 * strainwatch 0.1, which had no "schema" key; 2 added the key; 3 left out the
 * passages of measured trains without baseline passages of their layout
 * ("passages_left_out", "passages_left_out_reason"), which "passages_unmatched" no
 * longer counts and the frequency and deflection no longer include; 4 (issue 17)
 * made "f1_change_pct", "f1_z" and "f1_significant" those of f1 at the reference
 * temperature when "temperature.normalised" (the measured ones in
 * "f1_change_measured_pct", "f1_z_measured") and added "f1_normalised_hz",
 * "f1_baseline_normalised_hz", "temperature" and "temperature_extrapolated";
 * 5 (issue 18) computes "beta_pct" from the period's and the baseline's joint strain
 * modes (every passage, weighted) instead of per-passage medians of trusted free
 * vibrations, gives "alpha_from_beta_pct" only under the rule "beta_reported" (with
 * "beta_alpha_halfwidth_pct"), reports as "alpha_pct" the narrower of the two
 * estimates, and added "strain_mode" (the shapes and β at every sensor).
 * A change of a key's meaning or a removed key is a new version, and sw_assessment_from_json
 * keeps reading every older one (docs/architecture.md lists them). */
#define SW_ASSESSMENT_SCHEMA 5

/* The span's assessment as the JSON object stored in the archive and written as
 * assessment.json (README, "assess"): a against baseline, with the calibration's
 * model update when cal is not NULL, rejected records counted. NULL when out of
 * memory; the caller owns it (json_decref). */
json_t *sw_assessment_to_json(const sw_span_assessment_t *a, const char *baseline,
                              const sw_span_calibration_t *cal, long long rejected);

/* What the overviews and the trends read back from a stored assessment. A number
 * the JSON does not have, or has as null, is NAN. */
typedef struct sw_stored_check {
  char code[SW_ID_MAX];
  bool has_quantity; /* "frequency" or "deflection" */
  sw_check_quantity_t quantity;
  double limit; /* Hz or m */
  bool informative;
} sw_stored_check_t;

typedef struct sw_stored_finding {
  bool has_sensor;
  char sensor[SW_ID_MAX];
  double x_m, alpha_pct, alpha_lo_pct, alpha_hi_pct; /* the interval NAN when the JSON has none */
  bool has_class;                                    /* classed (issue 24; none stored before) */
  sw_finding_class_t cls;                            /* degradation, possible gauge fault or undecided */
} sw_stored_finding_t;

/* A fatigue detail of a stored assessment. */
typedef struct sw_stored_fatigue {
  char name[SW_ID_MAX];
  double damage_period, damage_total, equivalent_range_MPa, remaining_life_years;
  bool life_capped;
} sw_stored_fatigue_t;

/* The loads block of a stored assessment, summarised (issue 21). */
typedef struct sw_stored_loads {
  size_t weighed;                    /* passages */
  double mean_mass_t;                /* over every weighed passage (NAN: none) */
  double max_axle_kN, max_vehicle_t; /* the heaviest (NAN: none) */
  size_t axles_over_limit, vehicles_over_limit, heavy_bogies;
} sw_stored_loads_t;

/* A gauge of a stored assessment's sensors[] (issue 24). */
typedef struct sw_stored_sensor {
  char id[SW_ID_MAX];
  double usable_share, offset_ue, offset_drift_ue_per_month, noise_ue, sensitivity_model,
      sensitivity_neighbours;
  /* what its reasons say, against the baseline (sw_stored_sensor_why) */
  double offset_drift_rel_ue_per_month, noise_baseline_ue, sensitivity_model_baseline,
      sensitivity_neighbours_baseline;
  unsigned reasons; /* sw_health_reason_t bits */
  bool attention;
  char why[256]; /* as stored: English */
} sw_stored_sensor_t;

typedef struct sw_stored_assessment {
  int schema; /* the version read, 1 ... SW_ASSESSMENT_SCHEMA */
  unsigned span;
  char baseline[SW_ID_MAX]; /* a period, or ranges and lists of them (sw_baseline_parse) */
  bool has_condition;
  sw_condition_t condition;
  bool has_reasons;
  char reasons[1024];
  double f1_hz, d_max_mm;
  double f1_normalised_hz; /* at the reference temperature (schema 4, normalised; else NAN) */
  double temperature_c;    /* the period's median girder temperature (schema 4; else NAN) */
  bool temperature_extrapolated;
  size_t n_checks;
  sw_stored_check_t check[SW_MAX_CODE_CHECKS];
  size_t n_findings;
  sw_stored_finding_t *finding; /* n_findings, owned: sw_stored_assessment_free */
  size_t n_fatigue;             /* the fatigue block's details (none before issue 20) */
  sw_stored_fatigue_t fatigue[SW_MAX_FATIGUE_DETAILS];
  size_t fatigue_governing; /* index in fatigue, SIZE_MAX: none */
  bool has_loads;           /* the loads block (none before issue 21) */
  sw_stored_loads_t loads;
  bool has_health;         /* the gauges' health (none before issue 24) */
  long long health_time_s; /* the period's median passage time */
  double min_usable_share; /* its rule (health.rules.min_usable_pct) */
  size_t n_sensors, n_attention;
  sw_stored_sensor_t *sensor; /* n_sensors, owned: sw_stored_assessment_free */
} sw_stored_assessment_t;

/* Reads the JSON text of a stored assessment of any version; what names it in the
 * message ("bridge b, span 2, 2026-11"). SW_EDATA when it is not an assessment or is
 * of a newer schema than this program writes. */
sw_status_t sw_assessment_from_json(sw_ctx_t *ctx, const char *text, const char *what,
                                    sw_stored_assessment_t *out);
/* The same from the parsed JSON (j not kept). */
sw_status_t sw_assessment_from_json_value(sw_ctx_t *ctx, const json_t *j, const char *what,
                                          sw_stored_assessment_t *out);
void sw_stored_assessment_free(sw_stored_assessment_t *s);
/* Why gauge g of stored assessment s needs attention, in tr's language from its stored
 * reasons and values (as sw_gauge_health_why); the stored English text when it has
 * no reasons (one stored before they were). */
void sw_stored_sensor_why(const sw_stored_assessment_t *s, const sw_stored_sensor_t *g, const sw_tr_t *tr,
                          char *why, size_t n);
/* Why a period's passages were left out of the comparison (passages_left_out_reason:
 * trains in no library without enough baseline passages of their layout), in tr's
 * language (NULL: English, the stored assessment's). */
void sw_left_out_reason(const sw_tr_t *tr, char *why, size_t n);

#endif
