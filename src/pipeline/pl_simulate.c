/* simulate: a period of passages written as a monitoring system would. */
#include <errno.h>
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sw_io.h"
#include "sw_model.h"
#include "sw_pipeline.h"
#include "sw_sim.h"

#define MAX_DAMAGE_ARGS SW_SIMULATE_MAX_DAMAGE
/* Indices of the seeds derived from --seed and a passage's seed for the seasons: the
 * weather (once per run, whatever the period) and the temperature sensors' noise. */
#define WEATHER_STREAM 0x5ea5025ULL
#define TEMPERATURE_STREAM 0x7e3b5ULL

/* The recorded failure, as an error in the options. */
static sw_status_t as_usage(sw_ctx_t *ctx) {
  char m[SW_MSG_MAX];
  snprintf(m, sizeof m, "%s", ctx->msg);
  return sw_fail(ctx, SW_EUSAGE, "%s", m);
}

typedef struct sim_job {
  const sw_config_t *cfg;
  const sw_train_library_t *lib;
  const sw_bridge_model_t *model; /* at the reference state: names, spans, sensors */
  const sw_cfg_damage_t *damage;  /* the --damage zones, for the models built per passage */
  size_t n_damage;
  bool seasons; /* the environment is on (enabled or pinned): a model per passage */
  bool pinned;  /* the girder at pinned_c */
  double pinned_c;
  unsigned long long weather_seed;
  const sw_profile_t *profile;
  const sw_sim_options_t *opt;
  const sw_passage_plan_t *plan;
  size_t n;
  const char *dir;
  int truth;
  int hdf5;                        /* records as HDF5 files (one passage each) instead of CSV */
  sw_synth_options_t synth;        /* seed replaced per passage */
  const sw_sensor_fault_t *faults; /* the --sensor-fault SPECs */
  size_t n_faults;
  long long period_start_s; /* where a drift without from= starts walking */
  const char *damage_text;
  const char *irregularity_text;
  unsigned long long seed;
  char (*paths)[4096]; /* n × spans+1 written paths, "" where none */
  size_t paths_per;
  atomic_size_t done;
  int progress;
  sw_thread_init_fn thread_init; /* per-thread library state, or NULL */
} sim_job_t;

/* What a worker keeps: its simulator, the model it simulates (NULL: the job's
 * reference model; with seasons the last passage's, its own) and the most axles of
 * the plan's trains. */
typedef struct sim_worker {
  sw_sim_t *sim;
  sw_bridge_model_t *model;
  size_t max_axles;
} sim_worker_t;

/* The environment of passage p: pinned, from the seasons at its start, or the
 * reference state when off. */
static void passage_state(const sim_job_t *job, const sw_passage_plan_t *p, sw_environment_state_t *out) {
  const sw_cfg_environment_t *env = &job->cfg->environment;
  if (job->pinned)
    sw_environment_from_girder(env, job->pinned_c, out);
  else if (job->seasons)
    sw_environment_at(env, job->weather_seed, p->start_s, out);
  else {
    sw_cfg_environment_t off = *env;
    off.enabled = false;
    sw_environment_at(&off, job->weather_seed, p->start_s, out);
  }
}

/* "2026-11-03T08:15:02Z-0042" -> "20261103T081502Z-0042" for file names */
static void compact_id(const char *id, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = id; *p && k + 1 < n; p++) {
    if (p < id + 20 && (*p == '-' || *p == ':')) continue;
    out[k++] = *p;
  }
  out[k] = '\0';
}

/* A header line per gauge fault that applies to passage p: the gauge, what the
 * fault does there (its offset walked to the passage's start) and the spec. */
static void write_truth_faults(FILE *f, const sim_job_t *job, const sw_passage_plan_t *p) {
  for (size_t i = 0; i < job->n_faults; i++) {
    const sw_sensor_fault_t *sf = &job->faults[i];
    if (!sw_sensor_fault_active(sf, p->start_s)) continue;
    char gain[32], noise[32];
    sw_format_double(gain, sizeof gain, sf->gain);
    sw_format_double(noise, sizeof noise, sf->noise_factor);
    fprintf(f, "# sensor_fault: %s gain=%s offset_ue=%.4f noise_factor=%s dead=%s spec=%s\n", sf->sensor_id,
            gain, sw_sensor_fault_offset_ue(sf, p->start_s, job->period_start_s), noise,
            sf->dead ? "yes" : "no", sf->spec);
  }
}

