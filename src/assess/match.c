/* Pairing passages with similar excitations: the paper compares "the same axle at
 * the same location" of similar trains; on a real line the trains differ in speed
 * and passenger load, so only those alike are compared. A train in no library
 * (measured: SW_TRAIN_UNKNOWN) is alike only a measured baseline train of the same
 * axle layout. */
#include <math.h>
#include <string.h>

#include "sw_assess.h"

void sw_match_options_default(sw_match_options_t *o) {
  o->speed_band = 0.05;
  o->load_band = 0.10;
  o->min_base = 3;
  o->layout_tol_m = SW_MATCH_LAYOUT_TOL_M;
  o->load_norm = SW_LOAD_NORM_MEDIAN_RATIO;
  o->trusted_u = SW_TRUSTED_U;
}

/* |a − b| within share of b (both finite, b > 0) */
static bool within(double a, double b, double share) {
  return isfinite(a) && isfinite(b) && b > 0 && fabs(a - b) <= share * b;
}

bool sw_match_is_unknown(const sw_passage_features_t *p) { return strcmp(p->train, SW_TRAIN_UNKNOWN) == 0; }

bool sw_match_same_layout(const sw_passage_features_t *a, const sw_passage_features_t *b, double tol_m) {
  if (a->n_axles < 2 || a->n_axles != b->n_axles || a->n_axles > SW_MAX_AXLES) return false;
  for (unsigned k = 1; k < a->n_axles; k++) {
    double da = a->axle_m[k] - a->axle_m[k - 1], db = b->axle_m[k] - b->axle_m[k - 1];
    /* the difference's standard uncertainty where both measured theirs */
    double u = hypot(a->axle_spacing_u_m[k], b->axle_spacing_u_m[k]);
    double tol = isfinite(u) ? fmax(tol_m, SW_MATCH_LAYOUT_Z * u) : tol_m;
    if (!(fabs(da - db) <= tol)) return false; /* NAN: not the same */
  }
  return true;
}

/* Whether current passage c and baseline passage b saw a similar excitation. A
 * known train: the same train, speed and load index within their bands. A measured
 * one (SW_TRAIN_UNKNOWN): a measured baseline passage of the same layout at a speed
 * within the band; the load index is compared too when both have one (the location
 * scales each passage to the baseline, so the layout and the speed are what must
 * agree). */
static bool similar(const sw_passage_features_t *c, const sw_passage_features_t *b,
                    const sw_match_options_t *o) {
  if (c->train[0] == '\0' || strcmp(c->train, b->train) != 0 || b->span != c->span ||
      !within(c->speed_mps, b->speed_mps, o->speed_band))
    return false;
  /* weighed: the train masses compared (for a measured train, its layout too) */
  if (o->load_norm == SW_LOAD_NORM_WEIGHED && sw_weighing_trusted(c, o->trusted_u) &&
      sw_weighing_trusted(b, o->trusted_u))
    return within(c->train_mass_kg, b->train_mass_kg, o->load_band) &&
           (!sw_match_is_unknown(c) || sw_match_same_layout(c, b, o->layout_tol_m));
  if (!sw_match_is_unknown(c)) return within(c->load_index, b->load_index, o->load_band);
  if (!sw_match_same_layout(c, b, o->layout_tol_m)) return false;
  return !(isfinite(c->load_index) && isfinite(b->load_index)) ||
         within(c->load_index, b->load_index, o->load_band);
}

size_t sw_match_passages(const sw_passage_features_t *const *base, size_t nb,
                         const sw_passage_features_t *const *cur, size_t nc, const sw_match_options_t *o,
                         bool *match, size_t *n_match) {
  size_t matched = 0;
  for (size_t i = 0; i < nc; i++) {
    const sw_passage_features_t *c = cur[i];
    bool *row = match + i * nb;
    size_t k = 0;
    for (size_t j = 0; j < nb; j++) {
      const sw_passage_features_t *b = base[j];
      row[j] = similar(c, b, o);
      k += row[j];
    }
    if (k < o->min_base) {
      memset(row, 0, nb * sizeof *row);
      k = 0;
    }
    n_match[i] = k;
    matched += k > 0;
  }
  return matched;
}
