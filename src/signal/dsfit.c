/* Multi-channel damped-sinusoid fit of a free-vibration segment: shared frequency and
 * damping by NLopt over the variable-projection residual, per-channel amplitudes,
 * phases and offsets by linear least squares; signed mode shape against the channel
 * of largest amplitude. */
#include <limits.h>
#include <math.h>
#include <nlopt.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sw_signal.h"

static const char *const stop_text[] = {
#define SW_X_TEXT(name, msg) msg,
    SW_DSFIT_STOP_MAP(SW_X_TEXT)
#undef SW_X_TEXT
};

const char *sw_dsfit_stop_text(sw_dsfit_stop_t s) {
  if ((unsigned)s >= SW_DSFIT_STOP_COUNT) return "unknown stop reason";
  return stop_text[s];
}

void sw_dsfit_opts_default(sw_dsfit_opts_t *o) {
  memset(o, 0, sizeof *o);
  o->zeta_min = 0.0;
  o->zeta_max = 0.2;
  o->xtol_rel = 1e-10;
  o->ftol_rel = 1e-12;
  o->max_evals = 1000;
  o->min_cycles = 3.0;
  o->zero_pad = 8;
  o->window = SW_WINDOW_RECT;
  o->algorithm = SW_DSFIT_BOBYQA;
}

struct sw_dsfit {
  sw_dsfit_opts_t o;
  size_t n_max, nch_max;
  double *bs, *bc; /* basis e^{−ζωt} sin ω_d t, e^{−ζωt} cos ω_d t of the current (f, ζ) */
  double *chan;    /* one channel, contiguous and centred, for its spectrum */
  double *lin;     /* a_c, b_c, d_c per channel */
  double *ss;      /* residual sum of squares per channel */
  double *amp, *quad, *phase, *offset, *rms; /* results per channel */
  sw_fft_t *fft;
  double *spec, *acc; /* one channel's amplitude spectrum; root-sum-square over channels */
  nlopt_opt opt;
  double G[3][3]; /* Gram matrix of the basis (s, c, 1) at the last evaluation */
  /* state of the current run */
  const sw_signal_view_t *view;
  double ss_norm; /* Σ_c Σ_i (y − ȳ_c)²: makes the objective dimensionless */
  unsigned n_evals;
  bool singular;
};

void sw_dsfit_destroy(sw_dsfit_t *fit) {
  if (!fit) return;
  free(fit->bs);
  free(fit->bc);
  free(fit->chan);
  free(fit->lin);
  free(fit->ss);
  free(fit->amp);
  free(fit->quad);
  free(fit->phase);
  free(fit->offset);
  free(fit->rms);
  sw_fft_destroy(fit->fft);
  free(fit->spec);
  free(fit->acc);
  if (fit->opt) nlopt_destroy(fit->opt);
  free(fit);
}

static double sample(const sw_signal_view_t *v, size_t c, size_t i) {
  return v->data[c * v->channel_stride + i * v->sample_stride];
}

/* Least squares of all channels for fixed (f, ζ): fills the basis, G, lin and ss and
 * returns Σ_c ss_c. The residual is formed explicitly, not as yᵀy − rᵀG⁻¹r, so it does
 * not cancel to noise when the fit is exact. */
