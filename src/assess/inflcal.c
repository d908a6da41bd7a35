/* The weighing's influence lines calibrated from a baseline (issue 21; README,
 * "Weighing"): per sensor, the line of hat functions on the span's nodes that best
 * explains the quasi-static strain of the baseline's passages of identified trains
 * (their influence-line sums, sw_infl_sums_t), regularised by its second differences
 * with the parameter by generalised cross-validation, against the updated model's
 * line by leave-one-passage-out cross-validation; and their JSON. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"

/* The regularisation parameters tried, as multiples of tr(A) / tr(R): IL_MU_N values
 * from IL_MU_LO to IL_MU_HI, evenly in log (4 a decade). Not below 10 (the second
 * differences weighed ten times the strain on average over the nodes): the strain is
 * low-passed (20 Hz, some 4 m of travel at the traffic's speeds) and the sums' design
 * with it, so a line's wiggles at the 1 m nodes are the noise's and the wheels'
 * pattern's, not the girder's — GCV chose 0.02-0.05 at a third of the preset's gauges,
 * and their lines took a node-to-node ripple of some 5 % of their peak (shape 2-3 %),
 * from a grid reaching 1e-9; from 1, GCV chose 1-6 at a third of them, and their lines
 * took waves of 10-15 m and 2-4 % of their own peak (the shape within 1.2-2.0 % at
 * mid-span on five seeds, 0.6-1.1 % from 10). Up to 1e8, where a line is the model's
 * straight lines with one kink at its own sensor, held at zero over the bearings
 * (pin_bearings): the line of a statically determinate girder, which GCV chooses at
 * most gauges within 2.5 m of a bearing, whose lines are small against the noise
 * (with the grid ending at 1e3 their lines were 3-5 % off their own peak on the
 * preset, now 0.5-2.1 %). */
#define IL_MU_LO 1e1
#define IL_MU_HI 1e8
#define IL_MU_N 29
/* a ridge of this share of A's mean diagonal keeps the system positive definite at
 * nodes that no axle of the baseline reached */
#define IL_RIDGE 1e-10
/* The line's value at each bearing held at zero (pin_bearings) by a penalty of this
 * multiple of A's mean diagonal: a load over a bearing goes into it and bends nothing */
#define IL_PIN 1e6
/* The load pattern common to the lines (share_update): from at least IL_SHARE_MIN_LINES
 * calibrated lines, towards the rail's hand-over with the weight of a line of
 * IL_SHARE_PRIOR of the largest peak, IL_SHARE_ITER times estimated and the lines
 * calibrated again. */
#define IL_SHARE_MIN_LINES 4
#define IL_SHARE_PRIOR 0.2
#define IL_SHARE_ITER 2

void sw_infl_calibration_free(sw_infl_calibration_t *ic) {
  if (!ic) return;
  for (size_t j = 0; ic->line && j < ic->n_lines; j++) {
    free(ic->line[j].g_ue_kN);
    free(ic->line[j].model_ue_kN);
  }
  free(ic->line);
  free(ic->node_m);
  free(ic->wheel_share);
  memset(ic, 0, sizeof *ic);
  ic->lines_temperature_c = NAN;
}

/* R = Σ_i w_i d_i d_iᵀ over the interior nodes i but skip (a sensor's own node: its
 * line's kink), d_i the second divided difference at node i, w_i its share of the
 * span. */
static void second_differences(const double *x, size_t K, size_t skip, double *R) {
  memset(R, 0, K * K * sizeof *R);
  for (size_t i = 1; i + 1 < K; i++) {
    if (i == skip) continue;
    double h1 = x[i] - x[i - 1], h2 = x[i + 1] - x[i], w = 0.5 * (h1 + h2);
    double d[3] = {2 / (h1 * (h1 + h2)), -2 / (h1 * h2), 2 / (h2 * (h1 + h2))};
    for (size_t p = 0; p < 3; p++)
      for (size_t q = 0; q < 3; q++)
        R[(i - 1 + p) * K + i - 1 + q] += w * d[p] * d[q];
  }
}

