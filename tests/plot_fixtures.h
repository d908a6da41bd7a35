/* Fixed synthetic data for the report charts, shared by tests/test_plot.c (golden
 * images, properties) and bench/bench_plot.c. Shapes follow the paper's Yang Zhuang
 * bridge (32 m simply supported span, CRH2 at 80 m/s, f1 = 8.158 Hz, Li et al. 2015). */
#ifndef SW_PLOT_FIXTURES_H
#define SW_PLOT_FIXTURES_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sw_plot.h"

#define FX_RATE_HZ 400.0
#define FX_N_T 8000 /* 20 s at 400 Hz */
#define FX_N_FREE 1600
#define FX_N_F 501 /* 0..25 Hz by 0.05 Hz */
#define FX_SPAN_M 32.0
#define FX_N_S 11 /* sensors */
#define FX_N_X 65 /* points of a deflection line */
#define FX_N_CAL 11
#define FX_N_P 8    /* monitoring periods */
#define FX_N_TB 120 /* baseline passages with a temperature */
#define FX_N_TC 30  /* the period's */
#define FX_N_TM 121 /* points of the temperature model's curve */
#define FX_N_SN 41  /* points of the S-N curve */
#define FX_N_SP 30  /* of the exceedance spectrum */
#define FX_N_LB 14  /* bins of the train-mass histogram */
#define FX_N_FIG 13
#define FX_N_IN 34 /* nodes of the influence lines */
#define FX_N_IS 8  /* their sensors */
#define FX_N_HG 32 /* gauges of the health figure */

typedef struct plot_fixture {
  double t[FX_N_T], e[FX_N_T], axles[64];
  size_t n_axles;
  double ft[FX_N_FREE], fe[FX_N_FREE], f[FX_N_F], amp[FX_N_F];
  double x[FX_N_X], w[FX_N_X], wtrue[FX_N_X];
  double xs[FX_N_S], base[FX_N_S], cur[FX_N_S], z[FX_N_S], alpha[FX_N_S], alpha_ci[FX_N_S];
  double mb[FX_N_S], mc[FX_N_S], beta[FX_N_S], mbl[FX_N_S], mbh[FX_N_S], mcl[FX_N_S], mch[FX_N_S],
      bsig[FX_N_S];
  unsigned char flag[FX_N_S];
  const char *ids[FX_N_S];
  double ca[FX_N_CAL], cb[FX_N_CAL];
  const char *periods[FX_N_P];
  double f1[FX_N_P], dmax[FX_N_P], pa[2 * FX_N_P], pci[2 * FX_N_P];
  const char *locs[2];
  sw_plot_history_t history;
  sw_plot_spectrum_t spectrum;
  sw_plot_deflection_t deflection;
  sw_plot_envelope_t envelope;
  sw_plot_degradation_t degradation;
  sw_plot_modes_t modes;
  sw_plot_calibration_t calibration;
  sw_plot_trends_t trends;
  double tb[FX_N_TB], fb[FX_N_TB], tc[FX_N_TC], fc[FX_N_TC], tm[FX_N_TM], fm[FX_N_TM];
  sw_plot_temperature_t temperature;
  double snN[FX_N_SN], snR[FX_N_SN], spN[FX_N_SP], spR[FX_N_SP], dmg[2 * FX_N_P];
  const char *details[2];
  sw_plot_fatigue_t fatigue;
  double lcount[3 * FX_N_LB];
  const char *ltypes[3];
  sw_plot_loads_t loads;
  double in_x[FX_N_IN], in_cal[FX_N_IS * FX_N_IN], in_model[FX_N_IS * FX_N_IN], in_sx[FX_N_IS],
      in_sc[FX_N_IS];
  bool in_chosen[FX_N_IS];
  const char *in_ids[FX_N_IS];
  size_t in_shown[4];
  sw_plot_infl_t infl;
  double hg_x[FX_N_HG], hg_v[5 * FX_N_HG];
  unsigned hg_reasons[FX_N_HG];
  char hg_id[FX_N_HG][8];
  const char *hg_ids[FX_N_HG];
  sw_plot_health_t health;
} plot_fixture_t;

