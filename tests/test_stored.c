/* The stored assessment's codec: the JSON of every version the archive may hold is
 * read (version 1, strainwatch 0.1, written here as it wrote it: no "schema" key),
 * the current writer's JSON reads back to the assessment it came from, and what is
 * not an assessment, or of a newer schema, is refused with a message. */
#include <jansson.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

/* An assessment as strainwatch 0.1 stored it (assessments.result): keys in its
 * order, numbers as it printed them, one finding with an interval and one whose
 * degree was not estimated (nulls), one informative check. */
static const char *const v1_text =
    "{\"span\":2,\"baseline\":\"2026-09\",\"calibrated\":true,\"passages\":30,\"passages_used\":28,"
    "\"passages_unmatched\":2,\"passages_rejected\":1,\"baseline_passages\":30,\"f1_hz\":8.1142,"
    "\"f1_spread_hz\":0.0123,\"f1_baseline_hz\":8.158,\"f1_change_pct\":-0.539,\"f1_z\":-4.2,"
    "\"f1_significant\":true,\"damping_ratio\":0.0201,\"free_vibration_weak\":3,\"f1_from_weak\":false,"
    "\"d_max_mm\":1.734,\"code_checks\":["
    "{\"code\":\"TB10621-f\",\"name\":\"f1 lower limit\",\"quantity\":\"frequency\",\"limit\":3.81,"
    "\"value\":8.11,\"margin\":1.13,\"evaluated\":true,\"informative\":false,\"pass\":true,\"source\":\"x\"},"
    "{\"code\":\"EN1991-2-band\",\"name\":\"band\",\"quantity\":\"frequency\",\"limit\":7.18,\"value\":8.11,"
    "\"margin\":-0.13,\"evaluated\":true,\"informative\":true,\"pass\":false,\"source\":\"y\"},"
    "{\"code\":\"TB10621-d\",\"name\":\"deflection\",\"quantity\":\"deflection\",\"limit\":0.0197,"
    "\"value\":null,\"margin\":null,\"evaluated\":false,\"informative\":false,\"pass\":null,\"source\":\"z\"}"
    "],"
    "\"located\":true,\"damage\":["
    "{\"sensor\":\"S17\",\"x_m\":16.3,\"delta_strain_ue\":4.1,\"change_pct\":29.1,\"z_score\":31.0,"
    "\"beta_pct\":null,\"alpha_pct\":29.8,\"alpha_ci_pct\":[28.7,30.9],\"alpha_basis\":\"quasi-static "
    "strain\"},"
    "{\"sensor\":\"S05\",\"x_m\":null,\"alpha_pct\":null,\"alpha_ci_pct\":null}],"
    "\"condition\":\"alert\",\"condition_reasons\":\"degradation degree 29.8 % reaches the alert level 25 "
    "%\"}";

static void test_version_1(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  CHECK(sw_assessment_from_json(&ctx, v1_text, "v1", &s) == SW_OK);
  CHECK(s.schema == 1);
  CHECK(s.span == 2);
  CHECK_STR(s.baseline, "2026-09");
  CHECK(s.has_condition && s.condition == SW_CONDITION_ALERT);
  CHECK(s.has_reasons && strstr(s.reasons, "alert level 25 %") != NULL);
  CHECK_ABS(s.f1_hz, 8.1142, 0);
  CHECK_ABS(s.d_max_mm, 1.734, 0);
  CHECK(s.n_checks == 3);
  if (s.n_checks == 3) {
    CHECK_STR(s.check[0].code, "TB10621-f");
    CHECK(s.check[0].has_quantity && s.check[0].quantity == SW_CHECK_FREQUENCY && !s.check[0].informative);
    CHECK(s.check[1].informative);
    CHECK(s.check[2].quantity == SW_CHECK_DEFLECTION);
    CHECK_ABS(s.check[2].limit, 0.0197, 0);
  }
  CHECK(s.n_findings == 2);
  if (s.n_findings == 2) {
    CHECK(s.finding[0].has_sensor);
    CHECK_STR(s.finding[0].sensor, "S17");
    CHECK_ABS(s.finding[0].x_m, 16.3, 0);
    CHECK_ABS(s.finding[0].alpha_pct, 29.8, 0);
    CHECK_ABS(s.finding[0].alpha_lo_pct, 28.7, 0);
    CHECK_ABS(s.finding[0].alpha_hi_pct, 30.9, 0);
    CHECK_STR(s.finding[1].sensor, "S05");
    CHECK(isnan(s.finding[1].x_m) && isnan(s.finding[1].alpha_pct));
    CHECK(isnan(s.finding[1].alpha_lo_pct) && isnan(s.finding[1].alpha_hi_pct));
  }
  sw_stored_assessment_free(&s);
  /* nothing found, no frequency: a span's quiet month in version 1 */
  CHECK(sw_assessment_from_json(
            &ctx,
            "{\"span\":1,\"baseline\":\"2026-W40\",\"f1_hz\":null,\"d_max_mm\":null,"
            "\"code_checks\":[],\"damage\":[],\"condition\":\"good\",\"condition_reasons\":\"\"}",
            "quiet", &s) == SW_OK);
  CHECK(s.schema == 1 && s.span == 1 && s.condition == SW_CONDITION_GOOD && s.n_findings == 0 && !s.finding);
  CHECK(isnan(s.f1_hz) && isnan(s.d_max_mm));
  sw_stored_assessment_free(&s);
}