/* P = Σ_b c_b c_bᵀ over the span's two bearings (x = 0 and span_m), c_b the hat
 * functions' weights at bearing b: (c_bᵀ g)² is the square of the line g's value there,
 * which on a girder whose bearings do not settle is zero — a load over a bearing goes
 * into it — whatever the girder's stiffness, so no baseline can say otherwise. Near a
 * bearing a gauge's line is small and the noise large (README, "Weighing"): there the
 * pin is most of what is known. */
static void pin_bearings(const double *x, size_t K, double span_m, double *P) {
  memset(P, 0, K * K * sizeof *P);
  const double xb[2] = {0.0, span_m};
  for (size_t b = 0; b < 2; b++) {
    size_t i = 0;
    while (i + 2 < K && x[i + 1] <= xb[b])
      i++;
    if (xb[b] < x[i] || xb[b] > x[i + 1]) continue;
    double t = (xb[b] - x[i]) / (x[i + 1] - x[i]), c[2] = {1 - t, t};
    for (size_t p = 0; p < 2; p++)
      for (size_t q = 0; q < 2; q++)
        P[(i + p) * K + i + q] += c[p] * c[q];
  }
}

/* G = (A + mu R + pin P + ridge I)⁻¹ b, with M the Cholesky factor (lower, row-major); false
 * when not positive definite. */
static bool il_solve(const double *A, const double *R, const double *P, const double *b, size_t K, double mu,
                     double ridge, double *M, double *G) {
  double pin = IL_PIN * ridge / IL_RIDGE;
  for (size_t i = 0; i < K * K; i++)
    M[i] = A[i] + mu * R[i] + pin * P[i];
  for (size_t i = 0; i < K; i++)
    M[i * K + i] += ridge;
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)K, M, (lapack_int)K) != 0) return false;
  memcpy(G, b, K * sizeof *G);
  return LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'L', (lapack_int)K, 1, M, (lapack_int)K, G, 1) == 0;
}

/* yy − 2 Gᵀb + Gᵀ A G */
static double il_rss(const double *A, const double *b, double yy, const double *G, size_t K) {
  double s = yy;
  for (size_t i = 0; i < K; i++) {
    double t = 0;
    for (size_t j = 0; j < K; j++)
      t += A[i * K + j] * G[j];
    s += G[i] * (t - 2 * b[i]);
  }
  return s;
}

/* tr((A + mu R + ridge I)⁻¹ A) from the factor M; W of K × K scratch. */
static double il_trace(const double *A, const double *M, size_t K, double *W) {
  memcpy(W, A, K * K * sizeof *W);
  LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'L', (lapack_int)K, (lapack_int)K, M, (lapack_int)K, W, (lapack_int)K);
  double t = 0;
  for (size_t i = 0; i < K; i++)
    t += W[i * K + i];
  return t;
}

/* The work of one sensor: the baseline's sums (scaled to the load basis) over the
 * passages where it was usable, and scratch. */
typedef struct il_work {
  size_t K, np;
  double span_m;
  const sw_infl_sums_t *const *sums;
  const double *kappa; /* each passage's load level against the basis */
  double *SA, *Sb, *R, *P, *M, *W, *G, *Ap, *bp, *bo;
  const double *u; /* K or NULL: the strain of the load pattern at the sensor (µε/kN at the
                    * nodes, wheel_share's part), taken off every passage's */
  double yyp;      /* passage_sums' yy, less u's part */
} il_work_t;

/* passage p's A and b for sensor j, scaled by κ (A κ², b κ), into w->Ap, w->bp, its yy
 * into w->yyp; with w->u, of the strain less κ H u (b − A u, yy − 2 uᵀb + uᵀA u). */
static void passage_sums(il_work_t *w, size_t p, size_t j) {
  const sw_infl_sums_t *s = w->sums[p];
  size_t K = w->K;
  double k = w->kappa[p];
  for (size_t i = 0; i < K * K; i++)
    w->Ap[i] = k * k * s->A[i];
  for (size_t i = 0; i < K; i++)
    w->bp[i] = k * s->b[j * K + i];
  w->yyp = s->yy[j];
  if (!w->u) return;
  for (size_t i = 0; i < K; i++) {
    double t = 0;
    for (size_t q = 0; q < K; q++)
      t += w->Ap[i * K + q] * w->u[q];
    w->yyp += w->u[i] * (t - 2 * w->bp[i]);
    w->bp[i] -= t;
  }
}

