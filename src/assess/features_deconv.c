/* A train in no library (stage 11 of sw_extract_features, features.c): its axles by
 * deconvolution of the quasi-static strain (deconv_axles) and, when the lags leave
 * the speed uncertain, the speed refined by the deconvolution's residual
 * (deconv_speed). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "features-private.h"
#include <lapacke.h>
#include <nlopt.h>

/* A measured train's axles by deconvolution (bridge weigh-in-motion after Moses,
 * with the axle positions free): with the speed v known, the quasi-static strain of
 * the healthy channels is y_s(t) = Σ_j q_j G_s(v (t − τ_j)) for loads q_j ≥ 0 at
 * passage times τ_j on a grid every DECONV_STEP_M of travel. The loads by
 * non-negative least squares over every healthy channel at once: the normal
 * equations are Toeplitz in j (one autocorrelation of the low-passed influence
 * lines, summed over the channels) and banded (loads farther apart than the girder
 * do not meet). The girder's first-mode vibration is in the strain but no load's:
 * the influence lines are taken less their part in the strain shapes of the modes
 * under the low-pass at every instant (then so is the strain, in their
 * correlation). The axles are the clusters of the non-zero loads, refined off the
 * grid and, last, polished together (deconv_polish). On the preset (32 gauges, 0.5
 * µε noise, a 32 m span) this found every axle of two- and three-car railcars at
 * 10-40 m/s (four seeds each) where the kinks and the layout fit found 1-5 of 8 and
 * 1-8 of 12, and all 62 of a freight train where they found 12-15: a kink of a 15 t
 * axle is 0.3 µε/m, its stack over the gauges under the noise, while the least
 * squares weighs all of each axle's strain at every gauge. */
#define DECONV_STEP_M 0.2
/* the influence lines padded by the low-pass's reach either side (s) */
#define DECONV_PAD_S 0.1
#define DECONV_MAX_ACTIVE (3 * SW_MAX_AXLES)
/* grid loads that would take less than DECONV_TOL of the best one's share off the
 * squared residual do not enter; at most DECONV_ROUNDS growths of the active set */
#define DECONV_TOL 1e-10
#define DECONV_ROUNDS 12
/* the typical axle load: the median of the clusters above DECONV_STRONG of the
 * largest */
#define DECONV_STRONG 0.25
/* the refinement: each axle moved within ±DECONV_MOVE_M, scanned every
 * DECONV_SCAN_M and then every DECONV_FINE_M about the best, at most DECONV_SWEEPS
 * sweeps */
#define DECONV_MOVE_M 0.6
#define DECONV_SCAN_M 0.1
#define DECONV_FINE_M 0.02
#define DECONV_SWEEPS 10
/* the polish (deconv_polish): places to DECONV_POLISH_TOL_M, at most
 * DECONV_POLISH_EVALS evaluations */
#define DECONV_POLISH_TOL_M 1e-3
#define DECONV_POLISH_EVALS 200
/* two neighbours within a bogie carrying less than this many typical loads between
 * them are one axle (deconv_merge_split) */
#define DECONV_PAIR_LOAD 1.4
/* an axle carrying this many typical loads or more is tried as two, and split when
 * the two take DECONV_SPLIT_Z times the noise more off the residual
 * (deconv_split_heavy) */
#define DECONV_SPLIT_LOAD 1.4
#define DECONV_SPLIT_Z 10.0
/* two neighbours within a bogie carrying less than this many typical loads between
 * them (DECONV_PAIR_LOAD or more) are tried as one (deconv_merge_light) */
#define DECONV_TRY_LOAD 1.6
/* three neighbours, each within a bogie of the next, carrying less than this many
 * typical loads between them are tried as two, and merged when that leaves less
 * than DECONV_TRIPLE_Z times the noise more residual (deconv_merge_triple). On the
 * preset's 32 m girder, 1280 railcar passages (two and three cars, 20 and 40 m/s,
 * 80 seeds, both ways) left 11 bogies of two axles as three before the merges,
 * carrying 2.33-2.54 typical loads, that cost 1.2-13.3 times the noise as two; the
 * two that deconv_merge_light did not merge (10.7 and 13.3 here) were a two-car
 * railcar's 9 of 8 axles. The freight train's Co'Co' locomotive (16 seeds, 20 and
 * 40 m/s, both ways): its bogies of three carried 3.09 typical loads or more, and
 * cost 17 to 137 times the noise as two. */
#define DECONV_TRIPLE_LOAD 2.75
#define DECONV_TRIPLE_Z 20.0

typedef struct deconv {
  size_t s;        /* samples per grid step */
  double h;        /* the grid step (m of travel) */
  size_t nd;       /* the kernel's length: the girder and a pad either side */
  double p0;       /* the travel past the entry bearing of the kernel's first value */
  long kb;         /* the sample of grid load 0 at kernel index 0 */
  size_t J;        /* grid loads */
  double *R;       /* nd: the kernels' autocorrelation, summed over the channels */
  double *b;       /* J: the kernels' correlation with the strain */
  sw_filter_t *lp; /* the low-pass of the strain and the kernels (deconv_band) */
  const double *Y; /* the strain so low-passed, channel-major */
  double lp_hz;    /* its corner */
  bool cubic;      /* loads between grid places: cubic, else linear (deconv_weights) */
  bool dyn;        /* the modes under the low-pass in the kernels, not projected out */
} deconv_t;

/* The projection off the strain shapes (at the channels chs; Psi: room nh ·
 * PROJ_MAX_M) of the modes under dc's low-pass, which the deconvolution takes out of
 * its kernels and of the strain (the girder's vibration is no axle's). False when
 * there are none, or too few channels to tell them from the axles, or the kernels
 * hold the modes' response (dc->dyn). */
static bool deconv_modes(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                         const deconv_t *dc, double *Psi, modal_proj_t *mp) {
  double lp_hz = dc->lp_hz;
  if (dc->dyn) return false;
  size_t nm = 0;
  while (nm < sp->n_modes && nm < PROJ_MAX_M && sp->freq_hz[nm] < lp_hz)
    nm++;
  if (!nm || nh < 2 * nm + 2) return false;
  for (size_t q = 0; q < nh; q++)
    for (size_t r = 0; r < nm; r++)
      Psi[q * nm + r] = sp->mode_strain[(size_t)x->ch_sensor[chs[q]] * sp->n_modes + r];
  return feat_modal_proj_init(mp, Psi, nh, nm);
}

/* G_j at local x of a wheel on the rail: the rail spreads a wheel's load over ±d at
 * the girder's ends [g0, g1], which take the share min(1, (x − g0 + d) / 2d) ·
 * min(1, (g1 + d − x) / 2d) of it at their nearest point (as the simulator's
 * locate_axles does, d = π / 2β of the rail on its fasteners: 1.3 m). On the 16 m span
 * of tests/test_unknown_train.c without noise the lines without it put the speed
 * +0.25 to +0.34 % off at 80 m/s and the freight train's wheelbases 0.02 m short. */
static double deconv_line_at(const span_infl_t *in, size_t j, double xx, double d) {
  double g0 = in->x0, g1 = in->x0 + (double)(in->n_grid - 1) * INFL_STEP_M;
  if (!(d > 0)) return feat_infl_at(in, j, xx);
  double f = fmin(1.0, (xx - g0 + d) / (2 * d)) * fmin(1.0, (g1 + d - xx) / (2 * d));
  return f > 0 ? f * feat_infl_at(in, j, fmin(fmax(xx, g0), g1)) : 0;
}

/* Mode m's deflection (per unit modal coordinate, M-orthonormal) at x on span sp. */
static double mode_at(const sw_span_model_t *sp, size_t m, double xx) {
  double N[4];
  size_t e = sw_span_shape(sp, xx, N, NULL, NULL);
  const int *d = sp->dof + 2 * e;
  double w = 0;
  for (int k = 0; k < 4; k++)
    if (d[k] >= 0) w += N[k] * sp->phi[m * sp->n_dof + (size_t)d[k]];
  return w;
}

/* The dynamic part of mode m's response to a wheel of 1 N on the rail (its share on
 * the girder as deconv_line_at's) moving at v in the direction dir from travel p0
 * (before the girder, at rest): the modal coordinate less its static part, every
 * Ts, nu values into u. Newmark's average acceleration in DECONV_DYN_SUB steps a
 * sample (at 250 Hz a 10 Hz mode's period would lengthen by 0.5 % in one: 20° over
 * the second of free vibration the kernels hold). */
#define DECONV_DYN_SUB 8
static void mode_unit_dynamic(const span_infl_t *in, double d_sp, const sw_span_model_t *sp, size_t m,
                              double v, int dir, double p0, double Ts, size_t nu, double *u) {
  double w = sp->omega_rad_s[m], c = 2 * sp->damping_ratio * w, k = w * w, L = sp->span_m;
  double h = Ts / DECONV_DYN_SUB, keff = k + 2 * c / h + 4 / (h * h);
  double g0 = in->x0, g1 = in->x0 + (double)(in->n_grid - 1) * INFL_STEP_M;
  double q = 0, qd = 0, qdd = 0;
  for (size_t i = 0; i < nu * DECONV_DYN_SUB; i++) {
    double p = p0 + v * h * (double)i, xx = dir > 0 ? p : L - p;
    double f = d_sp > 0 ? fmin(1.0, (xx - g0 + d_sp) / (2 * d_sp)) * fmin(1.0, (g1 + d_sp - xx) / (2 * d_sp))
                        : (xx >= g0 && xx <= g1);
    double F = f > 0 ? f * mode_at(sp, m, fmin(fmax(xx, g0), g1)) : 0;
    double pe = F + (4 / (h * h) * q + 4 / h * qd + qdd) + c * (2 / h * q + qd);
    double q1 = pe / keff, qd1 = 2 / h * (q1 - q) - qd;
    qdd = 4 / (h * h) * (q1 - q) - 4 / h * qd - qdd;
    q = q1, qd = qd1;
    if (i % DECONV_DYN_SUB == 0) u[i / DECONV_DYN_SUB] = q - F / k;
  }
}

/* The kernels (nh × nd, into c) of the channels chs at speed v in the direction dir:
 * the influence lines of a wheel on the rail (µε per kN, deconv_line_at) at travel
 * p0 + d·h, low-passed as the strain (dc->lp, sampled every v·Ts into line: room
 * (nd − 1)·s + 1 and nh·PROJ_MAX_M, (PROJ_MAX_M + 1) times that with dc->dyn), less
 * their part in the strain shapes of the modes under the low-pass; with dc->dyn
 * instead those modes' own response to the moving wheel added (ψ_m times
 * mode_unit_dynamic, ψ_m the mode's strain at the channel), the girder's vibration
 * explained rather than taken out. */
static sw_status_t deconv_kernels(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                  const size_t *chs, size_t nh, int dir, double v, const deconv_t *dc,
                                  double *c, double *line) {
  const span_infl_t *in = &x->infl[sp->number - 1];
  double step = v / x->rate_hz, L = sp->span_m;
  size_t nl = (dc->nd - 1) * dc->s + 1, nm = 0;
  double *dyn = line + nl; /* the modes' dynamic parts, nm × nl */
  while (dc->dyn && nm < sp->n_modes && nm < PROJ_MAX_M && sp->freq_hz[nm] < dc->lp_hz)
    nm++;
  for (size_t m = 0; m < nm; m++)
    mode_unit_dynamic(in, x->spread_m, sp, m, v, dir, dc->p0, 1.0 / x->rate_hz, nl, dyn + m * nl);
  for (size_t q = 0; q < nh; q++) {
    size_t j = (size_t)x->ch_sensor[chs[q]];
    const double *psi = sp->mode_strain + j * sp->n_modes;
    for (size_t i = 0; i < nl; i++) {
      double p = dc->p0 + (double)i * step, e = deconv_line_at(in, j, dir > 0 ? p : L - p, x->spread_m);
      for (size_t m = 0; m < nm; m++)
        e += psi[m] * dyn[m * nl + i];
      line[i] = e * 1e9;
    }
    sw_status_t st = sw_filter_apply(ctx, dc->lp, line, nl);
    if (st != SW_OK) return st;
    for (size_t d = 0; d < dc->nd; d++)
      c[q * dc->nd + d] = line[d * dc->s];
  }
  modal_proj_t mp;
  if (deconv_modes(x, sp, chs, nh, dc, line, &mp))
    for (size_t d = 0; d < dc->nd; d++)
      feat_modal_proj_apply(&mp, c + d, dc->nd);
  return SW_OK;
}

