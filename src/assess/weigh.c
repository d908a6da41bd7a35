/* Bridge weigh-in-motion (issue 21, after Moses): the axle loads of a passage that best
 * explain the quasi-static strain of every usable sensor through the span's influence
 * lines, from the normal equations of that least-squares problem, with Tikhonov
 * regularisation of the load differences between axles of one bogie and its
 * parameter chosen by generalised cross-validation; each load's standard uncertainty
 * from the fit's residual. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"

/* The regularisation parameters tried, as multiples of the mean diagonal of A:
 * WEIGH_MU_N values from WEIGH_MU_LO to WEIGH_MU_HI, evenly in log. Beyond the largest
 * the axles of a bogie carry one load; below the smallest the data alone decide. */
#define WEIGH_MU_LO 1e-6
#define WEIGH_MU_HI 1e2
#define WEIGH_MU_N 25
/* A bogie's axles count as separated by the data when the fit's own filter factor
 * on their difference (its share that the regularisation keeps) is at least this. */
#define WEIGH_SEPARATED 0.5
/* A ridge of this share of the mean diagonal keeps M positive definite when a bogie's
 * difference is all the data do not see. */
#define WEIGH_RIDGE 1e-10

/* M = A + lam DᵀD + ridge I, D the differences of consecutive axles of one bogie. */
static void regularised(const double *A, size_t na, const unsigned char *bogie, double lam, double ridge,
                        double *M) {
  memcpy(M, A, na * na * sizeof *M);
  for (size_t i = 0; i < na; i++)
    M[i * na + i] += ridge;
  for (size_t i = 0; i + 1 < na; i++) {
    if (bogie[i] != bogie[i + 1]) continue;
    M[i * na + i] += lam;
    M[(i + 1) * na + i + 1] += lam;
    M[i * na + i + 1] -= lam;
    M[(i + 1) * na + i] -= lam;
  }
}

/* For one λ: the loads P (M⁻¹ b), the residual sum of squares and the trace of the
 * influence matrix tr(M⁻¹ A), with Minv = M⁻¹ (full, symmetric). false when M is not
 * positive definite. */
static bool solve_at(const double *A, const double *b, double yy, size_t na, const unsigned char *bogie,
                     double lam, double ridge, double *Minv, double *P, double *rss, double *trH) {
  regularised(A, na, bogie, lam, ridge, Minv);
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)na, Minv, (lapack_int)na) != 0) return false;
  if (LAPACKE_dpotri(LAPACK_ROW_MAJOR, 'L', (lapack_int)na, Minv, (lapack_int)na) != 0) return false;
  for (size_t i = 0; i < na; i++)
    for (size_t j = i + 1; j < na; j++)
      Minv[i * na + j] = Minv[j * na + i];
  double pb = 0, pap = 0, tr = 0;
  for (size_t i = 0; i < na; i++) {
    double s = 0;
    for (size_t j = 0; j < na; j++)
      s += Minv[i * na + j] * b[j];
    P[i] = s;
    pb += s * b[i];
  }
  for (size_t i = 0; i < na; i++) {
    double s = 0, t = 0;
    for (size_t j = 0; j < na; j++) {
      s += A[i * na + j] * P[j];
      t += Minv[i * na + j] * A[j * na + i];
    }
    pap += P[i] * s;
    tr += t;
  }
  *rss = fmax(0.0, yy - 2 * pb + pap);
  *trH = tr;
  return true;
}

