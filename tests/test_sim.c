/* Simulator against closed forms: Fryba's moving force, the quasi-static influence
 * line, energy conservation of the integrator, irregularity statistics and the
 * free-vibration frequency of a simulated passage. */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_config.h"
#include "sw_model.h"
#include "sw_sim.h"

static sw_ctx_t ctx;

/* A uniform 30 m span (no overhang) with one sensor at mid-span on the soffit and a
 * single moving force P; EI and μ give f1 = 4.0 Hz-ish. */
static const char *uniform_yaml(double damping) {
  static char buf[4096];
  snprintf(buf, sizeof buf,
           "bridge:\n"
           "  name: test-beam\n"
           "  section:\n"
           "    plates:\n"
           "      - {name: slab, role: bottom, width_m: 2.0, thickness_m: 2.0, z_m: 1.0, E_Pa: 3.0e10}\n"
           "    mass_kg_m: 20000\n"
           "    damping_ratio: %g\n"
           "  spans:\n"
           "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding}}\n"
           "sensors:\n"
           "  - {id: MID, span: 1, x_m: 15.0, fibre: bottom, gauge_m: 0.02}\n"
           "mesh: {max_element_m: 0.25, modes: 20}\n"
           "trains:\n"
           "  - name: force\n"
           "    cars:\n"
           "      - {length_m: 1, axles_m: [0.5], axle_loads_N: [100000]}\n",
           damping);
  return buf;
}

/* Fryba (1999) moving force on a simply supported beam, undamped, modal series. */
static void fryba(double P, double L, double EI, double mu, double v, double x, double t, double yb,
                  double *w, double *eps) {
  double w1 = SW_PI * SW_PI / (L * L) * sqrt(EI / mu), om = SW_PI * v / L, a = om / w1;
  double w0 = 2 * P * L * L * L / (pow(SW_PI, 4) * EI);
  *w = 0;
  *eps = 0;
  for (int j = 1; j <= 400; j++) {
    double jj = j;
    double f = (sin(jj * om * t) - (a / jj) * sin(jj * jj * w1 * t)) / (jj * jj * (jj * jj - a * a));
    *w += w0 * sin(jj * SW_PI * x / L) * f;
    /* ε = -y_b w'' (w downward): w'' brings (jπ/L)² with a minus sign */
    *eps += yb * w0 * pow(jj * SW_PI / L, 2) * sin(jj * SW_PI * x / L) * f;
  }
}

/* Damped modal response to a moving force, written independently: each mode of the
 * continuous beam, Ÿ + 2ζωẎ + ω²Y = (2P/μL) sin(Ωt), from rest, solved in closed
 * form (particular solution plus the homogeneous one that zeroes Y and Ẏ at 0). */
static void damped_series(double P, double L, double EI, double mu, double zeta, double v, double x, double t,
                          double yb, double *w, double *eps) {
  *w = 0;
  *eps = 0;
  for (int j = 1; j <= 400; j++) {
    double jj = j, wn = jj * jj * SW_PI * SW_PI / (L * L) * sqrt(EI / mu), Om = jj * SW_PI * v / L;
    double F = 2 * P / (mu * L);
    double den = (wn * wn - Om * Om) * (wn * wn - Om * Om) + 4 * zeta * zeta * wn * wn * Om * Om;
    double A = F * (wn * wn - Om * Om) / den, B = -F * 2 * zeta * wn * Om / den; /* Y_p = A sin + B cos */
    double wd = wn * sqrt(1 - zeta * zeta);
    double C = -B, Dd = (-(A * Om) + zeta * wn * C) / wd; /* Y_h = e^{-ζωt}(C cos wd t + D sin wd t) */
    double Y = A * sin(Om * t) + B * cos(Om * t) + exp(-zeta * wn * t) * (C * cos(wd * t) + Dd * sin(wd * t));
    *w += sin(jj * SW_PI * x / L) * Y;
    *eps += yb * pow(jj * SW_PI / L, 2) * sin(jj * SW_PI * x / L) * Y;
  }
}

