/* Coupled train–track–bridge integration (implicit Newmark, average acceleration). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_sim.h"

#define NV 10 /* DOFs of a sprung car */

/* Per-span data of the bridge side. */
typedef struct span_sim {
  const sw_span_model_t *m;
  size_t n_dyn;                /* modes integrated */
  size_t q0;                   /* offset of its modes in the global modal vector */
  double *h_sens;              /* n_sensors × n_dof: residual-flexibility strain vectors */
  double *h_mid;               /* n_dof: residual-flexibility mid-span deflection vector */
  double *phi_mid;             /* n_dyn: mode shapes at mid-span */
  double girder_s0, girder_s1; /* line coordinates of the girder ends */
} span_sim_t;

/* A wheel's load share on one girder. */
typedef struct contact {
  int span;
  double x; /* local coordinate where the share acts */
  double f; /* share of the wheel load */
  size_t elem;
  double N[4];
} contact_t;

/* A sprung car's matrices and state for the current passage. */
typedef struct car_sim {
  double M[NV];         /* diagonal mass */
  double K[NV * NV];    /* suspension stiffness (column-major) */
  double C[NV * NV];    /* suspension damping */
  double Ainv[NV * NV]; /* inverse of the effective matrix of the car */
  double z[NV], zd[NV], zdd[NV];
  double y[NV]; /* workspace */
  int active;   /* integrated now: from approach_m before the bridge until it has left */
} car_sim_t;

struct sw_sim {
  sw_ctx_t *ctx;
  const sw_bridge_model_t *model;
  sw_sim_options_t opt;
  size_t n_spans;
  span_sim_t *spans;
  size_t nb;            /* bridge modal DOFs */
  double *omega, *zeta; /* per global mode */
  double *q, *qd, *qdd, *rb, *S, *Uq, *Vq;
  double *tr_s, *tr_dt; /* per mode: exact free-vibration transition over a sample and a step (4 each) */
  size_t max_axles;
  /* per axle: up to two contacts with girders (near a joint the rail shares the
   * wheel load between the girder ends) and the participation of every bridge mode */
  contact_t *ax_c;            /* max_axles × 2 */
  int *ax_nc;                 /* contacts in use */
  double *ax_phi;             /* max_axles × nb: w_bridge under the wheel = ϕ_jᵀ q */
  size_t *ax_lo, *ax_hi;      /* nonzero range of ϕ_j */
  unsigned char *ax_car_idle; /* the axle's car is not integrated at present */
  double *ax_r, *ax_rd;       /* profile and its rate under the axle */
  double *ax_F;               /* contact force */
  car_sim_t *cars;
  size_t max_cars;
  sw_track_element_t track;
  sw_sim_output_t out;
  size_t out_cap_samples;
};

void sw_sim_options_default(const sw_config_t *cfg, sw_sim_options_t *o) {
  o->rate_hz = cfg->records.rate_hz;
  o->window_s = cfg->records.window_s;
  o->trigger_distance_m = cfg->records.trigger_distance_m;
  o->dt_s = cfg->simulation.step_s;
  o->approach_m = cfg->simulation.approach_m;
  o->dyn_max_hz = cfg->simulation.modes_max_hz;
  o->damping_scale = 1.0;
  o->spread_half_m = -1.0;
  o->rigid_contact = cfg->track.contact == SW_CONTACT_RIGID;
}

void sw_sim_destroy(sw_sim_t *s) {
  if (!s) return;
  if (s->spans)
    for (size_t i = 0; i < s->n_spans; i++) {
      free(s->spans[i].h_sens);
      free(s->spans[i].h_mid);
      free(s->spans[i].phi_mid);
    }
  free(s->spans);
  free(s->omega);
  free(s->zeta);
  free(s->q);
  free(s->qd);
  free(s->qdd);
  free(s->rb);
  free(s->S);
  free(s->Uq);
  free(s->Vq);
  free(s->tr_s);
  free(s->tr_dt);
  free(s->ax_c);
  free(s->ax_nc);
  free(s->ax_phi);
  free(s->ax_lo);
  free(s->ax_hi);
  free(s->ax_car_idle);
  free(s->ax_r);
  free(s->ax_rd);
  free(s->ax_F);
  free(s->cars);
  free(s->out.strain);
  free(s->out.defl_mid_m);
  free(s->out.acc_mid_mps2);
  free(s->out.first_axle_s_m);
  free(s);
}

/* Residual flexibility of span sp for a DOF-space "observation" vector b (a sensor's
 * strain row or a deflection's shape functions): h = K⁻¹ bᵀ − Σ_r (b·φ_r / ω_r²) φ_r
 * over the integrated modes; by reciprocity N(x)·h is the quasi-static response of
 * the left-out modes to a unit load at x. */
static void residual_vector(const span_sim_t *sp, const double *b, double *h) {
  const sw_span_model_t *m = sp->m;
  size_t n = m->n_dof;
  sw_span_static(m, b, h);
  for (size_t r = 0; r < sp->n_dyn; r++) {
    const double *phi = m->phi + r * n;
    double c = 0;
    for (size_t d = 0; d < n; d++)
      c += b[d] * phi[d];
    c /= m->omega_rad_s[r] * m->omega_rad_s[r];
    for (size_t d = 0; d < n; d++)
      h[d] -= c * phi[d];
  }
}

/* Modes of span model m integrated dynamically: those up to dyn_max_hz, at least one. */
static size_t dyn_modes(const sw_span_model_t *m, double dyn_max_hz) {
  size_t nd = 0;
  while (nd < m->n_modes && m->freq_hz[nd] <= dyn_max_hz)
    nd++;
  return nd ? nd : 1;
}

/* What span sp takes from its model sp->m: the residual-flexibility vectors of its
 * sensors and of the mid-span deflection, and the mode shapes at mid-span (arrays
 * sized for it already). */
static sw_status_t span_modal_fill(sw_ctx_t *ctx, span_sim_t *sp) {
  const sw_span_model_t *m = sp->m;
  size_t n = m->n_dof;
  double *b = sw_calloc(ctx, n, sizeof(double));
  if (!b) return SW_ENOMEM;
  for (size_t j = 0; j < m->n_sensors; j++)
    residual_vector(sp, m->strain_op + j * n, sp->h_sens + j * n);
  sw_span_add_point_load(m, m->span_m / 2, 1.0, b);
  residual_vector(sp, b, sp->h_mid);
  for (size_t r = 0; r < sp->n_dyn; r++)
    sp->phi_mid[r] = sw_span_deflection(m, m->phi + r * n, m->span_m / 2);
  free(b);
  return SW_OK;
}

