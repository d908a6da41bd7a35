/* Degradation location (paper §3.2): the strain of current passages against the
 * healthy baseline's, sensor by sensor, with the global effect of load and speed
 * removed (a heavier train scales every sensor; a degradation is local), each
 * sensor scored against the baseline's own passage-to-passage scatter. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"
#include "sw_signal.h"

void sw_locate_options_default(sw_locate_options_t *o) {
  o->z_threshold = 6.0;
  o->min_change = 0.02;
  o->min_level = 0.2;
  o->temperature = NULL;
  o->load_norm = SW_LOAD_NORM_MEDIAN_RATIO;
  o->trusted_u = SW_TRUSTED_U;
  o->E_per_c = 0;
  o->reference_c = 15;
}

bool sw_weighing_trusted(const sw_passage_features_t *p, double trusted_u) {
  return isfinite(p->train_mass_kg) && p->train_mass_kg > 0 && isfinite(p->speed_mps) && p->speed_mps != 0 &&
         isfinite(p->train_mass_u_kg) && p->train_mass_u_kg <= trusted_u * p->train_mass_kg;
}

/* The compared quantity of passage p at sensor j: its strain area when the location
 * runs on areas (k ignored), else its profile at reference position k. */
static double value(const sw_passage_features_t *p, bool area, size_t k, size_t j) {
  return area ? p->sensor[j].area_ue_s : p->profile_ue[k * p->n_sensors + j];
}

/* Whether every passage has a strain area at some sensor (archives before schema
 * version 2 have none: their profiles are compared instead). */
static bool all_have_area(const sw_passage_features_t *const *p, size_t n) {
  for (size_t i = 0; i < n; i++) {
    bool any = false;
    for (size_t j = 0; j < p[i]->n_sensors && !any; j++)
      any = isfinite(p[i]->sensor[j].area_ue_s);
    if (!any) return false;
  }
  return true;
}

/* A passage's load over its speed (kg s/m): what its strain area is proportional to
 * for a quasi-static response, whatever the train — the load as the strain sees it, over
 * the girder's modulus at the passage's temperature against the reference's (o's
 * E_per_c, reference_c): the weighing gives the mass itself. */
static double load_rate(const sw_passage_features_t *p, const sw_locate_options_t *o) {
  return p->train_mass_kg / assess_modulus_at(o->E_per_c, o->reference_c, p->temperature_c) /
         fabs(p->speed_mps);
}

/* The load normalisation of a comparison on areas (o->load_norm): by weighed mass
 * when every passage's weighing is trusted, the reference R the baseline passages'
 * mean load rate (their areas' mean B is that of their loads); else 0 (each passage
 * by its median ratio), with why in note (NULL: not wanted). */
static double weighed_reference(const sw_passage_features_t *const *base, size_t nb,
                                const sw_passage_features_t *const *cur, size_t nc, bool area,
                                const sw_locate_options_t *o, char *note, size_t cap) {
  if (note) note[0] = '\0';
  if (o->load_norm != SW_LOAD_NORM_WEIGHED) return 0;
  size_t untrusted = 0;
  for (size_t i = 0; i < nb + nc; i++)
    untrusted += !sw_weighing_trusted(i < nb ? base[i] : cur[i - nb], o->trusted_u);
  if (!area || untrusted) {
    if (note)
      snprintf(note, cap,
               !area ? "by the median ratio: the passages have no strain areas"
                     : "by the median ratio: %zu of %zu passages not weighed within %.3g %%",
               untrusted, nb + nc, 100 * o->trusted_u);
    return 0;
  }
  double R = 0;
  for (size_t i = 0; i < nb; i++)
    R += load_rate(base[i], o) / (double)nb;
  return R;
}

/* Normalised deviation of a passage from the baseline mean B at reference k:
 * D(j) = (s(j)/B(j)) / g − 1 with g its load rate over the baseline's, R (R > 0: the
 * weighed load normalisation), else the median ratio over the sensors that carry
 * enough strain; NAN where a sensor is faulty or carries too little. */
static void deviation(const sw_passage_features_t *p, bool area, size_t k, const double *B, const char *use,
                      double R, const sw_locate_options_t *o, double *D, double *work) {
  size_t n = p->n_sensors, m = 0;
  for (size_t j = 0; j < n; j++) {
    double s = value(p, area, k, j);
    D[j] = use[j] && isfinite(s) && !p->sensor[j].faulty ? s / B[j] : NAN;
    if (isfinite(D[j])) work[m++] = D[j];
  }
  if (m == 0) return;
  double g = R > 0 ? load_rate(p, o) / R : sw_median_sort(work, m);
  for (size_t j = 0; j < n; j++)
    if (isfinite(D[j])) D[j] = D[j] / g - 1;
}