/* Version 2 (the "schema" key; the unmatched passages counting the measured trains
 * too): read as such. */
static void test_version_2(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  const char *v2 = "{\"schema\":2,\"span\":1,\"baseline\":\"2026-09\",\"passages\":12,\"passages_used\":9,"
                   "\"passages_unmatched\":3,\"passages_rejected\":0,\"f1_hz\":8.01,\"d_max_mm\":0.4,"
                   "\"code_checks\":[],\"damage\":[],\"condition\":\"good\",\"condition_reasons\":\"\"}";
  CHECK(sw_assessment_from_json(&ctx, v2, "v2", &s) == SW_OK);
  CHECK(s.schema == 2 && s.span == 1 && s.has_condition && s.condition == SW_CONDITION_GOOD);
  CHECK_ABS(s.f1_hz, 8.01, 0);
  sw_stored_assessment_free(&s);
}

/* Version 4 (β from medians of trusted free vibrations, mostly null; no
 * "strain_mode"): read as such, its finding's α kept. */
static void test_version_4(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  const char *v4 = "{\"schema\":4,\"span\":2,\"baseline\":\"2026-09\",\"f1_hz\":8.11,\"d_max_mm\":0.36,"
                   "\"code_checks\":[],\"damage\":[{\"sensor\":\"S05\",\"x_m\":4.3,\"beta_pct\":null,"
                   "\"beta_basis\":\"too few trusted free vibrations: not computed\",\"alpha_pct\":15.1,"
                   "\"alpha_ci_pct\":[13.6,16.6],\"alpha_from_beta_pct\":null}],\"condition\":\"watch\","
                   "\"condition_reasons\":\"\"}";
  CHECK(sw_assessment_from_json(&ctx, v4, "v4", &s) == SW_OK);
  CHECK(s.schema == 4 && s.n_findings == 1);
  if (s.n_findings == 1) CHECK_ABS(s.finding[0].alpha_pct, 15.1, 0);
  CHECK(s.n_fatigue == 0 && s.fatigue_governing == SIZE_MAX); /* before issue 20: none */
  CHECK(!s.has_loads && isnan(s.loads.max_axle_kN));          /* before issue 21: none */
  sw_stored_assessment_free(&s);
}

