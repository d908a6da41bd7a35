/* The period's first strain mode (issue 18) on passages made here from a known
 * shape: every passage's free vibration a complex amplitude u_p times the shape plus
 * white noise on its two quadratures, stored as the extractor stores it (the signed
 * projection on the phase of the largest channel, each channel's phase, the SNR).
 * The joint fit must give the shape back exactly without noise, through faulty
 * channels and a channel near quadrature; with noise its scatter over many periods
 * must be what its covariance says and what the Cramér–Rao bound (1 + r²)/S says
 * (closed form); passages of another mode are left out; β and its σ follow from two
 * shapes by the formula written out here; the helpers (energy, quantile, MAC) meet
 * their hand values. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

#define NS 12
#define L_M 30.0
#define RATE 400.0
#define T_S 4.0
#define F1 8.0
#define ZETA 0.02

static double shape_at(size_t c) { return sin(SW_PI * (0.5 + 2.5 * (double)c) / L_M); }

/* A passage whose true decay is u φ at every sensor (u = A e^{iθ}), with quadrature
 * noise of standard deviation sigma_ue / √E (E the energy of a unit decay over the
 * segment at RATE), f1 and damping as given; faulty channels per mask (NULL: none);
 * plus (v_re + i v_im) ψ when psi is given: another shape leaking into the fit, the
 * same at every sensor of the passage (not white). */
static sw_passage_features_t *make_passage_leak(sw_rng_t *rng, const double *phi, double A, double theta,
                                                double sigma_ue, double f1, const bool *faulty,
                                                const double *psi, double v_re, double v_im) {
  sw_passage_features_t *p = NULL;
  if (sw_features_create(NULL, NS, 0, &p) != SW_OK) abort();
  double E = sw_free_energy(f1, ZETA, RATE, T_S), sq = sigma_ue / sqrt(E);
  double re[NS], im[NS];
  size_t ref = 0;
  double best = -1;
  for (size_t c = 0; c < NS; c++) {
    snprintf(p->sensor[c].id, sizeof p->sensor[c].id, "S%02zu", c + 1);
    p->sensor[c].faulty = faulty && faulty[c];
    re[c] = A * cos(theta) * phi[c] + (rng ? sq * sw_rng_normal(rng) : 0) + (psi ? v_re * psi[c] : 0);
    im[c] = A * sin(theta) * phi[c] + (rng ? sq * sw_rng_normal(rng) : 0) + (psi ? v_im * psi[c] : 0);
    if (!p->sensor[c].faulty && hypot(re[c], im[c]) > best) best = hypot(re[c], im[c]), ref = c;
  }
  double a2 = 0;
  for (size_t c = 0; c < NS; c++) {
    if (p->sensor[c].faulty) {
      p->sensor[c].mode_amp = p->sensor[c].mode_phase_rad = NAN;
      continue;
    }
    /* as the damped-sine fit stores them: R_c cos(φ_c − φ_ref) and φ_c */
    p->sensor[c].mode_amp = (re[c] * re[ref] + im[c] * im[ref]) / best;
    p->sensor[c].mode_phase_rad = atan2(im[c], re[c]);
    a2 += p->sensor[c].mode_amp * p->sensor[c].mode_amp;
  }
  p->f1_hz = f1;
  p->damping_ratio = ZETA;
  p->free_snr_db = sigma_ue > 0 ? 20 * log10(sqrt(a2) / sigma_ue) : INFINITY;
  p->free_weak = !(sqrt(a2) / sigma_ue >= 10);
  return p;
}

static sw_passage_features_t *make_passage(sw_rng_t *rng, const double *phi, double A, double theta,
                                           double sigma_ue, double f1, const bool *faulty) {
  return make_passage_leak(rng, phi, A, theta, sigma_ue, f1, faulty, NULL, 0, 0);
}

static void free_all(sw_passage_features_t **p, size_t n) {
  for (size_t i = 0; i < n; i++)
    sw_features_destroy(p[i]);
}

