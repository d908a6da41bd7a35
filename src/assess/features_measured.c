/* A train in no library, measured from the strain (stages 9 to 11 of
 * sw_extract_features, features.c): the speed and direction from the gauge-pair
 * lags or the axle kinks, the axles from the kinks, their layout refitted to the
 * strain (measure_layout), the axles grouped into bogies and vehicles. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "features-private.h"
#include <lapacke.h>

/* Relative step of the coarse and fine speed grids. */
#define COARSE_STEP 0.015
#define FINE_STEP 0.0005
/* Sensors closer than this to a bearing are left out of the axle timing: the
 * rail's load transfer (±1.2 m) and the overhang blur the kink there. */
#define TIMING_END_MARGIN_M 2.5
/* Largest speed correction a recognised axle pattern may make (±3 %). */
#define PATTERN_SCALE 0.03
/* The layout fit of a measured train (measure_layout, which says what each is;
 * LAYOUT_MAX_CH, LAYOUT_MIN_LOAD and LAYOUT_PAD_S: features-private.h). */
#define LAYOUT_STEP_M 0.1
#define LAYOUT_MAX_IT 8
#define LAYOUT_FTOL 1e-3
#define LAYOUT_SPLIT 1.6
#define LAYOUT_ROUNDS 4
#define LAYOUT_SCAN_M 0.4
#define LAYOUT_WINDOW_ROWS 60
#define LAYOUT_MIN_GAIN 0.01
#define LAYOUT_RIDGE 1e-2
#define VIB_KNOT_S 0.4
#define LAYOUT_MAX_AXLE_KN 400.0
/* the Jacobian columns of one sample: τ and P of at most 24 axles on a girder */
#define LAYOUT_MAX_E (2 * 24)

/* Energy of the kink stack for speed v and direction dir over [k0, k1): the sum
 * over channels of kink(t + u/v), squared and summed. */
static double stack_energy(const sw_extractor_t *x, const size_t *chs, size_t nch, size_t n, size_t k0,
                           size_t k1, double v) {
  double E = 0;
  for (size_t k = k0; k < k1; k++) {
    double s = 0;
    for (size_t q = 0; q < nch; q++) {
      size_t c = chs[q];
      s += feat_at(x->kink + c * n, n, (double)k + x->u[c] / v * x->rate_hz);
    }
    E += s * s;
  }
  return E;
}

/* Removes from the kink signals of the healthy channels their projection on the
 * strain mode shapes (at those sensors) of the modes below twice the kink band's
 * upper edge band_hi_hz: k ← k − Ψ (ΨᵀΨ)⁻¹ Ψᵀ k at every sample (modal_proj). */
static sw_status_t remove_modes(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                const size_t *chs, size_t nh, size_t n, double band_hi_hz) {
  size_t nm = 0;
  while (nm < sp->n_modes && nm < PROJ_MAX_M && sp->freq_hz[nm] < 2 * band_hi_hz)
    nm++;
  if (nm == 0 || nh < 2 * nm) return SW_OK;
  double *Psi = sw_calloc(ctx, nh * nm + nh, sizeof(double));
  if (!Psi) return SW_ENOMEM;
  double *vec = Psi + nh * nm;
  /* the kink signals are signed by the fibre (feat_kink_signals): so are the shapes, or a
   * layout with gauges on both sides of the neutral axis keeps its vibration */
  for (size_t q = 0; q < nh; q++) {
    size_t j = (size_t)x->ch_sensor[chs[q]];
    double sg = feat_kink_sign(sp, sp->sensors[j]);
    for (size_t r = 0; r < nm; r++)
      Psi[q * nm + r] = sg * sp->mode_strain[j * sp->n_modes + r];
  }
  modal_proj_t mp;
  /* shapes not independent at these sensors: the signals are left */
  if (feat_modal_proj_init(&mp, Psi, nh, nm))
    for (size_t k = 0; k < n; k++) {
      for (size_t q = 0; q < nh; q++)
        vec[q] = x->kink[chs[q] * n + k];
      feat_modal_proj_apply(&mp, vec, 1);
      for (size_t q = 0; q < nh; q++)
        x->kink[chs[q] * n + k] = vec[q];
    }
  free(Psi);
  return SW_OK;
}

/* Stage 9, no train recognised by its signature: the axle-kink signal of the healthy
 * channels into x->kink, −d²ε/dt² of the band-passed strain; every axle passing a
 * section bends its influence line by the same amount, so each sensor sees the same
 * impulse train, delayed by u/v. The bridge's own vibration is a standing wave, in
 * phase at every sensor but for the mode shape, and with evenly spaced sensors it
 * stacks coherently at false speeds (spatial aliasing); the axle kinks are local:
 * the modes within the kink band are projected out of the sensor vector at every
 * instant (remove_modes). */
sw_status_t feat_kink_signals(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n) {
  sw_status_t st = SW_OK;
  for (size_t q = 0; st == SW_OK && q < nh; q++) {
    size_t c = chs[q];
    double sg = x->sign[c];
    double *kk = x->kink + c * n;
    memcpy(x->tmp, x->y + c * n, n * sizeof *x->tmp);
    st = sw_filter_apply(ctx, x->band, x->tmp, n);
    kk[0] = kk[n - 1] = 0;
    for (size_t k = 1; k + 1 < n; k++)
      kk[k] = -sg * (x->tmp[k + 1] - 2 * x->tmp[k] + x->tmp[k - 1]);
  }
  if (st == SW_OK) st = remove_modes(ctx, x, sp, chs, nh, n, x->opt.kink_band_hi_hz);
  return st;
}

/* Stage 10, no train recognised by its signature: the speed (returned) and the
 * direction (*dir) at which the delay-and-sum stack of the kink signals over samples
 * [w0, w1) is most energetic: a coarse scan with a few sensors in both directions,
 * then a fine scan with all of them and a parabola through the best three. The fine
 * scan runs with x->u as the coarse scan left it (for the last direction scanned,
 * down), not for *dir. */
double feat_kink_speed(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh, size_t nch,
                       size_t n, size_t w0, size_t w1, int *dir) {
  const sw_feature_options_t *o = &x->opt;
  size_t sub[COARSE_SENSORS], nsub = nh < COARSE_SENSORS ? nh : COARSE_SENSORS;
  for (size_t q = 0; q < nsub; q++)
    sub[q] = chs[nsub > 1 ? q * (nh - 1) / (nsub - 1) : 0];
  double best_E = -1, best_v = 0;
  for (int d = 1; d >= -1; d -= 2) {
    feat_travel_distances(x, sp, nch, d);
    for (double vc = o->speed_min_mps; vc <= o->speed_max_mps; vc *= 1 + COARSE_STEP) {
      double E = stack_energy(x, sub, nsub, n, w0, w1, vc);
      if (E > best_E) {
        best_E = E;
        best_v = vc;
        *dir = d;
      }
    }
  }
  double vb = best_v, Eb = -1;
  double lo_v = best_v * (1 - 2 * COARSE_STEP), hi_v = best_v * (1 + 2 * COARSE_STEP);
  double Em = 0, Ep = 0, step_v = best_v * FINE_STEP;
  for (double vc = lo_v; vc <= hi_v; vc += step_v) {
    double E = stack_energy(x, chs, nh, n, w0, w1, vc);
    if (E > Eb) {
      Eb = E;
      vb = vc;
    }
  }
  Em = stack_energy(x, chs, nh, n, w0, w1, vb - step_v);
  Ep = stack_energy(x, chs, nh, n, w0, w1, vb + step_v);
  double den = Em - 2 * Eb + Ep;
  return den < 0 ? vb + 0.5 * step_v * (Em - Ep) / den : vb;
}

/* Axles carry comparable loads: of the np peaks (times peak_t, heights peak_h) those
 * far below the typical one are dropped. Returns how many are left. */
static size_t drop_weak_peaks(double *peak_t, double *peak_h, size_t np) {
  double hs[SW_MAX_AXLES * 2];
  memcpy(hs, peak_h, np * sizeof *hs);
  sw_sort_doubles(hs, np);
  double typical = hs[(np * 3) / 4];
  size_t k = 0;
  for (size_t i = 0; i < np; i++)
    if (peak_h[i] >= 0.3 * typical) {
      peak_t[k] = peak_t[i];
      peak_h[k] = peak_h[i];
      k++;
    }
  return k;
}

/* The healthy channels chs (nh) of a measured train whose sensors lie at least
 * TIMING_END_MARGIN_M from either bearing (span L) into out: an axle crossing a
 * bearing puts a kink of the opposite sign into every sensor's signal, and near a
 * bearing it falls among the kinks of the axles next to it (a bogie's axles are 1.8
 * m apart) and pulls their times. Returns how many; all of them when fewer than two
 * are that far in. */
size_t feat_inner_channels(const sw_extractor_t *x, double L, const size_t *chs, size_t nh, size_t *out) {
  size_t m = 0;
  for (size_t q = 0; q < nh; q++)
    if (x->u[chs[q]] >= TIMING_END_MARGIN_M && x->u[chs[q]] <= L - TIMING_END_MARGIN_M) out[m++] = chs[q];
  if (m >= 2) return m;
  memcpy(out, chs, nh * sizeof *out);
  return nh;
}

/* The robust standard deviation (1.4826 × MAD) of the kink stack at speed v over the
 * samples [k0, k1) (the quiet record before a passage: its noise alone). */
double feat_stack_noise(sw_extractor_t *x, const size_t *chs, size_t nh, size_t n, size_t k0, size_t k1,
                        double v) {
  if (k1 < k0 + 10) return NAN;
  for (size_t k = k0; k < k1; k++) {
    double s = 0;
    for (size_t q = 0; q < nh; q++)
      s += feat_at(x->kink + chs[q] * n, n, (double)k + x->u[chs[q]] / v * x->rate_hz);
    x->tmp[k - k0] = fabs(s);
  }
  return 1.4826 * feat_select_kth(x->tmp, k1 - k0, (k1 - k0) / 2);
}

