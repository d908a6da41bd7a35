/* The passage weighed (stage 13 of sw_extract_features, features.c): the normal
 * equations of the axle loads from the influence lines, the girder's first-mode
 * vibration taken out of them, solved by weigh_solve (weigh.c); how well a measured
 * layout explains the strain (layout_ssr); and the influence-line sums of a known
 * train's passage for the calibration (inflcal.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "features-private.h"
#include <lapacke.h>

/* the share of the frozen girder's signature (tfit_solve) above which a passage's
 * influence-line sums are left out of the calibration */
#define FROZEN_SUMS_MAX 0.2
/* Axle loads: the influence lines sampled every LOAD_STEP_M of travel, the normal
 * equations ridged towards the common load by LOAD_RIDGE of their mean diagonal. */
#define LOAD_STEP_M 0.1
#define LOAD_RIDGE 1e-3
/* ... and no closer in time than a fifth of the low-pass period: the strain holds
 * nothing faster, so closer samples add cost and no information (the loads'
 * uncertainty counts the samples' correlation either way) */
#define LOAD_SAMPLES_PER_LOWPASS 5

/* The strain (µε per newton) at the sensor of influence line G of each axle a0 ..
 * a1 − 1 (at axle_m behind the first, which has travelled su, direction dir) that is
 * on the girder: m of them into e, their axles into idx; returns m. */
static size_t unit_strains(const span_infl_t *in, const double *G, const double *axle_m, size_t a0, size_t a1,
                           double su, int dir, double L, double *e, size_t *idx) {
  size_t m = 0;
  for (size_t a = a0; a < a1; a++) {
    double uu = su - axle_m[a];
    double xx = dir > 0 ? uu : L - uu;
    double g = (xx - in->x0) / INFL_STEP_M;
    if (g < 0 || g > (double)(in->n_grid - 1)) continue;
    e[m] = feat_at(G, in->n_grid, g) * 1e6;
    idx[m++] = a;
  }
  return m;
}

/* The travel past the entry bearing over which a load strains the girder (the
 * influence lines' grid in, span L, direction dir): [*lo, *hi]. */
void feat_girder_travel(const span_infl_t *in, double L, int dir, double *lo, double *hi) {
  double xe = in->x0 + (double)(in->n_grid - 1) * INFL_STEP_M;
  *lo = dir > 0 ? in->x0 : L - xe;
  *hi = dir > 0 ? xe : L - in->x0;
}

/* The axles [*a0, *a1) of na (axle_m ascending, behind the first) on the girder when
 * the first has travelled su: su − hi <= axle_m <= su − lo. For su that only grows
 * the window only moves on (start with *a0 = *a1 = 0). */
static void axles_on_girder(const double *axle_m, size_t na, double su, double lo, double hi, size_t *a0,
                            size_t *a1) {
  while (*a1 < na && axle_m[*a1] <= su - lo)
    (*a1)++;
  while (*a0 < *a1 && axle_m[*a0] < su - hi)
    (*a0)++;
}

/* The sample step of the weighing's observations at speed v (LOAD_STEP_M of travel,
 * at least LOAD_SAMPLES_PER_LOWPASS to the low-pass period). */
static size_t load_step(const sw_extractor_t *x, double v) {
  double by_travel = floor(LOAD_STEP_M / v * x->rate_hz);
  double by_time = floor(x->rate_hz / (LOAD_SAMPLES_PER_LOWPASS * x->opt.lowpass_hz));
  return (size_t)fmax(1.0, fmax(by_travel, by_time));
}

/* The normal equations of the axle loads (weigh_normal_t): the quasi-static strain of
 * every healthy channel over samples [f0, f1) against the model's influence lines at
 * the axle positions axle_m (na of them), speed v, entry time t0 and direction dir,
 * sampled every LOAD_STEP_M of travel. ne->A is the caller's to free. */
static sw_status_t load_normal_in(sw_ctx_t *ctx, const sw_extractor_t *x, const span_infl_t *in,
                                  const sw_span_model_t *sp, const size_t *chs, size_t nh, size_t n,
                                  size_t f0, size_t f1, double v, double t0, int dir, const double *axle_m,
                                  size_t na, weigh_normal_t *ne) {
  double Ts = 1.0 / x->rate_hz, L = sp->span_m;
  memset(ne, 0, sizeof *ne);
  ne->A = sw_calloc(ctx, na * na + na, sizeof(double));
  if (!ne->A) return SW_ENOMEM;
  ne->b = ne->A + na * na;
  ne->na = na;
  double *A = ne->A, *b = ne->b;
  double e[SW_MAX_AXLES];
  size_t idx[SW_MAX_AXLES];
  size_t step = load_step(x, v);
  /* what the observations are worth: the strain is low-passed at lowpass_hz, about
   * 2 lowpass_hz independent values a second, and what the influence lines leave out
   * (the girder's vibration, the wheels' dynamic loads) is alike at every sensor:
   * the independent observations are about as many as one sensor's independent
   * values over the passage (for choosing the regularisation); for the loads'
   * uncertainty the sensors' errors are taken as independent, the samples'
   * correlated over 1 / (2 lowpass_hz) (on simulated passages the errors so found
   * are the measured ones, tests/cli/weigh.sh) */
  double m_eff = fmax(1.0, (double)(f1 > f0 ? f1 - f0 : 0) * Ts * 2 * x->opt.lowpass_hz);
  ne->correlation = fmax(1.0, x->rate_hz / (double)step / (2 * x->opt.lowpass_hz));
  double lo, hi;
  feat_girder_travel(in, L, dir, &lo, &hi);
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    const double *G = in->G + (size_t)x->ch_sensor[c] * in->n_grid;
    const double *yl = x->yl + c * n;
    size_t a0 = 0, a1 = 0;
    for (size_t k = f0; k < f1 && k < n; k += step) {
      double su = v * ((double)k * Ts - t0);
      axles_on_girder(axle_m, na, su, lo, hi, &a0, &a1);
      size_t m = unit_strains(in, G, axle_m, a0, a1, su, dir, L, e, idx);
      ne->yy += yl[k] * yl[k];
      ne->m += 1;
      for (size_t i = 0; i < m; i++) {
        b[idx[i]] += e[i] * yl[k];
        for (size_t j = 0; j < m; j++)
          A[idx[i] * na + idx[j]] += e[i] * e[j];
      }
    }
  }
  ne->m_eff = fmin(m_eff, ne->m);
  return SW_OK;
}