/* noise-free: the shape exactly, whatever the amplitudes, phases and masks */
static void test_exact(void) {
  double phi[NS];
  for (size_t c = 0; c < NS; c++)
    phi[c] = shape_at(c);
  phi[3] = -0.2; /* a sign change: its phase opposite */
  sw_passage_features_t *p[6];
  bool mask[6][NS] = {{0}};
  mask[1][2] = mask[2][7] = mask[4][0] = mask[4][11] = true;
  for (size_t i = 0; i < 6; i++)
    p[i] = make_passage(NULL, phi, 0.05 + 0.1 * (double)i, -2.5 + 1.1 * (double)i, 0, F1, mask[i]);
  /* a channel 1e-9 rad off quadrature to the passage's reference: left out, not blown up */
  p[5]->sensor[9].mode_phase_rad = p[5]->sensor[5].mode_phase_rad + SW_PI / 2 - 1e-9;
  p[5]->sensor[9].mode_amp = 1e-10;
  sw_modeshape_options_t o;
  sw_modeshape_options_default(&o);
  sw_modeshape_t m;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_modeshape_fit(&ctx, (const sw_passage_features_t *const *)p, 6, &o, &m) == SW_OK);
  CHECK(m.n_passages == 6 && m.n_left_out == 0);
  size_t big = 0;
  for (size_t c = 0; c < NS; c++)
    if (fabs(phi[c]) > fabs(phi[big])) big = c;
  CHECK(m.ref == big);
  for (size_t c = 0; m.phi && c < NS; c++)
    CHECK_ABS(m.phi[c], phi[c] / phi[big], 1e-12);
  double r, v;
  CHECK(sw_modeshape_ratio(&m, 3, 5, &r, &v) && fabs(r - phi[3] / phi[5]) < 1e-12);
  sw_modeshape_free(&m);
  CHECK(m.phi == NULL);

  /* one usable passage: SW_EDATA saying so */
  sw_ctx_init(&ctx);
  CHECK(sw_modeshape_fit(&ctx, (const sw_passage_features_t *const *)p, 1, &o, &m) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "1 of 1 passage(s)");
  /* no free-vibration fit in any but one */
  for (size_t i = 1; i < 6; i++)
    p[i]->f1_hz = NAN;
  sw_ctx_init(&ctx);
  CHECK(sw_modeshape_fit(&ctx, (const sw_passage_features_t *const *)p, 6, &o, &m) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "1 of 6 passage(s)");
  free_all(p, 6);
}

/* with noise: unbiased, the covariance the scatter's, the bound the closed form, 95 %
 * intervals covering 95 %; another mode's passage left out */
static void test_statistics(void) {
  double phi[NS];
  for (size_t c = 0; c < NS; c++)
    phi[c] = shape_at(c);
  size_t big = 0;
  for (size_t c = 0; c < NS; c++)
    if (phi[c] > phi[big]) big = c;
  enum { P = 30 };
  size_t n_rep = check_reduced() ? 100 : 1500;
  const size_t J[3] = {0, 2, 8}; /* near the bearing, a quarter, beyond mid-span */
  double sum[3] = {0}, sum2[3] = {0}, var_pred[3] = {0}, bound[3] = {0}, s2 = 0;
  size_t cover[3] = {0};
  sw_rng_t rng;
  sw_rng_seed(&rng, 18);
  sw_modeshape_options_t o;
  sw_modeshape_options_default(&o);
  for (size_t rep = 0; rep < n_rep; rep++) {
    sw_passage_features_t *p[P + 1];
    double S = 0; /* Σ |u_p φ_b|² E / σ² */
    for (size_t i = 0; i < P; i++) {
      /* weak and strong passages, each with its own noise */
      double A = 0.05 + 0.4 * sw_rng_uniform(&rng), sig = 0.3 + 0.4 * sw_rng_uniform(&rng);
      double f = F1 * (1 + 0.002 * sw_rng_normal(&rng));
      p[i] = make_passage(&rng, phi, A, 2 * SW_PI * sw_rng_uniform(&rng), sig, f, NULL);
      S += A * A * phi[big] * phi[big] * sw_free_energy(f, ZETA, RATE, T_S) / (sig * sig);
    }
    /* a passage of the second mode (f1 × 4): not this shape, left out */
    p[P] = make_passage(&rng, phi, 0.5, 0, 0.3, 4 * F1, NULL);
    p[P]->sensor[4].mode_amp = -p[P]->sensor[4].mode_amp;
    sw_modeshape_t m;
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    if (sw_modeshape_fit(&ctx, (const sw_passage_features_t *const *)p, P + 1, &o, &m) != SW_OK) {
      CHECK(0);
      free_all(p, P + 1);
      continue;
    }
    if (rep == 0) CHECK(m.n_passages == P && m.n_left_out == 1);
    s2 += m.scale2;
    for (size_t k = 0; k < 3; k++) {
      double r, v, truth = phi[J[k]] / phi[big];
      sw_modeshape_ratio(&m, J[k], big, &r, &v);
      sum[k] += r;
      sum2[k] += (r - truth) * (r - truth);
      var_pred[k] += v;
      bound[k] += sw_modeshape_ratio_bound(truth, S);
      if (fabs(r - truth) <= 1.959964 * sqrt(v)) cover[k]++;
    }
    sw_modeshape_free(&m);
    free_all(p, P + 1);
  }
  double n = (double)n_rep;
  /* the noise the passages' SNR implied, per sample: χ²/dof about 1/RATE (the fit
   * weighs with a unit rate) */
  CHECK_REL(s2 / n * RATE, 1.0, 0.05);
  for (size_t k = 0; k < 3; k++) {
    double truth = phi[J[k]] / phi[big], sd = sqrt(sum2[k] / n);
    /* unbiased within 4 standard errors of the mean and 0.5 % */
    CHECK(fabs(sum[k] / n - truth) <= 4 * sd / sqrt(n) + 0.005 * fabs(truth));
    /* the covariance is the scatter's (10 %; 25 % on the reduced run) and the bound's */
    CHECK_REL(sqrt(var_pred[k] / n), sd, check_reduced() ? 0.25 : 0.10);
    CHECK_REL(var_pred[k] / n, bound[k] / n, 0.10);
    double cov = (double)cover[k] / n;
    /* the jackknife over 30 passages: about Student's t with 29 degrees of freedom, whose
     * ±1.96 covers 94 % */
    if (!check_reduced()) CHECK(cov >= 0.92 && cov <= 0.97);
    printf("r at sensor %zu: truth %.4f, mean %.4f, sd %.4f, predicted %.4f, bound %.4f, coverage %.3f\n",
           J[k] + 1, truth, sum[k] / n, sd, sqrt(var_pred[k] / n), sqrt(bound[k] / n), cov);
  }
}

