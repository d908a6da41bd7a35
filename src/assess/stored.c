/* The stored assessment of a span and period: its one owner. The JSON that goes
 * into the archive's assessments.result, the report's assessment.json and the
 * templates' variables is written here and read back here, with its version in the
 * data ("schema"); every version the archive may hold is read (docs/architecture.md,
 * "The assessment's versions"). */
#include <jansson.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"

static json_t *interval(double lo, double hi) {
  return isfinite(lo) && isfinite(hi) ? json_pack("[ff]", lo, hi) : json_null();
}

/* How β of finding d came about, in words. */
static void beta_basis(const sw_span_assessment_t *a, const sw_damage_finding_t *d, char *buf, size_t n) {
  const sw_strain_mode_t *m = &a->mode;
  if (!m->fitted)
    snprintf(buf, n, "not computed: %s", m->why);
  else if (!isfinite(d->beta_pct))
    snprintf(buf, n, "not computed: no reference sensor with a shape");
  else if (d->beta_reported)
    snprintf(buf, n, "joint strain modes of %zu period and %zu baseline passages", m->n_period, m->n_base);
  else if (isfinite(d->beta_alpha_halfwidth_pct))
    snprintf(
        buf, n,
        "too uncertain: alpha from beta within +-%.1f points (the rule: at most %.1f), from %zu period and "
        "%zu baseline passages",
        d->beta_alpha_halfwidth_pct, m->max_halfwidth_pct, m->n_period, m->n_base);
  else
    snprintf(buf, n, "no alpha from beta: the calibration has no curve against reference %s",
             d->beta_reference);
}

/* The joint first strain modes and β at every sensor ("strain_mode"). */
static json_t *strain_mode_json(const sw_strain_mode_t *m) {
  json_t *o = json_object();
  json_object_set_new(o, "fitted", json_boolean(m->fitted));
  json_object_set_new(o, "why", m->fitted ? json_null() : json_string(m->why));
  if (!m->fitted) return o;
  json_object_set_new(o, "reference", json_string(m->reference));
  json_object_set_new(o, "passages", json_integer((json_int_t)m->n_period));
  json_object_set_new(o, "baseline_passages", json_integer((json_int_t)m->n_base));
  json_object_set_new(o, "passages_left_out", json_integer((json_int_t)m->n_period_left_out));
  json_object_set_new(o, "baseline_passages_left_out", json_integer((json_int_t)m->n_base_left_out));
  json_object_set_new(o, "mac", assess_json_num(m->mac));
  json_object_set_new(o, "z_family", assess_json_num(m->z_family));
  json_object_set_new(o, "sensors_beyond", json_integer((json_int_t)m->n_beyond));
  json_object_set_new(o, "beta_max_halfwidth_pct", assess_json_num(m->max_halfwidth_pct));
  json_t *arr = json_array();
  for (size_t j = 0; j < m->n_sensors; j++) {
    const sw_strain_mode_sensor_t *e = &m->sensor[j];
    json_t *s = json_object();
    json_object_set_new(s, "sensor", json_string(e->id));
    json_object_set_new(s, "x_m", assess_json_num(e->x_m));
    json_object_set_new(s, "phi_baseline", assess_json_num(e->phi_base));
    json_object_set_new(s, "phi_baseline_sigma", assess_json_num(e->phi_base_sigma));
    json_object_set_new(s, "phi", assess_json_num(e->phi_period));
    json_object_set_new(s, "phi_sigma", assess_json_num(e->phi_period_sigma));
    json_object_set_new(s, "beta_pct", assess_json_num(e->beta_pct));
    json_object_set_new(s, "beta_sigma_pct", assess_json_num(e->beta_sigma_pct));
    json_object_set_new(s, "z", assess_json_num(e->z));
    json_array_append_new(arr, s);
  }
  json_object_set_new(o, "sensors", arr);
  return o;
}

/* The period's histogram of a detail: the bins with cycles, each as its mean range
 * and count. */
static json_t *spectrum_json(const sw_fatigue_counts_t *h) {
  json_t *range = json_array(), *count = json_array();
  for (size_t b = 0; b < SW_FATIGUE_BINS; b++) {
    if (!(h->count[b] > 0)) continue;
    json_array_append_new(range, json_real(h->range_sum_MPa[b] / h->count[b]));
    json_array_append_new(count, json_real(h->count[b]));
  }
  return json_pack("{s:o,s:o}", "range_MPa", range, "count", count);
}

/* One line of a finding's evidence (issue 24), null when it was not computed. */
static json_t *evidence_line_json(const sw_evidence_line_t *l, const char *alternative) {
  if (!l->available) return json_null();
  json_t *o = json_object();
  json_object_set_new(o, "predicted_pct", assess_json_num(l->predicted));
  json_object_set_new(o, "observed_pct", assess_json_num(l->observed));
  json_object_set_new(o, "sigma_pct", assess_json_num(l->sigma_obs));
  json_object_set_new(o, "sigma_with_prediction_pct", assess_json_num(l->sigma));
  json_object_set_new(o, "z_as_predicted", assess_json_num(l->z_predicted));
  json_object_set_new(o, "alternative", json_string(alternative));
  json_object_set_new(o, "alternative_pct", assess_json_num(l->alt));
  json_object_set_new(o, "z_alternative", assess_json_num(l->z_alt));
  json_object_set_new(o, "independent", json_boolean(l->independent));
  json_object_set_new(o, "resolvable", json_boolean(l->resolvable));
  json_object_set_new(o, "weighed", json_boolean(l->weighed));
  return o;
}