static double evaluate(sw_dsfit_t *fit, double f_hz, double zeta) {
  const sw_signal_view_t *v = fit->view;
  size_t n = v->n_samples;
  double omega = 2 * SW_PI * f_hz, omega_d = omega * sqrt(1 - zeta * zeta), alpha = zeta * omega;
  double Sss = 0, Ssc = 0, Scc = 0, Ss = 0, Sc = 0;
  for (size_t i = 0; i < n; i++) {
    double t = (double)i / v->rate_hz;
    double e = exp(-alpha * t);
    double s = e * sin(omega_d * t), c = e * cos(omega_d * t);
    fit->bs[i] = s;
    fit->bc[i] = c;
    Sss += s * s;
    Ssc += s * c;
    Scc += c * c;
    Ss += s;
    Sc += c;
  }
  double G[3][3] = {{Sss, Ssc, Ss}, {Ssc, Scc, Sc}, {Ss, Sc, (double)n}};
  memcpy(fit->G, G, sizeof G);
  /* Cholesky of the 3 × 3 Gram matrix, shared by all channels */
  double L[3][3] = {{0}};
  for (int j = 0; j < 3; j++) {
    double d = G[j][j];
    for (int k = 0; k < j; k++)
      d -= L[j][k] * L[j][k];
    if (!(d > 0)) {
      fit->singular = true;
      return HUGE_VAL;
    }
    L[j][j] = sqrt(d);
    for (int i = j + 1; i < 3; i++) {
      double s = G[i][j];
      for (int k = 0; k < j; k++)
        s -= L[i][k] * L[j][k];
      L[i][j] = s / L[j][j];
    }
  }
  double total = 0;
  for (size_t ch = 0; ch < v->n_channels; ch++) {
    double r[3] = {0, 0, 0};
    for (size_t i = 0; i < n; i++) {
      double y = sample(v, ch, i);
      r[0] += y * fit->bs[i];
      r[1] += y * fit->bc[i];
      r[2] += y;
    }
    double z[3];
    for (int j = 0; j < 3; j++) {
      double s = r[j];
      for (int k = 0; k < j; k++)
        s -= L[j][k] * z[k];
      z[j] = s / L[j][j];
    }
    for (int j = 3; j-- > 0;) {
      double s = z[j];
      for (int k = j + 1; k < 3; k++)
        s -= L[k][j] * z[k];
      z[j] = s / L[j][j];
    }
    double a = z[0], b = z[1], d = z[2], ss = 0;
    for (size_t i = 0; i < n; i++) {
      double e = sample(v, ch, i) - (a * fit->bs[i] + b * fit->bc[i] + d);
      ss += e * e;
    }
    fit->lin[3 * ch] = a;
    fit->lin[3 * ch + 1] = b;
    fit->lin[3 * ch + 2] = d;
    fit->ss[ch] = ss;
    total += ss;
  }
  return total;
}

static double objective(unsigned nx, const double *x, double *grad, void *data) {
  (void)nx;
  (void)grad; /* derivative-free algorithms only */
  sw_dsfit_t *fit = data;
  fit->n_evals++;
  double ss = evaluate(fit, x[0], x[1]);
  if (fit->singular) nlopt_force_stop(fit->opt);
  return ss / fit->ss_norm;
}

