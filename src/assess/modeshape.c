/* The period's first strain mode from all its passages (sw_assess.h, "the period's
 * first strain mode"): each passage's stored free vibration turned back into complex
 * amplitudes, one real shape fitted to all of them by weighted rank-1 least squares,
 * its covariance from the Fisher information with the passages' own amplitudes
 * eliminated; β from two such shapes, and the Cramér–Rao bound the README's figure
 * draws. */
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"
#include "sw_signal.h"

/* the alternating least squares stops when no entry of the unit shape moves more */
#define ALS_TOL 1e-13
#define ALS_MAX_ITER 2000
/* a channel whose phase is this near quadrature to the passage's reference carries
 * no recoverable amplitude in the stored projection: missing */
#define QUADRATURE_COS 1e-6
/* the f1 outlier test's robust standard deviation is at least this share of the median */
#define F1_SIGMA_FLOOR 0.002
/* the covariance is the passages' jackknife from this many passages on, the
 * white-noise model's below */
#define JACKKNIFE_MIN_PASSAGES 10
/* a passage's noise is at least this share of its amplitude (noise-free records) */
#define NOISE_FLOOR 1e-9

void sw_modeshape_options_default(sw_modeshape_options_t *o) {
  o->free_s = 4.0;
  o->f1_outlier_mad = 5.0;
}

void sw_modeshape_free(sw_modeshape_t *m) {
  if (!m) return;
  free(m->phi);
  free(m->cov);
  memset(m, 0, sizeof *m);
}

double sw_free_energy(double f_hz, double zeta, double rate_hz, double T_s) {
  double a = zeta * 2 * SW_PI * f_hz;
  if (!(a > 0) || !(T_s > 0) || !(rate_hz > 0)) return NAN;
  return rate_hz * -expm1(-2 * a * T_s) / (4 * a);
}

double sw_modeshape_ratio_bound(double r, double S) { return S > 0 ? (1 + r * r) / S : INFINITY; }

double sw_beta_sigma_bound(double r_h, double r_d, double S_h, double S_d) {
  double vh = sw_modeshape_ratio_bound(r_h, S_h), vd = sw_modeshape_ratio_bound(r_d, S_d);
  return 100 * sqrt(vd / (r_h * r_h) + r_d * r_d * vh / (r_h * r_h * r_h * r_h));
}

