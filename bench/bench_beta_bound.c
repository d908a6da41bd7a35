/* "The limit, computed": the Cramér–Rao bound of the degradation degree α from the
 * period's first strain mode (sw_assess.h, "the period's first strain mode") on the
 * built-in bridge. Noise-free passages of CRH2 and CRH380A at 60 ... 100 m/s are
 * simulated (irregularity as configured) and ingested; each passage's stored free
 * vibration gives its information per unit 1/σ², I_p = |A_b,p|² E_p, at the reference
 * sensor S16 (A_b the decay's amplitude at the segment start, E_p = sw_free_energy at
 * the passage's f1, ζ, the record's rate and the free-vibration segment). With N
 * passages in the baseline and in the period, S = N Ī / σ², the bound on σβ is
 * sw_beta_sigma_bound, and σα = √(σβ² + σm²) / β'(α) through the calibrated β(α) of
 * each sensor (sw_calibrate_degrees on the preset). Prints the tables and writes
 * the figure (PNG and PDF) into the folder given as the first argument (/tmp).
 * Figures only; the scratch folder is removed; the run time goes to stderr. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench_common.h"
#include "sw_plot.h"

#define V_MIN 60.0
#define V_STEP 2.5
#define N_V 17 /* 60 ... 100 m/s */
#define N_TRAINS 2
#define SEEDS 3        /* passages per train and speed (each its own load and irregularity) */
#define ALPHA_PCT 20.0 /* the degree at which the bound is given */
#define GOAL_SIGMA 4.3 /* σα for "α within 7 points in 9 of 10 seeds": 7 / 1.645 */
#define N_SENSORS 3
#define N_NOISE 20
#define REF_ID "S16"

static const char *const train_name[N_TRAINS] = {"CRH2", "CRH380A"};
static const char *const sensor_id[N_SENSORS] = {"S05", "S17", "S23"};
static const size_t n_periods[] = {30, 120, 360};
#define N_N (sizeof n_periods / sizeof n_periods[0])

/* What the bound needs of one sensor j against the reference b. */
typedef struct sensor_bound {
  double x_m;
  double r_model, r_sine, r_meas; /* healthy ratio φ_j/φ_b: model, sin(πx/L) ratio, passages' mean */
  double r_h, r_d;                /* used: the model's, and at α */
  double beta, dbeta;             /* β(α) and β'(α) of the sensor's calibrated curve */
  sw_beta_fit_t fit;
  char reference[SW_ID_MAX];
} sensor_bound_t;

static double speed_of(size_t i) { return V_MIN + V_STEP * (double)i; }

/* σα (points) with N passages in baseline and period, information per passage
 * info (per 1/σ²) at noise sigma_ue */
static double sigma_alpha(const sensor_bound_t *s, double info, size_t n, double sigma_ue, double sigma_m) {
  double S = (double)n * info / (sigma_ue * sigma_ue);
  double sb = sw_beta_sigma_bound(s->r_h, s->r_d, S, S);
  return sqrt(sb * sb + sigma_m * sigma_m) / s->dbeta;
}

/* The highest noise at which σα <= goal (σβ grows in proportion to σ). */
static double noise_for(const sensor_bound_t *s, double info, size_t n, double sigma_m, double goal) {
  double S1 = (double)n * info; /* at σ = 1 µε */
  double sb1 = sw_beta_sigma_bound(s->r_h, s->r_d, S1, S1);
  double room = goal * s->dbeta * goal * s->dbeta - sigma_m * sigma_m;
  return room > 0 ? sqrt(room) / sb1 : 0;
}

static int find_sensor(const sw_passage_features_t *p, const char *id) {
  for (size_t c = 0; c < p->n_sensors; c++)
    if (!strcmp(p->sensor[c].id, id)) return (int)c;
  return -1;
}

/* The decay's signed modulus at channel c: mode_amp / cos(φ_c − φ_ref), ref the
 * channel of largest mode_amp (the projection's reference, as modeshape.c reads it). */
