/* Pairing passages with similar excitations: the paper compares "the same axle at
 * the same location" of similar trains; on a real line the trains differ in speed
 * and passenger load, so only those alike are compared. */
#include <math.h>
#include <string.h>

#include "sw_assess.h"

void sw_match_options_default(sw_match_options_t *o) {
  o->speed_band = 0.05;
  o->load_band = 0.10;
  o->min_base = 3;
}

/* |a − b| within share of b (both finite, b > 0) */
static bool within(double a, double b, double share) {
  return isfinite(a) && isfinite(b) && b > 0 && fabs(a - b) <= share * b;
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
      row[j] = c->train[0] != '\0' && strcmp(c->train, b->train) == 0 && b->span == c->span &&
               within(c->speed_mps, b->speed_mps, o->speed_band) &&
               within(c->load_index, b->load_index, o->load_band);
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
