/* Windows, the real FFT workspace over FFTW, one-sided amplitude spectra and the
 * spectral peak with log-parabolic interpolation and half-power damping. */
#include <fftw3.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sw_signal.h"

struct sw_fft {
  size_t n;
  double *in;        /* n reals, fftw_malloc'd (aligned, so the plan's SIMD codelets apply) */
  fftw_complex *out; /* n/2 + 1 */
  fftw_plan plan;
};

static double window_value(sw_window_t w, size_t j, size_t n) {
  switch (w) {
  case SW_WINDOW_HANN: return 0.5 - 0.5 * cos(2.0 * SW_PI * (double)j / (double)n);
  case SW_WINDOW_RECT:
  default: return 1.0;
  }
}

void sw_window_fill(sw_window_t w, size_t n, double *out) {
  for (size_t j = 0; j < n; j++)
    out[j] = window_value(w, j, n);
}

sw_status_t sw_fft_create(sw_ctx_t *ctx, size_t n, sw_fft_t **out) {
  *out = NULL;
  if (n < 2 || n > INT_MAX) return sw_fail(ctx, SW_EDATA, "FFT length %zu: expected 2 to %d", n, INT_MAX);
  sw_fft_t *f = sw_calloc(ctx, 1, sizeof *f);
  if (!f) return SW_ENOMEM;
  f->n = n;
  size_t nb = n / 2 + 1;
  /* n ≤ INT_MAX, so these products fit in size_t on any platform FFTW supports */
  f->in = fftw_malloc(n * sizeof *f->in);
  f->out = fftw_malloc(nb * sizeof *f->out);
  if (!f->in || !f->out) {
    sw_fft_destroy(f);
    return sw_fail(ctx, SW_ENOMEM, "out of memory allocating FFT buffers of length %zu", n);
  }
  memset(f->in, 0, n * sizeof *f->in);
  /* FFTW_ESTIMATE: the plan does not depend on timing, so results are the same bits on
   * every run (FFTW FAQ 3.3); it also leaves the arrays untouched while planning. */
  f->plan = fftw_plan_dft_r2c_1d((int)n, f->in, f->out, FFTW_ESTIMATE);
  if (!f->plan) {
    sw_fft_destroy(f);
    return sw_fail(ctx, SW_ESOFTWARE, "FFTW could not plan a real FFT of length %zu", n);
  }
  *out = f;
  return SW_OK;
}

void sw_fft_destroy(sw_fft_t *f) {
  if (!f) return;
  if (f->plan) fftw_destroy_plan(f->plan);
  fftw_free(f->in);
  fftw_free(f->out);
  free(f);
}

size_t sw_fft_size(const sw_fft_t *f) { return f->n; }
size_t sw_fft_bins(const sw_fft_t *f) { return f->n / 2 + 1; }
double sw_fft_resolution_hz(const sw_fft_t *f, double rate_hz) { return rate_hz / (double)f->n; }

size_t sw_fft_good_size(size_t n) {
  if (n == 0) return 0;
  const size_t limit = SIZE_MAX / 5;
  size_t best = 0;
  for (size_t p2 = 1; p2 <= limit; p2 *= 2) {
    for (size_t p3 = p2; p3 <= limit; p3 *= 3) {
      size_t p5 = p3;
      while (p5 < n && p5 <= limit)
        p5 *= 5;
      if (p5 >= n && (best == 0 || p5 < best)) best = p5;
      if (p3 >= n) break;
    }
    if (p2 >= n) break;
  }
  return best;
}

/* Copies x[0..n_x) into the input buffer, windowed by w, zero-pads and transforms. */
static sw_status_t load_and_execute(sw_ctx_t *ctx, sw_fft_t *f, const double *x, size_t n_x, sw_window_t w,
                                    double *wsum) {
  if (n_x == 0) return sw_fail(ctx, SW_EDATA, "empty record: no samples to transform");
  if (n_x > f->n)
    return sw_fail(ctx, SW_EDATA, "record of %zu samples is longer than the FFT length %zu", n_x, f->n);
  double s = 0;
  for (size_t j = 0; j < n_x; j++) {
    double wj = window_value(w, j, n_x);
    f->in[j] = wj * x[j];
    s += wj;
  }
  memset(f->in + n_x, 0, (f->n - n_x) * sizeof *f->in);
  fftw_execute(f->plan);
  if (wsum) *wsum = s;
  return SW_OK;
}

sw_status_t sw_fft_forward(sw_ctx_t *ctx, sw_fft_t *f, const double *x, size_t n_x, double *re, double *im) {
  sw_status_t st = load_and_execute(ctx, f, x, n_x, SW_WINDOW_RECT, NULL);
  if (st != SW_OK) return st;
  size_t nb = f->n / 2 + 1;
  for (size_t k = 0; k < nb; k++) {
    re[k] = f->out[k][0];
    im[k] = f->out[k][1];
  }
  return SW_OK;
}