/* The held-out residual of sensor j's calibrated line at μ over the baseline's
 * passages, each held out from the sums w->SA, w->Sb (of all); INFINITY when a system
 * cannot be solved. */
static double lopo_ss(il_work_t *w, size_t j, double mu, double ridge) {
  size_t K = w->K;
  double ss = 0;
  for (size_t p = 0; p < w->np; p++) {
    const sw_infl_sums_t *s = w->sums[p];
    if (!isfinite(s->yy[j])) continue;
    passage_sums(w, p, j);
    for (size_t i = 0; i < K * K; i++)
      w->W[i] = w->SA[i] - w->Ap[i];
    for (size_t i = 0; i < K; i++)
      w->bo[i] = w->Sb[i] - w->bp[i];
    if (!il_solve(w->W, w->R, w->P, w->bo, K, mu, ridge, w->M, w->G)) return INFINITY;
    ss += fmax(0.0, il_rss(w->Ap, w->bp, w->yyp, w->G, K));
  }
  return ss;
}

/* The calibrated line of sensor j (node index skip its own) by GCV into w->G and
 * line->g_ue_kN, its held-out residual into *cv_ss (sum of squares) and *cv_n
 * (observations); false when it cannot be solved. */
static bool calibrate_line(il_work_t *w, const double *x, size_t j, size_t skip, sw_infl_line_t *line,
                           double *cv_ss, double *cv_n) {
  size_t K = w->K;
  double Syy = 0, Sn = 0, Sobs = 0;
  memset(w->SA, 0, K * K * sizeof *w->SA);
  memset(w->Sb, 0, K * sizeof *w->Sb);
  for (size_t p = 0; p < w->np; p++) {
    const sw_infl_sums_t *s = w->sums[p];
    if (!isfinite(s->yy[j])) continue;
    passage_sums(w, p, j);
    for (size_t i = 0; i < K * K; i++)
      w->SA[i] += w->Ap[i];
    for (size_t i = 0; i < K; i++)
      w->Sb[i] += w->bp[i];
    Syy += w->yyp, Sn += s->n_eff, Sobs += s->n_obs;
  }
  second_differences(x, K, skip, w->R);
  pin_bearings(x, K, w->span_m, w->P);
  double trA = 0, trR = 0;
  for (size_t i = 0; i < K; i++)
    trA += w->SA[i * K + i], trR += w->R[i * K + i];
  if (!(trA > 0) || !(trR > 0)) return false;
  double ridge = IL_RIDGE * trA / (double)K, best = INFINITY, best_mu = NAN;
  for (size_t k = 0; k < IL_MU_N; k++) {
    double mu = IL_MU_LO * pow(IL_MU_HI / IL_MU_LO, (double)k / (IL_MU_N - 1)) * trA / trR;
    if (!il_solve(w->SA, w->R, w->P, w->Sb, K, mu, ridge, w->M, w->G)) continue;
    double rss = fmax(0.0, il_rss(w->SA, w->Sb, Syy, w->G, K)),
           keep = 1 - il_trace(w->SA, w->M, K, w->W) / Sn;
    double gcv = keep > 0 ? rss / (keep * keep) : INFINITY;
    if (gcv < best) best = gcv, best_mu = mu;
  }
  /* (λ chosen instead by the held-out passages, from GCV's up, came out at GCV's on the
   * preset's passages: README, "Weighing") */
  if (!isfinite(best) || !il_solve(w->SA, w->R, w->P, w->Sb, K, best_mu, ridge, w->M, w->G)) return false;
  memcpy(line->g_ue_kN, w->G, K * sizeof *w->G);
  line->lambda = best_mu * trR / trA;
  *cv_ss = lopo_ss(w, j, best_mu, ridge);
  *cv_n = Sobs;
  return isfinite(*cv_ss);
}

/* The updated model's held-out residual at sensor j: its line is fixed (c times the
 * configured model's, whose sums each passage carries), so each passage's own. */
static double model_cv_ss(const il_work_t *w, size_t j, double c) {
  double ss = 0;
  for (size_t p = 0; p < w->np; p++) {
    const sw_infl_sums_t *s = w->sums[p];
    if (!isfinite(s->yy[j])) continue;
    double k = w->kappa[p];
    ss += fmax(0.0, s->yy[j] - 2 * c * k * s->mb[j] + c * c * k * k * s->mm[j]);
  }
  return ss;
}