static void test_moving_force(double alpha, double zeta) {
  sw_config_t *cfg = NULL;
  const char *y = uniform_yaml(zeta);
  CHECK(sw_config_load_string(&ctx, y, strlen(y), "test", &cfg) == SW_OK);
  if (!cfg) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  sw_bridge_model_t *m = NULL;
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  sw_train_model_t *t = NULL;
  CHECK(sw_train_create(&ctx, cfg, NULL, "force", SW_LOAD_NORMAL, &t) == SW_OK);
  const double L = 30, EI = 3.0e10 * 2.0 * 8.0 / 12.0, mu = 20000, yb = 1.0, P = 1e5;
  double f1 = SW_PI / (2 * L * L) * sqrt(EI / mu);
  double v = alpha * 2 * f1 * L;
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  o.rate_hz = 1000;
  o.trigger_distance_m = 1.0;
  o.approach_m = 0.5;
  o.window_s = 1.0 / 1000 + (L / v) * 2.5;
  o.dyn_max_hz = 200;
  o.damping_scale = 1.0;
  o.spread_half_m = 0; /* Fryba's force acts on the bare beam: no rail spreading */
  sw_sim_t *s = NULL;
  CHECK(sw_sim_create(&ctx, m, &o, 8, &s) == SW_OK);
  const sw_sim_output_t *out = NULL;
  CHECK(sw_sim_run(s, t, v, 1, NULL, &out) == SW_OK);
  if (!out) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  double t_in = o.trigger_distance_m / v;
  double peak_w = 0, peak_e = 0, err_w = 0, err_e = 0;
  for (size_t k = 0; k < out->n_samples; k++) {
    double tt = (double)k / o.rate_hz - t_in;
    if (tt < 0 || tt > L / v) continue;
    double wr, er;
    if (zeta == 0)
      fryba(P, L, EI, mu, v, L / 2, tt, yb, &wr, &er);
    else
      damped_series(P, L, EI, mu, zeta, v, L / 2, tt, yb, &wr, &er);
    peak_w = fmax(peak_w, fabs(wr));
    peak_e = fmax(peak_e, fabs(er));
    err_w = fmax(err_w, fabs(out->defl_mid_m[k] - wr));
    err_e = fmax(err_e, fabs(out->strain[k] - er));
  }
  /* 1 % of the peak (issue 3): the FE (0.25 m elements, modes + static correction)
   * and Newmark at 1 ms are far inside that; the 0.02 m gauge averages the strain
   * kink under the force over 0.1 % of the span */
  printf(
      "moving force alpha %.3f zeta %.3f: deflection err %.3g of peak %.3g mm, strain err %.3g of %.3g ue\n",
      alpha, zeta, err_w, peak_w * 1e3, err_e, peak_e * 1e6);
  CHECK(err_w <= 0.01 * peak_w);
  CHECK(err_e <= 0.01 * peak_e);
  if (zeta == 0) {
    /* free vibration after the force leaves: first-mode amplitude
     * w0 · 2α/(1 − α²) · |cos(π/2α)| (Fryba); measure over the rest of the window */
    double w0 = 2 * P * L * L * L / (pow(SW_PI, 4) * EI);
    double want = w0 * 2 * alpha / (1 - alpha * alpha) * fabs(cos(SW_PI / (2 * alpha)));
    double amp = 0;
    for (size_t k = 0; k < out->n_samples; k++) {
      double tt = (double)k / o.rate_hz - t_in;
      if (tt > L / v + 0.01) amp = fmax(amp, fabs(out->defl_mid_m[k]));
    }
    printf("  free vibration amplitude %.4g mm, closed form %.4g mm (w0 %.4g mm)\n", amp * 1e3, want * 1e3,
           w0 * 1e3);
    /* higher modes add a little after exit: 2 % of w0 absolute */
    CHECK_ABS(amp, want, 0.02 * w0);
  }
  sw_sim_destroy(s);
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* CRH2 creeping at 1 m/s over the preset: strain equals the static influence line
 * M(x_s; a) y_b / EI summed over the axles (statically determinate span). */
static void test_quasi_static(void) {
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  sw_train_library_t *lib = NULL;
  CHECK(sw_train_library_load(&ctx, &lib) == SW_OK);
  if (!cfg || !lib) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  sw_bridge_model_t *m = NULL;
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  sw_train_model_t *t = NULL;
  CHECK(sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t) == SW_OK);
  const double v = 1.0;
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  o.rate_hz = 20;
  o.dt_s = 0.01;
  o.trigger_distance_m = 40.0;
  o.approach_m = 30.0;
  o.window_s = (40.0 + m->line_length_m + t->length_m + 5) / v;
  sw_sim_t *s = NULL;
  CHECK(sw_sim_create(&ctx, m, &o, t->n_axles, &s) == SW_OK);
  const sw_sim_output_t *out = NULL;
  CHECK(sw_sim_run(s, t, v, 1, NULL, &out) == SW_OK);
  if (!out) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  const sw_span_model_t *sp = &m->spans[1];
  double EI = sp->healthy.EI_Nm2, yb = sp->healthy.bottom_fibre_m, L = sp->span_m;
  double girder0 = m->spans[0].length_m + cfg->bridge.joint_gap_m;
  sw_track_element_t tr;
  sw_track_crts3(100e3, false, &tr);
  const double d = tr.spread_half_m;
  double worst = 0, peak_all = 0;
  for (size_t j = 0; j < sp->n_sensors; j++) {
    double xs = sp->sensors[j]->x_m, peak = 0, err = 0;
    for (size_t k = 0; k < out->n_samples; k++) {
      double want = 0;
      for (size_t a = 0; a < t->n_axles; a++) {
        double x = out->first_axle_s_m[k] - t->axle_m[a] - girder0 - sp->overhang_start_m;
        /* the rails hand a wheel's load to a girder end over ±d (share rising
         * linearly from 0 at d beyond the end to 1 at d inside), acting at the end */
        double e0 = -sp->overhang_start_m, e1 = L + sp->overhang_end_m;
        double share = fmin(1.0, (x - e0 + d) / (2 * d)) * fmin(1.0, (e1 + d - x) / (2 * d));
        if (share <= 0) continue;
        x = fmin(fmax(x, e0), e1);
        /* moment from a load at x on a simply supported span with overhangs,
         * averaged over the sensor's gauge as the gauge averages strain (the moment
         * has a kink under the load: the midpoint rule over np pieces is exact to
         * P·g/(8·np²); in reduced mode (check.h) 40 pieces, whose P·g/12800 is still
         * 1e-6 of the moment P·L/4 against the 0.5 % checked, and a tenth of the
         * test's time) */
        const int np = check_reduced() ? 40 : 400;
        double g = sp->sensors[j]->gauge_m, M = 0;
        for (int q = 0; q < np; q++) {
          double xq = xs - g / 2 + g * (q + 0.5) / np;
          M += (x <= xq ? x * (L - xq) / L : xq * (L - x) / L) / np;
        }
        want += share * t->axle_load_N[a] * M * yb / EI;
      }
      peak = fmax(peak, fabs(want));
      err = fmax(err, fabs(out->strain[k * out->n_sensors + sp->sensors[j]->index] - want));
    }
    worst = fmax(worst, err / peak);
    peak_all = fmax(peak_all, peak);
    if (err > 0.005 * peak)
      printf("  sensor %s x %.2f: err %.3g ue of peak %.3g ue\n", sp->sensors[j]->id, xs, err * 1e6,
             peak * 1e6);
    CHECK(err <= 0.005 * peak);
  }
  printf("quasi-static CRH2 at 1 m/s: worst sensor error %.3g %% of its peak (mid-span peak %.3g ue)\n",
         100 * worst, peak_all * 1e6);
  /* energy conservation of the undamped integrator, 10^4 steps, train on span 2 */
  double e0 = 0, e1 = 0;
  CHECK(sw_sim_energy_check(s, t, girder0 + 20.0, 10000, 7, &e0, &e1) == SW_OK);
  printf("energy: %.12g J -> %.12g J (rel %.3g)\n", e0, e1, fabs(e1 - e0) / fabs(e0));
  CHECK(fabs(e1 - e0) <= 1e-9 * fabs(e0));
  sw_sim_destroy(s);
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
}

