/* What the assess module's files share and nothing else sees: the JSON number
 * conventions of its stored texts (calibration, temperature model, assessment). */
#ifndef SW_ASSESS_PRIVATE_H
#define SW_ASSESS_PRIVATE_H

#include <jansson.h>
#include <math.h>

/* A number, or null when it is not finite (JSON has no NaN). */
static inline json_t *assess_json_num(double v) { return isfinite(v) ? json_real(v) : json_null(); }

/* o's number under key k, NAN when it is missing or not a number. */
static inline double assess_num_of(const json_t *o, const char *k) {
  const json_t *v = json_object_get(o, k);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

#endif
