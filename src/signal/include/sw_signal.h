/* strainwatch signal processing: windows, real FFT workspaces and amplitude spectra
 * (FFTW), spectral peaks with sub-bin interpolation and half-power damping,
 * least-squares polynomial detrending, zero-phase Butterworth filters, and the
 * multi-channel damped-sinusoid fit of a free-vibration segment (NLopt) that gives a
 * span's frequency, damping ratio and signed strain mode shape (Li et al. 2015, §3.3).
 *
 * Conventions: samples are uniformly spaced at rate_hz; sample i is at t = i / rate_hz
 * from the start of the array given. Everything is deterministic: FFTW plans are made
 * with FFTW_ESTIMATE, NLopt's local algorithms used here draw no random numbers, and
 * sums run in index order. Workspaces are sized at creation; nothing allocates per
 * sample. sw_fft_create and sw_dsfit_create are not thread-safe (FFTW's planner is
 * global); everything else is safe on distinct workspaces. */
#ifndef SW_SIGNAL_H
#define SW_SIGNAL_H

#include <stdbool.h>
#include <stddef.h>

#include "sw_core.h"

/* ---------------------------------------------------------------- windows ---- */

typedef enum sw_window {
  SW_WINDOW_RECT, /* no taper: right for a free decay that dies out within the record */
  SW_WINDOW_HANN, /* DFT-even Hann, w_j = 1/2 - 1/2 cos(2πj/n) (Harris 1978, "On the use of
                     windows for harmonic analysis with the DFT", Proc. IEEE 66(1)): for
                     steady or long records; sidelobes fall 18 dB/octave */
} sw_window_t;

/* Writes the n coefficients of window w to out (caller's array of n). */
void sw_window_fill(sw_window_t w, size_t n, double *out);

/* ------------------------------------------------------------------- FFT ---- */

/* A real-to-complex FFT of fixed length n with its buffers (FFTW r2c plan made with
 * FFTW_ESTIMATE). Opaque. */
typedef struct sw_fft sw_fft_t;

/* Creates an FFT workspace of length n ≥ 2 (n ≤ INT_MAX, FFTW's limit). Records
 * shorter than n are zero-padded to n. Caller destroys with sw_fft_destroy. */
sw_status_t sw_fft_create(sw_ctx_t *ctx, size_t n, sw_fft_t **out);
/* Frees a workspace; accepts NULL. */
void sw_fft_destroy(sw_fft_t *fft);

/* Transform length n. */
size_t sw_fft_size(const sw_fft_t *fft);
/* Number of non-negative frequency bins, n/2 + 1 (bin k is at k · rate_hz / n). */
size_t sw_fft_bins(const sw_fft_t *fft);
/* Bin spacing rate_hz / n (Hz) of the zero-padded spectrum. */
double sw_fft_resolution_hz(const sw_fft_t *fft, double rate_hz);
/* Smallest length ≥ n of the form 2^a 3^b 5^c, which FFTW transforms fastest; 0 if
 * there is none below SIZE_MAX / 5 or n is 0. */
size_t sw_fft_good_size(size_t n);

/* Unnormalised DFT of x[0..n_x) zero-padded to the plan length n:
 * X_k = Σ_j x_j e^{-2πi jk/n} for k = 0..n/2, written to re[k], im[k] (caller's arrays
 * of sw_fft_bins). Fails with SW_EDATA if n_x is 0 or exceeds n. */
sw_status_t sw_fft_forward(sw_ctx_t *ctx, sw_fft_t *fft, const double *x, size_t n_x, double *re, double *im);

/* One-sided amplitude spectrum of x[0..n_x) under window w (of length n_x), zero-padded
 * to n: amp_k = c_k |X_k| / Σ_j w_j with c_k = 2 except c = 1 at DC and (n even) at
 * Nyquist, so a sinusoid of amplitude A exactly on a bin shows amp = A (coherent-gain
 * correction, Harris 1978). Units of x. amp has sw_fft_bins entries. The record is
 * used as given: remove its mean or trend first (sw_detrend_poly), or DC leaks into the
 * low bins. SW_EDATA if n_x is 0, exceeds n, or is 1 under the Hann window (Σw = 0). */