/* A finding's evidence of gauge fault or degradation (README, "Gauge fault or degradation"). */
static json_t *evidence_json(const sw_fault_evidence_t *e) {
  json_t *o = json_object();
  json_object_set_new(o, "frequency", evidence_line_json(&e->frequency, "no change"));
  json_object_set_new(o, "deflection", evidence_line_json(&e->deflection, "no change"));
  json_object_set_new(o, "strain_mode",
                      evidence_line_json(&e->strain_mode, "beta equal to the strain change"));
  json_object_set_new(o, "redundant_gauge", e->redundant_id[0] ? json_string(e->redundant_id) : json_null());
  json_object_set_new(o, "redundant", evidence_line_json(&e->redundant, "no change"));
  json_object_set_new(o, "alpha_resolvable_pct", assess_json_num(e->alpha_resolvable_pct));
  json_object_set_new(o, "log_likelihood_ratio", assess_json_num(e->log_ratio));
  return o;
}

/* The span's fatigue block: every detail's counting, damage and life. */
static json_t *fatigue_json(const sw_fatigue_assessment_t *fa) {
  json_t *jd = json_array();
  for (size_t k = 0; k < fa->n; k++) {
    const sw_fatigue_detail_result_t *r = &fa->detail[k];
    json_t *o = json_object();
    json_object_set_new(o, "name", json_string(r->name));
    json_object_set_new(o, "curve", json_string(r->curve));
    json_object_set_new(o, "curve_name", json_string(r->curve_name));
    json_object_set_new(o, "curve_source", json_string(r->curve_source));
    json_object_set_new(o, "gamma_M", json_real(r->sn.gamma_M));
    json_object_set_new(o, "gamma_F", json_real(r->sn.gamma_F));
    json_object_set_new(o, "E_Pa", assess_json_num(r->E_Pa));
    json_object_set_new(o, "path", json_string(r->path));
    json_object_set_new(o, "passages", json_integer((json_int_t)r->passages));
    json_object_set_new(o, "passages_counted", json_integer((json_int_t)r->counted));
    json_object_set_new(o, "passages_counted_total", json_integer((json_int_t)r->passages_total));
    json_object_set_new(o, "cycles", json_real(r->cycles));
    json_object_set_new(o, "max_range_MPa", json_real(r->max_range_MPa));
    json_object_set_new(o, "damage_period", assess_json_num(r->damage_period));
    json_object_set_new(o, "damage_total", assess_json_num(r->damage_total));
    json_object_set_new(o, "damage_per_year", assess_json_num(r->damage_per_year));
    json_object_set_new(o, "equivalent_range_MPa", assess_json_num(r->equivalent_range_MPa));
    json_object_set_new(o, "remaining_life_years", assess_json_num(r->remaining_life_years));
    json_object_set_new(o, "remaining_life_capped", json_boolean(r->life_capped));
    json_object_set_new(o, "spectrum", spectrum_json(&r->histogram));
    json_array_append_new(jd, o);
  }
  json_t *o = json_object();
  bool g = fa->governing < fa->n;
  json_object_set_new(o, "governing", g ? json_string(fa->detail[fa->governing].name) : json_null());
  json_object_set_new(o, "equivalent_cycles", json_real(SW_FATIGUE_N_EQ));
  json_object_set_new(o, "traffic_basis", json_string(fa->basis));
  json_object_set_new(o, "traffic_growth", json_real(fa->traffic_growth));
  json_object_set_new(o, "life_cap_years", json_real(fa->life_cap_years));
  json_object_set_new(o, "watch", json_boolean(fa->watch));
  json_object_set_new(o, "reasons", json_string(fa->why));
  json_object_set_new(o, "details", jd);
  return o;
}

/* A limit (0: none) as a number or null. */
static json_t *limit_json(double v) { return v > 0 ? json_real(v) : json_null(); }

/* The flags of a loads list: where (1-based numbers; an axle 0 is a bogie's flag) and by
 * how much. */
static json_t *load_flags_json(const sw_load_flag_t *f, size_t n, bool axle) {
  json_t *arr = json_array();
  for (size_t i = 0; i < n && i < SW_LOADS_MAX_LISTED; i++) {
    json_t *o =
        json_pack("{s:s,s:s,s:s,s:i,s:i}", "passage", f[i].passage, "start_utc", f[i].start_utc, "train",
                  f[i].train, "vehicle", (json_int_t)f[i].vehicle, "bogie", (json_int_t)f[i].bogie);
    if (axle) json_object_set_new(o, "axle", json_integer((json_int_t)f[i].axle));
    json_object_set_new(o, "excess_pct", assess_json_num(f[i].excess_pct));
    json_object_set_new(o, "z", isinf(f[i].z) ? json_null() : assess_json_num(f[i].z));
    json_array_append_new(arr, o);
  }
  return arr;
}

