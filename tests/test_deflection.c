/* Deflection derived from strain (paper Eqs. 8-9) against the finite-element and
 * closed-form deflections, and against the simulator's truth. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_sim.h"

static sw_ctx_t ctx;

/* The sensors of span 2 of the preset as the fit wants them. */
static size_t sensors(const sw_span_model_t *sp, double *x, double *z, double *g) {
  for (size_t j = 0; j < sp->n_sensors; j++) {
    x[j] = sp->sensors[j]->x_m;
    z[j] = sp->healthy.z_na_m - sp->sensors[j]->fibre_z_m;
    g[j] = sp->sensors[j]->gauge_m;
  }
  return sp->n_sensors;
}

/* Uniform load: strain from the exact moment q x (L − x)/2 averaged over each
 * gauge; mid-span deflection 5qL⁴/384EI. */
static void test_uniform(const sw_span_model_t *sp) {
  double x[64], z[64], g[64], e[64];
  size_t n = sensors(sp, x, z, g);
  const double q = 2e5, L = sp->span_m, EI = sp->healthy.EI_Nm2;
  for (size_t j = 0; j < n; j++) {
    /* gauge mean of a quadratic: M(x) + q g²/24 ... exact mean of q x(L−x)/2 */
    double a = x[j] - g[j] / 2, b = x[j] + g[j] / 2;
    double Mbar = q / 2 * ((L * (b * b - a * a) / 2) - (b * b * b - a * a * a) / 3) / (b - a);
    e[j] = Mbar * z[j] / EI;
  }
  double want = 5 * q * pow(L, 4) / (384 * EI);
  for (int refine = 0; refine <= 1; refine++) {
    sw_deflection_t d;
    CHECK(sw_deflection_fit(&ctx, x, z, g, e, n, L, 8, refine, &d) == SW_OK);
    double got = sw_deflection_eval(&d, L / 2);
    printf("uniform load, %s: mid-span %.5f mm, closed form %.5f mm (%+.3f %%), misfit %.3g 1/m\n",
           refine ? "refined" : "sine series", got * 1e3, want * 1e3, 100 * (got - want) / want,
           d.rms_curvature);
    /* 8 sine terms represent the quartic to 0.1 % at mid-span */
    CHECK_REL(got, want, 0.001);
    CHECK_ABS(sw_deflection_eval(&d, 0), 0, 1e-3 * want);
    CHECK_ABS(sw_deflection_eval(&d, L), 0, 1e-3 * want);
  }
}

/* A train standing on the span: strain and deflection from the FE static solution. */
static void test_train_static(const sw_bridge_model_t *m, const sw_train_model_t *t) {
  const sw_span_model_t *sp = &m->spans[1];
  double x[64], z[64], g[64], e[64];
  size_t n = sensors(sp, x, z, g);
  double *f = calloc(sp->n_dof, sizeof *f), *u = calloc(sp->n_dof, sizeof *u);
  const double heads[] = {8.0, 20.0, 31.0, 60.0};
  /* reduced mode (check.h): two positions, one with two axles on the span (no noisy
   * fit) and one with the span loaded (both fits); each refined fit is an NLopt run */
  static const size_t reduced[] = {0, 2}, full[] = {0, 1, 2, 3};
  const size_t *which = check_reduced() ? reduced : full;
  size_t n_heads = check_reduced() ? 2 : 4;
  for (size_t i = 0; i < n_heads; i++) {
    size_t h = which[i];
    memset(f, 0, sp->n_dof * sizeof *f);
    for (size_t a = 0; a < t->n_axles; a++) {
      double xa = heads[h] - t->axle_m[a];
      if (xa > -sp->overhang_start_m && xa < sp->span_m + sp->overhang_end_m)
        sw_span_add_point_load(sp, xa, t->axle_load_N[a], f);
    }
    sw_span_static(sp, f, u);
    for (size_t j = 0; j < n; j++)
      e[j] = sw_span_sensor_strain(sp, j, u);
    double want = sw_span_deflection(sp, u, sp->span_m / 2);
    sw_deflection_t d;
    CHECK(sw_deflection_fit(&ctx, x, z, g, e, n, sp->span_m, 8, true, &d) == SW_OK);
    double got = sw_deflection_eval(&d, sp->span_m / 2);
    printf("CRH2 head at %4.1f m: mid-span %.4f mm from strain, %.4f mm FE (%+.2f %%), stop %d\n", heads[h],
           got * 1e3, want * 1e3, 100 * (got - want) / want, (int)d.stop);
    CHECK_REL(got, want, 0.03); /* the bound; concentrated axles near a sensor cost most */
    /* with 0.5 µε of noise on every sensor (seeded), still within 3 % once the span
     * carries its share of the train (a few µε at mid-span; with two axles on it the
     * strain is about 1 µε and the noise alone is a third of it) */
    if (e[15] < 4e-6) continue;
    sw_rng_t rng;
    sw_rng_seed(&rng, 100 + h);
    double en[64];
    for (size_t j = 0; j < n; j++)
      en[j] = e[j] + 0.5e-6 * sw_rng_normal(&rng);
    CHECK(sw_deflection_fit(&ctx, x, z, g, en, n, sp->span_m, 8, true, &d) == SW_OK);
    CHECK_REL(sw_deflection_eval(&d, sp->span_m / 2), want, 0.03);
  }
  free(f);
  free(u);
}