/* The scale of g on gm (least squares over the span, trapezoidal weights) and the rms
 * of what is left over gm's peak (%). */
static void compare_lines(const double *x, const double *g, const double *gm, size_t K, double *scale,
                          double *shape_pct) {
  double sgg = 0, sgm = 0, sw = 0, peak = 0;
  for (size_t i = 0; i < K; i++) {
    double w = 0.5 * ((i + 1 < K ? x[i + 1] : x[i]) - (i ? x[i - 1] : x[i]));
    sgg += w * gm[i] * gm[i], sgm += w * g[i] * gm[i], sw += w;
    peak = fmax(peak, fabs(gm[i]));
  }
  double s = sgg > 0 ? sgm / sgg : NAN, r = 0;
  for (size_t i = 0; i < K; i++) {
    double w = 0.5 * ((i + 1 < K ? x[i + 1] : x[i]) - (i ? x[i - 1] : x[i]));
    r += w * (g[i] - s * gm[i]) * (g[i] - s * gm[i]);
  }
  *scale = s;
  *shape_pct = peak > 0 && sw > 0 ? 100 * sqrt(r / sw) / peak : NAN;
}

/* Passage p's strain level against its nominal load: its weighed over nominal load
 * over the girder's modulus at its temperature (the strain of a load goes as the
 * modulus's inverse: a passage of a cold girder carries its load with less strain). */
static double load_level(const sw_config_t *cfg, const sw_infl_sums_t *s) {
  return s->nominal_kN > 0 ? s->weighed_kN / s->nominal_kN / assess_modulus_factor(cfg, s->temperature_c)
                           : NAN;
}

/* The passages' load levels against the basis: each one's strain level (load_level)
 * over their median (the baseline's median train carries its nominal load, as
 * sw_model_update takes it: the lines hold at the baseline's median temperature, into
 * *lines_c); 1 for all when fewer than half were weighed. */
static void load_levels(const sw_config_t *cfg, const sw_infl_sums_t *const *s, size_t n, double *kappa,
                        double *tmp, char *basis, size_t blen, double *lines_c) {
  size_t m = 0;
  for (size_t p = 0; p < n; p++)
    if (isfinite(s[p]->temperature_c)) tmp[m++] = s[p]->temperature_c;
  *lines_c = m ? sw_median_sort(tmp, m) : NAN;
  m = 0;
  for (size_t p = 0; p < n; p++)
    if (isfinite(load_level(cfg, s[p]))) tmp[m++] = load_level(cfg, s[p]);
  double med = 2 * m >= n && m ? sw_median_sort(tmp, m) : NAN;
  for (size_t p = 0; p < n; p++) {
    double r = load_level(cfg, s[p]);
    kappa[p] = isfinite(med) && isfinite(r) && med > 0 ? r / med : 1.0;
  }
  snprintf(basis, blen, "%s",
           isfinite(med) ? "nominal, scaled by weighed/nominal over its median"
                         : "nominal (too few passages weighed)");
}

/* The model's lines at the nodes (µε/kN, times ratio) into each line's model_ue_kN. */
static sw_status_t model_lines(sw_ctx_t *ctx, const sw_span_model_t *sp, double ratio,
                               sw_infl_calibration_t *ic) {
  double *h = sw_calloc(ctx, sp->n_dof, sizeof *h);
  if (!h) return SW_ENOMEM;
  for (size_t j = 0; j < sp->n_sensors; j++) {
    sw_span_static(sp, sp->strain_op + j * sp->n_dof, h);
    for (size_t i = 0; i < ic->n_nodes; i++)
      ic->line[j].model_ue_kN[i] = ratio * 1e9 * assess_influence_at(sp, h, ic->node_m[i]);
  }
  free(h);
  return SW_OK;
}

/* The sums whose nodes and sensors are the span's (others, of another grid or
 * configuration, are left out): into keep, how many. */