/* Per train type its counts, train masses and histogram counts. */
static json_t *load_types_json(const sw_load_stats_t *l) {
  json_t *arr = json_array();
  for (size_t k = 0; k < l->n_types; k++) {
    const sw_load_type_t *t = &l->type[k];
    json_t *h = json_array();
    for (size_t b = 0; b < l->n_bins; b++)
      json_array_append_new(h, json_integer((json_int_t)t->hist[b]));
    json_t *o = json_pack("{s:s,s:i,s:i,s:i}", "train", t->train, "passages", (json_int_t)t->passages,
                          "weighed", (json_int_t)t->weighed, "trusted", (json_int_t)t->trusted);
    json_object_set_new(o, "mean_mass_t", assess_json_num(t->mean_t));
    json_object_set_new(o, "sd_mass_t", assess_json_num(t->sd_t));
    json_object_set_new(o, "min_mass_t", assess_json_num(t->min_t));
    json_object_set_new(o, "max_mass_t", assess_json_num(t->max_t));
    json_object_set_new(o, "histogram", h);
    json_array_append_new(arr, o);
  }
  return arr;
}

/* The heaviest axles and vehicles. */
static json_t *heaviest_json(const sw_load_stats_t *l, bool axles) {
  json_t *arr = json_array();
  size_t n = axles ? l->n_heaviest_axles : l->n_heaviest_vehicles;
  for (size_t i = 0; i < n; i++) {
    json_t *o;
    if (axles) {
      const sw_load_axle_t *e = &l->heaviest_axle[i];
      o = json_pack("{s:s,s:s,s:s,s:i,s:i}", "passage", e->passage, "start_utc", e->start_utc, "train",
                    e->train, "axle", (json_int_t)e->axle, "vehicle", (json_int_t)e->vehicle);
      json_object_set_new(o, "load_kN", assess_json_num(e->load_kN));
      json_object_set_new(o, "load_u_kN", assess_json_num(e->load_u_kN));
      json_object_set_new(o, "over_limit", json_boolean(e->over_limit));
    } else {
      const sw_load_vehicle_t *e = &l->heaviest_vehicle[i];
      o = json_pack("{s:s,s:s,s:s,s:i}", "passage", e->passage, "start_utc", e->start_utc, "train", e->train,
                    "vehicle", (json_int_t)e->vehicle);
      json_object_set_new(o, "mass_t", assess_json_num(e->mass_t));
      json_object_set_new(o, "mass_u_t", assess_json_num(e->mass_u_t));
      json_object_set_new(o, "over_limit", json_boolean(e->over_limit));
    }
    json_array_append_new(arr, o);
  }
  return arr;
}

/* The span's loads block (issue 21): the period's load statistics. */
static json_t *loads_json(const sw_load_stats_t *l) {
  json_t *o =
      json_pack("{s:i,s:i,s:i,s:i}", "passages", (json_int_t)l->passages, "weighed", (json_int_t)l->weighed,
                "trusted", (json_int_t)l->trusted, "types_left_out", (json_int_t)l->types_left_out);
  json_object_set_new(o, "trusted_u_pct", json_real(l->trusted_u_pct));
  json_object_set_new(o, "heavy_bogie_pct", json_real(l->heavy_bogie_pct));
  json_object_set_new(o, "imbalance_pct", json_real(l->imbalance_pct));
  json_object_set_new(o, "axle_limit_kN", limit_json(l->axle_limit_kN));
  json_object_set_new(o, "vehicle_limit_t", limit_json(l->vehicle_limit_t));
  json_object_set_new(o, "types", load_types_json(l));
  json_object_set_new(o, "histogram",
                      json_pack("{s:o,s:o,s:i}", "bin_lo_t", l->n_bins ? json_real(l->bin_lo_t) : json_null(),
                                "bin_width_t", l->n_bins ? json_real(l->bin_width_t) : json_null(), "bins",
                                (json_int_t)l->n_bins));
  json_object_set_new(o, "axles_weighed", json_integer((json_int_t)l->axles));
  json_object_set_new(o, "vehicles_weighed", json_integer((json_int_t)l->vehicles));
  json_object_set_new(o, "axles_over_limit", json_integer((json_int_t)l->axles_over_limit));
  json_object_set_new(o, "vehicles_over_limit", json_integer((json_int_t)l->vehicles_over_limit));
  json_object_set_new(o, "heaviest_axles", heaviest_json(l, true));
  json_object_set_new(o, "heaviest_vehicles", heaviest_json(l, false));
  json_object_set_new(o, "heavy_bogies",
                      json_pack("{s:i,s:i,s:o}", "count", (json_int_t)l->heavy_bogies, "passages",
                                (json_int_t)l->passages_flagged, "flags",
                                load_flags_json(l->heavy_bogie, l->heavy_bogies, false)));
  json_t *im = json_pack("{s:b,s:s,s:i,s:i,s:i}", "observable", l->imbalance_observable, "statement",
                         l->imbalance_statement, "axle_pairs", (json_int_t)l->axle_pairs, "axle_pairs_joined",
                         (json_int_t)l->axle_pairs_joined, "count", (json_int_t)l->imbalanced);
  json_object_set_new(im, "axles", load_flags_json(l->imbalance, l->imbalanced, true));
  json_object_set_new(o, "imbalance", im);
  return o;
}

/* A gauge's unusable passages by kind ({"flat": 3, ...}; the kinds with none left out). */
static json_t *unusable_json(const sw_gauge_health_t *g) {
  json_t *o = json_object();
  for (size_t k = 0; k < SW_HEALTH_FAULT_KINDS; k++)
    if (g->faults[k]) json_object_set_new(o, sw_health_fault_kind(k), json_integer((json_int_t)g->faults[k]));
  return o;
}