sw_status_t sw_dsfit_create(sw_ctx_t *ctx, const sw_dsfit_opts_t *o, size_t n_max, size_t n_channels_max,
                            sw_dsfit_t **out) {
  *out = NULL;
  sw_dsfit_opts_t def;
  if (!o) {
    sw_dsfit_opts_default(&def);
    o = &def;
  }
  if (n_max == 0 || n_channels_max == 0)
    return sw_fail(ctx, SW_EDATA,
                   "damped-sine fit: workspace for %zu samples × %zu channels, expected both >= 1", n_max,
                   n_channels_max);
  if (!(o->zeta_min >= 0 && o->zeta_min < o->zeta_max && o->zeta_max < 1))
    return sw_fail(ctx, SW_EDATA,
                   "damped-sine fit: damping bounds [%g, %g], expected 0 <= zeta_min < zeta_max < 1",
                   o->zeta_min, o->zeta_max);
  if (!(o->xtol_rel > 0) || !(o->ftol_rel > 0))
    return sw_fail(ctx, SW_EDATA,
                   "damped-sine fit: tolerances xtol_rel = %g, ftol_rel = %g, expected both > 0", o->xtol_rel,
                   o->ftol_rel);
  if (o->max_evals == 0 || o->max_evals > INT_MAX)
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: max_evals %u, expected 1 to %d", o->max_evals, INT_MAX);
  if (!(o->min_cycles > 0) || !isfinite(o->min_cycles))
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: min_cycles %g, expected a positive number",
                   o->min_cycles);
  if (o->zero_pad == 0 || n_max > SIZE_MAX / o->zero_pad)
    return sw_fail(ctx, SW_EDATA,
                   "damped-sine fit: zero_pad %u for %zu samples, expected >= 1 without overflow",
                   o->zero_pad, n_max);
  if (o->window != SW_WINDOW_RECT && o->window != SW_WINDOW_HANN)
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: unknown window %d", (int)o->window);
  nlopt_algorithm alg;
  switch (o->algorithm) {
  case SW_DSFIT_BOBYQA: alg = NLOPT_LN_BOBYQA; break;
  case SW_DSFIT_SBPLX: alg = NLOPT_LN_SBPLX; break;
  default: return sw_fail(ctx, SW_EDATA, "damped-sine fit: unknown algorithm %d", (int)o->algorithm);
  }
  /* at least 4 points so the spectrum has the 3 bins a peak needs */
  size_t n_fft = sw_fft_good_size(o->zero_pad * n_max < 4 ? 4 : o->zero_pad * n_max);
  if (n_fft == 0 || n_fft > INT_MAX)
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: no FFT length for %zu samples padded %u times", n_max,
                   o->zero_pad);

  sw_dsfit_t *fit = sw_calloc(ctx, 1, sizeof *fit);
  if (!fit) return SW_ENOMEM;
  fit->o = *o;
  fit->n_max = n_max;
  fit->nch_max = n_channels_max;
  size_t nch = n_channels_max;
  fit->bs = sw_calloc(ctx, n_max, sizeof(double));
  fit->bc = sw_calloc(ctx, n_max, sizeof(double));
  fit->chan = sw_calloc(ctx, n_max, sizeof(double));
  fit->lin = nch <= SIZE_MAX / 3 ? sw_calloc(ctx, 3 * nch, sizeof(double)) : NULL;
  fit->ss = sw_calloc(ctx, nch, sizeof(double));
  fit->amp = sw_calloc(ctx, nch, sizeof(double));
  fit->quad = sw_calloc(ctx, nch, sizeof(double));
  fit->phase = sw_calloc(ctx, nch, sizeof(double));
  fit->offset = sw_calloc(ctx, nch, sizeof(double));
  fit->rms = sw_calloc(ctx, nch, sizeof(double));
  if (!fit->bs || !fit->bc || !fit->chan || !fit->lin || !fit->ss || !fit->amp || !fit->quad || !fit->phase ||
      !fit->offset || !fit->rms) {
    sw_dsfit_destroy(fit);
    return sw_fail(ctx, SW_ENOMEM, "damped-sine fit: out of memory for %zu samples × %zu channels", n_max,
                   nch);
  }
  sw_status_t st = sw_fft_create(ctx, n_fft, &fit->fft);
  if (st != SW_OK) {
    sw_dsfit_destroy(fit);
    return st;
  }
  size_t nb = sw_fft_bins(fit->fft);
  fit->spec = sw_calloc(ctx, nb, sizeof(double));
  fit->acc = sw_calloc(ctx, nb, sizeof(double));
  fit->opt = nlopt_create(alg, 2);
  if (!fit->spec || !fit->acc || !fit->opt) {
    sw_dsfit_destroy(fit);
    return sw_fail(ctx, SW_ENOMEM, "damped-sine fit: out of memory for the spectrum or the optimiser");
  }
  if (nlopt_set_min_objective(fit->opt, objective, fit) < 0 ||
      nlopt_set_xtol_rel(fit->opt, o->xtol_rel) < 0 || nlopt_set_ftol_rel(fit->opt, o->ftol_rel) < 0 ||
      nlopt_set_maxeval(fit->opt, (int)o->max_evals) < 0) {
    sw_dsfit_destroy(fit);
    return sw_fail(ctx, SW_ESOFTWARE, "damped-sine fit: NLopt rejected the objective or the tolerances");
  }
  *out = fit;
  return SW_OK;
}