sw_status_t sw_fft_amplitude(sw_ctx_t *ctx, sw_fft_t *fft, const double *x, size_t n_x, sw_window_t w,
                             double *amp);

/* ----------------------------------------------------------- correlations ---- */

/* Sums over channels of the correlations of kernels with signals and of the kernels'
 * autocorrelations, by real FFTs: FFTW r2c and c2r plans of every power of two from
 * 64 up to the length given at creation, made there with FFTW_ESTIMATE (so results are
 * the same bits on every run, and no plan is made afterwards: the workspace may be
 * used in a thread once created). Each sum costs O(N log N) a channel for transforms
 * of N ≥ the signal's length, where the direct sums cost the kernel's length times the
 * signal's. Opaque. */
typedef struct sw_corr sw_corr_t;

/* Creates a workspace for transforms of up to the least power of two ≥ n_max (n_max ≥
 * 2, ≤ 2^30, so that power is within FFTW's INT_MAX). Caller destroys with
 * sw_corr_destroy. */
sw_status_t sw_corr_create(sw_ctx_t *ctx, size_t n_max, sw_corr_t **out);
/* Frees a workspace; accepts NULL. */
void sw_corr_destroy(sw_corr_t *w);

/* Starts the sums for kernels of nc ≥ 1 samples, correlations of nb lags and
 * autocorrelations of nr ≤ nc lags: the transform is the least power of two ≥ nb + nc −
 * 1 and ≥ nc + nr − 1 (no lag wraps around). SW_EDATA when that exceeds the
 * workspace's length, or nc is 0. */
sw_status_t sw_corr_begin(sw_ctx_t *ctx, sw_corr_t *w, size_t nc, size_t nb, size_t nr);
/* Adds a channel to the sums begun: kernel c (nc samples) and signal y (nb + nc − 1
 * samples; y[j + d] meets c[d]; not read, and may be NULL, when nb is 0). */
void sw_corr_add(sw_corr_t *w, const double *c, const double *y);
/* Ends the sums: b[j] = Σ_channels Σ_d c[d] y[j + d] for j < nb and r[l] = Σ_channels
 * Σ_d c[d] c[d + l] for l < nr (c taken as 0 past nc; b not written, and may be
 * NULL, when nb is 0), to rounding of the order of
 * the machine epsilon times log2 N times the sums of |c| |y| and c² (the direct sums'
 * own rounding is of that order too). */
void sw_corr_end(sw_corr_t *w, double *b, double *r);

/* ---------------------------------------------------------- spectral peak ---- */

typedef struct sw_peak {
  size_t bin;        /* largest bin inside the band */
  double offset_bin; /* sub-bin offset of the interpolated peak, in (-1/2, 1/2] for a clean peak */
  double freq_hz;    /* interpolated peak frequency, (bin + offset_bin) · df */
  double amplitude;  /* interpolated peak amplitude (units of the spectrum) */
  double f1_hz;      /* lower half-power (−3 dB, amplitude/√2) frequency, NAN if not reached */
  double f2_hz;      /* upper half-power frequency, NAN if not reached */
  double zeta;       /* half-power damping estimate (f2 − f1) / (2 freq_hz), NAN if f1 or f2 is */
} sw_peak_t;

/* Finds the spectral peak of amplitude spectrum amp[0..n_bins) (bin k at k · df_hz)
 * inside [fmin_hz, fmax_hz]: the largest bin there, then the vertex of the parabola
 * through the log-amplitudes of it and its two neighbours (Smith, Spectral Audio Signal
 * Processing, "Quadratic interpolation of spectral peaks", eqs. 6.30–6.31; exact for a
 * Gaussian window, a small bias under Hann that zero padding shrinks). The half-power
 * points are where amp falls below amplitude/√2 on either side, interpolated linearly
 * between bins; they are searched over the whole spectrum, not only the band.
 * Fails with SW_EDATA when n_bins < 3, the band is empty, inverted, negative or
 * beyond the last bin (Nyquist), holds no bin, the spectrum there is zero, or the
 * largest bin is not a local maximum (the peak lies outside the band). */
