/* Tests of the gauges' health (assess/health.c, issue 24) against calculations made
 * here: the slope of a known offset walk in µε a month; the sensitivities of a passage
 * whose strain is an exact distribution with one gauge scaled (leave-one-out 1.2 for a
 * gauge reading 1.2 times, 1 elsewhere against the model); and a baseline and a period
 * of synthetic passages on the preset's span 2 (strain from the simply supported beam's
 * closed-form moment, not the program's finite elements) with a noisy gauge, a gauge
 * whose zero walks 50 µε a month, one lost in 4 of 11 passages and one reading 20 % more:
 * each named with its reason, every other gauge not. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_config.h"
#include "sw_model.h"

#define MONTH_S (365.2425 / 12 * 86400) /* the mean Gregorian month */

/* The slope of an exact walk is the walk; NaN points are left out; one time is no slope. */
static void test_slope(void) {
  double t[6], v[6];
  for (int i = 0; i < 6; i++) {
    t[i] = 1.79e9 + 0.37 * MONTH_S * i * i; /* unevenly spaced */
    v[i] = -12.5 + 50.0 * (t[i] - t[0]) / MONTH_S;
  }
  CHECK_REL(sw_health_slope_per_month(t, v, 6), 50.0, 1e-9);
  v[3] = NAN;
  CHECK_REL(sw_health_slope_per_month(t, v, 6), 50.0, 1e-9);
  CHECK(isnan(sw_health_slope_per_month(t, v, 1)));
  double same[2] = {t[0], t[0]}, w[2] = {1, 2};
  CHECK(isnan(sw_health_slope_per_month(same, w, 2)));
}

/* The bending moment at x of a load P at a on a simply supported span L (N m). */
static double moment(double L, double x, double a, double P) {
  if (a < 0 || a > L) return 0;
  return x <= a ? P * x * (L - a) / L : P * a * (L - x) / L;
}

/* An exact strain distribution (a single load's moment over 11 gauges, 4 positions),
 * gauge 6 reading 1.2 times: its leave-one-out sensitivity is 1.2 and its model one
 * too; every other gauge's model sensitivity is 1; a gauge not used is NaN. */
static void test_passage_sensitivity(void) {
  enum { NS = 11, NR = 4 };
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_passage_features_t *p = NULL;
  CHECK(sw_features_create(&ctx, NS, NR, &p) == SW_OK);
  if (!p) return;
  const double L = 32;
  double E[NR * NS];
  bool use[NS];
  for (size_t j = 0; j < NS; j++) {
    snprintf(p->sensor[j].id, sizeof p->sensor[j].id, "G%zu", j);
    use[j] = j != 0;
  }
  for (size_t k = 0; k < NR; k++)
    for (size_t j = 0; j < NS; j++) {
      double x = 1.5 + 2.9 * (double)j, a = 4.0 + 7.5 * (double)k;
      E[k * NS + j] = 1e-3 * moment(L, x, a, 1e5);
      p->profile_ue[k * NS + j] = (j == 6 ? 1.2 : 1.0) * E[k * NS + j];
    }
  double sm[NS], sl[NS];
  sw_health_passage_sensitivity(p, E, use, sm, sl);
  CHECK_REL(sl[6], 1.2, 1e-12);
  CHECK_REL(sm[6], 1.2, 1e-12);
  for (size_t j = 1; j < NS; j++)
    if (j != 6) CHECK_REL(sm[j], 1.0, 1e-12);
  CHECK(isnan(sm[0]) && isnan(sl[0]));
  /* the others see gauge 6 in their scale: above 1, by no more than its share */
  CHECK(sl[5] < 1.0 && sl[5] > 0.95);
  sw_features_destroy(p);
}

enum { NB = 11, NC = 11, NREF = 6 };

/* Passage i of a period starting at t0 (one a day), CRH2's nominal loads at the
 * reference positions through the closed-form moment, every gauge's zero and noise as
 * given by the caller afterwards. */