/* A span assessment made by hand, written by the codec and read back. */
static void test_round_trip(void) {
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  CHECK(a != NULL);
  if (!a) return;
  a->span = 3;
  a->n_passages = 31;
  a->n_used = 26;
  a->n_left_out = 2;
  a->n_base = 30;
  a->have_frequency = true;
  a->freq.f1_hz = 7.25;
  a->freq.base_f1_hz = 7.5;
  a->freq.change = -1.0 / 30;
  a->d_max_m = 2.0625e-3;
  a->n_checks = 1;
  a->checks[0] = (sw_code_check_t){.code = "DE",
                                   .name = "L/1700",
                                   .source = "s",
                                   .quantity = SW_CHECK_DEFLECTION,
                                   .limit = 31.5 / 1700,
                                   .value = 2.0625e-3,
                                   .evaluated = true,
                                   .pass = true};
  a->located = true;
  a->location.n_sensors = 2;
  snprintf(a->location.sensor[0].id, SW_ID_MAX, "S01");
  snprintf(a->location.sensor[1].id, SW_ID_MAX, "S09");
  a->beta_ref = SIZE_MAX;
  a->n_findings = 1;
  a->finding[0] = (sw_damage_finding_t){.sensor = 1,
                                        .x_m = 8.3,
                                        .beta_pct = NAN,
                                        .beta_sigma_pct = NAN,
                                        .alpha_pct = 12.5,
                                        .alpha_lo_pct = 10.25,
                                        .alpha_hi_pct = 14.75,
                                        .alpha_basis = "quasi-static strain"};
  a->finding[0].alpha_beta.alpha_pct = a->finding[0].alpha_beta.lo_pct = a->finding[0].alpha_beta.hi_pct =
      NAN;
  a->finding[0].alpha_strain.alpha_pct = 12.5;
  a->finding[0].alpha_strain.lo_pct = 10.25;
  a->finding[0].alpha_strain.hi_pct = 14.75;
  a->condition = SW_CONDITION_WATCH;
  snprintf(a->why, sizeof a->why, "degradation degree 12.5 %% reaches the watch level 10 %%");
  /* the joint strain modes: β at S01 against S09, which is the reference */
  a->mode.fitted = true;
  snprintf(a->mode.reference, SW_ID_MAX, "S09");
  a->mode.n_base = 30, a->mode.n_period = 29, a->mode.n_period_left_out = 2;
  a->mode.z_family = 2.2414;
  a->mode.max_halfwidth_pct = 7.5;
  a->mode.n_sensors = 2;
  a->mode.sensor[0] = (sw_strain_mode_sensor_t){"S01", 0.3, 0.25, 0.01, 0.3, 0.02, 20, 9, 20.0 / 9};
  a->mode.sensor[1] = (sw_strain_mode_sensor_t){"S09", 8.3, 1, 0, 1, 0, NAN, NAN, NAN};
  a->finding[0].beta_pct = 20;
  a->finding[0].beta_sigma_pct = 9;
  a->finding[0].beta_dof = INFINITY;
  a->finding[0].beta_alpha_halfwidth_pct = 11.5;

  /* two fatigue details: the second governs, its life capped */
  a->fatigue.n = 2;
  a->fatigue.governing = 1;
  for (int k = 0; k < 2; k++) {
    sw_fatigue_detail_result_t *r = &a->fatigue.detail[k];
    snprintf(r->name, sizeof r->name, k ? "tendon" : "bar");
    r->damage_period = k ? 1.5e-9 : 2.5e-12;
    r->damage_total = 4 * r->damage_period;
    r->equivalent_range_MPa = k ? 3.25 : 0.5;
    r->remaining_life_years = k ? 812.5 : 1000;
    r->life_capped = k == 0;
    r->counted = 3;
    sw_fatigue_counts_add_cycle(&r->histogram, 3.5, 2);
    sw_fatigue_counts_add_cycle(&r->histogram, 3.52, 0.5);
    sw_fatigue_counts_add_cycle(&r->histogram, 40, 1);
  }
  json_t *j = sw_assessment_to_json(a, "2026-10", NULL, 2);
  CHECK(j != NULL);
  json_t *fj = json_object_get(j, "fatigue"), *f1 = json_array_get(json_object_get(fj, "details"), 1);
  CHECK_STR(json_string_value(json_object_get(fj, "governing")), "tendon");
  CHECK(json_array_size(json_object_get(json_object_get(f1, "spectrum"), "count")) ==
        2); /* 3.5, 3.52: one bin */
  CHECK_REL(json_real_value(json_array_get(json_object_get(json_object_get(f1, "spectrum"), "range_MPa"), 0)),
            (2 * 3.5 + 0.5 * 3.52) / 2.5, 1e-15);
  json_t *sm = json_object_get(j, "strain_mode"), *d0 = json_array_get(json_object_get(j, "damage"), 0);
  CHECK(json_is_true(json_object_get(sm, "fitted")));
  CHECK(json_integer_value(json_object_get(sm, "passages")) == 29);
  CHECK(json_integer_value(json_object_get(sm, "passages_left_out")) == 2);
  CHECK(json_array_size(json_object_get(sm, "sensors")) == 2);
  CHECK_ABS(json_real_value(json_object_get(json_array_get(json_object_get(sm, "sensors"), 0), "z")),
            20.0 / 9, 0);
  CHECK(json_is_null(json_object_get(json_array_get(json_object_get(sm, "sensors"), 1), "beta_pct")));
  CHECK(json_is_false(json_object_get(d0, "beta_reported")));
  CHECK(json_is_null(json_object_get(d0, "beta_dof"))); /* infinite: the white-noise covariance */
  const char *basis = json_string_value(json_object_get(d0, "beta_basis"));
  CHECK(basis != NULL);
  if (basis)
    CHECK_CONTAINS(basis, "too uncertain: alpha from beta within +-11.5 points (the rule: at most 7.5)");
  CHECK(json_integer_value(json_object_get(j, "schema")) == SW_ASSESSMENT_SCHEMA);
  CHECK(json_integer_value(json_object_get(j, "passages_rejected")) == 2);
  /* 31 = 26 used + 3 unmatched + 2 left out (measured trains of no baseline layout) */
  CHECK(json_integer_value(json_object_get(j, "passages_used")) == 26);
  CHECK(json_integer_value(json_object_get(j, "passages_unmatched")) == 3);
  CHECK(json_integer_value(json_object_get(j, "passages_left_out")) == 2);
  const char *why = json_string_value(json_object_get(j, "passages_left_out_reason"));
  CHECK(why != NULL);
  if (why) CHECK_CONTAINS(why, "within 0.30 m or 4 standard uncertainties of the difference");
  a->n_left_out = 0;
  json_t *j0 = sw_assessment_to_json(a, "2026-10", NULL, 2);
  CHECK(j0 && json_is_null(json_object_get(j0, "passages_left_out_reason")));
  CHECK(j0 && json_integer_value(json_object_get(j0, "passages_left_out")) == 0);
  json_decref(j0);
  char *text = j ? json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(15)) : NULL;
  json_decref(j);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  CHECK(text && sw_assessment_from_json(&ctx, text, "round trip", &s) == SW_OK);
  free(text);
  CHECK(s.schema == SW_ASSESSMENT_SCHEMA);
  CHECK(s.span == 3);
  CHECK_STR(s.baseline, "2026-10");
  CHECK(s.condition == SW_CONDITION_WATCH);
  CHECK_STR(s.reasons, a->why);
  CHECK_ABS(s.f1_hz, 7.25, 0);
  CHECK_ABS(s.d_max_mm, 2.0625, 0); /* stored in mm */
  CHECK(s.n_checks == 1 && s.check[0].quantity == SW_CHECK_DEFLECTION);
  CHECK_REL(s.check[0].limit, 31.5 / 1700, 1e-14); /* 15 significant digits */
  CHECK(s.n_findings == 1);
  if (s.n_findings == 1) {
    CHECK_STR(s.finding[0].sensor, "S09"); /* the finding's sensor by its index in the location */
    CHECK_ABS(s.finding[0].x_m, 8.3, 0);
    CHECK_ABS(s.finding[0].alpha_pct, 12.5, 0);
    CHECK_ABS(s.finding[0].alpha_lo_pct, 10.25, 0);
    CHECK_ABS(s.finding[0].alpha_hi_pct, 14.75, 0);
  }
  CHECK(s.n_fatigue == 2 && s.fatigue_governing == 1);
  CHECK_STR(s.fatigue[1].name, "tendon");
  CHECK_ABS(s.fatigue[1].damage_total, 6e-9, 1e-24);
  CHECK_ABS(s.fatigue[1].remaining_life_years, 812.5, 0);
  CHECK(!s.fatigue[1].life_capped && s.fatigue[0].life_capped);
  CHECK_ABS(s.fatigue[0].equivalent_range_MPa, 0.5, 0);
  sw_stored_assessment_free(&s);
  free(a);
}

