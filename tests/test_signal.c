/* Tests of the signal module against closed forms and properties: DFT definition,
 * linearity and Parseval; correlations by FFT against direct sums; amplitude scaling; log-parabolic peak
 * interpolation against its prediction from the analytic Hann kernel; half-power damping of a free decay;
 * exact removal of polynomial trends; Butterworth gains and zero phase; the damped-sine
 * fit on synthetic free vibration, clean and noisy; determinism; error paths. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_signal.h"

#define RATE_HZ 400.0 /* the paper's sampling rate (Li et al. 2015, §4.1) */

/* ---- seeded random numbers: splitmix64 (Steele, Lea & Flood 2014) + Box–Muller ---- */
typedef struct rng {
  uint64_t s;
} rng_t;

static uint64_t rng_next(rng_t *r) {
  uint64_t z = (r->s += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}
/* uniform in (0, 1) */
static double rng_uniform(rng_t *r) { return ((double)(rng_next(r) >> 11) + 0.5) / 9007199254740992.0; }
static double rng_gauss(rng_t *r) {
  double u = rng_uniform(r), v = rng_uniform(r);
  return sqrt(-2 * log(u)) * cos(2 * SW_PI * v);
}

static double max_abs(const double *x, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++)
    if (fabs(x[i]) > m) m = fabs(x[i]);
  return m;
}

/* ------------------------------------------------------------------ FFT ---- */

static void test_fft_definition_linearity_parseval(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  rng_t r = {1};

  /* against the DFT sum itself, short length with zero padding (n_x = 13 < n = 16) */
  {
    sw_fft_t *f;
    CHECK(sw_fft_create(&ctx, 16, &f) == SW_OK);
    CHECK(sw_fft_size(f) == 16 && sw_fft_bins(f) == 9);
    double x[13], re[9], im[9];
    for (size_t j = 0; j < 13; j++)
      x[j] = rng_gauss(&r);
    CHECK(sw_fft_forward(&ctx, f, x, 13, re, im) == SW_OK);
    double err = 0;
    for (size_t k = 0; k < 9; k++) {
      double sr = 0, si = 0;
      for (size_t j = 0; j < 13; j++) {
        sr += x[j] * cos(2 * SW_PI * (double)(j * k) / 16);
        si -= x[j] * sin(2 * SW_PI * (double)(j * k) / 16);
      }
      err = fmax(err, fmax(fabs(re[k] - sr), fabs(im[k] - si)));
    }
    /* |X_k| ~ √13 ≈ 3.6; both sides are sums of 13 rounded terms: 1e-13 is ~100 ulps */
    CHECK_ABS(err, 0, 1e-13);
    sw_fft_destroy(f);
  }

  /* linearity and Parseval, even (1024) and odd (1001) lengths, records zero-padded */
  size_t lens[2] = {1024, 1001};
  for (int L = 0; L < 2; L++) {
    size_t n = lens[L], nx = 1000, nb = n / 2 + 1;
    sw_fft_t *f;
    CHECK(sw_fft_create(&ctx, n, &f) == SW_OK);
    double *x = calloc(nx, sizeof *x), *y = calloc(nx, sizeof *y), *z = calloc(nx, sizeof *z);
    double *xr = calloc(nb, sizeof *xr), *xi = calloc(nb, sizeof *xi), *yr = calloc(nb, sizeof *yr),
           *yi = calloc(nb, sizeof *yi), *zr = calloc(nb, sizeof *zr), *zi = calloc(nb, sizeof *zi);
    const double alpha = 2.5, beta = -0.75;
    for (size_t j = 0; j < nx; j++) {
      x[j] = rng_gauss(&r);
      y[j] = rng_gauss(&r);
      z[j] = alpha * x[j] + beta * y[j];
    }
    CHECK(sw_fft_forward(&ctx, f, x, nx, xr, xi) == SW_OK);
    CHECK(sw_fft_forward(&ctx, f, y, nx, yr, yi) == SW_OK);
    CHECK(sw_fft_forward(&ctx, f, z, nx, zr, zi) == SW_OK);
    double lin = 0, scale = 0, ex = 0, eX = 0;
    for (size_t k = 0; k < nb; k++) {
      lin = fmax(lin, hypot(zr[k] - (alpha * xr[k] + beta * yr[k]), zi[k] - (alpha * xi[k] + beta * yi[k])));
      scale = fmax(scale, hypot(zr[k], zi[k]));
      /* Parseval for the one-sided spectrum: bins other than DC and (n even) Nyquist
       * stand for two conjugate bins */
      double w = (k == 0 || (n % 2 == 0 && k == nb - 1)) ? 1.0 : 2.0;
      eX += w * (xr[k] * xr[k] + xi[k] * xi[k]);
    }
    for (size_t j = 0; j < nx; j++)
      ex += x[j] * x[j];
    eX /= (double)n;
    /* FFT rounding grows like log2(n) ulps relative to the largest bin: 1e-13 is ample */
    CHECK_ABS(lin / scale, 0, 1e-13);
    CHECK_REL(eX, ex, 1e-13);
    free(x);
    free(y);
    free(z);
    free(xr);
    free(xi);
    free(yr);
    free(yi);
    free(zr);
    free(zi);
    sw_fft_destroy(f);
  }
}

static void test_fft_good_size_and_window(void) {
  /* the smallest 5-smooth number ≥ n, by brute force */
  int bad = 0;
  for (size_t n = 1; n <= 3000; n++) {
    size_t g = sw_fft_good_size(n), m = n;
    while (m <= g) {
      size_t q = m;
      while (q % 2 == 0)
        q /= 2;
      while (q % 3 == 0)
        q /= 3;
      while (q % 5 == 0)
        q /= 5;
      if (q == 1) break;
      m++;
    }
    if (m != g) bad++;
  }
  CHECK(bad == 0);
  CHECK(sw_fft_good_size(0) == 0);
  CHECK(sw_fft_good_size(4000) == 4000);

  /* DFT-even Hann: Σ w = n/2 exactly in exact arithmetic, and w_j = w_{n−j} */
  double w[64];
  sw_window_fill(SW_WINDOW_HANN, 64, w);
  double s = 0, asym = 0;
  for (size_t j = 0; j < 64; j++)
    s += w[j];
  for (size_t j = 1; j < 64; j++)
    asym = fmax(asym, fabs(w[j] - w[64 - j]));
  CHECK_REL(s, 32.0, 1e-14);
  CHECK_ABS(asym, 0, 1e-15);
  CHECK_ABS(w[0], 0, 0);
  CHECK_ABS(w[32], 1, 1e-15);
  sw_window_fill(SW_WINDOW_RECT, 64, w);
  CHECK_ABS(w[17], 1, 0);
}