/* dc's autocorrelation R and correlation b of the kernels c with the quasi-static
 * strain dc->Y of the channels chs over samples [w0, w1) (0 outside), sampled on the
 * grid into yd (room J + nd); b only where need is true (all when need is NULL; 0
 * elsewhere). R, and b where all of it is wanted, by FFT (sw_corr): the direct sums
 * cost nd (J + nd / 2) a channel, and with the modes in the kernels nd is seconds of
 * travel (745 grid samples and J 1924 for the railcar of bench_assess at 40 m/s on
 * the short span, where they were two thirds of the passage's time). */
static sw_status_t deconv_normal(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                                 size_t w0, size_t w1, const double *c, deconv_t *dc, double *yd,
                                 const bool *need) {
  size_t nd = dc->nd, ny = dc->J + nd;
  sw_status_t st = sw_corr_begin(ctx, x->corr, nd, need ? 0 : dc->J, nd);
  if (st != SW_OK) return st;
  if (need) memset(dc->b, 0, dc->J * sizeof *dc->b);
  for (size_t q = 0; q < nh; q++) {
    const double *cq = c + q * nd, *y = dc->Y + chs[q] * n;
    /* grid load j meets sample kb + (j + d)·s at kernel value d */
    for (size_t i = 0; i < ny; i++) {
      long k = dc->kb + (long)(i * dc->s);
      yd[i] = k >= (long)w0 && k < (long)w1 ? y[k] : 0;
    }
    sw_corr_add(x->corr, cq, need ? NULL : yd);
    for (size_t j = 0; need && j < dc->J; j++)
      if (need[j]) dc->b[j] += feat_dot4(cq, yd + j, nd);
  }
  sw_corr_end(x->corr, need ? NULL : dc->b, dc->R);
  return SW_OK;
}

/* Q_ij of the grid loads i and j. */
static double deconv_q(const deconv_t *dc, size_t i, size_t j) {
  size_t l = i > j ? i - j : j - i;
  return l < dc->nd ? dc->R[l] : 0;
}

/* Whether the grid load j is a candidate to enter the active set: not in it (in), w_j
 * positive, a largest within r grid loads either side and worth at least tol
 * (w_j² / Q_jj: what it alone would take off the squared residual). */
static bool deconv_candidate(const deconv_t *dc, const double *w, const bool *in, size_t j, size_t r,
                             double tol) {
  if (in[j] || !(w[j] > 0) || w[j] * w[j] / dc->R[0] < tol) return false;
  size_t a = j > r ? j - r : 0, e = j + r < dc->J ? j + r + 1 : dc->J;
  for (size_t k = a; k < e; k++)
    if (w[k] > w[j] || (w[k] == w[j] && k < j)) return false;
  return true;
}

/* The band of the normal equations at the active grid loads act (na, ascending): the
 * most loads apart (in act) that a kernel's length still joins. */
static size_t deconv_band_width(const deconv_t *dc, const size_t *act, size_t na) {
  size_t kd = 0;
  for (size_t a = 0; a < na; a++)
    for (size_t e = a + 1; e < na && act[e] - act[a] < dc->nd; e++)
      if (e - a > kd) kd = e - a;
  return kd;
}

/* The least-squares loads z of the active grid loads act (na) from the normal
 * equations Q z = b, Q banded (kd, at least deconv_band_width), by its Cholesky
 * factor L in LAPACK's lower band storage (L[(p − j) + j·ld], ld = kd + 1): the
 * columns before i0 are kept from the last solve (deconv_drop), the trailing block
 * from i0 on is Q's less their part (the updates they would have made, in their
 * order), factored by LAPACK's dpbtrf, and the whole factor solved by dpbtrs. The
 * NNLS's inner loop drops a load at a time and solves again (some 150 solves of
 * 100-180 loads a passage on bench_assess's freight train): the columns before the
 * first dropped load stay, about half the work. False when Q is not positive
 * definite. */
static bool deconv_solve(const deconv_t *dc, const size_t *act, size_t na, size_t kd, size_t i0, double *L,
                         double *z) {
  size_t ld = kd + 1;
  for (size_t j = i0; j < na; j++)
    for (size_t p = j; p < na && p <= j + kd; p++)
      L[(p - j) + j * ld] = deconv_q(dc, act[p], act[j]);
  for (size_t k = i0 > kd ? i0 - kd : 0; k < i0; k++) {
    const double *col = L + k * ld;
    size_t kn = kd < na - 1 - k ? kd : na - 1 - k;
    for (size_t jo = i0 - k; jo <= kn; jo++) { /* the rank-one update of column k */
      if (col[jo] == 0) continue;
      double t = -col[jo], *cj = L + (k + jo) * ld;
      for (size_t io = jo; io <= kn; io++)
        cj[io - jo] += col[io] * t;
    }
  }
  /* LAPACKE's _work calls: its checked ones scan the whole band for NaN on every
   * call (5 % of a measured train's passage on the short span of
   * tests/test_unknown_train.c); the loads are finite where they are formed */
  if (i0 < na && LAPACKE_dpbtrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)(na - i0), (lapack_int)kd,
                                     L + i0 * ld, (lapack_int)ld) != 0)
    return false;
  for (size_t a = 0; a < na; a++)
    z[a] = dc->b[act[a]];
  return LAPACKE_dpbtrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)na, (lapack_int)kd, 1, L, (lapack_int)ld, z,
                             (lapack_int)na) == 0;
}

/* The factor L of deconv_solve (band kd) with the loads marked in drop (na) taken
 * out of act (na) and qa: the columns before the first dropped one kept, their rows
 * of the dropped loads removed. Returns the new count; *i0 the first dropped one (the
 * column deconv_solve starts again from). */
static size_t deconv_drop(size_t na, const bool *drop, size_t kd, size_t *act, double *qa, double *L,
                          size_t *i0) {
  size_t ld = kd + 1, first = na;
  for (size_t a = 0; a < na && first == na; a++)
    if (drop[a]) first = a;
  *i0 = first;
  if (first == na) return na;
  for (size_t j = first > kd ? first - kd : 0; j < first; j++) {
    double *col = L + j * ld;
    size_t o = first - j; /* the offsets below it shift up past the dropped rows */
    for (size_t src = o; src <= kd; src++) {
      if (j + src >= na || drop[j + src]) continue;
      col[o++] = col[src];
    }
    for (; o <= kd; o++)
      col[o] = 0;
  }
  size_t k = first;
  for (size_t a = first; a < na; a++)
    if (!drop[a]) {
      act[k] = act[a];
      qa[k++] = qa[a];
    }
  return k;
}

/* The active set act (na, ascending by grid index, loads qa) with the candidates of w
 * added at load 0 (deconv_candidate; at most DECONV_MAX_ACTIVE in all), marked in
 * in. Returns the new na; na when none was added. */
static size_t deconv_grow(const deconv_t *dc, const double *w, size_t r, double tol, size_t na, size_t *act,
                          double *qa, bool *in) {
  size_t m = na;
  for (size_t j = 0; j < dc->J && m < DECONV_MAX_ACTIVE; j++)
    if (deconv_candidate(dc, w, in, j, r, tol)) {
      act[m] = j;
      qa[m++] = 0;
    }
  for (size_t a = na; a < m; a++)
    in[act[a]] = true;
  for (size_t i = 1; i < m; i++) /* insertion sort by grid index */
    for (size_t k = i; k > 0 && act[k - 1] > act[k]; k--) {
      size_t t = act[k];
      act[k] = act[k - 1];
      act[k - 1] = t;
      double u = qa[k];
      qa[k] = qa[k - 1];
      qa[k - 1] = u;
    }
  return m;
}

/* w[k] −= q r[k] for k < m, or with back q r[m − 1 − k] (r read backwards from its
 * m-th value), four at a time on arrays that do not overlap (so the compiler may
 * vectorise; each w[k] gets the same one product and difference either way). */
static void deconv_sub_scaled(double *restrict w, const double *restrict r, size_t m, bool back, double q) {
  size_t k = 0;
  if (back) {
    const double *e = r + m - 1;
    for (; k + 4 <= m; k += 4) {
      w[k] -= *(e - k) * q;
      w[k + 1] -= *(e - k - 1) * q;
      w[k + 2] -= *(e - k - 2) * q;
      w[k + 3] -= *(e - k - 3) * q;
    }
    for (; k < m; k++)
      w[k] -= *(e - k) * q;
    return;
  }
  for (; k + 4 <= m; k += 4) {
    w[k] -= r[k] * q;
    w[k + 1] -= r[k + 1] * q;
    w[k + 2] -= r[k + 2] * q;
    w[k + 3] -= r[k + 3] * q;
  }
  for (; k < m; k++)
    w[k] -= r[k] * q;
}

/* The non-negative least-squares loads of dc (Lawson and Hanson 1974, ch. 23, on the
 * normal equations), the active set grown by every candidate at once
 * (deconv_candidate, r grid loads apart) rather than one at a time: on the preset's
 * freight train (62 axles) one at a time took 160 solves and 135 ms. The active grid
 * loads into act (room DECONV_MAX_ACTIVE, ascending), their loads into qa; w (J), in
 * (J) and work (DECONV_MAX_ACTIVE² + 2 DECONV_MAX_ACTIVE) scratch. Returns how many
 * are active (0 when the equations are singular). */
static size_t deconv_nnls(const deconv_t *dc, size_t r, double tol, size_t *act, double *qa, double *w,
                          bool *in, double *work) {
  size_t na = 0, J = dc->J;
  double *M = work, *z = work + DECONV_MAX_ACTIVE * DECONV_MAX_ACTIVE;
  bool drop[DECONV_MAX_ACTIVE];
  memcpy(w, dc->b, J * sizeof *w);
  memset(in, 0, J * sizeof *in);
  for (int it = 0; it < DECONV_ROUNDS; it++) {
    size_t m = deconv_grow(dc, w, r, tol, na, act, qa, in);
    if (m == na) break;
    na = m;
    /* the least-squares step, cut short where a load would turn negative; those
     * leave the set (Lawson and Hanson's inner loop) */
    size_t kd = deconv_band_width(dc, act, na), i0 = 0;
    for (int inner = 0; inner < 4 * DECONV_ROUNDS && na; inner++) {
      if (!deconv_solve(dc, act, na, kd, i0, M, z)) return 0;
      double alpha = 1;
      for (size_t a = 0; a < na; a++)
        if (z[a] <= 0) alpha = fmin(alpha, qa[a] / (qa[a] - z[a]));
      for (size_t a = 0; a < na; a++)
        qa[a] += alpha * (z[a] - qa[a]);
      if (alpha >= 1) break;
      for (size_t a = 0; a < na; a++) {
        drop[a] = z[a] <= 0 && qa[a] <= 1e-12 * (qa[a] - z[a]);
        if (drop[a]) in[act[a]] = false;
      }
      na = deconv_drop(na, drop, kd, act, qa, M, &i0);
    }
    /* w = b − Q q, each active load reaching a kernel's length either side */
    memcpy(w, dc->b, J * sizeof *w);
    for (size_t a = 0; a < na; a++) {
      size_t j = act[a], lo = j + 1 > dc->nd ? j + 1 - dc->nd : 0, hi = j + dc->nd < J ? j + dc->nd : J;
      deconv_sub_scaled(w + lo, dc->R + 1, j - lo, true, qa[a]);
      deconv_sub_scaled(w + j, dc->R, hi - j, false, qa[a]);
    }
  }
  return na;
}