/* load_normal_in through the model's influence lines. */
static sw_status_t load_normal(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                               const size_t *chs, size_t nh, size_t n, size_t f0, size_t f1, double v,
                               double t0, int dir, const double *axle_m, size_t na, weigh_normal_t *ne) {
  return load_normal_in(ctx, x, &x->infl[sp->number - 1], sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, na, ne);
}

/* The lines the weighing uses on span sp: the calibration's when set, else the model's. */
static const span_infl_t *weigh_lines(const sw_extractor_t *x, const sw_span_model_t *sp) {
  const span_infl_t *w = &x->wl[sp->number - 1];
  return w->G ? w : &x->infl[sp->number - 1];
}

/* The girder temperature the weighing's lines of span sp hold at (°C): a calibration's
 * (its baseline's median), else the configured model's, environment.reference_c; NAN
 * when not known (a calibration stored before it was kept). */
static double weigh_lines_temperature(const sw_extractor_t *x, const sw_span_model_t *sp) {
  const span_infl_t *w = &x->wl[sp->number - 1];
  const sw_config_t *cfg = x->model->cfg;
  return w->G ? w->temp_c : cfg ? cfg->environment.reference_c : NAN;
}

/* The weighed loads of f corrected from the lines' girder temperature to the
 * passage's (f->temperature_c): by the modulus's ratio, the loads, their and the
 * masses' uncertainties (the strain of a load goes as the modulus's inverse); left as
 * they are when either temperature is not known. */
static void weigh_at_temperature(const sw_extractor_t *x, const sw_span_model_t *sp,
                                 sw_passage_features_t *f) {
  double tl = weigh_lines_temperature(x, sp), tp = f->temperature_c;
  if (!isfinite(tl) || !isfinite(tp) || !isfinite(f->train_mass_kg)) return;
  const sw_config_t *cfg = x->model->cfg;
  double k = assess_modulus_factor(cfg, tp) / assess_modulus_factor(cfg, tl);
  for (size_t a = 0; a < f->n_axles; a++)
    f->axle_load_N[a] *= k, f->axle_load_u_N[a] *= k;
  f->train_mass_kg *= k;
  f->train_mass_u_kg *= k;
  for (size_t v = 0; v < f->n_vehicles && v < SW_MAX_VEHICLES; v++)
    f->vehicle_mass_u_kg[v] *= k;
}

/* weigh_lines of a passage whose signature fitted as a share phi of the frozen
 * girder's (tresult_t.frozen_share): those lines plus phi times what the restraint
 * changes in the model's (infl_f less infl), in x->wmix; weigh_lines' own when phi is
 * 0 or the span has no frozen lines. */
static const span_infl_t *weigh_lines_frozen(sw_extractor_t *x, const sw_span_model_t *sp, double phi) {
  const span_infl_t *w = weigh_lines(x, sp), *m = &x->infl[sp->number - 1], *fz = &x->infl_f[sp->number - 1];
  if (!(phi > 0) || !fz->G || !x->wmix.G || w->n_grid != m->n_grid || fz->n_grid != m->n_grid) return w;
  x->wmix.x0 = w->x0;
  x->wmix.n_grid = w->n_grid;
  for (size_t i = 0; i < sp->n_sensors * w->n_grid; i++)
    x->wmix.G[i] = w->G[i] + phi * (fz->G[i] - m->G[i]);
  return &x->wmix;
}

/* The girder's first mode in the weighing (issue 21). Near 81.6 m/s a harmonic of a
 * 20 m car meets the first frequency (8.16 Hz on the preset) and the vibration, which
 * the 20 Hz low-pass keeps, was read as load: up to 15 % moved between neighbouring
 * bogies at 80-85 m/s. Two terms take it out of the loads: each load's own dynamic
 * response in its column (the moving-force solution of the first mode, with the
 * model's frequency and damping: linear in the loads, so the least squares stays
 * linear), and what that misses of the vibration (the vehicles' suspensions, the
 * track's irregularity, a damping off the model's) fitted as a nuisance in the
 * first mode's strain shape, a(t) sin ω₁t + b(t) cos ω₁t with a and b linear between
 * knots every WEIGH_VIB_KNOT_S: a band of about ±1 / (2 WEIGH_VIB_KNOT_S) about f1,
 * eliminated from the normal equations (Schur complement). Measured on the 20 m-car
 * trains of tests/cli/weigh.sh at 60-90 m/s (README, "Weighing"). */
#define WEIGH_VIB_KNOT_S 0.25
/* a ridge of this share of the nuisance's mean diagonal keeps its block positive
 * definite where the first mode's shape is all but absent (a knot past the samples) */
#define WEIGH_VIB_RIDGE 1e-12

/* The first mode's deflection (per unit modal coordinate, M-orthonormal) at x on
 * span sp. */
static double mode1_at(const sw_span_model_t *sp, double xx) {
  double N[4];
  size_t e = sw_span_shape(sp, xx, N, NULL, NULL);
  const int *d = sp->dof + 2 * e;
  double w = 0;
  for (int k = 0; k < 4; k++)
    if (d[k] >= 0) w += N[k] * sp->phi[d[k]]; /* mode 0: the first n_dof values */
  return w;
}

/* The dynamic part of the first mode's response to a unit load (1 N) moving at v over
 * span sp in direction dir, from its entry at travel lo to hi and on (free
 * vibration): the modal coordinate less its static part F/ω₁², every Ts from the
 * entry, nu values into u. The modal equation q̈ + 2ζω₁q̇ + ω₁²q = φ₁(x(t)) by Newmark's
 * average acceleration (at 400 Hz and 8 Hz the period lengthens by (ω₁Ts)²/12,
 * 0.14 %, well inside the resonance's half-power width 2ζ). */
static void mode1_unit_response(const sw_span_model_t *sp, double v, int dir, double lo, double hi, double Ts,
                                size_t nu, double *u) {
  double w = sp->omega_rad_s[0], z = sp->damping_ratio, L = sp->span_m;
  double c = 2 * z * w, k = w * w, h = Ts;
  double keff = k + 2 * c / h + 4 / (h * h);
  double q = 0, qd = 0, qdd = 0;
  for (size_t i = 0; i < nu; i++) {
    double p = lo + v * h * (double)i;
    double F = p <= hi ? mode1_at(sp, dir > 0 ? p : L - p) : 0;
    if (i == 0) {
      qdd = F;
    } else {
      double pe = F + (4 / (h * h) * q + 4 / h * qd + qdd) + c * (2 / h * q + qd);
      double q1 = pe / keff;
      double qd1 = 2 / h * (q1 - q) - qd;
      qdd = 4 / (h * h) * (q1 - q) - 4 / h * qd - qdd;
      q = q1, qd = qd1;
    }
    u[i] = q - F / k;
  }
}

