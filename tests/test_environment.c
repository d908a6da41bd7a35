/* Tests of the simulated world's seasons (sw_environment_at): the yearly and daily
 * cosines against their closed forms (mean, coldest day, amplitude and phase through
 * the girder's lag), the weather's standard deviation and correlation within
 * sampling error, the girder against a numerical integration of the first-order lag
 * with the weather on, determinism, the modulus and the freezing ramp. No expected
 * number here comes from the program's own output. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"
#include "sw_sim.h"

#define DAY 86400LL
/* 2026-01-01T00:00:00Z and 2028-01-01T00:00:00Z (a leap year), seconds since the epoch */
#define JAN1_2026 1767225600LL
#define JAN1_2028 1830297600LL

/* A climate with every part switched off: the tests switch on what they look at. */
static sw_cfg_environment_t quiet(void) {
  sw_cfg_environment_t e;
  memset(&e, 0, sizeof e);
  e.enabled = true;
  e.annual_mean_c = 10.0;
  e.coldest_day = 20.0;
  e.warmest_hour_utc = 7.0;
  e.weather_correlation_days = 3.0;
  e.reference_c = 15.0;
  e.E_per_c = -0.002;
  e.frozen_below_c = 0.0;
  e.freeze_ramp_c = 3.0;
  e.frozen_restraint = 0.31;
  return e;
}

static double air(const sw_cfg_environment_t *e, unsigned long long seed, long long t) {
  sw_environment_state_t s;
  sw_environment_at(e, seed, t, &s);
  return s.air_c;
}

static double girder(const sw_cfg_environment_t *e, unsigned long long seed, long long t) {
  sw_environment_state_t s;
  sw_environment_at(e, seed, t, &s);
  return s.girder_c;
}

/* Amplitude and hour of the maximum of the daily harmonic of f over one day sampled
 * every minute: the discrete Fourier coefficient at one cycle a day is exact for a
 * cosine of that period (and zero for a constant). */
static void daily_harmonic(const sw_cfg_environment_t *e, int use_girder, double *amp, double *hour_max) {
  const long long t0 = JAN1_2026 + 181 * DAY;
  const int n = 1440;
  double a = 0, b = 0;
  for (int i = 0; i < n; i++) {
    long long t = t0 + 60LL * i;
    double v = use_girder ? girder(e, 1, t) : air(e, 1, t), p = 2 * SW_PI * i / n;
    a += v * cos(p);
    b += v * sin(p);
  }
  a *= 2.0 / n;
  b *= 2.0 / n;
  *amp = hypot(a, b);
  double h = atan2(b, a) * 24 / (2 * SW_PI);
  *hour_max = h < 0 ? h + 24 : h;
}

/* A cosine through a first-order lag τ: amplitude A/√(1 + (ωτ)²), delayed by
 * atan(ωτ)/ω. */
static void test_daily(void) {
  sw_cfg_environment_t e = quiet();
  e.daily_amplitude_c = 4.5;
  e.girder_lag_h = 6.0;
  double amp, h;
  daily_harmonic(&e, 0, &amp, &h);
  CHECK_REL(amp, 4.5, 1e-9);
  CHECK_ABS(h, 7.0, 1e-9);
  double wt = 2 * SW_PI / 24 * 6.0; /* ωτ in hours */
  daily_harmonic(&e, 1, &amp, &h);
  CHECK_REL(amp, 4.5 / sqrt(1 + wt * wt), 1e-9);
  CHECK_ABS(h, 7.0 + atan(wt) / (2 * SW_PI / 24), 1e-9);
  /* the mean of the day is the yearly mean (the yearly cosine is off) */
  CHECK_ABS(air(&e, 1, JAN1_2026 + 100 * DAY + 3 * 3600) + air(&e, 1, JAN1_2026 + 100 * DAY + 15 * 3600),
            20.0, 1e-9);
}

/* The yearly mean over a year of hourly samples, the minimum on coldest_day (hourly
 * samples put one exactly at its midnight), in a common and a leap year; the
 * girder's minimum later by atan(ωτ)/ω ≈ τ. */