static double modulus(const sw_passage_features_t *p, int c) {
  int ref = -1;
  for (size_t k = 0; k < p->n_sensors; k++) {
    double a = p->sensor[k].mode_amp;
    if (p->sensor[k].faulty || !isfinite(a) || !isfinite(p->sensor[k].mode_phase_rad)) continue;
    if (ref < 0 || a > p->sensor[ref].mode_amp) ref = (int)k;
  }
  if (ref < 0 || c < 0 || p->sensor[c].faulty) return NAN;
  double cs = cos(p->sensor[c].mode_phase_rad - p->sensor[ref].mode_phase_rad);
  return fabs(cs) > 1e-6 ? p->sensor[c].mode_amp / cs : NAN;
}

static sw_status_t add_line(sw_ctx_t *ctx, sw_axes_t *ax, const double *x, const double *y, size_t n,
                            size_t colour, sw_dash_t dash, sw_marker_t m, const char *legend) {
  sw_style_t s = sw_style_line(colour);
  s.line_width_pt = 1.6;
  s.dash = dash;
  s.marker = m;
  s.marker_size_pt = m == SW_MARKER_NONE ? 0 : 4.5;
  return sw_axes_series_add(ctx, ax, x, y, n, &s, legend);
}

/* The figure: σα against noise (log-log, a line per N, S05; S23 for N = 30) and
 * against speed (one-speed traffic, N = 30, S05 and S23 at 0.5 and 0.1 µε). */