static const char *const fx_names[FX_N_FIG] = {
    "history", "spectrum",    "deflection", "envelope", "degradation",     "modes", "calibration",
    "trends",  "temperature", "fatigue",    "loads",    "influence-lines", "health"};

/* f1 of the temperature fixture: 8.16 Hz at 15 degC, -0.1 %/degC, 6 % stiffer at full
 * freeze below a knee at 0 degC ramping over 3 degC */
static double fx_f1_of_t(double t) {
  double h = fmin(fmax(0.0 - t, 0), 3.0);
  return 8.16 * (1 - 0.001 * (t - 15)) + 8.16 * 0.06 / 3.0 * h;
}

/* deterministic pseudo-noise in [-1, 1] (a hash of i; no library random numbers) */
static double fx_noise(unsigned i) {
  unsigned long long z = (unsigned long long)i * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return (double)(z >> 11) / 4503599627370496.0 - 1.0;
}

/* The temperature figure's data: a spring-to-autumn baseline (-2.5 to 28 degC) and a
 * winter period partly below it. */
static void fx_fill_temperature(plot_fixture_t *f) {
  for (size_t i = 0; i < FX_N_TB; i++) {
    f->tb[i] = -2.5 + 30.5 * (double)i / (FX_N_TB - 1) + 0.8 * fx_noise(1100u + (unsigned)i);
    f->fb[i] = fx_f1_of_t(f->tb[i]) + 0.02 * fx_noise(1200u + (unsigned)i);
  }
  for (size_t i = 0; i < FX_N_TC; i++) {
    f->tc[i] = -9.0 + 11.0 * (double)i / (FX_N_TC - 1) + 0.5 * fx_noise(1300u + (unsigned)i);
    f->fc[i] = fx_f1_of_t(f->tc[i]) + 0.02 * fx_noise(1400u + (unsigned)i);
  }
  for (size_t i = 0; i < FX_N_TM; i++) {
    f->tm[i] = -10.0 + 39.0 * (double)i / (FX_N_TM - 1);
    f->fm[i] = fx_f1_of_t(f->tm[i]);
  }
  f->temperature =
      (sw_plot_temperature_t){.title = "<i>f</i><sub>1</sub> against the girder temperature, span 2",
                              .base_t_c = f->tb,
                              .base_f1_hz = f->fb,
                              .n_base = FX_N_TB,
                              .cur_t_c = f->tc,
                              .cur_f1_hz = f->fc,
                              .n_cur = FX_N_TC,
                              .model_t_c = f->tm,
                              .model_f1_hz = f->fm,
                              .n_model = FX_N_TM,
                              .sigma_hz = 0.012,
                              .base_t_min_c = -3.0,
                              .base_t_max_c = 28.5,
                              .knee_c = 0,
                              .knee_fitted = false,
                              .reference_c = 15,
                              .extrapolated = true,
                              .base_label = "baseline 2026-04..2026-10",
                              .cur_label = "period 2027-01"};
}

/* A period's train masses: 60 CRH2 around 405 t (empty to full), 35 CRH380A around
 * 440 t, 5 trains in no library at 420-445 t, on 5 t bins from 380 t. */
static void fx_fill_loads(plot_fixture_t *f) {
  static const double crh2[FX_N_LB] = {2, 5, 9, 12, 11, 9, 6, 4, 2, 0, 0, 0, 0, 0};
  static const double crh380[FX_N_LB] = {0, 0, 0, 0, 0, 1, 3, 5, 8, 7, 5, 3, 2, 1};
  static const double unknown[FX_N_LB] = {0, 0, 0, 0, 0, 0, 0, 1, 0, 2, 1, 1, 0, 0};
  for (size_t b = 0; b < FX_N_LB; b++)
    f->lcount[b] = crh2[b], f->lcount[FX_N_LB + b] = crh380[b], f->lcount[2 * FX_N_LB + b] = unknown[b];
  f->ltypes[0] = "CRH2", f->ltypes[1] = "CRH380A", f->ltypes[2] = "unknown";
  f->loads = (sw_plot_loads_t){.title = "Train masses, span 2, 2026-11",
                               .bin_lo_t = 380,
                               .bin_width_t = 5,
                               .n_bins = FX_N_LB,
                               .types = f->ltypes,
                               .n_types = 3,
                               .counts = f->lcount};
}

