/* The temperature model (issue 17) on passages made here with a known law: the
 * first frequency falling linearly with the girder's temperature and jumping up
 * below a freezing knee, the strain shares of the sensors near the bearings falling
 * when the ends freeze. The fit must find the law's coefficients and knee, fall back
 * to the configured ones where the baseline cannot show them, and the normalised
 * assessment must neither see the seasons as a change nor miss a real one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "check.h"
#include "sw_assess.h"

#define NS 5
#define MAXP 2000

/* The law: f1(T) = F0 + S (T − 15) + C clamp(KNEE − T, 0, 3). */
#define F0 5.0
#define S (-0.005)
#define C 0.08
#define KNEE 1.0
#define SIGMA_F 0.01

/* the shares: at full freeze (3 degC below the knee) the end sensors lose 12 %, the
 * next 4 %, mid-span none (before the global factor) */
static const double freeze_loss[NS] = {0.12, 0.04, 0.0, 0.04, 0.12};

static sw_passage_features_t *pool[MAXP];
static size_t n_pool;

static double hinge(double T) { return fmin(fmax(KNEE - T, 0.0), 3.0); }

/* A passage at temperature T: f1 by the law scaled by (1 + drop), noise from g;
 * strain areas by the shares' law, sensor 2 grown by grow. */
static sw_passage_features_t *passage(double T, double drop, double grow, sw_rng_t *g) {
  sw_passage_features_t *f = NULL;
  if (sw_features_create(NULL, NS, 0, &f) != SW_OK) abort();
  snprintf(f->passage, sizeof f->passage, "p%zu", n_pool);
  f->span = 1;
  f->temperature_c = T;
  snprintf(f->temperature_source, sizeof f->temperature_source, "header");
  f->f1_hz = (F0 + S * (T - 15) + C * hinge(T)) * (1 + drop) + SIGMA_F * sw_rng_normal(g);
  f->damping_ratio = 0.02 + 0.0001 * (T - 15) + 0.001 * sw_rng_normal(g);
  f->free_weak = false;
  double load = 1 + 0.05 * sw_rng_normal(g); /* a heavier train scales every sensor */
  for (size_t j = 0; j < NS; j++) {
    snprintf(f->sensor[j].id, sizeof f->sensor[j].id, "S%zu", j + 1);
    double a = 100.0 * (1 + 0.3 * (double)(j == 2)) * (1 - freeze_loss[j] * hinge(T) / 3);
    f->sensor[j].area_ue_s = a * load * (1 + (j == 2 ? grow : 0)) * (1 + 0.003 * sw_rng_normal(g));
    f->sensor[j].peak_ue = f->sensor[j].area_ue_s;
  }
  if (n_pool == MAXP) abort();
  pool[n_pool++] = f;
  return f;
}

/* n passages uniformly between t0 and t1 into p. */
static void period(const sw_passage_features_t **p, size_t n, double t0, double t1, double drop, double grow,
                   sw_rng_t *g) {
  for (size_t i = 0; i < n; i++)
    p[i] = passage(t0 + (t1 - t0) * sw_rng_uniform(g), drop, grow, g);
}

