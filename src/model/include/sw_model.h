/* strainwatch bridge model: the layered box section (EI and neutral axis from
 * plates, damage reducing the bottom-flange modulus), Euler–Bernoulli finite
 * elements per simply supported span, modes from LAPACK, and the strain operator
 * of each sensor.
 *
 * Conventions: deflection w is positive downward, loads positive downward, x is the
 * local coordinate of a span measured from its start bearing (the end a train in
 * the "up" direction reaches first; overhangs have x < 0 and x > span_m). Strain is
 * tension-positive and dimensionless (multiply by 1e6 for microstrain). */
#ifndef SW_MODEL_H
#define SW_MODEL_H

#include <stdbool.h>
#include <stddef.h>

#include "sw_config.h"
#include "sw_core.h"

/* Properties of a transformed layered section. */
typedef struct sw_section_props {
  double EA_N;           /* axial stiffness */
  double EI_Nm2;         /* bending stiffness about the neutral axis, stiffness factor applied */
  double z_na_m;         /* neutral axis height above the soffit */
  double height_m;       /* top of the highest plate */
  double bottom_fibre_m; /* distance from the neutral axis down to the soffit (= z_na_m) */
} sw_section_props_t;

/* Computes the transformed section of the plates with the bottom plate's modulus
 * multiplied by bottom_factor (1 = healthy, 1 - alpha when degraded) and EI
 * multiplied by stiffness_factor. Each plate adds E·b·t (axial) and
 * E·(b·t³/12 + b·t·(z - z_na)²) (bending). */
void sw_section_compute(const sw_cfg_section_t *sec, double bottom_factor, double stiffness_factor,
                        sw_section_props_t *out);

/* A sensor placed on the model. */
typedef struct sw_sensor_model {
  const char *id;   /* borrowed from the configuration */
  unsigned span;    /* 1-based */
  double x_fixed_m; /* from the fixed bearing, as configured */
  double x_m;       /* local coordinate from the start bearing */
  double gauge_m;
  double fibre_z_m; /* height above the soffit */
  size_t index;     /* in the bridge's sensor list */
} sw_sensor_model_t;

/* One simply supported span as Hermite-cubic beam elements. Degrees of freedom are
 * (w, dw/dx) per node; the two bearing deflections are removed. Matrices are dense
 * column-major n_dof × n_dof (a few hundred DOF: dense is simple and fast enough). */
typedef struct sw_span_model {
  unsigned number; /* 1-based */
  double span_m;   /* calculation span */
  double length_m; /* girder length */
  double overhang_start_m, overhang_end_m;
  double line_start_m; /* line coordinate of the start bearing */
  bool fixed_at_start; /* the fixed bearing is at x = 0 */
  double mass_kg_m, damping_ratio, stiffness_factor;
  double E_factor;             /* conditions it was built at (sw_model_conditions_t) */
  double end_restraint_Nm_rad; /* rotational spring at each bearing, N·m/rad (0: simply supported) */
  sw_section_props_t healthy;  /* section without damage, E_factor applied */

  size_t n_nodes;
  double *x_node; /* node coordinates, ascending, from -overhang_start_m to span_m + overhang_end_m */
  size_t n_elem;  /* n_nodes - 1 */
  double *EI_elem, *z_na_elem; /* per element, with damage */
  int *dof;                    /* 2 per node: free-DOF index, or -1 where a bearing fixes it */
  size_t n_dof;
  double *K, *M; /* reduced stiffness and consistent mass */
  size_t kd;     /* their band: the most DOFs apart that they couple */
  double
      *K_chol; /* Cholesky factor of K (lower) in LAPACK's band storage, kd + 1 rows, for static solutions */

  size_t n_modes;
  double *omega_rad_s; /* ascending */
  double *freq_hz;
  double *phi; /* n_dof × n_modes, M-orthonormal: phi' M phi = I */

  size_t n_sensors;                  /* sensors on this span */
  const sw_sensor_model_t **sensors; /* borrowed from the bridge model */
  double *strain_op;                 /* n_sensors × n_dof row-major: strain = strain_op · u */
  double *mode_strain; /* n_sensors × n_modes: strain mode shapes (per unit modal coordinate) */
  double *mode_disp;   /* n_sensors × n_modes: mode shapes (deflection) at the sensors */
} sw_span_model_t;

