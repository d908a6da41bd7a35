/* "The limit, computed" for trains in no library (issue 16): the Cramér–Rao bound of
 * a train's speed and axle spacings from one passage's strain. The parameters: the
 * speed v, the time t0 the first axle passes the start bearing, each axle's place a_i
 * behind the first (a_0 = 0; the spacings a_i − a_{i−1}) and each axle's static load
 * P_i (a nuisance: the loads are not known). The observations: every strain gauge of
 * the span, every sample of the record's rate while an axle acts on the girder, with
 * white Gaussian noise of the configuration's records.noise_ue (0.5 µε) a sample. The
 * mean: the quasi-static strain Σ_i P_i G_j(x_i(t)), G_j the model's influence line of
 * gauge j (by reciprocity, K⁻¹ of the gauge's strain row, as span_influence_lines in
 * features.c makes it) with the rail's load spreading over ±d at the girder's ends
 * (deconv_line_at: d = π/2β of the track). Its derivatives by central differences
 * along the travel; F = Jᵀ J / σ², inverted by LAPACK (dpotrf, dpotri, after scaling
 * to a unit diagonal); σ of a spacing from the covariance of its two places
 * (var a + var b − 2 cov).
 *
 * Two bounds: (W) white noise alone; (M) besides, the strain shapes of the girder's
 * modes under the feature options' low-pass (20 Hz) free at every sample, which is what
 * the deconvolution takes out of the strain and its kernels on a span whose lags are
 * certain (deconv_modes): an unknown vibration of those modes, whatever its history.
 *
 * The bound is optimistic: white noise only. The girder's vibration (in W), the wheels'
 * dynamic loads from the track's irregularity and the cars' suspension, the gauges'
 * drift and offset, influence lines that are not the girder's: none of these is in it,
 * and each can only widen what an estimator achieves. And it bounds unbiased
 * estimators at the true axle count: an axle missed or split is not in it.
 *
 * The girders: the preset's 32 m box girder (span 2, 31.5 m, 32 soffit gauges, 400 Hz)
 * with the two- and three-car railcars and the 62-axle freight train of
 * tests/test_unknown_long.c, and as the control the 16 m span of
 * tests/test_unknown_train.c (seven soffit and three top-slab gauges, 250 Hz) with its
 * 34-axle freight train and two-car railcar; the layouts are those files', copied.
 * Speeds 10, 20, 40 and 80 m/s, the "up" direction (an argument "down": the other).
 * For each: σ of the speed (%) and the 2 % in those σ; the median and largest
 * σ of the spacings; the worst spacing's error of an efficient estimator, by Monte
 * Carlo from the spacings' covariance (N_DRAWS draws of N(0, S), fixed seed): its
 * median and 90th percentile, the share of draws with every spacing within GOAL_M, and
 * the noise at which 9 of 10 would be (the errors scale with σ). Last, a check of the
 * bound on the two-car railcar at 40 m/s: F again from derivatives of the strain
 * itself by differences, and the maximum-likelihood estimate (Gauss–Newton) on
 * ML_TRIALS passages of white noise, whose spread should meet the bound. Figures only;
 * the run time goes to stderr. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../tests/unknown_trains.h"
#include "bench_common.h"

#define N_DRAWS 2000
#define DRAW_SEED 16
#define GOAL_M 0.2     /* issue 16: spacings within 0.2 m */
#define GOAL_V_PCT 2.0 /* ... and the speed within 2 % */
#define DIFF_M 1e-3    /* the central differences' step along the travel */
#define MAX_CH 64
#define ML_TRIALS 200 /* noisy passages of the maximum-likelihood check */
#define MAX_P (2 * SW_MAX_AXLES + 1)

static const double speeds[] = {10, 20, 40, 80};
#define N_SPEEDS (sizeof speeds / sizeof *speeds)

/* the trains and the 16 m span of tests/test_unknown_long.c and tests/test_unknown_train.c:
 * ../tests/unknown_trains.h */

/* ---- the girder's strain ---- */

/* What the bound needs of one span: its gauges' reciprocal displacements h_j (K⁻¹ of
 * the strain rows), the girder's ends, the rail's spreading, the modes' strain shapes
 * under the low-pass (orthonormalised over the gauges: Q, n_s × nm). */
typedef struct girder {
  const char *name;
  const sw_span_model_t *sp;
  size_t ns, nm;
  double *h; /* ns × n_dof */
  double g0, g1, d_m, rate_hz, sigma_ue;
  double Q[MAX_CH * 8];
} girder_t;