/* The axles as the peaks of the kink stack at the entry bearing (speed v, samples
 * [w0, w1)), the largest within gap samples on either side, comparable in height,
 * above 4 noise levels (noise: the stack's own spread over the window when NAN):
 * their times into peak_t (room for 2·SW_MAX_AXLES). Returns how many, 0 when none
 * or more than SW_MAX_AXLES (an unknown train on a noisy record). */
static size_t kink_peaks(sw_extractor_t *x, const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1,
                         double v, size_t gap, double noise, double *peak_t) {
  double Ts = 1.0 / x->rate_hz;
  double *S = x->stack;
  for (size_t k = 0; k < n; k++) {
    double s = 0;
    if (k >= w0 && k < w1)
      for (size_t q = 0; q < nh; q++)
        s += feat_at(x->kink + chs[q] * n, n, (double)k + x->u[chs[q]] / v * x->rate_hz);
    S[k] = s;
  }
  for (size_t k = w0; k < w1; k++)
    x->tmp[k - w0] = fabs(S[k]);
  double sS = isfinite(noise) ? noise : 1.4826 * feat_select_kth(x->tmp, w1 - w0, (w1 - w0) / 2);
  double peak_h[SW_MAX_AXLES * 2];
  size_t np = 0;
  for (size_t k = w0 + 1; k + 1 < w1 && np < SW_MAX_AXLES * 2; k++) {
    if (!(S[k] > 4 * sS && S[k] >= S[k - 1] && S[k] > S[k + 1])) continue;
    /* the largest within the minimum gap on either side */
    int keep = 1;
    for (size_t j = k > gap ? k - gap : 0; j <= k + gap && j < w1; j++)
      if (j != k && S[j] > S[k]) keep = 0;
    if (!keep) continue;
    double a = S[k - 1], b = S[k], c = S[k + 1], d2 = a - 2 * b + c;
    peak_t[np] = ((double)k + (d2 < 0 ? 0.5 * (a - c) / d2 : 0)) * Ts;
    peak_h[np] = b;
    np++;
  }
  if (np) np = drop_weak_peaks(peak_t, peak_h, np);
  if (np < 1 || np > SW_MAX_AXLES) np = 0;
  return np;
}

/* Where the kink kk (n samples) peaks within half samples of the fractional sample
 * tau: *tk its time (parabola through the best three); false when the window leaves
 * the record or holds no peak. */
static bool kink_peak_time(const double *kk, size_t n, double tau, size_t half, double Ts, double *tk) {
  long c0 = (long)floor(tau) - (long)half, c1 = (long)ceil(tau) + (long)half;
  if (c0 < 1 || c1 + 1 >= (long)n) return false;
  long kb2 = c0;
  for (long k = c0; k <= c1; k++)
    if (kk[k] > kk[kb2]) kb2 = k;
  if (kb2 == c0 || kb2 == c1 || kk[kb2] <= 0) return false; /* no peak inside the window */
  double a1 = kk[kb2 - 1], b1 = kk[kb2], c2 = kk[kb2 + 1], d2 = a1 - 2 * b1 + c2;
  *tk = ((double)kb2 + (d2 < 0 ? 0.5 * (a1 - c2) / d2 : 0)) * Ts;
  return true;
}

/* One stage of the axle-timing fit over the np axles (times peak_t at speed v) and
 * the healthy channels away from the girder ends: stage 0 sums per axle Σ t, Σ u and
 * the count into tj_sum (3 per axle); stage 1 adds Σ (u − ū)(t − t̄) to *sxy and
 * Σ (u − ū)² to *sxx about each axle's means from stage 0. */
static void timing_sums(const sw_extractor_t *x, const size_t *chs, size_t nh, size_t n, double L,
                        size_t half, size_t np, const double *peak_t, double v, int stage, double *tj_sum,
                        double *sxy, double *sxx) {
  double Ts = 1.0 / x->rate_hz;
  for (size_t a = 0; a < np; a++) {
    double mu = tj_sum[3 * a + 2] > 0 ? tj_sum[3 * a + 1] / tj_sum[3 * a + 2] : 0;
    double mt = tj_sum[3 * a + 2] > 0 ? tj_sum[3 * a] / tj_sum[3 * a + 2] : 0;
    for (size_t q = 0; q < nh; q++) {
      size_t c = chs[q];
      /* near the girder ends the rail hands the load over and the kink is
       * not a clean one: those sensors are left out of the timing */
      if (x->u[c] < TIMING_END_MARGIN_M || x->u[c] > L - TIMING_END_MARGIN_M) continue;
      double tau = (peak_t[a] + x->u[c] / v) / Ts, tk;
      if (!kink_peak_time(x->kink + c * n, n, tau, half, Ts, &tk)) continue;
      if (stage == 0) {
        tj_sum[3 * a] += tk;
        tj_sum[3 * a + 1] += x->u[c];
        tj_sum[3 * a + 2] += 1;
      } else {
        *sxy += (x->u[c] - mu) * (tk - mt);
        *sxx += (x->u[c] - mu) * (x->u[c] - mu);
      }
    }
  }
}

/* The speed v refined by the timing of every axle at every sensor: each kink is
 * located near t_j + u/v, and t_js = t_j + u_s·p is fitted by least squares for the
 * slowness p = 1/v (one shared) and the passage times t_j (one per axle, refined in
 * peak_t); two passes, a pass kept only within 10 % of the speed before it. Returns
 * the speed. */
static double refine_speed(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                           size_t n, size_t gap, size_t np, double *peak_t, double v) {
  for (int pass = 0; pass < 2; pass++) {
    double sxy = 0, sxx = 0;
    double *tj_sum = x->pred; /* per axle: Σ t, Σ u, count */
    memset(tj_sum, 0, 3 * np * sizeof(double));
    size_t half = gap / 2 > 1 ? gap / 2 : 1;
    for (int stage = 0; stage < 2; stage++)
      timing_sums(x, chs, nh, n, sp->span_m, half, np, peak_t, v, stage, tj_sum, &sxy, &sxx);
    if (!(sxx > 0) || !(sxy > 0)) break;
    double pslow = sxy / sxx;
    double vn = 1.0 / pslow;
    if (!(vn > 0.9 * v && vn < 1.1 * v)) break; /* the refinement must stay near the scan */
    v = vn;
    for (size_t a = 0; a < np; a++)
      if (tj_sum[3 * a + 2] > 0)
        peak_t[a] = tj_sum[3 * a] / tj_sum[3 * a + 2] - pslow * tj_sum[3 * a + 1] / tj_sum[3 * a + 2];
  }
  return v;
}

/* The train: the library pattern closest to the np axles found (f->axle_m). The axle
 * positions are v·Δt, so a small speed error scales them: each pattern is compared
 * at its best scale s = Σ d_T·d / Σ d² (within ±PATTERN_SCALE), and the recognised
 * train's exact geometry then corrects the speed (*v, f->speed_mps) and the axles by
 * s. Sets f->train_match, and f->train when the match is close enough. Returns the
 * closest pattern, NULL if none compares. */
static const pattern_t *closest_pattern(const sw_extractor_t *x, size_t np, double *v,
                                        sw_passage_features_t *f) {
  const pattern_t *bp = NULL;
  double best_rms = INFINITY, best_scale = 1;
  for (size_t i = 0; i < x->n_pat; i++) {
    const pattern_t *p = &x->pat[i];
    if (p->n != np || np < 2) continue;
    double sdd = 0, std = 0;
    for (size_t j = 0; j < np; j++) {
      sdd += f->axle_m[j] * f->axle_m[j];
      std += p->axle_m[j] * f->axle_m[j];
    }
    double sc = sdd > 0 ? std / sdd : 1;
    if (fabs(sc - 1) > PATTERN_SCALE) continue;
    double ss = 0;
    for (size_t j = 0; j < np; j++)
      ss += (p->axle_m[j] - sc * f->axle_m[j]) * (p->axle_m[j] - sc * f->axle_m[j]);
    double rms = sqrt(ss / (double)np);
    if (rms < best_rms) {
      best_rms = rms;
      best_scale = sc;
      bp = p;
    }
  }
  f->train_match = bp ? best_rms : NAN;
  if (bp && best_rms <= x->opt.train_match_m) {
    snprintf(f->train, sizeof f->train, "%s", bp->name);
    *v *= best_scale;
    f->speed_mps = *v;
    for (size_t j = 0; j < np; j++)
      f->axle_m[j] *= best_scale;
  }
  return bp;
}

/* Stage 11, no train recognised by its signature: the axles from the kinks at speed
 * *v over samples [w0, w1) (kink_peaks), the speed refined by their timing
 * (refine_speed), the train recognised by their pattern (closest_pattern); noise: the
 * kink stack's noise (NAN: from the window itself, kink_peaks). Fills f's
 * speed, axles and train; *bp gets the closest pattern (left alone without axles).
 * Returns the number of axles (0: none found), their times at the entry bearing in
 * peak_t. */
size_t feat_axles_from_kinks(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                             size_t n, size_t w0, size_t w1, double *v, double noise,
                             sw_passage_features_t *f, double *peak_t, const pattern_t **bp) {
  size_t gap = (size_t)ceil(x->opt.axle_min_gap_m / *v * x->rate_hz);
  size_t np = kink_peaks(x, chs, nh, n, w0, w1, *v, gap, noise, peak_t);
  if (!np) return 0;
  /* a measured speed (noise given: from the lags) is the better one */
  if (!isfinite(noise)) *v = refine_speed(x, sp, chs, nh, n, gap, np, peak_t, *v);
  f->speed_mps = *v;
  f->n_axles = (unsigned)np;
  for (size_t i = 0; i < np; i++)
    f->axle_m[i] = *v * (peak_t[i] - peak_t[0]);
  *bp = closest_pattern(x, np, v, f);
  return np;
}