/* The nuisance's own block C (nc × nc, row-major) ridged by WEIGH_VIB_RIDGE of its
 * mean diagonal and factored in place (its lower Cholesky factor); false when it is
 * singular. */
static bool nuisance_factor(double *C, size_t nc) {
  double tr = 0;
  for (size_t i = 0; i < nc; i++)
    tr += C[i * nc + i];
  for (size_t i = 0; i < nc; i++)
    C[i * nc + i] += WEIGH_VIB_RIDGE * tr / (double)nc;
  return LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)nc, C, (lapack_int)nc) == 0;
}

/* The vibration's nuisance (nc unknowns) eliminated from ne: with B (na × nc,
 * row-major) its columns' products with the loads', C (nc × nc) with its own and dc
 * with the strain, A − B C⁻¹ Bᵀ, b − B C⁻¹ dc, yy − dcᵀ C⁻¹ dc; its unknowns taken off
 * the observations. B, C and dc are overwritten. Nothing is eliminated when C is
 * singular. */
static void nuisance_eliminate(weigh_normal_t *ne, double *B, double *C, double *dc, size_t nc) {
  size_t na = ne->na;
  if (!nuisance_factor(C, nc)) return;
  /* X = L⁻¹ Bᵀ in place: B row-major na × nc is Bᵀ column-major, and the row-major
   * lower factor L is column-major upper Lᵀ, solved transposed */
  LAPACKE_dtrtrs(LAPACK_ROW_MAJOR, 'L', 'N', 'N', (lapack_int)nc, 1, C, (lapack_int)nc, dc, 1);
  LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'T', 'N', (lapack_int)nc, (lapack_int)na, C, (lapack_int)nc, B,
                 (lapack_int)nc);
  for (size_t i = 0; i < na; i++) {
    for (size_t j = 0; j < na; j++)
      ne->A[i * na + j] -= feat_dot4(B + i * nc, B + j * nc, nc);
    ne->b[i] -= feat_dot4(B + i * nc, dc, nc);
  }
  ne->yy -= feat_dot4(dc, dc, nc);
  ne->m = fmax(1.0, ne->m - (double)nc);
  ne->m_eff = fmax(1.0, ne->m_eff - (double)nc);
}

/* The nuisance's four functions at time t (s) from the window's start: the two
 * knots about t, each with sin and cos of ω t (cv), from unknown 2 j0 on (*ci). */
static void nuisance_at(double t, double omega, size_t nk, double cv[4], size_t *ci) {
  double gk = t / WEIGH_VIB_KNOT_S;
  size_t j0 = (size_t)gk;
  if (j0 + 1 >= nk) j0 = nk - 2;
  double fr = gk - (double)j0, sn = sin(omega * t), cs = cos(omega * t);
  cv[0] = (1 - fr) * sn, cv[1] = (1 - fr) * cs, cv[2] = fr * sn, cv[3] = fr * cs;
  *ci = 2 * j0;
}

/* The girder's first mode added to the weighing's normal equations ne, built by
 * load_normal over the same samples (see WEIGH_VIB_KNOT_S): each axle's column gains
 * ψ d_a(t), ψ the first mode's strain at the channels and d_a the axle's unit dynamic
 * response (mode1_unit_response, shifted by its place in the train); with
 * w_a = Σ_c ψ_c G_c(x_a) and z = Σ_c ψ_c y_c every sample adds w dᵀ + d wᵀ + |ψ|² d dᵀ
 * to A and d z to b. Then the nuisance, eliminated. Nothing changes without a first
 * mode under the low-pass. */
static sw_status_t load_vibration(sw_ctx_t *ctx, const sw_extractor_t *x, const span_infl_t *in,
                                  const sw_span_model_t *sp, const size_t *chs, size_t nh, size_t n,
                                  size_t f0, size_t f1, double v, double t0, int dir, const double *axle_m,
                                  size_t na, weigh_normal_t *ne) {
  if (!sp->n_modes || !(sp->freq_hz[0] < x->opt.lowpass_hz) || f1 <= f0 || !nh || !na) return SW_OK;
  double Ts = 1.0 / x->rate_hz, L = sp->span_m, omega = sp->omega_rad_s[0];
  double lo, hi;
  feat_girder_travel(in, L, dir, &lo, &hi);
  size_t step = load_step(x, v);
  double su_end = v * ((double)f1 * Ts - t0);
  size_t nu = su_end > lo ? (size_t)ceil((su_end - lo) / (v * Ts)) + 2 : 2;
  size_t nk = (size_t)ceil((double)(f1 - f0) * Ts / WEIGH_VIB_KNOT_S) + 1, nc = 2 * nk;
  double *buf = sw_calloc(ctx, nu + nh + 3 * na + na * na + nc * na + nc * nc + nc, sizeof(double));
  if (!buf) return SW_ENOMEM;
  double *u = buf, *psi = u + nu, *w = psi + nh, *d = w + na, *r = d + na, *Dl = r + na, *B = Dl + na * na;
  double *C = B + nc * na, *dc = C + nc * nc, *A = ne->A, *b = ne->b, psi2 = 0, e[SW_MAX_AXLES];
  size_t idx[SW_MAX_AXLES], a0 = 0, a1 = 0;
  mode1_unit_response(sp, v, dir, lo, hi, Ts, nu, u);
  for (size_t q = 0; q < nh; q++) {
    psi[q] = sp->mode_strain[(size_t)x->ch_sensor[chs[q]] * sp->n_modes] * 1e6;
    psi2 += psi[q] * psi[q];
  }
  for (size_t k = f0; k < f1 && k < n; k += step) {
    double su = v * ((double)k * Ts - t0), zk = 0;
    axles_on_girder(axle_m, na, su, lo, hi, &a0, &a1);
    memset(w, 0, na * sizeof *w);
    for (size_t q = 0; q < nh; q++) {
      const double *G = in->G + (size_t)x->ch_sensor[chs[q]] * in->n_grid;
      size_t m = unit_strains(in, G, axle_m, a0, a1, su, dir, L, e, idx);
      for (size_t i = 0; i < m; i++)
        w[idx[i]] += psi[q] * e[i];
      zk += psi[q] * x->yl[chs[q] * n + k];
    }
    /* every axle that has entered vibrates the girder, on the girder or past it */
    for (size_t a = 0; a < a1; a++) {
      double g = fmax(0.0, (su - axle_m[a] - lo) / (v * Ts));
      size_t i0 = (size_t)g;
      d[a] = i0 + 1 < nu ? (1 - (g - (double)i0)) * u[i0] + (g - (double)i0) * u[i0 + 1] : 0;
      r[a] = w[a] + psi2 * d[a];
    }
    /* w dᵀ + d wᵀ + |ψ|² d dᵀ = r dᵀ + d wᵀ, its lower half */
    for (size_t i = 0; i < a1; i++) {
      b[i] += d[i] * zk;
      for (size_t j = 0; j <= i; j++)
        Dl[i * na + j] += r[i] * d[j] + d[i] * w[j];
    }
    double cv[4];
    size_t ci;
    nuisance_at((double)(k - f0) * Ts, omega, nk, cv, &ci);
    for (size_t mi = 0; mi < 4; mi++) {
      dc[ci + mi] += zk * cv[mi];
      for (size_t mj = 0; mj < 4; mj++)
        C[(ci + mi) * nc + ci + mj] += psi2 * cv[mi] * cv[mj];
      for (size_t a = 0; a < a1; a++)
        B[a * nc + ci + mi] += r[a] * cv[mi];
    }
  }
  for (size_t i = 0; i < na; i++) {
    A[i * na + i] += Dl[i * na + i];
    for (size_t j = 0; j < i; j++) {
      A[i * na + j] += Dl[i * na + j];
      A[j * na + i] += Dl[i * na + j];
    }
  }
  nuisance_eliminate(ne, B, C, dc, nc);
  free(buf);
  return SW_OK;
}

