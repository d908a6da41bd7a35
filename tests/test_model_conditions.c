/* Tests of the model's conditions (sw_bridge_model_create_at): the modulus factor
 * against the exact scaling of the Euler-Bernoulli beam, the rotational end
 * restraint against the closed-form characteristic equation and static solution of
 * a uniform beam with equal rotational springs at pinned ends, and the preset's
 * frequency jump at the default full-freeze restraint. No expected number here comes
 * from the program's own output. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"

/* A uniform span, no overhang: one rectangular plate 1 m wide and 2 m tall, E 3e10
 * Pa, stiffness factor 1: EI = 3e10 * 2^3 / 12 = 2e10 N m^2, neutral axis 1 m above
 * the soffit, 1e4 kg/m, L = 30 m. Gauges on the soffit at mid-span and 0.3 m from
 * the start bearing. */
#define U_L 30.0
#define U_MU 1.0e4
#define U_EI (3.0e10 * 2.0 * 2.0 * 2.0 / 12.0)
#define U_YB 1.0
#define U_GAUGE 0.1
static const char uniform_yaml[] =
    "bridge:\n"
    "  name: uniform\n"
    "  section:\n"
    "    plates:\n"
    "      - {name: block, role: bottom, width_m: 1.0, thickness_m: 2.0, z_m: 1.0, E_Pa: 3.0e10}\n"
    "    mass_kg_m: 10000\n"
    "    damping_ratio: 0.02\n"
    "  spans:\n"
    "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding}}\n"
    "sensors:\n"
    "  - {id: MID, span: 1, x_m: 15.0, fibre: bottom, gauge_m: 0.1}\n"
    "  - {id: END, span: 1, x_m: 0.3, fibre: bottom, gauge_m: 0.1}\n"
    "mesh: {max_element_m: 0.5, modes: 10}\n";

static sw_config_t *load(const char *yaml) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (!CHECK_SETUP(sw_config_load_string(&ctx, yaml, strlen(yaml), "test", &cfg), ctx.msg)) return NULL;
  return cfg;
}

static sw_bridge_model_t *build_at(const sw_config_t *cfg, const sw_model_conditions_t *cond) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_bridge_model_t *m = NULL;
  if (!cfg || !CHECK_SETUP(sw_bridge_model_create_at(&ctx, cfg, NULL, 0, 0, cond, &m), ctx.msg)) return NULL;
  return m;
}

/* Static strain at every sensor of span 1 under a uniform load q (N/m). */
static void static_strain(const sw_span_model_t *s, double q, double *strain) {
  double *u = calloc(s->n_dof, sizeof *u);
  if (!u) return;
  sw_span_add_uniform_load(s, q, u);
  sw_span_static(s, u, u);
  for (size_t j = 0; j < s->n_sensors; j++)
    strain[j] = sw_span_sensor_strain(s, j, u);
  free(u);
}

/* The characteristic equation of a uniform beam of length L pinned at both ends with
 * a rotational spring k at each, κ = kL/EI, for its symmetric modes. With ξ from
 * mid-span and a = L/2, a symmetric mode is w = A cos βξ + C cosh βξ. The
 * conditions at ξ = a: w = 0, and EI w'' + k w' = 0 (the boundary term of the
 * variation of ½∫EI w''² + ½k w'(a)²). w = 0 gives C = -A cos βa / cosh βa; then
 * w''(a) = -2Aβ² cos βa and w'(a) = -Aβ (sin βa + cos βa tanh βa), so
 *   2 EI β cos βa + k (sin βa + cos βa tanh βa) = 0,
 * and with λ = βL, k = κ EI / L:
 *   F(λ) = 2λ cos(λ/2) + κ (sin(λ/2) + cos(λ/2) tanh(λ/2)) = 0.
 * κ = 0: cos(λ/2) = 0, λ₁ = π (pinned); κ → ∞: tan(λ/2) = -tanh(λ/2), λ₁ = 4.7300
 * (fixed-fixed). ω = λ² √(EI / (μ L⁴)). */