static sw_status_t write_truth(sw_ctx_t *ctx, const sim_job_t *job, const sw_passage_plan_t *p,
                               const sw_train_model_t *t, const sw_sim_output_t *o,
                               const sw_environment_state_t *env, const char *path) {
  sw_file_tmp_t af;
  sw_status_t st = sw_file_tmp_open(ctx, path, &af);
  if (st != SW_OK) return st;
  FILE *f = af.f;
  const sw_bridge_model_t *m = job->model;
  fprintf(f, "# strainwatch-truth: 1\n# bridge: %s\n# passage: %s\n# start_utc: %s\n", m->name, p->id,
          p->start_utc);
  fprintf(f, "# train: %s\n# load: %s\n# speed_mps: %.2f\n# direction: %s\n", p->train,
          sw_load_class_name(p->load), p->speed_mps, p->direction > 0 ? "up" : "down");
  char num[32];
  sw_format_double(num, sizeof num, o->rate_hz);
  fprintf(f, "# sample_rate_hz: %s\n# t_enter_s: %.6f\n# t_leave_s: %.6f\n", num, o->t_enter_s, o->t_leave_s);
  fprintf(f, "# damage: %s\n# irregularity: %s (seed %llu)\n", job->damage_text, job->irregularity_text,
          job->seed);
  write_truth_faults(f, job, p);
  if (job->seasons) /* only then: the files of a world without seasons stay as they were */
    fprintf(f, "# air_c: %.4f\n# girder_c: %.4f\n# E_factor: %.6f\n# end_restraint: %.6f\n", env->air_c,
            env->girder_c, env->E_factor, env->end_restraint);
  fprintf(f, "# axles_behind_first_m: ");
  for (size_t a = 0; a < t->n_axles; a++) {
    sw_format_double(num, sizeof num, t->axle_m[a]);
    fprintf(f, "%s%s", a ? "," : "", num);
  }
  fprintf(f, "\n# axle_loads_kN: ");
  for (size_t a = 0; a < t->n_axles; a++)
    fprintf(f, "%s%.3f", a ? "," : "", t->axle_load_N[a] / 1e3);
  fprintf(f, "\n# columns: clean strain in microstrain; mid-span deflection (mm, downward) and acceleration "
             "(m/s^2)\n");
  fprintf(f, "time_s,first_axle_s_m");
  for (size_t j = 0; j < m->n_sensors; j++)
    fprintf(f, ",%s", m->sensors[j].id);
  for (size_t i = 0; i < m->n_spans; i++)
    fprintf(f, ",defl_mid_mm_span%zu,acc_mid_mps2_span%zu", i + 1, i + 1);
  fputc('\n', f);
  size_t cap = 64 + (m->n_sensors + 2 * m->n_spans) * 24;
  char *line = sw_calloc(ctx, cap, 1);
  if (!line) {
    sw_file_tmp_abort(&af);
    return SW_ENOMEM;
  }
  for (size_t k = 0; k < o->n_samples; k++) {
    char *q = sw_format_fixed(line, (double)k / o->rate_hz, 6);
    *q++ = ',';
    q = sw_format_fixed(q, o->first_axle_s_m[k], 4);
    for (size_t j = 0; j < m->n_sensors; j++) {
      *q++ = ',';
      q = sw_format_fixed(q, o->strain[k * o->n_sensors + j] * 1e6, 4);
    }
    for (size_t i = 0; i < m->n_spans; i++) {
      *q++ = ',';
      q = sw_format_fixed(q, o->defl_mid_m[k * m->n_spans + i] * 1e3, 5);
      *q++ = ',';
      q = sw_format_fixed(q, o->acc_mid_mps2[k * m->n_spans + i], 5);
    }
    *q++ = '\n';
    fwrite(line, 1, (size_t)(q - line), f);
  }
  free(line);
  return sw_file_tmp_commit(ctx, &af);
}

/* The configuration's temperature sensors on span (1-based): their indices into
 * cfg->sensors, at most max of them; how many. */
static size_t span_temperature_sensors(const sw_config_t *cfg, unsigned span, size_t *idx, size_t max) {
  size_t n = 0;
  for (unsigned i = 0; i < cfg->sensors_count && n < max; i++)
    if (cfg->sensors[i].span == span && cfg->sensors[i].kind == SW_CFG_KIND_TEMPERATURE) idx[n++] = i;
  return n;
}