static sw_status_t draw_figure(sw_ctx_t *ctx, const sensor_bound_t *sb, double info_mix, const double *info_v,
                               double sigma_m, double preset_noise, double v_lo, double v_hi,
                               const char *dir) {
  sw_chart_t *c = NULL;
  sw_status_t st = sw_chart_create(ctx, 2, NULL, 9, &c);
  char buf[256], path[512];
  double noise[N_NOISE], y[N_NOISE], vx[N_V], vy[N_V];
  for (size_t i = 0; i < N_NOISE; i++)
    noise[i] = 0.05 * pow(20.0, (double)i / (N_NOISE - 1)); /* 0.05 ... 1 µε */
  for (size_t i = 0; i < N_V; i++)
    vx[i] = speed_of(i);
  if (st == SW_OK)
    st = sw_chart_title_set(ctx, c,
                            "Cramér–Rao bound of the degradation degree from the period's strain mode "
                            "(<i>α</i> = 20 %, reference S16)");
  sw_axes_t *a0 = st == SW_OK ? sw_chart_axes(c, 0) : NULL, *a1 = st == SW_OK ? sw_chart_axes(c, 1) : NULL;
  if (st == SW_OK) {
    sw_axes_scale_set(a0, SW_AXIS_X, SW_SCALE_LOG);
    sw_axes_scale_set(a0, SW_AXIS_Y, SW_SCALE_LOG);
  }
  static const size_t colour_n[N_N] = {5, 1, 3}; /* blue, orange, green */
  for (size_t k = 0; st == SW_OK && k < N_N; k++) {
    for (size_t i = 0; i < N_NOISE; i++)
      y[i] = sigma_alpha(&sb[0], info_mix, n_periods[k], noise[i], sigma_m);
    snprintf(buf, sizeof buf, "S05 (%.1f m), <i>N</i> = %zu", sb[0].x_m, n_periods[k]);
    st = add_line(ctx, a0, noise, y, N_NOISE, colour_n[k], SW_DASH_SOLID, SW_MARKER_NONE, buf);
  }
  for (size_t j = 1; st == SW_OK && j < N_SENSORS; j++) {
    for (size_t i = 0; i < N_NOISE; i++)
      y[i] = sigma_alpha(&sb[j], info_mix, n_periods[0], noise[i], sigma_m);
    snprintf(buf, sizeof buf, "%s (%.1f m), <i>N</i> = %zu", sensor_id[j], sb[j].x_m, n_periods[0]);
    st = add_line(ctx, a0, noise, y, N_NOISE, 5, j == 1 ? SW_DASH_DOTTED : SW_DASH_DASHED, SW_MARKER_NONE,
                  buf);
  }
  sw_style_t goal = sw_style_line(0), pre = sw_style_line(0);
  goal.line_width_pt = 1.0, goal.dash = SW_DASH_DASHED;
  pre.line_width_pt = 0.8, pre.dash = SW_DASH_DOTTED;
  double gray[3] = {0.5, 0.5, 0.5};
  memcpy(pre.rgb, gray, sizeof gray);
  if (st == SW_OK)
    st = sw_axes_refline_add(ctx, a0, SW_AXIS_Y, GOAL_SIGMA, &goal, "4.3: ±7 points in 9 of 10 (goal)");
  if (st == SW_OK) {
    snprintf(buf, sizeof buf, "preset noise %.1f µε", preset_noise);
    st = sw_axes_refline_add(ctx, a0, SW_AXIS_X, preset_noise, &pre, buf);
  }
  if (st == SW_OK) st = sw_axes_limits_set(ctx, a0, SW_AXIS_X, 0.05, 1.0);
  if (st == SW_OK) st = sw_axes_limits_set(ctx, a0, SW_AXIS_Y, 0.5, 50);
  double s_goal = noise_for(&sb[0], info_mix, n_periods[0], sigma_m, GOAL_SIGMA);
  if (st == SW_OK && s_goal > 0.05) {
    double black[3] = {0, 0, 0};
    snprintf(buf, sizeof buf, "S05, <i>N</i> = %zu: the goal up to <i>σ</i> = %.2f µε", n_periods[0], s_goal);
    st = sw_axes_annotate(ctx, a0, s_goal, GOAL_SIGMA, 25, -118, buf, black);
  }
  if (st == SW_OK) {
    snprintf(
        buf, sizeof buf,
        "White noise <i>σ</i> per sample (µε); traffic %.0f–%.0f m/s, CRH2 and CRH380A as the preset mixes "
        "them",
        v_lo, v_hi);
    st = sw_axes_label_set(ctx, a0, SW_AXIS_X, buf);
  }
  if (st == SW_OK) st = sw_axes_label_set(ctx, a0, SW_AXIS_Y, "Bound on <i>σ</i><sub>α</sub> (points)");
  if (st == SW_OK) sw_axes_legend_set(a0, SW_LEGEND_UPPER_LEFT);

  /* panel 2: against speed */
  double band[3];
  sw_palette_okabe_ito(2, band);
  if (st == SW_OK) st = sw_axes_xspan_add(ctx, a1, v_lo, v_hi, band, 0.18, "the preset's traffic");
  sw_axes_scale_set(a1, SW_AXIS_Y, SW_SCALE_LOG);
  static const double lv[2] = {0.5, 0.1};
  for (size_t q = 0; st == SW_OK && q < 2; q++)
    for (size_t j = 0; st == SW_OK && j < N_SENSORS; j += 2) {
      for (size_t i = 0; i < N_V; i++)
        vy[i] = sigma_alpha(&sb[j], info_v[i], n_periods[0], lv[q], sigma_m);
      snprintf(buf, sizeof buf, "%s, <i>σ</i> = %.1f µε", sensor_id[j], lv[q]);
      st = add_line(ctx, a1, vx, vy, N_V, q == 0 ? 6 : 5, j == 0 ? SW_DASH_SOLID : SW_DASH_DASHED,
                    j == 0 ? SW_MARKER_CIRCLE : SW_MARKER_SQUARE, buf);
    }
  if (st == SW_OK) st = sw_axes_refline_add(ctx, a1, SW_AXIS_Y, GOAL_SIGMA, &goal, "4.3 (goal)");
  if (st == SW_OK) st = sw_axes_limits_set(ctx, a1, SW_AXIS_X, V_MIN, speed_of(N_V - 1));
  if (st == SW_OK) st = sw_axes_limits_set(ctx, a1, SW_AXIS_Y, 0.5, 100);
  if (st == SW_OK)
    st = sw_axes_label_set(ctx, a1, SW_AXIS_X,
                           "Speed <i>v</i> (m/s), every passage of the period at it (<i>N</i> = 30, CRH2 and "
                           "CRH380A mixed)");
  if (st == SW_OK) st = sw_axes_label_set(ctx, a1, SW_AXIS_Y, "Bound on <i>σ</i><sub>α</sub> (points)");
  if (st == SW_OK) sw_axes_legend_set(a1, SW_LEGEND_UPPER_LEFT);
  if (st == SW_OK) {
    snprintf(path, sizeof path, "%s/beta-bound.png", dir);
    st = sw_chart_write_png(ctx, c, path, 1200, 1350, 150);
    if (st == SW_OK) printf("\nfigure: %s\n", path);
  }
  if (st == SW_OK) {
    snprintf(path, sizeof path, "%s/beta-bound.pdf", dir);
    st = sw_chart_write_pdf(ctx, c, path, 576, 648);
    if (st == SW_OK) printf("figure: %s\n", path);
  }
  sw_chart_destroy(c);
  return st;
}