double sw_normal_quantile(double p) {
  if (!(p > 0 && p < 1)) return NAN;
  double lo = -40, hi = 40;
  for (int i = 0; i < 200 && hi - lo > 0; i++) {
    double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    if (0.5 * erfc(-mid / sqrt(2.0)) < p)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double sw_student_quantile(double p, double nu) {
  double z = sw_normal_quantile(p);
  if (!isfinite(z) || !(nu >= 1)) return NAN;
  if (isinf(nu)) return z;
  /* Cornish–Fisher expansion of t in 1/ν about the normal quantile (Abramowitz and
   * Stegun 26.7.5) */
  double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
  double g1 = (z3 + z) / 4, g2 = (5 * z5 + 16 * z3 + 3 * z) / 96;
  double g3 = (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / 384;
  double g4 = (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / 92160;
  return z + g1 / nu + g2 / (nu * nu) + g3 / (nu * nu * nu) + g4 / (nu * nu * nu * nu);
}

double sw_mac(const double *a, const double *b, size_t n) {
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(a[i]) || !isfinite(b[i])) continue;
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : NAN;
}

bool sw_modeshape_ratio(const sw_modeshape_t *m, size_t j, size_t b, double *r, double *var) {
  *r = *var = NAN;
  if (!m->phi || j >= m->n_sensors || b >= m->n_sensors) return false;
  size_t n = m->n_sensors;
  double pj = m->phi[j], pb = m->phi[b];
  if (!isfinite(pj) || !isfinite(pb) || pb == 0) return false;
  *r = pj / pb;
  /* var(φ_j/φ_b) ≈ (C_jj − 2 r C_jb + r² C_bb) / φ_b² */
  double v = (m->cov[j * n + j] - 2 * *r * m->cov[j * n + b] + *r * *r * m->cov[b * n + b]) / (pb * pb);
  *var = isfinite(v) ? fmax(v, 0.0) : NAN;
  return true;
}

bool sw_modeshape_beta(const sw_modeshape_t *h, const sw_modeshape_t *d, size_t j, size_t b, double *beta_pct,
                       double *sigma_pct, double *dof) {
  double rh, vh, rd, vd;
  *beta_pct = *sigma_pct = NAN;
  if (dof) *dof = NAN;
  if (!sw_modeshape_ratio(h, j, b, &rh, &vh) || !sw_modeshape_ratio(d, j, b, &rd, &vd) || rh == 0)
    return false;
  *beta_pct = 100 * (rd / rh - 1);
  /* β = 100 (r_d / r_h − 1): σβ² = 100² (var r_d / r_h² + r_d² var r_h / r_h⁴) */
  double td = vd / (rh * rh), th = rd * rd * vh / (rh * rh * rh * rh), s = td + th;
  *sigma_pct = isfinite(s) ? 100 * sqrt(s) : NAN;
  /* Welch–Satterthwaite: (Σ t)² / Σ t²/ν */
  double den = (td > 0 ? td * td / d->cov_dof : 0) + (th > 0 ? th * th / h->cov_dof : 0);
  if (dof) *dof = den > 0 ? s * s / den : INFINITY;
  return true;
}

/* The fit's data: P passages × C sensors (compact: the sensors some passage has),
 * complex amplitudes, a mask and the passages' weights. */
typedef struct ms_data {
  size_t P, C;
  double *re, *im; /* P × C */
  bool *have;      /* P × C */
  double *w;       /* P */
  double *ure, *uim;
} ms_data_t;

/* Passage p's complex amplitudes Z_c = (mode_amp_c / cos(φ_c − φ_ref)) e^{iφ_c}, φ_ref
 * the phase of its largest mode_amp (the projection's reference, whose amp is its R),
 * into row q; its weight E_p / σ_p². false when the passage carries no usable decay. */
static bool passage_row(const sw_passage_features_t *p, const sw_modeshape_options_t *o, size_t C, double *re,
                        double *im, bool *have, double *w) {
  size_t ref = SIZE_MAX;
  double a2 = 0;
  for (size_t c = 0; c < C; c++) {
    have[c] = false;
    re[c] = im[c] = 0;
    double a = p->sensor[c].mode_amp;
    if (p->sensor[c].faulty || !isfinite(a) || !isfinite(p->sensor[c].mode_phase_rad)) continue;
    a2 += a * a;
    if (ref == SIZE_MAX || a > p->sensor[ref].mode_amp) ref = c;
  }
  if (ref == SIZE_MAX || !(a2 > 0) || !isfinite(p->f1_hz) || !isfinite(p->damping_ratio) ||
      isnan(p->free_snr_db) || p->free_snr_db == -INFINITY)
    return false;
  /* the passage's residual RMS from its SNR, which the extractor took as √Σ amp² / RMS */
  double sigma = sqrt(a2) / pow(10.0, p->free_snr_db / 20);
  sigma = fmax(isfinite(sigma) ? sigma : 0, NOISE_FLOOR * sqrt(a2));
  double E = sw_free_energy(p->f1_hz, p->damping_ratio, 1.0, o->free_s);
  if (!(E > 0)) return false;
  *w = E / (sigma * sigma);
  double phr = p->sensor[ref].mode_phase_rad;
  size_t k = 0;
  for (size_t c = 0; c < C; c++) {
    double a = p->sensor[c].mode_amp, ph = p->sensor[c].mode_phase_rad;
    if (p->sensor[c].faulty || !isfinite(a) || !isfinite(ph)) continue;
    double cs = cos(ph - phr);
    if (fabs(cs) < QUADRATURE_COS) continue;
    double R = a / cs;
    re[c] = R * cos(ph);
    im[c] = R * sin(ph);
    have[c] = true;
    k++;
  }
  return k >= 2;
}

/* The leading eigenvector of Σ_p w_p Re(Z_p Z_pᴴ) (missing entries zero) into phi:
 * the start of the alternating least squares. */
static sw_status_t start_shape(sw_ctx_t *ctx, const ms_data_t *D, double *phi) {
  size_t C = D->C;
  double *M = sw_calloc(ctx, C * C, sizeof *M), *ev = sw_calloc(ctx, C, sizeof *ev);
  double *Z = sw_calloc(ctx, C, sizeof *Z);
  lapack_int *isuppz = sw_calloc(ctx, 2 * C, sizeof *isuppz);
  sw_status_t st = M && ev && Z && isuppz ? SW_OK : SW_ENOMEM;
  for (size_t p = 0; st == SW_OK && p < D->P; p++) {
    const double *re = D->re + p * C, *im = D->im + p * C;
    for (size_t c = 0; c < C; c++)
      for (size_t d = c; d < C; d++)
        M[c * C + d] += D->w[p] * (re[c] * re[d] + im[c] * im[d]);
  }
  lapack_int m = 0;
  if (st == SW_OK) {
    lapack_int info = LAPACKE_dsyevr(LAPACK_ROW_MAJOR, 'V', 'I', 'L', (lapack_int)C, M, (lapack_int)C, 0, 0,
                                     (lapack_int)C, (lapack_int)C, 0, &m, ev, Z, 1, isuppz);
    if (info != 0 || m != 1)
      st = sw_fail(ctx, SW_ENUMERIC,
                   "period strain mode: the eigenproblem of the start failed (LAPACK info %d)", (int)info);
  }
  if (st == SW_OK) memcpy(phi, Z, C * sizeof *phi);
  free(M);
  free(ev);
  free(Z);
  free(isuppz);
  return st;
}

/* Alternating least squares from phi (unit norm on return, its largest entry
 * positive): the u_p for the shape, then the shape for the u_p. */
static unsigned als(const ms_data_t *D, double *phi, double *next) {
  size_t P = D->P, C = D->C;
  unsigned it = 0;
  for (; it < ALS_MAX_ITER; it++) {
    for (size_t p = 0; p < P; p++) {
      double den = 0, nr = 0, ni = 0;
      for (size_t c = 0; c < C; c++) {
        if (!D->have[p * C + c]) continue;
        den += phi[c] * phi[c];
        nr += phi[c] * D->re[p * C + c];
        ni += phi[c] * D->im[p * C + c];
      }
      D->ure[p] = den > 0 ? nr / den : 0;
      D->uim[p] = den > 0 ? ni / den : 0;
    }
    double norm = 0;
    for (size_t c = 0; c < C; c++) {
      double num = 0, den = 0;
      for (size_t p = 0; p < P; p++) {
        if (!D->have[p * C + c]) continue;
        num += D->w[p] * (D->ure[p] * D->re[p * C + c] + D->uim[p] * D->im[p * C + c]);
        den += D->w[p] * (D->ure[p] * D->ure[p] + D->uim[p] * D->uim[p]);
      }
      next[c] = den > 0 ? num / den : 0;
      norm += next[c] * next[c];
    }
    norm = sqrt(norm);
    if (!(norm > 0)) break;
    size_t big = 0;
    for (size_t c = 0; c < C; c++)
      if (fabs(next[c]) > fabs(next[big])) big = c;
    double s = (next[big] < 0 ? -1 : 1) / norm, moved = 0;
    for (size_t c = 0; c < C; c++) {
      next[c] *= s;
      moved = fmax(moved, fabs(next[c] - phi[c]));
      phi[c] = next[c];
    }
    if (moved < ALS_TOL) break;
  }
  return it + 1;
}

/* The shape's covariance without its reference entry into V (nr², nr = C − 1): with
 * at least JACKKNIFE_MIN_PASSAGES the delete-one jackknife over the passages,
 * (P − 1)/P Σ_p (φ₋ₚ − φ̄)(φ₋ₚ − φ̄)ᵀ, each φ₋ₚ the fit without passage p (alternating
 * least squares from the full fit's unit shape phi1) normalised at ref — it holds
 * whatever the passages carry besides white noise (another mode's leakage, a shape
 * that differs from passage to passage) and the pull of the strongest passages; with
 * fewer passages the white-noise model's ŝ² A, A = J⁻¹. SW_ENOMEM when out of memory. */
static sw_status_t covariance(sw_ctx_t *ctx, ms_data_t *D, const double *phi1, size_t ref, const double *A,
                              size_t nr, double scale2, double *V) {
  size_t C = D->C, P = D->P;
  if (P < JACKKNIFE_MIN_PASSAGES) {
    for (size_t i = 0; i < nr * nr; i++)
      V[i] = scale2 * A[i];
    return SW_OK;
  }
  double *loo = sw_calloc(ctx, P * C, sizeof *loo), *next = sw_calloc(ctx, C, sizeof *next);
  double *mean = sw_calloc(ctx, C, sizeof *mean);
  double *ure = sw_calloc(ctx, P, sizeof *ure), *uim = sw_calloc(ctx, P, sizeof *uim);
  if (!loo || !next || !mean || !ure || !uim) {
    free(loo), free(next), free(mean), free(ure), free(uim);
    return SW_ENOMEM;
  }
  memcpy(ure, D->ure, P * sizeof *ure); /* the full fit's amplitudes, which als overwrites */
  memcpy(uim, D->uim, P * sizeof *uim);
  for (size_t q = 0; q < P; q++) {
    double w = D->w[q], *f = loo + q * C;
    D->w[q] = 0; /* passage q out of the shape's update */
    memcpy(f, phi1, C * sizeof *f);
    als(D, f, next);
    D->w[q] = w;
    double r = f[ref];
    for (size_t k = 0; k < C; k++) {
      f[k] = r != 0 ? f[k] / r : NAN;
      mean[k] += f[k] / (double)P;
    }
  }
  memcpy(D->ure, ure, P * sizeof *ure);
  memcpy(D->uim, uim, P * sizeof *uim);
  double c = (double)(P - 1) / (double)P;
  for (size_t k = 0, a = 0; k < C; k++) {
    if (k == ref) continue;
    for (size_t l = 0, b = 0; l < C; l++) {
      if (l == ref) continue;
      double sum = 0;
      for (size_t q = 0; q < P; q++)
        sum += (loo[q * C + k] - mean[k]) * (loo[q * C + l] - mean[l]);
      V[a * nr + b++] = c * sum;
    }
    a++;
  }
  free(loo), free(next), free(mean), free(ure), free(uim);
  return SW_OK;
}

/* Passage p has passage p0's sensors, in its order. */
static bool same_sensors(const sw_passage_features_t *p, const sw_passage_features_t *p0) {
  if (p->n_sensors != p0->n_sensors) return false;
  for (size_t c = 0; c < p0->n_sensors; c++)
    if (strcmp(p->sensor[c].id, p0->sensor[c].id) != 0) return false;
  return true;
}

/* The rows of D (ns columns each) from the passages of p[0]'s sensors with a
 * free-vibration fit of the first mode (f1 within o->f1_outlier_mad robust standard
 * deviations of the median; f1 a workspace of n); the others counted in *left_out. */
static void select_passages(const sw_passage_features_t *const *p, size_t n, const sw_modeshape_options_t *o,
                            double *f1, ms_data_t *D, size_t *left_out) {
  size_t ns = D->C, m = 0;
  for (size_t i = 0; i < n; i++)
    if (same_sensors(p[i], p[0]) && isfinite(p[i]->f1_hz)) f1[m++] = p[i]->f1_hz;
  double med = m ? sw_median_sort(f1, m) : NAN;
  double sig = m ? fmax(sw_mad_sigma(f1, m, med), F1_SIGMA_FLOOR * med) : NAN;
  for (size_t i = 0; i < n; i++) {
    size_t q = D->P;
    if (same_sensors(p[i], p[0]) && fabs(p[i]->f1_hz - med) <= o->f1_outlier_mad * sig &&
        passage_row(p[i], o, ns, D->re + q * ns, D->im + q * ns, D->have + q * ns, &D->w[q]))
      D->P++;
    else
      (*left_out)++;
  }
}

/* D's columns packed to the sensors some passage has, their indices into col; D->C
 * becomes their number. */
static void pack_sensors(ms_data_t *D, size_t *col) {
  size_t ns = D->C, C = 0;
  for (size_t c = 0; c < ns; c++) {
    bool any = false;
    for (size_t q = 0; q < D->P && !any; q++)
      any = D->have[q * ns + c];
    if (any) col[C++] = c;
  }
  for (size_t q = 0; q < D->P; q++)
    for (size_t k = 0; k < C; k++) {
      D->re[q * C + k] = D->re[q * ns + col[k]];
      D->im[q * C + k] = D->im[q * ns + col[k]];
      D->have[q * C + k] = D->have[q * ns + col[k]];
    }
  D->C = C;
}

/* With φ normalised at ref (the u_p with it): the fit's χ², its observations, Σ w|u|²
 * and Σ (w|u|²)², and its information J (C², zeroed) = Σ_p w|u|² (D − D φ φᵀ D / φᵀ D φ)
 * with the u_p eliminated. */
typedef struct ms_fit_stats {
  double chi2, S, S2;
  size_t nobs;
} ms_fit_stats_t;

static ms_fit_stats_t fit_statistics(ms_data_t *D, const double *phi, double *J) {
  size_t C = D->C;
  ms_fit_stats_t f = {0};
  for (size_t q = 0; q < D->P; q++) {
    double u2 = D->ure[q] * D->ure[q] + D->uim[q] * D->uim[q], wu2 = D->w[q] * u2, dd = 0;
    f.S += wu2;
    f.S2 += wu2 * wu2;
    for (size_t k = 0; k < C; k++) {
      if (!D->have[q * C + k]) continue;
      double er = D->re[q * C + k] - D->ure[q] * phi[k], ei = D->im[q * C + k] - D->uim[q] * phi[k];
      f.chi2 += D->w[q] * (er * er + ei * ei);
      dd += phi[k] * phi[k];
      f.nobs++;
    }
    for (size_t k = 0; k < C; k++) {
      if (!D->have[q * C + k]) continue;
      J[k * C + k] += wu2;
      for (size_t l = 0; l < C; l++)
        if (D->have[q * C + l] && dd > 0) J[k * C + l] -= wu2 * phi[k] * phi[l] / dd;
    }
  }
  return f;
}

/* A (nr², nr = C − 1) = J⁻¹ without the reference's row and column (LAPACK Cholesky,
 * both triangles filled); the LAPACK info, non-zero when J is singular. */
static lapack_int inverse_information(const double *J, size_t C, size_t ref, double *A) {
  size_t nr = C - 1;
  for (size_t k = 0, a = 0; k < C; k++) {
    if (k == ref) continue;
    for (size_t l = 0, b = 0; l < C; l++)
      if (l != ref) A[a * nr + b++] = J[k * C + l];
    a++;
  }
  lapack_int info = nr ? LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)nr, A, (lapack_int)nr) : 0;
  if (info == 0 && nr) info = LAPACKE_dpotri(LAPACK_ROW_MAJOR, 'L', (lapack_int)nr, A, (lapack_int)nr);
  for (size_t i = 0; i < nr; i++) /* dpotri fills the lower triangle */
    for (size_t j = i + 1; j < nr; j++)
      A[i * nr + j] = A[j * nr + i];
  return info;
}

/* The packed shape and the covariance V (nr², NULL: none) into out's full sensor
 * order (NAN where no passage had a sensor, zero at the reference). */
static void unpack(const double *phi, const double *V, const size_t *col, size_t C, size_t ref,
                   sw_modeshape_t *out) {
  size_t ns = out->n_sensors, nr = C - 1;
  for (size_t i = 0; i < ns * ns; i++)
    out->cov[i] = NAN;
  for (size_t c = 0; c < ns; c++)
    out->phi[c] = NAN;
  for (size_t k = 0; k < C; k++)
    out->phi[col[k]] = phi[k];
  for (size_t k = 0, a = 0; k < C; k++) {
    for (size_t l = 0, b = 0; l < C; l++) {
      double v = 0;
      if (k != ref && l != ref) v = V ? V[a * nr + b] : NAN;
      out->cov[col[k] * ns + col[l]] = v;
      if (l != ref) b++;
    }
    if (k != ref) a++;
  }
}

sw_status_t sw_modeshape_fit(sw_ctx_t *ctx, const sw_passage_features_t *const *p, size_t n,
                             const sw_modeshape_options_t *o, sw_modeshape_t *out) {
  memset(out, 0, sizeof *out);
  if (n == 0) return sw_fail(ctx, SW_EDATA, "period strain mode: no passages");
  size_t ns = p[0]->n_sensors;
  if (ns < 2) return sw_fail(ctx, SW_EDATA, "period strain mode: %zu sensor(s), a shape needs 2", ns);
  double *f1 = sw_calloc(ctx, n, sizeof *f1);
  ms_data_t D = {.C = ns};
  D.re = sw_calloc(ctx, n * ns, sizeof *D.re);
  D.im = sw_calloc(ctx, n * ns, sizeof *D.im);
  D.have = sw_calloc(ctx, n * ns, sizeof *D.have);
  D.w = sw_calloc(ctx, n, sizeof *D.w);
  D.ure = sw_calloc(ctx, n, sizeof *D.ure);
  D.uim = sw_calloc(ctx, n, sizeof *D.uim);
  double *phi = sw_calloc(ctx, ns, sizeof *phi), *next = sw_calloc(ctx, ns, sizeof *next);
  double *phi1 = sw_calloc(ctx, ns, sizeof *phi1), *J = sw_calloc(ctx, ns * ns, sizeof *J);
  double *A = sw_calloc(ctx, ns * ns, sizeof *A), *V = sw_calloc(ctx, ns * ns, sizeof *V);
  size_t *col = sw_calloc(ctx, ns, sizeof *col);
  out->phi = sw_calloc(ctx, ns, sizeof *out->phi);
  out->cov = sw_calloc(ctx, ns * ns, sizeof *out->cov);
  sw_status_t st = f1 && D.re && D.im && D.have && D.w && D.ure && D.uim && phi && next && phi1 && J && A &&
                           V && col && out->phi && out->cov
                       ? SW_OK
                       : SW_ENOMEM;
  if (st) goto done;
  out->n_sensors = ns;

  select_passages(p, n, o, f1, &D, &out->n_left_out);
  if (D.P < 2) {
    st =
        sw_fail(ctx, SW_EDATA,
                "period strain mode: %zu of %zu passage(s) with a free vibration of the first mode, 2 needed",
                D.P, n);
    goto done;
  }
  pack_sensors(&D, col);
  size_t C = D.C;
  st = start_shape(ctx, &D, phi);
  if (st) goto done;
  out->iterations = als(&D, phi, next);
  memcpy(phi1, phi, C * sizeof *phi1); /* the unit shape, the jackknife's start */

  /* normalised to the largest entry; the u_p with it */
  size_t ref = 0;
  for (size_t k = 0; k < C; k++)
    if (fabs(phi[k]) > fabs(phi[ref])) ref = k;
  double pr = phi[ref];
  if (!(fabs(pr) > 0)) {
    st = sw_fail(ctx, SW_EDATA, "period strain mode: the passages' free vibrations carry no shape");
    goto done;
  }
  for (size_t k = 0; k < C; k++)
    phi[k] /= pr;
  for (size_t q = 0; q < D.P; q++)
    D.ure[q] *= pr, D.uim[q] *= pr;
  ms_fit_stats_t fs = fit_statistics(&D, phi, J);
  double dof = 2.0 * (double)fs.nobs - 2.0 * (double)D.P - (double)(C - 1);
  out->scale2 = dof > 0 ? fs.chi2 / dof : NAN;
  out->information = fs.S;
  out->n_effective = fs.S2 > 0 ? fs.S * fs.S / fs.S2 : 0;
  out->cov_dof = D.P >= JACKKNIFE_MIN_PASSAGES ? fmax(out->n_effective - 1, 1.0) : INFINITY;
  out->n_passages = D.P;
  out->ref = col[ref];

  /* the covariance of φ without its reference entry */
  lapack_int info = inverse_information(J, C, ref, A);
  if (info == 0) st = covariance(ctx, &D, phi1, ref, A, C - 1, out->scale2, V);
  if (st) goto done;
  unpack(phi, info == 0 ? V : NULL, col, C, ref, out);
  if (info != 0)
    sw_log(ctx, SW_LOG_WARN, "period strain mode: the shape's information is singular: no covariance");

done:
  free(f1);
  free(D.re);
  free(D.im);
  free(D.have);
  free(D.w);
  free(D.ure);
  free(D.uim);
  free(phi);
  free(next);
  free(phi1);
  free(J);
  free(A);
  free(V);
  free(col);
  if (st) sw_modeshape_free(out);
  return st;
}