/* The FFT sums of correlations (sw_corr) against the direct sums written here, over
 * several channels and sizes (a kernel as long as the signal, a one-sample kernel,
 * sizes just past a power of two, autocorrelations alone), the same bits on a second run, a transform within
 * the workspace exactly, and the errors. */
static void test_corr(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_corr_t *w = NULL;
  CHECK(sw_corr_create(&ctx, 4000, &w) == SW_OK);
  static const size_t sizes[][3] = {{745, 1924, 745}, {1, 300, 1},     {65, 65, 65}, {216, 1606, 200},
                                    {3, 1, 2},        {2048, 1, 2048}, {100, 0, 100}};
  rng_t r = {42};
  double worst = 0;
  for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {
    size_t nc = sizes[k][0], nb = sizes[k][1], nr = sizes[k][2], nh = 3, ny = nb + nc - 1;
    double *c = malloc(nh * nc * sizeof *c), *y = malloc(nh * ny * sizeof *y);
    double *b = malloc((nb + 1) * sizeof *b), *rr = malloc(nr * sizeof *rr),
           *b2 = malloc((nb + 1) * sizeof *b2), *r2 = malloc(nr * sizeof *r2);
    for (size_t i = 0; i < nh * nc; i++)
      c[i] = rng_gauss(&r) + 2; /* not zero-mean: the sums' rounding at their largest */
    for (size_t i = 0; i < nh * ny; i++)
      y[i] = rng_gauss(&r);
    for (int rep = 0; rep < 2; rep++) {
      CHECK(sw_corr_begin(&ctx, w, nc, nb, nr) == SW_OK);
      for (size_t q = 0; q < nh; q++)
        sw_corr_add(w, c + q * nc, nb ? y + q * ny : NULL); /* no signal for no lags */
      sw_corr_end(w, nb ? (rep ? b2 : b) : NULL, rep ? r2 : rr);
    }
    CHECK(memcmp(b, b2, nb * sizeof *b) == 0 && memcmp(rr, r2, nr * sizeof *rr) == 0);
    double eb = 0, er = 0, sb = 1e-300, sr = 0;
    for (size_t j = 0; j < nb; j++) {
      double d = 0, a = 0;
      for (size_t q = 0; q < nh; q++)
        for (size_t i = 0; i < nc; i++) {
          d += c[q * nc + i] * y[q * ny + j + i];
          a += fabs(c[q * nc + i] * y[q * ny + j + i]);
        }
      eb = fmax(eb, fabs(b[j] - d));
      sb = fmax(sb, a);
    }
    for (size_t l = 0; l < nr; l++) {
      double d = 0;
      for (size_t q = 0; q < nh; q++)
        for (size_t i = 0; i + l < nc; i++)
          d += c[q * nc + i] * c[q * nc + i + l];
      er = fmax(er, fabs(rr[l] - d));
      sr = fmax(sr, fabs(d));
    }
    /* within a few hundred ulps of the largest sum of magnitudes */
    CHECK(eb <= 1e-13 * sb);
    CHECK(er <= 1e-13 * sr);
    worst = fmax(worst, fmax(eb / sb, er / sr));
    free(c), free(y), free(b), free(rr), free(b2), free(r2);
  }
  printf("correlations by FFT: worst error %.2g of the largest sum\n", worst);
  /* 4096, the workspace's length, is a transform it holds: 2048 lags of a kernel of 2049 */
  CHECK(sw_corr_begin(&ctx, w, 2049, 2048, 1) == SW_OK);
  CHECK(sw_corr_begin(&ctx, w, 2049, 2049, 1) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "within 4096");
  sw_ctx_init(&ctx);
  CHECK(sw_corr_begin(&ctx, w, 0, 10, 0) == SW_EDATA);
  sw_ctx_init(&ctx);
  CHECK(sw_corr_begin(&ctx, w, 10, 10, 11) == SW_EDATA);
  sw_corr_destroy(w);
  sw_corr_destroy(NULL);
  sw_ctx_init(&ctx);
  CHECK(sw_corr_create(&ctx, 1, &w) == SW_EDATA && w == NULL);
  sw_ctx_init(&ctx);
  /* a transform past FFTW's INT_MAX: 2^30 + 1 would round up to 2^31 */
  CHECK(sw_corr_create(&ctx, ((size_t)1 << 30) + 1, &w) == SW_EDATA && w == NULL);
  CHECK_CONTAINS(ctx.msg, "expected 2 to 1073741824");
}