/* The healthy model's first strain mode ratio and the calibrated β(α) of each sensor
 * of sensor_id into sb; the reference's position into *xb. false (a message on
 * stderr or in ctx) when a sensor has no curve or is not in the model. */
static bool sensor_bounds(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_span_model_t *sp, unsigned span,
                          sw_span_calibration_t *cal, sensor_bound_t *sb, double *xb) {
  double L = sp->span_m, phib = NAN;
  *xb = NAN;
  for (size_t k = 0; k < sp->n_sensors; k++)
    if (!strcmp(sp->sensors[k]->id, REF_ID))
      *xb = sp->sensors[k]->x_m, phib = sp->mode_strain[k * sp->n_modes];
  if (sw_calibrate_degrees(ctx, cfg, span, &cfg->assessment.calibration, 2, NULL, NULL, cal) != SW_OK)
    return false;
  for (size_t j = 0; j < N_SENSORS; j++) {
    sensor_bound_t *s = &sb[j];
    memset(s, 0, sizeof *s);
    s->x_m = s->r_model = NAN;
    for (size_t k = 0; k < sp->n_sensors; k++)
      if (!strcmp(sp->sensors[k]->id, sensor_id[j]))
        s->x_m = sp->sensors[k]->x_m, s->r_model = sp->mode_strain[k * sp->n_modes] / phib;
    s->r_sine = sin(SW_PI * s->x_m / L) / sin(SW_PI * *xb / L);
    const sw_degree_curve_t *c = sw_span_calibration_curve(cal, sensor_id[j]);
    if (!c || !isfinite(s->r_model)) {
      fprintf(stderr, "bench_beta_bound: no calibration or model entry for %s\n", sensor_id[j]);
      return false;
    }
    s->fit = c->beta_fit;
    snprintf(s->reference, sizeof s->reference, "%s", c->reference);
    s->beta = sw_beta_eval(&s->fit, ALPHA_PCT);
    s->dbeta = s->fit.c[1] + 2 * s->fit.c[2] * ALPHA_PCT;
    s->r_h = s->r_model;
    s->r_d = s->r_h * (1 + s->beta / 100);
  }
  return true;
}

/* SEEDS passages per train and speed into rec, each pair on its own day. */
static sw_status_t simulate_passages(sw_ctx_t *ctx, const char *rec, double noise_ue) {
  for (size_t t = 0; t < N_TRAINS; t++)
    for (size_t i = 0; i < N_V; i++) {
      size_t k = t * N_V + i;
      char period[48], dir[192];
      snprintf(period, sizeof period, "2026-%02zu-%02zu", 1 + k / 28, 1 + k % 28);
      snprintf(dir, sizeof dir, "%s/%s", rec, period);
      sw_simulate_options_t so;
      sw_simulate_options_init(&so);
      so.out_dir = dir;
      so.period = period;
      so.passages = SEEDS;
      so.seed = 101 + k;
      so.train = train_name[t];
      so.speed_mps = speed_of(i);
      so.noise_ue = noise_ue;
      so.jobs = 2;
      sw_status_t st = sw_pipeline_simulate(ctx, &so);
      if (st) return st;
    }
  return SW_OK;
}