static void test_annual(void) {
  sw_cfg_environment_t e = quiet();
  e.annual_mean_c = 14.0;
  e.annual_amplitude_c = 14.0;
  const long long years[2] = {JAN1_2026, JAN1_2028};
  const int days[2] = {365, 366};
  for (int y = 0; y < 2; y++) {
    double sum = 0, min = INFINITY, gmin = INFINITY;
    long long at_min = 0, at_gmin = 0;
    e.girder_lag_h = 0;
    for (long long k = 0; k < 24LL * days[y]; k++) {
      long long t = years[y] + 3600 * k;
      double v = air(&e, 1, t);
      sum += v;
      if (v < min) min = v, at_min = t;
    }
    e.girder_lag_h = 6.0;
    for (long long k = 0; k < 24LL * 60; k++) {
      long long t = years[y] + 3600 * k;
      double v = girder(&e, 1, t);
      if (v < gmin) gmin = v, at_gmin = t;
    }
    CHECK_ABS(sum / (24.0 * days[y]), 14.0, 1e-9);
    CHECK_ABS(min, 0.0, 1e-9);
    CHECK(at_min == years[y] + 19 * DAY); /* day 20 starts 19 days after 1 January */
    double w = 2 * SW_PI / (days[y] * 86400.0), lag_h = atan(w * 6 * 3600.0) / w / 3600;
    CHECK_ABS((double)(at_gmin - years[y] - 19 * DAY) / 3600.0, lag_h, 0.5); /* hourly samples */
    CHECK_ABS(lag_h, 6.0, 1e-3);
  }
}

/* The weather at midnights over 20 000 days: mean 0, standard deviation σ and lag-k
 * correlations φ^k, each within four of its sampling errors for an AR(1) sequence
 * (Bartlett: sd(r_1) ≈ √((1 - φ²)/n); the variance's relative error ≈ √(2 (1 + φ²) /
 * ((1 - φ²) n))); noon halfway between two midnights. */
static void test_weather(void) {
  sw_cfg_environment_t e = quiet();
  e.annual_mean_c = 0;
  e.weather_sd_c = 3.0;
  e.weather_correlation_days = 3.0;
  const size_t n = check_reduced() ? 2000 : 20000;
  double *w = calloc(n, sizeof *w);
  if (!w) return;
  for (size_t d = 0; d < n; d++)
    w[d] = air(&e, 42, JAN1_2026 + (long long)d * DAY);
  double phi = exp(-1.0 / 3.0), mean = 0, var = 0;
  for (size_t d = 0; d < n; d++)
    mean += w[d] / (double)n;
  for (size_t d = 0; d < n; d++)
    var += (w[d] - mean) * (w[d] - mean) / (double)n;
  double nn = (double)n;
  CHECK_ABS(mean, 0.0, 4 * 3.0 * sqrt((1 + phi) / ((1 - phi) * nn)));
  CHECK_REL(sqrt(var), 3.0, 4 * 0.5 * sqrt(2 * (1 + phi * phi) / ((1 - phi * phi) * nn)));
  for (size_t lag = 1; lag <= 3; lag++) {
    double c = 0;
    for (size_t d = lag; d < n; d++)
      c += (w[d] - mean) * (w[d - lag] - mean) / (double)n;
    double want = pow(phi, (double)lag);
    printf("weather: lag %zu correlation %.4f, expected %.4f\n", lag, c / var, want);
    CHECK_ABS(c / var, want, 4 * sqrt((1 + phi * phi) / ((1 - phi * phi) * nn)) * (double)lag);
  }
  printf("weather: sd %.3f degC over %zu days (expected 3)\n", sqrt(var), n);
  CHECK_ABS(air(&e, 42, JAN1_2026 + 5 * DAY + DAY / 2), 0.5 * (w[5] + w[6]), 1e-12);
  CHECK_ABS(air(&e, 42, JAN1_2026 + 5 * DAY + DAY / 4), 0.75 * w[5] + 0.25 * w[6], 1e-12);
  free(w);
}

/* The girder is the air through dg/dt = (air - g)/τ: integrated here by RK4 in
 * one-minute steps from g = air 20 days before (the start forgotten by e^-80), the
 * steps meeting the weather's kinks at midnight, against sw_environment_at every
 * hour of the last 10 days, with every part of the preset's climate on. RK4's error
 * is far below 1e-6 °C at τ/h = 360; the lag's history before 12 τ is held at
 * its first value (weight e^-12 on a few degrees): 1e-3 °C leaves a margin. */