/* One gauge of the sensors[] array (issue 24). */
static json_t *gauge_json(const sw_gauge_health_t *g) {
  json_t *o = json_object(), *r = json_array();
  for (unsigned b = 1; b < 1u << SW_HEALTH_N_REASONS; b <<= 1)
    if (g->reasons & b) json_array_append_new(r, json_string(sw_health_reason_name((sw_health_reason_t)b)));
  json_object_set_new(o, "id", json_string(g->id));
  json_object_set_new(o, "x_m", assess_json_num(g->x_m));
  json_object_set_new(o, "passages", json_integer((json_int_t)g->n_passages));
  json_object_set_new(o, "usable", json_integer((json_int_t)g->n_usable));
  json_object_set_new(o, "usable_share", assess_json_num(g->usable_share));
  json_object_set_new(o, "unusable", unusable_json(g));
  json_object_set_new(o, "offset_ue", assess_json_num(g->offset_ue));
  json_object_set_new(o, "offset_baseline_ue", assess_json_num(g->offset_baseline_ue));
  json_object_set_new(o, "offset_drift_ue_per_month", assess_json_num(g->offset_drift_ue_per_month));
  json_object_set_new(o, "offset_drift_rel_ue_per_month", assess_json_num(g->offset_drift_rel_ue_per_month));
  json_object_set_new(o, "noise_ue", assess_json_num(g->noise_ue));
  json_object_set_new(o, "noise_baseline_ue", assess_json_num(g->noise_baseline_ue));
  json_object_set_new(o, "sensitivity_model", assess_json_num(g->sensitivity_model));
  json_object_set_new(o, "sensitivity_model_baseline", assess_json_num(g->sensitivity_model_baseline));
  json_object_set_new(o, "sensitivity_neighbours", assess_json_num(g->sensitivity_neighbours));
  json_object_set_new(o, "sensitivity_neighbours_baseline",
                      assess_json_num(g->sensitivity_neighbours_baseline));
  json_t *t = json_object();
  json_object_set_new(t, "periods", json_integer((json_int_t)g->n_periods));
  json_object_set_new(t, "usable_share_per_month", assess_json_num(g->usable_trend_per_month));
  json_object_set_new(t, "offset_ue_per_month", assess_json_num(g->offset_trend_ue_per_month));
  json_object_set_new(t, "noise_ue_per_month", assess_json_num(g->noise_trend_ue_per_month));
  json_object_set_new(t, "sensitivity_model_per_month",
                      assess_json_num(g->sensitivity_model_trend_per_month));
  json_object_set_new(t, "sensitivity_neighbours_per_month",
                      assess_json_num(g->sensitivity_neighbours_trend_per_month));
  json_object_set_new(o, "trend", t);
  json_object_set_new(o, "attention", json_boolean(g->attention));
  json_object_set_new(o, "attention_reasons", r);
  json_object_set_new(o, "attention_why", json_string(g->why));
  return o;
}

/* The health block: the rules, the period's time, the model's scale and load basis. */
static json_t *health_json(const sw_span_health_t *h) {
  const sw_health_rules_t *r = &h->rules;
  json_t *ids = json_array();
  for (size_t m = 0; m < h->n; m++)
    if (h->gauge[m].attention) json_array_append_new(ids, json_string(h->gauge[m].id));
  return json_pack("{s:I,s:o,s:s,s:o,s:I,s:o,s:{s:f,s:f,s:f,s:f,s:f,s:I}}", "time_s", (json_int_t)h->time_s,
                   "model_ratio", assess_json_num(h->model_ratio), "load_basis", h->load_basis,
                   "span_drift_ue_per_month", assess_json_num(h->span_drift_ue_per_month), "n_attention",
                   (json_int_t)h->n_attention, "attention", ids, "rules", "min_usable_pct",
                   100 * r->min_usable_share, "noise_factor", r->noise_factor, "noise_floor_ue",
                   r->noise_floor_ue, "offset_drift_ue_month", r->offset_drift_ue_month, "sensitivity_pct",
                   100 * r->sensitivity_share, "min_passages", (json_int_t)r->min_passages);
}