/* The global modal frequencies and dampings from the spans' models. */
static void modes_fill(sw_sim_t *s) {
  for (size_t i = 0; i < s->n_spans; i++) {
    const span_sim_t *sp = &s->spans[i];
    for (size_t r = 0; r < sp->n_dyn; r++) {
      s->omega[sp->q0 + r] = sp->m->omega_rad_s[r];
      s->zeta[sp->q0 + r] = sp->m->damping_ratio;
    }
  }
}

sw_status_t sw_sim_set_model(sw_sim_t *s, const sw_bridge_model_t *model) {
  if (model->n_spans != s->n_spans || model->n_sensors != s->out.n_sensors)
    return sw_fail(s->ctx, SW_EUSAGE, "simulator: a model of %zu spans and %zu sensors, made for %zu and %zu",
                   model->n_spans, model->n_sensors, s->n_spans, s->out.n_sensors);
  for (size_t i = 0; i < s->n_spans; i++) {
    const sw_span_model_t *m = &model->spans[i], *was = s->spans[i].m;
    if (m->n_dof != was->n_dof || m->n_sensors != was->n_sensors ||
        dyn_modes(m, s->opt.dyn_max_hz) != s->spans[i].n_dyn || m->length_m != was->length_m)
      return sw_fail(s->ctx, SW_EUSAGE,
                     "simulator: span %zu of the model has other DOFs, sensors or integrated modes than the "
                     "simulator was made for",
                     i + 1);
  }
  s->model = model;
  for (size_t i = 0; i < s->n_spans; i++) {
    s->spans[i].m = &model->spans[i];
    sw_status_t st = span_modal_fill(s->ctx, &s->spans[i]);
    if (st != SW_OK) return st;
  }
  modes_fill(s);
  return SW_OK;
}

sw_status_t sw_sim_create(sw_ctx_t *ctx, const sw_bridge_model_t *model, const sw_sim_options_t *opt,
                          size_t max_axles, sw_sim_t **out) {
  *out = NULL;
  if (!(opt->rate_hz > 0) || !(opt->window_s > 0) || !(opt->approach_m > 0) || opt->dt_s < 0)
    return sw_fail(ctx, SW_EUSAGE, "simulator: rate, window and approach must be > 0, step >= 0");
  sw_sim_t *s = sw_calloc(ctx, 1, sizeof *s);
  if (!s) return SW_ENOMEM;
  s->ctx = ctx;
  s->model = model;
  s->opt = *opt;
  if (s->opt.dt_s == 0) s->opt.dt_s = 1.0 / (4.0 * opt->rate_hz);
  s->n_spans = model->n_spans;
  s->spans = sw_calloc(ctx, s->n_spans, sizeof *s->spans);
  if (!s->spans) goto oom;
  double girder_s = 0;
  for (size_t i = 0; i < s->n_spans; i++) {
    span_sim_t *sp = &s->spans[i];
    const sw_span_model_t *m = &model->spans[i];
    sp->m = m;
    size_t nd = dyn_modes(m, opt->dyn_max_hz);
    sp->n_dyn = nd;
    sp->q0 = s->nb;
    s->nb += nd;
    sp->girder_s0 = girder_s;
    sp->girder_s1 = girder_s + m->length_m;
    girder_s = sp->girder_s1 + model->cfg->bridge.joint_gap_m;
    size_t n = m->n_dof;
    sp->h_sens = sw_calloc(ctx, m->n_sensors * n, sizeof(double));
    sp->h_mid = sw_calloc(ctx, n, sizeof(double));
    sp->phi_mid = sw_calloc(ctx, nd, sizeof(double));
    if (!sp->h_sens || !sp->h_mid || !sp->phi_mid || span_modal_fill(ctx, sp) != SW_OK) goto oom;
  }
  size_t nb = s->nb;
  s->omega = sw_calloc(ctx, nb, sizeof(double));
  s->zeta = sw_calloc(ctx, nb, sizeof(double));
  s->q = sw_calloc(ctx, nb, sizeof(double));
  s->qd = sw_calloc(ctx, nb, sizeof(double));
  s->qdd = sw_calloc(ctx, nb, sizeof(double));
  s->rb = sw_calloc(ctx, nb, sizeof(double));
  s->Uq = sw_calloc(ctx, nb, sizeof(double));
  s->Vq = sw_calloc(ctx, nb, sizeof(double));
  s->S = sw_calloc(ctx, nb * nb, sizeof(double));
  s->tr_s = sw_calloc(ctx, 4 * nb, sizeof(double));
  s->tr_dt = sw_calloc(ctx, 4 * nb, sizeof(double));
  if (!s->tr_s || !s->tr_dt || !s->omega || !s->zeta || !s->q || !s->qd || !s->qdd || !s->rb || !s->S ||
      !s->Uq || !s->Vq)
    goto oom;
  modes_fill(s);
  s->max_axles = max_axles;
  s->max_cars = max_axles;
  s->ax_c = sw_calloc(ctx, 2 * max_axles, sizeof(contact_t));
  s->ax_nc = sw_calloc(ctx, max_axles, sizeof(int));
  s->ax_phi = sw_calloc(ctx, max_axles * nb, sizeof(double));
  s->ax_lo = sw_calloc(ctx, max_axles, sizeof(size_t));
  s->ax_hi = sw_calloc(ctx, max_axles, sizeof(size_t));
  s->ax_car_idle = sw_calloc(ctx, max_axles, 1);
  s->ax_r = sw_calloc(ctx, max_axles, sizeof(double));
  s->ax_rd = sw_calloc(ctx, max_axles, sizeof(double));
  s->ax_F = sw_calloc(ctx, max_axles, sizeof(double));
  s->cars = sw_calloc(ctx, s->max_cars, sizeof(car_sim_t));
  if (!s->ax_c || !s->ax_nc || !s->ax_phi || !s->ax_lo || !s->ax_hi || !s->ax_car_idle || !s->ax_r ||
      !s->ax_rd || !s->ax_F || !s->cars)
    goto oom;
  /* output buffers for the window */
  size_t ns = (size_t)floor(opt->window_s * opt->rate_hz + 0.5);
  s->out_cap_samples = ns;
  s->out.n_samples = ns;
  s->out.rate_hz = opt->rate_hz;
  s->out.n_sensors = model->n_sensors;
  s->out.n_spans = model->n_spans;
  s->out.strain = sw_calloc(ctx, ns * (model->n_sensors ? model->n_sensors : 1), sizeof(double));
  s->out.defl_mid_m = sw_calloc(ctx, ns * model->n_spans, sizeof(double));
  s->out.acc_mid_mps2 = sw_calloc(ctx, ns * model->n_spans, sizeof(double));
  s->out.first_axle_s_m = sw_calloc(ctx, ns, sizeof(double));
  if (!s->out.strain || !s->out.defl_mid_m || !s->out.acc_mid_mps2 || !s->out.first_axle_s_m) goto oom;
  *out = s;
  return SW_OK;
oom:
  sw_sim_destroy(s);
  return SW_ENOMEM;
}