static void test_amplitude_scaling(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t n = 4000, nb = n / 2 + 1, k0 = 82; /* bin 82 = 8.2 Hz at 0.1 Hz spacing */
  const double A = 2.5, phi = 0.4, c0 = 0.3;
  double *x = calloc(n, sizeof *x), *amp = calloc(nb, sizeof *amp);
  for (size_t j = 0; j < n; j++)
    x[j] = c0 + A * sin(2 * SW_PI * (double)(k0 * j) / (double)n + phi);
  sw_fft_t *f;
  CHECK(sw_fft_create(&ctx, n, &f) == SW_OK);
  CHECK_REL(sw_fft_resolution_hz(f, RATE_HZ), 0.1, 1e-15);
  /* rectangular: an on-bin sinusoid is exactly one bin of amplitude A, DC is c0 */
  CHECK(sw_fft_amplitude(&ctx, f, x, n, SW_WINDOW_RECT, amp) == SW_OK);
  CHECK_REL(amp[k0], A, 1e-12);
  CHECK_REL(amp[0], c0, 1e-12);
  CHECK_ABS(amp[k0 + 1], 0, 1e-12);
  /* Hann: its DFT has weights (−1/4, 1/2, −1/4) at bins −1, 0, 1, so an on-bin
   * sinusoid shows A at its bin and A/2 at each neighbour, DC c0 and c0/2 at bin 1 */
  CHECK(sw_fft_amplitude(&ctx, f, x, n, SW_WINDOW_HANN, amp) == SW_OK);
  CHECK_REL(amp[k0], A, 1e-12);
  CHECK_REL(amp[k0 - 1], A / 2, 1e-12);
  CHECK_REL(amp[k0 + 1], A / 2, 1e-12);
  CHECK_ABS(amp[k0 + 2], 0, 1e-12);
  CHECK_REL(amp[0], c0, 1e-12);
  /* Nyquist bin is not doubled: (−1)^j of amplitude B shows B there */
  for (size_t j = 0; j < n; j++)
    x[j] = (j % 2 ? -1.5 : 1.5);
  CHECK(sw_fft_amplitude(&ctx, f, x, n, SW_WINDOW_RECT, amp) == SW_OK);
  CHECK_REL(amp[nb - 1], 1.5, 1e-12);
  free(x);
  free(amp);
  sw_fft_destroy(f);
}

/* ---------------------------------------------------------- spectral peak ---- */

/* Magnitude of the DFT-even Hann kernel of a long record at ν original bins from the
 * tone (its continuous limit): |sinc ν / (1 − ν²)|, normalised to 1 at ν = 0. */
static double hann_kernel(double nu) {
  if (fabs(nu) < 1e-12) return 1.0;
  if (fabs(fabs(nu) - 1) < 1e-12) return 0.5;
  return fabs(sin(SW_PI * nu) / (SW_PI * nu) / (1 - nu * nu));
}
/* Error (in padded bins) of the log-parabola estimator applied to that kernel sampled at
 * spacing 1/P, for a tone d padded bins above the largest bin: what the estimator
 * must show on a clean long sinusoid. */
static double predicted_bias(double d, double P) {
  double al = log(hann_kernel((-1 - d) / P)), be = log(hann_kernel(-d / P)),
         ga = log(hann_kernel((1 - d) / P));
  return 0.5 * (al - ga) / (al - 2 * be + ga) - d;
}
/* The estimator's amplitude on that kernel, relative to the true amplitude. */
static double predicted_amp(double d, double P) {
  double al = log(hann_kernel((-1 - d) / P)), be = log(hann_kernel(-d / P)),
         ga = log(hann_kernel((1 - d) / P));
  double p = 0.5 * (al - ga) / (al - 2 * be + ga);
  return exp(be - 0.25 * (al - ga) * p);
}

static void test_peak_interpolation(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t nx = 4000; /* 10 s at 400 Hz: 0.1 Hz bins */
  double *x = calloc(nx, sizeof *x);
  const double A = 1.7;
  const double freqs[] = {8.158, 8.125, 8.173, 20.03}; /* 0.58, 0.25, 0.73, 0.3 bins off the grid */
  for (unsigned P = 1; P <= 4; P *= 2) {
    sw_fft_t *f;
    CHECK(sw_fft_create(&ctx, nx * P, &f) == SW_OK);
    size_t nb = sw_fft_bins(f);
    double *amp = calloc(nb, sizeof *amp), df = sw_fft_resolution_hz(f, RATE_HZ);
    double bound = 0, abound = 0;
    for (int i = -500; i <= 500; i++) {
      bound = fmax(bound, fabs(predicted_bias(i / 1000.0, P)));
      abound = fmax(abound, fabs(predicted_amp(i / 1000.0, P) - 1));
    }
    /* the estimator's worst case is a small fraction of a bin: 0.016 bin unpadded,
     * falling ~P^-2 with padding (the main lobe is sampled closer to its vertex); its
     * amplitude error is ~3 % unpadded against the 15 % scalloping loss of Hann */
    CHECK(bound < 0.02 / (P * P));
    CHECK(abound < 0.04 / (P * P));
    for (size_t q = 0; q < sizeof freqs / sizeof *freqs; q++) {
      for (size_t j = 0; j < nx; j++)
        x[j] = A * sin(2 * SW_PI * freqs[q] * (double)j / RATE_HZ + 0.3);
      CHECK(sw_fft_amplitude(&ctx, f, x, nx, SW_WINDOW_HANN, amp) == SW_OK);
      sw_peak_t pk;
      CHECK(sw_spectrum_peak_find(&ctx, amp, nb, df, 5, 25, &pk) == SW_OK);
      double d = freqs[q] / df - (double)pk.bin, err = (pk.freq_hz - freqs[q]) / df;
      /* matches the kernel's prediction; the residue (finite-N Dirichlet kernel, the
       * negative-frequency image 2f away) is below 1e-5 padded bins at 4000 samples */
      CHECK_ABS(err, predicted_bias(d, P), 1e-4);
      CHECK(fabs(err) <= bound + 1e-4);
      /* amplitude: the log-parabola's vertex, as predicted from the kernel */
      CHECK_REL(pk.amplitude, A * predicted_amp(d, P), 1e-5);
      CHECK_REL(pk.amplitude, A, abound + 1e-5);
    }
    free(amp);
    sw_fft_destroy(f);
  }
  free(x);
}