json_t *sw_assessment_to_json(const sw_span_assessment_t *a, const char *baseline,
                              const sw_span_calibration_t *cal, long long rejected) {
  const sw_frequency_summary_t *fq = &a->freq;
  bool hf = a->have_frequency;
  json_t *js = json_object();
  json_object_set_new(js, "schema", json_integer(SW_ASSESSMENT_SCHEMA));
  json_object_set_new(js, "span", json_integer(a->span));
  json_object_set_new(js, "baseline", json_string(baseline));
  json_object_set_new(js, "calibrated", json_boolean(cal != NULL));
  if (cal) {
    const sw_model_update_t *u = &cal->update;
    json_object_set_new(
        js, "model_update",
        json_pack("{s:o,s:o,s:o,s:o,s:o}", "stiffness_factor", assess_json_num(u->stiffness_factor),
                  "mass_kg_m", assess_json_num(u->mass_kg_m), "f1_model_hz", assess_json_num(u->f1_model_hz),
                  "strain_scale", assess_json_num(u->strain_scale), "shape_residual",
                  assess_json_num(u->shape_residual)));
  }
  json_object_set_new(js, "passages", json_integer((json_int_t)a->n_passages));
  json_object_set_new(js, "passages_used", json_integer((json_int_t)a->n_used));
  json_object_set_new(js, "passages_unmatched",
                      json_integer((json_int_t)(a->n_passages - a->n_used - a->n_left_out)));
  json_object_set_new(js, "passages_left_out", json_integer((json_int_t)a->n_left_out));
  char why[256] = "";
  if (a->n_left_out) sw_left_out_reason(NULL, why, sizeof why);
  json_object_set_new(js, "passages_left_out_reason", why[0] ? json_string(why) : json_null());
  json_object_set_new(js, "passages_rejected", json_integer((json_int_t)rejected));
  json_object_set_new(js, "baseline_passages", json_integer((json_int_t)a->n_base));
  json_object_set_new(js, "f1_hz", assess_json_num(hf ? fq->f1_hz : NAN));
  json_object_set_new(js, "f1_spread_hz", assess_json_num(hf ? fq->f1_spread_hz : NAN));
  json_object_set_new(js, "f1_baseline_hz", assess_json_num(hf ? fq->base_f1_hz : NAN));
  json_object_set_new(js, "f1_change_pct", assess_json_num(hf ? 100 * fq->change : NAN));
  json_object_set_new(js, "f1_z", assess_json_num(hf ? fq->z : NAN));
  json_object_set_new(js, "f1_significant", json_boolean(hf && fq->significant));
  json_object_set_new(js, "damping_ratio", assess_json_num(hf ? fq->damping : NAN));
  json_object_set_new(js, "free_vibration_weak", json_integer((json_int_t)(hf ? fq->n_weak : a->n_passages)));
  json_object_set_new(js, "f1_from_weak", json_boolean(hf && fq->from_weak));
  bool tn = hf && fq->normalised;
  json_object_set_new(js, "f1_normalised_hz", assess_json_num(tn ? fq->f1_normalised_hz : NAN));
  json_object_set_new(js, "f1_baseline_normalised_hz", assess_json_num(tn ? fq->base_f1_normalised_hz : NAN));
  json_object_set_new(js, "f1_change_measured_pct",
                      assess_json_num(hf ? 100 * (tn ? fq->raw_change : fq->change) : NAN));
  json_object_set_new(js, "f1_z_measured", assess_json_num(hf ? (tn ? fq->raw_z : fq->z) : NAN));
  json_object_set_new(js, "temperature_extrapolated", json_boolean(tn && fq->extrapolated));
  json_t *jt = json_object();
  json_object_set_new(jt, "normalised", json_boolean(tn));
  json_object_set_new(jt, "reference_c", assess_json_num(tn ? fq->reference_c : NAN));
  json_object_set_new(jt, "period_c",
                      json_pack("{s:o,s:o,s:o}", "min", assess_json_num(hf ? fq->t_min_c : NAN), "median",
                                assess_json_num(hf ? fq->t_median_c : NAN), "max",
                                assess_json_num(hf ? fq->t_max_c : NAN)));
  json_object_set_new(jt, "baseline_c",
                      json_pack("{s:o,s:o}", "min", assess_json_num(hf ? fq->base_t_min_c : NAN), "max",
                                assess_json_num(hf ? fq->base_t_max_c : NAN)));
  json_object_set_new(jt, "passages_without", json_integer((json_int_t)(hf ? fq->n_no_temperature : 0)));
  json_object_set_new(jt, "extrapolation_u_hz", assess_json_num(tn ? fq->extrapolation_u_hz : NAN));
  json_object_set_new(jt, "location_normalised", json_boolean(a->located && a->location.normalised));
  json_object_set_new(js, "temperature", jt);
  json_object_set_new(js, "d_max_mm", assess_json_num(1e3 * a->d_max_m));

  json_t *jc = json_array();
  for (size_t i = 0; i < a->n_checks; i++) {
    const sw_code_check_t *k = &a->checks[i];
    json_t *o = json_object();
    json_object_set_new(o, "code", json_string(k->code));
    json_object_set_new(o, "name", json_string(k->name));
    json_object_set_new(o, "quantity",
                        json_string(k->quantity == SW_CHECK_FREQUENCY ? "frequency" : "deflection"));
    json_object_set_new(o, "limit", assess_json_num(k->limit));
    json_object_set_new(o, "value", assess_json_num(k->value));
    json_object_set_new(o, "margin", assess_json_num(k->margin));
    json_object_set_new(o, "evaluated", json_boolean(k->evaluated));
    json_object_set_new(o, "informative", json_boolean(k->informative));
    json_object_set_new(o, "pass", k->evaluated ? json_boolean(k->pass) : json_null());
    json_object_set_new(o, "source", json_string(k->source));
    json_array_append_new(jc, o);
  }
  json_object_set_new(js, "code_checks", jc);

  json_object_set_new(js, "located", json_boolean(a->located));
  /* how the location scaled each passage to its load (README, Weighing) */
  const sw_location_t *lc = &a->location;
  json_object_set_new(js, "load_normalisation",
                      !a->located           ? json_null()
                      : lc->by_weighed_load ? json_string("weighed")
                                            : json_string("median_ratio"));
  json_object_set_new(js, "load_normalisation_note",
                      a->located && lc->load_note[0] ? json_string(lc->load_note) : json_null());
  json_t *jd = json_array();
  for (size_t i = 0; i < a->n_findings; i++) {
    const sw_damage_finding_t *d = &a->finding[i];
    const sw_location_sensor_t *ls = &a->location.sensor[d->sensor];
    json_t *o = json_object();
    json_object_set_new(o, "sensor", json_string(ls->id));
    json_object_set_new(o, "x_m", assess_json_num(d->x_m));
    json_object_set_new(o, "delta_strain_ue", assess_json_num(ls->delta_ue));
    json_object_set_new(o, "change_pct", assess_json_num(100 * ls->change));
    json_object_set_new(o, "z_score", assess_json_num(ls->z));
    json_object_set_new(o, "beta_pct", assess_json_num(d->beta_pct));
    json_object_set_new(o, "beta_reference",
                        d->beta_reference[0] ? json_string(d->beta_reference) : json_null());
    char basis[320];
    beta_basis(a, d, basis, sizeof basis);
    json_object_set_new(o, "beta_basis", json_string(basis));
    json_object_set_new(o, "beta_sigma_pct", assess_json_num(d->beta_sigma_pct));
    json_object_set_new(o, "beta_dof", isinf(d->beta_dof) ? json_null() : assess_json_num(d->beta_dof));
    json_object_set_new(o, "beta_reported", json_boolean(d->beta_reported));
    json_object_set_new(o, "beta_alpha_halfwidth_pct", assess_json_num(d->beta_alpha_halfwidth_pct));
    json_object_set_new(o, "alpha_pct", assess_json_num(d->alpha_pct));
    json_object_set_new(o, "alpha_ci_pct", interval(d->alpha_lo_pct, d->alpha_hi_pct));
    json_object_set_new(o, "alpha_basis", json_string(d->alpha_basis));
    json_object_set_new(o, "alpha_from_beta_pct", assess_json_num(d->alpha_beta.alpha_pct));
    json_object_set_new(o, "alpha_from_beta_ci_pct", interval(d->alpha_beta.lo_pct, d->alpha_beta.hi_pct));
    json_object_set_new(o, "alpha_from_strain_pct", assess_json_num(d->alpha_strain.alpha_pct));
    json_object_set_new(o, "alpha_from_strain_ci_pct",
                        interval(d->alpha_strain.lo_pct, d->alpha_strain.hi_pct));
    json_object_set_new(o, "alpha_disagree", json_boolean(d->disagree));
    json_object_set_new(o, "beyond_calibration",
                        json_boolean(d->alpha_beta.beyond || d->alpha_strain.beyond));
    json_object_set_new(o, "class", json_string(sw_finding_class_name(d->evidence.cls)));
    json_object_set_new(o, "evidence", evidence_json(&d->evidence));
    json_array_append_new(jd, o);
  }
  json_object_set_new(js, "damage", jd);
  json_object_set_new(js, "fault_separation_z", assess_json_num(a->fault_separation_z));
  json_object_set_new(js, "strain_mode", strain_mode_json(&a->mode));
  json_object_set_new(js, "fatigue", fatigue_json(&a->fatigue));
  if (a->have_loads) json_object_set_new(js, "loads", loads_json(&a->loads));
  if (a->health.assessed) { /* issue 24 */
    json_t *jg = json_array();
    for (size_t m = 0; m < a->health.n; m++)
      json_array_append_new(jg, gauge_json(&a->health.gauge[m]));
    json_object_set_new(js, "sensors", jg);
    json_object_set_new(js, "health", health_json(&a->health));
  }
  json_object_set_new(js, "condition", json_string(sw_condition_name(a->condition)));
  json_object_set_new(js, "condition_reasons", json_string(a->why));
  return js;
}

