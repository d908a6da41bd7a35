/* strainwatch simulate: the options of sw_pipeline_simulate; the paths written on stdout. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_model.h"
#include "sw_pipeline.h"
#include "sw_sim.h"

/* Sane bound on speed: 150 m/s (540 km/h) is above every operating train. */
#define MAX_SPEED_MPS 150.0
#define MAX_DAMAGE_ARGS SW_SIMULATE_MAX_DAMAGE
#define MAX_FAULT_ARGS SW_SIMULATE_MAX_FAULTS
#define MAX_PASSAGES 100000

static int parse_double(const char *s, double *out) {
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end || errno || !isfinite(v)) return -1;
  *out = v;
  return 0;
}

static void usage_text(void) {
  printf(sw_msg(
      "usage: strainwatch simulate [-c CONFIG] -o DIR [--period ID] [--passages N] [--seed S]\n"
      "         [--train NAME] [--speed MPS] [--load CLASS] [--damage SPEC]... [--noise SIGMA_UE]\n"
      "         [--irregularity SPECTRUM|none] [--drift UE] [--offset UE] [--truth] [--format csv|hdf5]\n"
      "         [--temperature C] [--environment config|none] [--sensor-fault SPEC]... [--jobs N]\n"
      "       (-c, -o are also --config, --output)\n"
      "Simulates N passages spread over the monitoring period ID (2026-11, 2026-W45 or\n"
      "2026-11-03) and writes one record per passage and span with sensors into DIR, in the\n"
      "strainwatch-record 1 CSV dialect (or HDF5, one file per record); --truth adds the\n"
      "clean strain, mid-span deflection and acceleration, the axle positions and, with\n"
      "seasons, the air and girder temperatures, modulus factor and end restraint. Without\n"
      "--period: the month of SOURCE_DATE_EPOCH, else the current month. Defaults: 30\n"
      "passages, seed 1, the configuration's traffic mix, noise, drift, sensor offsets,\n"
      "irregularity and environment; each switched off by 0 (or none).\n"
      "  --damage span=S,x=X,length=L,alpha=A   bottom-flange modulus reduced by A over L m\n"
      "                                          centred X m from the fixed bearing of span S\n"
      "  --load empty|partial|normal|full       --irregularity tbt3352|german-low|german-high|none\n"
      "  --environment config|none  seasons as the configuration's environment says (config, the\n"
      "                          default) or none: every passage at the reference temperature\n"
      "  --temperature C          the girder pinned at C degC (-80 to 100): the model at it, the\n"
      "                          records carry it (also when the environment is off)\n"
      "  --sensor-fault SENSOR:KEY=VALUE[,...]   a gauge's fault in its records: gain=F (its strain\n"
      "                          times F > 0), offset=UE, drift=UE (per month, walking), noise=F (its\n"
      "                          noise times F), or SENSOR:dead (reads a constant); from=PERIOD: only\n"
      "                          passages from that period's start on (default: all)\n"
      "Prints the paths written on stdout.\n"));
}

enum {
  O_PERIOD = 256,
  O_PASSAGES,
  O_SEED,
  O_TRAIN,
  O_SPEED,
  O_LOAD,
  O_DAMAGE,
  O_NOISE,
  O_IRR,
  O_DRIFT,
  O_TRUTH,
  O_FORMAT,
  O_JOBS,
  O_OFFSET,
  O_TEMPERATURE,
  O_ENVIRONMENT,
  O_SENSOR_FAULT
};

/* The options of what the monitoring system adds (--noise, --drift, --offset) and of
 * the environment (--temperature, --environment) into o; the usage error's exit
 * code, or 0. */
static int measurement_option(cli_globals_t *g, int c, const char *optarg, sw_simulate_options_t *o) {
  switch (c) {
  case O_NOISE:
    if (parse_double(optarg, &o->noise_ue) || o->noise_ue < 0 || o->noise_ue > 1e4)
      return cli_usage_error(g, "simulate", "--noise %s: expected a standard deviation in microstrain >= 0",
                             optarg);
    return 0;
  case O_DRIFT:
    if (parse_double(optarg, &o->drift_ue) || o->drift_ue < 0 || o->drift_ue > 1e4)
      return cli_usage_error(g, "simulate", "--drift %s: expected a drift in microstrain >= 0", optarg);
    return 0;
  case O_OFFSET:
    if (parse_double(optarg, &o->offset_ue) || o->offset_ue < 0 || o->offset_ue > 1e4)
      return cli_usage_error(g, "simulate", "--offset %s: expected an offset spread in microstrain >= 0",
                             optarg);
    return 0;
  case O_TEMPERATURE:
    if (parse_double(optarg, &o->temperature_c) || o->temperature_c < -80 || o->temperature_c > 100)
      return cli_usage_error(
          g, "simulate", "--temperature %s: expected the girder's temperature in degC, -80 to 100", optarg);
    return 0;
  case O_ENVIRONMENT:
    if (strcmp(optarg, "config") == 0)
      o->environment = SW_ENVIRONMENT_CONFIG;
    else if (strcmp(optarg, "none") == 0)
      o->environment = SW_ENVIRONMENT_NONE;
    else
      return cli_usage_error(g, "simulate", "--environment %s: expected config or none", optarg);
    return 0;
  default: return 0;
  }
}