/* The axles of the na active grid loads (act ascending, loads qa): runs closer than
 * gap (grid units) merged, each at its load-weighted place with its summed load; of
 * those under LAYOUT_MIN_LOAD of the typical load (DECONV_STRONG) the ones within
 * bogie (grid units) of a heavier one added to the nearest (a load that changed while
 * the axle crossed the span spreads it), the rest dropped. Places (grid units) into
 * pos, loads (kN) into load (room SW_MAX_AXLES); tmp: scratch for na. Returns how
 * many; 0 when more than SW_MAX_AXLES (a wrong speed, or a noisy record). */
static size_t deconv_cluster(size_t na, const size_t *act, const double *qa, double gap, double bogie,
                             double *pos, double *load, double *tmp) {
  double cpos[DECONV_MAX_ACTIVE], cm[DECONV_MAX_ACTIVE];
  size_t nc = 0;
  for (size_t a = 0; a < na; a++) {
    cpos[nc] = (double)act[a];
    cm[nc++] = qa[a];
  }
  for (;;) { /* the closest two first */
    size_t best = nc;
    double dmin = gap;
    for (size_t i = 0; i + 1 < nc; i++)
      if (cpos[i + 1] - cpos[i] < dmin) dmin = cpos[i + 1] - cpos[i], best = i;
    if (best == nc) break;
    double m = cm[best] + cm[best + 1];
    cpos[best] = (cpos[best] * cm[best] + cpos[best + 1] * cm[best + 1]) / m;
    cm[best] = m;
    for (size_t i = best + 1; i + 1 < nc; i++)
      cpos[i] = cpos[i + 1], cm[i] = cm[i + 1];
    nc--;
  }
  if (!nc) return 0;
  double cmax = 0;
  for (size_t i = 0; i < nc; i++)
    cmax = fmax(cmax, cm[i]);
  size_t ns = 0;
  for (size_t i = 0; i < nc; i++)
    if (cm[i] >= DECONV_STRONG * cmax) tmp[ns++] = cm[i];
  double med = feat_select_kth(tmp, ns, ns / 2);
  double sp[DECONV_MAX_ACTIVE], sm[DECONV_MAX_ACTIVE];
  for (size_t i = 0; i < nc; i++) {
    bool strong = cm[i] >= LAYOUT_MIN_LOAD * med;
    sp[i] = strong ? cpos[i] * cm[i] : 0;
    sm[i] = strong ? cm[i] : 0;
  }
  for (size_t i = 0; i < nc; i++) {
    if (sm[i] > 0) continue;
    size_t nb = nc;
    double dbest = bogie;
    for (size_t k = 0; k < nc; k++)
      if (cm[k] >= LAYOUT_MIN_LOAD * med && fabs(cpos[k] - cpos[i]) < dbest)
        dbest = fabs(cpos[k] - cpos[i]), nb = k;
    if (nb == nc) continue;
    sp[nb] += cpos[i] * cm[i];
    sm[nb] += cm[i];
  }
  size_t m = 0;
  for (size_t i = 0; i < nc; i++)
    if (cm[i] >= LAYOUT_MIN_LOAD * med) {
      if (m == SW_MAX_AXLES) return 0; /* more than a train has: no axles */
      pos[m] = sp[i] / sm[i];
      load[m++] = sm[i];
    }
  return m;
}

/* The weights w (4) of the grid loads j − 1 … j + 2 that stand for a load at the
 * fractional grid place pos, j = ⌊pos⌋: the cubic Lagrange interpolation of the
 * kernels between the grid places. Returns j − 1. */
static long deconv_weights(double pos, double *w) {
  double j = floor(pos), t = pos - j;
  w[0] = -t * (t - 1) * (t - 2) / 6;
  w[1] = (t + 1) * (t - 1) * (t - 2) / 2;
  w[2] = -(t + 1) * t * (t - 2) / 2;
  w[3] = (t + 1) * t * (t - 1) / 6;
  return (long)j - 1;
}

/* b at the fractional grid place pos (a load there shared by the grid loads about
 * it: linearly by the two either side, or dc->cubic, deconv_weights); 0 off the
 * grid. */
static double deconv_b_at(const deconv_t *dc, double pos) {
  if (dc->cubic) {
    if (!(pos >= 1) || pos >= (double)(dc->J - 2)) return 0;
    double w[4], s = 0;
    long j = deconv_weights(pos, w);
    for (size_t i = 0; i < 4; i++)
      s += w[i] * dc->b[(size_t)j + i];
    return s;
  }
  if (!(pos >= 0) || pos >= (double)(dc->J - 1)) return 0;
  size_t j = (size_t)pos;
  double fr = pos - (double)j;
  return (1 - fr) * dc->b[j] + fr * dc->b[j + 1];
}

/* Q between loads at the fractional grid places pa and pb (as deconv_b_at). */
static double deconv_q_at(const deconv_t *dc, double pa, double pb) {
  double s = 0;
  if (dc->cubic) {
    double wa[4], wb[4];
    long ja = deconv_weights(pa, wa), jb = deconv_weights(pb, wb);
    for (size_t i = 0; i < 4; i++)
      for (size_t k = 0; k < 4; k++) {
        long l = labs((ja + (long)i) - (jb + (long)k));
        if (l < (long)dc->nd) s += wa[i] * wb[k] * dc->R[l];
      }
    return s;
  }
  size_t ja = (size_t)fmax(0.0, pa), jb = (size_t)fmax(0.0, pb);
  double fa = pa - (double)ja, fb = pb - (double)jb;
  double wa[2] = {1 - fa, fa}, wb[2] = {1 - fb, fb};
  for (size_t i = 0; i < 2; i++)
    for (size_t k = 0; k < 2; k++)
      s += wa[i] * wb[k] * deconv_q(dc, ja + i, jb + k);
  return s;
}

/* The loads P of the na axles at the grid places pos by least squares (the normal
 * equations from dc; M: room na² + na); false when singular. */
static bool deconv_loads(const deconv_t *dc, size_t na, const double *pos, double *P, double *M) {
  double *z = M + na * na;
  for (size_t a = 0; a < na; a++) {
    z[a] = deconv_b_at(dc, pos[a]);
    for (size_t e = 0; e < na; e++)
      M[a * na + e] = fabs(pos[a] - pos[e]) < (double)dc->nd ? deconv_q_at(dc, pos[a], pos[e]) : 0;
  }
  if (LAPACKE_dposv(LAPACK_ROW_MAJOR, 'U', (lapack_int)na, 1, M, (lapack_int)na, z, 1) != 0) return false;
  memcpy(P, z, na * sizeof *P);
  return true;
}

/* What axle a of na (grid places pos, loads P) at the place p takes off the squared
 * residual the others leave, (c·r)² / c·c, and its load c·r / c·c (*Pa); -1 when it
 * takes nothing. Only the axles a kernel's length away meet it. */
static double deconv_gain(const deconv_t *dc, size_t na, const double *pos, const double *P, size_t a,
                          double p, double *Pa) {
  double c = deconv_b_at(dc, p), qq = deconv_q_at(dc, p, p), reach = (double)dc->nd + 1;
  for (size_t e = a; e-- > 0 && p - pos[e] < reach;)
    c -= P[e] * deconv_q_at(dc, p, pos[e]);
  for (size_t e = a + 1; e < na && pos[e] - p < reach; e++)
    c -= P[e] * deconv_q_at(dc, p, pos[e]);
  if (!(qq > 0) || !(c > 0)) return -1;
  *Pa = c / qq;
  return c * c / qq;
}

/* The na axles' places pos (grid units, ascending) refined off the grid: each in
 * turn moved within ±DECONV_MOVE_M to where, the others held, it takes most off the
 * squared residual (deconv_gain; scanned every DECONV_SCAN_M, then every
 * DECONV_FINE_M about the best), kept gap (grid units) from its neighbours; then all
 * loads P (kN) by least squares; DECONV_SWEEPS times at most. M: room na² + na. */
static void deconv_refine(const deconv_t *dc, size_t na, double *pos, double *P, double gap, double *M) {
  double move = DECONV_MOVE_M / dc->h, coarse = DECONV_SCAN_M / dc->h, fine = DECONV_FINE_M / dc->h;
  if (!deconv_loads(dc, na, pos, P, M)) return;
  for (int sweep = 0; sweep < DECONV_SWEEPS; sweep++) {
    double moved = 0;
    for (size_t a = 0; a < na; a++) {
      double lo = pos[a] - move, hi = pos[a] + move;
      if (a > 0) lo = fmax(lo, pos[a - 1] + gap);
      if (a + 1 < na) hi = fmin(hi, pos[a + 1] - gap);
      double Pa = 0, best = deconv_gain(dc, na, pos, P, a, pos[a], &Pa), bp = pos[a], bP = P[a];
      if (best > 0) bP = Pa;
      for (int pass = 0; pass < 2; pass++) {
        double st = pass ? fine : coarse, c0 = pass ? fmax(lo, bp - coarse) : lo,
               c1 = pass ? fmin(hi, bp + coarse) : hi;
        for (double p = c0; p <= c1; p += st) {
          double g = deconv_gain(dc, na, pos, P, a, p, &Pa);
          if (g > best) best = g, bp = p, bP = Pa;
        }
      }
      moved = fmax(moved, fabs(bp - pos[a]));
      pos[a] = bp;
      P[a] = bP;
    }
    if (!deconv_loads(dc, na, pos, P, M)) return;
    if (moved < 0.5 * fine) break;
  }
}

/* The weights w (as deconv_weights) and their derivatives dw in the place of a load
 * at the fractional grid place pos: 4 of each (cubic) or 2 (linear, j = ⌊pos⌋ on).
 * Returns the grid index of w[0]. */
static long deconv_weights_d(const deconv_t *dc, double pos, double *w, double *dw) {
  if (!dc->cubic) {
    double j = floor(pos), t = pos - j;
    w[0] = 1 - t, w[1] = t, dw[0] = -1, dw[1] = 1;
    return (long)j;
  }
  double t = pos - floor(pos);
  dw[0] = -(3 * t * t - 6 * t + 2) / 6;
  dw[1] = (3 * t * t - 4 * t - 1) / 2;
  dw[2] = -(3 * t * t - 2 * t - 2) / 2;
  dw[3] = (3 * t * t - 1) / 6;
  return deconv_weights(pos, w);
}

/* The kernels' products between loads a and e at their places (the weights w and
 * their derivatives dw from deconv_weights_d, nw of each, the first at grid index
 * j): s[0] = ⟨g_a, g_e⟩ = Q_ae, s[1] = ⟨g′_a, g_e⟩ (∂Q_ae/∂p_a), s[2] = ⟨g_a, g′_e⟩
 * (∂Q_ae/∂p_e), s[3] = ⟨g′_a, g′_e⟩. */
static void deconv_pair(const deconv_t *dc, size_t nw, long ja, const double *wa, const double *dwa, long je,
                        const double *we, const double *dwe, double *s) {
  s[0] = s[1] = s[2] = s[3] = 0;
  for (size_t i = 0; i < nw; i++)
    for (size_t k = 0; k < nw; k++) {
      long l = labs((ja + (long)i) - (je + (long)k));
      if (l >= (long)dc->nd) continue;
      double r = dc->R[l];
      s[0] += wa[i] * we[k] * r;
      s[1] += dwa[i] * we[k] * r;
      s[2] += wa[i] * dwe[k] * r;
      s[3] += dwa[i] * dwe[k] * r;
    }
}

/* What deconv_polish_f needs: the grid, and room (deconv_polish) for each axle's
 * weights, the band of the normal equations and of their derivatives, the loads z
 * and b. */
typedef struct {
  const deconv_t *dc;
  size_t nw;           /* weights a load: 4 (cubic) or 2 */
  long *j;             /* na: the grid index of each axle's first weight */
  double *w, *dw;      /* na × 4: the weights and their derivatives */
  double *L, *D1, *D2; /* na × (kd + 1) at most: Q's band, ∂Q_ae/∂p_a, ∂Q_ae/∂p_e */
  double *z, *bz, *db; /* na: the loads, b and ∂b_a/∂p_a at the axles */
} deconv_polish_t;

