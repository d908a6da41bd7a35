/* A period's load statistics (sw_load_stats) on hand-made weighed passages: per train
 * type the counts and the train masses' moments, the shared histogram, the ten
 * heaviest axles and vehicles against limits, the heavy-bogie flags, and the
 * within-bogie imbalance — listed where the data separated a bogie's axles and said
 * to be not observable where they separated none. Every expected number is computed
 * here from the loads the test puts in. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

#define NP 12
#define G 9.80665

typedef struct spec {
  const char *train;
  unsigned cars;
  bool weighed;
  bool separated; /* the data separated every bogie's axles (weigh_bogies_joined 0) */
} spec_t;

/* CRH2-like cars (two bogies of two axles), three types, an unidentified and an
 * unweighed passage */
static const spec_t specs[NP] = {{"CRH2", 8, true, false},
                                 {"CRH2", 8, true, false},
                                 {"CRH380A", 8, true, false},
                                 {"CRH2", 8, true, false},
                                 {"T3", 3, true, false},
                                 {SW_TRAIN_UNKNOWN, 4, true, false},
                                 {"CRH2", 8, false, false},
                                 {"CRH380A", 8, true, false},
                                 {"T3", 3, true, true},
                                 {"", 4, false, false},
                                 {SW_TRAIN_UNKNOWN, 4, true, false},
                                 {"CRH380A", 8, true, false}};

/* The static load of axle j (0..3) of car c of passage i: distinct for every axle */
static double load_kN(size_t i, unsigned c, unsigned j) {
  return 100.0 + 7.31 * (double)i + 1.13 * (double)c + 0.017 * (double)j;
}

/* Passage i: its axles, loads (kN) times mul[], uncertainties (0.2 kN an axle, 30 kN
 * axle big_axle, 0.3 t a vehicle, 0.5 % the train, 2 % for P03) and masses. */
static void make(sw_passage_features_t *f, size_t i, const double *mul, unsigned big_axle) {
  const spec_t *s = &specs[i];
  snprintf(f->passage, sizeof f->passage, "P%02zu", i);
  snprintf(f->start_utc, sizeof f->start_utc, "2026-11-03T08:%02zu:00Z", i);
  snprintf(f->train, sizeof f->train, "%s", s->train);
  f->n_axles = 4 * s->cars;
  f->n_vehicles = s->cars;
  double sum = 0;
  for (unsigned a = 0; a < f->n_axles; a++) {
    f->axle_vehicle[a] = (unsigned char)(a / 4);
    f->axle_bogie[a] = (unsigned char)(a / 2);
    double kN = load_kN(i, a / 4, a % 4) * mul[a];
    f->axle_load_N[a] = s->weighed ? 1000 * kN : NAN;
    f->axle_load_u_N[a] = a == big_axle ? 30000 : 200;
    sum += 1000 * kN;
  }
  for (unsigned v = 0; v < s->cars; v++)
    f->vehicle_mass_u_kg[v] = s->weighed ? 300 : NAN;
  f->train_mass_kg = s->weighed ? sum / G : NAN;
  f->train_mass_u_kg = s->weighed ? (i == 3 ? 0.02 : 0.005) * f->train_mass_kg : NAN;
  f->weigh_bogies_joined = s->separated ? 0 : 2 * s->cars;
}

typedef struct ax {
  double kN;
  size_t passage;
  unsigned axle;
} ax_t;

static int ax_desc(const void *a, const void *b) {
  double x = ((const ax_t *)a)->kN, y = ((const ax_t *)b)->kN;
  return x < y ? 1 : x > y ? -1 : 0;
}

/* The passages, loads as load_kN but: P01's bogie 2 of car 4 (axles 15, 16, 1-based) 10 %
 * heavier; P08 (separated) with axle 1 20 % over its partner, axle 9 10 % over, and
 * axle 5 25 % over with a 30 kN uncertainty. */
static sw_passage_features_t *all[NP];
static double mul[NP][SW_MAX_AXLES];