static void test_fit_recovers_law(void) {
  sw_rng_t g;
  sw_rng_seed(&g, 17);
  const sw_passage_features_t *b[360];
  period(b, 360, -10, 30, 0, 0, &g);
  /* six free vibrations whose f1 is another mode (weak ones pick them): left out,
   * and they must not move the knee */
  static const size_t odd[] = {7, 50, 111, 200, 333, 359};
  for (size_t k = 0; k < 6; k++)
    ((sw_passage_features_t *)b[odd[k]])->f1_hz *= k % 2 ? 2.4 : 0.55;
  sw_temperature_options_t o;
  sw_temperature_options_default(&o);
  sw_temperature_model_t tm;
  CHECK(sw_temperature_fit(NULL, b, 360, &o, &tm) == SW_OK);
  CHECK(tm.n == 360 && tm.f1.n == 354);
  CHECK(tm.knee_fitted);
  CHECK_ABS(tm.knee_c, KNEE, 0.5);
  CHECK(tm.f1.slope_fitted && tm.f1.freeze_fitted);
  CHECK_ABS(tm.f1.c0, F0, 0.005);
  CHECK_REL(tm.f1.c1, S, 0.1);
  CHECK_REL(tm.f1.c2, C, 0.15);
  CHECK_REL(tm.f1.sigma, SIGMA_F, 0.25);
  CHECK_ABS(tm.damping.c1, 1e-4, 3e-5);
  /* the shares: the end sensors' deviation falls below the knee against mid-span's */
  CHECK(tm.n_sensors == NS);
  int s1 = sw_temperature_sensor(&tm, "S1"), s3 = sw_temperature_sensor(&tm, "S3");
  CHECK(s1 == 0 && s3 == 2);
  if (s1 == 0 && s3 == 2) {
    CHECK(tm.share[0].freeze_fitted);
    /* the global factor is the median sensor's (S2 or S4: −4 %); S1 then loses
     * about 8 % more at full freeze, S3 gains about 4 % */
    CHECK_ABS(3 * tm.share[0].c2, -(0.12 - 0.04) / (1 - 0.04), 0.02);
    CHECK_ABS(3 * tm.share[2].c2, 0.04 / (1 - 0.04), 0.02);
    CHECK(fabs(tm.share[2].c1) < 1e-3); /* no slope: the law has none */
  }
  /* the JSON round trip keeps every coefficient */
  json_t *j = sw_temperature_to_json(&tm);
  sw_temperature_model_t back;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_temperature_from_json(&ctx, j, &back) == SW_OK);
  CHECK(back.n == tm.n && back.knee_fitted == tm.knee_fitted && back.knee_c == tm.knee_c);
  CHECK(back.f1.c0 == tm.f1.c0 && back.f1.c1 == tm.f1.c1 && back.f1.c2 == tm.f1.c2 &&
        back.f1.sigma == tm.f1.sigma);
  CHECK(back.n_sensors == NS && back.share[0].c2 == tm.share[0].c2 && !strcmp(back.sensor[4], "S5"));
  json_decref(j);
  /* a model without its shares is refused, naming them */
  j = sw_temperature_to_json(&tm);
  json_object_del(j, "shares");
  sw_temperature_model_free(&back);
  CHECK(sw_temperature_from_json(&ctx, j, &back) == SW_EDATA && back.n == 0);
  CHECK_CONTAINS(ctx.msg, "shares");
  json_decref(j);
  sw_temperature_model_free(&back);
  sw_temperature_model_free(&tm);
}

/* A baseline of one warm month: the slope from E_per_c, the freezing from the
 * model's gain; flagged as such. */
static void test_narrow_baseline(void) {
  sw_rng_t g;
  sw_rng_seed(&g, 5);
  const sw_passage_features_t *b[30];
  period(b, 30, 20, 24, 0, 0, &g);
  sw_temperature_options_t o;
  sw_temperature_options_default(&o);
  o.E_per_c = 2 * S / F0; /* the law's own slope as E_per_c: f1 ∝ √E */
  o.knee_c = KNEE;
  o.f1_freeze_gain = 3 * C / F0;
  sw_temperature_model_t tm;
  CHECK(sw_temperature_fit(NULL, b, 30, &o, &tm) == SW_OK);
  CHECK(!tm.knee_fitted && !tm.f1.slope_fitted && !tm.f1.freeze_fitted);
  double f_ref = F0 + S * (22 - 15);
  CHECK_REL(tm.f1.c1, S * f_ref / F0, 0.01);
  CHECK_REL(tm.f1.c2, C * f_ref / F0, 0.01);
  CHECK_ABS(tm.f1.c0, F0, 0.01);
  sw_temperature_model_free(&tm);
}

/* sw_frequency_summary then sw_frequency_normalise, threshold 3. */
static sw_frequency_summary_t assess(const sw_temperature_model_t *tm, const sw_passage_features_t *const *b,
                                     size_t nb, const sw_passage_features_t *const *c, size_t nc) {
  sw_frequency_summary_t s;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  static double work[MAXP];
  CHECK(sw_frequency_summary(&ctx, b, nb, c, nc, 3.0, &s) == SW_OK);
  sw_frequency_normalise(tm, b, nb, c, nc, 3.0, work, &s);
  return s;
}