/* Stage 13, a measured layout: each axle's static load (f->axle_load_N, N) by least
 * squares of the quasi-static strain (load_normal) at the measured axle positions
 * (f->axle_m); the normal equations are ridged lightly (LOAD_RIDGE) towards the one
 * common load that fits best, which keeps two axles of a bogie, whose influence lines
 * are nearly alike, from trading load. Loads stay NAN when the equations are
 * singular. For comparing layouts (feat_layout_ssr); a passage's loads are weighed by
 * weigh_axles. */
static sw_status_t loads_of_layout(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                                   const size_t *chs, size_t nh, size_t n, size_t f0, size_t f1, double v,
                                   double t0, int dir, const double *axle_m, size_t na, double *load_N) {
  weigh_normal_t ne;
  sw_status_t st = load_normal(ctx, x, sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, na, &ne);
  if (st != SW_OK) return st;
  double *A = ne.A, *b = ne.b;
  double sa = 0, sb = 0, tr = 0;
  for (size_t i = 0; i < na; i++) {
    sb += b[i];
    tr += A[i * na + i];
    for (size_t j = 0; j < na; j++)
      sa += A[i * na + j];
  }
  double P0 = sa > 0 ? sb / sa : 0, lam = LOAD_RIDGE * tr / (double)na;
  for (size_t i = 0; i < na; i++) {
    A[i * na + i] += lam;
    b[i] += lam * P0;
  }
  lapack_int info =
      lam > 0 ? LAPACKE_dposv(LAPACK_ROW_MAJOR, 'U', (lapack_int)na, 1, A, (lapack_int)na, b, 1) : -1;
  for (size_t a = 0; a < na; a++)
    load_N[a] = info == 0 ? b[a] : NAN;
  free(ne.A);
  return SW_OK;
}

/* Stage 13: the passage weighed (issue 21): every axle's static load and its
 * uncertainty, each vehicle's and the train's mass, from the quasi-static strain at
 * the passage's axles (axle_m: known or measured; bp the recognised train's pattern,
 * measured for a measured layout, which has its bogies and vehicles already) by
 * weigh_solve (weigh.c). Without a solution the loads stay NAN. */
static sw_status_t weigh_axles(sw_ctx_t *ctx, const sw_extractor_t *x, const span_infl_t *in,
                               const sw_span_model_t *sp, const size_t *chs, size_t nh, size_t n, size_t f0,
                               size_t f1, double v, double t0, int dir, const double *axle_m,
                               const pattern_t *bp, bool measured, sw_passage_features_t *f) {
  weigh_normal_t ne;
  size_t na = f->n_axles;
  /* a known train's bogies and vehicles are its cars'; a measured layout has its own */
  if (bp && strcmp(f->train, bp->name) == 0 && bp->n == na) {
    memcpy(f->axle_bogie, bp->bogie, na);
    memcpy(f->axle_vehicle, bp->vehicle, na);
    f->n_vehicles = bp->n_vehicles;
  } else if (!measured) {
    feat_group_axles(x->opt.bogie_max_m, f);
  }
  sw_status_t st = load_normal_in(ctx, x, in, sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, na, &ne);
  if (st != SW_OK) return st;
  st = load_vibration(ctx, x, in, sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, na, &ne);
  if (st != SW_OK) {
    free(ne.A);
    return st;
  }
  weigh_result_t *w = sw_calloc(ctx, 1, sizeof *w);
  if (!w) st = SW_ENOMEM;
  const sw_config_t *cfg = x->model->cfg;
  double model_u = (cfg ? cfg->weighing.model_u_pct : SW_WEIGH_MODEL_U_PCT) / 100;
  if (st == SW_OK) st = weigh_solve(ctx, &ne, f->axle_bogie, f->axle_vehicle, NAN, model_u, w);
  if (st == SW_OK && w->ok) {
    for (size_t a = 0; a < na; a++) {
      f->axle_load_N[a] = w->P_N[a];
      f->axle_load_u_N[a] = w->u_N[a];
    }
    f->train_mass_kg = w->total_N / SW_GRAVITY_MPS2;
    f->train_mass_u_kg = w->total_u_N / SW_GRAVITY_MPS2;
    for (size_t k = 0; k < f->n_vehicles && k < SW_MAX_VEHICLES; k++)
      f->vehicle_mass_u_kg[k] = w->vehicle_u_N[k] / SW_GRAVITY_MPS2;
    f->weigh_bogies_joined = (unsigned)w->n_bogies_joined;
  }
  free(w);
  free(ne.A);
  return st;
}

static sw_status_t infl_sums(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                             const size_t *chs, size_t nh, size_t n, size_t f0, size_t f1, double v,
                             double t0, int dir, const double *axle_m, const pattern_t *bp,
                             sw_passage_features_t *f);

