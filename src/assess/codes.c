/* Design-code checks of a span: the first frequency against each specification's
 * lower (and upper) limit, the mid-span deflection against L / ratio. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sw_assess.h"

static int applies(const sw_cfg_power_law_t *p, double L) {
  if (!p) return 0;
  if (p->max_span_m > 0 && (L < p->min_span_m || L > p->max_span_m)) return 0;
  return 1;
}

static void row(sw_code_check_t *c, const sw_cfg_code_t *k, sw_check_quantity_t q, sw_check_sense_t sense,
                double limit, double value) {
  memset(c, 0, sizeof *c);
  c->code = k->id;
  c->name = k->name;
  c->source = k->source;
  c->quantity = q;
  c->sense = sense;
  c->limit = limit;
  c->value = value;
  c->informative = k->informative;
  if (!isfinite(value)) {
    c->margin = NAN;
    c->pass = false;
    c->evaluated = false;
    return;
  }
  c->evaluated = true;
  /* margin: the share of the limit still in hand, negative when exceeded */
  c->margin = sense == SW_CHECK_AT_LEAST ? (value - limit) / limit : (limit - value) / limit;
  c->pass = c->margin >= 0;
}

size_t sw_code_checks(const sw_code_table_t *t, double span_m, double f1_hz, double d_max_m,
                      sw_code_check_t *out, size_t cap) {
  size_t n = 0;
  for (unsigned i = 0; i < t->codes_count; i++) {
    const sw_cfg_code_t *k = &t->codes[i];
    const sw_cfg_power_law_t *lo = applies(k->frequency, span_m)         ? k->frequency
                                   : applies(k->frequency_short, span_m) ? k->frequency_short
                                                                         : NULL;
    if (lo && n < cap)
      row(&out[n++], k, SW_CHECK_FREQUENCY, SW_CHECK_AT_LEAST, lo->a * pow(span_m, lo->b), f1_hz);
    if (applies(k->frequency_upper, span_m) && n < cap)
      row(&out[n++], k, SW_CHECK_FREQUENCY, SW_CHECK_AT_MOST,
          k->frequency_upper->a * pow(span_m, k->frequency_upper->b), f1_hz);
    if (k->deflection_ratio > 0 && n < cap)
      row(&out[n++], k, SW_CHECK_DEFLECTION, SW_CHECK_AT_MOST, span_m / k->deflection_ratio, d_max_m);
  }
  return n;
}