/* Root-sum-square amplitude spectrum over the channels, each centred (its mean would
 * leak from DC into the low bins); sets fit->ss_norm. */
static sw_status_t start_spectrum(sw_ctx_t *ctx, sw_dsfit_t *fit) {
  const sw_signal_view_t *v = fit->view;
  size_t n = v->n_samples, nb = sw_fft_bins(fit->fft);
  memset(fit->acc, 0, nb * sizeof *fit->acc);
  fit->ss_norm = 0;
  for (size_t ch = 0; ch < v->n_channels; ch++) {
    double mean = 0;
    for (size_t i = 0; i < n; i++)
      mean += sample(v, ch, i);
    mean /= (double)n;
    for (size_t i = 0; i < n; i++) {
      fit->chan[i] = sample(v, ch, i) - mean;
      fit->ss_norm += fit->chan[i] * fit->chan[i];
    }
    sw_status_t st = sw_fft_amplitude(ctx, fit->fft, fit->chan, n, fit->o.window, fit->spec);
    if (st != SW_OK) return st;
    for (size_t k = 0; k < nb; k++)
      fit->acc[k] += fit->spec[k] * fit->spec[k];
  }
  for (size_t k = 0; k < nb; k++)
    fit->acc[k] = sqrt(fit->acc[k]);
  if (!(fit->ss_norm > 0) || !isfinite(fit->ss_norm))
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: the segment is constant (or not finite): nothing to fit");
  return SW_OK;
}

