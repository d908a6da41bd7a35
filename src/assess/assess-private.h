/* What the assess module's files share and nothing else sees: the JSON number
 * conventions of its stored texts (calibration, temperature model, assessment), and
 * what the feature extraction (features.c) hands the fatigue counting
 * (fatigue_count.c). */
#ifndef SW_ASSESS_PRIVATE_H
#define SW_ASSESS_PRIVATE_H

#include <jansson.h>
#include <math.h>

#include "sw_assess.h"

/* A number, or null when it is not finite (JSON has no NaN). */
static inline json_t *assess_json_num(double v) { return isfinite(v) ? json_real(v) : json_null(); }

/* o's number under key k, NAN when it is missing or not a number. */
static inline double assess_num_of(const json_t *o, const char *k) {
  const json_t *v = json_object_get(o, k);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

/* The girder's modulus at T (°C) over its modulus at the configuration's
 * environment.reference_c, 1 + E_per_c (T − reference_c) (the simulation's modulus,
 * sw_environment_from_girder, which this module cannot call: sim is not below it); 1
 * when T is not finite or there is no configuration.
 * Strain under a load goes as its inverse. */
double assess_modulus_factor(const sw_config_t *cfg, double T);
/* The same from E_per_c and reference_c given: 1 + E_per_c (T − reference_c), 1 when T
 * is not finite. */
double assess_modulus_at(double E_per_c, double reference_c, double T);

/* The library trains met so far by a stage, built once each with the configuration's
 * nominal loads (at most ASSESS_MAX_TRAINS; more are not built). */
#define ASSESS_MAX_TRAINS 16
typedef struct assess_train_cache {
  size_t n;
  char name[ASSESS_MAX_TRAINS][SW_ID_MAX];
  sw_train_model_t *t[ASSESS_MAX_TRAINS];
} assess_train_cache_t;
/* Train `name` of the cache, built on first use; NULL when it cannot be (not in the
 * library, the cache full). */
const sw_train_model_t *assess_cached_train(assess_train_cache_t *c, const sw_config_t *cfg,
                                            const sw_train_library_t *lib, const char *name);
void assess_train_cache_free(assess_train_cache_t *c);

/* Static strain (µε) at the span's sensors with the train's first axle ref·L past the
 * entry bearing, travelling in direction dir: E[n_sensors]. f and u of n_dof
 * (update.c; the gauges' health, health.c, too). */
void assess_static_profile(const sw_span_model_t *sp, const sw_train_model_t *t, double ref, int dir,
                           double *f, double *u, double *E);

/* Robust standard deviation of white noise in y[0..n) from its second differences
 * (work: n / 8 + 1 doubles; features.c). */
double assess_noise_sigma(const double *y, size_t n, double *work);

/* What the counting reads of a passage's extraction: the strain of the record's strain
 * channels (channel-major, µε, trend removed, n samples each), the usable ones chs[0..nh)
 * and each channel's sensor on the span (sp->sensors[ch_sensor[c]]). */
typedef struct fatigue_input {
  const double *y;
  size_t n;
  const size_t *chs;
  size_t nh;
  const int *ch_sensor;
} fatigue_input_t;

/* The counting's workspace, allocated once with the extractor. */
typedef struct fatigue_ws {
  double *coef; /* per channel */
  double *sig, *tp, *work;
  sw_cycle_t *cyc;
  size_t cap;
} fatigue_ws_t;

sw_status_t fatigue_ws_init(sw_ctx_t *ctx, fatigue_ws_t *ws, size_t max_samples, size_t max_ch);
void fatigue_ws_free(fatigue_ws_t *ws);

/* The configured fatigue details of span sp counted into f->fatigue (allocated here):
 * each detail's stress history (a gauge on it times E, or plane sections at its
 * position), its turning points with the gate of fatigue.gate_noise times the
 * history's noise, rainflow, the cycles binned. A detail that cannot be counted
 * (its gauge faulty or missing; no usable gauge away from the neutral axis) says
 * why in its path and counts nothing. */
sw_status_t fatigue_count(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_span_model_t *sp,
                          const fatigue_input_t *in, fatigue_ws_t *ws, sw_passage_features_t *f);

/* ---- weighing (weigh.c, issue 21) ---- */

/* The normal equations of a passage's axle loads (features_weigh.c builds them from
 * the influence lines): A = GᵀG (na × na, row-major), b = Gᵀy, yy = yᵀy over m
 * observations (µε² per N² and so on); m_eff: how many of them are independent (the
 * strain is low-passed and sampled finer, and the errors are alike at the sensors). */
/* The influence-line calibration's node spacing (m, at most; README, "Weighing"). */
#define SW_INFL_NODE_M 1.0
/* The static strain at span s's sensor whose reciprocal displacements are h (K⁻¹ of
 * its strain row) for a unit load at local x. */
double assess_influence_at(const sw_span_model_t *s, const double *h, double xx);
/* The nodes of span sp's influence-line calibration: the girder's ends, every sensor,
 * gaps filled to at most SW_INFL_NODE_M; *out (malloc'd) of *n, ascending. */
sw_status_t assess_infl_nodes(sw_ctx_t *ctx, const sw_span_model_t *sp, double **out, size_t *n);

/* The calibration's "influence_lines" (null without lines) and back (null or absent:
 * none). */
json_t *assess_infl_to_json(const sw_infl_calibration_t *ic);
sw_status_t assess_infl_from_json(sw_ctx_t *ctx, const json_t *o, sw_infl_calibration_t *ic);

typedef struct weigh_normal {
  double *A, *b;
  double yy, m, m_eff;
  double correlation; /* for the uncertainty: how many observations one independent one is worth */
  size_t na;
} weigh_normal_t;

typedef struct weigh_result {
  bool ok;
  double P_N[SW_MAX_AXLES], u_N[SW_MAX_AXLES]; /* loads and their standard uncertainties */
  double total_N, total_u_N;                   /* their sum */
  double vehicle_u_N[SW_MAX_VEHICLES];         /* each vehicle's sum's standard uncertainty */
  double mu;                                   /* the chosen regularisation, in mean diagonals of A */
  size_t n_bogies_joined;                      /* axle pairs of a bogie the data did not separate */
} weigh_result_t;

/* The loads from ne: the differences of consecutive axles of one bogie (bogie[a] the
 * axle's bogie) regularised by μ·mean(diag A), μ by generalised cross-validation on
 * the independent observations, RSS / (1 − tr H / m_eff)² (mu_fixed when finite);
 * their covariance σ² M⁻¹AM⁻¹ (σ² the residual's variance per observation times
 * ne->correlation) gives each load's, each vehicle's (vehicle[a] the axle's vehicle)
 * and the total's uncertainty. out->ok false when the equations are
 * singular or too few; only SW_ENOMEM fails. */
sw_status_t weigh_solve(sw_ctx_t *ctx, const weigh_normal_t *ne, const unsigned char *bogie,
                        const unsigned char *vehicle, double mu_fixed, double model_u, weigh_result_t *out);

/* The evidence of finding d (its α and zone against the frequency, the deflection,
 * the strain mode and a redundant gauge) and its class, into d->evidence
 * (faultclass.c). cal may be NULL (nothing predicted: undecided). */
void assess_fault_evidence(const sw_span_model_t *sp, const sw_span_calibration_t *cal,
                           const sw_condition_rules_t *rules, const sw_span_assessment_t *a,
                           sw_damage_finding_t *d);

#endif