/* The squared residual the loads by least squares leave at the grid places p (n of
 * them, ascending), less the strain's own square: −bᵀ Q⁻¹ b (the loads projected
 * out; Golub and Pereyra 1973), and its gradient g: ∂/∂p_a = 2 z_a (Σ_e z_e ∂Q_ae/∂p_a
 * − ∂b_a/∂p_a) with z = Q⁻¹ b, Q banded (the axles a kernel's length apart do not
 * meet) and factored by LAPACK's dpbtrf. HUGE_VAL when Q is not positive definite. */
static double deconv_polish_f(unsigned n, const double *p, double *g, void *data) {
  deconv_polish_t *d = data;
  const deconv_t *dc = d->dc;
  size_t na = n, nw = d->nw, kd = 0;
  for (size_t a = 0; a < na; a++) {
    d->j[a] = deconv_weights_d(dc, p[a], d->w + 4 * a, d->dw + 4 * a);
    double b = 0, db = 0;
    for (size_t i = 0; i < nw; i++) {
      double bi = dc->b[(size_t)(d->j[a] + (long)i)];
      b += d->w[4 * a + i] * bi;
      db += d->dw[4 * a + i] * bi;
    }
    d->z[a] = d->bz[a] = b;
    d->db[a] = db;
    for (size_t e = a + 1; e < na && p[e] - p[a] < (double)dc->nd; e++)
      if (e - a > kd) kd = e - a;
  }
  size_t ld = kd + 1;
  for (size_t a = 0; a < na; a++) {
    const double *wa = d->w + 4 * a, *dwa = d->dw + 4 * a;
    for (size_t e = a; e < na && e <= a + kd; e++) {
      double ps[4] = {0, 0, 0, 0};
      if (p[e] - p[a] < (double)dc->nd)
        deconv_pair(dc, nw, d->j[a], wa, dwa, d->j[e], d->w + 4 * e, d->dw + 4 * e, ps);
      d->L[(e - a) + a * ld] = ps[0];
      d->D1[(e - a) + a * ld] = ps[1];
      d->D2[(e - a) + a * ld] = ps[2];
    }
  }
  if (LAPACKE_dpbtrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)na, (lapack_int)kd, d->L, (lapack_int)ld) != 0 ||
      LAPACKE_dpbtrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)na, (lapack_int)kd, 1, d->L, (lapack_int)ld,
                          d->z, (lapack_int)na) != 0)
    return HUGE_VAL;
  double f = 0;
  for (size_t a = 0; a < na; a++)
    f -= d->bz[a] * d->z[a];
  if (!g) return f;
  for (size_t a = 0; a < na; a++)
    g[a] = -d->db[a];
  for (size_t a = 0; a < na; a++)
    for (size_t e = a; e < na && e <= a + kd; e++) {
      g[a] += d->z[e] * d->D1[(e - a) + a * ld];
      if (e > a) g[e] += d->z[a] * d->D2[(e - a) + a * ld];
    }
  for (size_t a = 0; a < na; a++)
    g[a] *= 2 * d->z[a];
  return f;
}

/* The na refined axles' places pos (grid units, ascending) moved together to the
 * least squared residual (deconv_polish_f, by L-BFGS; Nocedal 1980, NLopt), each
 * within ±DECONV_MOVE_M, neighbours kept gap apart (each within its side of their
 * midpoint), loads P by least squares; left alone when the optimiser fails or
 * leaves more residual. W: room 3 na² + 11 na. The refinement (deconv_refine) moves
 * one axle at a time and stops where every single move costs more than it takes off,
 * though the axles of a bogie or a wagon moved together would take more: on the 16 m
 * span of tests/test_unknown_train.c at 80 m/s (freight, seed 101 down) it left a
 * wagon's front bogie 0.2-0.26 m back, a spacing 0.262 m off, with more residual than
 * the true places; polished, 0.116 m and less residual than those. Over 1024
 * passages of that span (both trains, 10-80 m/s, seeds 100-131, 200-231 and at 40
 * and 80 m/s 300-363 and 400-463, both ways) the worst spacing at 80 m/s 0.262 ->
 * 0.140 m (freight; 3 of 192 beyond 0.2 m before, none now) and 0.185 -> 0.168 m
 * (railcar), the spacings' rms there 0.045 -> 0.036 m; at 10-40 m/s the same or
 * better (rms 0.024-0.040 -> 0.019-0.038 m); the speeds, axle counts and vehicles
 * alike. On the 32 m girder (192 passages of both railcars and the freight train at
 * 20 and 40 m/s, seeds 500-515 both ways) a passage's worst spacing 1-10 % lower in
 * rms. A gradient-free search (BOBYQA) found the same places at 25 times the
 * evaluations; to DECONV_POLISH_TOL_M it takes 8-30 (bench_assess: 0.2-0.8 ms of the
 * preset's freight passage). Only the axles a deconvolution returns are polished,
 * not those of each speed the search tries (deconv_axles): polishing those too moved
 * a passage's worst spacing by 0.012 m at most and its speed by 0.09 % at most over
 * the 1024, the worst and rms no better. */
static void deconv_polish(const deconv_t *dc, size_t na, double *pos, double *P, double gap, double *W) {
  if (na < 2 || na > SW_MAX_AXLES) return;
  double lb[SW_MAX_AXLES], ub[SW_MAX_AXLES], p[SW_MAX_AXLES], move = DECONV_MOVE_M / dc->h;
  double lo_g = dc->cubic ? 1 : 0, hi_g = (double)dc->J - (dc->cubic ? 2 : 1) - 1e-6;
  for (size_t a = 0; a < na; a++) {
    lb[a] = fmax(lo_g, pos[a] - move);
    ub[a] = fmin(hi_g, pos[a] + move);
    if (a > 0) lb[a] = fmax(lb[a], 0.5 * (pos[a - 1] + pos[a] + gap));
    if (a + 1 < na) ub[a] = fmin(ub[a], 0.5 * (pos[a] + pos[a + 1] - gap));
    if (!(lb[a] <= pos[a] && pos[a] <= ub[a])) return;
    p[a] = pos[a];
  }
  long j[SW_MAX_AXLES];
  deconv_polish_t d = {dc, dc->cubic ? 4 : 2, j, W, W + 4 * na, NULL, NULL, NULL, NULL, NULL, NULL};
  d.L = d.dw + 4 * na;
  d.D1 = d.L + na * na;
  d.D2 = d.D1 + na * na;
  d.z = d.D2 + na * na;
  d.bz = d.z + na;
  d.db = d.bz + na;
  double f0 = deconv_polish_f((unsigned)na, pos, NULL, &d), f = f0;
  nlopt_opt o = nlopt_create(NLOPT_LD_LBFGS, (unsigned)na);
  if (!o) return;
  nlopt_result r = NLOPT_FAILURE;
  if (nlopt_set_lower_bounds(o, lb) >= 0 && nlopt_set_upper_bounds(o, ub) >= 0 &&
      nlopt_set_min_objective(o, deconv_polish_f, &d) >= 0 &&
      nlopt_set_xtol_abs1(o, DECONV_POLISH_TOL_M / dc->h) >= 0 &&
      nlopt_set_maxeval(o, DECONV_POLISH_EVALS) >= 0)
    r = nlopt_optimize(o, p, &f);
  nlopt_destroy(o);
  if (r < 0 || !(f < f0) || !isfinite(deconv_polish_f((unsigned)na, p, NULL, &d))) return;
  memcpy(pos, p, na * sizeof *pos);
  memcpy(P, d.z, na * sizeof *P);
}

/* The standard uncertainty of each of the na axles' spacings from the one before
 * (grid units; du[0] NAN) at the grid places pos with loads P: the Cramér–Rao
 * covariance of the places with the loads free, C = σ² (A_pp − A_pq Q⁻¹ A_qp)⁻¹,
 * where A_pp = P_a P_e ⟨g′_a, g′_e⟩, A_qp = P_a ⟨g_e, g′_a⟩ and Q = ⟨g_a, g_e⟩ of
 * the kernels g interpolated at the places (g′ their derivative in the place, as
 * deconv_polish_f's), σ² the noise a grid sample and channel (sigma2); du_k² =
 * C_kk + C_(k−1)(k−1) − 2 C_(k−1)k. All NAN when singular. W: room 4 na² + 8 na. */
static void deconv_spacing_u(const deconv_t *dc, size_t na, const double *pos, const double *P, double sigma2,
                             double *W, double *du) {
  for (size_t a = 0; a < na; a++)
    du[a] = NAN;
  if (na < 2 || na > SW_MAX_AXLES || !(sigma2 > 0)) return;
  double *Q = W, *A = Q + na * na, *X = A + na * na, *S = X + na * na, *w = S + na * na, *dw = w + 4 * na;
  long j[SW_MAX_AXLES];
  size_t nw = dc->cubic ? 4 : 2;
  for (size_t a = 0; a < na; a++)
    j[a] = deconv_weights_d(dc, pos[a], w + 4 * a, dw + 4 * a);
  memset(Q, 0, 3 * na * na * sizeof *Q);
  memset(S, 0, na * na * sizeof *S);
  /* the places ascending: axle a meets e > a until a kernel's length apart */
  for (size_t a = 0; a < na; a++)
    for (size_t e = a; e < na && pos[e] - pos[a] < (double)dc->nd; e++) {
      double ps[4];
      deconv_pair(dc, nw, j[a], w + 4 * a, dw + 4 * a, j[e], w + 4 * e, dw + 4 * e, ps);
      Q[a * na + e] = Q[e * na + a] = ps[0];
      A[e * na + a] = X[e * na + a] = P[a] * ps[1]; /* A_qp: row e (a load), column a (a place) */
      A[a * na + e] = X[a * na + e] = P[e] * ps[2];
      S[a * na + e] = S[e * na + a] = P[a] * P[e] * ps[3];
    }
  lapack_int n = (lapack_int)na;
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', n, Q, n) != 0 ||
      LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'U', n, n, Q, n, X, n) != 0)
    return;
  /* S −= A_qpᵀ X, its upper triangle (what dpotrf reads) */
  for (size_t e = 0; e < na; e++)
    for (size_t a = 0; a < na; a++) {
      double t = A[e * na + a];
      if (t == 0) continue;
      double *Sa = S + a * na;
      const double *Xe = X + e * na;
      for (size_t b = a; b < na; b++)
        Sa[b] -= t * Xe[b];
    }
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', n, S, n) != 0 ||
      LAPACKE_dpotri(LAPACK_ROW_MAJOR, 'U', n, S, n) != 0)
    return;
  for (size_t k = 1; k < na; k++) {
    double v = S[k * na + k] + S[(k - 1) * na + k - 1] - 2 * S[(k - 1) * na + k];
    du[k] = v > 0 ? sqrt(sigma2 * v) : NAN;
  }
}

/* Of the na refined axles (grid places pos, loads P) the neighbours closer than
 * bogie (grid units) that carry less than DECONV_PAIR_LOAD median loads between them
 * are one axle split (a load that changed while it crossed, or the noise, took a
 * second place near it; a bogie's two axles carry two loads): merged at their
 * load-weighted place, the lightest pair first. On the preset at 40 m/s this took
 * the two railcars from 9 of 8 and 13 of 12 axles to 8 and 12. Returns the new na. */
static size_t deconv_merge_split(size_t na, double *pos, double *P, double bogie, double *tmp) {
  while (na >= 3) {
    double med = feat_load_median(na, P, tmp), lightest = DECONV_PAIR_LOAD * med;
    size_t best = na;
    for (size_t a = 0; a + 1 < na; a++)
      if (pos[a + 1] - pos[a] < bogie && P[a] + P[a + 1] < lightest) lightest = P[a] + P[a + 1], best = a;
    if (best == na || !(lightest > 0)) break;
    pos[best] = (pos[best] * P[best] + pos[best + 1] * P[best + 1]) / lightest;
    P[best] = lightest;
    for (size_t a = best + 1; a + 1 < na; a++)
      pos[a] = pos[a + 1], P[a] = P[a + 1];
    na--;
  }
  return na;
}