/* ---- vehicle matrices ---- */

/* Adds k·b·bᵀ to the 10×10 column-major matrix A. */
static void add_outer(double *A, const double b[NV], double k) {
  for (int j = 0; j < NV; j++)
    for (int i = 0; i < NV; i++)
      A[j * NV + i] += k * b[i] * b[j];
}

/* Suspension stiffness and damping of a 10-DOF car. DOFs: body bounce, body pitch,
 * bogie 1 (front) bounce and pitch, bogie 2 bounce and pitch, wheelsets 1-4 front
 * to back. Pitch θ positive nose-down: a point a ahead of a centre moves z + aθ.
 * Each spring's elongation is e = bᵀx and adds k·b·bᵀ. */
static void car_matrices(const sw_car_model_t *c, double ds, car_sim_t *cs) {
  memset(cs->K, 0, sizeof cs->K);
  memset(cs->C, 0, sizeof cs->C);
  if (c->n_axles == 1) {
    /* a sprung mass: the body on the primary suspension over one wheelset (DOFs 0
     * and 6); the other DOFs are inert unit oscillators that nothing excites */
    for (int k = 0; k < NV; k++) {
      cs->M[k] = 1.0;
      cs->K[k * NV + k] = 1.0;
    }
    cs->M[0] = c->m_body_kg;
    cs->M[6] = c->m_wheelset_kg;
    cs->K[0] = cs->K[6 * NV + 6] = 0.0;
    double b[NV] = {0};
    b[0] = 1;
    b[6] = -1;
    add_outer(cs->K, b, c->k1_N_m);
    add_outer(cs->C, b, c->c1_Ns_m * ds);
    return;
  }
  const double M[NV] = {c->m_body_kg,     c->J_body_kgm2,  c->m_bogie_kg,    c->J_bogie_kgm2,
                        c->m_bogie_kg,    c->J_bogie_kgm2, c->m_wheelset_kg, c->m_wheelset_kg,
                        c->m_wheelset_kg, c->m_wheelset_kg};
  memcpy(cs->M, M, sizeof M);
  for (int i = 0; i < 2; i++) {
    double sg = i == 0 ? 1.0 : -1.0;
    double b[NV] = {0};
    b[0] = 1;
    b[1] = sg * c->lc_m;
    b[2 + 2 * i] = -1;
    add_outer(cs->K, b, c->k2_N_m);
    add_outer(cs->C, b, c->c2_Ns_m * ds);
    for (int j = 0; j < 2; j++) {
      double sj = j == 0 ? 1.0 : -1.0;
      double p[NV] = {0};
      p[2 + 2 * i] = 1;
      p[3 + 2 * i] = sj * c->lt_m;
      p[6 + 2 * i + j] = -1;
      add_outer(cs->K, p, c->k1_N_m);
      add_outer(cs->C, p, c->c1_Ns_m * ds);
    }
  }
}

/* Inverts a 10×10 matrix in place (LAPACK LU). */
static int invert10(double *A) {
  lapack_int ipiv[NV];
  if (LAPACKE_dgetrf(LAPACK_COL_MAJOR, NV, NV, A, NV, ipiv) != 0) return -1;
  if (LAPACKE_dgetri(LAPACK_COL_MAJOR, NV, A, NV, ipiv) != 0) return -1;
  return 0;
}

/* ---- positions ---- */

/* Axle positions for a first-axle line coordinate, the girders each wheel loads,
 * the participation of the bridge modes and the profile under it (ṡ = rate of
 * change of s). A girder takes the share clamp((s - s0 + d)/2d) · clamp((s1 + d - s)/2d)
 * of a wheel at s, acting at the nearest point of the girder: the rail spreads the
 * load over ±d = π/(2β), β = (k/4EI)^¼ of the rail on its fasteners (a Winkler beam; the
 * paper's Table 3 track), so a wheel crossing a joint hands its load
 * over gradually instead of as a step. */