static void build(void) {
  for (size_t i = 0; i < NP; i++) {
    all[i] = calloc(1, sizeof *all[i]);
    for (size_t a = 0; a < SW_MAX_AXLES; a++)
      mul[i][a] = 1;
  }
  mul[1][14] = mul[1][15] = 1.10;
  mul[8][0] = 1.20;
  mul[8][8] = 1.10;
  mul[8][4] = 1.25;
  for (size_t i = 0; i < NP; i++)
    make(all[i], i, mul[i], i == 8 ? 4 : SW_MAX_AXLES);
}

static void test_types(const sw_load_stats_t *s) {
  CHECK(s->passages == NP);
  size_t nw = 0, nt = 0;
  for (size_t i = 0; i < NP; i++)
    nw += specs[i].weighed, nt += specs[i].weighed && i != 3; /* P03: u 2 % > 1 % */
  CHECK(s->weighed == nw);
  CHECK(s->trusted == nt);
  /* types sorted by id: CRH2, CRH380A, T3, unidentified, unknown */
  static const char *const names[] = {"CRH2", "CRH380A", "T3", "unidentified", "unknown"};
  CHECK(s->n_types == 5);
  for (size_t k = 0; k < 5 && k < s->n_types; k++) {
    const sw_load_type_t *t = &s->type[k];
    CHECK_STR(t->train, names[k]);
    const char *want = strcmp(names[k], "unidentified") == 0 ? "" : names[k];
    size_t np = 0, w = 0, tr = 0;
    double m[NP], mean = 0, lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < NP; i++) {
      if (strcmp(specs[i].train, want) != 0) continue;
      np++;
      if (!specs[i].weighed) continue;
      tr += i != 3;
      double kg = 0; /* the loads over g, summed here axle by axle */
      for (unsigned a = 0; a < 4 * specs[i].cars; a++)
        kg += 1000 * load_kN(i, a / 4, a % 4) * mul[i][a] / G;
      m[w++] = kg / 1000;
    }
    for (size_t j = 0; j < w; j++)
      mean += m[j] / (double)w, lo = fmin(lo, m[j]), hi = fmax(hi, m[j]);
    double ss = 0;
    for (size_t j = 0; j < w; j++)
      ss += (m[j] - mean) * (m[j] - mean);
    CHECK(t->passages == np);
    CHECK(t->weighed == w);
    CHECK(t->trusted == tr);
    if (w) {
      CHECK_REL(t->mean_t, mean, 1e-12);
      CHECK_REL(t->min_t, lo, 1e-12);
      CHECK_REL(t->max_t, hi, 1e-12);
    } else {
      CHECK(isnan(t->mean_t) && isnan(t->min_t));
    }
    if (w > 1)
      CHECK_REL(t->sd_t, sqrt(ss / (double)(w - 1)), 1e-9);
    else
      CHECK(isnan(t->sd_t));
  }
}

/* The bins: a 1, 2 or 5 × 10^k t width, at most 20 bins over the range, each passage in
 * its bin. */
static void test_histogram(const sw_load_stats_t *s) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < NP; i++)
    if (specs[i].weighed)
      lo = fmin(lo, all[i]->train_mass_kg / 1000), hi = fmax(hi, all[i]->train_mass_kg / 1000);
  static const double widths[] = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200};
  double wd = NAN;
  for (size_t k = 0; k < 11 && isnan(wd); k++)
    if (ceil(hi / widths[k]) - floor(lo / widths[k]) <= 20) wd = widths[k];
  CHECK_REL(s->bin_width_t, wd, 1e-12);
  CHECK_REL(s->bin_lo_t, floor(lo / wd) * wd, 1e-12);
  CHECK(s->n_bins == (size_t)(ceil(hi / wd) - floor(lo / wd)));
  CHECK(s->n_bins >= 8 && s->n_bins <= 20);
  size_t total = 0;
  for (size_t k = 0; k < s->n_types; k++)
    for (size_t b = 0; b < s->n_bins; b++)
      total += s->type[k].hist[b];
  CHECK(total == s->weighed);
  /* the heaviest passage is in the last bin of its type, the lightest in the first */
  for (size_t i = 0; i < NP; i++) {
    if (!specs[i].weighed) continue;
    double m = all[i]->train_mass_kg / 1000;
    size_t b = (size_t)floor((m - s->bin_lo_t) / wd);
    if (b == s->n_bins) b--;
    const char *g = specs[i].train[0] ? specs[i].train : "unidentified";
    for (size_t k = 0; k < s->n_types; k++)
      if (strcmp(s->type[k].train, g) == 0) CHECK(s->type[k].hist[b] > 0);
  }
}