/* Sample RMS of a long profile against √∫S over the band (numerical integral on a
 * log grid, written here). */
static void test_profiles(void) {
  const sw_spectrum_t sp[3] = {SW_SPECTRUM_TBT3352, SW_SPECTRUM_GERMAN_LOW, SW_SPECTRUM_GERMAN_HIGH};
  for (int i = 0; i < 3; i++) {
    /* reduced mode (check.h): the same and another seed of the first spectrum only */
    int repeat = !check_reduced() || i == 0;
    sw_profile_t *p = NULL;
    CHECK(sw_profile_create(&ctx, sp[i], 2.0, 80.0, 0.0, 20000.0, 0.1, 11, &p) == SW_OK);
    if (!p) continue;
    double ss = 0;
    for (size_t k = 0; k < p->n; k++)
      ss += p->r_m[k] * p->r_m[k];
    double rms = sqrt(ss / (double)p->n);
    double I = 0, a = log(1.0 / 80), b = log(1.0 / 2.0);
    const int N = 100000;
    for (int k = 0; k < N; k++) {
      double n = exp(a + (k + 0.5) * (b - a) / N);
      I += sw_irregularity_psd(sp[i], n) * n * (b - a) / N;
    }
    printf("profile %d: rms %.4g mm, sqrt(int S) %.4g mm\n", i, rms * 1e3, sqrt(I) * 1e3);
    CHECK_REL(rms, sqrt(I), 0.05);
    sw_profile_t *q = NULL, *u = NULL;
    if (!repeat) {
      sw_profile_destroy(p);
      continue;
    }
    CHECK(sw_profile_create(&ctx, sp[i], 2.0, 80.0, 0.0, 20000.0, 0.1, 11, &q) == SW_OK);
    CHECK(sw_profile_create(&ctx, sp[i], 2.0, 80.0, 0.0, 20000.0, 0.1, 12, &u) == SW_OK);
    if (q && u) {
      CHECK(memcmp(p->r_m, q->r_m, p->n * sizeof(double)) == 0);
      CHECK(memcmp(p->r_m, u->r_m, p->n * sizeof(double)) != 0);
    }
    sw_profile_destroy(q);
    sw_profile_destroy(u);
    sw_profile_destroy(p);
  }
  /* the paper's published values: TB/T 3352 about 0.5 mm, German low about 2.1 mm
   * RMS over 2–80 m (TB/T 3352-2014; the German spectrum of the same literature) */
  double I = 0, a = log(1.0 / 80), b = log(1.0 / 2.0);
  for (int k = 0; k < 20000; k++) {
    double n = exp(a + (k + 0.5) * (b - a) / 20000);
    I += sw_irregularity_psd(SW_SPECTRUM_TBT3352, n) * n * (b - a) / 20000;
  }
  CHECK_REL(sqrt(I), 0.5e-3, 0.05);
}