/* ---- reading ---- */

static void jstr(char *dst, size_t n, const json_t *o, const char *k) {
  const char *s = json_string_value(json_object_get(o, k));
  snprintf(dst, n, "%s", s ? s : "");
}

static bool condition_parse(const char *s, sw_condition_t *c) {
  for (int i = SW_CONDITION_GOOD; s && i <= SW_CONDITION_ALERT; i++)
    if (strcmp(s, sw_condition_name((sw_condition_t)i)) == 0) {
      *c = (sw_condition_t)i;
      return true;
    }
  return false;
}

static void read_checks(const json_t *j, sw_stored_assessment_t *out) {
  size_t k;
  json_t *c;
  json_array_foreach(json_object_get(j, "code_checks"), k, c) {
    if (out->n_checks == SW_MAX_CODE_CHECKS) break;
    sw_stored_check_t *s = &out->check[out->n_checks++];
    jstr(s->code, sizeof s->code, c, "code");
    const char *q = json_string_value(json_object_get(c, "quantity"));
    s->has_quantity = q && (strcmp(q, "frequency") == 0 || strcmp(q, "deflection") == 0);
    s->quantity = q && strcmp(q, "deflection") == 0 ? SW_CHECK_DEFLECTION : SW_CHECK_FREQUENCY;
    s->limit = assess_num_of(c, "limit");
    s->informative = json_is_true(json_object_get(c, "informative"));
  }
}