static sw_passage_features_t *passage(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_train_model_t *t,
                                      long long t0, int i) {
  sw_passage_features_t *p = NULL;
  if (sw_features_create(ctx, sp->n_sensors, NREF, &p) != SW_OK) return NULL;
  double L = sp->span_m, EI = sp->healthy.EI_Nm2;
  p->span = sp->number;
  p->start_s = t0 + 86400LL * i;
  snprintf(p->train, sizeof p->train, "CRH2");
  p->direction = i % 2 ? -1 : 1;
  for (size_t j = 0; j < sp->n_sensors; j++) {
    snprintf(p->sensor[j].id, sizeof p->sensor[j].id, "%s", sp->sensors[j]->id);
    p->sensor[j].offset_ue = 3.0 * (double)(j % 3) - 3.0; /* constant zero levels */
    p->sensor[j].noise_ue = 0.5 + 0.01 * (double)((i + (int)j) % 5);
  }
  for (int k = 0; k < NREF; k++) {
    double ref = 0.5 + 0.5 * k;
    p->ref_pos[k] = ref;
    for (size_t j = 0; j < sp->n_sensors; j++) {
      double x = sp->sensors[j]->x_m, M = 0, z = sp->healthy.z_na_m - sp->sensors[j]->fibre_z_m;
      for (size_t a = 0; a < t->n_axles; a++) {
        double s = ref * L - t->axle_m[a];
        M += moment(L, x, p->direction > 0 ? s : L - s, t->axle_load_N[a]);
      }
      p->profile_ue[(size_t)k * sp->n_sensors + j] = 1e6 * M * z / EI;
    }
  }
  return p;
}

static const sw_gauge_health_t *gauge(const sw_span_health_t *h, const char *id) {
  for (size_t m = 0; m < h->n; m++)
    if (strcmp(h->gauge[m].id, id) == 0) return &h->gauge[m];
  return NULL;
}

/* The period's faults planted on the baseline's passages. */
static void plant(sw_passage_features_t **c, long long t_mid_base) {
  for (int i = 0; i < NC; i++) {
    sw_passage_features_t *p = c[i];
    for (size_t j = 0; j < p->n_sensors; j++) {
      sw_sensor_features_t *s = &p->sensor[j];
      if (strcmp(s->id, "S05") == 0) s->noise_ue *= 3;
      if (strcmp(s->id, "S09") == 0) s->offset_ue += 50.0 * (double)(p->start_s - t_mid_base) / MONTH_S;
      if (strcmp(s->id, "S17") == 0 && i % 3 == 1) { /* 4 of 11 */
        s->faulty = true;
        snprintf(s->fault, sizeof s->fault, "dropout: one value held for 0.3 s");
        s->offset_ue = s->noise_ue = NAN;
      }
      for (int k = 0; strcmp(s->id, "S24") == 0 && k < NREF; k++)
        p->profile_ue[(size_t)k * p->n_sensors + j] *= 1.2;
    }
  }
}