/* What ingest turned away, and why (the reasons shortened to their first clause). */
static sw_status_t print_rejections(sw_ctx_t *ctx, sw_archive_t *a, unsigned span) {
  static const char *const months[] = {"2026-01", "2026-02"};
  for (size_t m = 0; m < 2; m++) {
    char **rp = NULL, **why = NULL;
    size_t nr = 0;
    sw_status_t st = sw_archive_get_rejections(ctx, a, span, months[m], &rp, &why, &nr);
    if (st) return st;
    for (size_t k = 0; k < nr; k++) {
      const char *base = strrchr(rp[k], '/'), *r = strstr(why[k], ": ");
      r = r ? r + 2 : why[k];
      const char *semi = strchr(r, ';');
      int len = semi ? (int)(semi - r) : (int)strlen(r);
      printf("rejected at ingest: %s: %.*s; ...\n", base ? base + 1 : rp[k], len, r);
    }
    sw_archive_free_strings(rp, nr);
    sw_archive_free_strings(why, nr);
  }
  return SW_OK;
}

/* Each passage's information per unit 1/σ², R_b² E_p, gathered per train and speed,
 * with the passages' measured ratios and the ranges of f1 and damping. */
typedef struct information {
  double sum[N_TRAINS][N_V], sum2[N_TRAINS][N_V];
  size_t cnt[N_TRAINS][N_V], n_used, n_weak, n_bad;
  double f1_lo, f1_hi, z_lo, z_hi;
  double info[N_TRAINS][N_V], info_v[N_V], info_mix; /* means: per train, mixed, over the traffic */
  double share[N_TRAINS];
} information_t;

static void measure_information(const sw_passage_features_t *const *ps, size_t np, double rate, double free_s,
                                sensor_bound_t *sb, information_t *in) {
  double rsum[N_SENSORS] = {0};
  size_t rcnt[N_SENSORS] = {0};
  memset(in, 0, sizeof *in);
  in->f1_lo = in->z_lo = INFINITY, in->f1_hi = in->z_hi = -INFINITY;
  for (size_t q = 0; q < np; q++) {
    const sw_passage_features_t *p = ps[q];
    int t = !strcmp(p->declared_train, train_name[0])   ? 0
            : !strcmp(p->declared_train, train_name[1]) ? 1
                                                        : -1;
    long i = lround((p->declared_speed_mps - V_MIN) / V_STEP);
    int b = find_sensor(p, REF_ID);
    double Rb = modulus(p, b);
    double E = sw_free_energy(p->f1_hz, p->damping_ratio, rate, free_s);
    if (t < 0 || i < 0 || i >= N_V || !isfinite(Rb) || !(E > 0)) {
      printf("no usable decay at %s: %s (%s at %.1f m/s)%s%s\n", REF_ID, p->passage, p->declared_train,
             p->declared_speed_mps, b >= 0 && p->sensor[b].faulty ? ": the sensor left out, " : "",
             b >= 0 && p->sensor[b].faulty ? p->sensor[b].fault : "");
      in->n_bad++;
      continue;
    }
    if (p->free_weak) in->n_weak++;
    double I = Rb * Rb * E;
    in->sum[t][i] += I;
    in->sum2[t][i] += I * I;
    in->cnt[t][i]++;
    in->n_used++;
    in->f1_lo = fmin(in->f1_lo, p->f1_hz), in->f1_hi = fmax(in->f1_hi, p->f1_hz);
    in->z_lo = fmin(in->z_lo, p->damping_ratio), in->z_hi = fmax(in->z_hi, p->damping_ratio);
    for (size_t j = 0; j < N_SENSORS; j++) {
      double r = modulus(p, find_sensor(p, sensor_id[j])) / Rb;
      if (isfinite(r)) rsum[j] += r, rcnt[j]++;
    }
  }
  for (size_t j = 0; j < N_SENSORS; j++)
    sb[j].r_meas = rcnt[j] ? rsum[j] / (double)rcnt[j] : NAN;
}