/* The free vibration of a simulated passage has the model's first frequency. */
static void test_free_frequency(void) {
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  sw_train_library_t *lib = NULL;
  CHECK(sw_train_library_load(&ctx, &lib) == SW_OK);
  if (!cfg || !lib) return;
  sw_bridge_model_t *m = NULL;
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  sw_train_model_t *t = NULL;
  CHECK(sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t) == SW_OK);
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  sw_sim_t *s = NULL;
  CHECK(sw_sim_create(&ctx, m, &o, t->n_axles, &s) == SW_OK);
  sw_profile_t *p = NULL;
  CHECK(sw_profile_create(&ctx, SW_SPECTRUM_TBT3352, 2, 80, -1500, 1500, 0.1, 3, &p) == SW_OK);
  const sw_sim_output_t *out = NULL;
  CHECK(sw_sim_run(s, t, 78.0, 1, p, &out) == SW_OK);
  if (!out) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  /* mid-span sensor S16 (x = 15.3 m); free vibration from 0.2 s after the last axle leaves */
  size_t k0 = (size_t)((out->t_leave_s + 0.2) * out->rate_hz), n = out->n_samples - k0;
  size_t nfft = 1 << 16; /* zero padding for a fine bin; resolution is still 1/T */
  double *x = fftw_alloc_real(nfft);
  fftw_complex *X = fftw_alloc_complex(nfft / 2 + 1);
  fftw_plan pl = fftw_plan_dft_r2c_1d((int)nfft, x, X, FFTW_ESTIMATE);
  memset(x, 0, nfft * sizeof *x);
  for (size_t k = 0; k < n; k++)
    x[k] = out->strain[(k0 + k) * out->n_sensors + 15];
  fftw_execute(pl);
  double best = 0, fbest = 0, df = out->rate_hz / (double)nfft;
  for (size_t k = 1; k < nfft / 2; k++) {
    double f = (double)k * df, a = hypot(X[k][0], X[k][1]);
    if (f > 2 && f < 20 && a > best) {
      best = a;
      fbest = f;
    }
  }
  double res = out->rate_hz / (double)n; /* FFT resolution of the free-vibration record */
  printf("free vibration peak %.4f Hz, model f1 %.4f Hz, resolution %.4f Hz\n", fbest, m->spans[1].freq_hz[0],
         res);
  CHECK_ABS(fbest, m->spans[1].freq_hz[0], res);
  /* the passage produces strain of the expected size at mid-span (by hand, a few
   * µε: the CRH2's mid-span moment over the section modulus of the calibrated girder) */
  double peak = 0;
  for (size_t k = 0; k < out->n_samples; k++)
    peak = fmax(peak, out->strain[k * out->n_sensors + 15]);
  printf("peak mid-span strain %.3f ue, deflection %.3f mm\n", peak * 1e6, 0.0);
  CHECK(peak > 2e-6 && peak < 20e-6);
  fftw_destroy_plan(pl);
  fftw_free(x);
  fftw_free(X);
  sw_profile_destroy(p);
  sw_sim_destroy(s);
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
}