static sw_status_t run(sw_ctx_t *ctx, sw_dsfit_t *fit, double fmin_hz, double fmax_hz,
                       sw_dsfit_result_t *res) {
  const sw_signal_view_t *v = fit->view;
  const sw_dsfit_opts_t *o = &fit->o;
  double T = (double)v->n_samples / v->rate_hz; /* segment duration (s) */
  if (fmax_hz * T < o->min_cycles)
    return sw_fail(
        ctx, SW_EDATA,
        "damped-sine fit: segment too short: %zu samples (%g s) hold %g periods of the band's upper "
        "edge %g Hz, min_cycles is %g",
        v->n_samples, T, fmax_hz * T, fmax_hz, o->min_cycles);
  sw_status_t st = start_spectrum(ctx, fit);
  if (st != SW_OK) return st;
  st = sw_spectrum_peak_find(ctx, fit->acc, sw_fft_bins(fit->fft), sw_fft_resolution_hz(fit->fft, v->rate_hz),
                             fmin_hz, fmax_hz, &res->peak);
  if (st != SW_OK) {
    if (ctx) sw_fail_prefix(ctx, "damped-sine fit, start spectrum");
    return st;
  }

  /* Starting values. The half-power ζ may be missing (a peak too broad to fall to
   * −3 dB) or outside the bounds: then the middle of the bounds. The spectral peak is
   * at ω_d, the fit's parameter is ω = ω_d / √(1 − ζ²). */
  double zeta0 = res->peak.zeta;
  if (!(zeta0 >= o->zeta_min && zeta0 <= o->zeta_max)) zeta0 = 0.5 * (o->zeta_min + o->zeta_max);
  double f0 = res->peak.freq_hz / sqrt(1 - zeta0 * zeta0);
  if (f0 * T < o->min_cycles)
    return sw_fail(
        ctx, SW_EDATA,
        "damped-sine fit: segment too short: %zu samples (%g s) hold %g periods of its peak at %g Hz, "
        "min_cycles is %g",
        v->n_samples, T, f0 * T, f0, o->min_cycles);
  double lb[2] = {fmax(fmin_hz, o->min_cycles / T), o->zeta_min}, ub[2] = {fmax_hz, o->zeta_max};
  if (f0 > ub[0]) f0 = ub[0];
  if (f0 < lb[0]) f0 = lb[0];
  res->freq_start_hz = f0;
  res->zeta_start = zeta0;

  /* Initial steps (BOBYQA's first trust radius): half the half-power half-width in f
   * (the width of the residual's valley), or half the Rayleigh resolution 1/T when the
   * half-power points are missing; half the starting ζ. Each at most half its range,
   * as BOBYQA requires. */
  double hw = res->peak.f2_hz - res->peak.f1_hz;
  double dx[2] = {isfinite(hw) ? 0.25 * hw : 0.5 / T, zeta0 > 0 ? 0.5 * zeta0 : 0.25 * (ub[1] - lb[1])};
  for (int j = 0; j < 2; j++)
    if (dx[j] > 0.5 * (ub[j] - lb[j])) dx[j] = 0.5 * (ub[j] - lb[j]);
  if (!(dx[0] > 0))
    return sw_fail(ctx, SW_EDATA,
                   "damped-sine fit: frequency range [%g, %g] Hz is empty after requiring %g cycles in %g s",
                   lb[0], ub[0], o->min_cycles, T);

  if (nlopt_set_lower_bounds(fit->opt, lb) < 0 || nlopt_set_upper_bounds(fit->opt, ub) < 0 ||
      nlopt_set_initial_step(fit->opt, dx) < 0)
    return sw_fail(ctx, SW_ESOFTWARE, "damped-sine fit: NLopt rejected the bounds or the initial step");
  double x[2] = {f0, zeta0}, minf = 0;
  fit->n_evals = 0;
  fit->singular = false;
  nlopt_result r = nlopt_optimize(fit->opt, x, &minf);
  res->nlopt_result = (int)r;
  res->n_evals = fit->n_evals;
  if (fit->singular)
    return sw_fail(ctx, SW_ENUMERIC,
                   "damped-sine fit: least-squares basis singular near f = %g Hz, zeta = %g", x[0], x[1]);
  switch (r) {
  case NLOPT_FTOL_REACHED: res->stop = SW_DSFIT_STOP_FTOL; break;
  case NLOPT_XTOL_REACHED: res->stop = SW_DSFIT_STOP_XTOL; break;
  case NLOPT_MAXEVAL_REACHED: res->stop = SW_DSFIT_STOP_MAXEVAL; break;
  /* NLopt documents that the point is typically still useful after a round-off stop */
  case NLOPT_ROUNDOFF_LIMITED: res->stop = SW_DSFIT_STOP_ROUNDOFF; break;
  case NLOPT_SUCCESS:
  case NLOPT_STOPVAL_REACHED: res->stop = SW_DSFIT_STOP_OTHER; break;
  default:
    return sw_fail(ctx, SW_ENUMERIC, "damped-sine fit: NLopt failed (%s, code %d): %s",
                   nlopt_result_to_string(r), (int)r,
                   nlopt_get_errmsg(fit->opt) ? nlopt_get_errmsg(fit->opt) : sw_msg("no message"));
  }

  /* the linear parameters at the optimum itself, not at the last point evaluated */
  double ss_total = evaluate(fit, x[0], x[1]);
  if (fit->singular)
    return sw_fail(ctx, SW_ENUMERIC, "damped-sine fit: least-squares basis singular at f = %g Hz, zeta = %g",
                   x[0], x[1]);
  res->freq_hz = x[0];
  res->zeta = x[1];
  res->freq_damped_hz = x[0] * sqrt(1 - x[1] * x[1]);
  res->freq_at_bound =
      x[0] - lb[0] <= o->xtol_rel * (ub[0] - lb[0]) || ub[0] - x[0] <= o->xtol_rel * (ub[0] - lb[0]);
  res->zeta_at_bound =
      x[1] - lb[1] <= o->xtol_rel * (ub[1] - lb[1]) || ub[1] - x[1] <= o->xtol_rel * (ub[1] - lb[1]);

  size_t nch = v->n_channels, n = v->n_samples, ref = 0;
  double best = -1, e_sig = 0;
  for (size_t c = 0; c < nch; c++) {
    double a = fit->lin[3 * c], b = fit->lin[3 * c + 1];
    double R = hypot(a, b);
    if (R > best) { /* first of equal amplitudes: deterministic */
      best = R;
      ref = c;
    }
    /* energy of the fitted decay: [a b] G₂ₓ₂ [a b]ᵀ */
    e_sig += a * a * fit->G[0][0] + 2 * a * b * fit->G[0][1] + b * b * fit->G[1][1];
  }
  double ar = fit->lin[3 * ref], br = fit->lin[3 * ref + 1];
  for (size_t c = 0; c < nch; c++) {
    double a = fit->lin[3 * c], b = fit->lin[3 * c + 1];
    /* R_c cos(φ_c − φ_r) and R_c sin(φ_c − φ_r) with R cos φ = a, R sin φ = b */
    fit->amp[c] = best > 0 ? (a * ar + b * br) / best : 0.0;
    fit->quad[c] = best > 0 ? (b * ar - a * br) / best : 0.0;
    fit->phase[c] = atan2(b, a);
    fit->offset[c] = fit->lin[3 * c + 2];
    fit->rms[c] = sqrt(fit->ss[c] / (double)n);
  }
  res->n_channels = nch;
  res->ref_channel = ref;
  res->amplitude = fit->amp;
  res->quadrature = fit->quad;
  res->phase_rad = fit->phase;
  res->offset = fit->offset;
  res->rms_channel = fit->rms;
  res->rms_residual = sqrt(ss_total / ((double)n * (double)nch));
  res->snr_db = ss_total > 0 ? 10 * log10(e_sig / ss_total) : INFINITY;
  return SW_OK;
}

