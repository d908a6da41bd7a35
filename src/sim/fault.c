/* Faults of the gauges in the simulated world: the --sensor-fault SPECs parsed and
 * composed into what they do to a channel in one passage. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sw_sim.h"

/* Values beyond this are a typing mistake, not a fault (a gauge reads a few thousand µε). */
#define FAULT_VALUE_MAX 1e6

void sw_channel_fault_clear(sw_channel_fault_t *f) {
  f->gain = 1.0;
  f->offset_ue = 0.0;
  f->noise_factor = 1.0;
  f->dead = false;
}

/* The strain gauge of m named id (its index), or -1. */
static long find_sensor(const sw_bridge_model_t *m, const char *id) {
  for (size_t j = 0; j < m->n_sensors; j++)
    if (strcmp(m->sensors[j].id, id) == 0) return (long)j;
  return -1;
}

/* "unknown sensor ..." with the bridge's first and last gauge named. */
static sw_status_t unknown_sensor(sw_ctx_t *ctx, const sw_bridge_model_t *m, const char *spec,
                                  const char *id) {
  const sw_config_t *cfg = m->cfg;
  for (unsigned i = 0; cfg && i < cfg->sensors_count; i++)
    if (strcmp(cfg->sensors[i].id, id) == 0)
      return sw_fail(ctx, SW_EUSAGE,
                     "--sensor-fault %s: %s is not a strain gauge (faults are of strain gauges)", spec, id);
  if (!m->n_sensors)
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: unknown sensor %s: the bridge has no strain gauges",
                   spec, id);
  return sw_fail(ctx, SW_EUSAGE,
                 "--sensor-fault %s: unknown sensor '%s', expected a strain gauge of %s (%s ... %s)", spec,
                 id, m->name, m->sensors[0].id, m->sensors[m->n_sensors - 1].id);
}

/* The number a key is given (the text after its '='): 0, or -1 if it is none. */
static int fault_number(const char *text, double *out) {
  char *end = NULL;
  errno = 0;
  double v = strtod(text, &end);
  if (end == text || *end || errno || !isfinite(v) || fabs(v) > FAULT_VALUE_MAX) return -1;
  *out = v;
  return 0;
}

enum { K_GAIN = 1, K_OFFSET = 2, K_DRIFT = 4, K_NOISE = 8, K_DEAD = 16, K_FROM = 32 };

/* One item of the spec after "SENSOR:" ("gain=1.25", "dead", "from=2026-11") into f;
 * seen has a bit per key given so far. item is cut at its '='. */
static sw_status_t fault_item(sw_ctx_t *ctx, const char *spec, char *item, sw_sensor_fault_t *f, int *seen) {
  static const char *const keys[] = {"gain", "offset", "drift", "noise", "dead", "from"};
  char *eq = strchr(item, '=');
  if (eq) *eq = '\0';
  int k = 0;
  while (k < 6 && strcmp(keys[k], item) != 0)
    k++;
  if (k == 6)
    return sw_fail(ctx, SW_EUSAGE,
                   "--sensor-fault %s: unknown key '%s', expected gain, offset, drift, noise, dead or from",
                   spec, item);
  int bit = 1 << k;
  if (*seen & bit) return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: %s given twice", spec, keys[k]);
  *seen |= bit;
  if (bit == K_DEAD) {
    if (eq) return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: dead takes no value", spec);
    f->dead = true;
    return SW_OK;
  }
  if (!eq || !eq[1])
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: %s needs a value (%s=...)", spec, keys[k], keys[k]);
  const char *v = eq + 1;
  if (bit == K_FROM) {
    long long t1;
    sw_period_unit_t unit;
    if (sw_period_parse(ctx, v, &f->from_s, &t1, &unit) != SW_OK)
      return sw_fail_prefix(ctx, "--sensor-fault %s", spec);
    f->has_from = true;
    return SW_OK;
  }
  double x;
  if (fault_number(v, &x))
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: %s=%s: expected a number (at most %g in size)", spec,
                   keys[k], v, FAULT_VALUE_MAX);
  if (bit == K_GAIN && !(x > 0))
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: gain=%s: expected a factor above 0 (1.25: 25 %% more)",
                   spec, v);
  if (bit == K_NOISE && x < 0)
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: noise=%s: expected a factor >= 0 on the noise's sd",
                   spec, v);
  if (bit == K_GAIN) f->gain = x;
  if (bit == K_OFFSET) f->offset_ue = x;
  if (bit == K_DRIFT) f->drift_ue_month = x;
  if (bit == K_NOISE) f->noise_factor = x;
  return SW_OK;
}

sw_status_t sw_sensor_fault_parse(sw_ctx_t *ctx, const sw_bridge_model_t *m, const char *spec,
                                  sw_sensor_fault_t *out) {
  memset(out, 0, sizeof *out);
  out->gain = out->noise_factor = 1.0;
  if (strlen(spec) >= sizeof out->spec)
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %.20s...: longer than %zu characters", spec,
                   sizeof out->spec - 1);
  snprintf(out->spec, sizeof out->spec, "%s", spec);
  char buf[sizeof out->spec];
  snprintf(buf, sizeof buf, "%s", spec);
  char *colon = strchr(buf, ':');
  if (!colon || colon == buf || !colon[1])
    return sw_fail(ctx, SW_EUSAGE,
                   "--sensor-fault %s: expected SENSOR:KEY=VALUE[,KEY=VALUE...] or SENSOR:dead "
                   "(keys gain, offset, drift, noise, from)",
                   spec);
  *colon = '\0';
  long j = find_sensor(m, buf);
  if (j < 0) return unknown_sensor(ctx, m, spec, buf);
  out->sensor = (size_t)j;
  snprintf(out->sensor_id, sizeof out->sensor_id, "%.63s", buf); /* a gauge id: shorter */
  int seen = 0;
  for (char *item = colon + 1, *next; item; item = next) {
    next = strchr(item, ',');
    if (next) *next++ = '\0';
    if (!*item) return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: an empty item between commas", spec);
    sw_status_t st = fault_item(ctx, spec, item, out, &seen);
    if (st != SW_OK) return st;
  }
  if ((seen & K_DEAD) && (seen & (K_GAIN | K_OFFSET | K_DRIFT | K_NOISE)))
    return sw_fail(
        ctx, SW_EUSAGE,
        "--sensor-fault %s: a dead gauge reads a constant: dead takes only from=, not gain, offset, "
        "drift or noise",
        spec);
  if (!(seen & ~K_FROM))
    return sw_fail(ctx, SW_EUSAGE, "--sensor-fault %s: no fault given (gain, offset, drift, noise or dead)",
                   spec);
  return SW_OK;
}

bool sw_sensor_fault_active(const sw_sensor_fault_t *f, long long start_s) {
  return !f->has_from || start_s >= f->from_s;
}

double sw_sensor_fault_offset_ue(const sw_sensor_fault_t *f, long long start_s, long long origin_s) {
  long long o = f->has_from ? f->from_s : origin_s;
  return f->offset_ue + f->drift_ue_month * (double)(start_s - o) / SW_FAULT_MONTH_S;
}

void sw_sensor_fault_apply(const sw_sensor_fault_t *f, long long start_s, long long origin_s,
                           sw_channel_fault_t *ch) {
  ch->gain *= f->gain;
  ch->offset_ue += sw_sensor_fault_offset_ue(f, start_s, origin_s);
  ch->noise_factor *= f->noise_factor;
  ch->dead = ch->dead || f->dead;
}
