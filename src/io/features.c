/* Passage features: allocation of the per-sensor arrays and reference profiles that
 * the assess module fills at ingest and the archive stores and reads back. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "sw_io.h"

/* Every measured quantity starts as NAN ("not computed"), so a field that the
 * feature extraction forgets to fill shows up as NAN instead of a plausible 0;
 * direction starts at 0 (unknown), strings empty, flags false. */
sw_status_t sw_features_create(sw_ctx_t *ctx, size_t n_sensors, size_t n_ref, sw_passage_features_t **out) {
  *out = NULL;
  if (n_ref > SW_MAX_REF_POSITIONS)
    return sw_fail(ctx, SW_ESOFTWARE, "passage features: %zu reference positions, at most %d supported",
                   n_ref, SW_MAX_REF_POSITIONS);
  if (n_sensors && n_ref > SIZE_MAX / n_sensors)
    return sw_fail(ctx, SW_ENOMEM, "passage features: %zu x %zu profile values overflow", n_ref, n_sensors);
  sw_passage_features_t *f = sw_calloc(ctx, 1, sizeof *f);
  if (!f) return SW_ENOMEM;
  f->sensor = sw_calloc(ctx, n_sensors, sizeof *f->sensor); /* sw_calloc takes 0 as 1 */
  f->profile_ue = sw_calloc(ctx, n_ref * n_sensors, sizeof *f->profile_ue);
  if (!f->sensor || !f->profile_ue) {
    sw_features_destroy(f);
    return SW_ENOMEM;
  }
  f->n_sensors = n_sensors;
  f->n_ref = n_ref;
  f->declared_speed_mps = NAN;
  f->d_max_m = NAN;
  f->train_match = NAN;
  f->speed_mps = NAN;
  f->speed_u_mps = NAN;
  f->temperature_c = NAN;
  f->load_index = NAN;
  f->t_enter_s = NAN;
  f->t_leave_s = NAN;
  f->f1_hz = NAN;
  f->damping_ratio = NAN;
  f->free_snr_db = NAN;
  for (size_t k = 0; k < SW_MAX_AXLES; k++)
    f->axle_m[k] = f->axle_load_N[k] = f->axle_load_u_N[k] = f->axle_spacing_u_m[k] = NAN;
  f->train_mass_kg = f->train_mass_u_kg = NAN;
  for (size_t k = 0; k < SW_MAX_VEHICLES; k++)
    f->vehicle_mass_u_kg[k] = NAN;
  for (size_t k = 0; k < SW_MAX_REF_POSITIONS; k++)
    f->ref_pos[k] = NAN;
  for (size_t s = 0; s < n_sensors; s++) {
    f->sensor[s].peak_ue = NAN;
    f->sensor[s].area_ue_s = NAN;
    f->sensor[s].mode_amp = NAN;
    f->sensor[s].mode_phase_rad = NAN;
    f->sensor[s].offset_ue = NAN;
    f->sensor[s].noise_ue = NAN;
  }
  for (size_t k = 0; k < n_ref * n_sensors; k++)
    f->profile_ue[k] = NAN;
  *out = f;
  return SW_OK;
}

void sw_features_destroy(sw_passage_features_t *f) {
  if (!f) return;
  free(f->sensor);
  free(f->profile_ue);
  free(f->aux);
  free(f->fatigue);
  sw_infl_sums_destroy(f->infl);
  free(f);
}