/* weigh_axles on the extractor's clock of its weighing (sw_extractor_weigh_seconds),
 * through the lines of a girder frozen by the share phi of its signature
 * (weigh_lines_frozen); then an identified train's influence-line sums for the
 * calibration (infl_sums) on theirs (sw_extractor_infl_seconds), unless its girder
 * was frozen by more than FROZEN_SUMS_MAX: the calibration is of the free girder's
 * lines. */
sw_status_t feat_weigh_timed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                             size_t nh, size_t n, size_t f0, size_t f1, double v, double t0, int dir,
                             const double *axle_m, const pattern_t *bp, bool measured, double phi,
                             sw_passage_features_t *f) {
  double start = sw_clock_s();
  const span_infl_t *in = weigh_lines_frozen(x, sp, phi);
  sw_status_t st = weigh_axles(ctx, x, in, sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, bp, measured, f);
  if (st == SW_OK) weigh_at_temperature(x, sp, f);
  x->weigh_s += sw_clock_s() - start;
  if (st != SW_OK || !bp || measured || strcmp(f->train, bp->name) != 0 || bp->n != f->n_axles ||
      phi > FROZEN_SUMS_MAX)
    return st;
  start = sw_clock_s();
  st = infl_sums(ctx, x, sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, bp, f);
  x->infl_s += sw_clock_s() - start;
  return st;
}

double sw_extractor_weigh_seconds(const sw_extractor_t *x) { return x->weigh_s; }

/* ---- the influence-line sums of a known train's passage (issue 21) ---- */

/* Whether the sums carry the girder's first-mode vibration as a nuisance per sensor
 * (a(t) sin ω₁t + b(t) cos ω₁t, knots every WEIGH_VIB_KNOT_S), eliminated per passage:
 * measured with and without (README, "Weighing"). */
#define IL_NUISANCE 1

/* The interval i of nodes v (n ascending) holding xx: v[i] <= xx <= v[i + 1]. */
static size_t node_interval(const double *v, size_t n, double xx) {
  size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (v[mid] <= xx)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

/* The nuisance eliminated from the sums m (Schur complement, see nuisance_eliminate):
 * E (K × nc) the nodes' products with the nuisance, C (nc × nc) its own, d and dm
 * (nh × nc) the strain's and the model line's of channel q (its sensor jq[q]).
 * Overwritten. Nothing is eliminated when C is singular. */
static void il_eliminate(sw_infl_sums_t *m, const size_t *jq, size_t nh, double *E, double *C, double *d,
                         double *dm, size_t nc) {
  size_t K = m->n_nodes;
  if (!nuisance_factor(C, nc)) return;
  LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'T', 'N', (lapack_int)nc, (lapack_int)K, C, (lapack_int)nc, E,
                 (lapack_int)nc);
  LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'T', 'N', (lapack_int)nc, (lapack_int)nh, C, (lapack_int)nc, d,
                 (lapack_int)nc);
  LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'T', 'N', (lapack_int)nc, (lapack_int)nh, C, (lapack_int)nc, dm,
                 (lapack_int)nc);
  for (size_t i = 0; i < K; i++)
    for (size_t j = 0; j < K; j++)
      m->A[i * K + j] -= feat_dot4(E + i * nc, E + j * nc, nc);
  for (size_t q = 0; q < nh; q++) {
    size_t j = jq[q];
    const double *dq = d + q * nc, *mq = dm + q * nc;
    for (size_t i = 0; i < K; i++)
      m->b[j * K + i] -= feat_dot4(E + i * nc, dq, nc);
    m->yy[j] -= feat_dot4(dq, dq, nc);
    m->mb[j] -= feat_dot4(mq, dq, nc);
    m->mm[j] -= feat_dot4(mq, mq, nc);
  }
}

/* The margin of the sums' design either side of where it is non-zero (s of travel):
 * the low-pass's response has died out in it (the strain's second-order Butterworth
 * at 20 Hz, run forward and back, decays as e^(−89 t)). */
#define IL_LP_MARGIN_S 0.5

/* The workspace of infl_sums: the design's lines Lg (column c < K node c's, K + q the
 * configured model's line at channel q; each ng long, sampled every gstep of travel
 * from gx0 and low-passed), the first mode's moving-force response dyn at the samples
 * c0 .. c0 + nd − 1 (low-passed), one row r of the design at the nodes and the model's
 * line mv at the channels, the nuisance's products. */
typedef struct il_ws {
  double *Lg, *dyn, *r, *mv, *E, *C, *d, *dm, *psi, *u;
  double gx0, gstep;
  size_t ng, nu, c0, nd;
  size_t *jq;
  double *buf;
} il_ws_t;

static sw_status_t il_ws_alloc(sw_ctx_t *ctx, il_ws_t *w, size_t K, size_t nh, size_t nc, size_t nu) {
  w->buf = sw_calloc(ctx, (K + nh) * w->ng + w->nd + K + nh + K * nc + nc * nc + 2 * nh * nc + nh + nu + 1,
                     sizeof(double));
  w->jq = sw_calloc(ctx, nh ? nh : 1, sizeof(size_t));
  if (!w->buf || !w->jq) {
    free(w->buf);
    free(w->jq);
    return SW_ENOMEM;
  }
  w->Lg = w->buf, w->dyn = w->Lg + (K + nh) * w->ng, w->r = w->dyn + w->nd, w->mv = w->r + K;
  w->E = w->mv + nh, w->C = w->E + K * nc, w->d = w->C + nc * nc, w->dm = w->d + nh * nc;
  w->psi = w->dm + nh * nc, w->u = w->psi + nh;
  w->nu = nu;
  return SW_OK;
}

/* The girder's share of a wheel at x on the rail, which spreads a wheel's load over
 * ±d at the girder's ends [g0, g1] (as the simulator's locate_axles and
 * deconv_line_at). */
static double hand_share(double g0, double g1, double d, double xx) {
  if (!(d > 0)) return 1.0;
  return fmax(0.0, fmin(1.0, (xx - g0 + d) / (2 * d)) * fmin(1.0, (g1 + d - xx) / (2 * d)));
}

/* The design's lines (w->Lg) as the low-passed strain sees them at speed v: node g's
 * hat function φ_g — a wheel beyond a girder end within ±d (x->spread_m: the rail
 * hands its load over) counts at the end's node in proportion to the girder's share,
 * hand_share(x) / hand_share(end), the girder taking it at its end as the simulator
 * puts it — and the configured model's line at every channel (µε per N), sampled
 * every v·Ts of travel and low-passed by the strain's own filter (an axle's strain is
 * G(v (t − τ)), so filtering it in time is filtering G at this sampling: as
 * layout_lines). The strain is x->yl, the record low-passed at 20 Hz; a design taken
 * unfiltered would be the unfiltered strain's, and near a bearing, where a gauge's
 * line changes within a metre, the calibration found the line the filter smears. */