/* The period's loads (issue 21) written and read back: two types, 30 and 10 weighed; the
 * heaviest axle 171.5 kN over a 170 kN limit, vehicle 64.25 t without one; every bogie
 * joined. */
static void test_loads_round_trip(void) {
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  if (!a) abort();
  a->have_loads = true;
  sw_load_stats_t *l = &a->loads;
  l->passages = 41, l->weighed = 40, l->trusted = 39, l->n_types = 2, l->n_bins = 3;
  l->bin_lo_t = 380, l->bin_width_t = 5, l->axle_limit_kN = 170, l->heavy_bogie_pct = 7;
  l->type[0] = (sw_load_type_t){"CRH2", 31, 30, 29, 420.5, 6.25, 400, 436, {10, 15, 5}};
  l->type[1] = (sw_load_type_t){"CRH380A", 10, 10, 10, 460.25, 4, 450, 470, {0, 4, 6}};
  l->n_heaviest_axles = l->n_heaviest_vehicles = 1, l->axles_over_limit = 1, l->heavy_bogies = 2;
  l->heaviest_axle[0] = (sw_load_axle_t){"P7", "2026-11-03T08:15:02Z", "CRH2", 3, 1, 171.5, 2.5, true};
  l->heaviest_vehicle[0] = (sw_load_vehicle_t){"P7", "2026-11-03T08:15:02Z", "CRH2", 1, 64.25, 0.5, false};
  l->axle_pairs = l->axle_pairs_joined = 640;
  snprintf(l->imbalance_statement, sizeof l->imbalance_statement,
           "not observable: the data separated no bogie's axles");
  json_t *j = sw_assessment_to_json(a, "2026-10", NULL, 0);
  CHECK(j != NULL);
  json_t *lj = json_object_get(j, "loads"), *t1 = json_array_get(json_object_get(lj, "types"), 1);
  CHECK(json_integer_value(json_object_get(lj, "weighed")) == 40);
  CHECK(json_is_null(json_object_get(lj, "vehicle_limit_t"))); /* 0: no limit */
  CHECK_ABS(json_real_value(json_object_get(lj, "axle_limit_kN")), 170, 0);
  CHECK_STR(json_string_value(json_object_get(t1, "train")), "CRH380A");
  CHECK_ABS(json_real_value(json_object_get(t1, "mean_mass_t")), 460.25, 0);
  CHECK(json_array_size(json_object_get(t1, "histogram")) == 3);
  CHECK(json_integer_value(json_array_get(json_object_get(t1, "histogram"), 2)) == 6);
  CHECK_ABS(json_real_value(json_object_get(json_object_get(lj, "histogram"), "bin_lo_t")), 380, 0);
  CHECK(
      json_is_true(json_object_get(json_array_get(json_object_get(lj, "heaviest_axles"), 0), "over_limit")));
  CHECK(json_is_false(json_object_get(json_object_get(lj, "imbalance"), "observable")));
  char *text = j ? json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(15)) : NULL;
  json_decref(j);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  CHECK(text && sw_assessment_from_json(&ctx, text, "loads round trip", &s) == SW_OK);
  free(text);
  CHECK(s.has_loads && s.loads.weighed == 40);
  CHECK_REL(s.loads.mean_mass_t, (30 * 420.5 + 10 * 460.25) / 40, 1e-14);
  CHECK_ABS(s.loads.max_axle_kN, 171.5, 0);
  CHECK_ABS(s.loads.max_vehicle_t, 64.25, 0);
  CHECK(s.loads.axles_over_limit == 1 && s.loads.vehicles_over_limit == 0 && s.loads.heavy_bogies == 2);
  sw_stored_assessment_free(&s);
  free(a);
}