static size_t matching_sums(const sw_infl_sums_t *const *sums, size_t n, const sw_infl_calibration_t *ic,
                            const sw_infl_sums_t **keep) {
  size_t m = 0;
  for (size_t p = 0; p < n; p++) {
    const sw_infl_sums_t *s = sums[p];
    bool ok = s->n_nodes == ic->n_nodes && s->n_sensors == ic->n_lines;
    for (size_t i = 0; ok && i < ic->n_nodes; i++)
      ok = fabs(s->node_m[i] - ic->node_m[i]) < 1e-9;
    for (size_t j = 0; ok && j < ic->n_lines; j++)
      ok = strcmp(s->sensor[j], ic->line[j].sensor) == 0;
    if (ok) keep[m++] = s;
  }
  return m;
}

/* Sensor j calibrated and chosen (the work w set up). */
static void calibrate_sensor(il_work_t *w, const sw_span_model_t *sp, sw_infl_calibration_t *ic, size_t j) {
  sw_infl_line_t *l = &ic->line[j];
  size_t K = ic->n_nodes, skip = 0;
  l->n_passages = 0;
  for (size_t p = 0; p < w->np; p++)
    if (isfinite(w->sums[p]->yy[j])) l->n_passages++;
  for (size_t i = 0; i < K; i++) {
    l->g_ue_kN[i] = NAN;
    if (fabs(ic->node_m[i] - sp->sensors[j]->x_m) < 1e-6) skip = i;
  }
  l->cv_cal_ue = l->cv_model_ue = l->scale_ratio = l->shape_pct = l->lambda = NAN;
  double ss_m = model_cv_ss(w, j, ic->model_ratio), ss_c = NAN, nobs = 0;
  if (l->n_passages < SW_INFL_MIN_PASSAGES || !calibrate_line(w, ic->node_m, j, skip, l, &ss_c, &nobs)) {
    for (size_t p = 0; p < w->np; p++)
      if (isfinite(w->sums[p]->yy[j])) nobs += w->sums[p]->n_obs;
    l->cv_model_ue = nobs > 0 ? sqrt(ss_m / nobs) : NAN;
    return;
  }
  l->cv_model_ue = sqrt(ss_m / nobs);
  l->cv_cal_ue = sqrt(ss_c / nobs);
  l->calibrated = l->cv_cal_ue < l->cv_model_ue;
  compare_lines(ic->node_m, l->g_ue_kN, l->model_ue_kN, K, &l->scale_ratio, &l->shape_pct);
}

/* The load pattern common to every gauge's calibrated line, in proportion to the
 * line: at each node i the least-squares increment Δ_i of
 * Σ_j (g_ji − c_j m_ji − Δ_i c_j m_ji)² + τ (delta_i + Δ_i − prior_i)² over the
 * calibrated lines g_j (m_j the model's, c_j g_j's scale on it; τ the prior's weight,
 * that of a line IL_SHARE_PRIOR of the largest peak), added to delta; how many lines
 * there were. */
static size_t share_update(const sw_infl_calibration_t *ic, const double *prior, double *delta) {
  size_t K = ic->n_nodes, nl = 0;
  double top = 0;
  for (size_t j = 0; j < ic->n_lines; j++)
    for (size_t i = 0; i < K; i++)
      if (isfinite(ic->line[j].scale_ratio)) top = fmax(top, fabs(ic->line[j].model_ue_kN[i]));
  for (size_t j = 0; j < ic->n_lines; j++)
    if (isfinite(ic->line[j].scale_ratio)) nl++;
  for (size_t i = 0; i < K; i++) {
    double num = 0, den = 0;
    for (size_t j = 0; j < ic->n_lines; j++) {
      const sw_infl_line_t *l = &ic->line[j];
      if (!isfinite(l->scale_ratio)) continue;
      double cm = l->scale_ratio * l->model_ue_kN[i];
      num += (l->g_ue_kN[i] - cm) * cm, den += cm * cm;
    }
    double tau = IL_SHARE_PRIOR * top * IL_SHARE_PRIOR * top;
    delta[i] += (num + tau * (prior[i] - delta[i])) / (den + tau);
  }
  return nl;
}

/* The rail's hand-over at the nodes, less 1 (prior): the girder's share of a wheel
 * load clamp((x − x0 + d) / 2d) · clamp((x1 + d − x) / 2d) with x0, x1 the girder's
 * ends and d the track's spread, π / (2β) (as the simulation's model, sw_track_crts3). */