/* The baseline's mean B of the compared quantity at reference k over its healthy
 * passages, and which sensors are judged (use: carrying at least min_level of the
 * largest mean). */
static void baseline_means(const sw_passage_features_t *const *base, size_t nb, bool area, size_t k,
                           const sw_locate_options_t *o, double *B, char *use) {
  size_t n = base[0]->n_sensors;
  double peak = 0;
  for (size_t j = 0; j < n; j++) {
    double s = 0;
    size_t c = 0;
    for (size_t i = 0; i < nb; i++) {
      double v = value(base[i], area, k, j);
      if (isfinite(v) && !base[i]->sensor[j].faulty) s += v, c++;
    }
    B[j] = c ? s / (double)c : NAN;
    if (isfinite(B[j])) peak = fmax(peak, fabs(B[j]));
  }
  for (size_t j = 0; j < n; j++)
    use[j] = isfinite(B[j]) && fabs(B[j]) >= o->min_level * peak;
}

/* The passages' sensor sets are all base[0]'s, in its order, on its span. */
static sw_status_t same_sensors(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                                const sw_passage_features_t *const *cur, size_t nc) {
  size_t n = base[0]->n_sensors, nr = base[0]->n_ref;
  if (n > SW_LOCATE_MAX_SENSORS)
    return sw_fail(ctx, SW_EDATA, "damage location: %zu sensors, at most %d", n, SW_LOCATE_MAX_SENSORS);
  for (size_t i = 0; i < nb + nc; i++) {
    const sw_passage_features_t *p = i < nb ? base[i] : cur[i - nb];
    if (p->n_sensors != n || p->n_ref != nr || p->span != base[0]->span)
      return sw_fail(ctx, SW_EDATA, "damage location: passage %s has another span or sensor set", p->passage);
    for (size_t j = 0; j < n; j++)
      if (strcmp(p->sensor[j].id, base[0]->sensor[j].id) != 0)
        return sw_fail(ctx, SW_EDATA, "damage location: passage %s has its sensors in another order",
                       p->passage);
  }
  return SW_OK;
}

sw_status_t sw_locate_deviations(sw_ctx_t *ctx, const sw_passage_features_t *const *p, size_t n,
                                 const sw_locate_options_t *o, double *D) {
  if (n < 1) return sw_fail(ctx, SW_EDATA, "damage location: no passages");
  sw_status_t st = same_sensors(ctx, p, n, NULL, 0);
  if (st != SW_OK) return st;
  if (!all_have_area(p, n)) return sw_fail(ctx, SW_EDATA, "damage location: passages without strain areas");
  size_t ns = p[0]->n_sensors;
  double B[SW_LOCATE_MAX_SENSORS], work[SW_LOCATE_MAX_SENSORS];
  char use[SW_LOCATE_MAX_SENSORS];
  baseline_means(p, n, true, 0, o, B, use);
  double R = weighed_reference(p, n, NULL, 0, true, o, NULL, 0);
  for (size_t i = 0; i < n; i++)
    deviation(p[i], true, 0, B, use, R, o, D + i * ns, work);
  return SW_OK;
}

/* The temperature part of passage p's deviations removed (the model's share lines,
 * map[j] the model's index of sensor j or -1). */
static void normalise(const sw_temperature_model_t *tm, const int *map, const sw_passage_features_t *p,
                      double *D) {
  if (!tm || !isfinite(p->temperature_c)) return;
  for (size_t j = 0; j < p->n_sensors; j++)
    if (map[j] >= 0 && isfinite(D[j]) && tm->share[map[j]].n)
      D[j] -= sw_temp_correction(tm, &tm->share[map[j]], p->temperature_c);
}