/* The means per train and speed, mixed by the configuration's train shares, and
 * their mean over the traffic's speeds. */
static void mix_information(const sw_config_t *cfg, information_t *in) {
  double share_sum = 0;
  for (size_t t = 0; t < N_TRAINS; t++) {
    for (unsigned k = 0; k < cfg->traffic.trains_count; k++)
      if (!strcmp(cfg->traffic.trains[k].name, train_name[t])) in->share[t] = cfg->traffic.trains[k].share;
    share_sum += in->share[t];
  }
  for (size_t t = 0; t < N_TRAINS; t++)
    in->share[t] = share_sum > 0 ? in->share[t] / share_sum : 0.5;
  double v_lo = cfg->traffic.speed_min_mps, v_hi = cfg->traffic.speed_max_mps, mix = 0;
  size_t n_mix = 0;
  for (size_t i = 0; i < N_V; i++) {
    in->info_v[i] = 0;
    for (size_t t = 0; t < N_TRAINS; t++) {
      in->info[t][i] = in->cnt[t][i] ? in->sum[t][i] / (double)in->cnt[t][i] : NAN;
      in->info_v[i] += in->share[t] * in->info[t][i];
    }
    if (speed_of(i) >= v_lo && speed_of(i) <= v_hi && isfinite(in->info_v[i])) mix += in->info_v[i], n_mix++;
  }
  in->info_mix = n_mix ? mix / (double)n_mix : NAN;
}

/* The tables: the set-up, the sensors, the information (0), σα against noise (A),
 * against speed (B) and the noise limit (C). */
