/* Record synthesis (offset, drift, noise, the gauges' faults) and the traffic of a simulated period. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_sim.h"

void sw_sim_synthesize(const sw_sim_output_t *o, const size_t *sel, size_t n_sel,
                       const sw_synth_options_t *so, double *ue) {
  sw_sim_synthesize_faulty(o, sel, n_sel, so, NULL, ue);
}

void sw_sim_synthesize_faulty(const sw_sim_output_t *o, const size_t *sel, size_t n_sel,
                              const sw_synth_options_t *so, const sw_channel_fault_t *fault, double *ue) {
  sw_rng_t rng;
  sw_rng_seed(&rng, so->seed);
  /* common temperature trend: a·τ + b·τ² over τ = t/T, a and b ~ N(0, drift);
   * each sensor sees it with its own gain (±30 %) on top of its own offset */
  double a = so->drift_ue * sw_rng_normal(&rng), b = so->drift_ue * sw_rng_normal(&rng);
  double off[SW_SYNTH_MAX_CHANNELS], gain[SW_SYNTH_MAX_CHANNELS];
  if (n_sel > SW_SYNTH_MAX_CHANNELS) n_sel = SW_SYNTH_MAX_CHANNELS;
  for (size_t c = 0; c < n_sel; c++) {
    off[c] = so->offset_ue * sw_rng_normal(&rng);
    gain[c] = 1.0 + 0.3 * (2 * sw_rng_uniform(&rng) - 1);
  }
  double inv_n = o->n_samples ? 1.0 / (double)o->n_samples : 0;
  for (size_t k = 0; k < o->n_samples; k++) {
    double tau = (double)k * inv_n, drift = a * tau + b * tau * tau;
    const double *row = o->strain + k * o->n_sensors;
    double *out = ue + k * n_sel;
    for (size_t c = 0; c < n_sel; c++) {
      /* every draw is made for every channel, faulty or not, so the other
       * channels' values do not depend on the faults */
      double e = so->noise_ue > 0 ? so->noise_ue * sw_rng_normal(&rng) : 0.0;
      if (!fault) { /* the arithmetic of the records before faults existed, to the bit */
        double v = row[sel[c]] * 1e6 + off[c] + gain[c] * drift;
        if (so->noise_ue > 0) v += e;
        out[c] = v;
        continue;
      }
      const sw_channel_fault_t *f = &fault[c];
      if (f->dead)
        out[c] = off[c] + f->offset_ue;
      else
        out[c] = f->gain * row[sel[c]] * 1e6 + off[c] + f->offset_ue + gain[c] * drift + f->noise_factor * e;
    }
  }
}

static size_t pick(sw_rng_t *rng, const sw_cfg_train_share_t *s, unsigned n) {
  double total = 0;
  for (unsigned i = 0; i < n; i++)
    total += s[i].share;
  double u = sw_rng_uniform(rng) * total, acc = 0;
  for (unsigned i = 0; i < n; i++) {
    acc += s[i].share;
    if (u < acc) return i;
  }
  return n - 1;
}

static int cmp_ll(const void *a, const void *b) {
  long long x = *(const long long *)a, y = *(const long long *)b;
  return (x > y) - (x < y);
}

/* Operating hours of a high-speed line (UTC here; the plan only needs a spread). */
#define SERVICE_START_S (6 * 3600)
#define SERVICE_HOURS_S (18 * 3600)

sw_status_t sw_sim_plan_period(sw_ctx_t *ctx, const sw_config_t *cfg, long long start_s, long long end_s,
                               size_t n, unsigned long long seed, const sw_plan_pins_t *pins,
                               sw_passage_plan_t *plan) {
  if (n == 0) return SW_OK;
  long long days = (end_s - start_s) / 86400;
  if (days < 1) days = 1;
  long long *times = sw_calloc(ctx, n, sizeof *times);
  if (!times) return SW_ENOMEM;
  sw_rng_t rng;
  sw_rng_seed(&rng, seed);
  for (size_t i = 0; i < n; i++) {
    long long day = (long long)(sw_rng_uniform(&rng) * (double)days);
    long long sec = SERVICE_START_S + (long long)(sw_rng_uniform(&rng) * SERVICE_HOURS_S);
    times[i] = start_s + day * 86400 + sec;
  }
  qsort(times, n, sizeof *times, cmp_ll);
  const sw_cfg_traffic_t *tr = &cfg->traffic;
  for (size_t i = 0; i < n; i++) {
    sw_passage_plan_t *p = &plan[i];
    memset(p, 0, sizeof *p);
    p->start_s = times[i];
    sw_time_format_utc(times[i], p->start_utc, sizeof p->start_utc);
    snprintf(p->id, sizeof p->id, "%s-%04zu", p->start_utc, i + 1);
    /* draw every variable for every passage so pinning one leaves the others alike */
    size_t ti = pick(&rng, tr->trains, tr->trains_count);
    size_t li = pick(&rng, tr->loads, tr->loads_count);
    double v = tr->speed_min_mps + (tr->speed_max_mps - tr->speed_min_mps) * sw_rng_uniform(&rng);
    int dir = sw_rng_uniform(&rng) < 0.5 ? 1 : -1;
    p->seed = sw_rng_u64(&rng);
    snprintf(p->train, sizeof p->train, "%s", pins && pins->train ? pins->train : tr->trains[ti].name);
    int lc = sw_load_class_parse(tr->loads[li].name);
    p->load = (sw_load_class_t)(pins && pins->load >= 0 ? pins->load : (lc >= 0 ? lc : SW_LOAD_NORMAL));
    p->speed_mps = pins && isfinite(pins->speed_mps) ? pins->speed_mps : floor(v * 100 + 0.5) / 100;
    p->direction = dir;
  }
  free(times);
  return SW_OK;
}