/* Sprung mass crossing a beam (Biggs 1964; Yang & Yau 1997): L = 25 m,
 * EI = 2.87e9 × 2.9 N m², μ = 2303 kg/m, 5750 kg on 1.595e6 N/m at 100 km/h, against
 * an independent two-DOF solution (first beam mode + sprung mass, RK4) written here. */
static void test_sprung_mass(void) {
  static const char *yaml =
      "bridge:\n"
      "  name: biggs\n"
      "  section:\n"
      "    plates:\n"
      "      - {name: beam, role: bottom, width_m: 4.35, thickness_m: 2.0, z_m: 1.0, E_Pa: 2.87e9}\n"
      "    mass_kg_m: 2303\n"
      "    damping_ratio: 0\n"
      "  spans:\n"
      "    - {length_m: 25, span_m: 25, bearings: {start: fixed, end: sliding}}\n"
      "mesh: {max_element_m: 0.25, modes: 20}\n"
      "trains:\n"
      "  - name: biggs\n"
      "    suspensions:\n"
      "      - {name: s, wheelset_kg: 1, bogie_kg: 1, bogie_pitch_kgm2: 1, body_pitch_radius_m: 1,\n"
      "         k1_N_m: 1.595e6, c1_Ns_m: 0, k2_N_m: 1, c2_Ns_m: 0}\n"
      "    cars:\n"
      "      - {length_m: 1, axles_m: [0.5], curb_kg: 5751, seats: 0, suspension: s}\n";
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_string(&ctx, yaml, strlen(yaml), "biggs", &cfg) == SW_OK);
  if (!cfg) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  sw_bridge_model_t *m = NULL;
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  sw_train_model_t *t = NULL;
  CHECK(sw_train_create(&ctx, cfg, NULL, "biggs", SW_LOAD_NORMAL, &t) == SW_OK);
  if (!m || !t) return;
  const double L = 25, EI = 2.87e9 * 2.9, mu = 2303, mv = 5750, kv = 1.595e6, v = 100 / 3.6;
  const double P = SW_GRAVITY_MPS2 * (mv + 1);
  CHECK_ABS(m->spans[0].freq_hz[0], 4.78, 0.005); /* published f1 */
  /* static mid-span deflection under the vehicle weight: PL³/48EI = 2.21 mm */
  const sw_span_model_t *sp = &m->spans[0];
  double *f = calloc(sp->n_dof, sizeof *f);
  sw_span_add_point_load(sp, L / 2, SW_GRAVITY_MPS2 * mv, f);
  sw_span_static(sp, f, f);
  CHECK_ABS(sw_span_deflection(sp, f, L / 2) * 1e3, 2.21, 0.005);
  free(f);

  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  o.rate_hz = 1000;
  o.trigger_distance_m = 1.0;
  o.approach_m = 0.5;
  o.window_s = 1.0 / v + L / v;
  o.rigid_contact = true;
  o.spread_half_m = 0;
  o.dyn_max_hz = 500;
  sw_sim_t *s = NULL;
  CHECK(sw_sim_create(&ctx, m, &o, 1, &s) == SW_OK);
  const sw_sim_output_t *out = NULL;
  CHECK(sw_sim_run(s, t, v, 1, NULL, &out) == SW_OK);
  if (!out) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  /* the two-DOF reference: Y'' + ω1² Y = (2/μL) sin(πx/L) F, F = P + kv (z − Y sin(πx/L)),
   * mv z'' = −kv (z − Y sin(πx/L)), from rest when the vehicle enters */
  double w1 = SW_PI * SW_PI / (L * L) * sqrt(EI / mu);
  double y[4] = {0, 0, 0, 0}; /* Y, Y', z, z' */
  const double h = 1e-5;
  double tt = 0, t_in = o.trigger_distance_m / v, peak = 0, err = 0;
  size_t k = (size_t)ceil(t_in * o.rate_hz);
  for (; k < out->n_samples; k++) {
    double tk = (double)k / o.rate_hz - t_in;
    if (tk > L / v) break;
    while (tt < tk - 1e-12) {
      double dt = fmin(h, tk - tt), kk[4][4], yy[4];
      for (int st = 0; st < 4; st++) {
        double ts = tt + (st == 0 ? 0 : st == 3 ? dt : dt / 2);
        for (int i = 0; i < 4; i++)
          yy[i] = y[i] + (st == 0 ? 0 : (st == 3 ? dt : dt / 2) * kk[st - 1][i]);
        double sn = sin(SW_PI * v * ts / L), F = P + kv * (yy[2] - yy[0] * sn);
        kk[st][0] = yy[1];
        kk[st][1] = -w1 * w1 * yy[0] + 2 / (mu * L) * sn * F;
        kk[st][2] = yy[3];
        kk[st][3] = -kv / mv * (yy[2] - yy[0] * sn);
      }
      for (int i = 0; i < 4; i++)
        y[i] += dt / 6 * (kk[0][i] + 2 * kk[1][i] + 2 * kk[2][i] + kk[3][i]);
      tt += dt;
    }
    peak = fmax(peak, fabs(y[0]));
    err = fmax(err, fabs(out->defl_mid_m[k] - y[0]));
  }
  /* one mode under-represents the mid-span deflection of a point load by 1.5 %
   * (2/π⁴ against 1/48 of PL³/EI): allow 3 % of the peak */
  printf("sprung mass: peak mid-span deflection %.4f mm (2-DOF), max difference %.4f mm\n", peak * 1e3,
         err * 1e3);
  CHECK(err <= 0.03 * peak);
  CHECK(peak > 2.0e-3 && peak < 3.0e-3);
  sw_sim_destroy(s);
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* A damage zone changes the strain where it is and nowhere else (the span is
 * statically determinate, paper §3.2): CRH2 creeping over the preset with 30 % at
 * mid-span [15.25, 16.25] m against the healthy bridge. */