/* The simulator's truth: at the moment of peak mid-span strain of a passage, the
 * deflection derived from the clean strain at the sensors against the simulated
 * mid-span deflection. */
static void test_truth(const sw_config_t *cfg, const sw_bridge_model_t *m, const sw_train_model_t *t) {
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  /* reduced mode: a 12 s record instead of the configured 40 s; the peak at mid-span
   * comes about 7.7 s in */
  if (check_reduced()) o.window_s = 12.0;
  sw_sim_t *s = NULL;
  const sw_sim_output_t *out = NULL;
  CHECK(sw_sim_create(&ctx, m, &o, t->n_axles, &s) == SW_OK);
  CHECK(sw_sim_run(s, t, 78.0, 1, NULL, &out) == SW_OK);
  if (!out) return;
  const sw_span_model_t *sp = &m->spans[1];
  double x[64], z[64], g[64], e[64];
  size_t n = sensors(sp, x, z, g), kp = 0;
  for (size_t k = 0; k < out->n_samples; k++)
    if (out->strain[k * out->n_sensors + 15] > out->strain[kp * out->n_sensors + 15]) kp = k;
  for (size_t j = 0; j < n; j++)
    e[j] = out->strain[kp * out->n_sensors + sp->sensors[j]->index];
  sw_deflection_t d;
  CHECK(sw_deflection_fit(&ctx, x, z, g, e, n, sp->span_m, 8, true, &d) == SW_OK);
  double got = sw_deflection_eval(&d, sp->span_m / 2), want = out->defl_mid_m[kp * out->n_spans + 1];
  printf("simulated passage at t = %.3f s: %.4f mm from strain, %.4f mm true (%+.2f %%)\n",
         (double)kp / o.rate_hz, got * 1e3, want * 1e3, 100 * (got - want) / want);
  CHECK_REL(got, want, 0.03);
  sw_sim_destroy(s);
}

static void test_errors(void) {
  double x[2] = {1, 2}, z[2] = {1, 1}, g[2] = {0.1, 0.1}, e[2] = {1e-6, 1e-6};
  sw_deflection_t d;
  CHECK(sw_deflection_fit(&ctx, x, z, g, e, 2, 30.0, 8, false, &d) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "2 sensors for 8 terms");
  CHECK(sw_deflection_fit(&ctx, x, z, g, e, 2, 30.0, 0, false, &d) == SW_EUSAGE);
  CHECK(sw_deflection_fit(&ctx, x, z, g, e, 2, 0.0, 1, false, &d) == SW_EUSAGE);
  /* a zero record gives a zero curve */
  double e0[2] = {0, 0};
  CHECK(sw_deflection_fit(&ctx, x, z, g, e0, 2, 30.0, 2, true, &d) == SW_OK);
  CHECK_ABS(sw_deflection_eval(&d, 15.0), 0, 1e-15);
}

int main(void) {
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *m = NULL;
  sw_train_model_t *t = NULL;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) || sw_train_library_load(&ctx, &lib) ||
      sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) ||
      sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t)) {
    fprintf(stderr, "setup: %s\n", ctx.msg);
    return 1;
  }
  test_uniform(&m->spans[1]);
  test_train_static(m, t);
  test_truth(cfg, m, t);
  test_errors();
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return check_summary();
}