/* What two axles at the grid places p1 < p2 in place of axle a of na (places pos,
 * loads P; the others held) take off the squared residual the others leave, their
 * least-squares loads into L2; -1 when either load is not positive. */
static double deconv_pair_gain(const deconv_t *dc, size_t na, const double *pos, const double *P, size_t a,
                               size_t nr, double p1, double p2, double L2[2]) {
  double c[2] = {deconv_b_at(dc, p1), deconv_b_at(dc, p2)}, pp[2] = {p1, p2}, reach = (double)dc->nd + 1;
  for (size_t k = 0; k < 2; k++) {
    for (size_t e = a; e-- > 0 && pp[k] - pos[e] < reach;)
      c[k] -= P[e] * deconv_q_at(dc, pp[k], pos[e]);
    for (size_t e = a + nr; e < na && pos[e] - pp[k] < reach; e++)
      c[k] -= P[e] * deconv_q_at(dc, pp[k], pos[e]);
  }
  double q11 = deconv_q_at(dc, p1, p1), q22 = deconv_q_at(dc, p2, p2), q12 = deconv_q_at(dc, p1, p2);
  double det = q11 * q22 - q12 * q12;
  if (!(det > 0)) return -1;
  L2[0] = (q22 * c[0] - q12 * c[1]) / det;
  L2[1] = (q11 * c[1] - q12 * c[0]) / det;
  if (!(L2[0] > 0) || !(L2[1] > 0)) return -1;
  return c[0] * L2[0] + c[1] * L2[1];
}

/* Whether any of the na loads P carries DECONV_SPLIT_LOAD median loads or more
 * (deconv_split_heavy has work; tmp: room na). */
static bool deconv_any_heavy(size_t na, const double *P, double *tmp) {
  if (na < 3) return false;
  double med = feat_load_median(na, P, tmp);
  for (size_t a = 0; a < na; a++)
    if (P[a] >= DECONV_SPLIT_LOAD * med) return true;
  return false;
}

/* Of the na refined axles (grid places pos, loads P, room SW_MAX_AXLES) each that
 * carries DECONV_SPLIT_LOAD median loads or more is tried as two axles gap to bogie
 * (grid units) apart, kept gap from its neighbours, in DECONV_SCAN_M steps of either
 * place, each of the two loads at least LAYOUT_MIN_LOAD of the median: split where
 * the best pair takes more than DECONV_SPLIT_Z times noise (the noise's share of
 * what one axle takes off the squared residual) off it than the axle alone
 * (deconv_gain, deconv_pair_gain; the others held, refined after). The inverse of
 * deconv_merge_split: on the preset's 32 m girder at 40 m/s the noise smears the
 * non-negative loads of a bogie's two axles 1.8 m apart into one run now and then,
 * which deconv_cluster's merging of neighbours closer than axle_min_gap_m takes for
 * one axle of twice the load (61 of the freight train's 62 axles on 2 of 16 seeds,
 * 1.84-1.95 median loads; such a pair took 24-50 times the noise more than the one
 * axle, the heavy axles that were one at most -18 times). Returns the new na. */
static size_t deconv_split_heavy(const deconv_t *dc, size_t na, double *pos, double *P, double gap,
                                 double bogie, double noise, double *tmp) {
  if (na < 3) return na;
  double med = feat_load_median(na, P, tmp), step = DECONV_SCAN_M / dc->h;
  for (size_t a = 0; a < na && na < SW_MAX_AXLES; a++) {
    if (!(P[a] >= DECONV_SPLIT_LOAD * med)) continue;
    double Pa = 0, g1 = deconv_gain(dc, na, pos, P, a, pos[a], &Pa), best = -1, b1 = 0, b2 = 0, L2[2];
    double lo = a > 0 ? pos[a - 1] + gap : -INFINITY, hi = a + 1 < na ? pos[a + 1] - gap : INFINITY;
    for (double d = gap; d <= bogie + 1e-9; d += step)
      for (double p1 = pos[a] - d; p1 <= pos[a] + 1e-9; p1 += step) {
        double p2 = p1 + d;
        if (p1 < lo || p2 > hi || p2 < pos[a] - 1e-9) continue;
        double g = deconv_pair_gain(dc, na, pos, P, a, 1, p1, p2, L2);
        if (g > best && L2[0] >= LAYOUT_MIN_LOAD * med && L2[1] >= LAYOUT_MIN_LOAD * med)
          best = g, b1 = p1, b2 = p2;
      }
    if (!(best - fmax(g1, 0) > DECONV_SPLIT_Z * noise)) continue;
    for (size_t e = na; e > a + 1; e--)
      pos[e] = pos[e - 1], P[e] = P[e - 1];
    deconv_pair_gain(dc, na, pos, P, a, 1, b1, b2, L2);
    pos[a] = b1, P[a] = L2[0];
    pos[a + 1] = b2, P[a + 1] = L2[1];
    na++;
    a++;
  }
  return na;
}

/* The share of the quasi-static strain of the channels chs on dc's grid samples in
 * [w0, w1), less its part in the modes under the low-pass (as the kernels:
 * deconv_modes), that the na axles at the grid places pos with their least-squares
 * loads P (deconv_loads) leave unexplained: (y⊥ᵀy⊥ − Pᵀz) / y⊥ᵀy⊥, z the kernels'
 * correlation with the strain at pos. NAN without strain. work: room nh ·
 * (PROJ_MAX_M + 1). The unexplained part itself (y⊥ᵀy⊥ − Pᵀz) into *ssr and how
 * many values it sums (grid samples times channels) into *m, each when not NULL. */
static double deconv_residual(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t w0, size_t w1, const deconv_t *dc, size_t na,
                              const double *pos, const double *P, double *work, double *ssr, size_t *m) {
  double *vec = work + nh * PROJ_MAX_M, yy = 0, pz = 0;
  size_t cnt = 0;
  modal_proj_t mp;
  bool proj = deconv_modes(x, sp, chs, nh, dc, work, &mp);
  for (size_t i = 0; i < dc->J + dc->nd; i++) {
    long k = dc->kb + (long)(i * dc->s);
    if (k < (long)w0 || k >= (long)w1) continue;
    for (size_t q = 0; q < nh; q++)
      vec[q] = dc->Y[chs[q] * n + (size_t)k];
    if (proj) feat_modal_proj_apply(&mp, vec, 1);
    for (size_t q = 0; q < nh; q++)
      yy += vec[q] * vec[q];
    cnt += nh;
  }
  for (size_t a = 0; a < na; a++)
    pz += P[a] * deconv_b_at(dc, pos[a]);
  if (ssr) *ssr = yy - pz;
  if (m) *m = cnt;
  return yy > 0 ? (yy - pz) / yy : NAN;
}

/* Whether two neighbours of the na axles (grid places pos, loads P) closer than
 * bogie (grid units) carry under DECONV_TRY_LOAD median loads (tmp: room na). */
static bool deconv_any_light(size_t na, const double *pos, const double *P, double bogie, double *tmp) {
  if (na < 3) return false;
  double med = feat_load_median(na, P, tmp);
  for (size_t a = 0; a + 1 < na; a++)
    if (pos[a + 1] - pos[a] < bogie && P[a] + P[a + 1] < DECONV_TRY_LOAD * med) return true;
  return false;
}

/* What deconv_merge_light needs of the deconvolution: the channels, the window, the
 * grid, the axles' least gap and a bogie's length (grid units), the noise scale. */
typedef struct deconv_trial {
  const sw_extractor_t *x;
  const sw_span_model_t *sp;
  const size_t *chs;
  size_t nh, n, w0, w1;
  const deconv_t *dc;
  double gap, bogie, noise;
} deconv_trial_t;

/* The k axles of a trial with one axle fewer (grid places qp, loads qP) refined
 * (deconv_refine) and the squared residual they leave: kept in bp, bP, that residual
 * in *r_best and its rise over ssr in *least, where it rises less than *least.
 * Returns whether kept. line, work: as deconv_merge_light's. */
static bool deconv_try_fewer(const deconv_trial_t *t, size_t k, double *qp, double *qP, double ssr,
                             double *least, double *r_best, double *bp, double *bP, double *line,
                             double *work) {
  deconv_refine(t->dc, k, qp, qP, t->gap, work);
  double r1 = 0;
  (void)deconv_residual(t->x, t->sp, t->chs, t->nh, t->n, t->w0, t->w1, t->dc, k, qp, qP, line, &r1, NULL);
  if (!(r1 - ssr < *least)) return false;
  *least = r1 - ssr, *r_best = r1;
  memcpy(bp, qp, k * sizeof *bp);
  memcpy(bP, qP, k * sizeof *bP);
  return true;
}

/* The na − 1 axles kept by deconv_try_fewer (bp, bP; their residual r_best) in place
 * of the na (pos, P; *ssr). Returns na − 1. */
static size_t deconv_take_fewer(size_t na, double *pos, double *P, const double *bp, const double *bP,
                                double *ssr, double r_best) {
  memcpy(pos, bp, (na - 1) * sizeof *pos);
  memcpy(P, bP, (na - 1) * sizeof *P);
  *ssr = r_best;
  return na - 1;
}

/* Of the na refined axles (grid places pos, loads P; *ssr the squared residual they
 * leave) two neighbours closer than a bogie that carry under DECONV_TRY_LOAD median
 * loads between them are tried as one (at their load-weighted place, all axles
 * refined again): merged where that leaves less than DECONV_SPLIT_Z times the noise
 * more residual, the least first (the inverse of deconv_split_heavy; deconv_merge_split
 * by the loads alone misses what the noise gives a little more: on the preset's 32 m
 * girder a two-car railcar's bogie of 2.6 m at 20 m/s was found as three axles 1.45 m
 * apart, 1.40 and 1.44 median loads a pair, 5.3 and 6.1 times the noise merged; over
 * 96 passages the true pairs with an axle under 0.8 median loads carried 1.71 or
 * more, 19.7 times the noise or more merged). *ssr updated; line (room nh ·
 * (PROJ_MAX_M + 1) and na) and work (deconv_refine's) scratch. Returns the new na. */
static size_t deconv_merge_light(const deconv_trial_t *t, size_t na, double *pos, double *P, double *ssr,
                                 double *line, double *work) {
  double qp[SW_MAX_AXLES], qP[SW_MAX_AXLES], bp[SW_MAX_AXLES], bP[SW_MAX_AXLES];
  while (na >= 3) {
    double med = feat_load_median(na, P, line), least = DECONV_SPLIT_Z * t->noise, r_best = 0;
    size_t best = na;
    for (size_t a = 0; a + 1 < na; a++) {
      if (!(pos[a + 1] - pos[a] < t->bogie) || !(P[a] + P[a + 1] < DECONV_TRY_LOAD * med)) continue;
      size_t k = 0;
      for (size_t e = 0; e < na; e++) {
        if (e == a + 1) continue;
        qp[k] = e == a ? (pos[a] * P[a] + pos[a + 1] * P[a + 1]) / (P[a] + P[a + 1]) : pos[e];
        qP[k++] = e == a ? P[a] + P[a + 1] : P[e];
      }
      if (deconv_try_fewer(t, k, qp, qP, *ssr, &least, &r_best, bp, bP, line, work)) best = a;
    }
    if (best == na) break;
    na = deconv_take_fewer(na, pos, P, bp, bP, ssr, r_best);
  }
  return na;
}

/* Whether three neighbours of the na axles (grid places pos, loads P), each within
 * bogie (grid units) of the next, carry under DECONV_TRIPLE_LOAD median loads between
 * them (tmp: room na). */
static bool deconv_any_light_triple(size_t na, const double *pos, const double *P, double bogie,
                                    double *tmp) {
  if (na < 4) return false;
  double med = feat_load_median(na, P, tmp);
  for (size_t a = 0; a + 2 < na; a++)
    if (pos[a + 1] - pos[a] < bogie && pos[a + 2] - pos[a + 1] < bogie &&
        P[a] + P[a + 1] + P[a + 2] < DECONV_TRIPLE_LOAD * med)
      return true;
  return false;
}