sw_status_t sw_infl_sums_create(sw_ctx_t *ctx, size_t n_nodes, size_t n_sensors, sw_infl_sums_t **out) {
  *out = NULL;
  if (!n_nodes || n_nodes > 4096 || n_sensors > 4096)
    return sw_fail(ctx, SW_ESOFTWARE, "influence-line sums: %zu nodes and %zu sensors", n_nodes, n_sensors);
  sw_infl_sums_t *s = sw_calloc(ctx, 1, sizeof *s);
  if (!s) return SW_ENOMEM;
  size_t ns = n_sensors ? n_sensors : 1;
  s->node_m = sw_calloc(ctx, n_nodes, sizeof(double));
  s->sensor = sw_calloc(ctx, ns, sizeof *s->sensor);
  s->A = sw_calloc(ctx, n_nodes * n_nodes, sizeof(double));
  s->b = sw_calloc(ctx, ns * n_nodes, sizeof(double));
  s->yy = sw_calloc(ctx, 3 * ns, sizeof(double));
  if (!s->node_m || !s->sensor || !s->A || !s->b || !s->yy) {
    sw_infl_sums_destroy(s);
    return SW_ENOMEM;
  }
  s->mb = s->yy + ns;
  s->mm = s->mb + ns;
  s->n_nodes = n_nodes;
  s->n_sensors = n_sensors;
  s->nominal_kN = s->weighed_kN = s->temperature_c = NAN;
  *out = s;
  return SW_OK;
}

void sw_infl_sums_destroy(sw_infl_sums_t *s) {
  if (!s) return;
  free(s->node_m);
  free(s->sensor);
  free(s->A);
  free(s->b);
  free(s->yy);
  free(s);
}

sw_status_t sw_features_alloc_fatigue(sw_ctx_t *ctx, sw_passage_features_t *f, size_t n) {
  free(f->fatigue);
  f->fatigue = NULL;
  f->n_fatigue = 0;
  if (!n) return SW_OK;
  if (!(f->fatigue = sw_calloc(ctx, n, sizeof *f->fatigue))) return SW_ENOMEM;
  f->n_fatigue = n;
  return SW_OK;
}

size_t sw_fatigue_bin(double range_MPa) {
  if (!(range_MPa >= SW_FATIGUE_RANGE_MIN_MPA)) return SIZE_MAX;
  double k = floor(SW_FATIGUE_BINS_PER_DECADE * log10(range_MPa / SW_FATIGUE_RANGE_MIN_MPA));
  /* a range on an edge may land one bin low through rounding: the edges decide */
  size_t b = k < SW_FATIGUE_BINS - 1 ? (size_t)k : SW_FATIGUE_BINS - 1;
  if (b + 1 < SW_FATIGUE_BINS && range_MPa >= sw_fatigue_bin_low(b + 1))
    b++;
  else if (b > 0 && range_MPa < sw_fatigue_bin_low(b))
    b--;
  return b;
}

double sw_fatigue_bin_low(size_t k) {
  return SW_FATIGUE_RANGE_MIN_MPA * pow(10.0, (double)k / SW_FATIGUE_BINS_PER_DECADE);
}

void sw_fatigue_counts_add_cycle(sw_fatigue_counts_t *c, double range_MPa, double count) {
  size_t b = sw_fatigue_bin(range_MPa);
  if (b == SIZE_MAX || !(count > 0)) return;
  c->count[b] += count;
  c->range_sum_MPa[b] += count * range_MPa;
  c->cycles += count;
  if (range_MPa > c->max_range_MPa) c->max_range_MPa = range_MPa;
}

void sw_fatigue_counts_add(sw_fatigue_counts_t *dst, const sw_fatigue_counts_t *src) {
  for (size_t b = 0; b < SW_FATIGUE_BINS; b++) {
    dst->count[b] += src->count[b];
    dst->range_sum_MPa[b] += src->range_sum_MPa[b];
  }
  dst->cycles += src->cycles;
  if (src->max_range_MPa > dst->max_range_MPa) dst->max_range_MPa = src->max_range_MPa;
}

double sw_features_vehicle_mass_kg(const sw_passage_features_t *f, unsigned v) {
  double sum = 0;
  unsigned axles = 0;
  for (unsigned k = 0; k < f->n_axles && k < SW_MAX_AXLES; k++) {
    if (f->axle_vehicle[k] != v) continue;
    sum += f->axle_load_N[k];
    axles++;
  }
  return axles ? sum / SW_GRAVITY_MPS2 : NAN;
}