static void print_tables(const sw_config_t *cfg, const sw_span_model_t *sp, double xb,
                         const sensor_bound_t *sb, const information_t *in, double sim_noise,
                         size_t n_ingested, double rate, const sw_feature_options_t *fo) {
  double sigma_m = cfg->assessment.calibration.model_sigma_pct;
  double v_lo = cfg->traffic.speed_min_mps, v_hi = cfg->traffic.speed_max_mps;
  printf("The β bound on the built-in bridge (span %u, reference %s at %.2f m of L = %.2f m)\n", sp->number,
         REF_ID, xb, sp->span_m);
  printf("passages: %zu simulated with noise %g µε (irregularity and loads as configured), %zu ingested, "
         "%zu used, %zu flagged weak, %zu without a usable decay\n",
         (size_t)(N_TRAINS * N_V * SEEDS), sim_noise, n_ingested, in->n_used, in->n_weak, in->n_bad);
  printf(
      "record rate %.0f Hz, free-vibration segment %.1f s after t_leave + %.1f s; passages' f1 %.3f-%.3f Hz, "
      "damping %.2f-%.2f %%\n",
      rate, fo->free_s, fo->free_skip_s, in->f1_lo, in->f1_hi, 100 * in->z_lo, 100 * in->z_hi);
  printf("traffic mix: %s %.2f, %s %.2f; σm = %.2f points; α = %.0f %%\n\n", train_name[0], in->share[0],
         train_name[1], in->share[1], sigma_m, ALPHA_PCT);

  printf(
      "sensor  x (m)  r model  r sine  r passages  calibrated β(α) (reference)        β(20)  β'(20)  r_d\n");
  for (size_t j = 0; j < N_SENSORS; j++) {
    const sensor_bound_t *s = &sb[j];
    printf("%-6s %6.2f  %7.4f  %6.4f  %10.4f  %.3f + %.4f α + %.5f α² (%s)  %6.2f  %6.3f  %.4f\n",
           sensor_id[j], s->x_m, s->r_model, s->r_sine, s->r_meas, s->fit.c[0], s->fit.c[1], s->fit.c[2],
           s->reference, s->beta, s->dbeta, s->r_d);
  }

  printf("\nTable 0: information per passage at %s, I = R_b² E_p (per unit 1/σ², σ in µε), mean ± SD of %d\n",
         REF_ID, SEEDS);
  printf("v (m/s)   CRH2              CRH380A           mix\n");
  for (size_t i = 0; i < N_V; i++) {
    printf("%6.1f", speed_of(i));
    for (size_t t = 0; t < N_TRAINS; t++) {
      double m = in->info[t][i], sd = NAN;
      if (in->cnt[t][i] > 1)
        sd = sqrt(fmax(0, (in->sum2[t][i] - (double)in->cnt[t][i] * m * m) / (double)(in->cnt[t][i] - 1)));
      printf("   %8.1f ± %6.1f", m, sd);
    }
    printf("   %8.1f%s\n", in->info_v[i], speed_of(i) >= v_lo && speed_of(i) <= v_hi ? "  *" : "");
  }
  printf("mean over the traffic's speeds (*, %.0f-%.0f m/s), mixed: Ī = %.1f per passage\n", v_lo, v_hi,
         in->info_mix);

  static const double noise_tab[] = {0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0};
  size_t n_tab = sizeof noise_tab / sizeof noise_tab[0];
  printf("\nTable A: bound on σα (points) at α = %.0f %% against noise σ, N passages in baseline and period, "
         "traffic %.0f-%.0f m/s\n",
         ALPHA_PCT, v_lo, v_hi);
  printf("σ (µε) ");
  for (size_t k = 0; k < N_N; k++)
    for (size_t j = 0; j < N_SENSORS; j++)
      printf(" %s/%-4zu", sensor_id[j], n_periods[k]);
  printf("\n");
  for (size_t r = 0; r < n_tab; r++) {
    printf("%6.2f ", noise_tab[r]);
    for (size_t k = 0; k < N_N; k++)
      for (size_t j = 0; j < N_SENSORS; j++)
        printf(" %8.2f", sigma_alpha(&sb[j], in->info_mix, n_periods[k], noise_tab[r], sigma_m));
    printf("\n");
  }
  printf("(the floor σm/β' with no noise: ");
  for (size_t j = 0; j < N_SENSORS; j++)
    printf("%s %.2f%s", sensor_id[j], sigma_m / sb[j].dbeta, j + 1 < N_SENSORS ? ", " : " points)\n");

  printf("\nTable B: bound on σα (points) at α = %.0f %% against speed, one-speed traffic, N = %zu\n",
         ALPHA_PCT, n_periods[0]);
  printf("v (m/s)  σ = 0.5: S05    S17    S23   σ = 0.1: S05    S17    S23   S05/CRH2 S05/CRH380A (0.5)\n");
  for (size_t i = 0; i < N_V; i++) {
    printf("%6.1f        ", speed_of(i));
    for (size_t j = 0; j < N_SENSORS; j++)
      printf(" %6.2f", sigma_alpha(&sb[j], in->info_v[i], n_periods[0], 0.5, sigma_m));
    printf("          ");
    for (size_t j = 0; j < N_SENSORS; j++)
      printf(" %6.2f", sigma_alpha(&sb[j], in->info_v[i], n_periods[0], 0.1, sigma_m));
    printf("   %8.2f %8.2f\n", sigma_alpha(&sb[0], in->info[0][i], n_periods[0], 0.5, sigma_m),
           sigma_alpha(&sb[0], in->info[1][i], n_periods[0], 0.5, sigma_m));
  }

  printf(
      "\nTable C: the highest noise σ (µε) at which the bound gives σα <= %.1f points (α within 7 points in "
      "9 of 10), traffic %.0f-%.0f m/s\n",
      GOAL_SIGMA, v_lo, v_hi);
  printf("N     ");
  for (size_t j = 0; j < N_SENSORS; j++)
    printf("  %s ", sensor_id[j]);
  printf("\n");
  for (size_t k = 0; k < N_N; k++) {
    printf("%-5zu", n_periods[k]);
    for (size_t j = 0; j < N_SENSORS; j++)
      printf(" %6.3f", noise_for(&sb[j], in->info_mix, n_periods[k], sigma_m, GOAL_SIGMA));
    printf("\n");
  }
  printf("=> S05, N = %zu: σα <= %.1f points up to σ = %.3f µε (the preset's noise is %.2f µε)\n",
         n_periods[0], GOAL_SIGMA, noise_for(&sb[0], in->info_mix, n_periods[0], sigma_m, GOAL_SIGMA),
         cfg->records.noise_ue);
}