static void test_lag_ode(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (!CHECK_SETUP(sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg), ctx.msg)) return;
  sw_cfg_environment_t e = cfg->environment;
  e.enabled = true;
  const unsigned long long seed = 7;
  const double tau = e.girder_lag_h * 3600.0, h = 60.0;
  const long long t0 = JAN1_2026 + 5 * DAY, days = check_reduced() ? 6 : 20;
  double g = air(&e, seed, t0), worst = 0;
  long long t = t0;
  for (long long step = 0; step < days * 1440; step++) {
    double a0 = air(&e, seed, t), a1 = air(&e, seed, t + 30), a2 = air(&e, seed, t + 60);
    double k1 = (a0 - g) / tau, k2 = (a1 - (g + h / 2 * k1)) / tau;
    double k3 = (a1 - (g + h / 2 * k2)) / tau, k4 = (a2 - (g + h * k3)) / tau;
    g += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += 60;
    if (t - t0 >= (days - (days > 10 ? 10 : 3)) * DAY && (t - t0) % 3600 == 0)
      worst = fmax(worst, fabs(g - girder(&e, seed, t)));
  }
  printf("girder lag: largest difference from the integrated lag %.2e degC\n", worst);
  CHECK(worst < 1e-3);
  CHECK(worst > 0 || days < 10); /* the comparison ran */
  sw_config_destroy(cfg);
}

/* The same seed and time give the same bits in any order of calls; another seed
 * other weather; the preset's January colder than its July. */
static void test_determinism(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (!CHECK_SETUP(sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg), ctx.msg)) return;
  sw_cfg_environment_t e = cfg->environment;
  e.enabled = true;
  const long long t1 = JAN1_2026 + 10 * DAY + 12345, t2 = JAN1_2026 + 200 * DAY + 777;
  sw_environment_state_t a, b, c, d;
  sw_environment_at(&e, 3, t1, &a);
  sw_environment_at(&e, 3, t2, &b);
  sw_environment_at(&e, 3, t1, &c);
  CHECK(memcmp(&a, &c, sizeof a) == 0);
  sw_environment_at(&e, 4, t1, &d);
  CHECK(d.air_c != a.air_c);
  CHECK(b.girder_c > a.girder_c + 10);
  /* January and July means of the girder (one seed: the month's weather moves them by ~1.3 degC) */
  double jan = 0, jul = 0, frozen = 0;
  const int n = 31 * 24;
  for (int k = 0; k < n; k++) {
    sw_environment_state_t s;
    sw_environment_at(&e, 3, JAN1_2026 + 3600LL * k, &s);
    jan += s.girder_c / n;
    frozen += (s.girder_c < e.frozen_below_c) / (double)n;
    sw_environment_at(&e, 3, JAN1_2026 + 181 * DAY + 3600LL * k, &s);
    jul += s.girder_c / n;
  }
  printf("preset climate, seed 3: girder January mean %.1f degC (%.0f %% of hours below %g), July %.1f\n",
         jan, 100 * frozen, e.frozen_below_c, jul);
  CHECK(jan < 5 && jan > -6 && jul > 23 && jul < 33);
  sw_config_destroy(cfg);
}

/* E_factor = 1 + E_per_c (T - reference): 4 % lower for 20 °C warmer (issue 17);
 * the restraint ramps from frozen_below_c to freeze_ramp_c below it. Disabled: the
 * reference state. */
static void test_state(void) {
  sw_cfg_environment_t e = quiet();
  sw_environment_state_t s;
  sw_environment_from_girder(&e, 35.0, &s);
  CHECK_REL(s.E_factor, 0.96, 1e-14);
  CHECK(s.end_restraint == 0 && s.air_c == 35.0 && s.girder_c == 35.0);
  const double T[] = {1.0, 0.0, -0.75, -1.5, -3.0, -8.0}, frac[] = {0, 0, 0.25, 0.5, 1, 1};
  for (size_t i = 0; i < sizeof T / sizeof T[0]; i++) {
    sw_environment_from_girder(&e, T[i], &s);
    CHECK_ABS(s.end_restraint, 0.31 * frac[i], 1e-15);
    CHECK_REL(s.E_factor, 1 - 0.002 * (T[i] - 15.0), 1e-14);
  }
  /* the state at a time is the state of its girder temperature */
  e.annual_amplitude_c = 14;
  e.annual_mean_c = 0;
  e.weather_sd_c = 3;
  e.girder_lag_h = 6;
  sw_environment_state_t at, back;
  sw_environment_at(&e, 9, JAN1_2026 + 19 * DAY, &at);
  sw_environment_from_girder(&e, at.girder_c, &back);
  CHECK(at.E_factor == back.E_factor && at.end_restraint == back.end_restraint);
  CHECK(at.girder_c < 0 && at.end_restraint > 0);
  /* off: the reference, whatever the climate says */
  e.enabled = false;
  e.reference_c = -5; /* below frozen_below_c: still no restraint when off */
  sw_environment_at(&e, 9, JAN1_2026 + 19 * DAY, &s);
  CHECK(s.air_c == -5 && s.girder_c == -5 && s.E_factor == 1.0 && s.end_restraint == 0.0);
}