/* The influence lines of 8 soffit gauges of a 31.5 m span (girder -0.55 to 32.05 m):
 * the model's triangles (peak x_s (L - x_s) / L times 0.002 µε/kN per m), the calibrated
 * ones 14 % higher at the two gauges of a softened zone and a little rippled elsewhere. */
static void fx_fill_infl(plot_fixture_t *f) {
  static const char *const ids[FX_N_IS] = {"S01", "S05", "S09", "S13", "S16", "S20", "S24", "S28"};
  const double L = 31.5;
  for (size_t i = 0; i < FX_N_IN; i++)
    f->in_x[i] = i == 0 ? -0.55 : i == FX_N_IN - 1 ? 32.05 : 0.3 + (double)(i - 1);
  for (size_t j = 0; j < FX_N_IS; j++) {
    double xs = 0.3 + (double)(ids[j][1] - '0') * 10 + (double)(ids[j][2] - '0') - 1;
    f->in_ids[j] = ids[j];
    f->in_sx[j] = xs;
    double gain = j == 1 || j == 2 ? 1.14 : 1.0;
    for (size_t i = 0; i < FX_N_IN; i++) {
      double x = f->in_x[i], m = 0.002 * (x <= xs ? x * (L - xs) / L : xs * (L - x) / L);
      f->in_model[j * FX_N_IN + i] = m;
      f->in_cal[j * FX_N_IN + i] = gain * m + 0.0002 * fx_noise(1500u + (unsigned)(j * FX_N_IN + i));
    }
    f->in_chosen[j] = j != 0 && j != 5;
    f->in_sc[j] = 100 * (gain - 1) + 0.8 * fx_noise(1800u + (unsigned)j);
  }
  f->in_shown[0] = 4, f->in_shown[1] = 2, f->in_shown[2] = 1;
  f->infl = (sw_plot_infl_t){.title = "Span 2: the weighing's influence lines, baseline 2026-04",
                             .node_m = f->in_x,
                             .n_nodes = FX_N_IN,
                             .n_lines = FX_N_IS,
                             .sensor = f->in_ids,
                             .sensor_x_m = f->in_sx,
                             .cal = f->in_cal,
                             .model = f->in_model,
                             .chosen = f->in_chosen,
                             .scale_pct = f->in_sc,
                             .shown = f->in_shown,
                             .n_shown = 3};
}

/* The fatigue figure's data (f->periods filled before). */
static void fx_fill_fatigue(plot_fixture_t *f) {
  /* EN 1993-1-9 category 71 over gamma_Mf 1.35: m 3 to the knee at 5e6, m 5 to the
   * cut-off at 1e8; a spectrum reaching 60 MPa, 6e5 cycles in the period */
  const double rC = 71 / 1.35, rK = rC * pow(2e6 / 5e6, 1.0 / 3), rL = rK * pow(5e6 / 1e8, 1.0 / 5);
  for (size_t i = 0; i < FX_N_SN; i++) {
    double N = pow(10, 4 + 4.0 * (double)i / (FX_N_SN - 1));
    f->snN[i] = N;
    f->snR[i] = N <= 5e6 ? rC * pow(2e6 / N, 1.0 / 3) : rK * pow(5e6 / N, 1.0 / 5);
  }
  for (size_t i = 0; i < FX_N_SP; i++) {
    f->spR[i] = 60.0 - 58.0 * (double)i / (FX_N_SP - 1);
    f->spN[i] = pow(10, 5.8 * (1 - f->spR[i] / 60.0)) + 0.5;
  }
  for (size_t p = 0; p < FX_N_P; p++) {
    f->dmg[p] = 1.2e-3 * (double)(p + 1) * (1 + 0.05 * fx_noise(1500u + (unsigned)p));
    f->dmg[FX_N_P + p] = p == 2 ? NAN : 4e-6 * pow((double)(p + 1), 1.1);
  }
  f->details[0] = "girder-weld-mid";
  f->details[1] = "stiffener-end";
  f->fatigue = (sw_plot_fatigue_t){.title = "Fatigue of girder-weld-mid, span 2",
                                   .detail = "girder-weld-mid",
                                   .curve_label = "EN1993-1-9:71",
                                   .sn_N = f->snN,
                                   .sn_range_MPa = f->snR,
                                   .n_sn = FX_N_SN,
                                   .knee_N = 5e6,
                                   .knee_range_MPa = rK,
                                   .cutoff_N = 1e8,
                                   .cutoff_range_MPa = rL,
                                   .spec_cycles = f->spN,
                                   .spec_range_MPa = f->spR,
                                   .n_spec = FX_N_SP,
                                   .eq_N = 2e6,
                                   .eq_range_MPa = 18.5,
                                   .periods = f->periods,
                                   .n_periods = FX_N_P,
                                   .detail_names = f->details,
                                   .n_details = 2,
                                   .damage_total = f->dmg,
                                   .governing = 0};
}