/* The measured temperatures of span's record r: the header's girder temperature
 * with its sensor's noise and, after the n_strain strain channels, a channel per
 * temperature sensor (the girder's with per-sample noise), seeded per passage and
 * span. */
static void record_temperatures(const sim_job_t *job, const sw_passage_plan_t *p, const sw_span_model_t *span,
                                const sw_environment_state_t *env, const size_t *tidx, size_t n_temp,
                                size_t n_strain, sw_record_t *r) {
  const sw_cfg_environment_t *e = &job->cfg->environment;
  sw_rng_t rng;
  sw_rng_seed(&rng, sw_rng_derive(sw_rng_derive(p->seed, TEMPERATURE_STREAM), span->number));
  r->temperature_c = env->girder_c + e->temperature_noise_c * sw_rng_normal(&rng);
  for (size_t c = 0; c < n_temp; c++) {
    snprintf(r->channel[n_strain + c], sizeof r->channel[0], "%s", job->cfg->sensors[tidx[c]].id);
    r->kind[n_strain + c] = SW_KIND_TEMPERATURE;
  }
  for (size_t k = 0; k < r->n_samples; k++)
    for (size_t c = 0; c < n_temp; c++)
      r->ue[k * r->n_channels + n_strain + c] =
          env->girder_c + e->temperature_channel_noise_c * sw_rng_normal(&rng);
}

/* The faults of the gauges sel[] (n of them) at passage p, composed into fault[];
 * whether any applies. */
static bool span_faults(const sim_job_t *job, const sw_passage_plan_t *p, const size_t *sel, size_t n,
                        sw_channel_fault_t *fault) {
  bool any = false;
  for (size_t j = 0; j < n; j++) {
    sw_channel_fault_clear(&fault[j]);
    for (size_t i = 0; i < job->n_faults; i++) {
      const sw_sensor_fault_t *sf = &job->faults[i];
      if (sf->sensor != sel[j] || !sw_sensor_fault_active(sf, p->start_s)) continue;
      sw_sensor_fault_apply(sf, p->start_s, job->period_start_s, &fault[j]);
      any = true;
    }
  }
  return any;
}

/* The record of span for passage p from the simulator's output: its strain gauges
 * with the monitoring system's offset, drift and noise, the gauges' faults and, when the world has
 * seasons, the measured temperatures. Caller destroys *out. */
static sw_status_t span_record(sw_ctx_t *ctx, const sim_job_t *job, const sw_passage_plan_t *p,
                               const sw_span_model_t *span, const sw_sim_output_t *o,
                               const sw_environment_state_t *env, sw_record_t **out) {
  size_t sel[SW_ID_MAX * 64], tidx[SW_ID_MAX * 64];
  size_t ns = span->n_sensors < sizeof sel / sizeof sel[0] ? span->n_sensors : sizeof sel / sizeof sel[0];
  size_t nt =
      job->seasons ? span_temperature_sensors(job->cfg, span->number, tidx, sizeof tidx / sizeof tidx[0]) : 0;
  sw_record_t *r = NULL;
  sw_status_t st = sw_record_create(ctx, ns + nt, o->n_samples, &r);
  if (st != SW_OK) return st;
  snprintf(r->bridge, sizeof r->bridge, "%s", job->model->name);
  r->span = span->number;
  snprintf(r->passage, sizeof r->passage, "%s", p->id);
  snprintf(r->start_utc, sizeof r->start_utc, "%s", p->start_utc);
  r->rate_hz = o->rate_hz;
  snprintf(r->train, sizeof r->train, "%s", p->train);
  r->speed_mps = p->speed_mps;
  for (size_t j = 0; j < ns; j++) {
    sel[j] = span->sensors[j]->index;
    snprintf(r->channel[j], sizeof r->channel[j], "%s", span->sensors[j]->id);
  }
  sw_synth_options_t so = job->synth;
  so.seed = sw_rng_derive(p->seed, span->number);
  /* the strain channels first: straight into the record when they are all of it */
  double *strain = nt ? sw_calloc(ctx, o->n_samples * ns, sizeof *strain) : r->ue;
  if (!strain) {
    sw_record_destroy(r);
    return SW_ENOMEM;
  }
  sw_channel_fault_t *fault = job->n_faults ? sw_calloc(ctx, ns, sizeof *fault) : NULL;
  if (job->n_faults && !fault) {
    if (nt) free(strain);
    sw_record_destroy(r);
    return SW_ENOMEM;
  }
  if (fault && span_faults(job, p, sel, ns, fault))
    sw_sim_synthesize_faulty(o, sel, ns, &so, fault, strain);
  else
    sw_sim_synthesize(o, sel, ns, &so, strain);
  free(fault);
  if (nt) {
    for (size_t k = 0; k < o->n_samples; k++)
      memcpy(r->ue + k * r->n_channels, strain + k * ns, ns * sizeof *strain);
    free(strain);
  }
  if (job->seasons) record_temperatures(job, p, span, env, tidx, nt, ns, r);
  *out = r;
  return SW_OK;
}

