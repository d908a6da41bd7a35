/* Timings of the signal module on record sizes of the paper (40 s at 400 Hz, free
 * vibration segments of 10 s, 3 to 16 strain channels). Prints figures only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sw_signal.h"

#define RATE_HZ 400.0

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  const size_t n_rec = 16000, n_seg = 4000, reps = 200;
  double *x = calloc(n_rec, sizeof *x);
  for (size_t i = 0; i < n_rec; i++)
    x[i] = sin(2 * SW_PI * 8.158 * (double)i / RATE_HZ) + 1e-4 * (double)i;

  /* amplitude spectrum of a 40 s record padded to a good length ≥ 4 n */
  sw_fft_t *fft;
  if (sw_fft_create(&ctx, sw_fft_good_size(4 * n_rec), &fft) != SW_OK) return 1;
  double *amp = calloc(sw_fft_bins(fft), sizeof *amp);
  double t0 = sw_clock_s();
  for (size_t r = 0; r < reps; r++)
    sw_fft_amplitude(&ctx, fft, x, n_rec, SW_WINDOW_HANN, amp);
  printf("fft amplitude   n=%zu padded to %zu: %8.3f ms\n", n_rec, sw_fft_size(fft),
         1e3 * (sw_clock_s() - t0) / (double)reps);

  /* zero-phase band-pass order 4 */
  sw_filter_opts_t fo;
  sw_filter_opts_default(&fo);
  fo.kind = SW_FILTER_BANDPASS;
  fo.order = 4;
  fo.f_low_hz = 1.0;
  fo.f_high_hz = 30.0;
  fo.rate_hz = RATE_HZ;
  sw_filter_t *flt;
  if (sw_filter_create(&ctx, &fo, n_rec, &flt) != SW_OK) return 1;
  t0 = sw_clock_s();
  for (size_t r = 0; r < reps; r++)
    sw_filter_apply(&ctx, flt, x, n_rec);
  printf("filter bandpass n=%zu order 4:          %8.3f ms\n", n_rec,
         1e3 * (sw_clock_s() - t0) / (double)reps);

  /* damped-sine fit of 10 s segments */
  size_t chans[2] = {3, 16};
  for (int k = 0; k < 2; k++) {
    size_t nch = chans[k];
    double *y = calloc(nch * n_seg, sizeof *y);
    double w = 2 * SW_PI * 8.158, wd = w * sqrt(1 - 0.02 * 0.02);
    for (size_t c = 0; c < nch; c++)
      for (size_t i = 0; i < n_seg; i++) {
        double t = (double)i / RATE_HZ;
        y[c * n_seg + i] =
            sin(SW_PI * (double)(c + 1) / (double)(nch + 1)) * exp(-0.02 * w * t) * sin(wd * t);
      }
    sw_dsfit_t *fit;
    if (sw_dsfit_create(&ctx, NULL, n_seg, nch, &fit) != SW_OK) return 1;
    sw_signal_view_t v = {y, n_seg, nch, 1, n_seg, RATE_HZ};
    sw_dsfit_result_t res = {0};
    size_t nrep = 20;
    t0 = sw_clock_s();
    for (size_t r = 0; r < nrep; r++)
      sw_dsfit_run(&ctx, fit, &v, 5.0, 12.0, &res);
    printf("dsfit n=%zu × %2zu channels:             %8.3f ms (%u evaluations)\n", n_seg, nch,
           1e3 * (sw_clock_s() - t0) / (double)nrep, res.n_evals);
    sw_dsfit_destroy(fit);
    free(y);
  }
  sw_filter_destroy(flt);
  sw_fft_destroy(fft);
  free(amp);
  free(x);
  return 0;
}