static void test_span_health(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *m = NULL;
  sw_train_model_t *t = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  CHECK(cfg && sw_train_library_load(&ctx, &lib) == SW_OK);
  CHECK(lib && sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  CHECK(m && sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t) == SW_OK);
  if (!t) goto out;
  const sw_span_model_t *sp = sw_bridge_span(m, 2);
  const long long tb = 1788220800LL, tc = tb + 30LL * 86400; /* 2026-09-01, 2026-10-01 */
  sw_passage_features_t *b[NB] = {0}, *c[NC] = {0};
  bool ok = true;
  for (int i = 0; i < NB; i++)
    ok = ok && (b[i] = passage(&ctx, sp, t, tb, i)) != NULL;
  for (int i = 0; i < NC; i++)
    ok = ok && (c[i] = passage(&ctx, sp, t, tc, i)) != NULL;
  CHECK(ok);
  if (!ok) goto free_passages;
  long long mid_b = tb + 86400LL * (NB / 2), mid_c = tc + 86400LL * (NC / 2);
  plant(c, mid_b);
  sw_span_health_t *h = calloc(1, sizeof *h);
  sw_health_rules_t r;
  sw_health_rules_default(&r);
  CHECK(h && sw_span_health_assess(&ctx, sp, cfg, lib, NULL, &r, (const sw_passage_features_t *const *)b, NB,
                                   (const sw_passage_features_t *const *)c, NC, NULL, 0, h) == SW_OK);
  if (!h) goto free_passages;
  CHECK(h->assessed && h->n == sp->n_sensors && h->time_s == mid_c);
  CHECK_STR(h->load_basis, "nominal loads");
  CHECK_ABS(h->model_ratio, 1.0, 0);
  /* S09's zero (3 µε in the baseline) walking: the median of the walk is its value at
   * the median time, so 50 µε a month between the medians */
  const sw_gauge_health_t *g = gauge(h, "S09");
  CHECK(g && g->attention && g->reasons == SW_HEALTH_OFFSET_DRIFT);
  if (g) {
    CHECK_REL(g->offset_ue, 3.0 + 50.0 * (double)(mid_c - mid_b) / MONTH_S, 1e-12);
    CHECK_REL(g->offset_drift_ue_per_month, 50.0, 1e-9);
    CHECK_REL(g->offset_drift_rel_ue_per_month, 50.0, 1e-9); /* the others' walk is 0 */
  }
  g = gauge(h, "S05");
  CHECK(g && g->attention && g->reasons == SW_HEALTH_NOISE);
  if (g) CHECK_REL(g->noise_ue / g->noise_baseline_ue, 3.0, 1e-12); /* the same medians, tripled */
  g = gauge(h, "S17");
  CHECK(g && g->attention && g->reasons == SW_HEALTH_USABLE);
  if (g) {
    CHECK(g->n_passages == NC && g->n_usable == 7 && g->faults[sw_health_fault_kind_of("dropout: x")] == 4);
    CHECK_REL(g->usable_share, 7.0 / 11.0, 1e-12);
  }
  /* S24: 1.2 against the model (its baseline's 1 within the finite elements' 0.3 %) and
   * against the neighbours */
  g = gauge(h, "S24");
  CHECK(g && g->attention && g->reasons == (SW_HEALTH_SENSITIVITY_MODEL | SW_HEALTH_SENSITIVITY_NEIGHBOURS));
  if (g) {
    CHECK_REL(g->sensitivity_model / g->sensitivity_model_baseline, 1.2, 1e-9);
    CHECK_REL(g->sensitivity_model_baseline, 1.0, 5e-3);
    CHECK_REL(g->sensitivity_neighbours / g->sensitivity_neighbours_baseline, 1.2, 0.01);
  }
  size_t others = 0;
  for (size_t k = 0; k < h->n; k++)
    others += h->gauge[k].attention;
  CHECK(others == 4 && h->n_attention == 4);
  /* an earlier stored period: S09's walk from it, the trend through it and this one */
  sw_gauge_history_t hist = {.time_s = mid_c - (long long)MONTH_S};
  snprintf(hist.id, sizeof hist.id, "S09");
  hist.offset_ue = g ? gauge(h, "S09")->offset_ue - 30 : 0;
  hist.usable_share = 1, hist.noise_ue = 0.5, hist.sensitivity_model = hist.sensitivity_neighbours = NAN;
  CHECK(sw_span_health_assess(&ctx, sp, cfg, lib, NULL, &r, (const sw_passage_features_t *const *)b, NB,
                              (const sw_passage_features_t *const *)c, NC, &hist, 1, h) == SW_OK);
  g = gauge(h, "S09");
  CHECK(g && g->n_periods == 2);
  if (g) {
    CHECK_REL(g->offset_drift_ue_per_month, 30.0, 1e-6);
    CHECK_REL(g->offset_trend_ue_per_month, 30.0, 1e-6);
    CHECK(isnan(g->sensitivity_model_trend_per_month)); /* one finite point */
  }
  free(h);
free_passages:
  for (int i = 0; i < NB; i++)
    sw_features_destroy(b[i]);
  for (int i = 0; i < NC; i++)
    sw_features_destroy(c[i]);
out:
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
}

