/* Simulator benchmark: the default scenario of the simulator issue (preset bridge,
 * all spans, CRH2 normal load, 80 m/s, TB/T 3352 irregularity and noise, 40 s at
 * 400 Hz, 32 sensors). Prints the median milliseconds per passage on one core, with
 * and without writing the CSV record, and passages per second for a 200-passage
 * period on every core; and the cost of a passage in a world with seasons (its
 * environment, the models at its conditions, a simulator for them) against one
 * without. Figures only; nothing is asserted. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "sw_io.h"
#include "sw_sim.h"

static int cmp_d(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

typedef struct ctx_all {
  const sw_bridge_model_t *m;
  const sw_train_model_t *t;
  const sw_profile_t *p;
  sw_sim_options_t o;
  int write;
} ctx_all_t;

/* one passage: simulate, synthesise span 2's record, optionally write it */
static int passage(sw_ctx_t *ctx, sw_sim_t *s, const ctx_all_t *a, sw_record_t *r, unsigned long long seed,
                   const char *path) {
  const sw_sim_output_t *out;
  if (sw_sim_run(s, a->t, 80.0, 1, a->p, &out) != SW_OK) return -1;
  const sw_span_model_t *sp = &a->m->spans[1];
  size_t sel[64];
  for (size_t j = 0; j < sp->n_sensors; j++)
    sel[j] = sp->sensors[j]->index;
  sw_synth_options_t so = {0.5, 2.0, 5.0, seed};
  sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
  if (path && sw_record_write_csv(ctx, r, path) != SW_OK) return -1;
  return 0;
}

/* a worker's simulator and record, made on its own thread, reused for its passages */
typedef struct worker_ws {
  sw_sim_t *s;
  sw_record_t *r;
} worker_ws_t;

static sw_status_t worker_init(void *user, sw_pool_worker_t *w) {
  const ctx_all_t *a = user;
  worker_ws_t *ws = calloc(1, sizeof *ws);
  if (!ws) return sw_fail(w->ctx, SW_ENOMEM, "bench_sim: worker workspace");
  w->local = ws;
  sw_status_t st = sw_sim_create(w->ctx, a->m, &a->o, a->t->n_axles, &ws->s);
  if (!st)
    st = sw_record_create(w->ctx, a->m->spans[1].n_sensors, (size_t)(a->o.window_s * a->o.rate_hz + 0.5),
                          &ws->r);
  if (!st) ws->r->rate_hz = a->o.rate_hz;
  return st;
}

static sw_status_t worker_item(void *user, sw_pool_worker_t *w, size_t i) {
  const ctx_all_t *a = user;
  worker_ws_t *ws = w->local;
  char path[256];
  snprintf(path, sizeof path, "/tmp/strainwatch-bench-%ld-%zu.csv", (long)getpid(), i);
  int rc = passage(w->ctx, ws->s, a, ws->r, i, a->write ? path : NULL);
  if (a->write) remove(path);
  return rc ? sw_fail(w->ctx, SW_ESOFTWARE, "bench_sim: passage %zu failed", i) : SW_OK;
}

static void worker_fini(void *user, sw_pool_worker_t *w) {
  (void)user;
  worker_ws_t *ws = w->local;
  if (!ws) return;
  sw_record_destroy(ws->r);
  sw_sim_destroy(ws->s);
  free(ws);
  w->local = NULL;
}

static double median(double *v, size_t n) {
  qsort(v, n, sizeof v[0], cmp_d);
  return v[n / 2];
}

/* A passage with seasons: the environment at its time, the bridge model at its
 * conditions (all three spans: the train crosses them all), a simulator for it, the
 * simulation and span 2's record; each part timed, median of `runs`, passages a
 * month apart through the preset's climate (switched on here). */