typedef struct sw_bridge_model {
  const char *name; /* borrowed */
  size_t n_spans;
  sw_span_model_t *spans;
  size_t n_sensors; /* the configuration's strain gauges (its sensors of kind strain), in its order */
  sw_sensor_model_t *sensors;
  double line_length_m;   /* from the first girder's start to the last girder's end */
  const sw_config_t *cfg; /* borrowed: the configuration it was built from */
} sw_bridge_model_t;

/* Builds the model of every span from the configuration: its damage zones plus
 * n_extra further zones (e.g. from --damage), meshes, assembles, solves the
 * generalised eigenproblem (LAPACK dsygvd) and builds the sensor operators.
 * cfg must outlive the model. Caller destroys with sw_bridge_model_destroy. */
sw_status_t sw_bridge_model_create(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *extra,
                                   size_t n_extra, sw_bridge_model_t **out);
/* The same, but only span only_span (1-based; 0: every span) is meshed and solved:
 * the others keep their geometry, properties and sensor lists with no elements,
 * matrices or modes (n_nodes 0). For work on one span, e.g. the calibration's many
 * degraded models. */
sw_status_t sw_bridge_model_create_span(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *extra,
                                        size_t n_extra, unsigned only_span, sw_bridge_model_t **out);
/* The conditions a span's model is built at: the environment of the simulated
 * world (sw_environment_at, sw_sim.h). */
typedef struct sw_model_conditions {
  double E_factor;      /* multiplies every plate's modulus (> 0; 1: as configured) */
  double end_restraint; /* rotational restraint κ = k L / EI_healthy at each bearing (>= 0; 0: none) */
} sw_model_conditions_t;

/* sw_bridge_model_create_span at conditions cond (NULL: E_factor 1, no restraint,
 * the same model bit for bit). E_factor scales every plate's modulus: EI and EA of
 * every element and of the healthy section, the neutral axis stays. end_restraint
 * adds k = κ·EI_healthy/span_m (EI_healthy with E_factor) to the rotation DOF at
 * both bearing nodes. SW_EUSAGE for a factor <= 0 or a negative restraint. */
sw_status_t sw_bridge_model_create_at(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *extra,
                                      size_t n_extra, unsigned only_span, const sw_model_conditions_t *cond,
                                      sw_bridge_model_t **out);
/* A copy of ref at modulus factor E_factor with no end restraint, by scaling rather
 * than solving again: ref must have been built at no conditions (E_factor 1, no
 * restraint). K and EI times E_factor, the Cholesky factor times √E_factor, ω and
 * the frequencies times √E_factor; the mesh, the modes (M-orthonormal: M is
 * unchanged), the sensor operators and the neutral axes are ref's. The same model as
 * sw_bridge_model_create_at's at {E_factor, 0} but for rounding (its eigensolution
 * agrees to ~1e-7 in f1), for a fraction of the cost. ref and its configuration
 * must outlive the copy; caller destroys it with sw_bridge_model_destroy.
 * SW_EUSAGE for a factor <= 0 or a ref built at other conditions. */
sw_status_t sw_bridge_model_scaled(sw_ctx_t *ctx, const sw_bridge_model_t *ref, double E_factor,
                                   sw_bridge_model_t **out);
/* Frees a model; accepts NULL and half-built models. */
void sw_bridge_model_destroy(sw_bridge_model_t *m);

/* Element holding x (clamped to the girder) and the Hermite shape functions there:
 * N[0..3] for w, dN[0..3] = dN/dx, ddN[0..3] = d²N/dx², for the element's DOFs
 * (w_i, θ_i, w_j, θ_j). Any of the output arrays may be NULL. */
size_t sw_span_shape(const sw_span_model_t *s, double x, double N[4], double dN[4], double ddN[4]);

/* Deflection (m) at x from the free-DOF vector u. */
double sw_span_deflection(const sw_span_model_t *s, const double *u, double x);
/* Slope dw/dx at x. */
double sw_span_slope(const sw_span_model_t *s, const double *u, double x);

/* Adds a downward point force P (N) at x to the free-DOF load vector f (consistent
 * nodal loads); forces over a bearing go straight into it and add nothing. */