sw_status_t sw_dsfit_run(sw_ctx_t *ctx, sw_dsfit_t *fit, const sw_signal_view_t *y, double fmin_hz,
                         double fmax_hz, sw_dsfit_result_t *res) {
  memset(res, 0, sizeof *res);
  if (!y->data || y->n_samples == 0 || y->n_channels == 0)
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: empty segment (%zu samples × %zu channels)", y->n_samples,
                   y->n_channels);
  if (y->n_samples > fit->n_max || y->n_channels > fit->nch_max)
    return sw_fail(ctx, SW_EDATA,
                   "damped-sine fit: segment of %zu samples × %zu channels, the workspace holds %zu × %zu",
                   y->n_samples, y->n_channels, fit->n_max, fit->nch_max);
  if ((y->n_samples > 1 && y->sample_stride == 0) || (y->n_channels > 1 && y->channel_stride == 0))
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: zero stride (sample %zu, channel %zu)", y->sample_stride,
                   y->channel_stride);
  if (!(y->rate_hz > 0) || !isfinite(y->rate_hz))
    return sw_fail(ctx, SW_EDATA, "damped-sine fit: sampling rate %g Hz, expected a positive number",
                   y->rate_hz);
  double nyq = y->rate_hz / 2;
  if (!isfinite(fmin_hz) || !isfinite(fmax_hz) || fmin_hz < 0 || fmax_hz <= fmin_hz || fmax_hz > nyq)
    return sw_fail(
        ctx, SW_EDATA,
        "damped-sine fit: frequency band [%g, %g] Hz, expected 0 <= fmin < fmax <= %g Hz (Nyquist)", fmin_hz,
        fmax_hz, nyq);
  fit->view = y;
  sw_status_t st = run(ctx, fit, fmin_hz, fmax_hz, res);
  fit->view = NULL;
  return st;
}