static void test_half_power_damping(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  /* free decay f = 8.158 Hz, ζ = 0.02, 10 s: it falls by e^{−ζω·10 s} = 3.5e-5, so the
   * record holds all of it and, under the rectangular window, the spectrum is the SDOF
   * Lorentzian whose half-power points are ω_d ± ζω */
  const double f0 = 8.158, zeta = 0.02, w0 = 2 * SW_PI * f0, wd = w0 * sqrt(1 - zeta * zeta);
  size_t nx = 4000, n = 8 * nx; /* 8× padding: bins of 0.0125 Hz against a 0.33 Hz bandwidth */
  double *x = calloc(nx, sizeof *x);
  for (size_t j = 0; j < nx; j++) {
    double t = (double)j / RATE_HZ;
    x[j] = exp(-zeta * w0 * t) * sin(wd * t);
  }
  sw_fft_t *f;
  CHECK(sw_fft_create(&ctx, n, &f) == SW_OK);
  size_t nb = sw_fft_bins(f);
  double *amp = calloc(nb, sizeof *amp);
  CHECK(sw_fft_amplitude(&ctx, f, x, nx, SW_WINDOW_RECT, amp) == SW_OK);
  sw_peak_t pk;
  CHECK(sw_spectrum_peak_find(&ctx, amp, nb, sw_fft_resolution_hz(f, RATE_HZ), 5, 12, &pk) == SW_OK);
  /* The Lorentzian is distorted at O(ζ) = 2 % by the negative-frequency image and the
   * sine phase, and sampled at 1/26 of its bandwidth with linear interpolation between
   * bins: ζ within 5 %, the peak within 2 % of the bandwidth 2ζf of the damped frequency */
  CHECK_REL(pk.zeta, zeta, 0.05);
  CHECK_ABS(pk.freq_hz, wd / (2 * SW_PI), 0.02 * 2 * zeta * f0);
  CHECK(pk.f1_hz < pk.freq_hz && pk.freq_hz < pk.f2_hz);
  free(x);
  free(amp);
  sw_fft_destroy(f);
}

static void test_peak_errors(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  double amp[11] = {0, 1, 2, 3, 4, 5, 4, 3, 2, 1, 0};
  sw_peak_t pk;
  /* a clean parabola-free case first: peak at bin 5, symmetric → offset 0 */
  CHECK(sw_spectrum_peak_find(&ctx, amp, 11, 1.0, 2, 8, &pk) == SW_OK);
  CHECK(pk.bin == 5);
  CHECK_ABS(pk.offset_bin, 0, 1e-15);
  /* the half-power level 5/√2 = 3.54 is crossed between bins 3 and 4: 3 + 0.54 */
  CHECK_ABS(pk.f1_hz, 3 + (5 / sqrt(2.0) - 3), 1e-12);
  CHECK_ABS(pk.f2_hz, 7 - (5 / sqrt(2.0) - 3), 1e-12);
  CHECK_ABS(pk.zeta, (pk.f2_hz - pk.f1_hz) / 10, 1e-15);

  sw_ctx_clear(&ctx);
  CHECK(sw_spectrum_peak_find(&ctx, amp, 11, 1.0, 6, 12, &pk) == SW_EDATA); /* beyond the last bin */
  CHECK_CONTAINS(ctx.msg, "Nyquist");
  sw_ctx_clear(&ctx);
  CHECK(sw_spectrum_peak_find(&ctx, amp, 11, 1.0, 6, 9, &pk) == SW_EDATA); /* falling: peak below band */
  CHECK_CONTAINS(ctx.msg, "lower edge");
  sw_ctx_clear(&ctx);
  CHECK(sw_spectrum_peak_find(&ctx, amp, 11, 1.0, 1, 4, &pk) == SW_EDATA); /* rising: peak above band */
  CHECK_CONTAINS(ctx.msg, "upper edge");
  CHECK(ctx.status == SW_EDATA);
  sw_ctx_clear(&ctx);
  CHECK(sw_spectrum_peak_find(&ctx, amp, 11, 1.0, 4.2, 4.8, &pk) == SW_EDATA); /* no bin inside */
  CHECK_CONTAINS(ctx.msg, "holds no bin");
  sw_ctx_clear(&ctx);
  CHECK(sw_spectrum_peak_find(&ctx, amp, 11, 1.0, 5, 3, &pk) == SW_EDATA); /* inverted */
  sw_ctx_clear(&ctx);
  double zero[5] = {0};
  CHECK(sw_spectrum_peak_find(&ctx, zero, 5, 1.0, 1, 3, &pk) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "zero");

  /* FFT error paths */
  sw_fft_t *f = NULL;
  sw_ctx_clear(&ctx);
  CHECK(sw_fft_create(&ctx, 0, &f) == SW_EDATA && f == NULL);
  CHECK_CONTAINS(ctx.msg, "FFT length 0");
  CHECK(sw_fft_create(&ctx, 8, &f) == SW_OK);
  double x[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9}, re[5], im[5], a5[5];
  sw_ctx_clear(&ctx);
  CHECK(sw_fft_forward(&ctx, f, x, 0, re, im) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "empty");
  sw_ctx_clear(&ctx);
  CHECK(sw_fft_forward(&ctx, f, x, 9, re, im) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "longer than the FFT length 8");
  sw_ctx_clear(&ctx);
  CHECK(sw_fft_amplitude(&ctx, f, x, 1, SW_WINDOW_HANN, a5) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "Hann");
  sw_fft_destroy(f);
  sw_fft_destroy(NULL);
}

/* --------------------------------------------------------------- detrend ---- */