sw_status_t weigh_solve(sw_ctx_t *ctx, const weigh_normal_t *ne, const unsigned char *bogie,
                        const unsigned char *vehicle, double mu_fixed, double model_u, weigh_result_t *out) {
  size_t na = ne->na;
  memset(out, 0, sizeof *out);
  out->mu = NAN;
  for (size_t a = 0; a < na && a < SW_MAX_AXLES; a++)
    out->P_N[a] = out->u_N[a] = NAN;
  for (size_t k = 0; k < SW_MAX_VEHICLES; k++)
    out->vehicle_u_N[k] = NAN;
  if (!na || na > SW_MAX_AXLES || !(ne->m > (double)na) || !(ne->m_eff > 0)) return SW_OK;
  double diag = 0;
  for (size_t i = 0; i < na; i++)
    diag += ne->A[i * na + i] / (double)na;
  if (!(diag > 0)) return SW_OK;
  double *Minv = sw_calloc(ctx, 3 * na * na, sizeof *Minv);
  if (!Minv) return SW_ENOMEM;
  double *T = Minv + na * na, *C = T + na * na, P[SW_MAX_AXLES], Pb[SW_MAX_AXLES];
  double ridge = WEIGH_RIDGE * diag, best_gcv = INFINITY, best_rss = NAN, best_tr = NAN, best_mu = NAN;
  bool any_bogie = false;
  for (size_t i = 0; i + 1 < na; i++)
    any_bogie = any_bogie || bogie[i] == bogie[i + 1];
  size_t n_mu = isfinite(mu_fixed) || !any_bogie ? 1 : WEIGH_MU_N;
  for (size_t k = 0; k < n_mu; k++) {
    double mu = isfinite(mu_fixed) ? mu_fixed
                : n_mu == 1        ? 0
                            : WEIGH_MU_LO * pow(WEIGH_MU_HI / WEIGH_MU_LO, (double)k / (double)(n_mu - 1));
    double rss, trH;
    if (!solve_at(ne->A, ne->b, ne->yy, na, bogie, mu * diag, ridge, Minv, P, &rss, &trH)) continue;
    double keep = 1 - trH / ne->m_eff, gcv = keep > 0 ? rss / (keep * keep) : INFINITY;
    if (gcv < best_gcv) {
      best_gcv = gcv, best_rss = rss, best_tr = trH, best_mu = mu;
      memcpy(Pb, P, na * sizeof *P);
    }
  }
  if (!isfinite(best_gcv)) {
    free(Minv);
    return SW_OK;
  }
  /* at the chosen λ again, for M⁻¹; the loads' covariance σ² M⁻¹ A M⁻¹ */
  double rss, trH;
  solve_at(ne->A, ne->b, ne->yy, na, bogie, best_mu * diag, ridge, Minv, P, &rss, &trH);
  double s2 = best_rss / (ne->m - best_tr) * ne->correlation;
  /* T = A M⁻¹, C = σ² M⁻¹ T */
  for (size_t j = 0; j < na; j++)
    for (size_t i = 0; i < na; i++) {
      double t = 0;
      for (size_t l = 0; l < na; l++)
        t += ne->A[j * na + l] * Minv[l * na + i];
      T[j * na + i] = t;
    }
  for (size_t i = 0; i < na; i++)
    for (size_t k = 0; k < na; k++) {
      double v = 0;
      for (size_t j = 0; j < na; j++)
        v += Minv[i * na + j] * T[j * na + k];
      /* what the moving-force model leaves out, a share model_u of every load, fully
       * correlated (a scale error of the whole weighing) */
      C[i * na + k] = s2 * v + model_u * model_u * Pb[i] * Pb[k];
    }
  double tot = 0, tot_var = 0;
  for (size_t i = 0; i < na; i++) {
    out->P_N[i] = Pb[i];
    out->u_N[i] = sqrt(fmax(0.0, C[i * na + i]));
    tot += Pb[i];
    for (size_t k = 0; k < na; k++)
      tot_var += C[i * na + k];
  }
  out->total_N = tot;
  out->total_u_N = sqrt(fmax(0.0, tot_var));
  /* a vehicle's: the covariances of its axles' loads summed */
  for (size_t i = 0; i < na; i++) {
    if (vehicle[i] >= SW_MAX_VEHICLES) continue;
    double *vu = &out->vehicle_u_N[vehicle[i]];
    if (isnan(*vu)) *vu = 0;
    for (size_t k = 0; k < na; k++)
      if (vehicle[k] == vehicle[i]) *vu += C[i * na + k];
  }
  for (size_t k = 0; k < SW_MAX_VEHICLES; k++)
    if (!isnan(out->vehicle_u_N[k])) out->vehicle_u_N[k] = sqrt(fmax(0.0, out->vehicle_u_N[k]));
  out->mu = best_mu;
  /* the bogies the data separate: the regularisation keeps at least WEIGH_SEPARATED
   * of the difference of a unit load on one axle of the bogie against the other */
  out->n_bogies_joined = 0;
  for (size_t i = 0; i + 1 < na; i++) {
    if (bogie[i] != bogie[i + 1]) continue;
    /* filter factor of the difference e_i − e_{i+1}: dᵀ M⁻¹ A d / dᵀ d, d = e_i − e_{i+1} */
    double num = 0;
    for (size_t j = 0; j < na; j++) {
      double Ad = ne->A[j * na + i] - ne->A[j * na + i + 1];
      num += (Minv[i * na + j] - Minv[(i + 1) * na + j]) * Ad;
    }
    if (num / 2 < WEIGH_SEPARATED) out->n_bogies_joined++;
  }
  out->ok = true;
  free(Minv);
  return SW_OK;
}