sw_status_t sw_spectrum_peak_find(sw_ctx_t *ctx, const double *amp, size_t n_bins, double df_hz,
                                  double fmin_hz, double fmax_hz, sw_peak_t *out);

/* --------------------------------------------------------------- detrend ---- */

/* Highest order of polynomial trend sw_detrend_poly removes (cubic: offset, linear and
 * thermal drift of a passage record; higher orders start to follow the signal). */
#define SW_DETREND_MAX_ORDER 3

/* A half-open range [begin, end) of sample indices. */
typedef struct sw_index_range {
  size_t begin, end;
} sw_index_range_t;

/* Fits a polynomial of degree order (0..SW_DETREND_MAX_ORDER) to x by least squares,
 * over the samples of ranges[0..n_ranges) only (or all n if ranges is NULL), and
 * subtracts it from all n samples in place. Fitting on the quiet parts before and
 * after a passage leaves the passage itself undistorted. If coef is not NULL it
 * receives the trend in the power basis of t = (2i − (n − 1)) / (n − 1) ∈ [−1, 1]
 * (t = 0 when n = 1): trend_i = Σ_k coef[k] t^k, coef[k] = 0 for k > order.
 * Fails with SW_EDATA if n is 0, order is too high, a range is empty or beyond n, or the
 * ranges hold too few samples to determine the polynomial (order + 1 distinct ones). */
sw_status_t sw_detrend_poly(sw_ctx_t *ctx, double *x, size_t n, unsigned order,
                            const sw_index_range_t *ranges, size_t n_ranges,
                            double coef[SW_DETREND_MAX_ORDER + 1]);

/* The same for n_ch channels at once, each of n samples (ch[c]), the trend of each
 * fitted over the same ranges: the basis and the normal equations are made once, not
 * once a channel, and each channel's result is the one sw_detrend_poly gives it (to
 * the bit). coef, if not NULL, receives n_ch rows. Fails as sw_detrend_poly does, or
 * with SW_ENOMEM. */
sw_status_t sw_detrend_poly_channels(sw_ctx_t *ctx, double *const *ch, size_t n_ch, size_t n, unsigned order,
                                     const sw_index_range_t *ranges, size_t n_ranges,
                                     double (*coef)[SW_DETREND_MAX_ORDER + 1]);

/* ---------------------------------------------------------------- filter ---- */

/* Highest Butterworth order of each low- or high-pass part. */
#define SW_FILTER_MAX_ORDER 8

typedef enum sw_filter_kind {
  SW_FILTER_LOWPASS,  /* passes below f_high_hz */
  SW_FILTER_HIGHPASS, /* passes above f_low_hz */
  SW_FILTER_BANDPASS, /* high-pass at f_low_hz cascaded with low-pass at f_high_hz */
} sw_filter_kind_t;

typedef struct sw_filter_opts {
  sw_filter_kind_t kind; /* default SW_FILTER_LOWPASS */
  unsigned order;        /* Butterworth order of each part, 1..SW_FILTER_MAX_ORDER; default 2 */
  double f_low_hz;       /* high-pass cutoff (HIGHPASS, BANDPASS); no default, must be set */
  double f_high_hz;      /* low-pass cutoff (LOWPASS, BANDPASS); no default, must be set */
  double rate_hz;        /* sampling rate; no default, must be set */
  /* Length of the odd reflection added at each end before filtering, in periods of the
   * lowest cutoff; default 3, enough for a Butterworth's transient, whose envelope
   * decays by e^{-2π sin(π/2N) f_c t}, to fall by e^{-2π·3·sin(π/16)} ≈ 0.025 even at
   * order 8 — and the steady-state initial conditions remove most of it anyway. */
  double pad_periods;
} sw_filter_opts_t;