/* The calibration figure's data, and the trends over the monitoring periods (which
 * the fatigue figure's periods are). */
static void fx_fill_calibration_trends(plot_fixture_t *f) {
  const double L = FX_SPAN_M;
  for (size_t i = 0; i < FX_N_CAL; i++) {
    double a = 5.0 * (double)i;
    f->ca[i] = a;
    f->cb[i] = 0.01 + 0.98 * a + 0.004 * a * a + 0.6 * fx_noise(600u + (unsigned)i);
  }
  f->calibration = (sw_plot_calibration_t){.title = "Calibration of <i>β</i>(<i>α</i>) at S02 (4.3 m)",
                                           .alpha_pct = f->ca,
                                           .beta_pct = f->cb,
                                           .n = FX_N_CAL,
                                           .coef = {0.01, 0.98, 0.004},
                                           .correlation = 0.9994,
                                           .beta_est_pct = 30.6,
                                           .beta_lo_pct = 27.1,
                                           .beta_hi_pct = 34.2,
                                           .alpha_est_pct = 28,
                                           .alpha_lo_pct = 24,
                                           .alpha_hi_pct = 32,
                                           .beta_band_lo_pct = 27.1,
                                           .beta_band_hi_pct = 34.2,
                                           .beta_band_label = "measured <i>β</i> = 30.6 ± 3.6 % (95 %)"};
  static const char *const per[FX_N_P] = {"2026-04", "2026-05", "2026-06", "2026-07",
                                          "2026-08", "2026-09", "2026-10", "2026-11"};
  for (size_t p = 0; p < FX_N_P; p++) {
    f->periods[p] = per[p];
    f->f1[p] = 8.16 - (p >= 5 ? 0.05 * (double)(p - 4) : 0) + 0.01 * fx_noise(700u + (unsigned)p);
    f->dmax[p] = 1.60 + (p >= 5 ? 0.06 * (double)(p - 4) : 0) + 0.02 * fx_noise(800u + (unsigned)p);
    f->pa[p] = p >= 5 ? 9.0 * (double)(p - 4) + 1 : 1.0 + fabs(fx_noise(900u + (unsigned)p));
    f->pci[p] = 4;
    f->pa[FX_N_P + p] = 2.0 + 1.5 * fabs(fx_noise(1000u + (unsigned)p));
    f->pci[FX_N_P + p] = 3;
  }
  f->pa[FX_N_P + 3] = NAN; /* a period without an estimate */
  f->locs[0] = "S02 (4.3 m)";
  f->locs[1] = "S08 (21.7 m)";
  f->trends = (sw_plot_trends_t){.title = "Span 2 across monitoring periods",
                                 .periods = f->periods,
                                 .n_periods = FX_N_P,
                                 .f1_hz = f->f1,
                                 .d_max_mm = f->dmax,
                                 .f1_limit_hz = 23.58 * pow(L, -0.592),
                                 .d_limit_mm = L / 1600 * 1000,
                                 .f1_limit_label = "EN 1991-2 lower bound",
                                 .d_limit_label = "L/1600",
                                 .n_locations = 2,
                                 .location_labels = f->locs,
                                 .alpha_pct = f->pa,
                                 .alpha_ci_pct = f->pci};
}