/* The bridge model at a passage's conditions (the caller's). Above freezing only
 * the modulus differs from the reference model: scaled from it, a copy instead of
 * an eigensolution (sw_bridge_model_scaled); a frozen girder's restraint changes
 * the modes, and its model is built. */
static sw_status_t passage_model(sw_ctx_t *ctx, const sim_job_t *job, const sw_environment_state_t *env,
                                 sw_bridge_model_t **out) {
  const sw_model_conditions_t cond = {env->E_factor, env->end_restraint};
  if (env->end_restraint > 0)
    return sw_bridge_model_create_at(ctx, job->cfg, job->damage, job->n_damage, 0, &cond, out);
  return sw_bridge_model_scaled(ctx, job->model, env->E_factor, out);
}

/* With seasons, the worker's simulator moved to the model at the passage's
 * conditions: the simulator keeps its workspaces (sw_sim_set_model) unless the
 * model integrates another number of modes, then a new one is made. The model
 * before is freed once nothing points at it. */
static sw_status_t passage_simulator(sw_ctx_t *ctx, const sim_job_t *job, sim_worker_t *w,
                                     const sw_environment_state_t *env) {
  if (!job->seasons) return SW_OK;
  sw_bridge_model_t *m = NULL;
  sw_status_t st = passage_model(ctx, job, env, &m);
  if (st != SW_OK) return st;
  if (sw_sim_set_model(w->sim, m) != SW_OK) { /* its message is replaced by the next one */
    sw_sim_t *fresh = NULL;
    st = sw_sim_create(ctx, m, job->opt, w->max_axles, &fresh);
    if (st != SW_OK) {
      sw_bridge_model_destroy(m);
      return st;
    }
    sw_sim_destroy(w->sim);
    w->sim = fresh;
  }
  sw_bridge_model_destroy(w->model);
  w->model = m;
  return SW_OK;
}

/* Simulates passage i and writes one record per span with sensors (and the truth). */
static sw_status_t do_passage(sw_ctx_t *ctx, sim_job_t *job, sim_worker_t *w, size_t i) {
  const sw_passage_plan_t *p = &job->plan[i];
  const sw_bridge_model_t *m = job->model;
  sw_environment_state_t env;
  passage_state(job, p, &env);
  sw_train_model_t *t = NULL;
  sw_status_t st = sw_train_create(ctx, job->cfg, job->lib, p->train, p->load, &t);
  if (st == SW_OK) st = passage_simulator(ctx, job, w, &env);
  const sw_sim_output_t *o = NULL;
  if (st == SW_OK) st = sw_sim_run(w->sim, t, p->speed_mps, p->direction, job->profile, &o);
  char cid[64];
  compact_id(p->id, cid, sizeof cid);
  for (size_t sp = 0; st == SW_OK && sp < m->n_spans; sp++) {
    const sw_span_model_t *span = &m->spans[sp];
    if (!span->n_sensors) continue;
    sw_record_t *r = NULL;
    st = span_record(ctx, job, p, span, o, &env, &r);
    if (st != SW_OK) break;
    char *path = job->paths[i * job->paths_per + sp];
    snprintf(path, 4096, "%s/%s_span%u_%s.%s", job->dir, m->name, span->number, cid,
             job->hdf5 ? "h5" : "csv");
    if (job->hdf5) {
      const sw_record_t *one[1] = {r};
      st = sw_record_write_hdf5(ctx, one, 1, path);
    } else {
      st = sw_record_write_csv(ctx, r, path);
    }
    if (st != SW_OK) path[0] = '\0';
    sw_record_destroy(r);
  }
  if (st == SW_OK && job->truth) {
    char *path = job->paths[i * job->paths_per + m->n_spans];
    snprintf(path, 4096, "%s/%s_%s.truth.csv", job->dir, m->name, cid);
    st = write_truth(ctx, job, p, t, o, &env, path);
    if (st != SW_OK) path[0] = '\0';
  }
  sw_train_destroy(t);
  return st;
}