static sw_status_t read_findings(sw_ctx_t *ctx, const json_t *j, sw_stored_assessment_t *out) {
  const json_t *arr = json_object_get(j, "damage");
  size_t n = json_is_array(arr) ? json_array_size(arr) : 0;
  if (n == 0) return SW_OK;
  out->finding = sw_calloc(ctx, n, sizeof *out->finding);
  if (!out->finding) return SW_ENOMEM;
  size_t k;
  json_t *d;
  json_array_foreach(arr, k, d) {
    sw_stored_finding_t *f = &out->finding[out->n_findings++];
    const char *s = json_string_value(json_object_get(d, "sensor"));
    f->has_sensor = s != NULL;
    snprintf(f->sensor, sizeof f->sensor, "%s", s ? s : "");
    f->x_m = assess_num_of(d, "x_m");
    f->alpha_pct = assess_num_of(d, "alpha_pct");
    f->alpha_lo_pct = f->alpha_hi_pct = NAN;
    const char *cls = json_string_value(json_object_get(d, "class"));
    for (int c = SW_FINDING_UNDECIDED; cls && c <= SW_FINDING_GAUGE_FAULT; c++)
      if (strcmp(cls, sw_finding_class_name((sw_finding_class_t)c)) == 0) {
        f->has_class = true;
        f->cls = (sw_finding_class_t)c;
      }
    const json_t *iv = json_object_get(d, "alpha_ci_pct");
    if (json_is_array(iv) && json_array_size(iv) == 2) {
      f->alpha_lo_pct = json_number_value(json_array_get(iv, 0));
      f->alpha_hi_pct = json_number_value(json_array_get(iv, 1));
    }
  }
  return SW_OK;
}

/* The fatigue block's details (added in schema 5's time, absent before). */
static void read_fatigue(const json_t *j, sw_stored_assessment_t *out) {
  const json_t *fo = json_object_get(j, "fatigue"), *jd = json_object_get(fo, "details");
  const char *gov = json_string_value(json_object_get(fo, "governing"));
  out->fatigue_governing = SIZE_MAX;
  size_t k;
  const json_t *o;
  json_array_foreach(jd, k, o) {
    if (out->n_fatigue == SW_MAX_FATIGUE_DETAILS) break;
    sw_stored_fatigue_t *f = &out->fatigue[out->n_fatigue];
    jstr(f->name, sizeof f->name, o, "name");
    f->damage_total = assess_num_of(o, "damage_total");
    f->damage_period = assess_num_of(o, "damage_period");
    f->equivalent_range_MPa = assess_num_of(o, "equivalent_range_MPa");
    f->remaining_life_years = assess_num_of(o, "remaining_life_years");
    f->life_capped = json_is_true(json_object_get(o, "remaining_life_capped"));
    if (gov && strcmp(gov, f->name) == 0) out->fatigue_governing = out->n_fatigue;
    out->n_fatigue++;
  }
}

/* The loads block's summary (added in schema 5's time, absent before: has_loads false). */
static void read_loads(const json_t *j, sw_stored_assessment_t *out) {
  const json_t *lo = json_object_get(j, "loads");
  sw_stored_loads_t *s = &out->loads;
  s->max_axle_kN = s->max_vehicle_t = NAN;
  out->has_loads = json_is_object(lo);
  if (!out->has_loads) return;
  s->weighed = (size_t)json_integer_value(json_object_get(lo, "weighed"));
  s->axles_over_limit = (size_t)json_integer_value(json_object_get(lo, "axles_over_limit"));
  s->vehicles_over_limit = (size_t)json_integer_value(json_object_get(lo, "vehicles_over_limit"));
  s->heavy_bogies = (size_t)json_integer_value(json_object_get(json_object_get(lo, "heavy_bogies"), "count"));
  s->max_axle_kN = assess_num_of(json_array_get(json_object_get(lo, "heaviest_axles"), 0), "load_kN");
  s->max_vehicle_t = assess_num_of(json_array_get(json_object_get(lo, "heaviest_vehicles"), 0), "mass_t");
  double sum = 0;
  size_t k, n = 0;
  const json_t *t;
  json_array_foreach(json_object_get(lo, "types"), k, t) {
    double m = assess_num_of(t, "mean_mass_t");
    size_t w = (size_t)json_integer_value(json_object_get(t, "weighed"));
    if (isfinite(m) && w) sum += m * (double)w, n += w;
  }
  s->mean_mass_t = n ? sum / (double)n : NAN;
}

/* The gauges' health (issue 24: "sensors" and "health", absent before: has_health false). */
static sw_status_t read_sensors(sw_ctx_t *ctx, const json_t *j, sw_stored_assessment_t *out) {
  const json_t *arr = json_object_get(j, "sensors"), *h = json_object_get(j, "health");
  out->has_health = json_is_array(arr) && json_is_object(h);
  if (!out->has_health) return SW_OK;
  out->health_time_s = (long long)json_integer_value(json_object_get(h, "time_s"));
  out->min_usable_share = assess_num_of(json_object_get(h, "rules"), "min_usable_pct") / 100;
  size_t n = json_array_size(arr);
  if (n == 0) return SW_OK;
  out->sensor = sw_calloc(ctx, n, sizeof *out->sensor);
  if (!out->sensor) return SW_ENOMEM;
  size_t k;
  json_t *d;
  json_array_foreach(arr, k, d) {
    sw_stored_sensor_t *g = &out->sensor[out->n_sensors++];
    jstr(g->id, sizeof g->id, d, "id");
    g->usable_share = assess_num_of(d, "usable_share");
    g->offset_ue = assess_num_of(d, "offset_ue");
    g->offset_drift_ue_per_month = assess_num_of(d, "offset_drift_ue_per_month");
    g->noise_ue = assess_num_of(d, "noise_ue");
    g->sensitivity_model = assess_num_of(d, "sensitivity_model");
    g->sensitivity_neighbours = assess_num_of(d, "sensitivity_neighbours");
    g->offset_drift_rel_ue_per_month = assess_num_of(d, "offset_drift_rel_ue_per_month");
    g->noise_baseline_ue = assess_num_of(d, "noise_baseline_ue");
    g->sensitivity_model_baseline = assess_num_of(d, "sensitivity_model_baseline");
    g->sensitivity_neighbours_baseline = assess_num_of(d, "sensitivity_neighbours_baseline");
    size_t r;
    const json_t *rn;
    json_array_foreach(json_object_get(d, "attention_reasons"), r, rn) {
      for (unsigned b = 1; b < 1u << SW_HEALTH_N_REASONS; b <<= 1)
        if (json_string_value(rn) &&
            strcmp(json_string_value(rn), sw_health_reason_name((sw_health_reason_t)b)) == 0)
          g->reasons |= b;
    }
    g->attention = json_is_true(json_object_get(d, "attention"));
    jstr(g->why, sizeof g->why, d, "attention_why");
    out->n_attention += g->attention;
  }
  return SW_OK;
}