/* Of the na refined axles (grid places pos, loads P; *ssr the squared residual they
 * leave) three neighbours, each within a bogie of the next, that carry under
 * DECONV_TRIPLE_LOAD median loads between them are tried as two: the best pair
 * (deconv_pair_gain, the three out and the others held) scanned every DECONV_SCAN_M
 * from DECONV_MOVE_M before the first to DECONV_MOVE_M after the last, gap to bogie
 * apart, then all axles refined again; merged where that leaves less than
 * DECONV_TRIPLE_Z times the noise more residual, the least first. A bogie's two
 * axles that the noise splits into three (deconv_merge_light tries the three's
 * neighbours as one, which leaves the pair's places to the refinement): see
 * DECONV_TRIPLE_LOAD. *ssr updated; line (room nh · (PROJ_MAX_M + 1) and na) and
 * work (deconv_refine's) scratch. Returns the new na. */
static size_t deconv_merge_triple(const deconv_trial_t *t, size_t na, double *pos, double *P, double *ssr,
                                  double *line, double *work) {
  double qp[SW_MAX_AXLES], qP[SW_MAX_AXLES], bp[SW_MAX_AXLES], bP[SW_MAX_AXLES];
  const deconv_t *dc = t->dc;
  double step = DECONV_SCAN_M / dc->h, move = DECONV_MOVE_M / dc->h;
  while (na >= 4) {
    double med = feat_load_median(na, P, line), least = DECONV_TRIPLE_Z * t->noise, r_best = 0;
    size_t best = na;
    for (size_t a = 0; a + 2 < na; a++) {
      if (!(pos[a + 1] - pos[a] < t->bogie) || !(pos[a + 2] - pos[a + 1] < t->bogie) ||
          !(P[a] + P[a + 1] + P[a + 2] < DECONV_TRIPLE_LOAD * med))
        continue;
      double lo = fmax(a > 0 ? pos[a - 1] + t->gap : -INFINITY, pos[a] - move);
      double hi = fmin(a + 3 < na ? pos[a + 3] - t->gap : INFINITY, pos[a + 2] + move);
      double g = -1, b1 = 0, b2 = 0, L2[2];
      for (double p1 = lo; p1 <= hi; p1 += step)
        for (double p2 = p1 + t->gap; p2 <= hi && p2 - p1 <= t->bogie; p2 += step) {
          double gg = deconv_pair_gain(dc, na, pos, P, a, 3, p1, p2, L2);
          if (gg > g) g = gg, b1 = p1, b2 = p2;
        }
      if (!(g > 0)) continue;
      size_t k = 0;
      for (size_t e = 0; e < na; e++) {
        if (e == a + 1 || e == a + 2) continue;
        qp[k] = e == a ? b1 : pos[e];
        qP[k++] = P[e];
        if (e == a) qp[k] = b2, qP[k++] = P[e];
      }
      if (deconv_try_fewer(t, k, qp, qP, *ssr, &least, &r_best, bp, bP, line, work)) best = a;
    }
    if (best == na) break;
    na = deconv_take_fewer(na, pos, P, bp, bP, ssr, r_best);
  }
  return na;
}

/* The grid of dc for speed v in the direction dir over samples [w0, w1) of span sp:
 * a grid step of about DECONV_STEP_M of travel (whole samples), the kernel over the
 * girder and DECONV_PAD_S either side. False when its influence lines do not fit
 * the extractor's workspace (x->max_samples) at this speed. */
static bool deconv_grid(const sw_extractor_t *x, const sw_span_model_t *sp, int dir, double v, size_t w0,
                        size_t w1, double ext_s, deconv_t *dc) {
  double Ts = 1.0 / x->rate_hz, lo, hi;
  feat_girder_travel(&x->infl[sp->number - 1], sp->span_m, dir, &lo, &hi);
  lo -= x->spread_m, hi += x->spread_m; /* the rail's load spreading (deconv_line_at) */
  memset(dc, 0, sizeof *dc);
  dc->s = (size_t)fmax(1.0, floor(DECONV_STEP_M / (v * Ts) + 0.5));
  dc->h = (double)dc->s * v * Ts;
  double pad = DECONV_PAD_S * v;
  dc->p0 = lo - pad;
  dc->nd = (size_t)ceil((hi + pad + ext_s * v - dc->p0) / dc->h) + 1;
  dc->dyn = ext_s > 0;
  if ((dc->nd - 1) * dc->s + 1 > x->max_samples) return false;
  dc->kb = (long)w0 - (long)((dc->nd - 1) * dc->s);
  dc->J = (size_t)(((long)w1 - dc->kb) / (long)dc->s) + 1;
  return true;
}

/* The room of the scratch line of a deconvolution of grid dc over nh channels: a
 * kernel at every sample, or the modes' strain shapes (deconv_modes, deconv_residual),
 * or with dc->dyn the modes' dynamic parts (deconv_kernels); and the strain on the
 * grid (deconv_normal). */
static size_t deconv_line_room(const deconv_t *dc, size_t nh) {
  size_t nl = (dc->nd - 1) * dc->s + 1, room = nl > nh * (PROJ_MAX_M + 1) ? nl : nh * (PROJ_MAX_M + 1);
  if (dc->dyn) room = nl * (PROJ_MAX_M + 1);
  return room > dc->J + dc->nd ? room : dc->J + dc->nd;
}

/* The low-pass of dc: x->lp and x->yl while that keeps axles axle_min_gap_m apart
 * within twice its band, as the layout fit's (layout_band); above (48 m/s with the
 * defaults), the strain of the channels chs over [w0, w1) and LAYOUT_PAD_S either
 * side low-passed by the narrowest of the fit's low-passes that reaches v /
 * axle_min_gap_m into x->yf, and the modes under it out (deconv_modes). At 80 m/s
 * on the 16 m span of tests/test_unknown_train.c 20 Hz spans 4 m of travel and a
 * bogie's two axles 1.8 m apart blur into one: the freight train's spacings were
 * 0.31-0.58 m over eight seeds (0.23-0.27 m without noise, every wheelbase 0.1 m
 * short), at 67.5 Hz 0.12-0.29 m (0.07 m); the railcar's 0.10-0.25 m, 0.07-0.20 m. */
static sw_status_t deconv_band(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                               size_t w0, size_t w1, double v, deconv_t *dc) {
  int b = feat_fit_band(x, v);
  dc->lp = x->lp;
  dc->Y = x->yl;
  dc->lp_hz = x->opt.lowpass_hz;
  /* x->yl ends LP_AFTER_S after the passage: the kernels with the modes reach further
   * (feat_deconv_axles), their strain is low-passed here */
  if (b < 0 && !dc->dyn) return SW_OK;
  if (b >= 0) {
    dc->lp = x->fit_lp[b];
    dc->lp_hz = x->fit_hz[b];
    dc->cubic = true;
  }
  dc->Y = x->yf;
  return feat_lowpass_yf(ctx, x, dc->lp, chs, nh, n, w0, w1);
}

/* The noise a grid sample and channel of deconvolution dc from the squared residual
 * res over m grid samples and channels: their mean, times the grid samples the
 * low-pass correlates (0 without residual). */
static double deconv_noise(const sw_extractor_t *x, const deconv_t *dc, double res, size_t m) {
  double ell = fmax(1.0, x->rate_hz / (2 * dc->lp_hz) / (double)dc->s);
  return m && res > 0 ? res / (double)m * ell : 0;
}

/* How far past the window [.., w1) of a record of n samples the kernels with the
 * modes in them reach (s): the free vibration a wheel leaves, until it has decayed
 * to DECONV_DYN_DECAY (ζω₁t = −ln of it: 2.3 s for a 10 Hz girder damped 2 %), at
 * most DECONV_DYN_MAX_S; what the record holds after the window (less LAYOUT_PAD_S
 * for the low-pass); 0 (the modes projected out) under DECONV_DYN_MIN_S. */
#define DECONV_DYN_DECAY 0.05
#define DECONV_DYN_MAX_S 5.0
#define DECONV_DYN_MIN_S 1.0
static double deconv_dyn_seconds(const sw_extractor_t *x, const sw_span_model_t *sp, size_t n, size_t w1) {
  if (!sp->n_modes || !(sp->damping_ratio > 0)) return 0;
  double t = fmin(-log(DECONV_DYN_DECAY) / (sp->damping_ratio * sp->omega_rad_s[0]), DECONV_DYN_MAX_S);
  double room = ((double)n - (double)w1) / x->rate_hz - LAYOUT_PAD_S;
  t = fmin(t, room);
  return t >= DECONV_DYN_MIN_S ? t : 0;
}

/* Stage 11, a measured speed: the axles by deconvolution of the quasi-static strain
 * of the healthy channels chs over samples [w0, w1) at speed v, direction dir: their
 * number (*np; 0 when none, or the girder does not fit the workspace), passage times
 * at the entry bearing (peak_t), loads (load, kN) and, when ssr is not NULL, the
 * share of the strain they leave unexplained (*ssr, deconv_residual; NAN without
 * axles); with polish their places are polished last (deconv_polish). With dyn the
 * kernels hold the response of the modes under the low-pass instead of having them
 * projected out (deconv_kernels) and reach deconv_dyn_seconds past w1: taking the
 * modes out at every instant also takes out most of the quasi-static strain (a
 * wheel's bending of the girder is mostly its first mode's shape) and with it the
 * best part of what places the axles. On the 16 m span of tests/test_unknown_train.c
 * at 80 m/s, where the girder's dynamic strain is half the strain (1.7 of 3.5 µε rms
 * for the railcar), over 32 seeds: the worst spacing 0.22 -> 0.18 m (freight) and
 * 0.25 -> 0.16 m (railcar), their rms 0.062 -> 0.044 m and 0.069 -> 0.042 m, the
 * speed's rms 0.12 -> 0.03 % and 0.32 -> 0.10 %. It costs: the kernels are seconds
 * long, the bands of the normal equations wider (on bench_assess's freight train it
 * made the passage 3.5 times a known train's, not under twice); so only where the
 * lags leave the speed uncertain (feat_lags_uncertain: short spans, high speeds),
 * where the records are short. */