/* Stage 11, no train recognised by its signature, axles by deconvolution
 * (feat_deconv_axles): the np axles at passage times t_d with loads P_d (kN) at speed *v
 * into f and peak_t, the train recognised by their pattern (closest_pattern, which
 * may correct *v); *bp gets the closest pattern. Returns np. */
size_t feat_axles_from_deconv(const sw_extractor_t *x, size_t np, const double *t_d, const double *P_d,
                              double *v, sw_passage_features_t *f, double *peak_t, const pattern_t **bp) {
  f->speed_mps = *v;
  f->n_axles = (unsigned)np;
  for (size_t a = 0; a < np; a++) {
    peak_t[a] = t_d[a];
    f->axle_m[a] = *v * (t_d[a] - t_d[0]);
    f->axle_load_N[a] = 1e3 * P_d[a];
  }
  *bp = closest_pattern(x, np, v, f);
  return np;
}

/* ---- the speed from the gauge-pair lags; the layout of a measured train ---- */

/* The lag speed. Sensors within LAG_SITE_TOL_M along the span are one section, and
 * sensors nearer the neutral axis than LAG_MIN_LEVER_M are left out (their strain is
 * weak and its sign uncertain). */
#define LAG_SITE_TOL_M 0.05
#define LAG_MIN_LEVER_M 0.2
/* The half-width of a section's curvature second difference: the one nearest
 * LAG_H_TARGET_M (a bogie's length: its axles make one hat) between LAG_H_MIN_M
 * and a quarter of the span. */
#define LAG_H_TARGET_M 2.5
#define LAG_H_MIN_M 0.5
/* The lags are searched at about LAG_COARSE_HZ, then refined at the full rate. */
#define LAG_COARSE_HZ 50.0
/* Pairs of sections at least this share of the span apart (and one half-width),
 * correlated at least LAG_MIN_CORR at their lag; of more than LAG_MAX_PAIRS the
 * farthest apart (the most precise; and the cost: a pair's lags are searched down
 * to the lowest speed), so a measured passage costs at most about twice a known
 * train's on the preset's 32 gauges. */
#define LAG_MIN_DX_SHARE 0.15
#define LAG_MIN_CORR 0.5
#define LAG_MAX_PAIRS 32
/* A pair's speed within 3 robust standard deviations or this share of the median
 * (whichever is wider) is kept for the mean. */
#define LAG_INLIER_REL 0.03
/* Vehicles: bogie gaps split into within-vehicle and between-vehicle ones where the
 * two groups' geometric means are at least this ratio apart (feat_group_axles). */
#define VEHICLE_GAP_RATIO 1.25
/* The scale of a measured train's kinks: a third of the shortest axle spacing of
 * ordinary stock (1.8 m), so the kinks of a bogie's axles stay apart. */
#define KINK_SCALE_M 0.6

/* The sections of the lag speed: the distinct positions of the healthy channels that
 * are away from the neutral axis, each with its curvature over the samples [w0, w0 +
 * nw) into C (section-major): κ = Σ z y / Σ z² over its sensors (y the quasi-static
 * strain, z the lever arm z_na − z_fibre, so compression gauges above the neutral axis
 * count with their sign). xs gets the positions, ascending (C's rows in that order).
 * Returns how many. */
static size_t lag_sections(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                           size_t n, size_t w0, size_t nw, double *xs, double *wsum, double *C) {
  size_t ns = 0;
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    const sw_sensor_model_t *sm = sp->sensors[x->ch_sensor[c]];
    double lever = sp->healthy.z_na_m - sm->fibre_z_m;
    if (fabs(lever) < LAG_MIN_LEVER_M) continue;
    size_t s = 0;
    while (s < ns && fabs(xs[s] - sm->x_m) > LAG_SITE_TOL_M)
      s++;
    if (s == ns) {
      /* keep the sections in ascending order: shift the later ones up */
      while (s > 0 && xs[s - 1] > sm->x_m) {
        xs[s] = xs[s - 1];
        wsum[s] = wsum[s - 1];
        memcpy(C + s * nw, C + (s - 1) * nw, nw * sizeof *C);
        s--;
      }
      xs[s] = sm->x_m;
      wsum[s] = 0;
      memset(C + s * nw, 0, nw * sizeof *C);
      ns++;
    }
    const double *yl = x->yl + c * n + w0;
    for (size_t k = 0; k < nw; k++)
      C[s * nw + k] += lever * yl[k];
    wsum[s] += lever * lever;
  }
  for (size_t s = 0; s < ns; s++)
    for (size_t k = 0; k < nw; k++)
      C[s * nw + k] /= wsum[s];
  return ns;
}

/* The curvature second differences: for each section b with sections a and c at
 * b ∓ h (h nearest LAG_H_TARGET_M), D_b = κ_b − (w_a κ_a + w_c κ_c), the linear
 * interpolation of its neighbours taken off. The bending moment is R_A·x − Σ P (x −
 * p)⁺: the reaction's part is linear in x and drops out, so D_b is the sum of one hat
 * per axle between a and c, peaking as the axle passes b — the same at every section
 * of the same h, shifted by the travel time. No bearing and no first-mode vibration
 * (smooth along the span) is left in it. Into D (triplet-major, nw each); th and tx
 * get each one's h and position. Returns how many. */
static size_t lag_triplets(const double *xs, size_t ns, const double *C, size_t nw, double L, double *D,
                           double *th, double *tx) {
  size_t nt = 0;
  for (size_t b = 1; b + 1 < ns; b++) {
    size_t ba = 0, bc = 0;
    double best = INFINITY;
    for (size_t a = 0; a < b; a++) {
      double h = xs[b] - xs[a];
      if (h < LAG_H_MIN_M || h > 0.25 * L) continue;
      for (size_t c = b + 1; c < ns; c++) {
        if (fabs(xs[c] - xs[b] - h) > LAG_SITE_TOL_M) continue;
        double bad = fabs(log(h / LAG_H_TARGET_M));
        if (bad < best) best = bad, ba = a, bc = c;
      }
    }
    if (!isfinite(best)) continue;
    double wa = (xs[bc] - xs[b]) / (xs[bc] - xs[ba]), wc = 1 - wa;
    for (size_t k = 0; k < nw; k++)
      D[nt * nw + k] = C[b * nw + k] - wa * C[ba * nw + k] - wc * C[bc * nw + k];
    th[nt] = 0.5 * (xs[bc] - xs[ba]);
    tx[nt] = xs[b];
    nt++;
  }
  return nt;
}

/* Σ_k a[k] b[k + m] over the n samples where both exist. */
static double xcorr_at(const double *a, const double *b, size_t n, long m) {
  double s = 0;
  size_t k0 = m < 0 ? (size_t)(-m) : 0, k1 = m > 0 ? n - (size_t)m : n;
  for (size_t k = k0; k < k1; k++)
    s += a[k] * b[(size_t)((long)k + m)];
  return s;
}

/* The lag (samples, fractional, signed: > 0 when b follows a) of the pair of
 * triplets a, b (nw samples at the full rate, their energies ea and eb; nd decimated
 * by dec, at most LAG_MAX_DEC) whose sections are dx apart, searched between dx/vmax
 * and dx/vmin both ways on the decimated signals, refined at the full rate (parabola
 * through the best three); *r its correlation coefficient. 0 when none is found. */
#define LAG_MAX_DEC 64
static double pair_lag(const double *Da, const double *Db, size_t nw, double ea, double eb, const double *da,
                       const double *db, size_t nd, size_t dec, double Ts, double dx, double vmin,
                       double vmax, double *r) {
  *r = 0;
  if (dec > LAG_MAX_DEC) return 0;
  double Tc = (double)dec * Ts;
  long m_lo = (long)floor(dx / vmax / Tc), m_hi = (long)ceil(dx / vmin / Tc);
  if (m_hi > (long)nd - 2) m_hi = (long)nd - 2;
  if (m_hi < m_lo) return 0;
  double best = -INFINITY;
  long bm = 0;
  for (long s = -1; s <= 1; s += 2)
    for (long m = m_lo; m <= m_hi; m++) {
      double c = xcorr_at(da, db, nd, s * m);
      if (c > best) best = c, bm = s * m;
    }
  /* the full rate, within a coarse sample of the coarse lag */
  long f_lo = bm * (long)dec - (long)dec, f_hi = bm * (long)dec + (long)dec;
  double fb = -INFINITY, cf[2 * LAG_MAX_DEC + 1];
  long bf = 0;
  for (long m = f_lo; m <= f_hi; m++) {
    double c = cf[m - f_lo] = xcorr_at(Da, Db, nw, m);
    if (c > fb) fb = c, bf = m;
  }
  if (bf == f_lo || bf == f_hi) return 0; /* no peak inside */
  double fm = cf[bf - 1 - f_lo], fp = cf[bf + 1 - f_lo];
  *r = ea > 0 && eb > 0 ? fb / sqrt(ea * eb) : 0;
  double d2 = fm - 2 * fb + fp;
  return (double)bf + (d2 < 0 ? 0.5 * (fm - fp) / d2 : 0);
}

/* The weighted median of v[0..n) (weights w, ord scratch for n indices). */
static double weighted_median(const double *v, const double *w, size_t n, size_t *ord) {
  for (size_t i = 0; i < n; i++) {
    size_t j = i;
    while (j > 0 && v[ord[j - 1]] > v[i]) {
      ord[j] = ord[j - 1];
      j--;
    }
    ord[j] = i;
  }
  double W = 0, acc = 0;
  for (size_t i = 0; i < n; i++)
    W += w[i];
  for (size_t i = 0; i < n; i++) {
    acc += w[ord[i]];
    if (acc >= 0.5 * W) return v[ord[i]];
  }
  return n ? v[ord[n - 1]] : NAN;
}

/* The pairs of the lag speed: each one's speed (signed: + up), weight, its sections'
 * distance and its two triplets. */