static double char_eq(double lambda, double kappa) {
  double h = lambda / 2;
  return 2 * lambda * cos(h) + kappa * (sin(h) + cos(h) * tanh(h));
}

/* The first root: F(π) = κ > 0 and F < 0 at 4.75, past the fixed-fixed root (both
 * terms negative there); bisection to the last bit. */
static double lambda1(double kappa) {
  double lo = SW_PI, hi = 4.75;
  for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
    double mid = 0.5 * (lo + hi);
    if (char_eq(mid, kappa) > 0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

static double freq_of_lambda(double lambda) {
  return lambda * lambda / (2 * SW_PI * U_L * U_L) * sqrt(U_EI / U_MU);
}

/* Mean bending moment over the gauge centred at x under a uniform load q with end
 * moments M_e (hogging) at both ends: M(x) = qLx/2 - qx²/2 - M_e, and since M'' = -q
 * its mean over [x - g/2, x + g/2] is M(x) - q g²/24. The end moment: the simply
 * supported end rotation qL³/24EI less ML/2EI from two equal end moments equals M/k,
 * so M_e = qL² κ / (12 (2 + κ)) (qL²/12 when κ → ∞, fixed ends). */
static double gauge_moment(double q, double kappa, double x) {
  double Me = q * U_L * U_L * kappa / (12.0 * (2.0 + kappa));
  return q * U_L * x / 2 - q * x * x / 2 - Me - q * U_GAUGE * U_GAUGE / 24.0;
}

/* NULL conditions and {1, 0} are the model of sw_bridge_model_create, bit for bit. */
static void test_identity(const sw_config_t *cfg) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_bridge_model_t *a = NULL, *b = NULL;
  const sw_model_conditions_t one = {1.0, 0.0};
  if (!CHECK_SETUP(sw_bridge_model_create(&ctx, cfg, NULL, 0, &a), ctx.msg)) return;
  b = build_at(cfg, &one);
  if (b) {
    const sw_span_model_t *s = &a->spans[0], *t = &b->spans[0];
    CHECK(s->n_dof == t->n_dof && s->n_modes == t->n_modes);
    CHECK(memcmp(s->freq_hz, t->freq_hz, s->n_modes * sizeof *s->freq_hz) == 0);
    CHECK(memcmp(s->K, t->K, s->n_dof * s->n_dof * sizeof *s->K) == 0);
    CHECK(memcmp(s->strain_op, t->strain_op, s->n_sensors * s->n_dof * sizeof *s->strain_op) == 0);
    CHECK(t->E_factor == 1.0 && t->end_restraint_Nm_rad == 0.0);
  }
  sw_bridge_model_destroy(a);
  sw_bridge_model_destroy(b);
  /* conditions that are no model */
  const sw_model_conditions_t bad[] = {{0.0, 0.0}, {-1.0, 0.0}, {NAN, 0.0}, {1.0, -0.1}, {1.0, INFINITY}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    sw_bridge_model_t *m = NULL;
    CHECK(sw_bridge_model_create_at(&ctx, cfg, NULL, 0, 0, &bad[i], &m) == SW_EUSAGE && m == NULL);
  }
}

/* K = E_factor K₀ with M unchanged: ω ∝ √E_factor and the static solution ∝
 * 1/E_factor, exactly but for rounding. dsygvd finds the lowest eigenvalue to about
 * eps·λ_max/λ₁, and λ_max/λ₁ ~ 1e9 for 60 elements: ~1e-7 relative in f1 (and less
 * for the higher modes), so 5e-6 leaves a margin; dpotrs with cond(K) ~ 1e8 keeps
 * the static strain to ~1e-8, checked to 1e-7. */
#define EIG_ROUNDING 5e-6
#define STATIC_ROUNDING 1e-7
static void test_modulus_factor(const sw_config_t *cfg) {
  const double factors[] = {0.9, 0.96, 1.04};
  sw_bridge_model_t *m0 = build_at(cfg, NULL);
  if (!m0) return;
  const sw_span_model_t *s0 = &m0->spans[0];
  double e0[2] = {0}, e1[2] = {0};
  static_strain(s0, 1.0e5, e0);
  for (size_t k = 0; k < sizeof factors / sizeof factors[0]; k++) {
    const sw_model_conditions_t c = {factors[k], 0.0};
    sw_bridge_model_t *m = build_at(cfg, &c);
    if (!m) continue;
    const sw_span_model_t *s = &m->spans[0];
    for (size_t r = 0; r < 5; r++)
      CHECK_REL(s->freq_hz[r], s0->freq_hz[r] * sqrt(factors[k]), EIG_ROUNDING);
    static_strain(s, 1.0e5, e1);
    for (size_t j = 0; j < 2; j++)
      CHECK_REL(e1[j], e0[j] / factors[k], STATIC_ROUNDING);
    CHECK_REL(s->healthy.EI_Nm2, U_EI * factors[k], 1e-14);
    CHECK(s->healthy.z_na_m == s0->healthy.z_na_m);
    for (size_t e = 0; e < s->n_elem; e++)
      if (s->z_na_elem[e] != s0->z_na_elem[e]) {
        CHECK(s->z_na_elem[e] == s0->z_na_elem[e]);
        break;
      }
    sw_bridge_model_destroy(m);
  }
  sw_bridge_model_destroy(m0);
}

/* f1 with end springs against the root of the characteristic equation. The
 * consistent-mass Hermite element's error is of order (λh/L)⁴/2880, below 1e-7 for
 * h = L/60; the eigensolver's rounding is of the same order (EIG_ROUNDING). */
static void test_restraint_frequency(const sw_config_t *cfg) {
  const double kappas[] = {0.1, 0.31, 1.0, 3.0, 10.0, 100.0};
  for (size_t k = 0; k < sizeof kappas / sizeof kappas[0]; k++) {
    const sw_model_conditions_t c = {1.0, kappas[k]};
    sw_bridge_model_t *m = build_at(cfg, &c);
    if (!m) continue;
    CHECK_REL(m->spans[0].freq_hz[0], freq_of_lambda(lambda1(kappas[k])), EIG_ROUNDING);
    CHECK_REL(m->spans[0].end_restraint_Nm_rad, kappas[k] * U_EI / U_L, 1e-14);
    sw_bridge_model_destroy(m);
  }
  /* κ → large: fixed-fixed, λ₁ = 4.7300 (Blevins, Formulas for natural frequency
   * and mode shape, Table 8-1); at κ = 1e5 the root is within 1e-4 of it */
  const sw_model_conditions_t stiff = {1.0, 1e5};
  sw_bridge_model_t *m = build_at(cfg, &stiff);
  if (m) {
    CHECK_REL(lambda1(1e5), 4.7300, 1e-4);
    CHECK_REL(m->spans[0].freq_hz[0], freq_of_lambda(4.7300), 2e-4);
    sw_bridge_model_destroy(m);
  }
}

/* The static strain under a uniform load with end springs against the closed form:
 * less sagging at mid-span, hogging (compression of the soffit) near a bearing once
 * the end moment exceeds the simple span's moment there. Hermite elements with
 * consistent loads are nodally exact and the gauge ends are nodes, so the mean
 * curvature over a gauge is exact but for the Cholesky solve's rounding; at κ = 1e4
 * the mid-span strain is a third of the simple span's (cancellation), so the
 * rounding is checked to STATIC_ROUNDING. The same restraint put on the
 * unrestrained model's static solution by sw_span_static_restrained gives the same
 * closed form. */
static void test_restraint_strain(const sw_config_t *cfg) {
  const double q = 1.0e5, kappas[] = {0.0, 0.31, 1.0, 1e4};
  double prev_mid = INFINITY;
  sw_bridge_model_t *m0 = build_at(cfg, NULL);
  for (size_t k = 0; k < sizeof kappas / sizeof kappas[0]; k++) {
    const sw_model_conditions_t c = {1.0, kappas[k]};
    sw_bridge_model_t *m = build_at(cfg, &c);
    if (!m) continue;
    const sw_span_model_t *s = &m->spans[0];
    double e[2] = {0};
    static_strain(s, q, e);
    int jm = sw_span_sensor_index(s, "MID"), je = sw_span_sensor_index(s, "END");
    CHECK(jm >= 0 && je >= 0);
    if (jm < 0 || je < 0) {
      sw_bridge_model_destroy(m);
      continue;
    }
    double want_mid = gauge_moment(q, kappas[k], 15.0) * U_YB / U_EI;
    double want_end = gauge_moment(q, kappas[k], 0.3) * U_YB / U_EI;
    CHECK_REL(e[jm], want_mid, STATIC_ROUNDING);
    CHECK_REL(e[je], want_end, STATIC_ROUNDING);
    CHECK(e[jm] < prev_mid);
    prev_mid = e[jm];
    /* the same restraint added to the unrestrained model by sw_span_static_restrained
     * (the Woodbury identity; the model above assembled it into K) */
    if (m0) {
      const sw_span_model_t *s0 = &m0->spans[0];
      double *u = calloc(s0->n_dof, sizeof *u);
      if (u) {
        sw_ctx_t ctx;
        sw_ctx_init(&ctx);
        sw_span_add_uniform_load(s0, q, u);
        CHECK(sw_span_static_restrained(&ctx, s0, kappas[k], u, u) == SW_OK);
        CHECK_REL(sw_span_sensor_strain(s0, (size_t)jm, u), want_mid, STATIC_ROUNDING);
        CHECK_REL(sw_span_sensor_strain(s0, (size_t)je, u), want_end, STATIC_ROUNDING);
        CHECK(sw_span_static_restrained(&ctx, s0, -0.1, u, u) == SW_EUSAGE);
        CHECK_CONTAINS(ctx.msg, "-0.1");
        free(u);
      }
    }
    if (kappas[k] == 0.0) CHECK(e[je] > 0);
    if (kappas[k] == 1e4) CHECK(e[je] < 0);
    sw_bridge_model_destroy(m);
  }
  sw_bridge_model_destroy(m0);
}

/* sw_bridge_model_scaled against the model built at the same factor: the same
 * frequencies and static strain but for the eigensolver's and the Cholesky solve's
 * rounding, the same mesh, modes and sensor operators bit for bit; and what it
 * refuses. */
static void test_scaled(const sw_config_t *cfg, double eig_tol, double static_tol) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_bridge_model_t *ref = build_at(cfg, NULL);
  if (!ref) return;
  const double factors[] = {0.95, 1.0, 1.03};
  for (size_t k = 0; k < sizeof factors / sizeof factors[0]; k++) {
    const sw_model_conditions_t c = {factors[k], 0.0};
    sw_bridge_model_t *built = build_at(cfg, &c), *scaled = NULL;
    if (built && CHECK_SETUP(sw_bridge_model_scaled(&ctx, ref, factors[k], &scaled), ctx.msg)) {
      for (size_t i = 0; i < built->n_spans; i++) {
        const sw_span_model_t *b = &built->spans[i], *s = &scaled->spans[i];
        CHECK(b->n_dof == s->n_dof && b->n_modes == s->n_modes && b->n_sensors == s->n_sensors);
        for (size_t r = 0; r < b->n_modes; r++)
          CHECK_REL(s->freq_hz[r], b->freq_hz[r], eig_tol);
        CHECK_REL(s->healthy.EI_Nm2, b->healthy.EI_Nm2, 1e-14);
        CHECK(s->E_factor == factors[k] && s->end_restraint_Nm_rad == 0.0);
        /* (a span without sensors has no operator: nothing to compare) */
        CHECK(!b->n_sensors ||
              memcmp(s->strain_op, b->strain_op, b->n_sensors * b->n_dof * sizeof *b->strain_op) == 0);
        CHECK(s->sensors != ref->spans[i].sensors);
        for (size_t j = 0; j < s->n_sensors; j++)
          CHECK(s->sensors[j] >= scaled->sensors && s->sensors[j] < scaled->sensors + scaled->n_sensors &&
                strcmp(s->sensors[j]->id, b->sensors[j]->id) == 0);
        double eb[64] = {0}, es[64] = {0};
        if (b->n_sensors > 64 || !b->n_nodes) continue;
        static_strain(b, 1.0e5, eb);
        static_strain(s, 1.0e5, es);
        for (size_t j = 0; j < b->n_sensors; j++)
          CHECK_REL(es[j], eb[j], static_tol);
      }
    }
    sw_bridge_model_destroy(scaled);
    sw_bridge_model_destroy(built);
  }
  sw_bridge_model_t *bad = (sw_bridge_model_t *)1;
  CHECK(sw_bridge_model_scaled(&ctx, ref, 0.0, &bad) == SW_EUSAGE && bad == NULL);
  const sw_model_conditions_t frozen = {1.0, 0.31};
  sw_bridge_model_t *fm = build_at(cfg, &frozen);
  if (fm) {
    bad = (sw_bridge_model_t *)1;
    CHECK(sw_bridge_model_scaled(&ctx, fm, 1.0, &bad) == SW_EUSAGE && bad == NULL);
    CHECK_CONTAINS(ctx.msg, "other conditions");
  }
  sw_bridge_model_destroy(fm);
  sw_bridge_model_destroy(ref);
}

