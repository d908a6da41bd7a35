/* strainwatch simulator: coupled train–track–bridge time integration in the vertical
 * plane and synthesis of the records a monitoring system delivers.
 *
 * Model: 10-DOF cars (or moving forces) on massless visco-elastic track elements;
 * every span as its FE modes up to dyn_max_hz integrated dynamically, the modes
 * left out added back quasi-statically (mode-acceleration method) so strain under
 * a concentrated axle is right at every sensor; implicit Newmark (average
 * acceleration) of the coupled system, the coupling re-evaluated every step and
 * solved by condensing the vehicle DOFs onto the bridge modes.
 *
 * Line coordinate s: 0 at the start of the first girder, increasing towards the
 * last span. Direction +1 runs that way, -1 the other way. */
#ifndef SW_SIM_H
#define SW_SIM_H

#include <stdbool.h>
#include <stddef.h>

#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"

/* Vertical rail profile along the line, on a uniform grid (positive downward). */
typedef struct sw_profile {
  double s0_m, ds_m;
  size_t n;
  double *r_m;
} sw_profile_t;

/* Generates a profile over [s0, s1] from the spectrum, wavelengths
 * [min_wavelength_m, max_wavelength_m], as a sum of cosines with uniform random
 * phases at the grid's spatial frequencies (computed by inverse FFT, FFTW):
 * r(s) = Σ √(2 S(n_k) Δn) cos(2π n_k s + φ_k). SW_SPECTRUM_NONE gives zeros.
 * Caller frees with sw_profile_destroy. */
sw_status_t sw_profile_create(sw_ctx_t *ctx, sw_spectrum_t spectrum, double min_wavelength_m,
                              double max_wavelength_m, double s0_m, double s1_m, double ds_m,
                              unsigned long long seed, sw_profile_t **out);
void sw_profile_destroy(sw_profile_t *p);
/* Profile and its slope at s (linear interpolation; 0 outside). */
void sw_profile_eval(const sw_profile_t *p, double s, double *r, double *drds);

typedef struct sw_sim_options {
  double rate_hz;            /* record sample rate */
  double window_s;           /* record length */
  double trigger_distance_m; /* the record starts when the first axle is this far before the bridge */
  double dt_s;               /* integration step; 0: a quarter of the sample interval */
  double approach_m;         /* vehicles start in static equilibrium this far before the bridge */
  double dyn_max_hz;         /* bridge modes up to this frequency are integrated */
  double damping_scale;      /* multiplies every damping (1; 0 for energy checks) */
  double spread_half_m; /* rail load spreading at girder ends, ±d; < 0: the track's π/(2β); 0: point loads */
  bool rigid_contact;
} sw_sim_options_t;

/* From the configuration's records and simulation sections (defaults: step a
 * quarter of the sample interval, approach 200 m, modes up to 120 Hz), its contact,
 * the track's load spreading. */
void sw_sim_options_default(const sw_config_t *cfg, sw_sim_options_t *o);

/* What a passage produced, sampled at rate_hz over the window. Clean values. */
typedef struct sw_sim_output {
  size_t n_samples;
  double rate_hz;
  size_t n_sensors; /* all sensors of the bridge, in configuration order */
  double *strain;   /* n_samples × n_sensors, sample-major, dimensionless */
  size_t n_spans;
  double *defl_mid_m;     /* n_samples × n_spans: mid-span deflection, downward positive */
  double *acc_mid_mps2;   /* n_samples × n_spans: mid-span acceleration */
  double *first_axle_s_m; /* n_samples: line coordinate of the first axle */
  double t_enter_s;       /* first axle reaches the first bearing in its direction */
  double t_leave_s;       /* last axle passes the last bearing */
  size_t steps;           /* integration steps taken */
} sw_sim_output_t;

typedef struct sw_sim sw_sim_t;

/* A simulator for a bridge model; workspaces sized for trains of up to max_axles
 * axles. Model and options are borrowed/copied respectively. */
sw_status_t sw_sim_create(sw_ctx_t *ctx, const sw_bridge_model_t *model, const sw_sim_options_t *opt,
                          size_t max_axles, sw_sim_t **out);
void sw_sim_destroy(sw_sim_t *s);
/* Points the simulator at another model of the same bridge (the same configuration
 * at other conditions: sw_bridge_model_create_at, sw_bridge_model_scaled), keeping
 * its workspaces: the modal data and the residual flexibilities are taken from the
 * new model, which is borrowed as at creation. A run then gives the bytes a new
 * simulator would. SW_EUSAGE, the simulator unchanged, when the model's spans,
 * sensors, DOFs or number of integrated modes differ from what it was made for
 * (make a new simulator then). */