void sw_span_add_point_load(const sw_span_model_t *s, double x, double P_N, double *f);
/* Adds a uniform downward load q (N/m) over the whole girder. */
void sw_span_add_uniform_load(const sw_span_model_t *s, double q_N_m, double *f);
/* Solves K u = f (static response); u and f may alias. */
void sw_span_static(const sw_span_model_t *s, const double *f, double *u);
/* The static response of s with the rotational restraint κ = k L / EI_healthy
 * added at both bearings (as sw_bridge_model_create_at's end_restraint, on top of
 * s's own), without building that model: K's factor and two more solves (the
 * Woodbury identity). u and f may alias; κ 0 is sw_span_static. SW_EUSAGE for a
 * negative restraint, SW_ENOMEM. */
sw_status_t sw_span_static_restrained(sw_ctx_t *ctx, const sw_span_model_t *s, double kappa, const double *f,
                                      double *u);

/* Mean strain over the gauge of span sensor j (0 ≤ j < n_sensors) for u. */
double sw_span_sensor_strain(const sw_span_model_t *s, size_t j, const double *u);
/* The index in s->sensors of the sensor named id, or -1 if it is not on this span. */
int sw_span_sensor_index(const sw_span_model_t *s, const char *id);

/* The index in s->sensors of the sensor nearest mid-span (the first of equals), or
 * SIZE_MAX when the span has none. */
size_t sw_span_mid_sensor(const sw_span_model_t *s);

/* Span by 1-based number, or NULL. */
const sw_span_model_t *sw_bridge_span(const sw_bridge_model_t *m, unsigned number);

/* Maps a position from the fixed bearing to the local coordinate of the span. */
double sw_span_local_x(const sw_span_model_t *s, double x_from_fixed_m);

/* ---- trains ---- */

typedef enum sw_load_class { SW_LOAD_EMPTY, SW_LOAD_PARTIAL, SW_LOAD_NORMAL, SW_LOAD_FULL } sw_load_class_t;

/* Parses "empty", "partial", "normal", "full"; returns -1 for anything else. */
int sw_load_class_parse(const char *name);
const char *sw_load_class_name(sw_load_class_t c);

/* A car of the vertical model. Sprung cars are the 10-DOF model (body bounce and
 * pitch, two bogies bounce and pitch, four wheelsets); others are moving forces. */
typedef struct sw_car_model {
  bool sprung;
  size_t first_axle, n_axles; /* into the train's axle arrays */
  double m_body_kg, J_body_kgm2, m_bogie_kg, J_bogie_kgm2, m_wheelset_kg;
  double k1_N_m, c1_Ns_m, k2_N_m, c2_Ns_m;
  double lc_m;     /* half the bogie pitch */
  double lt_m;     /* half the wheelbase */
  double centre_m; /* body centre behind the first axle of the train */
} sw_car_model_t;

typedef struct sw_train_model {
  char name[64];
  sw_load_class_t load;
  size_t n_cars;
  sw_car_model_t *cars;
  size_t n_axles;
  double *axle_m;      /* distance behind the first axle, ascending from 0 */
  double *axle_load_N; /* static axle load */
  double length_m;     /* first to last axle */
  double mass_kg;      /* total */
} sw_train_model_t;

/* Builds the named train with the load class from the configuration's custom trains
 * (first) or the built-in library (CRH2, CRH380A, HSLM-A1..A10). SW_EUSAGE for an
 * unknown name, listing the known ones. Caller destroys with sw_train_destroy. */
sw_status_t sw_train_create(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_train_library_t *lib,
                            const char *name, sw_load_class_t load, sw_train_model_t **out);
void sw_train_destroy(sw_train_model_t *t);

/* ---- track ---- */

/* Vertical stiffness and damping per wheelset of the track under a wheel: wheel–rail
 * contact, rail on fasteners and support layer in series (paper §2.3: a massless
 * visco-elastic element). */
typedef struct sw_track_element {
  double k_N_m, c_Ns_m;
  double k_contact_N_m, k_rail_N_m, c_rail_Ns_m, k_support_N_m, c_support_Ns_m; /* the parts */
  double spread_half_m; /* half the length over which the rail spreads a wheel load, π/(2β) */
  bool rigid;           /* wheels follow the rail */
} sw_track_element_t;

/* Builds the CRTS III element for a static wheelset load (the Hertz contact is
 * linearised there). */
void sw_track_crts3(double wheelset_load_N, bool rigid, sw_track_element_t *out);

/* One-sided PSD of the vertical profile in m²/(cycle/m) at spatial frequency n
 * (cycle/m) for the spectrum; 0 for SW_SPECTRUM_NONE. */
double sw_irregularity_psd(sw_spectrum_t spectrum, double n_cyc_m);

#endif