static void locate_axles(sw_sim_t *s, const sw_train_model_t *t, double s_first, int dir, double sdot,
                         const sw_profile_t *prof) {
  const double d = s->opt.spread_half_m >= 0 ? s->opt.spread_half_m : s->track.spread_half_m;
  for (size_t j = 0; j < t->n_axles; j++) {
    if (s->ax_car_idle[j]) continue; /* a car not integrated now is off the bridge */
    double sj = s_first - dir * t->axle_m[j];
    double *ph = s->ax_phi + j * s->nb;
    for (size_t r = s->ax_lo[j]; r < s->ax_hi[j]; r++)
      ph[r] = 0; /* forget the last position */
    int nc = 0;
    size_t lo = s->nb, hi = 0;
    for (size_t i = 0; i < s->n_spans && nc < 2; i++) {
      const span_sim_t *sp = &s->spans[i];
      if (sj < sp->girder_s0 - d || sj > sp->girder_s1 + d) continue;
      double f = d > 0 ? fmin(1.0, (sj - sp->girder_s0 + d) / (2 * d)) *
                             fmin(1.0, (sp->girder_s1 + d - sj) / (2 * d))
                       : 1.0;
      if (f <= 0) continue;
      contact_t *c = &s->ax_c[2 * j + (size_t)nc];
      const sw_span_model_t *m = sp->m;
      c->span = (int)i;
      c->f = f;
      c->x = fmin(fmax(sj, sp->girder_s0), sp->girder_s1) - sp->girder_s0 - m->overhang_start_m;
      c->elem = sw_span_shape(m, c->x, c->N, NULL, NULL);
      const int *dd = m->dof + 2 * c->elem;
      for (size_t r = 0; r < sp->n_dyn; r++) {
        const double *phi = m->phi + r * m->n_dof;
        double v = 0;
        for (int k = 0; k < 4; k++)
          if (dd[k] >= 0) v += c->N[k] * phi[dd[k]];
        ph[sp->q0 + r] = f * v;
      }
      if (sp->q0 < lo) lo = sp->q0;
      if (sp->q0 + sp->n_dyn > hi) hi = sp->q0 + sp->n_dyn;
      nc++;
    }
    if (nc == 0) lo = hi = 0;
    s->ax_nc[j] = nc;
    s->ax_lo[j] = lo;
    s->ax_hi[j] = hi;
    double r = 0, drds = 0;
    if (prof) sw_profile_eval(prof, sj, &r, &drds);
    s->ax_r[j] = r;
    s->ax_rd[j] = drds * sdot;
  }
}

/* ϕ_jᵀ v */
static double phi_dot(const sw_sim_t *s, size_t j, const double *v) {
  const double *ph = s->ax_phi + j * s->nb;
  double acc = 0;
  for (size_t r = s->ax_lo[j]; r < s->ax_hi[j]; r++)
    acc += ph[r] * v[r];
  return acc;
}

/* v += a ϕ_j */
static void phi_axpy(const sw_sim_t *s, size_t j, double a, double *v) {
  const double *ph = s->ax_phi + j * s->nb;
  for (size_t r = s->ax_lo[j]; r < s->ax_hi[j]; r++)
    v[r] += a * ph[r];
}

/* ---- the time step ---- */

typedef struct nm {
  double a0, a1, a2, a3, a4, a5, a6, a7;
} nm_t;

/* Newmark average acceleration (γ = 1/2, β = 1/4) coefficients, Bathe's notation. */
static nm_t newmark(double dt) {
  const double g = 0.5, b = 0.25;
  return (nm_t){1 / (b * dt * dt), g / (b * dt),         1 / (b * dt), 1 / (2 * b) - 1,
                g / b - 1,         dt / 2 * (g / b - 2), dt * (1 - g), g * dt};
}

/* Effective matrices of every sprung car for this passage. */
static sw_status_t prepare_cars(sw_sim_t *s, const sw_train_model_t *t, const nm_t *c, double kt, double ct,
                                double ds) {
  for (size_t i = 0; i < t->n_cars; i++) {
    const sw_car_model_t *car = &t->cars[i];
    if (!car->sprung) continue;
    car_sim_t *cs = &s->cars[i];
    car_matrices(car, ds, cs);
    for (int k = 0; k < NV * NV; k++)
      cs->Ainv[k] = cs->K[k] + c->a1 * cs->C[k];
    for (int k = 0; k < NV; k++)
      cs->Ainv[k * NV + k] += c->a0 * cs->M[k];
    for (int w = 0; w < (int)car->n_axles; w++)
      cs->Ainv[(6 + w) * NV + 6 + w] += kt + c->a1 * ct;
    if (invert10(cs->Ainv) != 0)
      return sw_fail(s->ctx, SW_ENUMERIC, "train %s car %zu: singular vehicle matrix", t->name, i + 1);
  }
  return SW_OK;
}

/* Static equilibrium of car i on its wheels' track springs over the profile under
 * its axles (located already). */
static sw_status_t init_car_static(sw_sim_t *s, const sw_train_model_t *t, size_t i, double kt) {
  const sw_car_model_t *car = &t->cars[i];
  car_sim_t *cs = &s->cars[i];
  double A[NV * NV];
  memcpy(A, cs->K, sizeof A);
  double f[NV] = {0};
  for (int w = 0; w < (int)car->n_axles; w++) {
    A[(6 + w) * NV + 6 + w] += kt;
    f[6 + w] = kt * s->ax_r[car->first_axle + (size_t)w];
  }
  lapack_int ipiv[NV];
  if (LAPACKE_dgesv(LAPACK_COL_MAJOR, NV, 1, A, NV, ipiv, f, NV) != 0)
    return sw_fail(s->ctx, SW_ENUMERIC, "train %s car %zu: no static equilibrium", t->name, i + 1);
  memcpy(cs->z, f, sizeof f);
  memset(cs->zd, 0, sizeof cs->zd);
  memset(cs->zdd, 0, sizeof cs->zdd);
  return SW_OK;
}

/* Starts and stops the integration of each sprung car: a car joins, in static
 * equilibrium, when its front axle is approach_m before the bridge and leaves once
 * its last axle is past the far girder end and the rail's load spreading; cars do
 * not interact but through the bridge, so nothing is lost. u(x) is the travel
 * coordinate from the bridge entry. */
static sw_status_t update_active_cars(sw_sim_t *s, const sw_train_model_t *t, double u_first, double L,
                                      double spread, double kt, double s_first, int dir, double sdot,
                                      const sw_profile_t *prof) {
  for (size_t i = 0; i < t->n_cars; i++) {
    const sw_car_model_t *car = &t->cars[i];
    if (!car->sprung) continue;
    car_sim_t *cs = &s->cars[i];
    double u_front = u_first - t->axle_m[car->first_axle];
    double u_rear = u_first - t->axle_m[car->first_axle + car->n_axles - 1];
    int want = u_front >= -s->opt.approach_m && u_rear <= L + spread;
    if (want == cs->active) continue;
    cs->active = want;
    for (size_t a = 0; a < car->n_axles; a++)
      s->ax_car_idle[car->first_axle + a] = (unsigned char)!want;
    if (want) {
      locate_axles(s, t, s_first, dir, sdot, prof);
      sw_status_t st = init_car_static(s, t, i, kt);
      if (st != SW_OK) return st;
    } else {
      for (size_t a = 0; a < car->n_axles; a++) {
        size_t j = car->first_axle + a;
        double *ph = s->ax_phi + j * s->nb;
        for (size_t r = s->ax_lo[j]; r < s->ax_hi[j]; r++)
          ph[r] = 0;
        s->ax_nc[j] = 0;
        s->ax_lo[j] = s->ax_hi[j] = 0;
      }
    }
  }
  return SW_OK;
}