/* Fills the defaults above (cutoffs and rate set to 0, which create rejects). */
void sw_filter_opts_default(sw_filter_opts_t *o);

/* A zero-phase Butterworth filter: second-order sections (plus one first-order section
 * for an odd order) from the analogue prototype by the bilinear transform with the
 * cutoff pre-warped, K = tan(π f_c / rate) (Oppenheim & Schafer, Discrete-Time Signal
 * Processing, 3rd ed., §7.2.2 "Bilinear transformation"), run forward and then backward
 * over the record with odd-reflection padding and steady-state initial conditions (the
 * scheme of MATLAB's and SciPy's filtfilt). Opaque. */
typedef struct sw_filter sw_filter_t;

/* Designs the filter of o and allocates its workspace for records of up to n_max
 * samples. SW_EDATA for an unknown kind, an order out of range, a cutoff that is not
 * inside (0, rate/2), f_low_hz ≥ f_high_hz for a band-pass, rate_hz ≤ 0 or
 * pad_periods < 0. Caller destroys with sw_filter_destroy. */
sw_status_t sw_filter_create(sw_ctx_t *ctx, const sw_filter_opts_t *o, size_t n_max, sw_filter_t **out);
/* Frees a filter; accepts NULL. */
void sw_filter_destroy(sw_filter_t *f);

/* Filters x[0..n) in place with zero phase. The forward-backward pass squares the
 * magnitude response: at a cutoff the gain is 1/2 (−6 dB), not 1/√2. SW_EDATA if n
 * exceeds n_max or n ≤ the padding length (sw_filter_pad). */
sw_status_t sw_filter_apply(sw_ctx_t *ctx, sw_filter_t *f, double *x, size_t n);

/* Gain |H(e^{iωT})|² of the forward-backward filter at freq_hz, from its coefficients. */
double sw_filter_gain(const sw_filter_t *f, double freq_hz);
/* Samples of odd reflection added at each end (ceil(pad_periods · rate / lowest cutoff)). */
size_t sw_filter_pad(const sw_filter_t *f);

/* ------------------------------------------------------- damped-sine fit ---- */

/* A borrowed view of multi-channel samples: sample i of channel c is
 * data[c · channel_stride + i · sample_stride], so both channel-major
 * (sample_stride 1, channel_stride n) and interleaved rows (sample_stride n_channels,
 * channel_stride 1) are read without copying. */
typedef struct sw_signal_view {
  const double *data; /* borrowed */
  size_t n_samples, n_channels;
  size_t sample_stride, channel_stride;
  double rate_hz;
} sw_signal_view_t;

typedef enum sw_dsfit_algorithm {
  SW_DSFIT_BOBYQA, /* NLopt LN_BOBYQA: bounded quadratic-model trust region (Powell 2009) */
  SW_DSFIT_SBPLX,  /* NLopt LN_SBPLX: subplex (Rowan 1990), slower, no smoothness assumed */
} sw_dsfit_algorithm_t;

typedef struct sw_dsfit_opts {
  /* Bounds on the damping ratio; defaults 0 and 0.2. Bridges sit at 0.005–0.05; above
   * 0.2 a free decay barely completes an oscillation and the fit is ill-posed. */
  double zeta_min, zeta_max;
  /* Relative step in (f, ζ) below which NLopt stops; default 1e-10, far below the
   * statistical precision of any record (~3e-4 in f for 10 % noise over 10 s). */
  double xtol_rel;
  /* Relative change of the residual below which NLopt stops; default 1e-12. */
  double ftol_rel;
  /* Most objective evaluations; default 1000, a backstop: BOBYQA in these 2 unknowns
   * typically converges in about 40. */
  unsigned max_evals;
  /* The segment must hold at least this many periods of the frequency; also the
   * lower frequency bound is min_cycles / duration. Default 3: fewer cannot separate
   * frequency from decay. */
  double min_cycles;
  /* FFT length of the start spectrum ≥ zero_pad · n_max; default 8, so the half-power
   * points of a decay lasting the whole segment are resolved by several bins. */
  unsigned zero_pad;
  /* Window of the start spectrum; default SW_WINDOW_RECT, right for a free decay (a Hann
   * window suppresses its large start and narrows the peak). */
  sw_window_t window;
  sw_dsfit_algorithm_t algorithm; /* default SW_DSFIT_BOBYQA */
} sw_dsfit_opts_t;