typedef struct lag_pairs {
  double v[LAG_MAX_PAIRS], w[LAG_MAX_PAIRS], dx[LAG_MAX_PAIRS];
  size_t a[LAG_MAX_PAIRS], b[LAG_MAX_PAIRS];
  size_t n;
} lag_pairs_t;

/* Whether pair i of p is kept for the mean: within tol of the median med, and the same
 * way. */
static bool lag_inlier(const lag_pairs_t *p, size_t i, double med, double tol) {
  return fabs(p->v[i] - med) <= tol && p->v[i] * med > 0;
}

/* The speeds of the pairs p combined: the weighted median, the pairs within
 * max(3σ, LAG_INLIER_REL) of it (σ 1.4826 × the weighted median absolute deviation)
 * averaged with their weights. The uncertainty: a pair's speed error is v² (e_b −
 * e_a) / Δx for the timing errors e of its two triplets, and the pairs share
 * triplets (the farthest pairs are a few triplets at either end of the span, each in
 * many pairs), so their spread over √n is too small. The timing errors' variance
 * σ_e² is taken from the pairs' spread (Σ r_i² Δx_i² / (2 v⁴ (n − 1)) over the n
 * kept), the mean's variance as σ_e² v⁴ Σ_t g_t² / W², g_t = Σ_i ±w_i / Δx_i over
 * the pairs i with triplet t (+ as b, − as a), W = Σ w_i. dev and ord (a pair each)
 * and g (nt) are scratch. */
static void combine_pair_speeds(const lag_pairs_t *p, size_t nt, double *dev, size_t *ord, double *g,
                                lag_result_t *res) {
  size_t np = p->n;
  double med = weighted_median(p->v, p->w, np, ord);
  for (size_t i = 0; i < np; i++)
    dev[i] = fabs(p->v[i] - med);
  double sig = 1.4826 * weighted_median(dev, p->w, np, ord);
  double tol = fmax(3 * sig, LAG_INLIER_REL * fabs(med));
  double sw = 0, sw2 = 0, swv = 0;
  size_t nin = 0;
  for (size_t i = 0; i < np; i++)
    if (lag_inlier(p, i, med, tol)) sw += p->w[i], sw2 += p->w[i] * p->w[i], swv += p->w[i] * p->v[i], nin++;
  if (nin < 2 || !(sw > 0)) return;
  double mean = swv / sw, v4 = mean * mean * mean * mean, e2 = 0, var = 0;
  memset(g, 0, nt * sizeof *g);
  for (size_t i = 0; i < np; i++)
    if (lag_inlier(p, i, med, tol)) {
      double r = p->v[i] - mean;
      var += p->w[i] * r * r;
      e2 += r * r * p->dx[i] * p->dx[i];
      g[p->b[i]] += p->w[i] / p->dx[i];
      g[p->a[i]] -= p->w[i] / p->dx[i];
    }
  e2 /= 2 * v4 * (double)(nin - 1);
  double gg = 0;
  for (size_t t = 0; t < nt; t++)
    gg += g[t] * g[t];
  res->ok = 1;
  res->v = fabs(mean);
  res->dir = mean > 0 ? 1 : -1;
  res->u = sqrt(e2 * v4 * gg) / sw;
  res->u_pairs = sqrt(var / sw / fmax(fmin(sw * sw / sw2, (double)(nt - 1)), 1.0));
  res->n_pairs = nin;
}

/* Stage 10, no train recognised by its signature: the speed and direction from the
 * time lags of the passage between sections of the span (lag_sections,
 * lag_triplets): every pair of triplets of the same half-width at least
 * LAG_MIN_DX_SHARE of the span apart is cross-correlated (pair_lag), each lag gives
 * v = Δx/Δt, and the pairs are combined robustly (combine_pair_speeds) with weights
 * Δx²·r (a lag's error is about the same for every pair, so the speed's variance
 * falls as 1/Δx²). res->ok stays 0 when fewer than two pairs agree (fewer than four
 * sections away from the neutral axis, or no correlation): the kinks are left to
 * find the speed. Samples [w0, w1). */
sw_status_t feat_lag_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                           size_t nh, size_t n, size_t w0, size_t w1, lag_result_t *res) {
  memset(res, 0, sizeof *res);
  res->v = res->u = res->u_pairs = NAN;
  const double L = sp->span_m, Ts = 1.0 / x->rate_hz;
  size_t nw = w1 - w0;
  double *xs = sw_calloc(ctx, 5 * nh + LAG_MAX_PAIRS, sizeof(double));
  size_t *ord = sw_calloc(ctx, LAG_MAX_PAIRS, sizeof(size_t));
  lag_pairs_t *pp = sw_calloc(ctx, 1, sizeof *pp);
  if (!xs || !ord || !pp) {
    free(xs);
    free(ord);
    free(pp);
    return SW_ENOMEM;
  }
  double *wsum = xs + nh, *th = xs + 2 * nh, *tx = xs + 3 * nh, *g = xs + 4 * nh;
  double *dev = xs + 5 * nh;
  /* curvature into x->kink, its second differences into x->lag, their decimated
   * copies back into x->kink (free by then) */
  size_t ns = lag_sections(x, sp, chs, nh, n, w0, nw, xs, wsum, x->kink);
  size_t nt = ns >= 4 ? lag_triplets(xs, ns, x->kink, nw, L, x->lag, th, tx) : 0;
  size_t dec = (size_t)fmax(1.0, floor(x->rate_hz / LAG_COARSE_HZ + 0.5)), nd = nw / dec;
  double *te = g; /* each triplet's energy, once for all its pairs (g's room: free by then) */
  for (size_t t = 0; t < nt; t++)
    te[t] = xcorr_at(x->lag + t * nw, x->lag + t * nw, nw, 0);
  for (size_t t = 0; t < nt; t++)
    for (size_t i = 0; i < nd; i++) {
      double s = 0;
      for (size_t k = 0; k < dec; k++)
        s += x->lag[t * nw + i * dec + k];
      x->kink[t * nd + i] = s / (double)dec;
    }
  /* the closest distance of the pairs used: LAG_MIN_DX_SHARE of the span, raised
   * until no more than LAG_MAX_PAIRS are left */
  double dx_min = LAG_MIN_DX_SHARE * L;
  size_t ne = 0;
  double *dxs = nt > 1 ? sw_calloc(ctx, nt * (nt - 1) / 2, sizeof(double)) : NULL;
  for (size_t a = 0; dxs && a < nt; a++)
    for (size_t b = a + 1; b < nt; b++)
      if (fabs(th[a] - th[b]) <= LAG_SITE_TOL_M && tx[b] - tx[a] >= fmax(dx_min, th[a]))
        dxs[ne++] = tx[b] - tx[a];
  if (ne > LAG_MAX_PAIRS) {
    sw_sort_doubles(dxs, ne);
    dx_min = dxs[ne - LAG_MAX_PAIRS];
  }
  free(dxs);
  size_t np = 0;
  for (size_t a = 0; a < nt && np < LAG_MAX_PAIRS; a++)
    for (size_t b = a + 1; b < nt && np < LAG_MAX_PAIRS; b++) {
      double dx = tx[b] - tx[a];
      if (fabs(th[a] - th[b]) > LAG_SITE_TOL_M || dx < fmax(dx_min, th[a])) continue;
      double r = 0;
      double lag =
          pair_lag(x->lag + a * nw, x->lag + b * nw, nw, te[a], te[b], x->kink + a * nd, x->kink + b * nd, nd,
                   dec, Ts, dx, x->opt.speed_min_mps, x->opt.speed_max_mps, &r);
      if (lag == 0 || !(r >= LAG_MIN_CORR)) continue;
      double v = dx / (lag * Ts);
      if (fabs(v) < x->opt.speed_min_mps || fabs(v) > x->opt.speed_max_mps) continue;
      pp->v[np] = v;
      pp->w[np] = dx * dx * r;
      pp->dx[np] = dx;
      pp->a[np] = a;
      pp->b[np] = b;
      np++;
    }
  pp->n = np;
  if (np >= 2) combine_pair_speeds(pp, nt, dev, ord, g, res);
  free(xs);
  free(ord);
  free(pp);
  return SW_OK;
}

/* Stage 10, a measured train: the axle-kink signal of the healthy channels into
 * x->kink at the scale of the speed v: the strain averaged over m samples (the time
 * KINK_SCALE_M of travel takes) and its second difference at lag m, −(s(t+m) −
 * 2s(t) + s(t−m)), signed by the fibre as feat_kink_signals does. A kink of slope change
 * Δ gives Δ·m·Ts against noise σ·√(6/m): the signal-to-noise ratio grows as the
 * scale^1.5, so the scale is as long as keeps the axles of a bogie (1.8 m at the
 * least) apart — a fixed band (feat_kink_signals) is too wide at low speed, where a kink
 * is slow, and too narrow at high speed. The modes below twice 1/(2 m Ts) are
 * projected out (remove_modes). */
sw_status_t feat_scale_kink_signals(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                    const size_t *chs, size_t nh, size_t n, double v) {
  double Ts = 1.0 / x->rate_hz;
  size_t m = (size_t)fmax(1.0, floor(KINK_SCALE_M / v / Ts + 0.5));
  if (3 * m + 2 > n) return SW_OK;
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    double sg = feat_kink_sign(sp, sp->sensors[x->ch_sensor[c]]);
    const double *y = x->y + c * n;
    double *kk = x->kink + c * n, *sm_y = x->tmp;
    /* the moving average over m samples, centred (running sum) */
    double acc = 0;
    size_t h0 = m / 2;
    for (size_t k = 0; k < n; k++) {
      acc += y[k];
      if (k >= m) acc -= y[k - m];
      if (k + 1 >= m) sm_y[k + 1 - m + h0] = acc / (double)m;
    }
    for (size_t k = 0; k < h0; k++)
      sm_y[k] = sm_y[h0];
    for (size_t k = n - m + h0 + 1; k < n; k++)
      sm_y[k] = sm_y[n - m + h0];
    for (size_t k = 0; k < n; k++)
      kk[k] = k >= m && k + m < n ? -sg * (sm_y[k + m] - 2 * sm_y[k] + sm_y[k - m]) : 0;
  }
  return remove_modes(ctx, x, sp, chs, nh, n, 1.0 / (2.0 * (double)m * Ts));
}