sw_status_t sw_sim_set_model(sw_sim_t *s, const sw_bridge_model_t *model);

/* Simulates one passage: train at speed_mps in direction (+1/-1) over profile
 * (NULL: smooth track). out is filled and owned by the simulator until the next
 * run (valid while the simulator lives). */
sw_status_t sw_sim_run(sw_sim_t *s, const sw_train_model_t *train, double speed_mps, int direction,
                       const sw_profile_t *profile, const sw_sim_output_t **out);

/* Energy check of the integrator: the train standing still with its first axle at
 * s_first_m, undamped, every DOF displaced from equilibrium by the seeded pattern,
 * then stepped n_steps times with step dt_s. Writes the total mechanical energy
 * (kinetic + elastic - work of the constant static loads) before and after. */
sw_status_t sw_sim_energy_check(sw_sim_t *s, const sw_train_model_t *train, double s_first_m, size_t n_steps,
                                unsigned long long seed, double *e0_J, double *e1_J);

/* ---- what a monitoring system adds, its gauges' faults, and a period of traffic ---- */

/* What a gauge's faults do to its channel in one passage (all of its faults that
 * apply there, composed): the clean strain the gauge senses is scaled by gain,
 * offset_ue added, the noise's standard deviation scaled by noise_factor;
 * a dead channel reads a constant, its zero offset plus offset_ue (flat, as the
 * ingest's screening calls it). {1, 0, 1, false}: healthy. */
typedef struct sw_channel_fault {
  double gain;         /* factor on the clean strain the gauge reports, > 0 */
  double offset_ue;    /* added to every sample (µε) */
  double noise_factor; /* factor on the noise's standard deviation, >= 0 */
  bool dead;           /* reads a constant */
} sw_channel_fault_t;

/* The healthy channel: gain 1, no offset, noise factor 1, alive. */
void sw_channel_fault_clear(sw_channel_fault_t *f);

/* A fault of one gauge in the simulated world (fault.c), one --sensor-fault SPEC:
 * "SENSOR:KEY=VALUE[,KEY=VALUE...]" or "SENSOR:dead[,from=P]",
 * keys gain (> 0), offset (µε), drift (µε per month, the offset walking from the
 * origin), noise (a factor >= 0), from (a period: the fault applies to passages
 * starting at or after its start). */
typedef struct sw_sensor_fault {
  char spec[128];        /* as given */
  size_t sensor;         /* index into the model's sensors */
  char sensor_id[64];    /* its id */
  double gain;           /* 1 when not given */
  double offset_ue;      /* 0 */
  double drift_ue_month; /* 0: the offset does not walk */
  double noise_factor;   /* 1 */
  bool dead;
  bool has_from;    /* from=PERIOD given */
  long long from_s; /* its start (seconds since the epoch) */
} sw_sensor_fault_t;

/* The mean Gregorian month (365.2425 days / 12) in seconds: the unit of a drift. */
#define SW_FAULT_MONTH_S 2629746.0

/* Parses spec for the strain gauges of model m into *out. SW_EUSAGE naming the spec
 * and what is wrong: no "SENSOR:", a sensor that is not a strain gauge of the bridge,
 * an unknown key, a number that is not one (or gain <= 0, noise < 0, a value beyond
 * ±1e6), a malformed period, dead with gain, offset, drift or noise, a key given twice,
 * a spec of 128 bytes or more. */
sw_status_t sw_sensor_fault_parse(sw_ctx_t *ctx, const sw_bridge_model_t *m, const char *spec,
                                  sw_sensor_fault_t *out);

/* Whether fault f applies to a passage starting at start_s. */
bool sw_sensor_fault_active(const sw_sensor_fault_t *f, long long start_s);

/* The offset fault f adds at a passage starting at start_s (µε): its offset plus
 * its drift times the months since origin_s (from=PERIOD's start when given, else
 * the caller's: simulate's period's start). */
double sw_sensor_fault_offset_ue(const sw_sensor_fault_t *f, long long start_s, long long origin_s);

/* Composes fault f at a passage (active there, see sw_sensor_fault_active) into ch:
 * gains and noise factors multiply, offsets add, dead stays dead. */
void sw_sensor_fault_apply(const sw_sensor_fault_t *f, long long start_s, long long origin_s,
                           sw_channel_fault_t *ch);