/* The gauges' health (issue 24): sensors[] and health written, read back; an
 * assessment without them (every one stored before) has no health. */
static void test_health_round_trip(void) {
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  if (!a) abort();
  sw_span_health_t *h = &a->health;
  h->assessed = true;
  h->time_s = 1790000000;
  h->n = 2;
  h->n_attention = 1;
  sw_health_rules_default(&h->rules);
  snprintf(h->load_basis, sizeof h->load_basis, "nominal loads");
  h->gauge[0] = (sw_gauge_health_t){.id = "S04",
                                    .usable_share = 1,
                                    .offset_ue = 1.5,
                                    .noise_ue = 0.5,
                                    .sensitivity_model = 0.99,
                                    .sensitivity_neighbours = NAN};
  h->gauge[1] = (sw_gauge_health_t){.id = "S05",
                                    .n_passages = 30,
                                    .n_usable = 27,
                                    .usable_share = 0.9,
                                    .offset_ue = -2,
                                    .noise_ue = 1.5,
                                    .noise_baseline_ue = 0.5,
                                    .sensitivity_model = 1.01,
                                    .sensitivity_neighbours = 1.02,
                                    .attention = true,
                                    .reasons = SW_HEALTH_NOISE,
                                    .why = "noise 1.50 ue, 3.0 x the baseline's 0.50 ue"};
  h->gauge[1].faults[sw_health_fault_kind_of("dropout: one value")] = 3;
  json_t *j = sw_assessment_to_json(a, "2026-09", NULL, 0);
  json_t *g1 = json_array_get(json_object_get(j, "sensors"), 1);
  CHECK(json_array_size(json_object_get(j, "sensors")) == 2);
  CHECK_STR(json_string_value(json_object_get(g1, "id")), "S05");
  CHECK(json_integer_value(json_object_get(json_object_get(g1, "unusable"), "dropout")) == 3);
  CHECK_STR(json_string_value(json_array_get(json_object_get(g1, "attention_reasons"), 0)), "noise");
  CHECK(json_is_null(
      json_object_get(json_array_get(json_object_get(j, "sensors"), 0), "sensitivity_neighbours")));
  CHECK(json_integer_value(json_object_get(json_object_get(j, "health"), "n_attention")) == 1);
  char *text = j ? json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(15)) : NULL;
  json_decref(j);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  CHECK(text && sw_assessment_from_json(&ctx, text, "health round trip", &s) == SW_OK);
  free(text);
  CHECK(s.has_health && s.health_time_s == 1790000000 && s.n_sensors == 2 && s.n_attention == 1);
  if (s.n_sensors == 2) {
    CHECK_STR(s.sensor[1].id, "S05");
    CHECK(s.sensor[1].attention && !s.sensor[0].attention);
    CHECK_ABS(s.sensor[1].noise_ue, 1.5, 0);
    CHECK_ABS(s.sensor[1].usable_share, 0.9, 0);
    CHECK(isnan(s.sensor[0].sensitivity_neighbours));
    CHECK_STR(s.sensor[1].why, "noise 1.50 ue, 3.0 x the baseline's 0.50 ue");
  }
  sw_stored_assessment_free(&s);
  CHECK(sw_assessment_from_json(&ctx, "{\"schema\":5,\"span\":2}", "no health", &s) == SW_OK);
  CHECK(!s.has_health && s.n_sensors == 0);
  sw_stored_assessment_free(&s);
  free(a);
}

static void test_refused(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_stored_assessment_t s;
  CHECK(sw_assessment_from_json(&ctx, "{\"schema\":99,\"span\":1}", "bridge b, span 1, 2026-11", &s) ==
        SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "bridge b, span 1, 2026-11 has schema 99");
  sw_ctx_init(&ctx);
  CHECK(sw_assessment_from_json(&ctx, "[1, 2]", "bridge b, span 2, 2026-11", &s) == SW_EDATA);
  CHECK_STR(ctx.msg, "the stored assessment of bridge b, span 2, 2026-11 is not readable");
  sw_ctx_init(&ctx);
  CHECK(sw_assessment_from_json(&ctx, "{\"span\":1,", "cut", &s) == SW_EDATA);
  sw_ctx_init(&ctx);
  CHECK(sw_assessment_from_json(&ctx, "{\"schema\":\"2\"}", "text schema", &s) == SW_EDATA);
}

int main(void) {
  test_version_1();
  test_version_2();
  test_version_4();
  test_round_trip();
  test_loads_round_trip();
  test_health_round_trip();
  test_refused();
  return check_summary();
}
