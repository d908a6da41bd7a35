/* Fatigue of steel details (issue 20): the built-in S-N table row by row against the
 * standards' values transcribed here, cycles to failure and Miner's sums against hand
 * calculations on each kind of curve (two slopes with a knee at the reference, two
 * with a knee beyond it and a cut-off), the partial factors, the equivalent range and
 * the remaining life against a year-by-year sum. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_config.h"

static const sw_cfg_sn_curve_t *find(const sw_sn_table_t *t, const char *id) {
  for (unsigned i = 0; i < t->curves_count; i++)
    if (strcmp(t->curves[i].id, id) == 0) return &t->curves[i];
  return NULL;
}

/* EN 1992-1-1:2004 Tables 6.3N and 6.4N (N*, k1, k2, ΔσRsk), γS,fat 1.15; EN
 * 1993-1-9:2005 Figure 7.1 (ΔσC at 2e6, m 3 to 5e6, 5 to 1e8), γMf 1.35. */
static void test_table(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_sn_table_t *t = NULL;
  if (!CHECK_SETUP(sw_sn_table_load(&ctx, NULL, &t), ctx.msg)) return;
  static const struct {
    const char *id;
    double Nstar, k1, k2, dsRsk;
  } ec2[] = {{"EN1992-1-1:6.3N:straight-bent-bars", 1e6, 5, 9, 162.5},
             {"EN1992-1-1:6.3N:welded-bars", 1e7, 3, 5, 58.5},
             {"EN1992-1-1:6.3N:splicing-devices", 1e7, 3, 5, 35},
             {"EN1992-1-1:6.4N:pre-tensioning", 1e6, 5, 9, 185},
             {"EN1992-1-1:6.4N:single-strands-plastic-ducts", 1e6, 5, 9, 185},
             {"EN1992-1-1:6.4N:straight-or-curved-plastic-ducts", 1e6, 5, 10, 150},
             {"EN1992-1-1:6.4N:curved-steel-ducts", 1e6, 5, 7, 120},
             {"EN1992-1-1:6.4N:splicing-devices", 1e6, 5, 5, 80}};
  for (size_t i = 0; i < sizeof ec2 / sizeof ec2[0]; i++) {
    const sw_cfg_sn_curve_t *c = find(t, ec2[i].id);
    CHECK(c != NULL);
    if (!c) continue;
    CHECK(c->N_ref == ec2[i].Nstar && c->N_knee == ec2[i].Nstar && c->m1 == ec2[i].k1 && c->m2 == ec2[i].k2);
    CHECK(c->delta_sigma_ref_MPa == ec2[i].dsRsk && c->N_cutoff == 0);
    CHECK(c->gamma_M == 1.15 && c->gamma_F == 1.0);
    CHECK(c->source && strstr(c->source, "EN 1992-1-1:2004, Table 6."));
  }
  static const int cat[] = {160, 140, 125, 112, 100, 90, 80, 71, 63, 56, 50, 45, 40, 36};
  for (size_t i = 0; i < sizeof cat / sizeof cat[0]; i++) {
    char id[32];
    snprintf(id, sizeof id, "EN1993-1-9:%d", cat[i]);
    const sw_cfg_sn_curve_t *c = find(t, id);
    CHECK(c != NULL);
    if (!c) continue;
    CHECK(c->N_ref == 2e6 && c->delta_sigma_ref_MPa == cat[i] && c->m1 == 3 && c->N_knee == 5e6 &&
          c->m2 == 5 && c->N_cutoff == 1e8);
    CHECK(c->gamma_M == 1.35 && c->gamma_F == 1.0);
  }
  CHECK(t->curves_count == 8 + 14);
  sw_sn_table_destroy(t);
}

static sw_cfg_sn_curve_t cat71(double gM) {
  sw_cfg_sn_curve_t c = {.id = "71",
                         .N_ref = 2e6,
                         .delta_sigma_ref_MPa = 71,
                         .m1 = 3,
                         .N_knee = 5e6,
                         .m2 = 5,
                         .N_cutoff = 1e8,
                         .gamma_M = gM,
                         .gamma_F = 1};
  return c;
}

/* Category 71 (γMf 1): ΔσD = 71 (2/5)^(1/3) = 52.3132 MPa at 5e6, ΔσL = ΔσD (5e6/1e8)^(1/5)
 * = 28.7346 MPa at 1e8; by hand N(40) = 5e6 (52.3132/40)^5 = 1.91306e7, N(29) = 9.55077e7. */