sw_status_t sw_fft_amplitude(sw_ctx_t *ctx, sw_fft_t *f, const double *x, size_t n_x, sw_window_t w,
                             double *amp) {
  if (w == SW_WINDOW_HANN && n_x == 1)
    return sw_fail(ctx, SW_EDATA, "a Hann window of one sample is zero: record too short for a spectrum");
  double wsum = 1.0;
  sw_status_t st = load_and_execute(ctx, f, x, n_x, w, &wsum);
  if (st != SW_OK) return st;
  size_t nb = f->n / 2 + 1;
  for (size_t k = 0; k < nb; k++) {
    /* one-sided: the negative-frequency half folds onto k, except at DC and Nyquist */
    double c = (k == 0 || (f->n % 2 == 0 && k == nb - 1)) ? 1.0 : 2.0;
    double re = f->out[k][0], im = f->out[k][1]; /* finite and far from overflow: no hypot */
    amp[k] = c * sqrt(re * re + im * im) / wsum;
  }
  return SW_OK;
}

/* Frequency where amp crosses level between bins j and j + 1 (linear in amplitude). */
static double crossing(const double *amp, size_t j, double level, double df) {
  double a0 = amp[j], a1 = amp[j + 1];
  return df * ((double)j + (level - a0) / (a1 - a0));
}

sw_status_t sw_spectrum_peak_find(sw_ctx_t *ctx, const double *amp, size_t n_bins, double df_hz,
                                  double fmin_hz, double fmax_hz, sw_peak_t *out) {
  if (n_bins < 3) return sw_fail(ctx, SW_EDATA, "spectrum of %zu bins: need at least 3 for a peak", n_bins);
  if (!(df_hz > 0) || !isfinite(df_hz))
    return sw_fail(ctx, SW_EDATA, "bin spacing %g Hz: expected a positive number", df_hz);
  double f_last = df_hz * (double)(n_bins - 1);
  if (!isfinite(fmin_hz) || !isfinite(fmax_hz) || fmin_hz < 0 || fmax_hz <= fmin_hz || fmax_hz > f_last)
    return sw_fail(ctx, SW_EDATA,
                   "frequency band [%g, %g] Hz: expected 0 <= fmin < fmax <= %g Hz (the last bin, Nyquist)",
                   fmin_hz, fmax_hz, f_last);
  size_t k_lo = (size_t)ceil(fmin_hz / df_hz), k_hi = (size_t)floor(fmax_hz / df_hz);
  if (k_hi > n_bins - 1) k_hi = n_bins - 1; /* rounding of fmax_hz / df_hz at the last bin */
  if (k_lo > k_hi)
    return sw_fail(ctx, SW_EDATA, "frequency band [%g, %g] Hz holds no bin of spacing %g Hz", fmin_hz,
                   fmax_hz, df_hz);
  size_t k = k_lo;
  for (size_t j = k_lo + 1; j <= k_hi; j++)
    if (amp[j] > amp[k]) k = j; /* first of equal maxima: deterministic */
  if (!(amp[k] > 0))
    return sw_fail(ctx, SW_EDATA, "spectrum is zero in the band [%g, %g] Hz: no peak", fmin_hz, fmax_hz);
  if (k == 0 || amp[k - 1] > amp[k])
    return sw_fail(ctx, SW_EDATA,
                   "no spectral peak inside [%g, %g] Hz: the amplitude is largest at or below its lower edge",
                   fmin_hz, fmax_hz);
  if (k == n_bins - 1 || amp[k + 1] > amp[k])
    return sw_fail(ctx, SW_EDATA,
                   "no spectral peak inside [%g, %g] Hz: the amplitude is largest at or above its upper edge",
                   fmin_hz, fmax_hz);

  /* Vertex of the parabola through the log-amplitudes (Smith, SASP eqs. 6.30–6.31).
   * A neighbour of exactly zero (an on-bin sinusoid, rectangular window) leaves the
   * peak at the bin centre, which is then exact. */
  double p = 0, a_peak = amp[k];
  if (amp[k - 1] > 0 && amp[k + 1] > 0) {
    double al = log(amp[k - 1]), be = log(amp[k]), ga = log(amp[k + 1]);
    double den = al - 2 * be + ga;
    if (den < 0) {
      p = 0.5 * (al - ga) / den;
      a_peak = exp(be - 0.25 * (al - ga) * p);
    }
  }
  out->bin = k;
  out->offset_bin = p;
  out->freq_hz = df_hz * ((double)k + p);
  out->amplitude = a_peak;

  /* Half-power points: amplitude/√2, i.e. half the power (Chopra, Dynamics of
   * Structures, ch. 3, "half-power bandwidth": ζ ≈ (f2 − f1)/(2 f_n) for light damping).
   * For a free decay under the rectangular window the amplitude spectrum is the
   * Lorentzian |1/(ζω + i(Ω − ω_d))|, whose half-power points are ω_d ± ζω: the same
   * formula holds. */
  double level = a_peak / sqrt(2.0);
  out->f1_hz = out->f2_hz = NAN;
  for (size_t j = k; j-- > 0;)
    if (amp[j] < level) {
      out->f1_hz = crossing(amp, j, level, df_hz);
      break;
    }
  for (size_t j = k + 1; j < n_bins; j++)
    if (amp[j] < level) {
      out->f2_hz = crossing(amp, j - 1, level, df_hz);
      break;
    }
  out->zeta = (out->f2_hz - out->f1_hz) / (2 * out->freq_hz); /* NAN propagates */
  return SW_OK;
}