int cli_cmd_simulate(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"period", required_argument, NULL, O_PERIOD},
                                       {"passages", required_argument, NULL, O_PASSAGES},
                                       {"seed", required_argument, NULL, O_SEED},
                                       {"train", required_argument, NULL, O_TRAIN},
                                       {"speed", required_argument, NULL, O_SPEED},
                                       {"load", required_argument, NULL, O_LOAD},
                                       {"damage", required_argument, NULL, O_DAMAGE},
                                       {"noise", required_argument, NULL, O_NOISE},
                                       {"irregularity", required_argument, NULL, O_IRR},
                                       {"drift", required_argument, NULL, O_DRIFT},
                                       {"offset", required_argument, NULL, O_OFFSET},
                                       {"truth", no_argument, NULL, O_TRUTH},
                                       {"format", required_argument, NULL, O_FORMAT},
                                       {"jobs", required_argument, NULL, O_JOBS},
                                       {"temperature", required_argument, NULL, O_TEMPERATURE},
                                       {"environment", required_argument, NULL, O_ENVIRONMENT},
                                       {"sensor-fault", required_argument, NULL, O_SENSOR_FAULT},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *dir = NULL, *period = NULL, *train = NULL, *irr = NULL;
  const char *damage_args[MAX_DAMAGE_ARGS];
  size_t n_damage = 0;
  const char *fault_args[MAX_FAULT_ARGS];
  size_t n_fault = 0;
  double speed = NAN;
  sw_simulate_options_t o;
  sw_simulate_options_init(&o);
  long passages = 30, jobs = sysconf(_SC_NPROCESSORS_ONLN);
  unsigned long long seed = 1;
  int load = -1, truth = 0, hdf5 = 0, c, rc;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:o:h", opts, NULL)) != -1) {
    char *end = NULL;
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'o': dir = optarg; break;
    case O_PERIOD: period = optarg; break;
    case O_PASSAGES:
      passages = strtol(optarg, &end, 10);
      if (end == optarg || *end || passages < 1 || passages > MAX_PASSAGES)
        return cli_usage_error(g, "simulate", "--passages %s: expected a whole number from 1 to %d", optarg,
                               MAX_PASSAGES);
      break;
    case O_SEED:
      errno = 0;
      seed = strtoull(optarg, &end, 10);
      if (end == optarg || *end || errno || optarg[0] == '-')
        return cli_usage_error(g, "simulate", "--seed %s: expected a whole number >= 0", optarg);
      break;
    case O_TRAIN: train = optarg; break;
    case O_SPEED:
      if (parse_double(optarg, &speed) || !(speed > 0) || speed > MAX_SPEED_MPS)
        return cli_usage_error(g, "simulate", "--speed %s: expected a speed in m/s above 0 and at most %g",
                               optarg, MAX_SPEED_MPS);
      break;
    case O_LOAD:
      load = sw_load_class_parse(optarg);
      if (load < 0)
        return cli_usage_error(g, "simulate", "--load %s: expected empty, partial, normal or full", optarg);
      break;
    case O_DAMAGE:
      if (n_damage == MAX_DAMAGE_ARGS)
        return cli_usage_error(g, "simulate", "more than %d --damage options", MAX_DAMAGE_ARGS);
      damage_args[n_damage++] = optarg;
      break;
    case O_SENSOR_FAULT:
      if (n_fault == MAX_FAULT_ARGS)
        return cli_usage_error(g, "simulate", "more than %d --sensor-fault options", MAX_FAULT_ARGS);
      fault_args[n_fault++] = optarg;
      break;
    case O_NOISE:
    case O_DRIFT:
    case O_OFFSET:
    case O_TEMPERATURE:
    case O_ENVIRONMENT:
      if ((rc = measurement_option(g, c, optarg, &o)) != 0) return rc;
      break;
    case O_IRR: irr = optarg; break;
    case O_TRUTH: truth = 1; break;
    case O_FORMAT:
      if (strcmp(optarg, "csv") == 0)
        hdf5 = 0;
      else if (strcmp(optarg, "hdf5") == 0)
        hdf5 = 1;
      else
        return cli_usage_error(g, "simulate", "--format %s: expected csv or hdf5", optarg);
      break;
    case O_JOBS:
      jobs = strtol(optarg, &end, 10);
      if (end == optarg || *end || jobs < 1 || jobs > 256)
        return cli_usage_error(g, "simulate", "--jobs %s: expected 1 to 256", optarg);
      break;
    case 'h': usage_text(); return 0;
    default: return cli_option_error(g, "simulate", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "simulate", argv[optind]);
  if (!dir) return cli_usage_error(g, "simulate", "-o DIR is required");
  if (jobs < 1) jobs = 1;

  o.config_path = cfg_path, o.out_dir = dir, o.period = period, o.passages = (size_t)passages, o.seed = seed;
  o.train = train, o.speed_mps = speed, o.load = load, o.damage = damage_args, o.n_damage = n_damage;
  o.irregularity = irr;
  o.sensor_fault = fault_args, o.n_sensor_fault = n_fault;
  o.truth = truth, o.hdf5 = hdf5, o.jobs = jobs;
  o.progress = cli_progress_mode(g), o.thread_init = cli_thread_setup, o.out = stdout;
  sw_status_t st = sw_pipeline_simulate(&g->ctx, &o);
  if (st == SW_EUSAGE) return cli_usage_error(g, "simulate", "%s", g->ctx.msg);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