static void test_normalised_assessment(void) {
  sw_rng_t g;
  sw_rng_seed(&g, 23);
  const sw_passage_features_t *b[360], *cold[30], *warm_drop[30];
  period(b, 360, -10, 30, 0, 0, &g);
  period(cold, 30, -8, -4, 0, 0, &g);           /* a healthy frozen month */
  period(warm_drop, 30, 24, 28, -0.005, 0, &g); /* a summer month, 0.5 % softer */
  sw_temperature_options_t o;
  sw_temperature_options_default(&o);
  sw_temperature_model_t tm;
  CHECK(sw_temperature_fit(NULL, b, 360, &o, &tm) == SW_OK);
  sw_frequency_summary_t raw = assess(NULL, b, 360, cold, 30), s = assess(&tm, b, 360, cold, 30);
  printf("frozen month: measured change %+.2f %% (z %+.1f), at 15 degC %+.2f %% (z %+.1f)\n",
         100 * raw.change, raw.z, 100 * s.change, s.z);
  CHECK(raw.significant && raw.change > 0.02); /* the seasons, seen as a change */
  CHECK(s.normalised && !s.extrapolated && !s.significant && fabs(s.z) < 3);
  CHECK(s.raw_change == raw.change && s.raw_z == raw.z);
  CHECK(s.t_min_c >= -8 && s.t_max_c <= -4 && s.t_median_c > -8 && s.t_median_c < -4);
  s = assess(&tm, b, 360, warm_drop, 30);
  printf("softer summer month: at 15 degC %+.2f %% (z %+.1f)\n", 100 * s.change, s.z);
  CHECK(s.normalised && s.significant && s.z <= -3);
  CHECK_ABS(s.change, -0.005, 0.0015);
  CHECK(isfinite(s.f1_normalised_hz) && s.f1_normalised_hz < s.base_f1_normalised_hz);
  sw_temperature_model_free(&tm);
}

/* A summer baseline, a winter month: extrapolated, with half the correction beyond
 * the baseline as an uncertainty; with the model's gains right, no change. */
static void test_extrapolated(void) {
  sw_rng_t g;
  sw_rng_seed(&g, 31);
  const sw_passage_features_t *b[30], *c[30];
  period(b, 30, 20, 26, 0, 0, &g);
  period(c, 30, -6, -2, 0, 0, &g);
  sw_temperature_options_t o;
  sw_temperature_options_default(&o);
  o.E_per_c = 2 * S / F0;
  o.knee_c = KNEE;
  o.f1_freeze_gain = 3 * C / F0;
  sw_temperature_model_t tm;
  CHECK(sw_temperature_fit(NULL, b, 30, &o, &tm) == SW_OK);
  sw_frequency_summary_t s = assess(&tm, b, 30, c, 30);
  printf("winter month on a summer baseline: at 15 degC %+.2f %% (z %+.1f), extrapolation u %.3f Hz\n",
         100 * s.change, s.z, s.extrapolation_u_hz);
  CHECK(s.normalised && s.extrapolated);
  CHECK(s.extrapolation_u_hz > 0.05);
  CHECK(!s.significant);
  CHECK(fabs(s.change) < 0.01);
  sw_temperature_model_free(&tm);
}

/* The location: a frozen month flags the sensors near mid-span against a warm
 * baseline's shares unless the shares' freezing term is removed; a real local
 * increase still stands out once it is. */
static void test_location_normalised(void) {
  sw_rng_t g;
  sw_rng_seed(&g, 41);
  const sw_passage_features_t *b[360], *cold[30], *cold_hit[30];
  period(b, 360, -10, 30, 0, 0, &g);
  period(cold, 30, -8, -4, 0, 0, &g);
  period(cold_hit, 30, -8, -4, 0, 0.10, &g);
  sw_temperature_options_t o;
  sw_temperature_options_default(&o);
  sw_temperature_model_t tm;
  CHECK(sw_temperature_fit(NULL, b, 360, &o, &tm) == SW_OK);
  sw_locate_options_t lo;
  sw_locate_options_default(&lo);
  sw_location_t raw, norm, hit;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_locate_damage(&ctx, b, 360, cold, 30, &lo, &raw) == SW_OK);
  lo.temperature = &tm;
  CHECK(sw_locate_damage(&ctx, b, 360, cold, 30, &lo, &norm) == SW_OK);
  CHECK(sw_locate_damage(&ctx, b, 360, cold_hit, 30, &lo, &hit) == SW_OK);
  printf(
      "frozen month, S3: measured share %+.2f %% (z %+.1f), normalised %+.2f %% (z %+.1f); with 10 %% more "
      "strain there %+.2f %% (z %+.1f)\n",
      100 * raw.sensor[2].change, raw.sensor[2].z, 100 * norm.sensor[2].change, norm.sensor[2].z,
      100 * hit.sensor[2].change, hit.sensor[2].z);
  CHECK(raw.sensor[2].flagged); /* the freezing faked a degradation at mid-span */
  CHECK(norm.normalised && norm.n_flagged == 0);
  CHECK(hit.sensor[2].flagged && hit.n_flagged == 1);
  CHECK_ABS(hit.sensor[2].change, 0.10, 0.02);
  sw_temperature_model_free(&tm);
}