/* The preset at the default full-freeze restraint: f1 of span 2 rises by about 6 %
 * (the README's figure; the uniform beam's equation gives (λ₁(0.31)/π)² - 1 = 5.9 %,
 * the girder's overhangs change it a little). */
static void test_preset_freeze(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (!CHECK_SETUP(sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg), ctx.msg)) return;
  const sw_model_conditions_t frozen = {1.0, cfg->environment.frozen_restraint};
  /* three spans, 32 gauges on one: the gauge ends make elements of a tenth of the
   * longest (MESH_MIN_FRACTION), 10^4 on the stiffness of the shortest and worse
   * conditioning of K than the uniform span's: the two solutions of the same
   * problem differ by up to ~1e-5 in a frequency and ~2e-7 in a static strain */
  test_scaled(cfg, 10 * EIG_ROUNDING, 10 * STATIC_ROUNDING);
  sw_bridge_model_t *m0 = build_at(cfg, NULL), *m1 = build_at(cfg, &frozen);
  if (m0 && m1) {
    double jump = m1->spans[1].freq_hz[0] / m0->spans[1].freq_hz[0] - 1;
    double uniform = pow(lambda1(cfg->environment.frozen_restraint) / SW_PI, 2) - 1;
    printf("preset span 2: f1 %.4f Hz, at full freeze (restraint %g) %.4f Hz: %+.2f %% (uniform beam %+.2f "
           "%%)\n",
           m0->spans[1].freq_hz[0], cfg->environment.frozen_restraint, m1->spans[1].freq_hz[0], 100 * jump,
           100 * uniform);
    CHECK_ABS(jump, 0.06, 0.003);
    CHECK_ABS(jump, uniform, 0.005);
  }
  sw_bridge_model_destroy(m0);
  sw_bridge_model_destroy(m1);
  sw_config_destroy(cfg);
}

int main(void) {
  sw_config_t *cfg = load(uniform_yaml);
  if (cfg) {
    test_identity(cfg);
    test_modulus_factor(cfg);
    test_restraint_frequency(cfg);
    test_restraint_strain(cfg);
    test_scaled(cfg, EIG_ROUNDING, STATIC_ROUNDING);
  }
  sw_config_destroy(cfg);
  test_preset_freeze();
  return check_summary();
}