static sw_status_t il_lines(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                            const il_grid_t *gr, const size_t *chs, size_t nh, il_ws_t *w) {
  const span_infl_t *in = &x->infl[sp->number - 1];
  size_t K = gr->n, ng = w->ng;
  double g0 = gr->x[0], g1 = gr->x[K - 1], dsp = x->spread_m;
  for (size_t i = 0; i < ng; i++) {
    double xx = w->gx0 + (double)i * w->gstep;
    if (xx >= g0 - dsp && xx < g0) {
      w->Lg[i] = hand_share(g0, g1, dsp, xx) / hand_share(g0, g1, dsp, g0);
    } else if (xx > g1 && xx <= g1 + dsp) {
      w->Lg[(K - 1) * ng + i] = hand_share(g0, g1, dsp, xx) / hand_share(g0, g1, dsp, g1);
    } else if (xx >= g0 && xx <= g1) {
      size_t g = node_interval(gr->x, K, xx);
      double fr = (xx - gr->x[g]) / (gr->x[g + 1] - gr->x[g]);
      w->Lg[g * ng + i] += 1 - fr;
      w->Lg[(g + 1) * ng + i] += fr;
    }
    for (size_t q = 0; q < nh; q++)
      w->Lg[(K + q) * ng + i] = 1e6 * feat_infl_at(in, (size_t)x->ch_sensor[chs[q]], xx);
  }
  for (size_t c = 0; c < K + nh; c++) {
    sw_status_t st = sw_filter_apply(ctx, x->lp, w->Lg + c * ng, ng);
    if (st != SW_OK) return st;
  }
  return SW_OK;
}

/* The first mode's moving-force response (w->u, from travel lo, of the axles that
 * entered) at the samples c0 .. c0 + nd − 1 into w->dyn, low-passed as the strain. */
static sw_status_t il_dyn(sw_ctx_t *ctx, const sw_extractor_t *x, double v, double t0, const double *axle_m,
                          const pattern_t *bp, double lo, double hi, il_ws_t *w) {
  double Ts = 1.0 / x->rate_hz, v_Ts = v * Ts;
  size_t a0 = 0, a1 = 0;
  for (size_t i = 0; w->nu && i < w->nd; i++) {
    double su = v * ((double)(w->c0 + i) * Ts - t0), dyn = 0;
    axles_on_girder(axle_m, bp->n, su, lo, hi, &a0, &a1);
    for (size_t a = 0; a < a1; a++) {
      double g = fmax(0.0, (su - axle_m[a] - lo) / v_Ts);
      size_t i0 = (size_t)g;
      if (i0 + 1 < w->nu)
        dyn += bp->load_N[a] * ((1 - (g - (double)i0)) * w->u[i0] + (g - (double)i0) * w->u[i0 + 1]);
    }
    w->dyn[i] = dyn;
  }
  return w->nu ? sw_filter_apply(ctx, x->lp, w->dyn, w->nd) : SW_OK;
}

/* The design's row at the nodes (w->r, kN) and the model's line at the channels (w->mv,
 * µε) with the first axle having travelled su, axles a0 .. a1 − 1 within the lines'
 * reach: Σ_a P_a of the low-passed lines at each axle. */
static void il_row(const sw_span_model_t *sp, size_t K, size_t nh, double su, int dir, const double *axle_m,
                   const pattern_t *bp, size_t a0, size_t a1, il_ws_t *w) {
  size_t ng = w->ng;
  memset(w->r, 0, K * sizeof *w->r);
  memset(w->mv, 0, nh * sizeof *w->mv);
  for (size_t a = a0; a < a1; a++) {
    double uu = su - axle_m[a], xx = dir > 0 ? uu : sp->span_m - uu, gi = (xx - w->gx0) / w->gstep;
    if (!(gi >= 0) || gi >= (double)(ng - 1)) continue;
    size_t i = (size_t)gi;
    double fr = gi - (double)i, P = bp->load_N[a];
    for (size_t g = 0; g < K; g++) {
      const double *l = w->Lg + g * ng + i;
      w->r[g] += 1e-3 * P * (l[0] + fr * (l[1] - l[0]));
    }
    for (size_t q = 0; q < nh; q++) {
      const double *l = w->Lg + (K + q) * ng + i;
      w->mv[q] += P * (l[0] + fr * (l[1] - l[0]));
    }
  }
}

/* One observation (sample k, the design's row in w->r and w->mv) added to the sums m:
 * the products of the row, of it and of the model line with the strain (less the first
 * mode's moving-force response ψ dyn) and, with nc > 0, with the nuisance cv at
 * unknowns ci .. ci + 3. A's lower triangle only. */
static void il_observe(const sw_extractor_t *x, const size_t *chs, size_t nh, size_t n, size_t k,
                       const double *cv, size_t ci, size_t nc, sw_infl_sums_t *m, il_ws_t *w) {
  size_t K = m->n_nodes;
  const double *r = w->r;
  double dyn = w->nu ? w->dyn[k - w->c0] : 0;
  for (size_t p = 0; p < K; p++)
    for (size_t t = 0; t <= p; t++)
      m->A[p * K + t] += r[p] * r[t];
  for (size_t q = 0; q < nh; q++) {
    size_t j = w->jq[q];
    double y = x->yl[chs[q] * n + k] - w->psi[q] * dyn, mq = w->mv[q];
    for (size_t g = 0; g < K; g++)
      m->b[j * K + g] += r[g] * y;
    m->yy[j] += y * y, m->mb[j] += mq * y, m->mm[j] += mq * mq;
    for (size_t c = 0; nc && c < 4; c++) {
      w->d[q * nc + ci + c] += y * cv[c];
      w->dm[q * nc + ci + c] += mq * cv[c];
    }
  }
  for (size_t c = 0; nc && c < 4; c++) {
    for (size_t c2 = 0; c2 < 4; c2++)
      w->C[(ci + c) * nc + ci + c2] += cv[c] * cv[c2];
    for (size_t g = 0; g < K; g++)
      w->E[g * nc + ci + c] += r[g] * cv[c];
  }
}

/* The extent of infl_sums' design (w): its lines over the girder, ±d beyond it and the
 * filter's margin, every v·Ts; the first mode's response over [f0, f1). */