static sw_status_t deconv_axles(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                double v, bool dyn, bool polish, size_t *np, double *peak_t, double *load,
                                double *tu, double *ssr) {
  *np = 0;
  if (ssr) *ssr = NAN;
  double ext = dyn ? deconv_dyn_seconds(x, sp, n, w1) : 0;
  w1 += (size_t)(ext * x->rate_hz);
  deconv_t dc;
  if (!deconv_grid(x, sp, dir, v, w0, w1, ext, &dc)) return SW_OK;
  sw_status_t sb = deconv_band(ctx, x, chs, nh, n, w0, w1, v, &dc);
  if (sb != SW_OK) return sb;
  size_t nline = deconv_line_room(&dc, nh);
  size_t nw = nh * dc.nd + nline + dc.nd + 2 * dc.J + DECONV_MAX_ACTIVE * (DECONV_MAX_ACTIVE + 3);
  double *c = sw_calloc(ctx, nw, sizeof *c);
  size_t *act = sw_calloc(ctx, DECONV_MAX_ACTIVE, sizeof *act);
  bool *in = sw_calloc(ctx, dc.J, sizeof *in);
  if (!c || !act || !in) {
    free(c);
    free(act);
    free(in);
    return SW_ENOMEM;
  }
  double *line = c + nh * dc.nd, *w = line + nline;
  dc.R = w + dc.J;
  dc.b = dc.R + dc.nd;
  double *qa = dc.b + dc.J, *work = qa + DECONV_MAX_ACTIVE;
  sw_status_t st = deconv_kernels(ctx, x, sp, chs, nh, dir, v, &dc, c, line);
  if (st == SW_OK) st = deconv_normal(ctx, x, chs, nh, n, w0, w1, c, &dc, line, NULL);
  if (st == SW_OK) {
    double bmax = 0;
    for (size_t j = 0; j < dc.J; j++)
      bmax = fmax(bmax, dc.b[j]);
    double gap = x->opt.axle_min_gap_m / dc.h, bogie = x->opt.bogie_max_m / dc.h;
    size_t r = (size_t)fmax(1.0, floor(0.5 * gap));
    size_t na = deconv_nnls(&dc, r, DECONV_TOL * bmax * bmax / dc.R[0], act, qa, w, in, work);
    double pos[SW_MAX_AXLES];
    *np = deconv_cluster(na, act, qa, gap, bogie, pos, load, line);
    if (*np) {
      deconv_refine(&dc, *np, pos, load, gap, work);
      size_t nm = deconv_merge_split(*np, pos, load, bogie, line);
      if (nm < *np) deconv_refine(&dc, nm, pos, load, gap, work);
      *np = nm;
      /* the residual a grid sample and channel, times the grid samples the low-pass
       * correlates: the noise scale of what an axle takes off the residual */
      double res = 0, share = NAN, noise = 0;
      size_t mres = 0, ns = *np;
      bool heavy = deconv_any_heavy(ns, load, line), light = deconv_any_light(ns, pos, load, bogie, line),
           triple = deconv_any_light_triple(ns, pos, load, bogie, line);
      if (heavy || light || triple) {
        share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, &res, &mres);
        noise = deconv_noise(x, &dc, res, mres);
      }
      size_t s2 = heavy && noise > 0 ? deconv_split_heavy(&dc, ns, pos, load, gap, bogie, noise, line) : ns;
      if (s2 > ns) {
        deconv_refine(&dc, s2, pos, load, gap, work);
        ns = s2;
        share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, &res, NULL);
      }
      deconv_trial_t tr = {x, sp, chs, nh, n, w0, w1, &dc, gap, bogie, noise};
      if (noise > 0 && deconv_any_light_triple(ns, pos, load, bogie, line)) {
        size_t s4 = deconv_merge_triple(&tr, ns, pos, load, &res, line, work);
        if (s4 < ns) share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, s4, pos, load, line, NULL, NULL);
        ns = s4;
      }
      if (noise > 0 && deconv_any_light(ns, pos, load, bogie, line)) {
        size_t s3 = deconv_merge_light(&tr, ns, pos, load, &res, line, work);
        if (s3 < ns) share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, s3, pos, load, line, NULL, NULL);
        ns = s3;
      }
      if (polish) {
        deconv_polish(&dc, ns, pos, load, gap, work);
        share = NAN;
      }
      if (polish && tu) {
        double r2 = 0;
        size_t m2 = 0;
        deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, &r2, &m2);
        deconv_spacing_u(&dc, ns, pos, load, deconv_noise(x, &dc, r2, m2), work, tu);
      }
      if (ssr && isnan(share))
        share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, NULL, NULL);
      *np = ns;
      if (ssr) *ssr = share;
    }
    double dtau = (double)dc.s / x->rate_hz, tau0 = (double)dc.kb / x->rate_hz - dc.p0 / v;
    for (size_t a = 0; a < *np; a++) {
      peak_t[a] = tau0 + pos[a] * dtau;
      if (tu) tu[a] *= dtau;
    }
  }
  free(c);
  free(act);
  free(in);
  return st;
}

/* Stage 11's axles at speed v (deconv_axles, above): their number *np, entry times
 * peak_t and loads (kN), their places polished (deconv_polish), and the standard
 * uncertainty of each one's time from the one before (tu, s; deconv_spacing_u; NAN
 * for the first). */
sw_status_t feat_deconv_axles(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t w0, size_t w1, int dir, double v, bool dyn,
                              size_t *np, double *peak_t, double *load, double *tu) {
  return deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, dir, v, dyn, true, np, peak_t, load, tu, NULL);
}

/* The deconvolution's own speed, for a train in no library whose lags leave the
 * speed uncertain by more than DECONV_SPEED_REL (the lags' u): on a short span at
 * high speed the lags are few samples and the girder's first mode, near resonance,
 * is in them (the railcar of tests/test_unknown_train.c at 80 m/s: pairs from 63 to
 * 114 m/s without noise, combined 6 % low), while the deconvolution takes that mode
 * out of the strain and its kernels. Its residual share (deconv_axles) is scanned at
 * 2 DECONV_SPEED_N + 1 speeds over ±3u (within DECONV_SPEED_MIN and DECONV_SPEED_MAX
 * of the lags' speed), then at 2 ⌊DECONV_SPEED_N / 2⌋ + 1 speeds over a step of that
 * scan either side of the parabola through the best and its neighbours; the speed is
 * the vertex of the least-squares parabola through the points within a step of the
 * first vertex. Where the pairs' spread puts the modes in the kernels the first scan
 * is without them and the last parabola through the second scan's points alone: the
 * first scan only finds where the least is, and the kernels with the modes cost
 * several times as much (seconds long, their normal equations' band full); the
 * second scan, with them, places it. Its uncertainty (deconv_speed_u): the
 * residual's rise, u² = r_min / (m_eff c) for r(v) ≈ r_min + c (v − v̂)², m_eff the
 * independent samples of the strain (two per period of the low-pass, every
 * channel), and in quadrature the fit's own bias
 * taken as uniform within ±DECONV_SPEED_BIAS: without noise on that span it was
 * +0.2 % at 20 m/s, +0.15 to +0.4 % at 40 m/s and 0 to +0.6 % at 80 m/s (+0.3 to
 * +0.4 % with the wider low-pass there, deconv_band; the residual's rise alone gave
 * 0.07 m/s at 80 m/s where the error was 0.43). Those biases were the rail's load
 * spreading at the girder's ends, which the kernels lacked (deconv_line_at): with it
 * and the modes in the kernels (feat_deconv_axles) the fit is within ±0.03 % there
 * without noise, and ±0.2 % is kept (over 32 seeds at 80 m/s the errors were within
 * 0.39 u for the freight train and 0.63 u for the railcar). The
 * threshold: lags less certain than that bias, by their u (combine_pair_speeds) or by
 * the pairs' spread alone (u_pairs, which also puts the modes in the kernels). The
 * search costs 10 deconvolutions, 3 of them with the modes (8 where the lags' u
 * alone asks for it: DECONV_SPEED_N_U); on the preset's 32 m girder the railcars'
 * lags' u is over 0.5 % on nearly every passage (by the pairs' spread on a third):
 * the lags alone were 0.6 % off rms there, 11 of 1280 passages at 20 and 40 m/s beyond 2 % (up to 3.15 %),
 * the search's speed 0.2 % rms (bench_assess's freight train at 40 m/s: not
 * searched). */
#define DECONV_SPEED_REL 0.005
/* fewer pairs than this say too little of the lags' error by their scatter: the
 * freight train of tests/test_unknown_train.c at 80 m/s, three pairs, was -0.8 to
 * -1.3 % off with u 0.4-0.5 % on three of eight seeds (the fit: -0.2 to +0.6 %) */
#define DECONV_SPEED_PAIRS 4
/* ... and lags of fewer pairs than this that neither asks to be searched are probed
 * (deconv_probe_speed; searched as where their u asks for it when the probe finds no
 * speed within its step): a spread of so few pairs, which share their sections, says
 * little of their error. On the test span (seven sections, 5 or 6 pairs) the
 * railcar's lags were 0.6 % off for u 0.50 % at 40 m/s and 0.98 % off for u 0.22 %
 * at 20 m/s, one passage each of 64 (seeds 200-231 both ways), the spacings 0.214
 * and 0.201 m; probed, over 64 seeds at 10, 20 and 40 m/s both trains' worst spacing
 * 0.153 m (at 80 m/s, searched before, 0.186 m), the railcar's rms at 10-20 m/s
 * 0.024-0.036 m from 0.030-0.047 m. */
#define DECONV_SPEED_FEW 8
/* the probe's step either way of the lags' speed (deconv_probe_speed) */
#define DECONV_PROBE_REL 0.01
#define DECONV_SPEED_BIAS 0.002
#define DECONV_SPEED_MIN 0.02
#define DECONV_SPEED_MAX 0.10
/* Over 768 passages of tests/test_unknown_train.c's span at 40 and 80 m/s (both
 * trains, seeds 100-131, 200-231, 300-363 and 400-463, both ways) and 256 of the
 * railcars on the preset's girder (20 and 40 m/s, seeds 500-531) three (7 + 3
 * deconvolutions) did as well as four (9 + 5, all with the modes before the first
 * scan went without them): the speeds' rms 0.082 and 0.203 % either way, the
 * spacings' rms the same to 0.001 m, the same axle counts and vehicles; beyond 0.2 m
 * on the span at 80 m/s three freight passages of 192 with three (0.21-0.26 m: one
 * 0.14 m with four, its speed 0.02 % apart, a wagon's four axles 0.15-0.2 m back
 * together), two with four (0.20-0.21 m), none since the axles are polished at the
 * end (deconv_polish: the worst 0.14 m). The railcar's passage at 40 m/s on the span (bench_assess): 1.5
 * times a known train's; 2.2 with the first scan with the modes, 3.1 with four, 9.7 before the normal
 * equations' correlations were by FFT (deconv_normal). Two (5 + 3) had the speed
 * 0.63 % off and a spacing 0.26 m off at 80 m/s. */
#define DECONV_SPEED_N 3
/* ... and where the lags' u alone asks for it (the pairs' spread within
 * DECONV_SPEED_REL: the modes stay out of the kernels): the first scan at five speeds
 * over ±3 u, the second at three, 8 deconvolutions instead of 14. On 256 railcar
 * passages of the 32 m girder (seeds 500-531 both ways, 20 and 40 m/s) the speeds'
 * rms and worst were the same within 0.01 % as with the 14, the extra cost of a
 * passage 0.6 as much. Three speeds and the vertex (4) cost 0.36 as much, the same on
 * those 256, but over 1280 one passage of the RC3 at 20 m/s went from the lags' +0.06
 * % to -1.03 % (the residual is no parabola over ±3 u). */
#define DECONV_SPEED_N_U 2
/* a first scan whose least residual is at one of its ends goes on that way, a step at
 * a time, up to this many more steps (the railcar of tests/test_unknown_long.c at 40
 * m/s, seed 500 down: the lags 3.15 % off, u 0.75 %, the scan ±2.25 %) */
#define DECONV_SPEED_MORE 4
#define DECONV_SPEED_PTS (3 * DECONV_SPEED_N + 2 + DECONV_SPEED_MORE)

/* Whether the pairs' spread leaves the speed uncertain (see above): the
 * deconvolution's own speed is searched, and its kernels hold the modes
 * (feat_deconv_axles). A lags' u over DECONV_SPEED_REL alone has the speed searched
 * without the modes (feat_deconv_speed). */
bool feat_lags_uncertain(const lag_result_t *lag) {
  return lag->ok && (lag->u_pairs > DECONV_SPEED_REL * lag->v || lag->n_pairs < DECONV_SPEED_PAIRS);
}

/* The vertex of the least-squares parabola through the n points (vs[i], rs[i]) with
 * |vs[i] − vc| ≤ hw (NAN residuals left out); *c its curvature, *rmin its least
 * value. NAN when fewer than three points or no minimum inside ±hw. */
static double parabola_vertex(const double *vs, const double *rs, size_t n, double vc, double hw, double *c,
                              double *rmin) {
  double S[5] = {0}, T[3] = {0};
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    double d = (vs[i] - vc) / hw;
    if (!isfinite(rs[i]) || fabs(d) > 1 + 1e-9) continue;
    double p = 1;
    for (size_t k = 0; k < 5; k++) {
      S[k] += p;
      if (k < 3) T[k] += p * rs[i];
      p *= d;
    }
    m++;
  }
  if (m < 3) return NAN;
  /* the normal equations of r = a + b d + e d², by Cramer's rule */
  double A[9] = {S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]};
  double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
               A[2] * (A[3] * A[7] - A[4] * A[6]);
  if (!(fabs(det) > 0)) return NAN;
  double co[3];
  for (size_t j = 0; j < 3; j++) {
    double B[9];
    memcpy(B, A, sizeof B);
    for (size_t i = 0; i < 3; i++)
      B[3 * i + j] = T[i];
    co[j] = (B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
             B[2] * (B[3] * B[7] - B[4] * B[6])) /
            det;
  }
  if (!(co[2] > 0)) return NAN;
  double dv = -co[1] / (2 * co[2]);
  if (fabs(dv) > 1) return NAN;
  *c = co[2] / (hw * hw);
  *rmin = co[0] + co[1] * dv + co[2] * dv * dv;
  return vc + dv * hw;
}