/* Fills the defaults documented above. */
void sw_dsfit_opts_default(sw_dsfit_opts_t *o);

/* Why the optimiser stopped (NLopt's positive result codes). */
#define SW_DSFIT_STOP_MAP(X)                                                                                 \
  X(SW_DSFIT_STOP_FTOL, "converged: relative change of the residual below ftol_rel")                         \
  X(SW_DSFIT_STOP_XTOL, "converged: relative step in frequency and damping below xtol_rel")                  \
  X(SW_DSFIT_STOP_MAXEVAL, "stopped: max_evals objective evaluations reached")                               \
  X(SW_DSFIT_STOP_ROUNDOFF, "stopped: rounding errors limit further progress")                               \
  X(SW_DSFIT_STOP_OTHER, "stopped: NLopt reported success without a specific criterion")

typedef enum sw_dsfit_stop {
#define SW_X_ENUM(name, msg) name,
  SW_DSFIT_STOP_MAP(SW_X_ENUM)
#undef SW_X_ENUM
      SW_DSFIT_STOP_COUNT
} sw_dsfit_stop_t;

/* Text of a stop reason; never NULL. */
const char *sw_dsfit_stop_text(sw_dsfit_stop_t s);

/* Workspace of the damped-sinusoid fit. Opaque. */
typedef struct sw_dsfit sw_dsfit_t;

typedef struct sw_dsfit_result {
  double freq_hz;        /* undamped natural frequency f = ω / 2π */
  double freq_damped_hz; /* f √(1 − ζ²), the frequency of the oscillation */
  double zeta;           /* damping ratio */
  double freq_start_hz;  /* starting values, from the root-sum-square spectrum of the channels */
  double zeta_start;
  sw_peak_t peak; /* that spectrum's peak */
  size_t n_channels;
  size_t ref_channel; /* channel of largest amplitude; its signed amplitude is positive */
  /* Per channel (n_channels entries, owned by the workspace, valid until the next run or
   * destroy): y_c ≈ R_c e^{−ζωt} sin(ω_d t + φ_c) + d_c with t from the segment start. */
  const double *amplitude;   /* signed: R_c cos(φ_c − φ_ref), the mode shape (units of y) */
  const double *quadrature;  /* R_c sin(φ_c − φ_ref): ≈ 0 for a real (classically damped) mode */
  const double *phase_rad;   /* φ_c in (−π, π] */
  const double *offset;      /* d_c (units of y) */
  const double *rms_channel; /* RMS residual of the channel (units of y) */
  double rms_residual;       /* RMS residual over all channels and samples */
  /* 10 log10(energy of the fitted decays / residual energy) over the whole segment, +inf
   * if the fit is exact; a long quiet tail after the decay lowers it */
  double snr_db;
  sw_dsfit_stop_t stop; /* why NLopt stopped */
  int nlopt_result;     /* NLopt's code, for the record */
  unsigned n_evals;     /* objective evaluations */
  /* f ended on a bound (within xtol_rel of the bounds' distance): the optimum lies
   * outside [max(fmin, min_cycles / duration), fmax] and freq_hz is not it */
  bool freq_at_bound;
  bool zeta_at_bound; /* ζ ended on zeta_min or zeta_max, in the same sense */
} sw_dsfit_result_t;