/* Exact state transition of each free damped mode over h (no axle on the bridge):
 * q(h) = e^{-ζωh}[q0 (cos ω_d h + ζω/ω_d sin ω_d h) + q̇0 sin ω_d h / ω_d],
 * q̇(h) = e^{-ζωh}[-q0 ω²/ω_d sin ω_d h + q̇0 (cos ω_d h − ζω/ω_d sin ω_d h)],
 * so the free vibration that frequency identification reads has no
 * discretisation error. tr holds the four coefficients per mode. */
static void free_transition(const sw_sim_t *s, double h, double ds, double *tr) {
  for (size_t r = 0; r < s->nb; r++) {
    double w = s->omega[r], z = s->zeta[r] * ds, wd = w * sqrt(1 - z * z);
    double e = exp(-z * w * h), cs = cos(wd * h), sn = sin(wd * h);
    tr[4 * r + 0] = e * (cs + z * w / wd * sn);
    tr[4 * r + 1] = e * sn / wd;
    tr[4 * r + 2] = -e * w * w / wd * sn;
    tr[4 * r + 3] = e * (cs - z * w / wd * sn);
  }
}

static void step_free_exact(sw_sim_t *s, const double *tr, double ds) {
  for (size_t r = 0; r < s->nb; r++) {
    double w = s->omega[r], z = s->zeta[r] * ds, q0 = s->q[r], v0 = s->qd[r];
    double q = tr[4 * r] * q0 + tr[4 * r + 1] * v0, v = tr[4 * r + 2] * q0 + tr[4 * r + 3] * v0;
    s->q[r] = q;
    s->qd[r] = v;
    s->qdd[r] = -w * w * q - 2 * z * w * v;
  }
}

/* Solves A x = b in place for a small symmetric positive definite A (column-major,
 * lower triangle used, overwritten by its Cholesky factor). The condensed system has
 * a handful of modes: at that size LAPACK's call overhead (argument and NaN checks)
 * costs more than the arithmetic, and this runs every step. */
static int cholesky_solve(double *A, size_t n, double *b) {
  for (size_t j = 0; j < n; j++) {
    double d = A[j * n + j];
    for (size_t k = 0; k < j; k++)
      d -= A[k * n + j] * A[k * n + j];
    if (!(d > 0)) return -1;
    d = sqrt(d);
    A[j * n + j] = d;
    for (size_t i = j + 1; i < n; i++) {
      double v = A[j * n + i];
      for (size_t k = 0; k < j; k++)
        v -= A[k * n + i] * A[k * n + j];
      A[j * n + i] = v / d;
    }
  }
  for (size_t i = 0; i < n; i++) {
    double v = b[i];
    for (size_t k = 0; k < i; k++)
      v -= A[k * n + i] * b[k];
    b[i] = v / A[i * n + i];
  }
  for (size_t i = n; i-- > 0;) {
    double v = b[i];
    for (size_t k = i + 1; k < n; k++)
      v -= A[i * n + k] * b[k];
    b[i] = v / A[i * n + i];
  }
  return 0;
}