/* another shape leaking into every passage (the second mode's antisymmetric sine at a
 * random complex amplitude a tenth of the decay's): the covariance must be the
 * scatter's where the leak is large, which white noise alone would understate */
static void test_leak(void) {
  double phi[NS], psi[NS];
  for (size_t c = 0; c < NS; c++) {
    phi[c] = shape_at(c);
    psi[c] = sin(2 * SW_PI * (0.5 + 2.5 * (double)c) / L_M);
  }
  size_t big = 0;
  for (size_t c = 0; c < NS; c++)
    if (phi[c] > phi[big]) big = c;
  enum { P = 30 };
  size_t n_rep = check_reduced() ? 100 : 1000, j = 2; /* where ψ is near its largest */
  double sum2 = 0, var_pred = 0, var_white = 0, truth = phi[j] / phi[big];
  sw_rng_t rng;
  sw_rng_seed(&rng, 81);
  sw_modeshape_options_t o;
  sw_modeshape_options_default(&o);
  for (size_t rep = 0; rep < n_rep; rep++) {
    sw_passage_features_t *p[P];
    double S = 0;
    for (size_t i = 0; i < P; i++) {
      double A = 0.3, sig = 0.1;
      p[i] = make_passage_leak(&rng, phi, A, 2 * SW_PI * sw_rng_uniform(&rng), sig, F1, NULL, psi,
                               0.03 * sw_rng_normal(&rng), 0.03 * sw_rng_normal(&rng));
      S += A * A * phi[big] * phi[big] * sw_free_energy(F1, ZETA, RATE, T_S) / (sig * sig);
    }
    sw_modeshape_t m;
    if (sw_modeshape_fit(NULL, (const sw_passage_features_t *const *)p, P, &o, &m) == SW_OK) {
      double r, v;
      sw_modeshape_ratio(&m, j, big, &r, &v);
      sum2 += (r - truth) * (r - truth);
      var_pred += v;
      var_white += sw_modeshape_ratio_bound(truth, S);
      sw_modeshape_free(&m);
    } else {
      CHECK(0);
    }
    free_all(p, P);
  }
  double n = (double)n_rep, sd = sqrt(sum2 / n);
  CHECK_REL(sqrt(var_pred / n), sd, check_reduced() ? 0.25 : 0.10);
  CHECK(sqrt(var_white / n) < 0.5 * sd); /* the white-noise bound would promise too much */
  printf("leak: r at sensor %zu sd %.4f, jackknife %.4f, white-noise bound %.4f\n", j + 1, sd,
         sqrt(var_pred / n), sqrt(var_white / n));
}