/* A measured layout's bogies and vehicles (f->axle_bogie, f->axle_vehicle,
 * f->n_vehicles) from its axle positions f->axle_m. The rule: consecutive axles
 * closer than bogie_max_m are one bogie (so a Co'Co' locomotive's three axles, or a
 * two-axle bogie's two, make one; a two-axle wagon's axles, farther apart, are a
 * bogie each). Between consecutive bogies lies either the gap inside a vehicle (bogie
 * pitch less wheelbase: 6-15 m) or the gap across a coupling (both overhangs: 3.5-6
 * m), and within a train the first are longer than the second: the sorted gaps are
 * split in two groups (Otsu's split of their logarithms), when the groups' geometric
 * means are at least VEHICLE_GAP_RATIO apart; a vehicle
 * is then a run of bogies joined by long gaps (two for a wagon or a railcar's car,
 * three for a B'B'B' locomotive). When the gaps do not fall apart (all alike: an
 * articulated set, or a single gap) they are taken to alternate, the first inside a
 * vehicle. */
#define BOGIE_GAP_RATIO 1.5
/* A measured wheelbase may be this share longer than bogie_max_m: the spacings'
 * error (on the preset's 32 m girder at 40 m/s up to 0.5 m, what its Cramér-Rao
 * bound allows: bench_axle_bound) took a three-car railcar's 2.6 m wheelbases past
 * 3.0 m on 7 of 640 passages, its bogies then split and its 3 cars 4 or 5. */
#define BOGIE_MEASURED_TOL 0.2
void feat_group_axles(double bogie_max_m, sw_passage_features_t *f) {
  size_t na = f->n_axles;
  if (!na) return;
  double first[SW_MAX_AXLES], last[SW_MAX_AXLES], gap[SW_MAX_AXLES], sorted[SW_MAX_AXLES];
  /* a bogie's wheelbase: at most bogie_max_m (and the measurement's tolerance), and
   * at most BOGIE_GAP_RATIO times the median of the gaps under it (most of those are
   * wheelbases), so that a coupling gap of 2.9 m between two wagons' axles is not
   * taken for a bogie's */
  double wb_max = bogie_max_m * (1 + BOGIE_MEASURED_TOL);
  size_t nw = 0;
  for (size_t a = 1; a < na; a++)
    if (f->axle_m[a] - f->axle_m[a - 1] <= wb_max) sorted[nw++] = f->axle_m[a] - f->axle_m[a - 1];
  double wb = wb_max;
  if (nw) {
    sw_sort_doubles(sorted, nw);
    wb = fmin(wb_max, BOGIE_GAP_RATIO * sorted[nw / 2]);
  }
  size_t nb = 0;
  for (size_t a = 0; a < na; a++) {
    if (a == 0 || f->axle_m[a] - f->axle_m[a - 1] > wb) first[nb++] = f->axle_m[a];
    last[nb - 1] = f->axle_m[a];
    f->axle_bogie[a] = (unsigned char)(nb - 1);
  }
  for (size_t k = 0; k + 1 < nb; k++)
    gap[k] = sorted[k] = first[k + 1] - last[k];
  double thr = NAN;
  if (nb > 2) sw_sort_doubles(sorted, nb - 1);
  if (nb > 2 && sorted[0] > 0) {
    /* the split of the sorted gaps' logarithms with the largest variance between the
     * two groups (Otsu's; the largest jump alone took a Co'Co' locomotive's coupling
     * gap of 4.5 m, measured 4.9 m, for a gap inside a vehicle where the wagons'
     * couplings were 3.8 m and their gaps inside 6.2-6.7 m) */
    size_t ng = nb - 1;
    double tot = 0, lo = 0, best = 0, ratio = 0;
    for (size_t k = 0; k < ng; k++)
      tot += log(sorted[k]);
    for (size_t k = 0; k + 1 < ng; k++) {
      lo += log(sorted[k]);
      double n0 = (double)(k + 1), n1 = (double)(ng - k - 1), m0 = lo / n0, m1 = (tot - lo) / n1;
      double between = n0 * n1 * (m1 - m0) * (m1 - m0);
      if (between > best) best = between, ratio = exp(m1 - m0), thr = sqrt(sorted[k] * sorted[k + 1]);
    }
    if (ratio < VEHICLE_GAP_RATIO) thr = NAN;
  }
  unsigned char veh[SW_MAX_AXLES];
  veh[0] = 0;
  for (size_t k = 0; k + 1 < nb; k++) {
    int inside = isfinite(thr) ? gap[k] > thr : k % 2 == 0;
    veh[k + 1] = (unsigned char)(veh[k] + (inside ? 0 : 1));
  }
  for (size_t a = 0; a < na; a++)
    f->axle_vehicle[a] = veh[f->axle_bogie[a]];
  f->n_vehicles = (unsigned)veh[nb - 1] + 1;
}

/* The layout fit of a measured train: the quasi-static strain of up to
 * LAYOUT_MAX_CH healthy channels, sampled every LAYOUT_STEP_M of travel (but no more
 * than LAYOUT_WINDOW_ROWS samples while an axle crosses the span), against
 * Σ_j P_j G_s(v (t − τ_j)) (influence lines per newton), for the passage times τ_j
 * and the loads P_j at once, the girder's first-mode vibration (layout_vibration,
 * measured from the residual before each fit) taken off the strain, strain and
 * lines low-passed wider than lowpass_hz at high speed (layout_band); the speed v
 * is held at the lags' (fitting it too biased it by up to 0.9 % at 20 m/s on the
 * test bridge, five times the lags' error). Levenberg-Marquardt (the normal
 * equations banded, τ and P interleaved; at most LAYOUT_MAX_IT steps, stopped when
 * the objective falls by less than LAYOUT_FTOL of itself), the loads ridged by
 * LAYOUT_RIDGE towards their median, no two axles closer than axle_min_gap_m.
 * Between fits (at most LAYOUT_ROUNDS): with the wider band, the axles heavier than
 * LAYOUT_MAX_AXLE_KN split (layout_split_heavy); the axles under LAYOUT_MIN_LOAD of
 * the median load dropped, a bogie (axles closer than bogie_max_m) carrying
 * LAYOUT_SPLIT − 1 median loads more than it has axles given as many axles as it
 * carries loads, a wheelbase (1.5 axle_min_gap_m) apart (the merged kinks of a
 * bogie's axles: a Co'Co' bogie's three fitted as two; once per place), and an axle
 * added at every local best place of the residual (scanned every LAYOUT_SCAN_M)
 * whose best load is at least LAYOUT_MIN_LOAD of the median and that takes
 * LAYOUT_MIN_GAIN of the squared residual or more. */

/* The data of the layout fit: the channels, the samples and the record. */
typedef struct layout {
  const sw_extractor_t *x;
  const span_infl_t *in;
  double L, Ts;
  int dir;
  size_t ch[LAYOUT_MAX_CH], nc;
  size_t n, k0, k1, step;
  const double *Y; /* the quasi-static strain, channel-major, n each (µε) */
  double *r;       /* residual, nc × n (only the fitted samples) */
  size_t kd;       /* the half-bandwidth of the normal equations of the last pass */
  /* the channels' influence lines as the strain sees them: sampled every v·Ts of the
   * girder from gx0 (gn samples, zero-padded), low-passed as the strain was */
  const double *gf;
  double gx0, gstep;
  size_t gn;
  /* the girder's vibration in its first mode, taken off the strain (layout_vibration):
   * vc (the modal coordinate, per sample) times the mode's strain shape psi at each
   * channel; w1 the mode's circular frequency, 0 for none */
  double *vc, psi[LAYOUT_MAX_CH], w1;
  sw_filter_t *lp; /* the low-pass of Y and gf */
  bool wide;       /* lp is one of the fit's own, wider than lowpass_hz (layout_band) */
} layout_t;

/* G and dG/dx (µε per kN, per m) of channel q's sensor at local x (low-passed as the
 * strain: lf->gf); false off its grid. */
static bool layout_g(const layout_t *lf, size_t q, double xx, double *g, double *gp) {
  double u = (xx - lf->gx0) / lf->gstep;
  if (!(u >= 0) || u >= (double)(lf->gn - 1)) return false;
  size_t i = (size_t)u;
  const double *G = lf->gf + q * lf->gn;
  double fr = u - (double)i;
  *g = (G[i] + fr * (G[i + 1] - G[i])) * 1e9;
  *gp = (G[i + 1] - G[i]) / lf->gstep * 1e9;
  return true;
}

/* One pass over the fitted samples at the parameters th (τ[na], P[na] kN, v): the
 * squared residual (returned), the residuals into lf->r, and when A is given the
 * normal equations A (np × np, np = 2 na, τ_j and P_j at 2j and 2j + 1), b = Jᵀr
 * and their half-bandwidth lf->kd. */