static void test_detrend(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t n = 4000;
  double *x = calloc(n, sizeof *x), coef[SW_DETREND_MAX_ORDER + 1];
  /* an exact cubic in t ∈ [−1, 1] (magnitude ~ 10): removed to rounding, and its
   * coefficients returned. The Legendre normal equations have condition ~7 and the
   * sums run over 4000 terms: 1e-12 of the trend's size is a few hundred ulps. */
  const double c[4] = {3.0, -2.0, 1.5, 4.0};
  for (unsigned order = 1; order <= 3; order++) {
    for (size_t i = 0; i < n; i++) {
      double t = (2.0 * (double)i - (double)(n - 1)) / (double)(n - 1), v = 0;
      for (unsigned k = 0; k <= order; k++)
        v += c[k] * pow(t, k);
      x[i] = v;
    }
    CHECK(sw_detrend_poly(&ctx, x, n, order, NULL, 0, coef) == SW_OK);
    CHECK_ABS(max_abs(x, n), 0, 1e-12 * 10);
    for (unsigned k = 0; k <= order; k++)
      CHECK_ABS(coef[k], c[k], 1e-12 * 10);
    for (unsigned k = order + 1; k <= SW_DETREND_MAX_ORDER; k++)
      CHECK_ABS(coef[k], 0, 0);
  }

  /* linear drift under a passage: fitted on the quiet first and last 20 %, the drift
   * goes and the passage in the middle stays exactly as it was */
  double *burst = calloc(n, sizeof *burst);
  for (size_t i = 1200; i < 2800; i++)
    burst[i] = 50 * sin(SW_PI * (double)(i - 1200) / 1600.0);
  for (size_t i = 0; i < n; i++)
    x[i] = burst[i] + 7.0 + 0.004 * (double)i;
  sw_index_range_t quiet[2] = {{0, 800}, {3200, 4000}};
  CHECK(sw_detrend_poly(&ctx, x, n, 1, quiet, 2, NULL) == SW_OK);
  double err = 0;
  for (size_t i = 0; i < n; i++)
    err = fmax(err, fabs(x[i] - burst[i]));
  CHECK_ABS(err, 0, 1e-12 * 50);
  /* the same fit over the whole record would tilt and lower the passage: that is what
   * the ranges are for (its mean, 50·2/π·0.4 = 12.7, is absorbed into the offset) */
  for (size_t i = 0; i < n; i++)
    x[i] = burst[i] + 7.0 + 0.004 * (double)i;
  CHECK(sw_detrend_poly(&ctx, x, n, 1, NULL, 0, NULL) == SW_OK);
  err = 0;
  for (size_t i = 0; i < n; i++)
    err = fmax(err, fabs(x[i] - burst[i]));
  CHECK(err > 1.0);

  /* many channels at once (more than fit on the stack): each as it alone would be,
   * to the bit, and its coefficients the same */
  enum { NCH = 70 };
  double *chan[NCH], *one = calloc(n, sizeof *one), (*cf)[SW_DETREND_MAX_ORDER + 1] = calloc(NCH, sizeof *cf);
  size_t same = 0, coef_same = 0;
  for (size_t q = 0; q < NCH; q++) {
    chan[q] = calloc(n, sizeof *chan[q]);
    for (size_t i = 0; chan[q] && i < n; i++)
      chan[q][i] = burst[i] * (double)(q % 7) + 3.0 * (double)q - 0.002 * (double)(q * i % 997) +
                   1e-3 * (double)(i * i % 13);
  }
  CHECK(sw_detrend_poly_channels(&ctx, chan, NCH, n, 2, quiet, 2, cf) == SW_OK);
  for (size_t q = 0; q < NCH; q++) {
    for (size_t i = 0; i < n; i++)
      one[i] = burst[i] * (double)(q % 7) + 3.0 * (double)q - 0.002 * (double)(q * i % 997) +
               1e-3 * (double)(i * i % 13);
    CHECK(sw_detrend_poly(&ctx, one, n, 2, quiet, 2, coef) == SW_OK);
    same += memcmp(one, chan[q], n * sizeof *one) == 0;
    coef_same += memcmp(coef, cf[q], sizeof coef) == 0;
    free(chan[q]);
  }
  CHECK(same == NCH);
  CHECK(coef_same == NCH);
  free(one);
  free(cf);

  /* errors */
  sw_ctx_clear(&ctx);
  CHECK(sw_detrend_poly(&ctx, x, 0, 1, NULL, 0, NULL) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "empty");
  sw_ctx_clear(&ctx);
  CHECK(sw_detrend_poly(&ctx, x, n, 4, NULL, 0, NULL) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "order 4");
  sw_index_range_t beyond = {3000, 4001}, empty = {10, 10}, few = {5, 7};
  sw_index_range_t overlap[2] = {{0, 100}, {50, 200}};
  sw_ctx_clear(&ctx);
  CHECK(sw_detrend_poly(&ctx, x, n, 1, &beyond, 1, NULL) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "[3000, 4001)");
  sw_ctx_clear(&ctx);
  CHECK(sw_detrend_poly(&ctx, x, n, 1, &empty, 1, NULL) == SW_EDATA);
  sw_ctx_clear(&ctx);
  CHECK(sw_detrend_poly(&ctx, x, n, 1, overlap, 2, NULL) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "overlaps");
  sw_ctx_clear(&ctx);
  CHECK(sw_detrend_poly(&ctx, x, n, 2, &few, 1, NULL) == SW_EDATA); /* 2 samples, 3 coefficients */
  CHECK_CONTAINS(ctx.msg, "cannot determine");
  free(x);
  free(burst);
}

/* ---------------------------------------------------------------- filter ---- */

/* Butterworth magnitude² after the bilinear transform, one pass:
 * 1 / (1 + (tan(πf/fs) / tan(πfc/fs))^{2N}) for the low-pass, the ratio inverted for
 * the high-pass (Oppenheim & Schafer §7.2.2). It is also the amplitude gain of the
 * forward-backward (zero-phase) filter. */
static double bw_lp2(double f, double fc, unsigned N) {
  return 1 / (1 + pow(tan(SW_PI * f / RATE_HZ) / tan(SW_PI * fc / RATE_HZ), 2.0 * N));
}
static double bw_hp2(double f, double fc, unsigned N) {
  return 1 / (1 + pow(tan(SW_PI * fc / RATE_HZ) / tan(SW_PI * f / RATE_HZ), 2.0 * N));
}

/* Amplitude and phase (relative to sin(2πf t + phi)) of frequency f in x[i0, i0+m),
 * by projection: exact when the window holds whole cycles of f and of the other tones. */
static void project(const double *x, size_t i0, size_t m, double f, double phi, double *gain, double *phase) {
  double p = 0, q = 0;
  for (size_t i = i0; i < i0 + m; i++) {
    double th = 2 * SW_PI * f * (double)i / RATE_HZ + phi;
    p += x[i] * sin(th);
    q += x[i] * cos(th);
  }
  *gain = 2 * hypot(p, q) / (double)m;
  *phase = atan2(q, p);
}