/* β and σβ from two shapes: the formulas written out */
static void test_beta(void) {
  double phi[NS], phd[NS];
  for (size_t c = 0; c < NS; c++)
    phi[c] = phd[c] = shape_at(c);
  phd[2] *= 1.2; /* a 20 % larger strain mode at sensor 3 */
  sw_rng_t rng;
  sw_rng_seed(&rng, 7);
  sw_passage_features_t *h[20], *d[20];
  for (size_t i = 0; i < 20; i++) {
    h[i] = make_passage(&rng, phi, 0.3, 0.1 * (double)i, 0.05, F1, NULL);
    d[i] = make_passage(&rng, phd, 0.3, -0.2 * (double)i, 0.05, F1, NULL);
  }
  sw_modeshape_options_t o;
  sw_modeshape_options_default(&o);
  sw_modeshape_t mh, md;
  CHECK(sw_modeshape_fit(NULL, (const sw_passage_features_t *const *)h, 20, &o, &mh) == SW_OK);
  CHECK(sw_modeshape_fit(NULL, (const sw_passage_features_t *const *)d, 20, &o, &md) == SW_OK);
  double beta, sig, rh, vh, rd, vd;
  size_t b = 6;
  double dof;
  CHECK(sw_modeshape_beta(&mh, &md, 2, b, &beta, &sig, &dof));
  sw_modeshape_ratio(&mh, 2, b, &rh, &vh);
  sw_modeshape_ratio(&md, 2, b, &rd, &vd);
  CHECK_ABS(beta, 100 * (rd / rh - 1), 1e-9);
  CHECK_REL(sig, 100 * (rd / rh) * sqrt(vd / (rd * rd) + vh / (rh * rh)), 1e-9);
  CHECK(fabs(beta - 20) <= 4 * sig && sig < 3);
  /* the jackknife's degrees of freedom: 20 equal passages, 19 each, Welch–Satterthwaite
   * between 19 and their sum */
  CHECK_ABS(mh.cov_dof, 19, 0.01);
  CHECK(dof >= 19 - 1e-9 && dof <= 38 + 1e-9);
  /* the MAC of the two: near 1 but below */
  double mac = sw_mac(mh.phi, md.phi, NS);
  CHECK(mac > 0.95 && mac < 1);
  sw_modeshape_free(&mh);
  sw_modeshape_free(&md);
  free_all(h, 20);
  free_all(d, 20);
}

static void test_helpers(void) {
  /* the energy against the sum over the samples, averaged over the phase */
  double w = 2 * SW_PI * F1, wd = w * sqrt(1 - ZETA * ZETA), sum = 0;
  for (int k = 0; k < 8; k++) {
    double ph = SW_PI * k / 8;
    for (size_t i = 0; i < (size_t)(RATE * T_S); i++) {
      double t = (double)i / RATE, s = sin(wd * t + ph);
      sum += exp(-2 * ZETA * w * t) * s * s / 8;
    }
  }
  CHECK_REL(sw_free_energy(F1, ZETA, RATE, T_S), sum, 0.01);
  CHECK(isnan(sw_free_energy(F1, 0, RATE, T_S)));
  /* the bounds by hand: (1 + 0.25)/50; β at r_h 0.5, r_d 0.6, S 100 both */
  CHECK_ABS(sw_modeshape_ratio_bound(0.5, 50), 0.025, 1e-15);
  double vh = 1.25 / 100, vd = 1.36 / 100;
  CHECK_REL(sw_beta_sigma_bound(0.5, 0.6, 100, 100), 100 * 1.2 * sqrt(vd / 0.36 + vh / 0.25), 1e-12);
  /* quantiles: 1.959963984540054 and the Bonferroni bound over 31 sensors */
  CHECK_ABS(sw_normal_quantile(0.975), 1.959963984540054, 1e-12);
  CHECK_ABS(sw_normal_quantile(0.5), 0, 1e-15);
  CHECK_ABS(0.5 * erfc(-sw_normal_quantile(1 - 0.025 / 31) / sqrt(2.0)), 1 - 0.025 / 31, 1e-14);
  CHECK(isnan(sw_normal_quantile(0)) && isnan(sw_normal_quantile(1)));
  /* Student's t at 97.5 %, from the tables: 4, 9 and 29 degrees of freedom */
  CHECK_ABS(sw_student_quantile(0.975, 4), 2.776445, 2e-3);
  CHECK_ABS(sw_student_quantile(0.975, 9), 2.262157, 1e-4);
  CHECK_ABS(sw_student_quantile(0.975, 29), 2.045230, 1e-5);
  CHECK_ABS(sw_student_quantile(0.975, INFINITY), 1.959963984540054, 1e-12);
  double a[3] = {1, 2, NAN}, b[3] = {2, 4, 5}, c[3] = {2, -1, 0};
  CHECK_ABS(sw_mac(a, b, 3), 1, 1e-15);
  CHECK_ABS(sw_mac(a, c, 3), 0, 1e-15);
}

int main(void) {
  test_exact();
  test_statistics();
  test_leak();
  test_beta();
  test_helpers();
  return check_summary();
}