static sw_status_t girder_init(sw_ctx_t *ctx, const char *name, const sw_span_model_t *sp, double rate_hz,
                               double sigma_ue, double lowpass_hz, girder_t *g) {
  memset(g, 0, sizeof *g);
  g->name = name, g->sp = sp, g->ns = sp->n_sensors, g->rate_hz = rate_hz, g->sigma_ue = sigma_ue;
  if (g->ns > MAX_CH)
    return sw_fail(ctx, SW_EUSAGE, "bench_axle_bound: %zu gauges, at most %d", g->ns, MAX_CH);
  g->g0 = -sp->overhang_start_m, g->g1 = g->g0 + sp->length_m;
  sw_track_element_t track;
  sw_track_crts3(1.0, false, &track);
  g->d_m = track.spread_half_m;
  g->h = sw_calloc(ctx, g->ns * sp->n_dof, sizeof(double));
  if (!g->h) return SW_ENOMEM;
  for (size_t j = 0; j < g->ns; j++)
    sw_span_static(sp, sp->strain_op + j * sp->n_dof, g->h + j * sp->n_dof);
  /* the modes under the low-pass (at most 8), Gram–Schmidt over the gauges */
  while (g->nm < sp->n_modes && g->nm < 8 && sp->freq_hz[g->nm] < lowpass_hz)
    g->nm++;
  if (g->ns < 2 * g->nm + 2) g->nm = 0; /* too few gauges to tell them from the axles */
  for (size_t m = 0; m < g->nm; m++) {
    double *q = g->Q + m * g->ns;
    for (size_t j = 0; j < g->ns; j++)
      q[j] = sp->mode_strain[j * sp->n_modes + m];
    for (size_t r = 0; r < m; r++) {
      double dot = 0;
      for (size_t j = 0; j < g->ns; j++)
        dot += q[j] * g->Q[r * g->ns + j];
      for (size_t j = 0; j < g->ns; j++)
        q[j] -= dot * g->Q[r * g->ns + j];
    }
    double nn = 0;
    for (size_t j = 0; j < g->ns; j++)
      nn += q[j] * q[j];
    for (size_t j = 0; j < g->ns; j++)
      q[j] /= sqrt(nn);
  }
  return SW_OK;
}

/* The strain (µε per kN) at every gauge of a wheel at local x on the rail: the share
 * of its load on the girder min(1, (x − g0 + d)/2d) · min(1, (g1 + d − x)/2d), at the
 * girder's nearest point (deconv_line_at). False when none of it is on the girder. */
static bool girder_lines(const girder_t *g, double x, double *G) {
  double f = fmin(1.0, (x - g->g0 + g->d_m) / (2 * g->d_m)) * fmin(1.0, (g->g1 + g->d_m - x) / (2 * g->d_m));
  if (!(f > 0)) return false;
  const sw_span_model_t *sp = g->sp;
  double N[4];
  size_t e = sw_span_shape(sp, fmin(fmax(x, g->g0), g->g1), N, NULL, NULL);
  const int *dof = sp->dof + 2 * e;
  for (size_t j = 0; j < g->ns; j++) {
    const double *h = g->h + j * sp->n_dof;
    double v = 0;
    for (int k = 0; k < 4; k++)
      if (dof[k] >= 0) v += N[k] * h[dof[k]];
    G[j] = f * v * 1e9;
  }
  return true;
}

/* A check of the lines against a static solution of their own: the strain at each
 * gauge of 1 kN at a few places (sw_span_add_point_load, sw_span_static,
 * sw_span_sensor_strain), off the ends' spreading; the largest difference relative to
 * the largest strain. */
static double girder_check(sw_ctx_t *ctx, const girder_t *g) {
  const sw_span_model_t *sp = g->sp;
  double *f = sw_calloc(ctx, sp->n_dof, sizeof(double)), G[MAX_CH], worst = 0, top = 0;
  if (!f) return NAN;
  for (int k = 1; k < 8; k++) {
    double x = sp->span_m * k / 8.0;
    memset(f, 0, sp->n_dof * sizeof(double));
    sw_span_add_point_load(sp, x, 1e3, f);
    sw_span_static(sp, f, f);
    girder_lines(g, x, G);
    for (size_t j = 0; j < g->ns; j++) {
      double e = 1e6 * sw_span_sensor_strain(sp, j, f);
      worst = fmax(worst, fabs(e - G[j])), top = fmax(top, fabs(e));
    }
  }
  free(f);
  return worst / top;
}