sw_status_t sw_locate_damage(sw_ctx_t *ctx, const sw_passage_features_t *const *base, size_t nb,
                             const sw_passage_features_t *const *cur, size_t nc, const sw_locate_options_t *o,
                             sw_location_t *out) {
  memset(out, 0, sizeof *out);
  if (nb < 3 || nc < 1)
    return sw_fail(ctx, SW_EDATA,
                   "damage location: %zu baseline and %zu current passages, expected at least 3 and 1", nb,
                   nc);
  size_t n = base[0]->n_sensors, nr = base[0]->n_ref;
  sw_status_t st = same_sensors(ctx, base, nb, cur, nc);
  if (st != SW_OK) return st;
  out->n_sensors = n;
  double B[SW_LOCATE_MAX_SENSORS], D[SW_LOCATE_MAX_SENSORS], work[SW_LOCATE_MAX_SENSORS];
  double sum_b[SW_LOCATE_MAX_SENSORS], sum2_b[SW_LOCATE_MAX_SENSORS], sum_c[SW_LOCATE_MAX_SENSORS];
  size_t cnt_b[SW_LOCATE_MAX_SENSORS], cnt_c[SW_LOCATE_MAX_SENSORS];
  char use[SW_LOCATE_MAX_SENSORS];
  memset(sum_b, 0, sizeof sum_b);
  memset(sum2_b, 0, sizeof sum2_b);
  memset(sum_c, 0, sizeof sum_c);
  memset(cnt_b, 0, sizeof cnt_b);
  memset(cnt_c, 0, sizeof cnt_c);
  double dsum[SW_LOCATE_MAX_SENSORS];
  memset(dsum, 0, sizeof dsum);
  /* the strain area is one comparison that does not depend on where the axles stand
   * (a profile near an axle is steep, so instants scatter); without areas every
   * reference position (the same axle at the same place) is a comparison */
  bool area = all_have_area(base, nb) && all_have_area(cur, nc);
  out->by_area = area;
  size_t nk = area ? 1 : nr;
  /* the temperature's part of the shares removed, on areas (what the model fitted) */
  const sw_temperature_model_t *tm = area && o->temperature && o->temperature->n ? o->temperature : NULL;
  int map[SW_LOCATE_MAX_SENSORS];
  for (size_t j = 0; j < n; j++)
    map[j] = tm ? sw_temperature_sensor(tm, base[0]->sensor[j].id) : -1;
  out->normalised = tm != NULL;
  double R = weighed_reference(base, nb, cur, nc, area, o, out->load_note, sizeof out->load_note);
  out->by_weighed_load = R > 0;
  for (size_t k = 0; k < nk; k++) {
    baseline_means(base, nb, area, k, o, B, use);
    for (size_t i = 0; i < nb; i++) {
      deviation(base[i], area, k, B, use, R, o, D, work);
      normalise(tm, map, base[i], D);
      for (size_t j = 0; j < n; j++)
        if (isfinite(D[j])) sum_b[j] += D[j], sum2_b[j] += D[j] * D[j], cnt_b[j]++;
    }
    for (size_t i = 0; i < nc; i++) {
      deviation(cur[i], area, k, B, use, R, o, D, work);
      normalise(tm, map, cur[i], D);
      for (size_t j = 0; j < n; j++)
        if (isfinite(D[j])) {
          sum_c[j] += D[j], cnt_c[j]++;
          dsum[j] += D[j] * B[j];
        }
    }
  }
  for (size_t j = 0; j < n; j++) {
    sw_location_sensor_t *r = &out->sensor[j];
    snprintf(r->id, sizeof r->id, "%s", base[0]->sensor[j].id);
    r->faulty = false;
    for (size_t i = 0; i < nc; i++)
      r->faulty |= cur[i]->sensor[j].faulty;
    if (cnt_b[j] < 3 || cnt_c[j] < 1) {
      r->change = r->z = r->delta_ue = r->se = NAN;
      continue;
    }
    double mb = sum_b[j] / (double)cnt_b[j];
    double sb =
        sqrt(fmax(sum2_b[j] / (double)cnt_b[j] - mb * mb, 0) * (double)cnt_b[j] / (double)(cnt_b[j] - 1));
    double mc = sum_c[j] / (double)cnt_c[j];
    r->change = mc - mb;
    r->delta_ue = dsum[j] / (double)cnt_c[j];
    if (area) {
      /* areas are µε·s: the change of the peak strain instead, from the baseline's mean peak */
      double sp = 0;
      size_t cp = 0;
      for (size_t i = 0; i < nb; i++)
        if (isfinite(base[i]->sensor[j].peak_ue)) sp += base[i]->sensor[j].peak_ue, cp++;
      r->delta_ue = cp ? r->change * sp / (double)cp : NAN;
    }
    /* the scatter of a mean of current passages against the baseline's mean */
    double se = sb * sqrt(1.0 / (double)cnt_c[j] + 1.0 / (double)cnt_b[j]);
    r->se = se;
    r->z = se > 0 ? r->change / se : (r->change > 0 ? INFINITY : 0);
    r->flagged = !r->faulty && r->change >= o->min_change && r->z >= o->z_threshold;
    if (r->flagged) out->n_flagged++;
  }
  return SW_OK;
}