/* A worker of the core pool: its simulator, made on its own thread for the largest
 * train of the plan, reused for every passage it takes. */
static sw_status_t worker_init(void *arg, sw_pool_worker_t *w) {
  sim_job_t *job = arg;
  if (job->thread_init) job->thread_init();
  sim_worker_t *wl = sw_calloc(w->ctx, 1, sizeof *wl);
  w->local = wl;
  if (!wl) return SW_ENOMEM;
  size_t max_axles = 0;
  for (size_t i = 0; i < job->n; i++) {
    sw_train_model_t *t = NULL;
    if (sw_train_create(w->ctx, job->cfg, job->lib, job->plan[i].train, job->plan[i].load, &t) == SW_OK &&
        t->n_axles > max_axles)
      max_axles = t->n_axles;
    sw_train_destroy(t);
  }
  wl->max_axles = max_axles;
  return sw_sim_create(w->ctx, job->model, job->opt, max_axles, &wl->sim);
}

static sw_status_t worker(void *arg, sw_pool_worker_t *w, size_t i) {
  sim_job_t *job = arg;
  sw_status_t st = do_passage(w->ctx, job, w->local, i);
  size_t d = atomic_fetch_add(&job->done, 1) + 1;
  if (st == SW_OK && job->progress) {
    fputc('\r', stderr);
    fprintf(stderr, sw_msg("strainwatch: simulated %zu/%zu passages"), d, job->n);
  }
  return st;
}

static void worker_fini(void *arg, sw_pool_worker_t *w) {
  (void)arg;
  sim_worker_t *wl = w->local;
  if (wl) {
    sw_sim_destroy(wl->sim);
    sw_bridge_model_destroy(wl->model);
  }
  free(wl);
}

void sw_simulate_options_init(sw_simulate_options_t *o) {
  memset(o, 0, sizeof *o);
  o->passages = 30;
  o->seed = 1;
  o->speed_mps = o->noise_ue = o->drift_ue = o->offset_ue = o->temperature_c = NAN;
  o->environment = SW_ENVIRONMENT_CONFIG;
  o->load = -1;
  o->jobs = sysconf(_SC_NPROCESSORS_ONLN);
}

/* The period to simulate: the option's, or the month of SOURCE_DATE_EPOCH (else
 * now) when none is given; its bounds in t0, t1. SW_EUSAGE naming --period. */
static sw_status_t simulate_period(sw_ctx_t *ctx, const char **period, char *buf, size_t n, long long *t0,
                                   long long *t1) {
  sw_period_unit_t unit;
  if (!*period) {
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    long long now = sde ? strtoll(sde, NULL, 10) : (long long)time(NULL);
    sw_period_id(now, SW_PERIOD_UNIT_MONTH, buf, n);
    *period = buf;
  }
  if (sw_period_parse(ctx, *period, t0, t1, &unit) != SW_OK) {
    sw_fail_prefix(ctx, "--period");
    return as_usage(ctx);
  }
  return SW_OK;
}

/* The --damage SPECs parsed into damage[], and the text of all the degradation the
 * records say they have (the configuration's zones and the options'; "none"). */
static sw_status_t simulate_damage(sw_ctx_t *ctx, const sw_config_t *cfg, const char *const *args,
                                   size_t n_args, sw_cfg_damage_t *damage, char *text, size_t text_n) {
  size_t dlen = 0;
  text[0] = '\0';
  for (unsigned k = 0; k < cfg->damage_count; k++)
    dlen += (size_t)snprintf(text + dlen, dlen < text_n ? text_n - dlen : 0,
                             "%sspan=%u,x=%g,length=%g,alpha=%g", dlen ? ";" : "", cfg->damage[k].span,
                             cfg->damage[k].x_m, cfg->damage[k].length_m, cfg->damage[k].alpha);
  for (size_t k = 0; k < n_args; k++) {
    if (sw_config_parse_damage(ctx, cfg, args[k], &damage[k]) != SW_OK) return as_usage(ctx);
    if (dlen < text_n) dlen += (size_t)snprintf(text + dlen, text_n - dlen, "%s%s", dlen ? ";" : "", args[k]);
  }
  if (!text[0]) snprintf(text, text_n, "none");
  return SW_OK;
}