static double layout_pass(layout_t *lf, size_t na, const double *th, double *A, double *b) {
  size_t npar = 2 * na, nc = lf->nc;
  const double *tau = th, *P = th + na;
  double v = th[2 * na], ssr = 0;
  if (A) {
    lf->kd = 1;
    memset(A, 0, npar * npar * sizeof *A);
    memset(b, 0, npar * sizeof *b);
  }
  double xlo = lf->gx0, xhi = lf->gx0 + (double)(lf->gn - 1) * lf->gstep;
  double plo = lf->dir > 0 ? xlo : lf->L - xhi, phi = lf->dir > 0 ? xhi : lf->L - xlo;
  double dxdp = lf->dir > 0 ? 1 : -1;
  /* per sample: the channels' residuals r0 and Jacobian columns E (nc each, for the
   * m parameters id) */
  double r0[LAYOUT_MAX_CH], E[LAYOUT_MAX_E * LAYOUT_MAX_CH];
  size_t id[LAYOUT_MAX_E];
  size_t lo = 0;
  for (size_t k = lf->k0; k < lf->k1; k += lf->step) {
    double t = (double)k * lf->Ts;
    /* the axles are in order of τ: those past the girder are skipped for good */
    while (lo < na && v * (t - tau[lo]) > phi)
      lo++;
    size_t hi = lo;
    while (hi < na && v * (t - tau[hi]) >= plo && 2 * (hi - lo + 1) <= LAYOUT_MAX_E)
      hi++;
    size_t m = 0;
    for (size_t j = lo; j < hi; j++) {
      id[m] = 2 * j; /* interleaved: the normal equations are banded */
      id[m + 1] = 2 * j + 1;
      m += 2;
    }
    if (m >= 2 && id[m - 1] - id[0] > lf->kd) lf->kd = id[m - 1] - id[0];
    for (size_t q = 0; q < nc; q++) {
      double pred = 0;
      for (size_t j = lo, e = 0; j < hi; j++, e += 2) {
        double p = v * (t - tau[j]), g = 0, gp = 0;
        if (!layout_g(lf, q, lf->dir > 0 ? p : lf->L - p, &g, &gp)) g = gp = 0;
        pred += P[j] * g;
        E[e * nc + q] = -P[j] * gp * dxdp * v; /* d/dτ */
        E[(e + 1) * nc + q] = g;               /* d/dP */
      }
      r0[q] = lf->Y[lf->ch[q] * lf->n + k] - pred - lf->psi[q] * lf->vc[k];
    }
    for (size_t q = 0; q < nc; q++) {
      lf->r[q * lf->n + k] = r0[q];
      ssr += r0[q] * r0[q];
    }
    if (!A) continue;
    for (size_t e = 0; e < m; e++) {
      double acc = 0;
      for (size_t q = 0; q < nc; q++)
        acc += E[e * nc + q] * r0[q];
      b[id[e]] += acc;
      for (size_t f2 = 0; f2 <= e; f2++) {
        double a2 = 0;
        for (size_t q = 0; q < nc; q++)
          a2 += E[e * nc + q] * E[f2 * nc + q];
        A[id[e] * npar + id[f2]] += a2;
        if (f2 != e) A[id[f2] * npar + id[e]] += a2;
      }
    }
  }
  return ssr;
}

/* τ and P sorted together by τ (insertion sort: they are nearly in order). */
static void layout_sort(size_t na, double *th) {
  for (size_t i = 1; i < na; i++) {
    double t = th[i], p = th[na + i];
    size_t j = i;
    while (j > 0 && th[j - 1] > t) {
      th[j] = th[j - 1];
      th[na + j] = th[na + j - 1];
      j--;
    }
    th[j] = t;
    th[na + j] = p;
  }
}

/* The median of the na loads th[na..2na) (scratch tmp, na). */
static double layout_median(size_t na, const double *th, double *tmp) {
  return na ? feat_load_median(na, th + na, tmp) : NAN;
}

/* The ridge of the layout fit towards the common load Pm (weight lam per axle):
 * its value at th, and when A is given its terms added to the normal equations. */
static double layout_ridge(size_t na, const double *th, double Pm, double lam, double *A, double *b) {
  size_t npar = 2 * na;
  double pen = 0;
  for (size_t a = 0; a < na; a++) {
    double d = th[na + a] - Pm;
    pen += lam * d * d;
    if (A) {
      A[(2 * a + 1) * npar + 2 * a + 1] += lam;
      b[2 * a + 1] -= lam * d;
    }
  }
  return pen;
}

/* Whether the axles at th (na, in order of τ) keep at least gap_m apart. */
static bool layout_apart(size_t na, const double *th, double gap_m) {
  for (size_t a = 1; a < na; a++)
    if ((th[a] - th[a - 1]) * th[2 * na] < gap_m) return false;
  return true;
}

/* Levenberg-Marquardt on th (τ, P, v) from where it is, the loads ridged by
 * LAYOUT_RIDGE (of the mean diagonal of their normal equations) towards their
 * median, the axles kept axle_min_gap_m apart; work: room for 2 np² + 3 np and na.
 * Returns the squared residual at the end. */
static double layout_lm(layout_t *lf, size_t na, double *th, double *work) {
  size_t npar = 2 * na;
  double *A = work, *M = A + npar * npar, *b = M + npar * npar, *d = b + npar, *tn = d + npar;
  double gap = lf->x->opt.axle_min_gap_m;
  double Pm = layout_median(na, th, tn);
  double ssr = layout_pass(lf, na, th, A, b), mu = 1e-3;
  double lam = 0;
  for (size_t a = 0; a < na; a++)
    lam += A[(2 * a + 1) * npar + 2 * a + 1] / (double)na;
  lam *= LAYOUT_RIDGE;
  double obj = ssr + layout_ridge(na, th, Pm, lam, A, b);
  for (int it = 0; it < LAYOUT_MAX_IT; it++) {
    bool better = false;
    for (int tries = 0; tries < 8 && !better; tries++) {
      /* the damped equations in LAPACK's lower band storage (column-major) */
      size_t kd = lf->kd < npar ? lf->kd : npar - 1, ld = kd + 1;
      for (size_t j = 0; j < npar; j++)
        for (size_t i = j; i < npar && i <= j + kd; i++)
          M[(i - j) + j * ld] = A[i * npar + j] + (i == j ? mu * A[i * npar + i] + 1e-12 : 0);
      memcpy(d, b, npar * sizeof *d);
      lapack_int info = LAPACKE_dpbsv(LAPACK_COL_MAJOR, 'L', (lapack_int)npar, (lapack_int)kd, 1, M,
                                      (lapack_int)ld, d, (lapack_int)npar);
      if (info != 0) {
        mu *= 10;
        continue;
      }
      for (size_t i = 0; i < na; i++) {
        tn[i] = th[i] + d[2 * i];
        tn[na + i] = th[na + i] + d[2 * i + 1];
      }
      tn[2 * na] = th[2 * na];
      layout_sort(na, tn);
      double on = layout_apart(na, tn, gap)
                      ? layout_pass(lf, na, tn, NULL, NULL) + layout_ridge(na, tn, Pm, lam, NULL, NULL)
                      : INFINITY;
      if (on < obj) {
        better = true;
        double gain = obj - on;
        memcpy(th, tn, (npar + 1) * sizeof *th);
        ssr = layout_pass(lf, na, th, A, b);
        obj = ssr + layout_ridge(na, th, Pm, lam, A, b);
        mu = fmax(mu * 0.3, 1e-7);
        if (gain < LAYOUT_FTOL * obj) return ssr;
      } else {
        mu *= 10;
      }
    }
    if (!better) break;
  }
  return layout_pass(lf, na, th, NULL, NULL);
}

/* The axles the residual lf->r (squared sum ssr) wants, at speed v between passage
 * times tlo and thi every LAYOUT_SCAN_M of travel: at each local best place at least
 * axle_min_gap_m from the na axles th and from each other, its load Σ r g / Σ g² at
 * least min_P, its reduction of the squared residual (Σ r g)² / Σ g² at least
 * LAYOUT_MIN_GAIN ssr. Their times and loads into add_t, add_P (room max). Returns
 * how many. */
static size_t layout_scan(const layout_t *lf, size_t na, const double *th, double v, double ssr, double min_P,
                          double tlo, double thi, double *add_t, double *add_P, size_t max) {
  double xlo = lf->gx0, xhi = lf->gx0 + (double)(lf->gn - 1) * lf->gstep;
  double plo = lf->dir > 0 ? xlo : lf->L - xhi, phi = lf->dir > 0 ? xhi : lf->L - xlo;
  double dt = LAYOUT_SCAN_M / v, gap_t = lf->x->opt.axle_min_gap_m / v;
  size_t nadd = 0, near = 0;
  double prev_gain = 0, prev_t = NAN, prev_P = 0;
  bool rising = false;
  for (double tau = tlo; tau <= thi + dt && nadd < max; tau += dt) {
    double s1 = 0, s2 = 0;
    /* not within the shortest axle spacing of an axle there is */
    while (near < na && th[near] < tau - gap_t)
      near++;
    if (tau <= thi && !(near < na && th[near] < tau + gap_t)) {
      double ka = (tau + plo / v) / lf->Ts, kz = (tau + phi / v) / lf->Ts;
      size_t k = lf->k0;
      if (ka > (double)lf->k0) k = lf->k0 + (size_t)ceil((ka - (double)lf->k0) / (double)lf->step) * lf->step;
      for (; k < lf->k1 && (double)k <= kz; k += lf->step) {
        double p = v * ((double)k * lf->Ts - tau);
        for (size_t q = 0; q < lf->nc; q++) {
          double g, gp;
          if (!layout_g(lf, q, lf->dir > 0 ? p : lf->L - p, &g, &gp)) continue;
          s1 += lf->r[q * lf->n + k] * g;
          s2 += g * g;
        }
      }
    }
    double gain = s2 > 0 && s1 > 0 ? s1 * s1 / s2 : 0;
    if (gain < prev_gain && rising && prev_gain >= LAYOUT_MIN_GAIN * ssr && prev_P >= min_P &&
        (nadd == 0 || prev_t - add_t[nadd - 1] >= gap_t)) {
      add_t[nadd] = prev_t;
      add_P[nadd++] = prev_P;
    }
    rising = gain > prev_gain;
    prev_gain = gain;
    prev_t = tau;
    prev_P = s2 > 0 ? s1 / s2 : 0;
  }
  return nadd;
}

/* Axle a of na removed from th (τ, P, v); returns na − 1. */
static size_t layout_drop(size_t na, double *th, size_t a) {
  double tmp[2 * SW_MAX_AXLES + 1];
  size_t m = 0;
  for (size_t i = 0; i < 2 * na + 1; i++)
    if (i != a && i != na + a) tmp[m++] = th[i];
  memcpy(th, tmp, m * sizeof *th);
  return na - 1;
}