static void test_heaviest(const sw_load_stats_t *s, double axle_limit, double vehicle_limit) {
  ax_t ax[NP * 32];
  size_t n = 0, over = 0;
  for (size_t i = 0; i < NP; i++)
    for (unsigned a = 0; specs[i].weighed && a < 4 * specs[i].cars; a++) {
      ax[n++] = (ax_t){load_kN(i, a / 4, a % 4) * mul[i][a], i, a};
      over += ax[n - 1].kN > axle_limit;
    }
  qsort(ax, n, sizeof *ax, ax_desc);
  CHECK(s->axles == n);
  CHECK(s->axles_over_limit == over);
  CHECK(over > 0 && over < n);
  CHECK(s->n_heaviest_axles == 10);
  for (size_t k = 0; k < 10 && k < s->n_heaviest_axles; k++) {
    const sw_load_axle_t *e = &s->heaviest_axle[k];
    char id[8];
    snprintf(id, sizeof id, "P%02zu", ax[k].passage);
    CHECK_STR(e->passage, id);
    CHECK(e->axle == ax[k].axle + 1);
    CHECK(e->vehicle == ax[k].axle / 4 + 1);
    CHECK_REL(e->load_kN, ax[k].kN, 1e-12);
    CHECK(e->over_limit == (ax[k].kN > axle_limit));
  }
  /* vehicles: the four axles' loads over g */
  ax_t ve[NP * 8];
  size_t nv = 0, vover = 0;
  for (size_t i = 0; i < NP; i++)
    for (unsigned c = 0; specs[i].weighed && c < specs[i].cars; c++) {
      double t = 0;
      for (unsigned j = 0; j < 4; j++)
        t += load_kN(i, c, j) * mul[i][4 * c + j] / G;
      ve[nv++] = (ax_t){t, i, c};
      vover += t > vehicle_limit;
    }
  qsort(ve, nv, sizeof *ve, ax_desc);
  CHECK(s->vehicles == nv);
  CHECK(s->vehicles_over_limit == vover);
  CHECK(vover > 0 && vover < nv);
  CHECK(s->n_heaviest_vehicles == 10);
  for (size_t k = 0; k < 10 && k < s->n_heaviest_vehicles; k++) {
    const sw_load_vehicle_t *e = &s->heaviest_vehicle[k];
    char id[8];
    snprintf(id, sizeof id, "P%02zu", ve[k].passage);
    CHECK_STR(e->passage, id);
    CHECK(e->vehicle == ve[k].axle + 1);
    CHECK_REL(e->mass_t, ve[k].kN, 1e-12);
    CHECK_ABS(e->mass_u_t, 0.3, 1e-12);
    CHECK(e->over_limit == (ve[k].kN > vehicle_limit));
  }
}

/* Heavy bogies: P01 car 4 bogie 2 (+10 % over its vehicle's other bogie) and P08 car 1
 * bogie 1 (axle 1 at +20 %: the bogie ~+10 %); P08's 25 % axle has a 30 kN
 * uncertainty and its 10 % axle makes a bogie 5 % heavy: neither flagged. */
static void test_flags(const sw_load_stats_t *s) {
  CHECK(s->heavy_bogies == 2);
  CHECK(s->passages_flagged == 2);
  double b1 = load_kN(1, 3, 2) * 1.1 + load_kN(1, 3, 3) * 1.1, o1 = load_kN(1, 3, 0) + load_kN(1, 3, 1);
  double b8 = load_kN(8, 0, 0) * 1.2 + load_kN(8, 0, 1), o8 = load_kN(8, 0, 2) + load_kN(8, 0, 3);
  if (s->heavy_bogies == 2) {
    CHECK_STR(s->heavy_bogie[0].passage, "P01");
    CHECK(s->heavy_bogie[0].vehicle == 4 && s->heavy_bogie[0].bogie == 2);
    CHECK_REL(s->heavy_bogie[0].excess_pct, 100 * (b1 / o1 - 1), 1e-9);
    CHECK_STR(s->heavy_bogie[1].passage, "P08");
    CHECK(s->heavy_bogie[1].vehicle == 1 && s->heavy_bogie[1].bogie == 1);
    CHECK_REL(s->heavy_bogie[1].excess_pct, 100 * (b8 / o8 - 1), 1e-9);
  }
}