/* The rules from the configuration's health section (percentages to shares). */
static void test_rules(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  sw_health_rules_t r, d;
  sw_health_rules_default(&d);
  sw_health_rules_from_config(cfg, &r);
  CHECK_ABS(r.min_usable_share, d.min_usable_share, 1e-12);
  CHECK_ABS(r.sensitivity_share, 0.10, 1e-12);
  CHECK(r.min_passages == 5);
  /* the defaults as the README gives them, from validation and without a configuration */
  CHECK_ABS(d.min_usable_share, 0.80, 1e-12);
  CHECK_ABS(d.noise_factor, 2.0, 1e-12);
  CHECK_ABS(d.noise_floor_ue, 0.1, 1e-12);
  CHECK_ABS(d.offset_drift_ue_month, 15.0, 1e-12);
  CHECK_ABS(r.noise_floor_ue, 0.1, 1e-12);
  CHECK_ABS(r.offset_drift_ue_month, 15.0, 1e-12);
  cfg->health.min_usable_pct = 90;
  sw_health_rules_from_config(cfg, &r);
  CHECK_ABS(r.min_usable_share, 0.9, 1e-12);
  CHECK_STR(sw_health_reason_name(SW_HEALTH_OFFSET_DRIFT), "offset_drift");
  CHECK(sw_health_fault_kind_of("flat (spread 0 ue)") == 0 &&
        sw_health_fault_kind_of("clipped at 2 ue") == 1);
  CHECK(sw_health_fault_kind_of("something else") == SW_HEALTH_FAULT_KINDS - 1);
  sw_config_destroy(cfg);
}

/* A gauge flagged for its sensitivity alone is not, where the finding at it is classed
 * degradation; one classed a possible gauge fault, or flagged for its noise too, is. */
static void test_explain(void) {
  sw_span_health_t *h = calloc(1, sizeof *h);
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  if (!h || !a) {
    CHECK(h && a);
    free(h), free(a);
    return;
  }
  h->assessed = true;
  h->n = 3;
  const char *ids[3] = {"S01", "S02", "S03"};
  unsigned reasons[3] = {SW_HEALTH_SENSITIVITY_MODEL, SW_HEALTH_SENSITIVITY_NEIGHBOURS,
                         SW_HEALTH_SENSITIVITY_MODEL | SW_HEALTH_NOISE};
  for (size_t m = 0; m < 3; m++) {
    snprintf(h->gauge[m].id, sizeof h->gauge[m].id, "%s", ids[m]);
    h->gauge[m].attention = true;
    h->gauge[m].reasons = reasons[m];
  }
  h->n_attention = 3;
  a->location.n_sensors = 3;
  for (size_t m = 0; m < 3; m++)
    snprintf(a->location.sensor[m].id, sizeof a->location.sensor[m].id, "%s", ids[2 - m]); /* S03 S02 S01 */
  sw_damage_finding_t *f = a->finding;
  f[0].sensor = 2, f[0].alpha_pct = 20, f[0].evidence.cls = SW_FINDING_DEGRADATION; /* at S01 */
  f[1].sensor = 1, f[1].alpha_pct = 30, f[1].evidence.cls = SW_FINDING_GAUGE_FAULT; /* at S02 */
  f[2].sensor = 0, f[2].alpha_pct = 25, f[2].evidence.cls = SW_FINDING_DEGRADATION; /* at S03 */
  a->n_findings = 3;
  sw_span_health_explain(h, a);
  CHECK(!h->gauge[0].attention && h->gauge[0].reasons == 0);
  CHECK_CONTAINS(h->gauge[0].why, "degradation located here (degree 20.0 %");
  CHECK(h->gauge[1].attention && h->gauge[1].reasons == SW_HEALTH_SENSITIVITY_NEIGHBOURS);
  CHECK(h->gauge[2].attention && (h->gauge[2].reasons & SW_HEALTH_NOISE));
  CHECK(h->n_attention == 2);
  free(h);
  free(a);
}

int main(void) {
  test_slope();
  test_passage_sensitivity();
  test_span_health();
  test_rules();
  test_explain();
  return check_summary();
}