/* An axle (τ, P) added to th (τ, P, v) of na, in order; returns na + 1. */
static size_t layout_add(size_t na, double *th, double tau, double P) {
  double v = th[2 * na];
  memmove(th + na + 1, th + na, na * sizeof *th); /* the loads one up */
  th[na] = tau;
  th[2 * na + 1] = P;
  th[2 * na + 2] = v;
  layout_sort(na + 1, th);
  return na + 1;
}

/* lf's influence lines as the quasi-static strain sees them (lf->gf, into gf: room
 * for LAYOUT_MAX_CH × max_samples): the model's sampled every v·Ts of the girder,
 * padded with LAYOUT_PAD_S of zeros either side, low-passed by the strain's own
 * filter lf->lp (an axle's strain is G(v (t − τ)), so filtering it in time is
 * filtering G at this sampling). *ok false when the girder does not fit the
 * workspace at this speed. */
static sw_status_t layout_lines(sw_ctx_t *ctx, sw_extractor_t *x, layout_t *lf, double v, double *gf,
                                bool *ok) {
  const span_infl_t *in = lf->in;
  double step = v * lf->Ts, len = (double)(in->n_grid - 1) * INFL_STEP_M;
  size_t pad = (size_t)ceil(LAYOUT_PAD_S / lf->Ts), ng = (size_t)ceil(len / step) + 1 + 2 * pad;
  *ok = ng <= x->max_samples;
  if (!*ok) return SW_OK;
  lf->gf = gf;
  lf->gx0 = in->x0 - (double)pad * step;
  lf->gstep = step;
  lf->gn = ng;
  for (size_t q = 0; q < lf->nc; q++) {
    double *G = gf + q * ng;
    for (size_t i = 0; i < ng; i++)
      G[i] = feat_infl_at(in, (size_t)x->ch_sensor[lf->ch[q]], lf->gx0 + (double)i * step);
    sw_status_t st = sw_filter_apply(ctx, lf->lp, G, ng);
    if (st != SW_OK) return st;
  }
  return SW_OK;
}

/* The layout fit's first-mode vibration lf->vc from the residual lf->r of the last
 * pass (which has the vibration so far taken off; it is updated, and *ssr, its
 * squared sum, with it): the residual's modal coordinate
 * at each fitted sample, ψᵀr / ψᵀψ, fitted by a narrow band about the mode's
 * frequency, a(t) cos ω₁t + b(t) sin ω₁t with a and b piecewise linear on knots
 * VIB_KNOT_S apart (a band of about ±1/VIB_KNOT_S Hz). The bridge's own vibration is
 * not in the quasi-static lines and pulls the axles (at 40 m/s on the test bridge
 * 3 µε in the first mode against the noise's 0.5 µε); a per-sample projection off
 * the mode's shape (remove_modes) would also take the mode's static part, most of
 * what tells the loads, while the axles' strain is broadband and keeps most of
 * itself out of this narrow band. */
static sw_status_t layout_vibration(sw_ctx_t *ctx, layout_t *lf, double *ssr) {
  double pp = 0;
  for (size_t q = 0; q < lf->nc; q++)
    pp += lf->psi[q] * lf->psi[q];
  if (!(pp > 0) || !(lf->w1 > 0) || lf->k1 <= lf->k0) return SW_OK;
  double t0 = (double)lf->k0 * lf->Ts;
  /* a and b at each knot, interleaved: each sample touches two knots, a band of 3 */
  size_t nk = (size_t)floor((double)(lf->k1 - lf->k0) * lf->Ts / VIB_KNOT_S) + 2, npar = 2 * nk, kd = 3,
         ld = kd + 1;
  double *M = sw_calloc(ctx, ld * npar + npar, sizeof(double));
  if (!M) return SW_ENOMEM;
  double *b = M + ld * npar;
  /* cos ω₁t and sin ω₁t turned on by a rotation from sample to fitted sample */
  double rc = cos(lf->w1 * (double)lf->step * lf->Ts), rs = sin(lf->w1 * (double)lf->step * lf->Ts);
  double cw = cos(lf->w1 * t0), sw = sin(lf->w1 * t0), cw0 = cw, sw0 = sw;
  for (size_t k = lf->k0; k < lf->k1; k += lf->step) {
    double c = lf->vc[k], t = (double)k * lf->Ts;
    for (size_t q = 0; q < lf->nc; q++)
      c += lf->psi[q] * lf->r[q * lf->n + k] / pp;
    double u = (t - t0) / VIB_KNOT_S, fr = u - floor(u);
    size_t i = (size_t)u;
    double e[4] = {(1 - fr) * cw, (1 - fr) * sw, fr * cw, fr * sw};
    for (size_t a = 0; a < 4; a++) {
      b[2 * i + a] += e[a] * c;
      for (size_t a2 = a; a2 < 4; a2++) /* LAPACK's lower band storage, column-major */
        M[(a2 - a) + (2 * i + a) * ld] += e[a] * e[a2];
    }
    double cn = cw * rc - sw * rs;
    sw = sw * rc + cw * rs;
    cw = cn;
  }
  /* a light ridge: a knot no sample reaches is held at 0 */
  for (size_t j = 0; j < npar; j++)
    M[j * ld] += 1e-9 + 1e-6 * M[j * ld];
  lapack_int info = LAPACKE_dpbsv(LAPACK_COL_MAJOR, 'L', (lapack_int)npar, (lapack_int)kd, 1, M,
                                  (lapack_int)ld, b, (lapack_int)npar);
  /* the new vibration, and the residual with it instead of the old */
  double sum = 0;
  cw = cw0;
  sw = sw0;
  for (size_t k = lf->k0; info == 0 && k < lf->k1; k += lf->step) {
    double t = (double)k * lf->Ts, u = (t - t0) / VIB_KNOT_S, fr = u - floor(u);
    size_t i = (size_t)u;
    double vn = (1 - fr) * (b[2 * i] * cw + b[2 * i + 1] * sw) + fr * (b[2 * i + 2] * cw + b[2 * i + 3] * sw);
    for (size_t q = 0; q < lf->nc; q++) {
      double *r = &lf->r[q * lf->n + k];
      *r += lf->psi[q] * (lf->vc[k] - vn);
      sum += *r * *r;
    }
    lf->vc[k] = vn;
    double cn = cw * rc - sw * rs;
    sw = sw * rc + cw * rs;
    cw = cn;
  }
  if (info == 0) *ssr = sum;
  free(M);
  return SW_OK;
}

/* The strain lf's fit sees at speed v (lf->Y, lf->lp): the quasi-static strain
 * x->yl, low-passed at lowpass_hz, while that keeps the kinks of axles
 * axle_min_gap_m apart, v / axle_min_gap_m, within twice its band (up to 48 m/s
 * with the defaults); above, the strain of the fitted channels over samples
 * [w0, w1) and LAYOUT_PAD_S either side low-passed again by the narrowest of the
 * fit's own low-passes that reaches v / axle_min_gap_m (the widest when none does)
 * into x->yf. At 80 m/s on the test bridge 20 Hz spans 4 m of travel: a bogie's
 * axles and the bogies either side of a coupling merge; at 40 m/s a wider band
 * gained nothing measurable (spacings 0.20 and 0.26 m against 0.22 and 0.24 m). */
static sw_status_t layout_band(sw_ctx_t *ctx, sw_extractor_t *x, layout_t *lf, double v, size_t w0,
                               size_t w1) {
  int b = feat_fit_band(x, v);
  lf->lp = x->lp;
  lf->Y = x->yl;
  if (b < 0) return SW_OK;
  lf->lp = x->fit_lp[b];
  lf->Y = x->yf;
  lf->wide = true;
  return feat_lowpass_yf(ctx, x, lf->lp, lf->ch, lf->nc, lf->n, w0, w1);
}

/* Axles of the fit th (τ, P kN, v; na of them) heavier than LAYOUT_MAX_AXLE_KN
 * (40.8 t, above the heaviest axle loads in service) are merged axles: each is
 * given ceil(P / LAYOUT_MAX_AXLE_KN) axles, a wheelbase (1.5 axle_min_gap_m) apart
 * about it, sharing its load. The bogie rule measures against the median load,
 * which does not see them when most axles are merged (at 80 m/s on the test
 * bridge each fitted axle carried two or three loads). Only with the fit's wider
 * band (layout_band), where it pays: on the preset's stiff span at 40 m/s (the kinks
 * under the noise) it took the fitted freight train from 11 to 44 of its 62 axles
 * but doubled the cost of a measured train (bench_assess's unknown/known 2.5-2.9,
 * the goal 2). Returns the new na; *changed set when it split one. */
static size_t layout_split_heavy(size_t na, double *th, double gap_m, bool *changed) {
  double v = th[2 * na];
  for (size_t a = na; a-- > 0;) {
    double P = th[na + a], t = th[a];
    double m = ceil(P / LAYOUT_MAX_AXLE_KN);
    if (!(m >= 2) || (double)na + m - 1 > SW_MAX_AXLES) continue;
    na = layout_drop(na, th, a);
    for (double i = 0; i < m; i++)
      na = layout_add(na, th, t + (i - 0.5 * (m - 1)) * 1.5 * gap_m / v, P / m);
    *changed = true;
  }
  return na;
}

/* Stage 11b, a measured train: its axles refitted to the quasi-static strain over
 * samples [w0, w1) (the layout fit above, from the *np kink axles at passage times
 * peak_t, speed v, direction dir; from none when the kinks found none): the number
 * of axles (*np), their times (peak_t), positions (f->axle_m) and loads
 * (f->axle_load_N) replaced by the fit's. Returns false (and changes nothing) when
 * the fit ends without axles. */