/* The freezing on the model against the closed form: a uniform beam with equal
 * rotational springs k = κ EI / L at both ends carries a uniform load q with end
 * moments M_e = q L² κ / (12 (κ + 2)) (slope-deflection: the fixed-end moment
 * q L²/12 shared between the spring and the beam's end stiffness 2 EI/L of a
 * symmetric deflection), so the influence line of the moment at x has the area
 * x (L − x)/2 − M_e for q = 1; a sensor's strain area goes with it. */
static void test_freeze_effect(void) {
  static const char *yaml =
      "bridge:\n"
      "  name: t\n"
      "  section:\n"
      "    plates:\n"
      "      - {name: top, role: top, width_m: 8.0, thickness_m: 0.3, z_m: 1.35, E_Pa: 3.45e10}\n"
      "      - {name: webs, role: web, width_m: 1.2, thickness_m: 1.0, z_m: 0.7, E_Pa: 3.45e10}\n"
      "      - {name: bottom, role: bottom, width_m: 4.0, thickness_m: 0.2, z_m: 0.1, E_Pa: 3.45e10}\n"
      "    mass_kg_m: 14000\n"
      "    damping_ratio: 0.02\n"
      "  spans:\n"
      "    - {length_m: 20.6, span_m: 20.0, bearings: {start: fixed, end: sliding}}\n"
      "sensors:\n"
      "  - {id: A, span: 1, x_m: 2.0, gauge_m: 0.02}\n"
      "  - {id: B, span: 1, x_m: 5.0, gauge_m: 0.02}\n"
      "  - {id: C, span: 1, x_m: 10.0, gauge_m: 0.02}\n"
      "  - {id: D, span: 1, x_m: 14.0, gauge_m: 0.02}\n"
      "  - {id: E, span: 1, x_m: 17.0, gauge_m: 0.02}\n"
      "mesh: {max_element_m: 0.25, modes: 4}\n";
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (!CHECK_SETUP(sw_config_load_string(&ctx, yaml, strlen(yaml), "t", &cfg), ctx.msg)) return;
  const double kappa = 0.8, L = 20.0, xs[NS] = {2, 5, 10, 14, 17};
  double gain = NAN, share[NS];
  CHECK(sw_temperature_freeze_effect(&ctx, cfg, 1, kappa, &gain, share, NS) == SW_OK);
  double Me = L * L * kappa / (12 * (kappa + 2)), ratio[NS], sorted[NS];
  for (size_t j = 0; j < NS; j++) {
    double M0 = xs[j] * (L - xs[j]) / 2;
    ratio[j] = (M0 - Me) / M0;
  }
  /* every sensor carries a fifth of the largest area (A at 2 m: 18 of 50): the
   * median of the five ratios */
  size_t m = 0;
  for (size_t j = 0; j < NS; j++)
    sorted[m++] = ratio[j];
  for (size_t i = 1; i < m; i++)
    for (size_t k = i; k > 0 && sorted[k - 1] > sorted[k]; k--) {
      double t = sorted[k];
      sorted[k] = sorted[k - 1];
      sorted[k - 1] = t;
    }
  double g = sorted[2];
  for (size_t j = 0; j < NS; j++)
    CHECK_ABS(share[j], ratio[j] / g - 1, 2e-3);
  printf("freeze on the model: f1 %+.2f %%, shares %+.3f %+.3f %+.3f %+.3f %+.3f\n", 100 * gain, share[0],
         share[1], share[2], share[3], share[4]);
  CHECK(gain > 0.02 && gain < 0.5); /* between pinned (0) and fixed-fixed (+127 %) */
  CHECK(share[0] < share[1] && share[2] > 0);
  /* no restraint: nothing */
  CHECK(sw_temperature_freeze_effect(&ctx, cfg, 1, 0.0, &gain, share, NS) == SW_OK && gain == 0 &&
        share[2] == 0);
  sw_config_destroy(cfg);
}

int main(void) {
  test_freeze_effect();
  test_fit_recovers_law();
  test_narrow_baseline();
  test_normalised_assessment();
  test_extrapolated();
  test_location_normalised();
  for (size_t i = 0; i < n_pool; i++)
    sw_features_destroy(pool[i]);
  return check_summary();
}