static void hand_over(const sw_infl_calibration_t *ic, double *prior) {
  sw_track_element_t te;
  sw_track_crts3(1.0, false, &te);
  size_t K = ic->n_nodes;
  double x0 = ic->node_m[0], x1 = ic->node_m[K - 1], d = te.spread_half_m;
  for (size_t i = 0; i < K; i++) {
    double x = ic->node_m[i];
    prior[i] = d > 0 ? fmin(1.0, (x - x0 + d) / (2 * d)) * fmin(1.0, (x1 + d - x) / (2 * d)) - 1 : 0;
  }
}

/* The lines calibrated again with the common load pattern (delta, ic->wheel_share − 1)
 * taken off the strain, each gauge's in proportion to its model line at the scale its
 * line had (u = c_j m_j δ; u: K + n_lines of scratch). The held-out residuals are of
 * line and pattern; the pattern is of all passages, none held out (K numbers from
 * every gauge's strain: little optimism). */
static void calibrate_shared(il_work_t *w, const sw_span_model_t *sp, sw_infl_calibration_t *ic,
                             const double *delta, double *u) {
  size_t K = ic->n_nodes;
  double *c = u + K;
  for (size_t j = 0; j < ic->n_lines; j++)
    c[j] = ic->line[j].scale_ratio;
  for (size_t j = 0; j < ic->n_lines; j++) {
    if (!isfinite(c[j])) continue;
    for (size_t i = 0; i < K; i++)
      u[i] = c[j] * ic->line[j].model_ue_kN[i] * delta[i];
    w->u = u;
    calibrate_sensor(w, sp, ic, j);
    w->u = NULL;
  }
}

/* ic's line arrays for the span's sensors. */
static sw_status_t alloc_lines(sw_ctx_t *ctx, const sw_span_model_t *sp, sw_infl_calibration_t *ic) {
  ic->line = sw_calloc(ctx, sp->n_sensors ? sp->n_sensors : 1, sizeof *ic->line);
  if (!ic->line) return SW_ENOMEM;
  ic->n_lines = sp->n_sensors;
  for (size_t j = 0; j < sp->n_sensors; j++) {
    snprintf(ic->line[j].sensor, SW_ID_MAX, "%s", sp->sensors[j]->id);
    ic->line[j].g_ue_kN = sw_calloc(ctx, ic->n_nodes, sizeof(double));
    ic->line[j].model_ue_kN = sw_calloc(ctx, ic->n_nodes, sizeof(double));
    if (!ic->line[j].g_ue_kN || !ic->line[j].model_ue_kN) return SW_ENOMEM;
  }
  return SW_OK;
}