static sw_status_t measure_layout(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                  const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                  double v, size_t *np, double *peak_t, sw_passage_features_t *f,
                                  bool *fitted) {
  *fitted = false;
  layout_t lf = {.x = x,
                 .in = &x->infl[sp->number - 1],
                 .L = sp->span_m,
                 .Ts = 1.0 / x->rate_hz,
                 .dir = dir,
                 .n = n,
                 .k0 = w0,
                 .k1 = w1,
                 .r = x->resid,
                 .kd = 1,
                 .vc = x->vc,
                 .w1 = sp->n_modes ? sp->omega_rad_s[0] : 0};
  lf.nc = nh < LAYOUT_MAX_CH ? nh : LAYOUT_MAX_CH;
  for (size_t q = 0; q < lf.nc; q++)
    lf.ch[q] = chs[lf.nc > 1 ? q * (nh - 1) / (lf.nc - 1) : 0];
  for (size_t q = 0; q < lf.nc; q++)
    lf.psi[q] = sp->n_modes ? sp->mode_strain[(size_t)x->ch_sensor[lf.ch[q]] * sp->n_modes] : 0;
  memset(x->vc, 0, n * sizeof *x->vc);
  sw_status_t st = layout_band(ctx, x, &lf, v, w0, w1);
  if (st != SW_OK) return st;
  bool ok;
  st = layout_lines(ctx, x, &lf, v, x->gf, &ok);
  if (st != SW_OK || !ok) return st;
  /* every LAYOUT_STEP_M of travel, but no more than LAYOUT_WINDOW_ROWS samples while
   * an axle crosses the span */
  lf.step = (size_t)fmax(fmax(1.0, floor(LAYOUT_STEP_M / v * x->rate_hz)),
                         ceil(sp->span_m / v * x->rate_hz / LAYOUT_WINDOW_ROWS));
  double *th = x->lm, *work = th + 2 * SW_MAX_AXLES + 1, tmp[SW_MAX_AXLES];
  size_t na = *np;
  double v0 = v;
  /* the loads to start from: the one common load that fits best */
  for (size_t a = 0; a < na; a++) {
    th[a] = peak_t[a];
    th[na + a] = 1;
  }
  th[2 * na] = v0;
  double tlo = (double)w0 * lf.Ts - lf.L / v0, thi = (double)w1 * lf.Ts;
  if (na) {
    double s1 = 0, s2 = 0;
    layout_pass(&lf, na, th, NULL, NULL);
    /* r = y − pred(P = 1): Σ pred·y / Σ pred² from y and r */
    for (size_t q = 0; q < lf.nc; q++)
      for (size_t k = w0; k < w1; k += lf.step) {
        double y = lf.Y[lf.ch[q] * n + k], pr = y - lf.r[q * n + k];
        s1 += pr * y;
        s2 += pr * pr;
      }
    for (size_t a = 0; a < na; a++)
      th[na + a] = s2 > 0 ? s1 / s2 : 1;
  }
  double ssr = layout_pass(&lf, na, th, NULL, NULL);
  if (na) st = layout_vibration(ctx, &lf, &ssr);
  if (st != SW_OK) return st;
  double tried[SW_MAX_AXLES]; /* the middles of the bogies given more axles */
  double add_t[SW_MAX_AXLES], add_P[SW_MAX_AXLES];
  size_t ntried = 0;
  const double gap = x->opt.axle_min_gap_m;
  for (int round = 0; round < LAYOUT_ROUNDS; round++) {
    /* the layout with the vibration held, then the vibration of the new layout */
    if (na) {
      ssr = layout_lm(&lf, na, th, work);
      st = layout_vibration(ctx, &lf, &ssr);
      if (st != SW_OK) return st;
    }
    bool changed = false;
    if (lf.wide) na = layout_split_heavy(na, th, gap, &changed);
    double med = layout_median(na, th, tmp);
    for (size_t a = na; a-- > 0;)
      if (th[na + a] < LAYOUT_MIN_LOAD * med) na = layout_drop(na, th, a), changed = true;
    /* a bogie (axles closer than bogie_max_m) carrying more axle loads than it has
     * axles (by LAYOUT_SPLIT − 1 or more) gets as many, a wheelbase (1.5
     * axle_min_gap_m) apart about its middle; not when the median load is not
     * positive (a fit gone astray): sumP / med would ask for any number of axles,
     * past SW_MAX_AXLES */
    for (size_t b1 = na; b1 > 0 && na < SW_MAX_AXLES;) {
      size_t b0 = b1 - 1;
      while (b0 > 0 && (th[b0] - th[b0 - 1]) * v0 < x->opt.bogie_max_m)
        b0--;
      double sumP = 0, mid = 0.5 * (th[b0] + th[b1 - 1]);
      for (size_t a = b0; a < b1; a++)
        sumP += th[na + a];
      size_t nb = b1 - b0,
             want = med > 0 && sumP > 0 ? (size_t)fmin(floor(sumP / med + 0.5), SW_MAX_AXLES) : 0;
      bool done = !(med > 0) || ntried >= SW_MAX_AXLES || sumP < ((double)nb + LAYOUT_SPLIT - 1) * med ||
                  want <= nb || na + want - nb > SW_MAX_AXLES;
      for (size_t k = 0; k < ntried && !done; k++)
        done = fabs(mid - tried[k]) * v0 < gap;
      if (!done) {
        tried[ntried++] = mid;
        for (size_t a = b1; a-- > b0;)
          na = layout_drop(na, th, a);
        double dt = 1.5 * gap / v0;
        for (size_t i = 0; i < want; i++)
          na = layout_add(na, th, mid + ((double)i - 0.5 * (double)(want - 1)) * dt, sumP / (double)want);
        changed = true;
      }
      b1 = b0;
    }
    if (changed) ssr = layout_pass(&lf, na, th, NULL, NULL);
    size_t nadd = layout_scan(&lf, na, th, v0, ssr, na ? LAYOUT_MIN_LOAD * med : 0, tlo, thi, add_t, add_P,
                              SW_MAX_AXLES - na);
    for (size_t i = 0; i < nadd; i++) {
      if (!na) {
        th[0] = add_t[i];
        th[1] = add_P[i];
        th[2] = v0;
        na = 1;
      } else {
        na = layout_add(na, th, add_t[i], add_P[i]);
      }
    }
    if (!changed && !nadd) break;
    if (round + 1 == LAYOUT_ROUNDS) ssr = layout_lm(&lf, na, th, work);
  }
  if (!na) return SW_OK;
  f->n_axles = (unsigned)na;
  for (size_t a = 0; a < na; a++) {
    f->axle_load_N[a] = 1e3 * th[na + a];
    peak_t[a] = th[a];
    f->axle_m[a] = v0 * (th[a] - th[0]);
  }
  *np = na;
  *fitted = true;
  return SW_OK;
}

/* Stage 11 for a train in no library (closest_pattern named none): its layout
 * grouped (feat_group_axles), the train SW_TRAIN_UNKNOWN, the speed's uncertainty and how
 * it was measured (how: "deconvolved", feat_deconv_axles; "fitted", measure_layout; "from
 * kinks") in f; with the deconvolution's uncertainties u_t (s) of each axle's time from
 * the one before (NULL: none), the spacings' standard uncertainties. */
void feat_measured_train(const sw_extractor_t *x, const lag_result_t *lag, const char *how, const double *u_t,
                         sw_passage_features_t *f) {
  feat_group_axles(x->opt.bogie_max_m, f);
  snprintf(f->train, sizeof f->train, "%s", SW_TRAIN_UNKNOWN);
  f->speed_u_mps = lag->ok ? lag->u : NAN;
  /* a spacing s measured in time scales with the speed: u(s)² = (v u_t)² + (s u_v / v)² */
  for (unsigned a = 1; u_t && a < f->n_axles; a++) {
    double s = f->axle_m[a] - f->axle_m[a - 1], r = f->speed_u_mps / f->speed_mps, u = f->speed_mps * u_t[a];
    f->axle_spacing_u_m[a] = isfinite(u) && isfinite(r) ? hypot(u, s * r) : u;
  }
  if (lag->ok)
    snprintf(f->method, sizeof f->method, "measured: speed from %zu gauge-pair lags%s, axles %s",
             lag->n_pairs, lag->fit ? "+fit" : "", how);
  else
    snprintf(f->method, sizeof f->method, "measured: speed and axles from kinks");
}

/* A train in no library whose axles came from the kinks (np of them, times peak_t,
 * positions f->axle_m): refitted to the strain (measure_layout); the kinks' layout is
 * kept where it explains the strain of every healthy gauge (the fit sees
 * LAYOUT_MAX_CH) better than the fit's. *fitted says whose layout f holds. */
sw_status_t feat_refit_kink_layout(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                   const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                   double v, size_t *np, double *peak_t, sw_passage_features_t *f,
                                   bool *fitted) {
  size_t np_k = *np;
  double t_k[SW_MAX_AXLES], m_k[SW_MAX_AXLES];
  memcpy(t_k, peak_t, np_k * sizeof *t_k);
  memcpy(m_k, f->axle_m, np_k * sizeof *m_k);
  sw_status_t st = measure_layout(ctx, x, sp, chs, nh, n, w0, w1, dir, v, np, peak_t, f, fitted);
  if (st != SW_OK || !*fitted || !*np || !np_k) return st;
  double ssr_fit, ssr_kink;
  st = feat_layout_ssr(ctx, x, sp, chs, nh, n, w0, w1, v, peak_t[0], dir, f->axle_m, *np, &ssr_fit);
  if (st == SW_OK) st = feat_layout_ssr(ctx, x, sp, chs, nh, n, w0, w1, v, t_k[0], dir, m_k, np_k, &ssr_kink);
  if (st != SW_OK || !(ssr_kink < ssr_fit)) return st;
  *np = np_k;
  memcpy(peak_t, t_k, np_k * sizeof *t_k);
  memcpy(f->axle_m, m_k, np_k * sizeof *m_k);
  f->n_axles = (unsigned)np_k;
  *fitted = false;
  return SW_OK;
}