static void test_steel_curve(void) {
  sw_cfg_sn_curve_t c = cat71(1);
  CHECK_REL(sw_sn_cycles(&c, 71), 2e6, 1e-12);
  CHECK_REL(sw_sn_cycles(&c, 142), 2e6 / 8, 1e-12);
  CHECK_REL(sw_sn_cycles(&c, 52.31324728), 5e6, 1e-8);
  CHECK_REL(sw_sn_cycles(&c, 40), 1.913059e7, 1e-6);
  CHECK_REL(sw_sn_cycles(&c, 29), 9.550771e7, 1e-6);
  CHECK(isinf(sw_sn_cycles(&c, 28.7)));
  CHECK(isinf(sw_sn_cycles(&c, 0)));
  CHECK_REL(sw_sn_range(&c, 2e6), 71, 1e-12);
  CHECK_REL(sw_sn_range(&c, 1e8), 28.73463468, 1e-8);
  CHECK_REL(sw_sn_range(&c, sw_sn_cycles(&c, 40)), 40, 1e-12);
  /* γMf 1.35: the resistance divided, 71 / 1.35 MPa lasts 2e6 cycles */
  sw_cfg_sn_curve_t g = cat71(1.35);
  CHECK_REL(sw_sn_cycles(&g, 71 / 1.35), 2e6, 1e-12);
  CHECK_REL(sw_sn_cycles(&g, 71), 2e6 / pow(1.35, 3), 1e-12);
  /* γF 1.2: the measured range multiplied */
  sw_cfg_sn_curve_t f = cat71(1);
  f.gamma_F = 1.2;
  CHECK_REL(sw_sn_cycles(&f, 71 / 1.2), 2e6, 1e-12);
  /* Miner's sum of a spectrum by hand: 1e4 cycles at 100 MPa (N = 2e6 (0.71)^3 = 715 822),
   * 1e6 at 40 (N = 1.91306e7), 1e9 at 20 (below the cut-off: none):
   * D = 1e4 / 715822 + 1e6 / 1.91306e7 = 0.0139700 + 0.0522723 = 0.0662423 */
  const double r[] = {100, 40, 20}, n[] = {1e4, 1e6, 1e9};
  CHECK_REL(sw_miner(&c, r, n, 3), 0.0662423, 1e-5);
}

/* Curved tendons in steel ducts (γS,fat 1.15): ΔσRsk/γ = 104.348 MPa at 1e6, k1 5 above,
 * k2 7 below, no cut-off; by hand N(150) = 1e6 (104.348/150)^5 = 162 915, N(50) = 1e6
 * (104.348/50)^7 = 1.72422e8. */
static void test_tendon_curve(void) {
  sw_cfg_sn_curve_t c = {.id = "t",
                         .N_ref = 1e6,
                         .delta_sigma_ref_MPa = 120,
                         .m1 = 5,
                         .N_knee = 1e6,
                         .m2 = 7,
                         .gamma_M = 1.15,
                         .gamma_F = 1};
  CHECK_REL(sw_sn_cycles(&c, 120 / 1.15), 1e6, 1e-12);
  CHECK_REL(sw_sn_cycles(&c, 150), 162914.9, 1e-6);
  CHECK_REL(sw_sn_cycles(&c, 50), 1.724224e8, 1e-6);
  CHECK(isfinite(sw_sn_cycles(&c, 0.5))); /* no cut-off: every cycle does damage */
  /* one slope, no knee, no cut-off: N = N_ref (Δσ_ref / Δσ)^m everywhere */
  sw_cfg_sn_curve_t one = {
      .id = "one", .N_ref = 2e6, .delta_sigma_ref_MPa = 90, .m1 = 4, .gamma_M = 1, .gamma_F = 1};
  CHECK_REL(sw_sn_cycles(&one, 9), 2e6 * 1e4, 1e-12);
  CHECK(sw_sn_curve_check(&one) == NULL);
  one.m2 = 5;
  CHECK(sw_sn_curve_check(&one) != NULL); /* m2 without a knee */
}

/* The equivalent range at 2e6: 1e5 cycles of 100 MPa on category 71 do D = 0.1396995;
 * 2e6 cycles of the equivalent range do the same (by hand 42.3876 MPa: below the knee,
 * on the m = 5 slope, not the (1e5 100^3 / 2e6)^(1/3) = 36.84 MPa of one slope). */
static void test_equivalent_range(void) {
  sw_cfg_sn_curve_t c = cat71(1);
  double r = 100, n = 1e5;
  double D = sw_miner(&c, &r, &n, 1);
  CHECK_REL(D, 0.13969953, 1e-7);
  double eq = sw_sn_equivalent_range(&c, D, 2e6);
  CHECK_REL(eq, 42.387585, 1e-7);
  double n2 = 2e6;
  CHECK_REL(sw_miner(&c, &eq, &n2, 1), D, 1e-12);
  CHECK(sw_sn_equivalent_range(&c, 0, 2e6) == 0);
}

/* Remaining life: 0.1 done, 0.01 a year: 90 years; with 2 % more traffic a year the
 * closed form ln(1 + 0.9 ln 1.02 / 0.01) / ln 1.02 = 51.6727 years, and a sum over
 * days of the growing rate reaches 1 then too. */