/* The health of 32 gauges 1 m apart: S05 noisy (3 x), S09's zero walking 47 µε a
 * month, S17 dead in a third of the passages, S24 reading 14 % more than its
 * neighbours; the rest within their scatter; the gauges next to the bearings carry too
 * little strain for a sensitivity. */
static void fx_fill_health(plot_fixture_t *f) {
  const size_t n = FX_N_HG;
  double *use = f->hg_v, *noise = use + n, *drift = noise + n, *sm = drift + n, *sn = sm + n;
  for (size_t j = 0; j < n; j++) {
    snprintf(f->hg_id[j], sizeof f->hg_id[j], "S%02zu", j + 1);
    f->hg_ids[j] = f->hg_id[j];
    f->hg_x[j] = 0.3 + (double)j;
    use[j] = 100, noise[j] = 1 + 0.02 * fx_noise(900 + (unsigned)j),
    drift[j] = 2.5 * fx_noise(950 + (unsigned)j);
    sm[j] = 1.2 * fx_noise(1000 + (unsigned)j), sn[j] = 0.8 * fx_noise(1050 + (unsigned)j);
    if (j < 2 || j >= n - 2) sm[j] = sn[j] = NAN;
    f->hg_reasons[j] = 0;
  }
  noise[4] = 3.0, f->hg_reasons[4] = 2;
  drift[8] = 46.8, f->hg_reasons[8] = 4;
  use[16] = 66.7, f->hg_reasons[16] = 1;
  sm[23] = 13.2, sn[23] = 14.1, f->hg_reasons[23] = 8 | 16;
  f->health = (sw_plot_health_t){.title = "Span 2: the gauges' health, 2026-11",
                                 .n = n,
                                 .x_m = f->hg_x,
                                 .ids = f->hg_ids,
                                 .usable_pct = use,
                                 .noise_ratio = noise,
                                 .drift_ue_month = drift,
                                 .sens_model_pct = sm,
                                 .sens_neighbours_pct = sn,
                                 .reasons = f->hg_reasons,
                                 .min_usable_pct = 80,
                                 .noise_factor = 2,
                                 .drift_limit_ue_month = 15,
                                 .sensitivity_limit_pct = 10};
}