static void test_filter(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t n = 8000; /* 20 s */
  double *x = calloc(n, sizeof *x);
  const double fc = 10.0, f_lo = 1.0, f_hi = 40.0, ph1 = 0.3, ph2 = -1.1;

  for (unsigned N = 1; N <= 4; N++) {
    sw_filter_opts_t o;
    sw_filter_opts_default(&o);
    o.kind = SW_FILTER_LOWPASS;
    o.order = N;
    o.f_high_hz = fc;
    o.rate_hz = RATE_HZ;
    sw_filter_t *flt;
    CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_OK);
    /* design: the coefficients reproduce the closed form, squared by the two passes */
    double worst = 0;
    for (double f = 0.5; f < 200; f += 3.7)
      worst = fmax(worst, fabs(sw_filter_gain(flt, f) / bw_lp2(f, fc, N) - 1));
    CHECK_ABS(worst, 0, 1e-11);
    CHECK_REL(sw_filter_gain(flt, fc), 0.5, 1e-12); /* −3 dB per pass, −6 dB after both */

    /* application: a 1 Hz and a 40 Hz tone; gains and phases measured over the middle
     * 10 s (whole cycles of both), where the edge transients — envelope
     * e^{−2π sin(π/2N) fc t}, below 1e-30 after 5 s even for N = 4 — are gone */
    for (size_t i = 0; i < n; i++) {
      double t = (double)i / RATE_HZ;
      x[i] = sin(2 * SW_PI * f_lo * t + ph1) + sin(2 * SW_PI * f_hi * t + ph2);
    }
    CHECK(sw_filter_apply(&ctx, flt, x, n) == SW_OK);
    double g, p;
    project(x, 2000, 4000, f_lo, ph1, &g, &p);
    CHECK_REL(g, bw_lp2(f_lo, fc, N), 1e-9);
    CHECK_ABS(p, 0, 1e-9); /* zero phase */
    project(x, 2000, 4000, f_hi, ph2, &g, &p);
    double want = bw_lp2(f_hi, fc, N); /* 0.055 (N = 1) down to 1.2e-5 (N = 4) */
    /* the absolute rounding of the sums (~1e-15) against a gain as small as 1e-10 */
    CHECK_REL(g, want, 1e-4);
    CHECK_ABS(p, 0, 1e-4);
    sw_filter_destroy(flt);
  }

  /* high-pass (odd order) and band-pass: design against the closed forms */
  {
    sw_filter_opts_t o;
    sw_filter_opts_default(&o);
    o.kind = SW_FILTER_HIGHPASS;
    o.order = 3;
    o.f_low_hz = 2.0;
    o.rate_hz = RATE_HZ;
    sw_filter_t *flt;
    CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_OK);
    CHECK(sw_filter_pad(flt) == 600); /* 3 periods of 2 Hz at 400 Hz */
    double worst = 0;
    for (double f = 0.1; f < 200; f += 1.3)
      worst = fmax(worst, fabs(sw_filter_gain(flt, f) / bw_hp2(f, 2.0, 3) - 1));
    /* the high-pass numerator (1 − z⁻¹)² cancels near DC: relative rounding ε/θ² with
     * θ = 2π · 0.1 Hz / 400 Hz is 4.5e-11 at the lowest frequency swept */
    CHECK_ABS(worst, 0, 1e-9);
    /* a constant offset and a linear drift are removed apart from the edges */
    for (size_t i = 0; i < n; i++)
      x[i] = 5.0 + 1e-3 * (double)i + sin(2 * SW_PI * 8.0 * (double)i / RATE_HZ);
    CHECK(sw_filter_apply(&ctx, flt, x, n) == SW_OK);
    double g, p;
    project(x, 2000, 4000, 8.0, 0.0, &g, &p);
    CHECK_REL(g, bw_hp2(8.0, 2.0, 3), 1e-6);
    CHECK_ABS(p, 0, 1e-6);
    sw_filter_destroy(flt);

    o.kind = SW_FILTER_BANDPASS;
    o.order = 4;
    o.f_low_hz = 5.0;
    o.f_high_hz = 12.0;
    CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_OK);
    worst = 0;
    for (double f = 0.1; f < 200; f += 1.3)
      worst = fmax(worst, fabs(sw_filter_gain(flt, f) / (bw_hp2(f, 5.0, 4) * bw_lp2(f, 12.0, 4)) - 1));
    CHECK_ABS(worst, 0, 1e-9); /* as for the high-pass */
    sw_filter_destroy(flt);
  }

  /* errors */
  sw_filter_opts_t o;
  sw_filter_opts_default(&o);
  o.rate_hz = RATE_HZ;
  sw_filter_t *flt = NULL;
  o.f_high_hz = 200.0; /* = Nyquist */
  sw_ctx_clear(&ctx);
  CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_EDATA && flt == NULL);
  CHECK_CONTAINS(ctx.msg, "Nyquist");
  o.f_high_hz = 10.0;
  o.order = 0;
  sw_ctx_clear(&ctx);
  CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "order 0");
  o.order = SW_FILTER_MAX_ORDER + 1;
  CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_EDATA);
  o.order = 2;
  o.kind = SW_FILTER_BANDPASS;
  o.f_low_hz = 12.0;
  sw_ctx_clear(&ctx);
  CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "f_low_hz < f_high_hz");
  o.kind = SW_FILTER_HIGHPASS;
  o.f_low_hz = 0.0;
  CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_EDATA);
  o.kind = SW_FILTER_LOWPASS;
  o.rate_hz = 0;
  CHECK(sw_filter_create(&ctx, &o, n, &flt) == SW_EDATA);
  o.rate_hz = RATE_HZ;
  CHECK(sw_filter_create(&ctx, &o, 1000, &flt) == SW_OK); /* pad 3 · 400/10 = 120 */
  sw_ctx_clear(&ctx);
  CHECK(sw_filter_apply(&ctx, flt, x, 1001) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "workspace holds 1000");
  sw_ctx_clear(&ctx);
  CHECK(sw_filter_apply(&ctx, flt, x, 120) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "padding of 120");
  sw_filter_destroy(flt);
  sw_filter_destroy(NULL);
  free(x);
}

/* ------------------------------------------------------- damped-sine fit ---- */

#define NCH 3
static const double F_TRUE = 8.158; /* the paper's identified first frequency (§4.1) */
static const double ZETA_TRUE = 0.02;
static const double AMP_TRUE[NCH] = {1.0, 0.5, -0.3}; /* a signed strain mode shape */
static const double OFF_TRUE[NCH] = {0.1, -0.05, 0.2};
static const double PHASE_TRUE = 0.7;

/* Channel-major synthetic free vibration of n samples, with white noise of standard
 * deviation sigma (seeded) on every channel. */