/* Measurement effects added to the clean strain of a record. */
typedef struct sw_synth_options {
  double noise_ue;  /* white noise standard deviation */
  double drift_ue;  /* size of the slow thermal drift over the window */
  double offset_ue; /* standard deviation of the per-sensor offset */
  unsigned long long seed;
} sw_synth_options_t;

#define SW_SYNTH_MAX_CHANNELS 4096

/* Microstrain as a monitoring system would deliver it for the sensors listed by
 * index (n_sel of them): clean strain × 1e6 + offset + drift + noise, each seeded
 * and switched off by a zero. ue is n_samples × n_sel, sample-major (at most
 * SW_SYNTH_MAX_CHANNELS channels). The drift is a common quadratic trend over the
 * window (temperature) with ±30 % per sensor. */
void sw_sim_synthesize(const sw_sim_output_t *o, const size_t *sel, size_t n_sel,
                       const sw_synth_options_t *so, double *ue);
/* As sw_sim_synthesize with the gauges' faults: fault[c] for channel c (n_sel of
 * them; NULL: all healthy), see sw_channel_fault_t. The random draws are the same
 * whatever the faults, so a healthy channel's values are the same bytes as without
 * them; the gain applies to the clean strain alone (not to the zero offset, the
 * thermal drift or the noise). */
void sw_sim_synthesize_faulty(const sw_sim_output_t *o, const size_t *sel, size_t n_sel,
                              const sw_synth_options_t *so, const sw_channel_fault_t *fault, double *ue);

/* One planned passage of a simulated period. */
typedef struct sw_passage_plan {
  char id[48]; /* start time and sequence number: "2026-11-03T08:15:02Z-0042" */
  char start_utc[24];
  long long start_s; /* seconds since the epoch */
  char train[64];
  sw_load_class_t load;
  double speed_mps;
  int direction;           /* +1 from span 1 on, -1 the other way */
  unsigned long long seed; /* of its noise */
} sw_passage_plan_t;

/* Pins that override the mix; NULL / NAN / -1 leave it to chance. */
typedef struct sw_plan_pins {
  const char *train;
  double speed_mps;
  int load; /* sw_load_class_t or -1 */
} sw_plan_pins_t;

/* Spreads n passages over [start_s, end_s) during operating hours (06:00-24:00 UTC),
 * with train types, passenger loads and speeds drawn from the configuration's
 * traffic mix (seeded), both directions alike. plan has room for n. */
sw_status_t sw_sim_plan_period(sw_ctx_t *ctx, const sw_config_t *cfg, long long start_s, long long end_s,
                               size_t n, unsigned long long seed, const sw_plan_pins_t *pins,
                               sw_passage_plan_t *plan);

/* ---- the seasons of the simulated world (environment.c) ---- */

/* The environment of the bridge at one moment. */
typedef struct sw_environment_state {
  double air_c;         /* air temperature at the bridge */
  double girder_c;      /* the girder's effective temperature */
  double E_factor;      /* the concrete modulus relative to reference_c's */
  double end_restraint; /* rotational restraint κ = k L / EI at each bearing (frozen bearings, track) */
} sw_environment_state_t;

/* The state at t_s (seconds since the epoch, UTC) with the weather of seed:
 * air = annual_mean_c - annual_amplitude_c cos(2π (doy - coldest_day) / year) +
 * daily_amplitude_c cos(2π (hour - warmest_hour_utc) / 24) + w(t), the weather w an
 * AR(1) sequence of daily values (standard deviation weather_sd_c, correlation
 * exp(-1/weather_correlation_days) from day to day) linearly interpolated within the
 * day, each a pure function of (seed, day); the girder the air through a first-order
 * lag of girder_lag_h (the cosines in closed form, the weather integrated exactly
 * over the preceding 12 lag times); E_factor = 1 + E_per_c (girder - reference_c);
 * end_restraint = frozen_restraint · clamp((frozen_below_c - girder) /
 * freeze_ramp_c, 0, 1). Disabled: air = girder = reference_c, E_factor 1, no
 * restraint. */
void sw_environment_at(const sw_cfg_environment_t *env, unsigned long long seed, long long t_s,
                       sw_environment_state_t *out);
/* The state of a girder pinned at girder_c (simulate --temperature), whether the
 * environment is enabled or not: the air at the same temperature, E_factor and
 * end_restraint from it as above. */
void sw_environment_from_girder(const sw_cfg_environment_t *env, double girder_c,
                                sw_environment_state_t *out);

#endif