/* Creates a fit workspace for segments of up to n_max samples and n_channels_max
 * channels, with options o (NULL for the defaults; copied). SW_EDATA for n_max or
 * n_channels_max of 0 or invalid options (bounds not 0 ≤ zeta_min < zeta_max < 1,
 * non-positive tolerances, max_evals, min_cycles or zero_pad). Caller destroys with
 * sw_dsfit_destroy. */
sw_status_t sw_dsfit_create(sw_ctx_t *ctx, const sw_dsfit_opts_t *o, size_t n_max, size_t n_channels_max,
                            sw_dsfit_t **out);
/* Frees a workspace; accepts NULL and half-built ones. */
void sw_dsfit_destroy(sw_dsfit_t *fit);

/* Fits y_c(t) = e^{−ζωt}(a_c sin ω_d t + b_c cos ω_d t) + d_c, ω_d = ω √(1 − ζ²), with f =
 * ω/2π and ζ shared by all channels, to the free-vibration segment y, f searched in
 * [fmin_hz, fmax_hz]. For fixed (f, ζ) the (a_c, b_c, d_c) are linear least squares and
 * are projected out (variable projection, Golub & Pereyra 1973, SIAM J. Numer. Anal.
 * 10(2)); NLopt minimises the remaining sum of squared residuals over (f, ζ) within
 * f ∈ [max(fmin, min_cycles / duration), fmax], ζ ∈ [zeta_min, zeta_max], starting from
 * the peak and half-power damping of the channels' root-sum-square spectrum (the middle
 * of the ζ bounds when the half-power points are missing or out of bounds). Channels
 * weigh equally (equal white noise). Remove drift first; the offset d_c is fitted.
 * Fails with SW_EDATA when the view is empty or larger than the workspace, rate_hz is
 * not positive, the band is not inside [0, rate/2], no peak is inside it, the segment
 * is constant or holds fewer than min_cycles periods; SW_ENUMERIC when NLopt fails. */
sw_status_t sw_dsfit_run(sw_ctx_t *ctx, sw_dsfit_t *fit, const sw_signal_view_t *y, double fmin_hz,
                         double fmax_hz, sw_dsfit_result_t *res);

/* ---- robust statistics ---- */

/* The median of v[0..n) (n ≥ 1), sorting v in place; for even n the mean of the
 * two middle values. */
double sw_median_sort(double *v, size_t n);

/* The scatter of v[0..n) as 1.4826 × the median absolute deviation from m (the
 * standard deviation for normal data, unmoved by a few outliers); v is
 * overwritten. 0 for n < 2. */
double sw_mad_sigma(double *v, size_t n, double m);

/* ---------------------------------------------------------------- rainflow ---- */

/* A counted cycle: its range (peak to valley, > 0), its mean and whether it is a
 * whole cycle (count 1) or a half (0.5). */
typedef struct sw_cycle {
  double range, mean;
  double count;
} sw_cycle_t;

/* The turning points of x[0..n) into tp (room for n), their number returned: the
 * first and the last sample, and every peak and valley between, a plateau as one
 * point; with gate > 0 a reversal smaller than gate is not one (the hysteresis
 * filter: the history is followed until it has moved back by gate from its
 * extreme). tp may not alias x. */
size_t sw_turning_points(const double *x, size_t n, double gate, double *tp);

/* Rainflow counting of the turning points tp[0..n) after ASTM E1049-85 (2017),
 * 5.4.4: ranges X (the newest) and Y (the one before) compared as each point is
 * read; X >= Y closes Y, a whole cycle, unless Y holds the history's starting
 * point, when it is a half cycle and the starting point moves on; the residue left
 * at the end is counted in half cycles. work holds n doubles; cycles room for n
 * (at most n - 1 are written), their number returned, in the order they close. */
size_t sw_rainflow(const double *tp, size_t n, double *work, sw_cycle_t *cycles);

#endif