int main(int argc, char **argv) {
  const char *out_dir = argc > 1 ? argv[1] : "/tmp";
  /* the simulated records' noise: 0 (noise-free), or a second argument for a check */
  double sim_noise = argc > 2 ? atof(argv[2]) : 0.0;
  char root[64] = "/tmp/sw-bench-bound-XXXXXX", rec[128], arch[128];
  if (!mkdtemp(root)) {
    perror("mkdtemp");
    return 1;
  }
  snprintf(rec, sizeof rec, "%s/rec", root);
  snprintf(arch, sizeof arch, "%s/a.db", root);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_config_t *cfg = NULL;
  sw_bridge_model_t *model = NULL;
  sw_archive_t *a = NULL;
  sw_passage_features_t **ps = NULL;
  size_t np = 0;
  sw_span_calibration_t cal = {0};
  static information_t in;
  int rc = 1;
  double t0 = sw_clock_s();
  if (sw_pipeline_load_config(&ctx, NULL, &cfg) != SW_OK) goto done;
  const unsigned span = 2;
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  if (sw_bridge_model_create(&ctx, cfg, NULL, 0, &model) != SW_OK) goto done;
  const sw_span_model_t *sp = &model->spans[span - 1];
  sensor_bound_t sb[N_SENSORS];
  double xb;
  if (!sensor_bounds(&ctx, cfg, sp, span, &cal, sb, &xb)) goto done;

  if (simulate_passages(&ctx, rec, sim_noise) != SW_OK) goto done;
  sw_ingest_stats_t stats;
  if (bench_ingest_dir(&ctx, cfg, rec, arch, &stats) != SW_OK) goto done;
  printf("ingest: %zu files, %zu ingested, %zu duplicates, %zu rejected, %zu skipped\n", stats.files,
         stats.ingested, stats.duplicates, stats.rejected, stats.skipped);
  if (sw_archive_open(&ctx, arch, &a) != SW_OK ||
      sw_archive_get_passages(&ctx, a, span, NULL, &ps, &np) != SW_OK ||
      print_rejections(&ctx, a, span) != SW_OK)
    goto done;

  measure_information((const sw_passage_features_t *const *)ps, np, cfg->records.rate_hz, fo.free_s, sb, &in);
  mix_information(cfg, &in);
  print_tables(cfg, sp, xb, sb, &in, sim_noise, (size_t)stats.ingested, cfg->records.rate_hz, &fo);
  if (draw_figure(&ctx, sb, in.info_mix, in.info_v, cfg->assessment.calibration.model_sigma_pct,
                  cfg->records.noise_ue, cfg->traffic.speed_min_mps, cfg->traffic.speed_max_mps,
                  out_dir) != SW_OK)
    goto done;
  rc = 0;
done:
  if (rc)
    fprintf(stderr, "bench_beta_bound: %s\n", ctx.msg);
  else
    fprintf(stderr, "bench_beta_bound: %.1f s\n", sw_clock_s() - t0);
  sw_archive_free_passages(ps, np);
  sw_archive_close(a);
  sw_span_calibration_free(&cal);
  sw_bridge_model_destroy(model);
  sw_config_destroy(cfg);
  sw_remove_tree(root);
  return rc;
}