/* ---- the Fisher matrix of one passage ---- */

typedef struct passage {
  size_t n, np; /* axles; parameters 2n + 1: v, t0, a_1..a_{n−1}, P_0..P_{n−1} */
  double a_m[SW_MAX_AXLES], P_kN[SW_MAX_AXLES];
  double v, t0;
} passage_t;

static size_t col_a(size_t i) { return 1 + i; } /* i >= 1 */
static size_t col_P(const passage_t *p, size_t i) { return p->n + 1 + i; }

/* F (np × np, row-major) of the passage p over girder g in the direction dir; the
 * modes' strain shapes projected out of every sample's gauges with modes. */
static void fisher(const girder_t *g, const passage_t *p, int dir, bool modes, double *F) {
  const double L = g->sp->span_m, Ts = 1.0 / g->rate_hz, h = DIFF_M;
  const size_t ns = g->ns, np = p->np;
  memset(F, 0, np * np * sizeof(double));
  /* travel p (from the start bearing, the train's way) where a wheel acts on the girder */
  double lo = dir > 0 ? g->g0 - g->d_m : L - g->g1 - g->d_m,
         hi = dir > 0 ? g->g1 + g->d_m : L - g->g0 + g->d_m;
  double t_lo = p->t0 + lo / p->v, t_hi = p->t0 + (hi + p->a_m[p->n - 1]) / p->v;
  static double B[MAX_CH * (3 * SW_MAX_AXLES + 2)];
  double G[MAX_CH], Gp[MAX_CH], Gm[MAX_CH];
  size_t cols[3 * SW_MAX_AXLES + 2];
  for (long k = (long)floor(t_lo / Ts); k <= (long)ceil(t_hi / Ts); k++) {
    double t = (double)k * Ts;
    size_t nc = 2;
    cols[0] = 0, cols[1] = 1;
    for (size_t j = 0; j < ns; j++)
      B[j * (3 * SW_MAX_AXLES + 2)] = B[j * (3 * SW_MAX_AXLES + 2) + 1] = 0;
    for (size_t i = 0; i < p->n; i++) {
      double pp = p->v * (t - p->t0) - p->a_m[i];
      if (pp <= lo || pp >= hi) continue;
      double x = dir > 0 ? pp : L - pp, xs = dir > 0 ? h : -h;
      if (!girder_lines(g, x, G)) continue;
      if (!girder_lines(g, x + xs, Gp)) memset(Gp, 0, sizeof Gp);
      if (!girder_lines(g, x - xs, Gm)) memset(Gm, 0, sizeof Gm);
      size_t ca = nc, cP = i ? nc + 1 : nc;
      if (i) cols[nc++] = col_a(i);
      cols[nc++] = col_P(p, i);
      for (size_t j = 0; j < ns; j++) {
        double *b = B + j * (3 * SW_MAX_AXLES + 2);
        double dG = p->P_kN[i] * (Gp[j] - Gm[j]) / (2 * h); /* ∂s/∂p of this axle */
        b[0] += dG * (t - p->t0);
        b[1] -= dG * p->v;
        if (i) b[ca] = -dG;
        b[cP] = G[j];
      }
    }
    if (nc == 2) continue;
    if (modes && g->nm)
      for (size_t c = 0; c < nc; c++)
        for (size_t m = 0; m < g->nm; m++) {
          const double *q = g->Q + m * ns;
          double dot = 0;
          for (size_t j = 0; j < ns; j++)
            dot += q[j] * B[j * (3 * SW_MAX_AXLES + 2) + c];
          for (size_t j = 0; j < ns; j++)
            B[j * (3 * SW_MAX_AXLES + 2) + c] -= dot * q[j];
        }
    for (size_t c = 0; c < nc; c++)
      for (size_t e = 0; e <= c; e++) {
        double s = 0;
        for (size_t j = 0; j < ns; j++)
          s += B[j * (3 * SW_MAX_AXLES + 2) + c] * B[j * (3 * SW_MAX_AXLES + 2) + e];
        size_t r = cols[c] > cols[e] ? cols[c] : cols[e], q = cols[c] > cols[e] ? cols[e] : cols[c];
        F[r * np + q] += s;
      }
  }
  double w = 1.0 / (g->sigma_ue * g->sigma_ue);
  for (size_t r = 0; r < np; r++)
    for (size_t c = 0; c <= r; c++) {
      double s = F[r * np + c] * w;
      F[r * np + c] = F[c * np + r] = s;
    }
}