static const char *const spectrum_names[] = {"tbt3352", "german-low", "german-high", "none"};

/* The irregularity spectrum: --irregularity's, or the configuration's. */
static sw_status_t simulate_spectrum(sw_ctx_t *ctx, const sw_config_t *cfg, const char *irr,
                                     sw_spectrum_t *out) {
  *out = cfg->irregularity.spectrum;
  if (!irr) return SW_OK;
  int k = 0;
  while (k < 4 && strcmp(spectrum_names[k], irr) != 0)
    k++;
  if (k == 4)
    return sw_fail(ctx, SW_EUSAGE, "--irregularity %s: expected tbt3352, german-low, german-high or none",
                   irr);
  *out = (sw_spectrum_t)k;
  return SW_OK;
}

/* The output folder made, and found writable, before any passage is simulated. */
static sw_status_t simulate_output_dir(sw_ctx_t *ctx, const char *dir) {
  sw_status_t st = sw_mkdir_p(ctx, dir);
  if (st != SW_OK) return st;
  char probe[4096];
  snprintf(probe, sizeof probe, "%s/.strainwatch-probe.%ld", dir, (long)getpid());
  FILE *f = fopen(probe, "wb");
  if (!f)
    return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot write into the output folder: %s", dir, strerror(errno));
  fclose(f);
  remove(probe);
  return SW_OK;
}