sw_status_t sw_infl_calibrate(sw_ctx_t *ctx, const sw_bridge_model_t *model, unsigned span,
                              double model_ratio, const sw_infl_sums_t *const *sums, size_t n,
                              sw_infl_calibration_t *ic) {
  memset(ic, 0, sizeof *ic);
  if (span < 1 || span > model->n_spans)
    return sw_fail(ctx, SW_EUSAGE, "influence lines of span %u: the bridge has %zu spans", span,
                   model->n_spans);
  const sw_span_model_t *sp = &model->spans[span - 1];
  ic->model_ratio = isfinite(model_ratio) && model_ratio > 0 ? model_ratio : 1.0;
  sw_status_t st = assess_infl_nodes(ctx, sp, &ic->node_m, &ic->n_nodes);
  if (st == SW_OK) st = alloc_lines(ctx, sp, ic);
  if (st == SW_OK) st = model_lines(ctx, sp, ic->model_ratio, ic);
  size_t K = ic->n_nodes;
  const sw_infl_sums_t **keep = st == SW_OK ? sw_calloc(ctx, n ? n : 1, sizeof *keep) : NULL;
  size_t nl = ic->n_lines;
  double *buf =
      st == SW_OK && K <= 4096 ? sw_calloc(ctx, 6 * K * K + 7 * K + nl + 2 * n + 2, sizeof *buf) : NULL;
  if (st == SW_OK) ic->wheel_share = sw_calloc(ctx, K, sizeof *ic->wheel_share);
  if (st == SW_OK && (!keep || !buf || !ic->wheel_share)) st = SW_ENOMEM;
  if (st != SW_OK) {
    free(keep);
    free(buf);
    sw_infl_calibration_free(ic);
    return st;
  }
  size_t m = matching_sums(sums, n, ic, keep);
  ic->n_passages = m;
  il_work_t w = {.K = K, .np = m, .span_m = sp->span_m, .sums = keep, .kappa = buf, .SA = buf + 2 * n + 2};
  w.R = w.SA + K * K, w.P = w.R + K * K, w.M = w.P + K * K, w.W = w.M + K * K, w.Ap = w.W + K * K;
  w.Sb = w.Ap + K * K, w.G = w.Sb + K, w.bp = w.G + K, w.bo = w.bp + K;
  load_levels(model->cfg, keep, m, buf, buf + n + 1, ic->load_basis, sizeof ic->load_basis,
              &ic->lines_temperature_c);
  if (m < SW_INFL_MIN_PASSAGES)
    snprintf(
        ic->note, sizeof ic->note,
        "%zu baseline passages of identified trains with influence sums, fewer than %d: the model's lines", m,
        SW_INFL_MIN_PASSAGES);
  for (size_t j = 0; j < ic->n_lines; j++)
    calibrate_sensor(&w, sp, ic, j);
  /* the wheels' load pattern along the span, common to every gauge, taken out of the
   * lines (README, "Weighing"): what a line of the girder cannot be */
  double *delta = w.bo + K, *u = delta + K, *prior = u + K + nl;
  hand_over(ic, prior);
  for (int it = 0; it < IL_SHARE_ITER && m >= SW_INFL_MIN_PASSAGES; it++) {
    if (share_update(ic, prior, delta) < IL_SHARE_MIN_LINES) {
      memset(delta, 0, K * sizeof *delta);
      break;
    }
    calibrate_shared(&w, sp, ic, delta, u);
  }
  for (size_t i = 0; i < K; i++)
    ic->wheel_share[i] = 1 + delta[i];
  free(keep);
  free(buf);
  return SW_OK;
}

/* ---- JSON (the calibration's "influence_lines") ---- */

static json_t *num_array(const double *v, size_t n) {
  json_t *a = json_array();
  for (size_t i = 0; i < n; i++)
    json_array_append_new(a, assess_json_num(v[i]));
  return a;
}

json_t *assess_infl_to_json(const sw_infl_calibration_t *ic) {
  if (!ic->n_lines) return json_null();
  json_t *o = json_object(), *jl = json_array();
  json_object_set_new(o, "passages", json_integer((json_int_t)ic->n_passages));
  json_object_set_new(o, "load_basis", json_string(ic->load_basis));
  json_object_set_new(o, "model_ratio", assess_json_num(ic->model_ratio));
  json_object_set_new(o, "lines_temperature_c", assess_json_num(ic->lines_temperature_c));
  json_object_set_new(o, "node_m", num_array(ic->node_m, ic->n_nodes));
  if (ic->wheel_share) json_object_set_new(o, "wheel_share", num_array(ic->wheel_share, ic->n_nodes));
  json_object_set_new(o, "note", json_string(ic->note));
  for (size_t j = 0; j < ic->n_lines; j++) {
    const sw_infl_line_t *l = &ic->line[j];
    json_t *x = json_object();
    json_object_set_new(x, "sensor", json_string(l->sensor));
    json_object_set_new(x, "chosen", json_string(l->calibrated ? "calibrated" : "model"));
    json_object_set_new(x, "passages", json_integer((json_int_t)l->n_passages));
    json_object_set_new(x, "cv_model_ue", assess_json_num(l->cv_model_ue));
    json_object_set_new(x, "cv_calibrated_ue", assess_json_num(l->cv_cal_ue));
    json_object_set_new(x, "scale_ratio", assess_json_num(l->scale_ratio));
    json_object_set_new(x, "shape_pct", assess_json_num(l->shape_pct));
    json_object_set_new(x, "lambda", assess_json_num(l->lambda));
    json_object_set_new(x, "calibrated_ue_per_kN", num_array(l->g_ue_kN, ic->n_nodes));
    json_object_set_new(x, "model_ue_per_kN", num_array(l->model_ue_kN, ic->n_nodes));
    json_array_append_new(jl, x);
  }
  json_object_set_new(o, "lines", jl);
  return o;
}

static double jnum(const json_t *v) { return json_is_number(v) ? json_number_value(v) : NAN; }