/* C = F⁻¹ (np × np) by Cholesky after scaling F to a unit diagonal; the largest
 * |F C − I| into *resid. False when F is not positive definite. */
static bool invert(const double *F, size_t np, double *C, double *resid) {
  double s[MAX_P];
  for (size_t r = 0; r < np; r++)
    s[r] = F[r * np + r] > 0 ? 1 / sqrt(F[r * np + r]) : 0;
  for (size_t r = 0; r < np; r++)
    for (size_t c = 0; c < np; c++)
      C[r * np + c] = F[r * np + c] * s[r] * s[c];
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)np, C, (lapack_int)np) ||
      LAPACKE_dpotri(LAPACK_ROW_MAJOR, 'L', (lapack_int)np, C, (lapack_int)np))
    return false;
  for (size_t r = 0; r < np; r++)
    for (size_t c = 0; c <= r; c++)
      C[r * np + c] = C[c * np + r] = C[r * np + c] * s[r] * s[c];
  double worst = 0;
  for (size_t r = 0; r < np; r++)
    for (size_t c = 0; c < np; c++) {
      double e = 0;
      for (size_t k = 0; k < np; k++)
        e += F[r * np + k] * C[k * np + c];
      worst = fmax(worst, fabs(e - (r == c ? 1.0 : 0.0)));
    }
  *resid = worst;
  return true;
}

/* ---- what the covariance says of the spacings ---- */

typedef struct bound {
  double sv_pct;              /* σ of the speed (%) */
  double s_med, s_max, s_rms; /* the spacings' σ: median, largest, rms over the train (m) */
  double w_med, w_p90, p_all; /* the worst spacing's |error|: median, 90th percentile; P(all <= GOAL_M) */
  double s_wheelbase, s_spacing_lk; /* mean σ of the bogies' wheelbases; median σ with the loads known */
  double resid;
} bound_t;

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median_of(double *v, size_t n) {
  qsort(v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The spacings' covariance S (m × m, m = n − 1) from C: s_i = a_i − a_{i−1}, a_0 ≡ 0. */
static void spacing_cov(const passage_t *p, const double *C, double *S) {
  size_t m = p->n - 1, np = p->np;
#define CA(i, k) ((i) && (k) ? C[col_a(i) * np + col_a(k)] : 0.0)
  for (size_t r = 0; r < m; r++)
    for (size_t c = 0; c < m; c++)
      S[r * m + c] = CA(r + 1, c + 1) - CA(r, c + 1) - CA(r + 1, c) + CA(r, c);
#undef CA
}

/* The worst spacing's error of N_DRAWS draws of N(0, S): median, 90th percentile and
 * the share within GOAL_M. */
static bool worst_draws(double *S, size_t m, bound_t *b) {
  static double w[N_DRAWS];
  double z[SW_MAX_AXLES];
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)m, S, (lapack_int)m)) return false;
  sw_rng_t rng;
  sw_rng_seed(&rng, DRAW_SEED);
  size_t ok = 0;
  for (size_t d = 0; d < N_DRAWS; d++) {
    for (size_t i = 0; i < m; i++)
      z[i] = sw_rng_normal(&rng);
    double worst = 0;
    for (size_t i = 0; i < m; i++) {
      double e = 0;
      for (size_t k = 0; k <= i; k++)
        e += S[i * m + k] * z[k];
      worst = fmax(worst, fabs(e));
    }
    w[d] = worst;
    ok += worst <= GOAL_M;
  }
  qsort(w, N_DRAWS, sizeof *w, cmp_double);
  b->w_med = 0.5 * (w[N_DRAWS / 2 - 1] + w[N_DRAWS / 2]);
  b->w_p90 = w[(size_t)(0.9 * N_DRAWS) - 1];
  b->p_all = (double)ok / N_DRAWS;
  return true;
}

/* The loads known: the positions' and the speed's block of F alone, inverted; the
 * median σ of the spacings. */
static double known_loads_median(const passage_t *p, const double *F, double *C, double *S) {
  size_t nq = p->n + 1, np = p->np, m = p->n - 1;
  static double Fq[MAX_P * MAX_P];
  for (size_t r = 0; r < nq; r++)
    for (size_t c = 0; c < nq; c++)
      Fq[r * nq + c] = F[r * np + c];
  double resid;
  if (!invert(Fq, nq, C, &resid)) return NAN;
  /* spacing_cov reads C with stride np: spread the block out */
  for (size_t r = nq; r-- > 0;)
    for (size_t c = nq; c-- > 0;)
      C[r * np + c] = C[r * nq + c];
  spacing_cov(p, C, S);
  double sd[SW_MAX_AXLES];
  for (size_t i = 0; i < m; i++)
    sd[i] = sqrt(S[i * m + i]);
  return median_of(sd, m);
}