static void il_extent(const sw_extractor_t *x, const il_grid_t *gr, double v, size_t f0, size_t f1,
                      il_ws_t *w) {
  double e = x->spread_m + IL_LP_MARGIN_S * v;
  w->gstep = v / x->rate_hz;
  w->gx0 = gr->x[0] - e;
  w->ng = (size_t)ceil((gr->x[gr->n - 1] + e - w->gx0) / w->gstep) + 2;
  /* the strain's filter spans a few tens of ms: the response from that before f0 */
  size_t mg = (size_t)(IL_LP_MARGIN_S * x->rate_hz);
  w->c0 = f0 > mg ? f0 - mg : 0;
  w->nd = f1 + mg - w->c0;
}

/* Stage 13b: the influence-line sums (sw_infl_sums_t, into f->infl) of a passage of the
 * identified train bp (its nominal loads at normal load, SW_LOAD_NORMAL: sw_model_update's
 * basis) at the axles axle_m, speed v, entry time t0, direction dir, over the samples
 * [f0, f1) as the weighing takes them (load_step), the design low-passed as the strain
 * is (il_lines). */
static sw_status_t infl_sums(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                             const size_t *chs, size_t nh, size_t n, size_t f0, size_t f1, double v,
                             double t0, int dir, const double *axle_m, const pattern_t *bp,
                             sw_passage_features_t *f) {
  const il_grid_t *gr = &x->ilg[sp->number - 1];
  size_t K = gr->n, ns = sp->n_sensors;
  if (f1 <= f0 || !nh || K < 2 || !ns || !bp->n) return SW_OK;
  double Ts = 1.0 / x->rate_hz;
  bool modal = sp->n_modes && sp->freq_hz[0] < x->opt.lowpass_hz, vib = IL_NUISANCE && modal;
  size_t nk = vib ? (size_t)ceil((double)(f1 - f0) * Ts / WEIGH_VIB_KNOT_S) + 1 : 0, nc = 2 * nk;
  double lo, hi, v_Ts = v * Ts;
  feat_girder_travel(&x->infl[sp->number - 1], sp->span_m, dir, &lo, &hi);
  il_ws_t w = {0};
  il_extent(x, gr, v, f0, f1, &w);
  size_t pad = sw_filter_pad(x->lp);
  if (w.ng <= pad || w.ng > x->max_samples || w.nd <= pad || w.nd > x->max_samples) return SW_OK;
  double su_end = v * ((double)(w.c0 + w.nd) * Ts - t0);
  size_t nu = modal && su_end > lo ? (size_t)ceil((su_end - lo) / v_Ts) + 2 : 0;
  sw_infl_sums_t *m = NULL;
  sw_status_t st = sw_infl_sums_create(ctx, K, ns, &m);
  if (st == SW_OK) st = il_ws_alloc(ctx, &w, K, nh, nc, nu);
  if (st != SW_OK) {
    sw_infl_sums_destroy(m);
    return st;
  }
  memcpy(m->node_m, gr->x, K * sizeof *gr->x);
  m->nominal_kN = 0;
  for (size_t a = 0; a < bp->n; a++)
    m->nominal_kN += bp->load_N[a] / 1e3;
  for (size_t j = 0; j < ns; j++)
    snprintf(m->sensor[j], SW_ID_MAX, "%s", sp->sensors[j]->id);
  bool *used = sw_calloc(ctx, ns, sizeof *used);
  if (!used) st = SW_ENOMEM;
  for (size_t q = 0; st == SW_OK && q < nh; q++) {
    w.jq[q] = (size_t)x->ch_sensor[chs[q]];
    used[w.jq[q]] = true;
  }
  /* the first mode's own response to the nominal loads (the moving-force solution,
   * as the weighing's load_vibration takes it) is taken off the strain */
  if (st == SW_OK && nu) {
    mode1_unit_response(sp, v, dir, lo, hi, Ts, nu, w.u);
    for (size_t q = 0; q < nh; q++)
      w.psi[q] = sp->mode_strain[(size_t)x->ch_sensor[chs[q]] * sp->n_modes] * 1e6;
  }
  if (st == SW_OK) st = il_lines(ctx, x, sp, gr, chs, nh, &w);
  if (st == SW_OK) st = il_dyn(ctx, x, v, t0, axle_m, bp, lo, hi, &w);
  double e = w.gx0 < gr->x[0] ? gr->x[0] - w.gx0 : 0;
  size_t step = load_step(x, v), a0 = 0, a1 = 0;
  for (size_t k = f0; st == SW_OK && k < f1 && k < n; k += step) {
    double su = v * ((double)k * Ts - t0), cv[4] = {0};
    size_t ci = 0;
    axles_on_girder(axle_m, bp->n, su, lo - e, hi + e, &a0, &a1);
    il_row(sp, K, nh, su, dir, axle_m, bp, a0, a1, &w);
    if (vib) nuisance_at((double)(k - f0) * Ts, sp->omega_rad_s[0], nk, cv, &ci);
    il_observe(x, chs, nh, n, k, cv, ci, nc, m, &w);
    m->n_obs += 1;
  }
  for (size_t p = 0; p < K; p++)
    for (size_t t = 0; t < p; t++)
      m->A[t * K + p] = m->A[p * K + t];
  m->n_obs = fmax(1.0, m->n_obs - (double)nc);
  if (st == SW_OK && vib) il_eliminate(m, w.jq, nh, w.E, w.C, w.d, w.dm, nc);
  m->n_eff = fmax(1.0, (double)(f1 - f0) * Ts * 2 * x->opt.lowpass_hz - (double)nc);
  for (size_t j = 0; st == SW_OK && j < ns; j++) {
    if (used[j]) continue;
    m->yy[j] = m->mb[j] = m->mm[j] = NAN;
    for (size_t i = 0; i < K; i++)
      m->b[j * K + i] = NAN;
  }
  free(used);
  free(w.buf);
  free(w.jq);
  if (st == SW_OK) {
    sw_infl_sums_destroy(f->infl);
    f->infl = m;
  } else {
    sw_infl_sums_destroy(m);
  }
  return st;
}

double sw_extractor_infl_seconds(const sw_extractor_t *x) { return x->infl_s; }