/* the array a of n numbers into v (NAN for null); false when its size differs */
static bool read_array(const json_t *a, double *v, size_t n) {
  if (!json_is_array(a) || json_array_size(a) != n) return false;
  for (size_t i = 0; i < n; i++)
    v[i] = jnum(json_array_get(a, i));
  return true;
}

sw_status_t assess_infl_from_json(sw_ctx_t *ctx, const json_t *o, sw_infl_calibration_t *ic) {
  memset(ic, 0, sizeof *ic);
  ic->lines_temperature_c = NAN;
  if (!o || json_is_null(o)) return SW_OK; /* a calibration stored before: none */
  const json_t *jn = json_object_get(o, "node_m"), *jl = json_object_get(o, "lines");
  if (!json_is_object(o) || !json_is_array(jn) || !json_is_array(jl) || json_array_size(jn) < 2 ||
      json_array_size(jn) > 4096)
    return sw_fail(ctx, SW_EDATA, "calibration: \"influence_lines\" lacks its nodes or lines");
  size_t K = json_array_size(jn), nl = json_array_size(jl);
  ic->n_passages = (size_t)json_integer_value(json_object_get(o, "passages"));
  snprintf(ic->load_basis, sizeof ic->load_basis, "%s",
           json_string_value(json_object_get(o, "load_basis"))
               ? json_string_value(json_object_get(o, "load_basis"))
               : "");
  snprintf(ic->note, sizeof ic->note, "%s",
           json_string_value(json_object_get(o, "note")) ? json_string_value(json_object_get(o, "note"))
                                                         : "");
  ic->model_ratio = jnum(json_object_get(o, "model_ratio"));
  /* calibrations before the weighing's temperature have none: NAN, not corrected */
  ic->lines_temperature_c = jnum(json_object_get(o, "lines_temperature_c"));
  ic->node_m = sw_calloc(ctx, K, sizeof *ic->node_m);
  ic->wheel_share = sw_calloc(ctx, K, sizeof *ic->wheel_share);
  ic->line = sw_calloc(ctx, nl ? nl : 1, sizeof *ic->line);
  if (!ic->node_m || !ic->wheel_share || !ic->line) {
    sw_infl_calibration_free(ic);
    return SW_ENOMEM;
  }
  ic->n_nodes = K;
  ic->n_lines = nl;
  read_array(jn, ic->node_m, K);
  /* calibrations before the wheels' load pattern have none: 1 */
  if (!read_array(json_object_get(o, "wheel_share"), ic->wheel_share, K))
    for (size_t i = 0; i < K; i++)
      ic->wheel_share[i] = 1;
  for (size_t j = 0; j < nl; j++) {
    const json_t *x = json_array_get(jl, j);
    sw_infl_line_t *l = &ic->line[j];
    const char *sensor = json_string_value(json_object_get(x, "sensor"));
    const char *chosen = json_string_value(json_object_get(x, "chosen"));
    l->g_ue_kN = sw_calloc(ctx, K, sizeof(double));
    l->model_ue_kN = sw_calloc(ctx, K, sizeof(double));
    if (!l->g_ue_kN || !l->model_ue_kN) {
      sw_infl_calibration_free(ic);
      return SW_ENOMEM;
    }
    if (!sensor || !chosen || !read_array(json_object_get(x, "calibrated_ue_per_kN"), l->g_ue_kN, K) ||
        !read_array(json_object_get(x, "model_ue_per_kN"), l->model_ue_kN, K)) {
      sw_infl_calibration_free(ic);
      return sw_fail(ctx, SW_EDATA, "calibration: influence line %zu lacks its sensor, choice or values",
                     j + 1);
    }
    snprintf(l->sensor, SW_ID_MAX, "%s", sensor);
    l->calibrated = strcmp(chosen, "calibrated") == 0;
    l->n_passages = (size_t)json_integer_value(json_object_get(x, "passages"));
    l->cv_model_ue = jnum(json_object_get(x, "cv_model_ue"));
    l->cv_cal_ue = jnum(json_object_get(x, "cv_calibrated_ue"));
    l->scale_ratio = jnum(json_object_get(x, "scale_ratio"));
    l->shape_pct = jnum(json_object_get(x, "shape_pct"));
    l->lambda = jnum(json_object_get(x, "lambda"));
  }
  return SW_OK;
}