/* The passage of train tt at v over g (the first axle at the start bearing at t0, off
 * the sampling grid); each axle's bogie into bog. */
static void passage_make(const girder_t *g, const train_t *tt, double v, passage_t *p, unsigned *bog) {
  double loadN[SW_MAX_AXLES];
  unsigned veh[SW_MAX_AXLES];
  memset(p, 0, sizeof *p);
  p->n = train_truth(tt, p->a_m, loadN, bog, veh);
  p->np = 2 * p->n + 1;
  for (size_t i = 0; i < p->n; i++)
    p->P_kN[i] = loadN[i] / 1e3;
  p->v = v;
  p->t0 = 1.0 + 0.37 / g->rate_hz;
}

static bool train_bound(const girder_t *g, const train_t *tt, double v, int dir, bool modes, bound_t *b) {
  static passage_t p;
  static double F[MAX_P * MAX_P], C[MAX_P * MAX_P], S[SW_MAX_AXLES * SW_MAX_AXLES];
  unsigned bog[SW_MAX_AXLES];
  passage_make(g, tt, v, &p, bog);
  fisher(g, &p, dir, modes, F);
  if (!invert(F, p.np, C, &b->resid)) return false;
  size_t m = p.n - 1;
  b->sv_pct = 100 * sqrt(C[0]) / v;
  spacing_cov(&p, C, S);
  double sd[SW_MAX_AXLES], wb = 0;
  size_t nwb = 0;
  for (size_t i = 0; i < m; i++) {
    sd[i] = sqrt(S[i * m + i]);
    if (bog[i + 1] == bog[i]) wb += sd[i], nwb++;
  }
  b->s_wheelbase = nwb ? wb / (double)nwb : NAN;
  b->s_max = b->s_rms = 0;
  for (size_t i = 0; i < m; i++)
    b->s_max = fmax(b->s_max, sd[i]), b->s_rms += sd[i] * sd[i] / (double)m;
  b->s_rms = sqrt(b->s_rms);
  b->s_med = median_of(sd, m);
  if (!worst_draws(S, m, b)) return false;
  b->s_spacing_lk = known_loads_median(&p, F, C, S);
  return true;
}

/* ---- the bound checked: maximum likelihood on noisy passages ---- */

/* The parameters of p in fisher's order into th. */
static void passage_theta(const passage_t *p, double *th) {
  th[0] = p->v, th[1] = p->t0;
  for (size_t i = 1; i < p->n; i++)
    th[col_a(i)] = p->a_m[i];
  for (size_t i = 0; i < p->n; i++)
    th[col_P(p, i)] = p->P_kN[i];
}

/* The mean strain (µε) of the n axles th (fisher's order) over g in the direction
 * dir at the samples k0 .. k0 + nk − 1, into y[(k − k0) ns + j]. Written apart from
 * fisher's derivatives, to check them. */
static void passage_signal(const girder_t *g, size_t n, const double *th, int dir, long k0, size_t nk,
                           double *y) {
  const double L = g->sp->span_m, Ts = 1.0 / g->rate_hz;
  double G[MAX_CH];
  memset(y, 0, nk * g->ns * sizeof *y);
  for (size_t k = 0; k < nk; k++) {
    double t = (double)(k0 + (long)k) * Ts;
    for (size_t i = 0; i < n; i++) {
      double pp = th[0] * (t - th[1]) - (i ? th[1 + i] : 0);
      if (!girder_lines(g, dir > 0 ? pp : L - pp, G)) continue;
      for (size_t j = 0; j < g->ns; j++)
        y[k * g->ns + j] += th[n + 1 + i] * G[j];
    }
  }
}

/* The normal equations A = JᵀJ, b = Jᵀr (r = y − s(th); y NULL: b not made) with J by
 * central differences of passage_signal (work: 3 nr values, J: nr np). */
typedef struct ml_work {
  long k0;
  size_t nk, nr;
  double *J, *s, *s2, *y;
} ml_work_t;

static const double ml_step[2] = {1e-4, 1e-5}; /* v (m/s), t0 (s); places 1 mm, loads 1 kN */