/* The speed's uncertainty (m/s) from a residual share r(v) ≈ rmin + (c / h2) (v −
 * v̂)² over samples [w0, w1) of nh channels, v̂ = v (the search's, above): the
 * residual's rise with m_eff independent samples, and DECONV_SPEED_BIAS as uniform.
 * The curvature in two parts, c per step² and h2 the step² (1 where c is per
 * (m/s)²), as the search and the probe each have it. */
static double deconv_speed_u(const sw_extractor_t *x, size_t nh, size_t w0, size_t w1, double v, double rmin,
                             double c, double h2) {
  double m_eff = (double)nh * (double)(w1 - w0) / x->rate_hz * 2 * x->opt.lowpass_hz;
  double bias = DECONV_SPEED_BIAS * v / sqrt(3.0);
  return sqrt(rmin / (m_eff * c / h2) + bias * bias);
}

/* The residual share of the axles feat_deconv_axles finds at speed v (with the modes
 * in the kernels when dyn) into *r: NAN with fewer than two. */
static sw_status_t deconv_share_at(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                   const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                   double v, bool dyn, double *r) {
  size_t na;
  double t[SW_MAX_AXLES], P[SW_MAX_AXLES];
  sw_status_t st = deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, dir, v, dyn, false, &na, t, P, NULL, r);
  if (na < 2) *r = NAN;
  return st;
}

/* The residual share (deconv_residual) at speed v of the na axles held at the times
 * tc (s) at which they pass the travel p_c past the entry bearing, their loads by
 * least squares (deconv_loads): the kernels at v, b only about the axles. NAN into
 * *share when the grid does not fit or the loads are singular. */
static sw_status_t deconv_held_share(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                     const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                     double v, size_t na, const double *tc, double p_c, double *share) {
  *share = NAN;
  deconv_t dc;
  if (!deconv_grid(x, sp, dir, v, w0, w1, 0, &dc)) return SW_OK;
  sw_status_t st = deconv_band(ctx, x, chs, nh, n, w0, w1, v, &dc);
  if (st != SW_OK) return st;
  size_t nline = deconv_line_room(&dc, nh);
  double *c = sw_calloc(ctx, nh * dc.nd + nline + dc.nd + dc.J + na * na + na, sizeof *c);
  bool *need = sw_calloc(ctx, dc.J, sizeof *need);
  if (!c || !need) {
    free(c);
    free(need);
    return SW_ENOMEM;
  }
  double *line = c + nh * dc.nd, *M;
  dc.R = line + nline;
  dc.b = dc.R + dc.nd;
  M = dc.b + dc.J;
  st = deconv_kernels(ctx, x, sp, chs, nh, dir, v, &dc, c, line);
  if (st == SW_OK) {
    double dtau = (double)dc.s / x->rate_hz, tau0 = (double)dc.kb / x->rate_hz - dc.p0 / v;
    double pos[SW_MAX_AXLES], P[SW_MAX_AXLES];
    for (size_t a = 0; a < na; a++) {
      pos[a] = (tc[a] - p_c / v - tau0) / dtau;
      for (long j = (long)floor(pos[a]) - 1; j <= (long)floor(pos[a]) + 2; j++)
        if (j >= 0 && j < (long)dc.J) need[j] = true;
    }
    st = deconv_normal(ctx, x, chs, nh, n, w0, w1, c, &dc, line, need);
    if (st == SW_OK && deconv_loads(&dc, na, pos, P, M))
      *share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, na, pos, P, line, NULL, NULL);
  }
  free(c);
  free(need);
  return st;
}

/* The probe of the lags' speed lag->v of few pairs (DECONV_SPEED_FEW): the axles
 * deconvolved at it (feat_deconv_axles; their entry times t_v and loads P_v, *np_v of
 * them), then held at the times they pass the gauges' mean place while the speed is
 * DECONV_PROBE_REL off either way, their loads solved again (deconv_held_share):
 * the vertex of the parabola through the three residual shares is the speed. The
 * held axles' residual has the slope in the speed that the residual with the axles
 * refined has (they are at its least at lag->v), and a little more curvature. On the
 * test span (seven sections, 5 or 6 pairs; 318 passages of both trains at 10-40 m/s,
 * seeds 100-131 and 200-231 both ways) the lags were 0.25-0.99 % off on 84, and the
 * vertex was 0.09 % rms off their true error (-0.28 to +0.37 %). The axles' entry
 * times are moved to the speed (their times at the gauges' mean place held), their
 * loads and spacings in time kept: the spacings' worst and rms over those passages
 * were as with the full search and a deconvolution at its speed (rms 0.024-0.040 m
 * both), at the cost of one deconvolution and two held residuals, not nine. The
 * uncertainty: as the search's (feat_deconv_speed), from the parabola's curvature and
 * DECONV_SPEED_BIAS. Where the vertex is not within DECONV_PROBE_REL (or there is no
 * minimum), *np_v is 0 and the speed is searched. */
static sw_status_t deconv_probe_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                      const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1,
                                      lag_result_t *lag, size_t *np_v, double *t_v, double *P_v,
                                      double *u_v) {
  size_t na = 0;
  sw_status_t st =
      feat_deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, lag->v, false, &na, t_v, P_v, u_v);
  if (st != SW_OK || na < 2) {
    *np_v = na;
    return st;
  }
  double p_c = 0, tc[SW_MAX_AXLES], r[3], v0 = lag->v, h = DECONV_PROBE_REL * v0;
  for (size_t q = 0; q < nh; q++) {
    double xg = sp->sensors[x->ch_sensor[chs[q]]]->x_m;
    p_c += (lag->dir > 0 ? xg : sp->span_m - xg) / (double)nh;
  }
  for (size_t a = 0; a < na; a++)
    tc[a] = t_v[a] + p_c / v0;
  for (int k = -1; k <= 1; k++) {
    st = deconv_held_share(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, v0 + k * h, na, tc, p_c, &r[k + 1]);
    if (st != SW_OK) return st;
  }
  /* r(v0 + k h) = r0 + b k + c2 k² */
  double b = 0.5 * (r[2] - r[0]), c2 = 0.5 * (r[0] + r[2]) - r[1], k_min = c2 > 0 ? -b / (2 * c2) : NAN;
  double rmin = c2 > 0 ? r[1] - b * b / (4 * c2) : NAN;
  if (!isfinite(k_min) || fabs(k_min) > 1 || !(rmin > 0)) {
    *np_v = 0;
    return SW_OK;
  }
  double v1 = v0 + k_min * h;
  for (size_t a = 0; a < na; a++)
    t_v[a] = tc[a] - p_c / v1;
  *np_v = na;
  lag->v = v1;
  lag->u = deconv_speed_u(x, nh, w0, w1, v1, rmin, c2, h * h);
  lag->fit = true;
  return SW_OK;
}

static sw_status_t deconv_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, bool dyn,
                                lag_result_t *lag, size_t *np_v, double *t_v, double *P_v, double *u_v) {
  *np_v = 0;
  if (!lag->ok) return SW_OK;
  bool uncertain = feat_lags_uncertain(lag);
  if (!uncertain && !(lag->u > DECONV_SPEED_REL * lag->v)) {
    if (!(lag->n_pairs < DECONV_SPEED_FEW)) return SW_OK;
    sw_status_t st = deconv_probe_speed(ctx, x, sp, chs, nh, n, w0, w1, lag, np_v, t_v, P_v, u_v);
    if (st != SW_OK || *np_v) return st;
  }
  double vs[DECONV_SPEED_PTS], rs[DECONV_SPEED_PTS];
  size_t m = 0;
  /* the scan's width from the pairs' spread where that asked for the search (as it was
   * tuned on the short span), else from the lags' u */
  double u_scan = uncertain ? lag->u_pairs : lag->u;
  double hw = fmin(fmax(3 * u_scan / lag->v, DECONV_SPEED_MIN), DECONV_SPEED_MAX) * lag->v;
  int nn = uncertain ? DECONV_SPEED_N : DECONV_SPEED_N_U;
  double step = hw / nn;
  size_t best = 0;
  /* the first scan without the modes in the kernels (see above) */
  for (int k = -nn; k <= nn; k++, m++) {
    vs[m] = lag->v + (double)k * step;
    sw_status_t st = deconv_share_at(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, vs[m], false, &rs[m]);
    if (st != SW_OK) return st;
    if (isfinite(rs[m]) && !(rs[m] >= rs[best])) best = m;
  }
  double lo = vs[0], hi = vs[m - 1];
  for (size_t e = 0; e < DECONV_SPEED_MORE && isfinite(rs[best]) && (vs[best] == lo || vs[best] == hi); e++) {
    /* the least at an end of what was scanned: one step further that way */
    vs[m] = vs[best] == lo ? (lo -= step) : (hi += step);
    sw_status_t st = deconv_share_at(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, vs[m], false, &rs[m]);
    if (st != SW_OK) return st;
    bool lower = isfinite(rs[m]) && rs[m] < rs[best];
    if (lower) best = m;
    m++;
    if (!lower) break;
  }
  if (!isfinite(rs[best])) return SW_OK;
  double c, rmin, v1 = parabola_vertex(vs, rs, m, vs[best], step, &c, &rmin);
  bool v1_ok = isfinite(v1);
  if (!v1_ok) v1 = vs[best];
  size_t m0 = dyn ? m : 0; /* the second scan's own points where it has the modes */
  for (int k = -nn / 2; k <= nn / 2; k++, m++) {
    vs[m] = v1 + (double)k * (2 * step / nn);
    sw_status_t st = deconv_share_at(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, vs[m], dyn, &rs[m]);
    if (st != SW_OK) return st;
  }
  /* the residual is rough at the scale of the second scan's steps (the axles move in
   * steps of DECONV_FINE_M) and may show it no minimum: then the first scan's vertex
   * and curvature (parabola_vertex leaves c and rmin alone when it finds none); at 80
   * m/s on the test span one of eight seeds of the freight train, whose lags' speed
   * was 1.0 % off for u 0.5 % */
  double v2 = parabola_vertex(vs + m0, rs + m0, m - m0, v1, step, &c, &rmin);
  if (!isfinite(v2) && v1_ok) v2 = v1;
  if (!isfinite(v2) || !(rmin > 0)) return SW_OK;
  lag->v = v2;
  lag->u = deconv_speed_u(x, nh, w0, w1, v2, rmin, c, 1);
  lag->fit = true;
  return SW_OK;
}

/* The lags' speed lag->v and its uncertainty lag->u refined by the deconvolution
 * (see above) over samples [w0, w1) of the channels chs, lag->fit set; left alone
 * when the lags are precise enough (and at least DECONV_SPEED_FEW pairs) or the
 * residual shows no minimum. The search's deconvolutions low-pass the same strain
 * at every speed (deconv_band): it is filtered once (x->yf_is; a third of the
 * deconvolution's filtering with the modes in the kernels, where the window runs
 * seconds past the train). */
sw_status_t feat_deconv_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t w0, size_t w1, bool dyn, lag_result_t *lag,
                              size_t *np_v, double *t_v, double *P_v, double *u_v) {
  x->yf_is.keep = true;
  x->yf_is.valid = false;
  sw_status_t st = deconv_speed(ctx, x, sp, chs, nh, n, w0, w1, dyn, lag, np_v, t_v, P_v, u_v);
  x->yf_is.keep = x->yf_is.valid = false;
  return st;
}
