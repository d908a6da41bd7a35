/* Timings of the calibration on the built-in bridge: one model build (mesh,
 * assembly, LAPACK modes, sensor operators) and the degradation calibration of
 * span 2 (10 degrees at each of 32 sensors: 320 degraded models) on 1 and 2
 * threads. Prints figures only. */
#include <stdio.h>
#include <time.h>

#include "sw_assess.h"
#include "sw_config.h"
#include "sw_model.h"

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) != SW_OK) return 1;
  const int reps = 20;
  double t0 = sw_clock_s();
  for (int r = 0; r < reps; r++) {
    sw_bridge_model_t *m = NULL;
    if (sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) != SW_OK) return 1;
    sw_bridge_model_destroy(m);
  }
  printf("model build (3 spans, modes, sensor operators):      %8.2f ms\n", 1e3 * (sw_clock_s() - t0) / reps);
  for (size_t threads = 1; threads <= 2; threads++) {
    sw_span_calibration_t cal;
    t0 = sw_clock_s();
    if (sw_calibrate_degrees(&ctx, cfg, 2, &cfg->assessment.calibration, threads, NULL, NULL, &cal) != SW_OK)
      return 1;
    double dt = sw_clock_s() - t0;
    printf("degradation calibration, span 2, %zu curves x %zu degrees, %zu thread%s: %6.2f s\n", cal.n_curves,
           cal.n_curves ? cal.curve[0].n : 0, threads, threads > 1 ? "s" : " ", dt);
    sw_span_calibration_free(&cal);
  }
  sw_config_destroy(cfg);
  return 0;
}