/* A simulator given a model at other conditions (sw_sim_set_model) runs the bytes
 * of a simulator made for that model, after a run on the first; one of another
 * bridge is refused and leaves it as it was. */
static void test_sim_set_model(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_train_model_t *t = NULL;
  sw_bridge_model_t *ref = NULL, *frozen = NULL, *warm = NULL, *other = NULL;
  sw_sim_t *a = NULL, *b = NULL;
  const sw_model_conditions_t cold = {1.03, 0.31};
  static const char tiny[] =
      "bridge:\n  name: tiny\n  section:\n    plates:\n"
      "      - {name: slab, role: bottom, width_m: 2, thickness_m: 1, z_m: 0.5, E_Pa: 3e10}\n"
      "    mass_kg_m: 5000\n    damping_ratio: 0.01\n  spans:\n"
      "    - {length_m: 20, span_m: 19, bearings: {start: fixed, end: sliding}}\n";
  sw_config_t *tcfg = NULL;
  if (!CHECK_SETUP(sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg), ctx.msg) ||
      !CHECK_SETUP(sw_config_load_string(&ctx, tiny, strlen(tiny), "tiny", &tcfg), ctx.msg) ||
      !CHECK_SETUP(sw_train_library_load(&ctx, &lib), ctx.msg) ||
      !CHECK_SETUP(sw_train_create(&ctx, cfg, lib, "CRH380A", SW_LOAD_NORMAL, &t), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_create(&ctx, cfg, NULL, 0, &ref), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_create_at(&ctx, cfg, NULL, 0, 0, &cold, &frozen), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_scaled(&ctx, ref, 0.97, &warm), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_create(&ctx, tcfg, NULL, 0, &other), ctx.msg))
    goto done;
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  o.window_s = 8.0; /* the train on the bridge and a little free vibration: enough to compare */
  o.trigger_distance_m = 50.0;
  const sw_sim_output_t *oa = NULL, *ob = NULL;
  if (!CHECK_SETUP(sw_sim_create(&ctx, frozen, &o, t->n_axles, &a), ctx.msg) ||
      !CHECK_SETUP(sw_sim_create(&ctx, ref, &o, t->n_axles, &b), ctx.msg) ||
      !CHECK_SETUP(sw_sim_run(a, t, 80.0, 1, NULL, &oa), ctx.msg) ||
      !CHECK_SETUP(sw_sim_run(b, t, 80.0, -1, NULL, &ob), ctx.msg))
    goto done;
  size_t n = oa->n_samples * oa->n_sensors;
  double *want = malloc(n * sizeof *want);
  if (!want) goto done;
  memcpy(want, oa->strain, n * sizeof *want);
  double peak_ref = 0, peak_frozen = 0;
  for (size_t k = 0; k < n; k++) {
    peak_ref = fmax(peak_ref, ob->strain[k]);
    peak_frozen = fmax(peak_frozen, want[k]);
  }
  CHECK(peak_frozen < peak_ref); /* stiffer and restrained: less strain */
  CHECK(sw_sim_set_model(b, warm) == SW_OK);
  CHECK(sw_sim_set_model(b, frozen) == SW_OK);
  if (CHECK_SETUP(sw_sim_run(b, t, 80.0, 1, NULL, &ob), ctx.msg))
    CHECK(ob->n_samples * ob->n_sensors == n && memcmp(ob->strain, want, n * sizeof *want) == 0);
  CHECK(sw_sim_set_model(b, other) == SW_EUSAGE);
  if (CHECK_SETUP(sw_sim_run(b, t, 80.0, 1, NULL, &ob), ctx.msg))
    CHECK(memcmp(ob->strain, want, n * sizeof *want) == 0);
  free(want);
done:
  sw_sim_destroy(a);
  sw_sim_destroy(b);
  sw_bridge_model_destroy(ref);
  sw_bridge_model_destroy(frozen);
  sw_bridge_model_destroy(warm);
  sw_bridge_model_destroy(other);
  sw_train_destroy(t);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  sw_config_destroy(tcfg);
}

int main(void) {
  test_daily();
  test_annual();
  test_weather();
  test_lag_ode();
  test_determinism();
  test_state();
  test_sim_set_model();
  return check_summary();
}