void sw_stored_sensor_why(const sw_stored_assessment_t *s, const sw_stored_sensor_t *g, const sw_tr_t *tr,
                          char *why, size_t n) {
  if (!g->reasons) {
    snprintf(why, n, "%s", g->why);
    return;
  }
  sw_gauge_health_t h;
  memset(&h, 0, sizeof h);
  h.reasons = g->reasons;
  h.usable_share = g->usable_share;
  h.noise_ue = g->noise_ue, h.noise_baseline_ue = g->noise_baseline_ue;
  h.offset_ue = g->offset_ue, h.offset_drift_rel_ue_per_month = g->offset_drift_rel_ue_per_month;
  h.sensitivity_model = g->sensitivity_model, h.sensitivity_model_baseline = g->sensitivity_model_baseline;
  h.sensitivity_neighbours = g->sensitivity_neighbours;
  h.sensitivity_neighbours_baseline = g->sensitivity_neighbours_baseline;
  sw_health_rules_t r;
  sw_health_rules_default(&r);
  if (isfinite(s->min_usable_share)) r.min_usable_share = s->min_usable_share;
  sw_gauge_health_why(&h, &r, tr, why, n);
}

sw_status_t sw_assessment_from_json(sw_ctx_t *ctx, const char *text, const char *what,
                                    sw_stored_assessment_t *out) {
  json_error_t err;
  json_t *j = json_loads(text ? text : "", 0, &err);
  sw_status_t st = sw_assessment_from_json_value(ctx, j, what, out);
  json_decref(j);
  return st;
}

sw_status_t sw_assessment_from_json_value(sw_ctx_t *ctx, const json_t *j, const char *what,
                                          sw_stored_assessment_t *out) {
  memset(out, 0, sizeof *out);
  if (!json_is_object(j)) return sw_fail(ctx, SW_EDATA, "the stored assessment of %s is not readable", what);
  /* version 1 (strainwatch 0.1) has no "schema" key; the keys read here are the
   * same in versions 1 to 3 */
  const json_t *sv = json_object_get(j, "schema");
  json_int_t schema = sv ? (json_is_integer(sv) ? json_integer_value(sv) : -1) : 1;
  if (schema < 1 || schema > SW_ASSESSMENT_SCHEMA)
    return sw_fail(
        ctx, SW_EDATA,
        "the stored assessment of %s has schema %lld; this strainwatch reads schemas 1 to %d (a newer "
        "strainwatch wrote it)",
        what, (long long)schema, SW_ASSESSMENT_SCHEMA);
  out->schema = (int)schema;
  out->span = (unsigned)json_integer_value(json_object_get(j, "span"));
  jstr(out->baseline, sizeof out->baseline, j, "baseline");
  out->has_condition = condition_parse(json_string_value(json_object_get(j, "condition")), &out->condition);
  const char *why = json_string_value(json_object_get(j, "condition_reasons"));
  out->has_reasons = why != NULL;
  snprintf(out->reasons, sizeof out->reasons, "%s", why ? why : "");
  out->f1_hz = assess_num_of(j, "f1_hz");
  out->d_max_mm = assess_num_of(j, "d_max_mm");
  /* schema 4: the temperature */
  out->f1_normalised_hz = assess_num_of(j, "f1_normalised_hz");
  out->temperature_c =
      assess_num_of(json_object_get(json_object_get(j, "temperature"), "period_c"), "median");
  out->temperature_extrapolated = json_is_true(json_object_get(j, "temperature_extrapolated"));
  read_checks(j, out);
  read_fatigue(j, out);
  read_loads(j, out);
  sw_status_t st = read_findings(ctx, j, out);
  if (st == SW_OK) st = read_sensors(ctx, j, out);
  if (st) sw_stored_assessment_free(out);
  return st;
}

void sw_stored_assessment_free(sw_stored_assessment_t *s) {
  if (!s) return;
  free(s->finding);
  s->finding = NULL;
  s->n_findings = 0;
  free(s->sensor);
  s->sensor = NULL;
  s->n_sensors = 0;
}

void sw_left_out_reason(const sw_tr_t *tr, char *why, size_t n) {
  sw_match_options_t mo;
  sw_match_options_default(&mo);
  snprintf(why, n,
           sw_tr(tr,
                 "train in no library (its layout measured) without %zu baseline passages of the same layout "
                 "(axle count, every spacing within %.2f m or %.0f standard uncertainties of the difference) "
                 "within %.0f %% of its speed"),
           mo.min_base, mo.layout_tol_m, SW_MATCH_LAYOUT_Z, 100 * mo.speed_band);
}