static void normal_eq(const girder_t *g, const passage_t *p, const double *th, int dir, ml_work_t *w,
                      double *A, double *b) {
  size_t np = p->np, nr = w->nr;
  double tp[MAX_P];
  for (size_t c = 0; c < np; c++) {
    double h = c < 2 ? ml_step[c] : c <= p->n ? 1e-3 : 1.0;
    memcpy(tp, th, np * sizeof *tp);
    tp[c] = th[c] + h;
    passage_signal(g, p->n, tp, dir, w->k0, w->nk, w->s);
    tp[c] = th[c] - h;
    passage_signal(g, p->n, tp, dir, w->k0, w->nk, w->s2);
    for (size_t r = 0; r < nr; r++)
      w->J[c * nr + r] = (w->s[r] - w->s2[r]) / (2 * h);
  }
  for (size_t c = 0; c < np; c++)
    for (size_t e = 0; e <= c; e++) {
      double sum = 0;
      for (size_t r = 0; r < nr; r++)
        sum += w->J[c * nr + r] * w->J[e * nr + r];
      A[c * np + e] = A[e * np + c] = sum;
    }
  if (!b) return;
  passage_signal(g, p->n, th, dir, w->k0, w->nk, w->s);
  for (size_t c = 0; c < np; c++) {
    double sum = 0;
    for (size_t r = 0; r < nr; r++)
      sum += w->J[c * nr + r] * (w->y[r] - w->s[r]);
    b[c] = sum;
  }
}

/* The spacings' σ (into sd, m − 1 of them) and the speed's σ (%) of the covariance C. */
static double spacing_sigmas(const passage_t *p, const double *C, double *S, double *sd) {
  size_t m = p->n - 1;
  spacing_cov(p, C, S);
  for (size_t i = 0; i < m; i++)
    sd[i] = sqrt(S[i * m + i]);
  return 100 * sqrt(C[0]) / p->v;
}

/* tt at v over g: the bound (W) against (1) the same made from derivatives by central
 * differences of the strain itself and (2) the maximum-likelihood estimate (Gauss–
 * Newton from the truth, ML_ITER steps) on trials passages of independent white
 * noise: the spread of its spacings and speed, its worst spacing. */