static int bench_seasons(sw_ctx_t *ctx, sw_config_t *cfg, const ctx_all_t *base, sw_record_t *r,
                         double off_ms) {
  enum { RUNS = 9 };
  double env_us[RUNS], build_ms[RUNS], scaled_ms[RUNS], create_ms[RUNS], total_ms[RUNS];
  sw_cfg_environment_t env = cfg->environment;
  env.enabled = true;
  for (int k = 0; k < RUNS; k++) {
    double t0 = sw_clock_s();
    sw_environment_state_t st;
    sw_environment_at(&env, 1, 1767225600LL + (long long)k * 30 * 86400 + 36000, &st);
    double t1 = sw_clock_s();
    const sw_model_conditions_t cond = {st.E_factor, st.end_restraint};
    sw_bridge_model_t *m = NULL;
    sw_sim_t *s = NULL;
    if (sw_bridge_model_create_at(ctx, cfg, NULL, 0, 0, &cond, &m) != SW_OK) return -1;
    double t2 = sw_clock_s();
    sw_bridge_model_t *copy = NULL;
    if (sw_bridge_model_scaled(ctx, base->m, st.E_factor, &copy) != SW_OK) return -1;
    scaled_ms[k] = 1e3 * (sw_clock_s() - t2);
    sw_bridge_model_destroy(copy);
    t2 = sw_clock_s();
    if (sw_sim_create(ctx, m, &base->o, base->t->n_axles, &s) != SW_OK) return -1;
    double t3 = sw_clock_s();
    ctx_all_t a = *base;
    a.m = m;
    int rc = passage(ctx, s, &a, r, (unsigned long long)k, NULL);
    double t4 = sw_clock_s();
    sw_sim_destroy(s);
    sw_bridge_model_destroy(m);
    if (rc) return -1;
    env_us[k] = 1e6 * (t1 - t0);
    build_ms[k] = 1e3 * (t2 - t1);
    create_ms[k] = 1e3 * (t3 - t2);
    total_ms[k] = 1e3 * (t4 - t0);
  }
  double total = median(total_ms, RUNS);
  printf("a passage with seasons (the preset's climate on), one core, median of %d:\n", RUNS);
  printf("  environment at its time:         %.1f us\n", median(env_us, RUNS));
  printf("  bridge model at its conditions:  %.1f ms (3 spans, modes and sensor operators)\n",
         median(build_ms, RUNS));
  printf("  or, above freezing, scaled from the reference model: %.2f ms\n", median(scaled_ms, RUNS));
  printf("  simulator for that model:        %.2f ms\n", median(create_ms, RUNS));
  printf("  in all, with a model built, simulation and synthesis: %.1f ms per passage (%.1f ms without "
         "seasons, x%.1f)\n",
         total, off_ms, total / off_ms);
  return 0;
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *m = NULL;
  sw_train_model_t *t = NULL;
  sw_profile_t *p = NULL;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) || sw_train_library_load(&ctx, &lib) ||
      sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) ||
      sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t) ||
      sw_profile_create(&ctx, SW_SPECTRUM_TBT3352, 2, 80, -1500, 1600, 0.1, 1, &p)) {
    fprintf(stderr, "bench_sim: %s\n", ctx.msg);
    return 1;
  }
  ctx_all_t a = {.m = m, .t = t, .p = p};
  sw_sim_options_default(cfg, &a.o);
  sw_sim_t *s = NULL;
  sw_record_t *r = NULL;
  sw_sim_create(&ctx, m, &a.o, t->n_axles, &s);
  sw_record_create(&ctx, m->spans[1].n_sensors, 16000, &r);
  r->rate_hz = 400;
  enum { RUNS = 9 };
  double ms[RUNS], msw[RUNS], mss[RUNS];
  size_t steps = 0;
  for (int k = 0; k < RUNS; k++) {
    double t0 = sw_clock_s();
    const sw_sim_output_t *so;
    sw_sim_run(s, t, 80.0, 1, p, &so);
    mss[k] = 1e3 * (sw_clock_s() - t0);
    t0 = sw_clock_s();
    passage(&ctx, s, &a, r, (unsigned long long)k, NULL);
    ms[k] = 1e3 * (sw_clock_s() - t0);
    t0 = sw_clock_s();
    passage(&ctx, s, &a, r, (unsigned long long)k, "/tmp/strainwatch-bench.csv");
    msw[k] = 1e3 * (sw_clock_s() - t0);
  }
  const sw_sim_output_t *out;
  sw_sim_run(s, t, 80.0, 1, p, &out);
  steps = out->steps;
  remove("/tmp/strainwatch-bench.csv");
  qsort(ms, RUNS, sizeof ms[0], cmp_d);
  qsort(msw, RUNS, sizeof msw[0], cmp_d);
  qsort(mss, RUNS, sizeof mss[0], cmp_d);
  printf(
      "simulate one passage (preset, 3 spans, CRH2 normal, 80 m/s, irregularity and noise, 40 s at 400 Hz, "
      "32 sensors, %zu Newmark steps), one core, median of %d:\n",
      steps, RUNS);
  printf("  simulation alone:                %.1f ms per passage\n", mss[RUNS / 2]);
  printf("  simulation and record synthesis: %.1f ms per passage\n", ms[RUNS / 2]);
  printf("  plus writing the CSV record:     %.1f ms per passage\n", msw[RUNS / 2]);
  if (bench_seasons(&ctx, cfg, &a, r, ms[RUNS / 2]) != 0) {
    fprintf(stderr, "bench_sim: %s\n", ctx.msg);
    return 1;
  }
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  for (int write = 0; write <= 1; write++) {
    a.write = write;
    sw_pool_task_t task = {200, worker_item, worker_init, worker_fini, &a};
    double t0 = sw_clock_s();
    if (sw_pool_run(&ctx, &task, ncpu) != SW_OK) {
      fprintf(stderr, "bench_sim: %s\n", ctx.msg);
      return 1;
    }
    double el = sw_clock_s() - t0;
    printf("200-passage period on %ld cores%s: %.2f s, %.1f passages/s\n", ncpu,
           write ? " with CSV records written" : "", el, 200 / el);
  }
  sw_record_destroy(r);
  sw_sim_destroy(s);
  sw_profile_destroy(p);
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return 0;
}