sw_status_t sw_pipeline_simulate(sw_ctx_t *ctx, const sw_simulate_options_t *o) {
  const char *cfg_path = o->config_path, *dir = o->out_dir, *period = o->period, *train = o->train;
  const char *irr = o->irregularity;
  const char *const *damage_args = o->damage;
  size_t n_damage = o->n_damage;
  double speed = o->speed_mps, noise = o->noise_ue, drift = o->drift_ue, offset = o->offset_ue;
  long passages = (long)o->passages, jobs = o->jobs;
  unsigned long long seed = o->seed;
  int load = o->load, truth = o->truth, hdf5 = o->hdf5;
  if (!dir) return sw_fail(ctx, SW_EUSAGE, "-o DIR is required");
  if (n_damage > MAX_DAMAGE_ARGS)
    return sw_fail(ctx, SW_EUSAGE, "more than %d --damage options", MAX_DAMAGE_ARGS);
  if (o->n_sensor_fault > SW_SIMULATE_MAX_FAULTS)
    return sw_fail(ctx, SW_EUSAGE, "more than %d --sensor-fault options", SW_SIMULATE_MAX_FAULTS);
  if (jobs < 1) jobs = 1;
  if (isfinite(o->temperature_c) && !(o->temperature_c >= -80 && o->temperature_c <= 100))
    return sw_fail(ctx, SW_EUSAGE, "--temperature %g: expected the girder's temperature in degC, -80 to 100",
                   o->temperature_c);
  if (o->environment != SW_ENVIRONMENT_CONFIG && o->environment != SW_ENVIRONMENT_NONE)
    return sw_fail(ctx, SW_EUSAGE, "--environment: expected config or none");

  /* everything that can be wrong with the arguments is found before anything is written */
  long long t0, t1;
  char period_buf[16];
  sw_status_t st = simulate_period(ctx, &period, period_buf, sizeof period_buf, &t0, &t1);
  if (st != SW_OK) return st;
  sw_config_t *cfg = NULL;
  st = sw_pipeline_load_config(ctx, cfg_path, &cfg);
  if (st != SW_OK) return st;
  sw_cfg_damage_t damage[MAX_DAMAGE_ARGS];
  char damage_text[2048];
  sw_spectrum_t spectrum;
  st = simulate_damage(ctx, cfg, damage_args, n_damage, damage, damage_text, sizeof damage_text);
  if (st == SW_OK) st = simulate_spectrum(ctx, cfg, irr, &spectrum);
  if (st != SW_OK) {
    sw_config_destroy(cfg);
    return st;
  }
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *model = NULL;
  sw_profile_t *profile = NULL;
  sw_passage_plan_t *plan = NULL;
  sim_job_t job;
  memset(&job, 0, sizeof job);
  sw_status_t rc = SW_OK;
  st = sw_train_library_load(ctx, &lib);
  if (st == SW_OK) st = sw_bridge_model_create(ctx, cfg, damage, n_damage, &model);
  sw_sensor_fault_t faults[SW_SIMULATE_MAX_FAULTS];
  for (size_t k = 0; st == SW_OK && k < o->n_sensor_fault; k++)
    st = sw_sensor_fault_parse(ctx, model, o->sensor_fault[k], &faults[k]);
  if (st == SW_OK) {
    plan = sw_calloc(ctx, (size_t)passages, sizeof *plan);
    st = plan ? SW_OK : SW_ENOMEM;
  }
  sw_plan_pins_t pins = {train, speed, load};
  if (st == SW_OK) st = sw_sim_plan_period(ctx, cfg, t0, t1, (size_t)passages, seed, &pins, plan);
  /* every train of the plan must exist */
  for (size_t i = 0; st == SW_OK && i < (size_t)passages; i++) {
    sw_train_model_t *t = NULL;
    st = sw_train_create(ctx, cfg, lib, plan[i].train, plan[i].load, &t);
    sw_train_destroy(t);
  }
  if (st == SW_EUSAGE) {
    rc = st;
    goto done;
  }
  sw_sim_options_t opt;
  sw_sim_options_default(cfg, &opt);
  if (st == SW_OK) {
    /* one profile along the whole line that every wheel runs over, long enough for
     * the approach and the train on either side */
    double margin = opt.trigger_distance_m + 1000.0;
    st = sw_profile_create(ctx, spectrum, cfg->irregularity.min_wavelength_m,
                           cfg->irregularity.max_wavelength_m, -margin, model->line_length_m + margin, 0.1,
                           sw_rng_derive(seed, 0x1e9), &profile);
  }
  if (st == SW_OK) st = simulate_output_dir(ctx, dir);
  if (st != SW_OK) {
    rc = st;
    goto done;
  }
  job.cfg = cfg;
  job.lib = lib;
  job.model = model;
  job.profile = profile;
  job.opt = &opt;
  job.plan = plan;
  job.n = (size_t)passages;
  job.dir = dir;
  job.truth = truth;
  job.hdf5 = hdf5;
  job.synth.noise_ue = isfinite(noise) ? noise : cfg->records.noise_ue;
  job.synth.drift_ue = isfinite(drift) ? drift : cfg->records.drift_ue;
  job.synth.offset_ue = isfinite(offset) ? offset : cfg->records.offset_ue;
  job.faults = faults;
  job.n_faults = o->n_sensor_fault;
  job.period_start_s = t0;
  job.damage_text = damage_text;
  job.damage = damage;
  job.n_damage = n_damage;
  job.pinned = isfinite(o->temperature_c);
  job.pinned_c = o->temperature_c;
  job.seasons = job.pinned || (cfg->environment.enabled && o->environment == SW_ENVIRONMENT_CONFIG);
  job.weather_seed = sw_rng_derive(seed, WEATHER_STREAM);
  job.irregularity_text = spectrum_names[spectrum];
  job.seed = seed;
  job.paths_per = model->n_spans + 1;
  job.paths = sw_calloc(ctx, job.n * job.paths_per, sizeof *job.paths);
  job.progress = o->progress == SW_PROGRESS_TTY;
  job.thread_init = o->thread_init;
  if (!job.paths) {
    rc = SW_ENOMEM;
    goto done;
  }
  sw_pool_task_t task = {job.n, worker, worker_init, worker_fini, &job};
  rc = sw_pool_run(ctx, &task, jobs);
  if (job.progress) fputc('\n', stderr);
  for (size_t i = 0; i < job.n * job.paths_per; i++)
    if (job.paths[i][0] && o->out) fprintf(o->out, "%s\n", job.paths[i]);
  if (rc == SW_OK)
    sw_log(ctx, SW_LOG_INFO, "%zu passages of %s over period %s written to %s", job.n, model->name, period,
           dir);
done:
  free(job.paths);
  free(plan);
  sw_profile_destroy(profile);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return rc;
}