static void plot_fixture_fill(plot_fixture_t *f) {
  const double L = FX_SPAN_M, v = 80.0, f1 = 8.158, zeta = 0.02, t_enter = 6.5;
  /* CRH2: 8 cars of 25 m, bogies 17.5 m apart, axles 2.5 m apart in a bogie */
  double ax_pos[32];
  size_t na = 0;
  for (int car = 0; car < 8; car++)
    for (int b = 0; b < 2; b++)
      for (int a = 0; a < 2; a++)
        ax_pos[na++] = 25.0 * car + 3.75 + 17.5 * b + 2.5 * a;
  double t_leave = t_enter + (ax_pos[na - 1] + L) / v;
  f->n_axles = na;
  for (size_t k = 0; k < na; k++)
    f->axles[k] = t_enter + (ax_pos[k] + L / 2) / v;
  for (size_t i = 0; i < FX_N_T; i++) {
    double t = (double)i / FX_RATE_HZ, e = 0;
    for (size_t k = 0; k < na; k++) {
      double p = v * (t - t_enter) - ax_pos[k]; /* axle position on the span */
      if (p > 0 && p < L)
        e += 9.5 * (p < L / 2 ? p / (L / 2) : (L - p) / (L / 2)); /* mid-span influence line */
    }
    if (t > t_enter && t < t_leave)
      e += 4.0 * sin(2 * SW_PI * f1 * (t - t_enter)) * sin(SW_PI * (t - t_enter) / (t_leave - t_enter));
    if (t >= t_leave)
      e += 6.0 * exp(-zeta * 2 * SW_PI * f1 * (t - t_leave)) * sin(2 * SW_PI * f1 * (t - t_leave));
    f->t[i] = t;
    f->e[i] = e + 0.25 * fx_noise((unsigned)i);
  }
  f->e[1234] = NAN; /* a dropped sample: skipped, not drawn */
  f->history = (sw_plot_history_t){.title = "Mid-span strain, span 2, CRH2 at 80 m/s",
                                   .sensor = "S06",
                                   .t_s = f->t,
                                   .strain_ue = f->e,
                                   .n = FX_N_T,
                                   .forced_t0_s = t_enter,
                                   .forced_t1_s = t_leave,
                                   .free_t0_s = t_leave,
                                   .free_t1_s = 20.0,
                                   .axle_t_s = f->axles,
                                   .n_axles = na};

  size_t i0 = (size_t)(t_leave * FX_RATE_HZ) + 1;
  for (size_t i = 0; i < FX_N_FREE; i++)
    f->ft[i] = f->t[i0 + i], f->fe[i] = f->e[i0 + i];
  for (size_t k = 0; k < FX_N_F; k++) {
    double fr = 0.05 * (double)k, r = fr / f1, r2 = fr / 24.6;
    f->f[k] = fr;
    f->amp[k] = 0.9 / sqrt((1 - r * r) * (1 - r * r) + (2 * zeta * r) * (2 * zeta * r)) * 0.05 +
                0.004 / sqrt((1 - r2 * r2) * (1 - r2 * r2) + (0.06 * r2) * (0.06 * r2)) +
                0.004 * (1.2 + fx_noise(9000u + (unsigned)k));
  }
  f->spectrum = (sw_plot_spectrum_t){.title = "Free vibration and its spectrum, S06",
                                     .t_s = f->ft,
                                     .strain_ue = f->fe,
                                     .n_t = FX_N_FREE,
                                     .f_hz = f->f,
                                     .amplitude_ue = f->amp,
                                     .n_f = FX_N_F,
                                     .f1_hz = f1,
                                     .band_lo_hz = f1 * (1 - zeta),
                                     .band_hi_hz = f1 * (1 + zeta),
                                     .damping_ratio = zeta,
                                     .log_amplitude = false};

  for (size_t i = 0; i < FX_N_X; i++) {
    double x = L * (double)i / (FX_N_X - 1);
    f->x[i] = x;
    f->wtrue[i] = 1.62 * sin(SW_PI * x / L) + 0.05 * sin(3 * SW_PI * x / L);
    f->w[i] = 1.60 * sin(SW_PI * x / L) + 0.04 * sin(3 * SW_PI * x / L) + 0.01 * sin(5 * SW_PI * x / L);
  }
  for (size_t s = 0; s < FX_N_S; s++) {
    static const char *const id[FX_N_S] = {"S01", "S02", "S03", "S04", "S05", "S06",
                                           "S07", "S08", "S09", "S10", "S11"};
    double x = 1.4 + 2.9 * (double)s; /* S02 at 4.3 m: the paper's section b */
    f->xs[s] = x;
    f->ids[s] = id[s];
    double shape = sin(SW_PI * x / L);
    f->base[s] = 42.0 * shape + 0.4 * fx_noise(100u + (unsigned)s);
    f->cur[s] = f->base[s] * (s == 1 ? 1.31 : 1.0) + 0.5 * fx_noise(200u + (unsigned)s);
    f->z[s] = s == 1 ? 6.2 : 1.2 * fabs(fx_noise(300u + (unsigned)s));
    f->flag[s] = s == 1;
    f->alpha[s] = s == 1 ? 28 : NAN;
    f->alpha_ci[s] = s == 1 ? 4 : NAN;
    f->mb[s] = shape;
    f->mc[s] = shape * (s == 1 ? 1.27 : 1.0) + 0.01 * fx_noise(400u + (unsigned)s);
    f->beta[s] = s == 1 ? 27.5 : 1.5 * fx_noise(500u + (unsigned)s);
    /* the joint fits' 95 % intervals and β's σ */
    f->mbl[s] = f->mb[s] - 0.04, f->mbh[s] = f->mb[s] + 0.04;
    f->mcl[s] = f->mc[s] - 0.05, f->mch[s] = f->mc[s] + 0.05;
    f->bsig[s] = 2.5 + 0.5 * fabs(fx_noise(700u + (unsigned)s));
  }
  f->deflection = (sw_plot_deflection_t){.title = "Deflection along span 2 at the mid-span peak (t = 8.36 s)",
                                         .span_m = L,
                                         .x_m = f->x,
                                         .derived_mm = f->w,
                                         .n = FX_N_X,
                                         .true_x_m = f->x,
                                         .true_mm = f->wtrue,
                                         .n_true = FX_N_X,
                                         .sensor_x_m = f->xs,
                                         .n_sensors = FX_N_S,
                                         .limit_mm = L / 1600 * 1000,
                                         .limit_label = "L/1600 (TB 10621)"};
  f->envelope = (sw_plot_envelope_t){.title = "Peak strain along span 2",
                                     .span_m = L,
                                     .x_m = f->xs,
                                     .baseline_ue = f->base,
                                     .current_ue = f->cur,
                                     .n = FX_N_S,
                                     .baseline_label = "baseline 2026-04",
                                     .current_label = "current 2026-11"};
  f->degradation = (sw_plot_degradation_t){.title = "Degradation location, span 2",
                                           .span_m = L,
                                           .x_m = f->xs,
                                           .score = f->z,
                                           .n = FX_N_S,
                                           .sensor_ids = f->ids,
                                           .score_label = "<i>z</i>-score of Δ<i>ε</i>",
                                           .threshold = 3.0,
                                           .flagged = f->flag,
                                           .alpha_pct = f->alpha,
                                           .alpha_ci_pct = f->alpha_ci};
  f->modes = (sw_plot_modes_t){.title = "First strain mode shape and degradation index",
                               .span_m = L,
                               .x_m = f->xs,
                               .baseline = f->mb,
                               .current = f->mc,
                               .n = FX_N_S,
                               .beta_pct = f->beta,
                               .baseline_label = "baseline 2026-04",
                               .current_label = "current 2026-11",
                               .baseline_lo = f->mbl,
                               .baseline_hi = f->mbh,
                               .current_lo = f->mcl,
                               .current_hi = f->mch,
                               .beta_sigma_pct = f->bsig,
                               .beta_z = 3.0};
  fx_fill_calibration_trends(f);
  fx_fill_temperature(f);
  fx_fill_fatigue(f);
  fx_fill_loads(f);
  fx_fill_infl(f);
  fx_fill_health(f);
}

/* Builds figure `which` (index into fx_names) of the fixture. */
static sw_status_t plot_fixture_chart(sw_ctx_t *ctx, const plot_fixture_t *f, int which, sw_chart_t **out) {
  switch (which) {
  case 0: return sw_plot_history_create(ctx, &f->history, out);
  case 1: return sw_plot_spectrum_create(ctx, &f->spectrum, out);
  case 2: return sw_plot_deflection_create(ctx, &f->deflection, out);
  case 3: return sw_plot_envelope_create(ctx, &f->envelope, out);
  case 4: return sw_plot_degradation_create(ctx, &f->degradation, out);
  case 5: return sw_plot_modes_create(ctx, &f->modes, out);
  case 6: return sw_plot_calibration_create(ctx, &f->calibration, out);
  case 7: return sw_plot_trends_create(ctx, &f->trends, out);
  case 8: return sw_plot_temperature_create(ctx, &f->temperature, out);
  case 9: return sw_plot_fatigue_create(ctx, &f->fatigue, out);
  case 10: return sw_plot_loads_create(ctx, &f->loads, out);
  case 11: return sw_plot_infl_create(ctx, &f->infl, out);
  default: return sw_plot_health_create(ctx, &f->health, out);
  }
}

#endif