/* One coupled step to the positions already located (at t + dt). */
static sw_status_t step_coupled(sw_sim_t *s, const sw_train_model_t *t, const nm_t *c, double kt, double ct,
                                double ds, int any_on) {
  size_t nb = s->nb;
  double kap = kt + c->a1 * ct;
  if (!any_on) {
    /* nothing on the bridge: the modes vibrate freely and every car runs on its own */
    step_free_exact(s, s->tr_dt, ds);
    for (size_t ci = 0; ci < t->n_cars; ci++) {
      const sw_car_model_t *car = &t->cars[ci];
      car_sim_t *cs = &s->cars[ci];
      if (!car->sprung || !cs->active) continue;
      double rv[NV], U[NV];
      for (int k = 0; k < NV; k++) {
        U[k] = c->a1 * cs->z[k] + c->a4 * cs->zd[k] + c->a5 * cs->zdd[k];
        rv[k] = cs->M[k] * (c->a0 * cs->z[k] + c->a2 * cs->zd[k] + c->a3 * cs->zdd[k]);
      }
      for (int k = 0; k < NV; k++)
        for (int l = 0; l < NV; l++)
          rv[k] += cs->C[l * NV + k] * U[l];
      for (size_t w = 0; w < car->n_axles; w++) {
        size_t j = car->first_axle + w;
        rv[6 + w] += kt * s->ax_r[j] + ct * s->ax_rd[j] + ct * U[6 + w];
      }
      for (int k = 0; k < NV; k++) {
        double zn = 0;
        for (int l = 0; l < NV; l++)
          zn += cs->Ainv[l * NV + k] * rv[l];
        double an = c->a0 * (zn - cs->z[k]) - c->a2 * cs->zd[k] - c->a3 * cs->zdd[k];
        cs->zd[k] += c->a6 * cs->zdd[k] + c->a7 * an;
        cs->zdd[k] = an;
        cs->z[k] = zn;
      }
    }
    return SW_OK;
  }
  /* bridge: diagonal part and predictors */
  memset(s->S, 0, nb * nb * sizeof(double));
  for (size_t r = 0; r < nb; r++) {
    double w = s->omega[r], cz = 2 * s->zeta[r] * w * ds;
    s->S[r * nb + r] = w * w + c->a0 + c->a1 * cz;
    s->Uq[r] = c->a1 * s->q[r] + c->a4 * s->qd[r] + c->a5 * s->qdd[r];
    s->Vq[r] = c->a0 * s->q[r] + c->a2 * s->qd[r] + c->a3 * s->qdd[r];
    s->rb[r] = s->Vq[r] + cz * s->Uq[r];
  }
  for (size_t ci = 0; ci < t->n_cars; ci++) {
    const sw_car_model_t *car = &t->cars[ci];
    if (!car->sprung) {
      for (size_t a = 0; a < car->n_axles; a++) {
        size_t j = car->first_axle + a;
        phi_axpy(s, j, t->axle_load_N[j], s->rb);
      }
      continue;
    }
    car_sim_t *cs = &s->cars[ci];
    if (!cs->active) continue;
    const int nw = (int)car->n_axles;
    double rv[NV], U[NV];
    for (int k = 0; k < NV; k++) {
      U[k] = c->a1 * cs->z[k] + c->a4 * cs->zd[k] + c->a5 * cs->zdd[k];
      rv[k] = cs->M[k] * (c->a0 * cs->z[k] + c->a2 * cs->zd[k] + c->a3 * cs->zdd[k]);
    }
    for (int k = 0; k < NV; k++) {
      double acc = 0;
      for (int l = 0; l < NV; l++)
        acc += cs->C[l * NV + k] * U[l];
      rv[k] += acc;
    }
    int on = 0;
    for (int w = 0; w < nw; w++) {
      size_t j = car->first_axle + (size_t)w;
      double pu = phi_dot(s, j, s->Uq);
      rv[6 + w] += kt * s->ax_r[j] + ct * s->ax_rd[j] + ct * (U[6 + w] - pu);
      if (s->ax_nc[j] > 0) {
        on = 1;
        /* bridge side: static load, irregularity and contact damping predictors */
        phi_axpy(s, j, t->axle_load_N[j] - kt * s->ax_r[j] - ct * s->ax_rd[j] + ct * (pu - U[6 + w]), s->rb);
      }
    }
    /* y = A_vv⁻¹ r_v; bridge rhs gets κ Φᵀ y_w; S gets Φᵀ(κI − κ²W)Φ */
    for (int k = 0; k < NV; k++) {
      double acc = 0;
      for (int l = 0; l < NV; l++)
        acc += cs->Ainv[l * NV + k] * rv[l];
      cs->y[k] = acc;
    }
    if (!on) continue;
    for (int w = 0; w < nw; w++) {
      size_t j = car->first_axle + (size_t)w;
      phi_axpy(s, j, kap * cs->y[6 + w], s->rb);
    }
    for (int w1 = 0; w1 < nw; w1++) {
      size_t j1 = car->first_axle + (size_t)w1;
      if (!s->ax_nc[j1]) continue;
      const double *ph1 = s->ax_phi + j1 * nb;
      for (int w2 = 0; w2 < nw; w2++) {
        size_t j2 = car->first_axle + (size_t)w2;
        if (!s->ax_nc[j2]) continue;
        const double *ph2 = s->ax_phi + j2 * nb;
        double q = -kap * kap * cs->Ainv[(6 + w2) * NV + 6 + w1] + (w1 == w2 ? kap : 0.0);
        for (size_t b = s->ax_lo[j2]; b < s->ax_hi[j2]; b++)
          for (size_t a = s->ax_lo[j1]; a < s->ax_hi[j1]; a++)
            s->S[b * nb + a] += q * ph1[a] * ph2[b];
      }
    }
  }
  /* solve S q_new = rb (S symmetric positive definite) */
  if (cholesky_solve(s->S, nb, s->rb) != 0)
    return sw_fail(s->ctx, SW_ENUMERIC, "coupled step: condensed matrix not positive definite");
  for (size_t r = 0; r < nb; r++) {
    double qn = s->rb[r];
    double an = c->a0 * (qn - s->q[r]) - c->a2 * s->qd[r] - c->a3 * s->qdd[r];
    s->qd[r] += c->a6 * s->qdd[r] + c->a7 * an;
    s->qdd[r] = an;
    s->q[r] = qn;
  }
  /* back-substitute the cars: z = y + κ A_vv⁻¹[:, w] ϕ_wᵀ q */
  for (size_t ci = 0; ci < t->n_cars; ci++) {
    const sw_car_model_t *car = &t->cars[ci];
    if (!car->sprung) continue;
    car_sim_t *cs = &s->cars[ci];
    if (!cs->active) continue;
    const int nw = (int)car->n_axles;
    double zn[NV];
    memcpy(zn, cs->y, sizeof zn);
    for (int w = 0; w < nw; w++) {
      size_t j = car->first_axle + (size_t)w;
      double pq = phi_dot(s, j, s->q);
      if (pq == 0) continue;
      for (int k = 0; k < NV; k++)
        zn[k] += kap * cs->Ainv[(6 + w) * NV + k] * pq;
    }
    for (int k = 0; k < NV; k++) {
      double an = c->a0 * (zn[k] - cs->z[k]) - c->a2 * cs->zd[k] - c->a3 * cs->zdd[k];
      cs->zd[k] += c->a6 * cs->zdd[k] + c->a7 * an;
      cs->zdd[k] = an;
      cs->z[k] = zn[k];
    }
  }
  return SW_OK;
}

/* Contact forces on the bridge at the current state. */
static void contact_forces(sw_sim_t *s, const sw_train_model_t *t, double kt, double ct) {
  for (size_t ci = 0; ci < t->n_cars; ci++) {
    const sw_car_model_t *car = &t->cars[ci];
    for (size_t a = 0; a < car->n_axles; a++) {
      size_t j = car->first_axle + a;
      double F = t->axle_load_N[j];
      if (car->sprung && s->cars[ci].active) {
        const car_sim_t *cs = &s->cars[ci];
        F += kt * (cs->z[6 + a] - phi_dot(s, j, s->q) - s->ax_r[j]) +
             ct * (cs->zd[6 + a] - phi_dot(s, j, s->qd) - s->ax_rd[j]);
      }
      s->ax_F[j] = F;
    }
  }
}