static void synth(double *y, size_t n, double sigma, uint64_t seed) {
  rng_t r = {seed};
  double w = 2 * SW_PI * F_TRUE, wd = w * sqrt(1 - ZETA_TRUE * ZETA_TRUE);
  for (size_t c = 0; c < NCH; c++)
    for (size_t i = 0; i < n; i++) {
      double t = (double)i / RATE_HZ;
      y[c * n + i] = AMP_TRUE[c] * exp(-ZETA_TRUE * w * t) * sin(wd * t + PHASE_TRUE) + OFF_TRUE[c];
      if (sigma > 0) y[c * n + i] += sigma * rng_gauss(&r);
    }
}

static sw_signal_view_t channel_major(const double *y, size_t n) {
  sw_signal_view_t v = {y, n, NCH, 1, n, RATE_HZ};
  return v;
}

static void test_dsfit_clean(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t n = 4000; /* 10 s at 400 Hz */
  double *y = calloc(NCH * n, sizeof *y), *rows = calloc(NCH * n, sizeof *rows);
  synth(y, n, 0, 0);
  sw_dsfit_t *fit;
  CHECK(sw_dsfit_create(&ctx, NULL, n, NCH, &fit) == SW_OK);
  sw_signal_view_t v = channel_major(y, n);
  sw_dsfit_result_t r;
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &r) == SW_OK);
  /* noise-free: the model is exact, so only the optimiser's tolerance (xtol_rel 1e-10)
   * and rounding limit the estimates; the brief's 1e-5 and 1 % are loose bounds */
  CHECK_REL(r.freq_hz, F_TRUE, 1e-5);
  CHECK_REL(r.zeta, ZETA_TRUE, 1e-2);
  CHECK_REL(r.freq_hz, F_TRUE, 1e-8);
  CHECK_REL(r.zeta, ZETA_TRUE, 1e-6);
  CHECK_REL(r.freq_damped_hz, F_TRUE * sqrt(1 - ZETA_TRUE * ZETA_TRUE), 1e-8);
  CHECK(r.n_channels == NCH && r.ref_channel == 0);
  for (size_t c = 0; c < NCH; c++) {
    CHECK_REL(r.amplitude[c], AMP_TRUE[c], 1e-6); /* signs included */
    CHECK_ABS(r.quadrature[c], 0, 1e-6);          /* a real mode */
    CHECK_ABS(r.offset[c], OFF_TRUE[c], 1e-6);
    CHECK_ABS(r.rms_channel[c], 0, 1e-6);
  }
  CHECK_ABS(r.phase_rad[0], PHASE_TRUE, 1e-6);
  CHECK_ABS(r.phase_rad[2], PHASE_TRUE - SW_PI, 1e-6); /* negative amplitude = phase shifted by π */
  CHECK(r.snr_db > 100);
  CHECK(r.stop == SW_DSFIT_STOP_FTOL || r.stop == SW_DSFIT_STOP_XTOL || r.stop == SW_DSFIT_STOP_ROUNDOFF);
  CHECK(r.n_evals > 0 && r.n_evals < 1000);
  CHECK(!r.freq_at_bound && !r.zeta_at_bound);
  /* the start came from the spectrum: within the half-power band of the truth */
  CHECK_ABS(r.freq_start_hz, F_TRUE, ZETA_TRUE * F_TRUE);
  CHECK_STR(sw_dsfit_stop_text(r.stop), sw_dsfit_stop_text(r.stop)); /* non-NULL */
  CHECK_CONTAINS(sw_dsfit_stop_text(SW_DSFIT_STOP_XTOL), "xtol_rel");

  /* the same data as interleaved rows (time × channel) give the same bits */
  for (size_t c = 0; c < NCH; c++)
    for (size_t i = 0; i < n; i++)
      rows[i * NCH + c] = y[c * n + i];
  sw_signal_view_t vr = {rows, n, NCH, NCH, 1, RATE_HZ};
  double a0[NCH];
  memcpy(a0, r.amplitude, sizeof a0);
  double f_cm = r.freq_hz, z_cm = r.zeta;
  sw_dsfit_result_t r2;
  CHECK(sw_dsfit_run(&ctx, fit, &vr, 5.0, 12.0, &r2) == SW_OK);
  CHECK(memcmp(&f_cm, &r2.freq_hz, sizeof f_cm) == 0);
  CHECK(memcmp(&z_cm, &r2.zeta, sizeof z_cm) == 0);
  CHECK(memcmp(a0, r2.amplitude, sizeof a0) == 0);

  /* the subplex algorithm reaches the same optimum */
  sw_dsfit_opts_t o;
  sw_dsfit_opts_default(&o);
  o.algorithm = SW_DSFIT_SBPLX;
  sw_dsfit_t *fit2;
  CHECK(sw_dsfit_create(&ctx, &o, n, NCH, &fit2) == SW_OK);
  CHECK(sw_dsfit_run(&ctx, fit2, &v, 5.0, 12.0, &r2) == SW_OK);
  CHECK_REL(r2.freq_hz, F_TRUE, 1e-7);
  CHECK_REL(r2.zeta, ZETA_TRUE, 1e-5);
  sw_dsfit_destroy(fit2);
  sw_dsfit_destroy(fit);
  free(y);
  free(rows);
}

