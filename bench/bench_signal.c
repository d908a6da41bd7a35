/* Timings of the signal module on record sizes of the paper (40 s at 400 Hz, free
 * vibration segments of 10 s, 3 to 16 strain channels). Prints figures only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sw_signal.h"

#define RATE_HZ 400.0

/* Rainflow counting of a passage's 32 channels (40 s at 400 Hz): each a quasi-static
 * rise and fall of 40 µε with axle ripples, the girder's vibration at 3.2 Hz, and
 * noise of 0.5 µε (a seeded uniform, scaled to that standard deviation); counted
 * without a gate, with one of 1 µε and with ingest's own, 4 noise levels (2 µε;
 * fatigue.gate_noise). */
static void rainflow_bench(size_t n) {
  const size_t nch = 32, reps = 20;
  double *x = calloc(nch * n, sizeof *x), *tp = calloc(n, sizeof *tp), *w = calloc(n, sizeof *w);
  sw_cycle_t *c = calloc(n, sizeof *c);
  unsigned long long s = 12345;
  for (size_t ch = 0; ch < nch; ch++)
    for (size_t i = 0; i < n; i++) {
      double t = (double)i / RATE_HZ, env = t > 10 && t < 14 ? sin(SW_PI * (t - 10) / 4) : 0;
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      double u = (double)(s >> 11) / 9007199254740992.0 - 0.5;
      x[ch * n + i] = 40 * env * (1 + 0.05 * sin(2 * SW_PI * 9.6 * t)) + 3 * env * sin(2 * SW_PI * 3.2 * t) +
                      0.5 * sqrt(12.0) * u;
    }
  const double gates[3] = {0, 1.0, 2.0};
  /* the two stages apart as well: the turning points of every channel kept, then
   * counted */
  double *tps = calloc(nch * n, sizeof *tps);
  size_t *ms = calloc(nch, sizeof *ms);
  for (int g = 0; g < 3; g++) {
    size_t cycles = 0, points = 0;
    double t0 = sw_clock_s();
    for (size_t r = 0; r < reps; r++)
      for (size_t ch = 0; ch < nch; ch++) {
        size_t m = sw_turning_points(x + ch * n, n, gates[g], tp);
        cycles = sw_rainflow(tp, m, w, c);
      }
    double dt = (sw_clock_s() - t0) / (double)reps;
    t0 = sw_clock_s();
    for (size_t r = 0; r < reps; r++)
      for (size_t ch = 0; ch < nch; ch++)
        ms[ch] = sw_turning_points(x + ch * n, n, gates[g], tps + ch * n);
    double dt_tp = (sw_clock_s() - t0) / (double)reps;
    t0 = sw_clock_s();
    for (size_t r = 0; r < reps; r++)
      for (size_t ch = 0; ch < nch; ch++)
        sw_rainflow(tps + ch * n, ms[ch], w, c);
    double dt_rf = (sw_clock_s() - t0) / (double)reps;
    for (size_t ch = 0; ch < nch; ch++)
      points += ms[ch];
    printf(
        "rainflow %zu x %zu samples, gate %.1f ue:   %8.3f ms (%.0f million samples/s; %zu cycle entries on "
        "the last channel)\n",
        nch, n, gates[g], 1e3 * dt, (double)(nch * n) / dt / 1e6, cycles);
    printf("  turning points: %8.3f ms (%.0f million samples/s); counting %zu points: %8.3f ms (%.0f million "
           "points/s)\n",
           1e3 * dt_tp, (double)(nch * n) / dt_tp / 1e6, points, 1e3 * dt_rf, (double)points / dt_rf / 1e6);
  }
  free(tps);
  free(ms);
  free(x);
  free(tp);
  free(w);
  free(c);
}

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
  rainflow_bench(n_rec);
  sw_filter_destroy(flt);
  sw_fft_destroy(fft);
  free(amp);
  free(x);
  return 0;
}