static void test_remaining_life(void) {
  bool capped;
  CHECK_REL(sw_fatigue_remaining_years(0.1, 0.01, 0, 1000, &capped), 90, 1e-12);
  CHECK(!capped);
  double y = sw_fatigue_remaining_years(0.1, 0.01, 0.02, 1000, &capped);
  CHECK_REL(y, 51.672693, 1e-7);
  double D = 0.1, t = 0, dt = 1.0 / 3650;
  while (D < 1) {
    D += 0.01 * pow(1.02, t + dt / 2) * dt;
    t += dt;
  }
  CHECK_ABS(t, y, 2 * dt);
  /* growing traffic reaches even 1e-9 a year: ln(1 + 0.0198026 / 1e-9) / 0.0198026 = 848.44 years;
   * 1e-12 a year would take 1197, capped at 1000 and said so */
  CHECK_REL(sw_fatigue_remaining_years(1e-8, 1e-9, 0.02, 1000, &capped), 848.44, 1e-5);
  CHECK(!capped);
  CHECK(sw_fatigue_remaining_years(1e-8, 1e-12, 0.02, 1000, &capped) == 1000 && capped);
  CHECK(sw_fatigue_remaining_years(1.2, 0.01, 0, 1000, &capped) == 0);
  CHECK(sw_fatigue_remaining_years(0.5, 0, 0, 1000, &capped) == 1000 && capped);
}

/* The histogram's bins: their edges 40 a decade from 0.01 MPa, a range on an edge in
 * the bin above it, nothing below the scale, everything beyond it in the last bin. */
static void test_bins(void) {
  CHECK(sw_fatigue_bin(0.00999) == SIZE_MAX);
  CHECK(sw_fatigue_bin(NAN) == SIZE_MAX);
  CHECK(sw_fatigue_bin(0.01) == 0);
  CHECK(sw_fatigue_bin(0.1) == 40);
  CHECK(sw_fatigue_bin(100) == 160);
  CHECK(sw_fatigue_bin(99.99) == 159);
  CHECK(sw_fatigue_bin(1e4) == SW_FATIGUE_BINS - 1);
  CHECK(sw_fatigue_bin(1e9) == SW_FATIGUE_BINS - 1);
  int edges = 1;
  for (size_t k = 0; k < SW_FATIGUE_BINS; k++) {
    double lo = sw_fatigue_bin_low(k);
    edges = edges && sw_fatigue_bin(lo) == k && (k == 0 || sw_fatigue_bin(nextafter(lo, 0)) == k - 1);
  }
  CHECK(edges);
  CHECK_REL(sw_fatigue_bin_low(1), 0.01 * pow(10, 1.0 / 40), 1e-14);
}

/* The Miner's sum of a histogram against the exact one of its cycles, on category 71
 * (m 3 and 5) and a tendon's curve (k1 5, k2 7): the secant of the damage over a bin
 * of width h (in log) is above the curve by at most m (m - 1) h^2 / 8 (m the steepest
 * slope; 0.8 % for 5, 1.7 % for 7), reached by cycles all in the middle of a bin (to
 * its higher-order terms); a spectrum spread over many bins within it; sums of
 * histograms, sums of damages to rounding. */
static void test_histogram_damage(void) {
  sw_cfg_sn_curve_t cat = cat71(1.35);
  sw_cfg_sn_curve_t tendon = {NULL, NULL, NULL, 1e6, 120, 5, 1e6, 7, 0, 1.15, 1};
  const sw_cfg_sn_curve_t *curves[] = {&cat, &tendon};
  for (int k = 0; k < 2; k++) {
    const sw_cfg_sn_curve_t *c = curves[k];
    sw_fatigue_counts_t h = {0}, h1 = {0}, h2 = {0};
    double D = 0;
    for (int i = 0; i < 4000; i++) {
      double r = 20 * exp(1.2 * sin(0.37 * i) + 0.3 * cos(1.3 * i)), n = i % 2 ? 1 : 0.5;
      sw_fatigue_counts_add_cycle(&h, r, n);
      sw_fatigue_counts_add_cycle(i < 1500 ? &h1 : &h2, r, n);
      D += sw_miner(c, &r, &n, 1);
    }
    double m = fmax(c->m1, c->m2), hw = log(10) / 40, bound = m * (m - 1) * hw * hw / 8;
    CHECK(sw_fatigue_damage(c, &h) >= D && sw_fatigue_damage(c, &h) <= D * (1 + bound));
    CHECK_REL(sw_fatigue_damage(c, &h1) + sw_fatigue_damage(c, &h2), sw_fatigue_damage(c, &h), 1e-12);
    /* one range in the middle of a bin, well above the cut-off */
    sw_fatigue_counts_t one = {0};
    double r = sqrt(sw_fatigue_bin_low(190) * sw_fatigue_bin_low(191)), n = 1000;
    sw_fatigue_counts_add_cycle(&one, r, n);
    double m1 = r < sw_sn_range(c, c->N_knee) ? c->m2 : c->m1;
    CHECK_REL(sw_fatigue_damage(c, &one), sw_miner(c, &r, &n, 1), 1.05 * m1 * (m1 - 1) * hw * hw / 8);
    CHECK(sw_fatigue_damage(c, &one) >= sw_miner(c, &r, &n, 1)); /* a secant over a convex curve */
  }
}

int main(void) {
  test_table();
  test_steel_curve();
  test_tendon_curve();
  test_equivalent_range();
  test_remaining_life();
  test_bins();
  test_histogram_damage();
  return check_summary();
}