size_t sw_weigh_flags(const sw_passage_features_t *f, double limit, sw_weigh_flag_t *out, size_t cap) {
  size_t na = f->n_axles, n = 0;
  /* a train in no library: its axles measured from the strain, up to 0.2-0.4 m off on
   * a stiff girder, which moves load between its bogies (the demo's one such passage:
   * four bogies at +9 to +23 %, none of them heavy): weighed, not flagged */
  if (!na || na > SW_MAX_AXLES || !isfinite(f->train_mass_kg) || strcmp(f->train, SW_TRAIN_UNKNOWN) == 0)
    return 0;
  /* the bogies: their first axle, axle count, load and variance (the axles' loads
   * within a bogie are correlated; the sum of their variances is an upper bound
   * when they trade load, which is what the regularisation prevents) */
  double load[SW_MAX_AXLES], var[SW_MAX_AXLES];
  unsigned first[SW_MAX_AXLES], count[SW_MAX_AXLES], veh[SW_MAX_AXLES];
  size_t nb = 0;
  for (size_t a = 0; a < na; a++) {
    if (a == 0 || f->axle_bogie[a] != f->axle_bogie[a - 1]) {
      first[nb] = (unsigned)a, count[nb] = 0, load[nb] = var[nb] = 0, veh[nb] = f->axle_vehicle[a];
      nb++;
    }
    size_t b = nb - 1;
    count[b]++;
    load[b] += f->axle_load_N[a];
    var[b] += f->axle_load_u_N[a] * f->axle_load_u_N[a];
  }
  for (size_t b = 0; b < nb; b++) {
    double others = 0, others_var = 0;
    size_t k = 0;
    for (size_t c = 0; c < nb; c++)
      if (c != b && veh[c] == veh[b] && count[c] == count[b]) {
        others += load[c];
        others_var += var[c];
        k++;
      }
    if (!k || !(others > 0) || !isfinite(load[b])) continue;
    double mean = others / (double)k, excess = load[b] / mean - 1;
    double u = sqrt(var[b] + others_var / (double)(k * k)) / mean, z = u > 0 ? excess / u : INFINITY;
    if (!(excess > limit) || !(z > 3)) continue;
    unsigned in_vehicle = 0;
    for (size_t c = 0; c < b; c++)
      in_vehicle += veh[c] == veh[b];
    if (n < cap)
      out[n] = (sw_weigh_flag_t){veh[b], f->axle_bogie[first[b]], in_vehicle, first[b], count[b], excess, z};
    n++;
  }
  return n;
}