#define ML_ITER 4
static bool ml_check(sw_ctx_t *ctx, const girder_t *g, const train_t *tt, double v, int dir, size_t trials) {
  static passage_t p;
  static double F[MAX_P * MAX_P], C[MAX_P * MAX_P], S[SW_MAX_AXLES * SW_MAX_AXLES], A[MAX_P * MAX_P];
  unsigned bog[SW_MAX_AXLES];
  double sd_b[SW_MAX_AXLES], sd_n[SW_MAX_AXLES], resid, th0[MAX_P], th[MAX_P], b[MAX_P];
  passage_make(g, tt, v, &p, bog);
  size_t m = p.n - 1, np = p.np;
  fisher(g, &p, dir, false, F);
  if (!invert(F, np, C, &resid)) return false;
  double sv_b = spacing_sigmas(&p, C, S, sd_b);
  bound_t bw;
  if (!train_bound(g, tt, v, dir, false, &bw)) return false;
  /* the window: every sample a wheel may act on the girder, 0.2 s more either side */
  const double L = g->sp->span_m, Ts = 1.0 / g->rate_hz;
  double lo = dir > 0 ? g->g0 - g->d_m : L - g->g1 - g->d_m,
         hi = dir > 0 ? g->g1 + g->d_m : L - g->g0 + g->d_m;
  ml_work_t w = {0};
  w.k0 = (long)floor((p.t0 + lo / v - 0.2) / Ts);
  w.nk = (size_t)ceil((hi - lo + p.a_m[p.n - 1]) / v / Ts + 0.4 / Ts);
  w.nr = w.nk * g->ns;
  w.J = sw_calloc(ctx, w.nr * np, sizeof(double));
  w.s = sw_calloc(ctx, 3 * w.nr, sizeof(double));
  if (!w.J || !w.s) {
    free(w.J), free(w.s);
    return false;
  }
  w.s2 = w.s + w.nr, w.y = w.s2 + w.nr;
  passage_theta(&p, th0);
  normal_eq(g, &p, th0, dir, &w, A, NULL);
  for (size_t i = 0; i < np * np; i++)
    A[i] /= g->sigma_ue * g->sigma_ue;
  bool ok = invert(A, np, C, &resid);
  double sv_n = ok ? spacing_sigmas(&p, C, S, sd_n) : NAN, dev = fabs(sv_n / sv_b - 1);
  for (size_t i = 0; ok && i < m; i++)
    dev = fmax(dev, fabs(sd_n[i] / sd_b[i] - 1));
  /* maximum likelihood on noisy passages */
  double ss[SW_MAX_AXLES] = {0}, ssv = 0, *worst = sw_calloc(ctx, trials ? trials : 1, sizeof(double));
  size_t within = 0;
  sw_rng_t rng;
  sw_rng_seed(&rng, DRAW_SEED + 1);
  passage_signal(g, p.n, th0, dir, w.k0, w.nk, w.s2);
  for (size_t q = 0; ok && worst && q < trials; q++) {
    passage_signal(g, p.n, th0, dir, w.k0, w.nk, w.y);
    for (size_t r = 0; r < w.nr; r++)
      w.y[r] += g->sigma_ue * sw_rng_normal(&rng);
    memcpy(th, th0, np * sizeof *th);
    for (int it = 0; ok && it < ML_ITER; it++) {
      normal_eq(g, &p, th, dir, &w, A, b);
      ok = invert(A, np, C, &resid);
      for (size_t c = 0; ok && c < np; c++) {
        double d = 0;
        for (size_t e = 0; e < np; e++)
          d += C[c * np + e] * b[e];
        th[c] += d;
      }
    }
    double wq = 0;
    for (size_t i = 0; i < m; i++) {
      double e = (th[col_a(i + 1)] - (i ? th[col_a(i)] : 0)) - (p.a_m[i + 1] - p.a_m[i]);
      ss[i] += e * e, wq = fmax(wq, fabs(e));
    }
    ssv += (th[0] - v) * (th[0] - v);
    worst[q] = wq, within += wq <= GOAL_M;
  }
  if (ok && worst && trials) {
    double rms[SW_MAX_AXLES];
    for (size_t i = 0; i < m; i++)
      rms[i] = sqrt(ss[i] / (double)trials);
    double rms_med = median_of(rms, m), w_med = median_of(worst, trials);
    printf("check, %s at %.0f m/s: the bound from derivatives of the strain by differences within %.1e; "
           "maximum likelihood (Gauss–Newton, %d steps) on %zu passages of white noise: spacings' rms "
           "median %.3f m (bound %.3f), worst median %.3f m (%.3f), all within %.1f m %.2f (%.2f), speed "
           "rms %.3f %% (%.3f %%)\n",
           tt->name, v, dev, ML_ITER, trials, rms_med, median_of(sd_b, m), w_med, bw.w_med, GOAL_M,
           (double)within / (double)trials, bw.p_all, 100 * sqrt(ssv / (double)trials) / v, sv_b);
  }
  free(worst);
  free(w.J);
  free(w.s);
  return ok;
}

/* ---- the tables ---- */

static bool print_girder(const girder_t *g, const train_t *const *trains, size_t nt, int dir) {
  printf(
      "\n%s: span %.2f m (girder %.2f m), %zu gauges, %.0f Hz, σ = %.2f µε a sample, rail spreading ±%.2f m, "
      "%zu mode(s) under the low-pass (%.2f",
      g->name, g->sp->span_m, g->sp->length_m, g->ns, g->rate_hz, g->sigma_ue, g->d_m, g->nm,
      g->sp->freq_hz[0]);
  for (size_t m = 1; m < g->nm; m++)
    printf(", %.2f", g->sp->freq_hz[m]);
  printf(" Hz), direction %s\n", dir > 0 ? "up" : "down");
  printf("                 ------------------------- W: white noise only -----------------------------   "
         "----------------- M: modes free -------------\n");
  printf("train           v (m/s)  σv %%  2%%/σv  σs med  σs max  σs rms σ wb   worst med  p90  P(all)  σ "
         "9/10   "
         "loads known  σv %%  σs med  σs rms  worst med  p90  P(all)  σ 9/10\n");
  double resid = 0;
  for (size_t t = 0; t < nt; t++)
    for (size_t k = 0; k < N_SPEEDS; k++) {
      bound_t w, m;
      if (!train_bound(g, trains[t], speeds[k], dir, false, &w) ||
          !train_bound(g, trains[t], speeds[k], dir, true, &m)) {
        fprintf(stderr, "bench_axle_bound: %s at %.0f m/s: the Fisher matrix is singular\n", trains[t]->name,
                speeds[k]);
        return false;
      }
      resid = fmax(resid, fmax(w.resid, m.resid));
      /* the worst error scales with σ: the noise at which 9 of 10 passages have every
       * spacing within GOAL_M */
      size_t n_axles = 0;
      for (size_t c = 0; c < trains[t]->n_cars; c++)
        n_axles += trains[t]->car[c].n;
      char label[32];
      snprintf(label, sizeof label, "%s (%zu axles)", trains[t]->name, n_axles);
      printf(
          "%-15s %5.0f   %6.3f %5.1f   %6.3f  %6.3f  %6.3f %6.3f   %6.3f %6.3f  %5.3f  %5.2f      %6.3f     "
          "%6.3f  %6.3f  %6.3f   %6.3f %6.3f  %5.3f  %5.2f\n",
          label, speeds[k], w.sv_pct, GOAL_V_PCT / w.sv_pct, w.s_med, w.s_max, w.s_rms, w.s_wheelbase,
          w.w_med, w.w_p90, w.p_all, g->sigma_ue * GOAL_M / w.w_p90, w.s_spacing_lk, m.sv_pct, m.s_med,
          m.s_rms, m.w_med, m.w_p90, m.p_all, g->sigma_ue * GOAL_M / m.w_p90);
    }
  printf(
      "(2%%/σv: the issue's 2 %% in σ of the speed; σs: σ of the spacings (m), median, largest and rms over "
      "the train; σ wb: "
      "mean over the bogies' wheelbases; worst: the largest |error| (m) over the train's spacings of an "
      "efficient estimator, median and 90th percentile of %d draws; P(all): the share with every spacing "
      "within %.1f m; σ 9/10: the noise (µε) at which 9 of 10 are; loads known: σs median; largest |F C − I| "
      "%.1e)\n",
      N_DRAWS, GOAL_M, resid);
  return true;
}