sw_status_t sw_extractor_set_weighing_lines(sw_ctx_t *ctx, sw_extractor_t *x, unsigned span,
                                            const sw_infl_calibration_t *ic) {
  if (span < 1 || span > x->model->n_spans)
    return sw_fail(ctx, SW_EUSAGE, "weighing lines for span %u: the bridge has %zu spans", span,
                   x->model->n_spans);
  const sw_span_model_t *sp = &x->model->spans[span - 1];
  span_infl_t *w = &x->wl[span - 1];
  const span_infl_t *in = &x->infl[span - 1];
  free(w->G);
  w->G = NULL;
  if (!ic || !ic->n_lines) return SW_OK;
  w->temp_c = ic->lines_temperature_c;
  if (ic->n_lines != sp->n_sensors || ic->n_nodes < 2)
    return sw_fail(ctx, SW_EDATA,
                   "the influence-line calibration of span %u has %zu lines, the span %zu sensors", span,
                   ic->n_lines, sp->n_sensors);
  for (size_t j = 0; j < sp->n_sensors; j++)
    if (strcmp(ic->line[j].sensor, sp->sensors[j]->id) != 0)
      return sw_fail(ctx, SW_EDATA,
                     "the influence-line calibration of span %u: line %zu is of sensor %s, not %s", span,
                     j + 1, ic->line[j].sensor, sp->sensors[j]->id);
  w->G = sw_calloc(ctx, sp->n_sensors * in->n_grid, sizeof(double));
  if (!w->G) return SW_ENOMEM;
  w->x0 = in->x0;
  w->n_grid = in->n_grid;
  size_t K = ic->n_nodes;
  for (size_t j = 0; j < sp->n_sensors; j++) {
    const sw_infl_line_t *l = &ic->line[j];
    double *G = w->G + j * in->n_grid;
    const double *G0 = in->G + j * in->n_grid;
    for (size_t g = 0; g < in->n_grid; g++) {
      double xx = in->x0 + (double)g * INFL_STEP_M;
      if (!l->calibrated || xx < ic->node_m[0] || xx > ic->node_m[K - 1]) {
        G[g] = G0[g] * ic->model_ratio;
        continue;
      }
      size_t i = node_interval(ic->node_m, K, xx);
      double fr = (xx - ic->node_m[i]) / (ic->node_m[i + 1] - ic->node_m[i]);
      /* the girder's line times the wheels' load pattern along it; µε/kN -> strain/N */
      double s0 = ic->wheel_share ? ic->wheel_share[i] : 1, s1 = ic->wheel_share ? ic->wheel_share[i + 1] : 1;
      G[g] = 1e-9 * ((1 - fr) * l->g_ue_kN[i] * s0 + fr * l->g_ue_kN[i + 1] * s1);
    }
  }
  return SW_OK;
}

/* How well a layout (na axles at axle_m behind the first, entering at t0, speed v,
 * direction dir) explains the quasi-static strain of every healthy channel over
 * samples [f0, f1): the sum of squared residuals with its least-squares loads
 * (loads_of_layout), sampled as those are; INFINITY when the loads are not found. */
sw_status_t feat_layout_ssr(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                            const size_t *chs, size_t nh, size_t n, size_t f0, size_t f1, double v, double t0,
                            int dir, const double *axle_m, size_t na, double *ssr) {
  double P[SW_MAX_AXLES];
  *ssr = INFINITY;
  sw_status_t st = loads_of_layout(ctx, x, sp, chs, nh, n, f0, f1, v, t0, dir, axle_m, na, P);
  if (st != SW_OK) return st;
  for (size_t a = 0; a < na; a++)
    if (!isfinite(P[a])) return SW_OK;
  double Ts = 1.0 / x->rate_hz, L = sp->span_m, sum = 0;
  const span_infl_t *in = &x->infl[sp->number - 1];
  size_t step = (size_t)fmax(1.0, floor(LOAD_STEP_M / v * x->rate_hz));
  /* the girder's vibration in its first modes (smooth along the span) is no axle's:
   * the residual at each sample less its least-squares part in their strain shapes */
  enum { NM = 2 };
  size_t nm = sp->n_modes < NM ? sp->n_modes : NM;
  if (nh < 2 * NM + 2) nm = 0;
  double *r = sw_calloc(ctx, nh, sizeof *r);
  if (!r) return SW_ENOMEM;
  double Gm[NM][NM] = {{0}};
  for (size_t i = 0; i < nm; i++)
    for (size_t j = 0; j < nm; j++)
      for (size_t q = 0; q < nh; q++) {
        size_t jq = (size_t)x->ch_sensor[chs[q]];
        Gm[i][j] += sp->mode_strain[jq * sp->n_modes + i] * sp->mode_strain[jq * sp->n_modes + j];
      }
  double det = nm == 2 ? Gm[0][0] * Gm[1][1] - Gm[0][1] * Gm[1][0] : nm == 1 ? Gm[0][0] : 1;
  if (!(fabs(det) > 0)) nm = 0;
  double lo, hi;
  feat_girder_travel(in, L, dir, &lo, &hi);
  size_t a0 = 0, a1 = 0;
  for (size_t k = f0; k < f1 && k < n; k += step) {
    double su = v * ((double)k * Ts - t0);
    axles_on_girder(axle_m, na, su, lo, hi, &a0, &a1);
    double bq[NM] = {0};
    for (size_t q = 0; q < nh; q++) {
      size_t c = chs[q], jq = (size_t)x->ch_sensor[c];
      const double *G = in->G + jq * in->n_grid;
      double e[SW_MAX_AXLES], pred = 0;
      size_t idx[SW_MAX_AXLES], m = unit_strains(in, G, axle_m, a0, a1, su, dir, L, e, idx);
      for (size_t i = 0; i < m; i++)
        pred += P[idx[i]] * e[i];
      r[q] = x->yl[c * n + k] - pred;
      for (size_t i = 0; i < nm; i++)
        bq[i] += sp->mode_strain[jq * sp->n_modes + i] * r[q];
    }
    double cm[NM] = {0};
    if (nm == 1) cm[0] = bq[0] / Gm[0][0];
    if (nm == 2) {
      cm[0] = (bq[0] * Gm[1][1] - bq[1] * Gm[0][1]) / det;
      cm[1] = (bq[1] * Gm[0][0] - bq[0] * Gm[1][0]) / det;
    }
    for (size_t q = 0; q < nh; q++) {
      size_t jq = (size_t)x->ch_sensor[chs[q]];
      double e = r[q];
      for (size_t i = 0; i < nm; i++)
        e -= cm[i] * sp->mode_strain[jq * sp->n_modes + i];
      sum += e * e;
    }
  }
  free(r);
  *ssr = sum;
  return SW_OK;
}