/* Sensor strains and mid-span responses at the current state into sample k. */
static void sample(sw_sim_t *s, const sw_train_model_t *t, size_t k, int any_on) {
  sw_sim_output_t *o = &s->out;
  for (size_t i = 0; i < s->n_spans; i++) {
    const span_sim_t *sp = &s->spans[i];
    const sw_span_model_t *m = sp->m;
    size_t n = m->n_dof;
    double d = 0, a = 0;
    for (size_t r = 0; r < sp->n_dyn; r++) {
      d += sp->phi_mid[r] * s->q[sp->q0 + r];
      a += sp->phi_mid[r] * s->qdd[sp->q0 + r];
    }
    for (size_t j = 0; j < m->n_sensors; j++) {
      const double *psi = m->mode_strain + j * m->n_modes;
      double e = 0;
      for (size_t r = 0; r < sp->n_dyn; r++)
        e += psi[r] * s->q[sp->q0 + r];
      o->strain[k * o->n_sensors + m->sensors[j]->index] = e;
    }
    if (any_on) {
      for (size_t ax = 0; ax < t->n_axles; ax++) {
        for (int ci = 0; ci < s->ax_nc[ax]; ci++) {
          const contact_t *c = &s->ax_c[2 * ax + (size_t)ci];
          if (c->span != (int)i) continue;
          const int *dd = m->dof + 2 * c->elem;
          double F = s->ax_F[ax] * c->f;
          double hm = 0;
          for (int q = 0; q < 4; q++)
            if (dd[q] >= 0) hm += c->N[q] * sp->h_mid[dd[q]];
          d += hm * F;
          for (size_t j = 0; j < m->n_sensors; j++) {
            const double *h = sp->h_sens + j * n;
            double hs = 0;
            for (int q = 0; q < 4; q++)
              if (dd[q] >= 0) hs += c->N[q] * h[dd[q]];
            o->strain[k * o->n_sensors + m->sensors[j]->index] += hs * F;
          }
        }
      }
    }
    o->defl_mid_m[k * s->n_spans + i] = d;
    o->acc_mid_mps2[k * s->n_spans + i] = a;
  }
}

static int any_axle_on(const sw_sim_t *s, const sw_train_model_t *t) {
  for (size_t j = 0; j < t->n_axles; j++)
    if (s->ax_nc[j] > 0) return 1;
  return 0;
}

static void track_for(const sw_sim_t *s, const sw_train_model_t *t, sw_track_element_t *tr) {
  double P = 0;
  for (size_t j = 0; j < t->n_axles; j++)
    P += t->axle_load_N[j];
  sw_track_crts3(t->n_axles ? P / (double)t->n_axles : 0.0, s->opt.rigid_contact, tr);
}

sw_status_t sw_sim_run(sw_sim_t *s, const sw_train_model_t *t, double v, int dir, const sw_profile_t *prof,
                       const sw_sim_output_t **out) {
  *out = NULL;
  if (t->n_axles > s->max_axles)
    return sw_fail(s->ctx, SW_EUSAGE, "train %s has %zu axles, simulator sized for %zu", t->name, t->n_axles,
                   s->max_axles);
  if (!(v > 0) || !isfinite(v)) return sw_fail(s->ctx, SW_EUSAGE, "speed %g m/s, expected > 0", v);
  if (dir != 1 && dir != -1) return sw_fail(s->ctx, SW_EUSAGE, "direction %d, expected +1 or -1", dir);
  const sw_sim_options_t *o = &s->opt;
  sw_sim_output_t *res = &s->out;
  size_t ns = res->n_samples;
  memset(res->strain, 0, ns * (res->n_sensors ? res->n_sensors : 1) * sizeof(double));
  memset(res->defl_mid_m, 0, ns * s->n_spans * sizeof(double));
  memset(res->acc_mid_mps2, 0, ns * s->n_spans * sizeof(double));
  memset(s->q, 0, s->nb * sizeof(double));
  memset(s->qd, 0, s->nb * sizeof(double));
  memset(s->qdd, 0, s->nb * sizeof(double));

  const double L = s->model->line_length_m, D = o->trigger_distance_m;
  const double entry = dir > 0 ? 0.0 : L;
  /* line coordinate of the first axle at record time t */
#define S_FIRST(time) (entry + dir * (-D + v * (time)))
  for (size_t k = 0; k < ns; k++)
    res->first_axle_s_m[k] = S_FIRST((double)k / o->rate_hz);
  const span_sim_t *first_sp = dir > 0 ? &s->spans[0] : &s->spans[s->n_spans - 1];
  const span_sim_t *last_sp = dir > 0 ? &s->spans[s->n_spans - 1] : &s->spans[0];
  double first_bearing = dir > 0 ? first_sp->girder_s0 + first_sp->m->overhang_start_m
                                 : first_sp->girder_s1 - first_sp->m->overhang_end_m;
  double last_bearing = dir > 0 ? last_sp->girder_s1 - last_sp->m->overhang_end_m
                                : last_sp->girder_s0 + last_sp->m->overhang_start_m;
  res->t_enter_s = (D + dir * (first_bearing - entry)) / v;
  res->t_leave_s = (D + dir * (last_bearing - entry) + t->length_m) / v;
  /* the train is fully off the bridge once its last axle passes the far girder end */
  double t_off = (D + L + t->length_m) / v;

  track_for(s, t, &s->track);
  const sw_track_element_t tr = s->track;
  double ds = o->damping_scale;
  double kt = tr.k_N_m, ct = tr.c_Ns_m * ds;
  double Ts = 1.0 / o->rate_hz;
  size_t nsub = (size_t)ceil(Ts / o->dt_s - 1e-9);
  double dt = Ts / (double)nsub;
  nm_t c = newmark(dt);
  sw_status_t st = prepare_cars(s, t, &c, kt, ct, ds);
  if (st != SW_OK) return st;
  free_transition(s, Ts, ds, s->tr_s);
  free_transition(s, dt, ds, s->tr_dt);

  /* start sample-aligned, the first axle approach_m before the bridge */
  double t0 = (D - o->approach_m) / v;
  long k0 = (long)floor(t0 * o->rate_hz);
  double time = (double)k0 * Ts;
  const double spread = o->spread_half_m >= 0 ? o->spread_half_m : tr.spread_half_m;
  /* all cars wait; the moving-force ones are always located */
  for (size_t i = 0; i < t->n_cars; i++) {
    s->cars[i].active = 0;
    for (size_t a = 0; a < t->cars[i].n_axles; a++)
      s->ax_car_idle[t->cars[i].first_axle + a] = (unsigned char)t->cars[i].sprung;
  }
  for (size_t j = 0; j < t->n_axles; j++)
    s->ax_nc[j] = 0, s->ax_lo[j] = s->ax_hi[j] = 0;
  memset(s->ax_phi, 0, t->n_axles * s->nb * sizeof(double));
#define U_FIRST(time) (-D + v * (time))
  st = update_active_cars(s, t, U_FIRST(time), L, spread, kt, S_FIRST(time), dir, dir * v, prof);
  if (st != SW_OK) return st;
  locate_axles(s, t, S_FIRST(time), dir, dir * v, prof);
  res->steps = 0;
  int coupled = 1;
  for (long k = k0; k < (long)ns; k++) {
    if (k >= 0) {
      int on = coupled && any_axle_on(s, t);
      if (on) contact_forces(s, t, kt, ct);
      sample(s, t, (size_t)k, on);
    }
    if (k + 1 >= (long)ns) break;
    if (coupled && time > t_off) coupled = 0; /* last axle past the far girder end: nothing couples */
    if (!coupled) {
      step_free_exact(s, s->tr_s, ds);
    } else {
      for (size_t q = 0; q < nsub; q++) {
        time += dt;
        st = update_active_cars(s, t, U_FIRST(time), L, spread, kt, S_FIRST(time), dir, dir * v, prof);
        if (st != SW_OK) return st;
        locate_axles(s, t, S_FIRST(time), dir, dir * v, prof);
        st = step_coupled(s, t, &c, kt, ct, ds, any_axle_on(s, t));
        if (st != SW_OK) return st;
        res->steps++;
      }
    }
    /* re-express the time from the sample index to avoid drift of the sum */
    time = (double)(k + 1) * Ts;
  }
#undef S_FIRST
#undef U_FIRST
  *out = res;
  return SW_OK;
}