int main(int argc, char **argv) {
  int dir = argc > 1 && !strcmp(argv[1], "down") ? -1 : 1;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_config_t *cfg_long = NULL, *cfg_short = NULL;
  sw_bridge_model_t *m_long = NULL, *m_short = NULL;
  girder_t g_long = {0}, g_short = {0};
  int rc = 1;
  double t0 = sw_clock_s();
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg_long) != SW_OK ||
      sw_config_load_string(&ctx, UNKNOWN_SHORT_SPAN_YAML, strlen(UNKNOWN_SHORT_SPAN_YAML), "bench-short",
                            &cfg_short) != SW_OK ||
      sw_bridge_model_create(&ctx, cfg_long, NULL, 0, &m_long) != SW_OK ||
      sw_bridge_model_create(&ctx, cfg_short, NULL, 0, &m_short) != SW_OK ||
      girder_init(&ctx, "the preset's 32 m box girder (span 2)", sw_bridge_span(m_long, 2),
                  cfg_long->records.rate_hz, cfg_long->records.noise_ue, fo.lowpass_hz, &g_long) != SW_OK ||
      girder_init(&ctx, "the 16 m span of tests/test_unknown_train.c", sw_bridge_span(m_short, 1),
                  cfg_short->records.rate_hz, cfg_short->records.noise_ue, fo.lowpass_hz, &g_short) != SW_OK)
    goto done;
  printf("The Cramér–Rao bound of an unknown train's speed and axle spacings from one passage's strain\n");
  printf("(parameters v, t0, the axles' places and loads; white noise a sample; a bound of unbiased "
         "estimators at the true axle count; optimistic: no vibration (W), no dynamic loads, no drift)\n");
  printf("influence lines against static solutions of 1 kN at L/8 ... 7L/8: largest difference %.1e (32 m), "
         "%.1e (16 m) of the largest strain\n",
         girder_check(&ctx, &g_long), girder_check(&ctx, &g_short));
  const train_t *const long_trains[] = {unknown_rc2(), unknown_rc3(), unknown_freight_long()};
  const train_t *const short_trains[] = {unknown_freight_short(), unknown_dmu2()};
  if (!print_girder(&g_long, long_trains, 3, dir) || !print_girder(&g_short, short_trains, 2, dir)) goto done;
  printf("\n");
  if (!ml_check(&ctx, &g_long, unknown_rc2(), 40, dir, ML_TRIALS)) goto done;
  rc = 0;
done:
  if (rc)
    fprintf(stderr, "bench_axle_bound: %s\n", ctx.msg);
  else
    fprintf(stderr, "bench_axle_bound: %.1f s\n", sw_clock_s() - t0);
  free(g_long.h);
  free(g_short.h);
  sw_bridge_model_destroy(m_long);
  sw_bridge_model_destroy(m_short);
  sw_config_destroy(cfg_long);
  sw_config_destroy(cfg_short);
  return rc;
}