static void test_dsfit_noise_and_determinism(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t n = 4000;
  double *y = calloc(NCH * n, sizeof *y);
  /* σ = 10 % of the largest amplitude, on every channel. Cramér–Rao for a damped
   * sinusoid (decay rate a = ζω = 1.03 s⁻¹, rate fs, amplitudes A_c, phase unknown):
   * var ω ≈ var a ≈ 16σ²a³ / (fs Σ A_c²), so σ_f/f ≈ 3.5e-4 and σ_ζ/ζ ≈ 1.7 %. The
   * bounds, 0.1 % and 20 %, are 3 and 12 standard deviations; the seed is fixed, so
   * the outcome is too. */
  synth(y, n, 0.1, 2015);
  sw_dsfit_t *fit;
  CHECK(sw_dsfit_create(&ctx, NULL, n, NCH, &fit) == SW_OK);
  sw_signal_view_t v = channel_major(y, n);
  sw_dsfit_result_t r;
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &r) == SW_OK);
  CHECK_REL(r.freq_hz, F_TRUE, 1e-3);
  CHECK_REL(r.zeta, ZETA_TRUE, 0.2);
  CHECK(r.ref_channel == 0);
  /* amplitudes: σ_A ≈ σ √(8a/fs) ≈ 0.014 (the decay rate's correlation included),
   * so 0.05 is 3.5 standard deviations; the signs are what the mode shape needs */
  for (size_t c = 0; c < NCH; c++)
    CHECK_ABS(r.amplitude[c], AMP_TRUE[c], 0.05);
  CHECK(r.amplitude[0] > 0 && r.amplitude[1] > 0 && r.amplitude[2] < 0);
  /* the residual is the noise: RMS within 5 % of σ (4000 samples per channel) */
  CHECK_REL(r.rms_residual, 0.1, 0.05);
  CHECK(r.snr_db > 0 && isfinite(r.snr_db));
  CHECK(r.stop == SW_DSFIT_STOP_FTOL || r.stop == SW_DSFIT_STOP_XTOL);

  /* deterministic: the same input gives the same bits, in this workspace and a new one */
  double a0[NCH], f0 = r.freq_hz, z0 = r.zeta, rms0 = r.rms_residual;
  memcpy(a0, r.amplitude, sizeof a0);
  for (int rep = 0; rep < 2; rep++) {
    sw_dsfit_t *w = fit, *fresh = NULL;
    if (rep == 1) {
      CHECK(sw_dsfit_create(&ctx, NULL, n, NCH, &fresh) == SW_OK);
      w = fresh;
    }
    sw_dsfit_result_t q;
    CHECK(sw_dsfit_run(&ctx, w, &v, 5.0, 12.0, &q) == SW_OK);
    CHECK(memcmp(&f0, &q.freq_hz, sizeof f0) == 0);
    CHECK(memcmp(&z0, &q.zeta, sizeof z0) == 0);
    CHECK(memcmp(&rms0, &q.rms_residual, sizeof rms0) == 0);
    CHECK(memcmp(a0, q.amplitude, sizeof a0) == 0);
    CHECK(q.n_evals == r.n_evals);
    sw_dsfit_destroy(fresh);
  }
  sw_dsfit_destroy(fit);
  free(y);
}

static void test_dsfit_errors(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  size_t n = 4000;
  double *y = calloc(NCH * n, sizeof *y);
  synth(y, n, 0, 0);
  sw_dsfit_t *fit = NULL;
  sw_dsfit_result_t r;

  /* bad options and sizes */
  sw_dsfit_opts_t o;
  sw_dsfit_opts_default(&o);
  o.zeta_max = 1.0;
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_create(&ctx, &o, n, NCH, &fit) == SW_EDATA && fit == NULL);
  CHECK_CONTAINS(ctx.msg, "zeta_max < 1");
  sw_dsfit_opts_default(&o);
  o.xtol_rel = 0;
  CHECK(sw_dsfit_create(&ctx, &o, n, NCH, &fit) == SW_EDATA);
  sw_dsfit_opts_default(&o);
  o.max_evals = 0;
  CHECK(sw_dsfit_create(&ctx, &o, n, NCH, &fit) == SW_EDATA);
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_create(&ctx, NULL, 0, NCH, &fit) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "0 samples");
  sw_dsfit_destroy(NULL);

  CHECK(sw_dsfit_create(&ctx, NULL, n, NCH, &fit) == SW_OK);
  /* n = 0 */
  sw_signal_view_t v = channel_major(y, 0);
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "empty segment");
  /* too short for the band: 0.2 s hold 2.4 periods of 12 Hz, 3 are needed */
  v = channel_major(y, 80);
  v.channel_stride = n;
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "too short");
  CHECK(ctx.status == SW_EDATA);
  /* too short for its peak: 0.3 s hold 3.6 periods of 12 Hz but 2.4 of the 8.16 Hz peak */
  v.n_samples = 120;
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "periods of its peak");
  /* band outside Nyquist, inverted band */
  v = channel_major(y, n);
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 250.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "Nyquist");
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 12.0, 5.0, &r) == SW_EDATA);
  /* no peak inside the band: the spectrum falls all the way through [10, 30] Hz */
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 10.0, 30.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "start spectrum");
  CHECK_CONTAINS(ctx.msg, "lower edge");
  /* larger than the workspace */
  v = channel_major(y, n);
  v.n_channels = NCH + 1;
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "workspace holds");
  /* a constant segment */
  double *flat = calloc(n, sizeof *flat);
  for (size_t i = 0; i < n; i++)
    flat[i] = 3.0;
  sw_signal_view_t vf = {flat, n, 1, 1, n, RATE_HZ};
  sw_ctx_clear(&ctx);
  CHECK(sw_dsfit_run(&ctx, fit, &vf, 5.0, 12.0, &r) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "constant");
  /* a bad rate */
  vf.rate_hz = 0;
  CHECK(sw_dsfit_run(&ctx, fit, &vf, 5.0, 12.0, &r) == SW_EDATA);
  /* max_evals reached is a stop reason, not a failure */
  sw_dsfit_opts_default(&o);
  o.max_evals = 5;
  sw_dsfit_t *few;
  CHECK(sw_dsfit_create(&ctx, &o, n, NCH, &few) == SW_OK);
  v = channel_major(y, n);
  CHECK(sw_dsfit_run(&ctx, few, &v, 5.0, 12.0, &r) == SW_OK);
  CHECK(r.stop == SW_DSFIT_STOP_MAXEVAL && r.n_evals == 5);
  sw_dsfit_destroy(few);
  sw_dsfit_destroy(fit);
  free(flat);
  free(y);
}

int main(void) {
  test_fft_definition_linearity_parseval();
  test_fft_good_size_and_window();
  test_corr();
  test_amplitude_scaling();
  test_peak_interpolation();
  test_half_power_damping();
  test_peak_errors();
  test_detrend();
  test_filter();
  test_dsfit_clean();
  test_dsfit_noise_and_determinism();
  test_dsfit_errors();
  return check_summary();
}