sw_status_t sw_sim_energy_check(sw_sim_t *s, const sw_train_model_t *t, double s_first, size_t n_steps,
                                unsigned long long seed, double *e0, double *e1) {
  if (t->n_axles > s->max_axles) return sw_fail(s->ctx, SW_EUSAGE, "train too long for the simulator");
  track_for(s, t, &s->track);
  double kt = s->track.k_N_m;
  nm_t c = newmark(s->opt.dt_s);
  sw_status_t st = prepare_cars(s, t, &c, kt, 0.0, 0.0);
  if (st != SW_OK) return st;
  for (size_t i = 0; i < t->n_cars; i++) {
    s->cars[i].active = t->cars[i].sprung;
    for (size_t a = 0; a < t->cars[i].n_axles; a++)
      s->ax_car_idle[t->cars[i].first_axle + a] = 0;
  }
  locate_axles(s, t, s_first, 1, 0.0, NULL);
  sw_rng_t rng;
  sw_rng_seed(&rng, seed);
  /* displace every DOF by a random pattern of realistic size: about 1 mm of
   * deflection in the first mode (mass-normalised: φ ~ 1/√(μL) ~ 1e-3), less above */
  for (size_t r = 0; r < s->nb; r++) {
    s->q[r] = sw_rng_normal(&rng) * s->omega[0] / s->omega[r];
    s->qd[r] = 0;
    s->qdd[r] = 0;
  }
  for (size_t ci = 0; ci < t->n_cars; ci++) {
    if (!t->cars[ci].sprung) continue;
    car_sim_t *cs = &s->cars[ci];
    for (int k = 0; k < NV; k++) {
      cs->z[k] = 1e-3 * sw_rng_normal(&rng);
      cs->zd[k] = 0;
    }
  }
  /* consistent initial accelerations: M a = F − K x (trapezoidal rule conserves the
   * energy exactly only from a consistent start) */
  double *Fq = s->Uq;
  memset(Fq, 0, s->nb * sizeof(double));
  for (size_t r = 0; r < s->nb; r++)
    Fq[r] = -s->omega[r] * s->omega[r] * s->q[r];
  for (size_t ci = 0; ci < t->n_cars; ci++) {
    const sw_car_model_t *car = &t->cars[ci];
    for (size_t a = 0; a < car->n_axles; a++) {
      size_t j = car->first_axle + a;
      double F = t->axle_load_N[j];
      if (car->sprung) F += kt * (s->cars[ci].z[6 + a] - phi_dot(s, j, s->q));
      phi_axpy(s, j, F, Fq);
    }
    if (!car->sprung) continue;
    car_sim_t *cs = &s->cars[ci];
    for (int k = 0; k < NV; k++) {
      double f = 0;
      for (int l = 0; l < NV; l++)
        f -= cs->K[l * NV + k] * cs->z[l];
      if (k >= 6 && k < 6 + (int)car->n_axles)
        f -= kt * (cs->z[k] - phi_dot(s, car->first_axle + (size_t)(k - 6), s->q));
      cs->zdd[k] = f / cs->M[k];
    }
  }
  for (size_t r = 0; r < s->nb; r++)
    s->qdd[r] = Fq[r];

  for (int pass = 0; pass < 2; pass++) {
    /* energy: ½ẋᵀMẋ + ½xᵀKx (suspension, bridge, track springs) − Σ P_j ϕ_jᵀq */
    double E = 0;
    for (size_t r = 0; r < s->nb; r++)
      E += 0.5 * s->qd[r] * s->qd[r] + 0.5 * s->omega[r] * s->omega[r] * s->q[r] * s->q[r];
    for (size_t ci = 0; ci < t->n_cars; ci++) {
      const sw_car_model_t *car = &t->cars[ci];
      for (size_t a = 0; a < car->n_axles; a++) {
        size_t j = car->first_axle + a;
        double pq = phi_dot(s, j, s->q);
        E -= t->axle_load_N[j] * pq;
        if (car->sprung) {
          double rel = s->cars[ci].z[6 + a] - pq;
          E += 0.5 * kt * rel * rel;
        }
      }
      if (!car->sprung) continue;
      const car_sim_t *cs = &s->cars[ci];
      for (int k = 0; k < NV; k++) {
        E += 0.5 * cs->M[k] * cs->zd[k] * cs->zd[k];
        for (int l = 0; l < NV; l++)
          E += 0.5 * cs->z[k] * cs->K[l * NV + k] * cs->z[l];
      }
    }
    if (pass == 0) {
      *e0 = E;
      for (size_t n = 0; n < n_steps; n++) {
        st = step_coupled(s, t, &c, kt, 0.0, 0.0, 1);
        if (st != SW_OK) return st;
      }
    } else {
      *e1 = E;
    }
  }
  return SW_OK;
}