/* Imbalance: only P08 separated its bogies; its axle 1 is 20 % over its partner. */
static void test_imbalance(const sw_load_stats_t *s) {
  size_t pairs = 0, joined = 0;
  for (size_t i = 0; i < NP; i++)
    if (specs[i].weighed) pairs += 2 * specs[i].cars, joined += specs[i].separated ? 0 : 2 * specs[i].cars;
  CHECK(s->axle_pairs == pairs);
  CHECK(s->axle_pairs_joined == joined);
  CHECK(s->imbalance_observable);
  CHECK(s->imbalanced == 1);
  CHECK_STR(s->imbalance[0].passage, "P08");
  CHECK(s->imbalance[0].axle == 1 && s->imbalance[0].vehicle == 1 && s->imbalance[0].bogie == 1);
  CHECK_REL(s->imbalance[0].excess_pct, 100 * (1.2 * load_kN(8, 0, 0) / load_kN(8, 0, 1) - 1), 1e-9);
  CHECK_CONTAINS(s->imbalance_statement, "1 axle over 15 %");
}

/* Every bogie joined (the usual case on the preset): not observable, said so. */
static void test_joined(const sw_cfg_weighing_t *w) {
  sw_load_stats_t *s = malloc(sizeof *s);
  const sw_passage_features_t *p[NP];
  size_t n = 0;
  for (size_t i = 0; i < NP; i++)
    if (!specs[i].separated) p[n++] = all[i];
  sw_load_stats(p, n, w, s);
  CHECK(!s->imbalance_observable);
  CHECK(s->imbalanced == 0);
  CHECK(s->axle_pairs > 0 && s->axle_pairs == s->axle_pairs_joined);
  CHECK_STR(s->imbalance_statement, "not observable: the data separated no bogie's axles");
  /* no limits configured: nothing over them */
  sw_cfg_weighing_t nolim = *w;
  nolim.axle_limit_kN = nolim.vehicle_limit_t = 0;
  sw_load_stats(p, n, &nolim, s);
  CHECK(s->axles_over_limit == 0 && s->vehicles_over_limit == 0);
  CHECK(!s->heaviest_axle[0].over_limit && !s->heaviest_vehicle[0].over_limit);
  /* nothing weighed: no bins, counts kept */
  sw_load_stats(p + 6, 1, w, s); /* P06 is not weighed */
  CHECK(s->passages == 1 && s->weighed == 0 && s->n_bins == 0 && s->n_types == 1);
  CHECK(s->n_heaviest_axles == 0);
  free(s);
}

/* A train in no library is weighed but its bogies are not flagged: P01's heavy bogie
 * (10 %, flagged) is not when the same loads are a measured layout's. */
static void test_unknown_not_flagged(void) {
  sw_weigh_flag_t wf[8];
  CHECK(sw_weigh_flags(all[1], 0.07, wf, 8) == 1);
  sw_passage_features_t *f = malloc(sizeof *f);
  *f = *all[1];
  snprintf(f->train, sizeof f->train, "%s", SW_TRAIN_UNKNOWN);
  CHECK(sw_weigh_flags(f, 0.07, wf, 8) == 0);
  free(f);
}

int main(void) {
  build();
  test_unknown_not_flagged();
  /* limits inside the data: the heaviest axles (~180 kN) over 170 kN, vehicles over 70 t */
  sw_cfg_weighing_t w = {.heavy_bogie_pct = 7,
                         .imbalance_pct = 15,
                         .axle_limit_kN = 170,
                         .vehicle_limit_t = 70,
                         .trusted_u_pct = 1};
  sw_load_stats_t *s = malloc(sizeof *s);
  sw_load_stats((const sw_passage_features_t *const *)all, NP, &w, s);
  test_types(s);
  test_histogram(s);
  test_heaviest(s, w.axle_limit_kN, w.vehicle_limit_t);
  test_flags(s);
  test_imbalance(s);
  test_joined(&w);
  free(s);
  for (size_t i = 0; i < NP; i++)
    free(all[i]);
  return check_summary();
}