static void test_damage_local(void) {
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  CHECK(sw_train_library_load(&ctx, &lib) == SW_OK);
  if (!cfg || !lib) return;
  sw_cfg_damage_t dz = {2, 15.75, 1.0, 0.3};
  sw_bridge_model_t *mh = NULL, *md = NULL;
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &mh) == SW_OK);
  CHECK(sw_bridge_model_create(&ctx, cfg, &dz, 1, &md) == SW_OK);
  sw_train_model_t *t = NULL;
  CHECK(sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t) == SW_OK);
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  const double v = 2.0;
  o.rate_hz = 10;
  o.dt_s = 0.02;
  o.trigger_distance_m = 40.0;
  o.approach_m = 30.0;
  o.window_s = (40.0 + mh->line_length_m + t->length_m + 5) / v;
  double peak[2][32];
  sw_bridge_model_t *ms[2] = {mh, md};
  for (int b = 0; b < 2; b++) {
    sw_sim_t *s = NULL;
    CHECK(sw_sim_create(&ctx, ms[b], &o, t->n_axles, &s) == SW_OK);
    const sw_sim_output_t *out = NULL;
    CHECK(sw_sim_run(s, t, v, 1, NULL, &out) == SW_OK);
    for (int j = 0; j < 32; j++) {
      peak[b][j] = 0;
      for (size_t k = 0; out && k < out->n_samples; k++)
        peak[b][j] = fmax(peak[b][j], out->strain[k * out->n_sensors + (size_t)j]);
    }
    sw_sim_destroy(s);
  }
  /* inside the zone the bottom-fibre strain per unit moment grows by the section ratio */
  sw_section_props_t h, d;
  sw_section_compute(&cfg->bridge.section, 1.0, 1.0, &h);
  sw_section_compute(&cfg->bridge.section, 0.7, 1.0, &d);
  double want = (d.bottom_fibre_m / d.EI_Nm2) / (h.bottom_fibre_m / h.EI_Nm2);
  printf("damage 30 %% at mid-span: S16 strain ratio %.4f (section %.4f), S17 %.4f, S05 %.4f\n",
         peak[1][15] / peak[0][15], want, peak[1][16] / peak[0][16], peak[1][4] / peak[0][4]);
  CHECK_REL(peak[1][15] / peak[0][15], want, 0.005); /* quasi-static: the moment is unchanged */
  for (int j = 0; j < 32; j++)
    if (j != 15) CHECK_ABS(peak[1][j] / peak[0][j], 1.0, 0.002); /* elsewhere: no change */
  sw_train_destroy(t);
  sw_bridge_model_destroy(mh);
  sw_bridge_model_destroy(md);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
}

int main(void) {
  sw_ctx_init(&ctx);
  /* reduced mode (check.h): three of the five, undamped, damped and the cancellation */
  if (!check_reduced()) test_moving_force(0.1, 0.0);
  test_moving_force(0.5, 0.0);
  test_moving_force(0.1, 0.02);
  if (!check_reduced()) test_moving_force(0.5, 0.02);
  test_moving_force(1.0 / 3.0, 0.0); /* a cancellation speed: free vibration nearly vanishes */
  test_quasi_static();
  test_profiles();
  test_free_frequency();
  test_sprung_mass();
  test_damage_local();
  fftw_cleanup();
  return check_summary();
}
