/* Checks of a loaded configuration and the documented defaults for what it leaves
 * out. Every failure names the file, line, column and field path. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "config-private.h"

typedef struct vctx {
  sw_ctx_t *ctx;
  const sw_yaml_index_t *idx;
  const char *label;
} vctx_t;

/* Fails at the position of path, or of its nearest ancestor present in the file. */
static sw_status_t bad(const vctx_t *v, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static sw_status_t bad(const vctx_t *v, const char *path, const char *fmt, ...) {
  char what[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, sw_msg(fmt), ap);
  va_end(ap);
  char p[512];
  snprintf(p, sizeof p, "%s", path);
  const sw_yaml_entry_t *e = NULL;
  for (;;) {
    e = config_yaml_index_find(v->idx, p);
    if (e || !p[0]) break;
    char *cut = strrchr(p, '.');
    char *br = strrchr(p, '[');
    if (br && (!cut || br > cut)) cut = br;
    if (cut)
      *cut = '\0';
    else
      p[0] = '\0';
  }
  if (e)
    return sw_fail(v->ctx, SW_ECONFIG, "%s:%zu:%zu: %s: %s", v->label, e->value.line, e->value.column, path,
                   what);
  return sw_fail(v->ctx, SW_ECONFIG, "%s: %s: %s", v->label, path, what);
}

static int has(const vctx_t *v, const char *path) { return config_yaml_index_find(v->idx, path) != NULL; }

#define PATH(buf, ...) snprintf(buf, sizeof buf, __VA_ARGS__)

static sw_status_t positive(const vctx_t *v, const char *path, double x, const char *unit) {
  if (!isfinite(x) || x <= 0) return bad(v, path, "%g is not allowed, expected a value > 0 %s", x, unit);
  return SW_OK;
}

static sw_status_t in_range(const vctx_t *v, const char *path, double x, double lo, double hi,
                            const char *what) {
  if (!isfinite(x) || x < lo || x > hi)
    return bad(v, path, "%g is out of range, expected %s in [%g, %g]", x, what, lo, hi);
  return SW_OK;
}

/* Ids and names become CSV column names and folder names: keep them plain. */
static sw_status_t plain_name(const vctx_t *v, const char *path, const char *s, size_t max) {
  size_t n = strlen(s);
  if (n == 0) return bad(v, path, "empty, expected a name");
  if (n > max) return bad(v, path, "'%.40s...' is %zu characters long, expected at most %zu", s, n, max);
  if (s[0] == '.' || s[0] == '-')
    return bad(v, path, "'%s' starts with '%c', expected a letter or digit first", s, s[0]);
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (!(isalnum(c) || c == '_' || c == '-' || c == '.'))
      return bad(v, path, "'%s' has the character '%c', expected letters, digits, '_', '-' or '.'", s,
                 isprint(c) ? c : '?');
  }
  return SW_OK;
}

static sw_status_t check_section(const vctx_t *v, sw_cfg_section_t *sec, double *height_m) {
  char p[256];
  sw_status_t st;
  unsigned nbottom = 0;
  double zmin = INFINITY, zmax = -INFINITY;
  for (unsigned i = 0; i < sec->plates_count; i++) {
    sw_cfg_plate_t *pl = &sec->plates[i];
    PATH(p, "bridge.section.plates[%u].width_m", i + 1);
    if ((st = positive(v, p, pl->width_m, "m"))) return st;
    PATH(p, "bridge.section.plates[%u].thickness_m", i + 1);
    if ((st = positive(v, p, pl->thickness_m, "m"))) return st;
    PATH(p, "bridge.section.plates[%u].E_Pa", i + 1);
    if ((st = positive(v, p, pl->E_Pa, "Pa"))) return st;
    PATH(p, "bridge.section.plates[%u].z_m", i + 1);
    if (!isfinite(pl->z_m) || pl->z_m - pl->thickness_m / 2 < -1e-9)
      return bad(v, p, "%g puts the plate below the soffit, expected z_m >= thickness_m/2 = %g", pl->z_m,
                 pl->thickness_m / 2);
    if (pl->role == SW_PLATE_BOTTOM) nbottom++;
    zmin = fmin(zmin, pl->z_m - pl->thickness_m / 2);
    zmax = fmax(zmax, pl->z_m + pl->thickness_m / 2);
  }
  /* The soffit is z = 0 by definition; a gap there would misplace "bottom" sensors. */
  if (zmin > 1e-3)
    return bad(v, "bridge.section.plates",
               "the lowest plate's underside is at %g m, expected one plate touching the soffit "
               "(z_m - thickness_m/2 = 0)",
               zmin);
  if (nbottom != 1)
    return bad(v, "bridge.section.plates",
               "%u plates have role 'bottom', expected exactly one (the flange that damage degrades)",
               nbottom);
  *height_m = zmax;
  if (!has(v, "bridge.section.stiffness_factor")) sec->stiffness_factor = 1.0;
  if ((st = positive(v, "bridge.section.mass_kg_m", sec->mass_kg_m, "kg/m"))) return st;
  if ((st = positive(v, "bridge.section.stiffness_factor", sec->stiffness_factor, ""))) return st;
  if (!isfinite(sec->damping_ratio) || sec->damping_ratio < 0 || sec->damping_ratio >= 1)
    return bad(v, "bridge.section.damping_ratio", "%g is out of range, expected a ratio in [0, 1)",
               sec->damping_ratio);
  return SW_OK;
}

static sw_status_t check_spans(const vctx_t *v, sw_cfg_bridge_t *b) {
  char p[256];
  sw_status_t st;
  for (unsigned i = 0; i < b->spans_count; i++) {
    sw_cfg_span_t *s = &b->spans[i];
    PATH(p, "bridge.spans[%u].length_m", i + 1);
    if ((st = positive(v, p, s->length_m, "m"))) return st;
    PATH(p, "bridge.spans[%u].span_m", i + 1);
    if ((st = positive(v, p, s->span_m, "m"))) return st;
    if (s->span_m > s->length_m)
      return bad(
          v, p,
          "calculation span %g m is longer than the girder (length_m %g m), expected span_m <= length_m",
          s->span_m, s->length_m);
    PATH(p, "bridge.spans[%u].bearings", i + 1);
    if ((s->bearings.start == SW_BEARING_FIXED) == (s->bearings.end == SW_BEARING_FIXED))
      return bad(v, p, "start: %s, end: %s; expected one fixed and one sliding bearing",
                 config_enum_name(config_bearing_sv, 2, (int)s->bearings.start),
                 config_enum_name(config_bearing_sv, 2, (int)s->bearings.end));
    PATH(p, "bridge.spans[%u].stiffness_factor", i + 1);
    s->has_stiffness_factor = has(v, p);
    if (s->has_stiffness_factor && (st = positive(v, p, s->stiffness_factor, ""))) return st;
    PATH(p, "bridge.spans[%u].mass_kg_m", i + 1);
    s->has_mass = has(v, p);
    if (s->has_mass && (st = positive(v, p, s->mass_kg_m, "kg/m"))) return st;
    PATH(p, "bridge.spans[%u].damping_ratio", i + 1);
    s->has_damping = has(v, p);
    if (s->has_damping && (!isfinite(s->damping_ratio) || s->damping_ratio < 0 || s->damping_ratio >= 1))
      return bad(v, p, "%g is out of range, expected a ratio in [0, 1)", s->damping_ratio);
  }
  return SW_OK;
}

typedef struct id_ref {
  const char *id;
  unsigned index;
} id_ref_t;

static int cmp_id_ref(const void *a, const void *b) {
  const id_ref_t *x = a, *y = b;
  int c = strcmp(x->id, y->id);
  if (c) return c;
  return (x->index > y->index) - (x->index < y->index);
}

/* A displacement, temperature or acceleration sensor: where it is, and no strain
 * gauge's fibre or gauge length. */
static sw_status_t check_other_sensor(const vctx_t *v, const sw_cfg_sensor_t *s, unsigned i, double L) {
  char p[256];
  static const char *const kinds[] = {"strain", "displacement", "temperature", "acceleration"};
  PATH(p, "sensors[%u].fibre", i + 1);
  if (has(v, p))
    return bad(v, p, "sensor %s is a %s sensor: a fibre is a strain gauge's, expected none (or kind: strain)",
               s->id, kinds[s->kind]);
  PATH(p, "sensors[%u].gauge_m", i + 1);
  if (has(v, p))
    return bad(
        v, p, "sensor %s is a %s sensor: a gauge length is a strain gauge's, expected none (or kind: strain)",
        s->id, kinds[s->kind]);
  PATH(p, "sensors[%u].x_m", i + 1);
  if (!isfinite(s->x_m) || s->x_m < 0 || s->x_m > L)
    return bad(v, p,
               "sensor %s at %g m lies outside span %u, expected within [0, %g] m from the fixed bearing",
               s->id, s->x_m, s->span, L);
  return SW_OK;
}

static sw_status_t check_sensors(const vctx_t *v, sw_config_t *cfg, double height_m) {
  char p[256];
  sw_status_t st;
  for (unsigned i = 0; i < cfg->sensors_count; i++) {
    sw_cfg_sensor_t *s = &cfg->sensors[i];
    PATH(p, "sensors[%u].id", i + 1);
    if ((st = plain_name(v, p, s->id, 64))) return st;
    PATH(p, "sensors[%u].span", i + 1);
    if (s->span < 1 || s->span > cfg->bridge.spans_count)
      return bad(v, p, "sensor %s is on span %u, expected a span from 1 to %u", s->id, s->span,
                 cfg->bridge.spans_count);
    double L = cfg->bridge.spans[s->span - 1].span_m;
    PATH(p, "sensors[%u].kind", i + 1);
    if (s->kind == SW_CFG_KIND_IGNORE)
      return bad(v, p,
                 "'ignore' is for a dialect's columns, expected strain, displacement, temperature or "
                 "acceleration");
    if (s->kind != SW_CFG_KIND_STRAIN) {
      if ((st = check_other_sensor(v, s, i, L))) return st;
      continue;
    }
    PATH(p, "sensors[%u].gauge_m", i + 1);
    if (!has(v, p)) s->gauge_m = 0.1;
    if ((st = positive(v, p, s->gauge_m, "m"))) return st;
    PATH(p, "sensors[%u].x_m", i + 1);
    if (!isfinite(s->x_m) || s->x_m - s->gauge_m / 2 < 0 || s->x_m + s->gauge_m / 2 > L)
      return bad(v, p,
                 "sensor %s at %g m with a %g m gauge lies outside span %u, expected its gauge "
                 "within [0, %g] m from the fixed bearing",
                 s->id, s->x_m, s->gauge_m, s->span, L);
    PATH(p, "sensors[%u].fibre", i + 1);
    if (!s->fibre) {
      s->fibre = sw_strdup(v->ctx, "bottom");
      if (!s->fibre) return SW_ENOMEM;
    }
    if (strcmp(s->fibre, "bottom") == 0) {
      s->fibre_z_m = 0.0;
    } else {
      char *end = NULL;
      errno = 0;
      double z = strtod(s->fibre, &end);
      if (end == s->fibre || *end || !isfinite(z) || z < 0 || z > height_m)
        return bad(v, p,
                   "'%s' is not a fibre, expected \"bottom\" or a height above the soffit in "
                   "metres within the section (0 to %g)",
                   s->fibre, height_m);
      s->fibre_z_m = z;
    }
  }
  /* duplicate ids: sort references, compare neighbours */
  if (cfg->sensors_count > 1) {
    id_ref_t *r = sw_calloc(v->ctx, cfg->sensors_count, sizeof *r);
    if (!r) return SW_ENOMEM;
    for (unsigned i = 0; i < cfg->sensors_count; i++)
      r[i] = (id_ref_t){cfg->sensors[i].id, i};
    qsort(r, cfg->sensors_count, sizeof *r, cmp_id_ref);
    for (unsigned i = 1; i < cfg->sensors_count; i++) {
      if (strcmp(r[i].id, r[i - 1].id) == 0) {
        PATH(p, "sensors[%u].id", r[i].index + 1);
        unsigned first = r[i - 1].index + 1;
        const char *id = r[i].id;
        free(r);
        return bad(v, p, "duplicate sensor id '%s' (also sensors[%u]), expected unique ids", id, first);
      }
    }
    free(r);
  }
  return SW_OK;
}

static sw_status_t check_damage(const vctx_t *v, sw_config_t *cfg) {
  char p[256];
  sw_status_t st;
  for (unsigned i = 0; i < cfg->damage_count; i++) {
    sw_cfg_damage_t *d = &cfg->damage[i];
    PATH(p, "damage[%u].span", i + 1);
    if (d->span < 1 || d->span > cfg->bridge.spans_count)
      return bad(v, p, "damage zone on span %u, expected a span from 1 to %u", d->span,
                 cfg->bridge.spans_count);
    PATH(p, "damage[%u].length_m", i + 1);
    if ((st = positive(v, p, d->length_m, "m"))) return st;
    PATH(p, "damage[%u].alpha", i + 1);
    if ((st = in_range(v, p, d->alpha, 0.0, 0.95, "a modulus reduction"))) return st;
    double L = cfg->bridge.spans[d->span - 1].span_m;
    PATH(p, "damage[%u].x_m", i + 1);
    if (!isfinite(d->x_m) || d->x_m - d->length_m / 2 < 0 || d->x_m + d->length_m / 2 > L)
      return bad(v, p,
                 "zone centred at %g m over %g m lies outside span %u, expected it within [0, %g] m "
                 "from the fixed bearing",
                 d->x_m, d->length_m, d->span, L);
  }
  return SW_OK;
}

static sw_status_t check_shares(const vctx_t *v, const char *list, sw_cfg_train_share_t *s, unsigned n,
                                const char *const *allowed) {
  char p[256];
  double total = 0;
  for (unsigned i = 0; i < n; i++) {
    PATH(p, "%s[%u].share", list, i + 1);
    if (!isfinite(s[i].share) || s[i].share < 0)
      return bad(v, p, "%g is not allowed, expected a share >= 0", s[i].share);
    total += s[i].share;
    if (allowed) {
      size_t k = 0;
      while (allowed[k] && strcmp(allowed[k], s[i].name) != 0)
        k++;
      if (!allowed[k]) {
        PATH(p, "%s[%u].name", list, i + 1);
        return bad(v, p, "unknown load class '%s', expected one of: empty, normal, full, partial", s[i].name);
      }
    }
  }
  if (n && total <= 0) return bad(v, list, "shares add up to 0, expected a positive total");
  return SW_OK;
}

static sw_status_t set_default_shares(sw_ctx_t *ctx, sw_cfg_train_share_t **out, unsigned *count,
                                      const char *const *names, const double *shares, unsigned n) {
  sw_cfg_train_share_t *s = sw_calloc(ctx, n, sizeof *s);
  if (!s) return SW_ENOMEM;
  *out = s;
  *count = n;
  for (unsigned i = 0; i < n; i++) {
    s[i].name = sw_strdup(ctx, names[i]);
    if (!s[i].name) return SW_ENOMEM;
    s[i].share = shares[i];
  }
  return SW_OK;
}

/* Upper bound on train speed: 150 m/s (540 km/h) is beyond every operating line. */
#define MAX_SPEED_MPS 150.0

static sw_status_t check_rest(const vctx_t *v, sw_config_t *cfg) {
  sw_status_t st;
  /* mesh */
  if (!has(v, "mesh.max_element_m")) cfg->mesh.max_element_m = 0.5;
  if (!has(v, "mesh.modes")) cfg->mesh.modes = 10;
  if ((st = positive(v, "mesh.max_element_m", cfg->mesh.max_element_m, "m"))) return st;
  if (cfg->mesh.modes < 1 || cfg->mesh.modes > 200)
    return bad(v, "mesh.modes", "%u modes, expected 1 to 200", cfg->mesh.modes);

  /* traffic: defaults are the paper's mix (mostly CRH2) and speed band */
  sw_cfg_traffic_t *t = &cfg->traffic;
  if (!t->trains) {
    static const char *const names[] = {"CRH2", "CRH380A"};
    static const double shares[] = {0.8, 0.2};
    if ((st = set_default_shares(v->ctx, &t->trains, &t->trains_count, names, shares, 2))) return st;
  }
  if (!t->loads) {
    static const char *const names[] = {"normal", "full", "partial", "empty"};
    static const double shares[] = {0.6, 0.2, 0.15, 0.05};
    if ((st = set_default_shares(v->ctx, &t->loads, &t->loads_count, names, shares, 4))) return st;
  }
  if (!has(v, "traffic.speed_min_mps")) t->speed_min_mps = 72.0;
  if (!has(v, "traffic.speed_max_mps")) t->speed_max_mps = 83.0;
  if ((st = check_shares(v, "traffic.trains", t->trains, t->trains_count, NULL))) return st;
  static const char *const load_names[] = {"empty", "normal", "full", "partial", NULL};
  if ((st = check_shares(v, "traffic.loads", t->loads, t->loads_count, load_names))) return st;
  if ((st = in_range(v, "traffic.speed_min_mps", t->speed_min_mps, 1e-3, MAX_SPEED_MPS, "a speed in m/s")))
    return st;
  if ((st = in_range(v, "traffic.speed_max_mps", t->speed_max_mps, t->speed_min_mps, MAX_SPEED_MPS,
                     "a speed in m/s not below speed_min_mps")))
    return st;

  /* irregularity: TB/T 3352-2014 is valid for wavelengths 2-200 m */
  sw_cfg_irregularity_t *ir = &cfg->irregularity;
  if (!has(v, "irregularity.min_wavelength_m")) ir->min_wavelength_m = 2.0;
  if (!has(v, "irregularity.max_wavelength_m")) ir->max_wavelength_m = 80.0;
  if ((st = positive(v, "irregularity.min_wavelength_m", ir->min_wavelength_m, "m"))) return st;
  if (!(ir->max_wavelength_m > ir->min_wavelength_m) || !isfinite(ir->max_wavelength_m))
    return bad(v, "irregularity.max_wavelength_m", "%g m, expected more than min_wavelength_m (%g m)",
               ir->max_wavelength_m, ir->min_wavelength_m);

  /* records: the paper's trigger window (500 m, 40 s, 400 Hz) */
  sw_cfg_records_t *r = &cfg->records;
  if (!has(v, "records.rate_hz")) r->rate_hz = 400.0;
  if (!has(v, "records.window_s")) r->window_s = 40.0;
  if (!has(v, "records.trigger_distance_m")) r->trigger_distance_m = 500.0;
  if (!has(v, "records.noise_ue")) r->noise_ue = 0.5;
  if (!has(v, "records.drift_ue")) r->drift_ue = 2.0;
  if (!has(v, "records.offset_ue")) r->offset_ue = 5.0;
  if (!r->dialect) {
    r->dialect = sw_strdup(v->ctx, "strainwatch-record 1");
    if (!r->dialect) return SW_ENOMEM;
  }
  if ((st = in_range(v, "records.rate_hz", r->rate_hz, 1.0, 100000.0, "a sample rate in Hz"))) return st;
  if ((st = in_range(v, "records.window_s", r->window_s, 0.1, 3600.0, "a window in s"))) return st;
  if ((st = in_range(v, "records.trigger_distance_m", r->trigger_distance_m, 0.0, 1e5, "a distance in m")))
    return st;
  if ((st = in_range(v, "records.noise_ue", r->noise_ue, 0.0, 1e4, "a noise level in microstrain")))
    return st;
  if ((st = in_range(v, "records.drift_ue", r->drift_ue, 0.0, 1e4, "a drift in microstrain"))) return st;
  if ((st = in_range(v, "records.offset_ue", r->offset_ue, 0.0, 1e4, "an offset spread in microstrain")))
    return st;
  /* simulation: the step must resolve the record (issue: at most a quarter of the
   * sample interval by default) */
  sw_cfg_simulation_t *sim = &cfg->simulation;
  if (!has(v, "simulation.step_s")) sim->step_s = 0;
  if (!has(v, "simulation.approach_m")) sim->approach_m = 200.0;
  if (!has(v, "simulation.modes_max_hz")) sim->modes_max_hz = 120.0;
  if ((st = in_range(v, "simulation.step_s", sim->step_s, 0.0, 1.0 / r->rate_hz,
                     "a step in s, at most the sample interval (0: automatic)")))
    return st;
  if ((st = in_range(v, "simulation.approach_m", sim->approach_m, 1.0, 1e4, "a distance in m"))) return st;
  if ((st = in_range(v, "simulation.modes_max_hz", sim->modes_max_hz, 1.0, 1e4, "a frequency in Hz")))
    return st;
  if (strcmp(r->dialect, "strainwatch-record 1") != 0)
    return bad(v, "records.dialect", "unknown dialect '%s', expected \"strainwatch-record 1\"", r->dialect);
  return SW_OK;
}

static sw_status_t check_trains(const vctx_t *v, const char *list, sw_cfg_train_t *t, unsigned n) {
  char p[256];
  sw_status_t st;
  for (unsigned i = 0; i < n; i++) {
    sw_cfg_train_t *tr = &t[i];
    PATH(p, "%s[%u].name", list, i + 1);
    if ((st = plain_name(v, p, tr->name, 32))) return st;
    if (strcmp(tr->name, SW_TRAIN_UNKNOWN) == 0)
      return bad(v, p,
                 "'%s' is the name of trains in no library, measured from the strain; expected another name",
                 tr->name);
    for (unsigned k = 0; k < i; k++)
      if (strcmp(t[k].name, tr->name) == 0) return bad(v, p, "duplicate train name '%s'", tr->name);
    PATH(p, "%s[%u].passenger_kg", list, i + 1);
    if (!has(v, p)) tr->passenger_kg = 80.0;
    if ((st = in_range(v, p, tr->passenger_kg, 0.0, 500.0, "a mass per passenger in kg"))) return st;
    PATH(p, "%s[%u].load_factors", list, i + 1);
    if (!has(v, p)) tr->load_factors = (sw_cfg_load_factors_t){0.0, 0.5, 1.0, 1.5};
    const double lf[4] = {tr->load_factors.empty, tr->load_factors.partial, tr->load_factors.normal,
                          tr->load_factors.full};
    for (int k = 0; k < 4; k++)
      if ((st = in_range(v, p, lf[k], 0.0, 10.0, "passengers per seat"))) return st;
    for (unsigned k = 0; k < tr->suspensions_count; k++) {
      const sw_cfg_suspension_t *s = &tr->suspensions[k];
      PATH(p, "%s[%u].suspensions[%u]", list, i + 1, k + 1);
      const double pos[] = {s->wheelset_kg,         s->bogie_kg, s->bogie_pitch_kgm2,
                            s->body_pitch_radius_m, s->k1_N_m,   s->k2_N_m};
      for (size_t q = 0; q < sizeof pos / sizeof pos[0]; q++)
        if (!isfinite(pos[q]) || pos[q] <= 0)
          return bad(v, p, "masses, inertias, radius and stiffnesses must be > 0 (found %g)", pos[q]);
      if (!isfinite(s->c1_Ns_m) || s->c1_Ns_m < 0 || !isfinite(s->c2_Ns_m) || s->c2_Ns_m < 0)
        return bad(v, p, "dampings must be >= 0");
    }
    for (unsigned c = 0; c < tr->cars_count; c++) {
      sw_cfg_car_t *car = &tr->cars[c];
      PATH(p, "%s[%u].cars[%u].length_m", list, i + 1, c + 1);
      if ((st = positive(v, p, car->length_m, "m"))) return st;
      PATH(p, "%s[%u].cars[%u].axles_m", list, i + 1, c + 1);
      for (unsigned a = 0; a < car->axles_m_count; a++) {
        double x = car->axles_m[a];
        if (!isfinite(x) || x < 0 || x > car->length_m || (a && x <= car->axles_m[a - 1]))
          return bad(v, p, "axle %u at %g m: expected ascending positions within the car (0 to %g m)", a + 1,
                     x, car->length_m);
      }
      if (car->suspension) {
        const sw_cfg_suspension_t *s = NULL;
        for (unsigned k = 0; k < tr->suspensions_count; k++)
          if (strcmp(tr->suspensions[k].name, car->suspension) == 0) s = &tr->suspensions[k];
        PATH(p, "%s[%u].cars[%u].suspension", list, i + 1, c + 1);
        if (!s)
          return bad(v, p, "unknown suspension '%s', expected one of the train's suspensions",
                     car->suspension);
        if (car->axles_m_count != 4 && car->axles_m_count != 1)
          return bad(v, p,
                     "a car with a suspension needs 4 axles in two bogies (10-DOF car) or 1 (a sprung mass), "
                     "found %u",
                     car->axles_m_count);
        if (car->axle_loads_N)
          return bad(v, p, "give either a suspension (with curb_kg) or axle_loads_N, not both");
        PATH(p, "%s[%u].cars[%u].curb_kg", list, i + 1, c + 1);
        double running = car->axles_m_count == 1 ? s->wheelset_kg : 2 * s->bogie_kg + 4 * s->wheelset_kg;
        if (!isfinite(car->curb_kg) || car->curb_kg <= running)
          return bad(v, p, "curb mass %g kg, expected more than its bogies and wheelsets (%g kg)",
                     car->curb_kg, running);
      } else {
        PATH(p, "%s[%u].cars[%u].axle_loads_N", list, i + 1, c + 1);
        if (car->axle_loads_N_count != car->axles_m_count)
          return bad(v, p, "%u axle loads for %u axles, expected one load per axle (or a suspension)",
                     car->axle_loads_N_count, car->axles_m_count);
        for (unsigned a = 0; a < car->axle_loads_N_count; a++)
          if ((st = positive(v, p, car->axle_loads_N[a], "N"))) return st;
      }
    }
  }
  return SW_OK;
}

sw_status_t config_train_library_validate(sw_ctx_t *ctx, sw_train_library_t *lib, const sw_yaml_index_t *idx,
                                          const char *label) {
  vctx_t v = {ctx, idx, label};
  sw_status_t st = check_trains(&v, "trains", lib->trains, lib->trains_count);
  if (st != SW_OK) return st;
  char p[256];
  for (unsigned i = 0; i < lib->hslm_count; i++) {
    const sw_cfg_hslm_t *h = &lib->hslm[i];
    PATH(p, "hslm[%u]", i + 1);
    if (h->coaches < 1 || !(h->coach_m > 0) || !(h->bogie_axle_m > 0) || !(h->axle_kN > 0))
      return bad(&v, p, "coaches, coach_m, bogie_axle_m and axle_kN must be > 0");
  }
  return SW_OK;
}

/* Fills a missing optional string with its default. */
static sw_status_t str_default(const vctx_t *v, char **s, const char *def) {
  if (*s) return SW_OK;
  *s = sw_strdup(v->ctx, def);
  return *s ? SW_OK : SW_ENOMEM;
}

/* A column entry's unit, bridge and their numbers: the unit one of its kind's (or a
 * strain gauge bridge's output ratio, which needs bridge and gauge_factor); bridge
 * only on a strain column, its numbers only with it, Poisson's ratio for the
 * Poisson bridges. */
static sw_status_t check_column_unit(const vctx_t *v, const sw_cfg_column_t *col, unsigned i, unsigned c) {
  char p[256];
  static const char *const kinds[] = {"strain", "displacement", "temperature", "acceleration", "ignore"};
  sw_quantity_t q = SW_QUANTITY_STRAIN;
  double f;
  PATH(p, "dialects[%u].columns[%u].unit", i + 1, c + 1);
  if (col->unit && col->kind != SW_CFG_KIND_IGNORE) {
    if (sw_unit_find(col->unit, &q, &f) != 0 ||
        ((int)q != (int)col->kind && !(q == SW_QUANTITY_BRIDGE_RATIO && col->kind == SW_CFG_KIND_STRAIN)))
      return bad(v, p, "'%s', expected for a %s column %s%s", col->unit, kinds[col->kind],
                 sw_units_expected((sw_quantity_t)col->kind),
                 col->kind == SW_CFG_KIND_STRAIN ? sw_msg(", or a bridge's output ratio V/V, mV/V or µV/V")
                                                 : "");
  }
  bool bridged = col->bridge != SW_CFG_GAUGE_BRIDGE_NONE;
  static const char *const numbers[] = {"gauge_factor", "poisson", "linearised", "invert"};
  for (size_t k = 0; k < 4 && !bridged; k++) {
    PATH(p, "dialects[%u].columns[%u].%s", i + 1, c + 1, numbers[k]);
    if (has(v, p)) return bad(v, p, "without bridge, expected bridge (quarter, half-bending, ...) with it");
  }
  PATH(p, "dialects[%u].columns[%u]", i + 1, c + 1);
  if (q == SW_QUANTITY_BRIDGE_RATIO && !bridged)
    return bad(v, p,
               "unit '%s' is a bridge output ratio, expected bridge (quarter, half-bending, half-poisson, "
               "full-bending or full-poisson) and gauge_factor",
               col->unit);
  if (!bridged) return SW_OK;
  PATH(p, "dialects[%u].columns[%u].bridge", i + 1, c + 1);
  if (col->kind != SW_CFG_KIND_STRAIN)
    return bad(v, p, "on a %s column, expected it only on strain columns", kinds[col->kind]);
  if (col->unit && q != SW_QUANTITY_BRIDGE_RATIO)
    return bad(v, p, "with unit '%s', which is already strain: expected unit V/V, mV/V or µV/V", col->unit);
  PATH(p, "dialects[%u].columns[%u].gauge_factor", i + 1, c + 1);
  if (!has(v, p))
    return bad(v, (PATH(p, "dialects[%u].columns[%u]", i + 1, c + 1), p),
               "bridge without gauge_factor, expected the gauges' gauge factor (about 2 for foil gauges)");
  sw_status_t st = in_range(v, p, col->gauge_factor, 0.1, 500.0, "a gauge factor");
  if (st) return st;
  bool poisson =
      col->bridge == SW_CFG_GAUGE_BRIDGE_HALF_POISSON || col->bridge == SW_CFG_GAUGE_BRIDGE_FULL_POISSON;
  PATH(p, "dialects[%u].columns[%u].poisson", i + 1, c + 1);
  if (poisson && !has(v, p))
    return bad(
        v, (PATH(p, "dialects[%u].columns[%u]", i + 1, c + 1), p),
        "a Poisson bridge without poisson, expected the member's Poisson's ratio (0.3 for steel, 0.2 for "
        "concrete)");
  if (!poisson && has(v, p))
    return bad(v, p, "with a %s bridge, expected it only with half-poisson or full-poisson",
               col->bridge == SW_CFG_GAUGE_BRIDGE_QUARTER ? "quarter" : "bending");
  if (poisson && (st = in_range(v, p, col->poisson, 0.01, 0.5, "Poisson's ratio"))) return st;
  return SW_OK;
}

/* Entry c of dialect i's column map: a column name or a position, and for a channel
 * exactly one of id and sensor naming a sensor of the configuration of the column's
 * kind. */
static sw_status_t check_column(const vctx_t *v, const sw_config_t *cfg, unsigned i, unsigned c) {
  char p[256];
  static const char *const kinds[] = {"strain", "displacement", "temperature", "acceleration", "ignore"};
  sw_cfg_column_t *col = &cfg->dialects[i].columns[c];
  PATH(p, "dialects[%u].columns[%u].index", i + 1, c + 1);
  bool by_index = has(v, p);
  if (by_index && col->column)
    return bad(v, p,
               "given with column '%s', expected one of them: column for a file with a column line, index "
               "for one without",
               col->column);
  if (by_index && (col->index < 1 || col->index > 4097))
    return bad(v, p, "%u, expected a position from 1 (the first field) to 4097", col->index);
  if (by_index && cfg->dialects[i].format == SW_CFG_FORMAT_MATLAB)
    return bad(v, p, "in a MATLAB dialect, expected column: the channel's label");
  PATH(p, "dialects[%u].columns[%u]", i + 1, c + 1);
  if (!by_index && !col->column)
    return bad(v, p, "no column, expected column (its name) or index (its position)");
  PATH(p, "dialects[%u].columns[%u].column", i + 1, c + 1);
  if (col->column && (!col->column[0] || strlen(col->column) >= 64))
    return bad(v, p, "expected a column name of 1 to 63 characters");
  sw_status_t st = check_column_unit(v, col, i, c);
  if (st) return st;
  PATH(p, "dialects[%u].columns[%u]", i + 1, c + 1);
  if (col->id && col->sensor)
    return bad(v, p, "both id '%s' and sensor '%s', expected one of them (sensor is the older name of id)",
               col->id, col->sensor);
  const char *id = col->id ? col->id : col->sensor;
  if (col->kind == SW_CFG_KIND_IGNORE) return SW_OK; /* an id is allowed but unused */
  if (!id) return bad(v, p, "no id, expected the sensor id of column '%s' (or kind: ignore)", col->column);
  PATH(p, "dialects[%u].columns[%u].%s", i + 1, c + 1, col->id ? "id" : "sensor");
  unsigned k = 0;
  while (k < cfg->sensors_count && strcmp(cfg->sensors[k].id, id) != 0)
    k++;
  if (k == cfg->sensors_count) return bad(v, p, "'%s' is not a sensor of the configuration", id);
  if (cfg->sensors[k].kind != col->kind) {
    PATH(p, "dialects[%u].columns[%u].kind", i + 1, c + 1);
    return bad(v, p, "column '%s' is read as %s, but sensor %s is a %s sensor: expected kind: %s",
               col->column, kinds[col->kind], id, kinds[cfg->sensors[k].kind], kinds[cfg->sensors[k].kind]);
  }
  return SW_OK;
}

/* Whether fmt uses only the conversions the reader knows (%Y %y %m %d %H %M %S %b
 * %%); the first other one into *bad. */
static bool time_format_known(const char *fmt, char *bad_conv) {
  for (const char *c = fmt; *c; c++) {
    if (*c != '%') continue;
    c++;
    if (!*c || !strchr("YymdHMSb%", *c)) {
      *bad_conv = *c ? *c : ' ';
      return false;
    }
  }
  return true;
}

/* A dialect's time-stamp keys: time_columns (not with time_column), time_format
 * and time_zone only with them, a fixed zone, a tolerance in (0, 0.5). */
static sw_status_t check_time_keys(const vctx_t *v, sw_cfg_dialect_t *d, unsigned i) {
  char p[256];
  PATH(p, "dialects[%u].time_columns", i + 1);
  if (d->time_columns_count && d->time_column[0])
    return bad(v, p,
               "given with time_column '%s', expected one of them: time_column for seconds, time_columns "
               "for time stamps",
               d->time_column);
  for (unsigned k = 0; k < d->time_columns_count; k++) {
    PATH(p, "dialects[%u].time_columns[%u]", i + 1, k + 1);
    if (!d->time_columns[k][0] || strlen(d->time_columns[k]) >= 64)
      return bad(v, p, "expected a column name of 1 to 63 characters");
    for (unsigned j = 0; j < k; j++)
      if (strcmp(d->time_columns[j], d->time_columns[k]) == 0)
        return bad(v, p, "'%s' twice, expected each time column once", d->time_columns[k]);
  }
  static const char *const only_with[] = {"time_format", "time_zone", "time_tolerance"};
  for (size_t k = 0; k < 3; k++) {
    PATH(p, "dialects[%u].%s", i + 1, only_with[k]);
    if (has(v, p) && !d->time_columns_count)
      return bad(v, p, "without time_columns, expected time_columns naming the time-stamp columns");
  }
  PATH(p, "dialects[%u].time_format", i + 1);
  char conv;
  if (strlen(d->time_format) >= 64) return bad(v, p, "expected at most 63 characters");
  if (!time_format_known(d->time_format, &conv))
    return bad(v, p,
               "'%s' has %%%c, expected only %%Y %%y %%m %%d %%H %%M %%S %%b %%%% and literal characters",
               d->time_format, conv);
  if (d->time_format[0] && !strstr(d->time_format, "%S"))
    return bad(v, p, "'%s' has no %%S, expected the seconds (with any fraction after them)", d->time_format);
  PATH(p, "dialects[%u].time_zone", i + 1);
  int zone_s;
  if (sw_time_zone_parse(d->time_zone, &zone_s) != 0)
    return bad(v, p,
               "'%s', expected UTC, Z or a fixed offset such as +08:00, +0800 or -05:00 (named zones are not "
               "read: their rules would need the process-wide TZ)",
               d->time_zone);
  PATH(p, "dialects[%u].time_tolerance", i + 1);
  if (!has(v, p)) d->time_tolerance = 0.1;
  if (!(d->time_tolerance > 0 && d->time_tolerance < 0.5))
    return bad(v, p, "%g, expected a fraction of the sample interval in (0, 0.5) (a gap is refused apart)",
               d->time_tolerance);
  return SW_OK;
}

/* A file without a column line: every column entry by index (none by name), the
 * time column by time_index (not by name, no stamps), no position twice; rate_from
 * with one %f. */
static sw_status_t check_positions(const vctx_t *v, const sw_cfg_dialect_t *d, unsigned i) {
  char p[256];
  bool positional = d->columns_count && !d->columns[0].column;
  for (unsigned c = 1; c < d->columns_count; c++)
    if (!d->columns[c].column != positional)
      return bad(
          v, (PATH(p, "dialects[%u].columns[%u]", i + 1, c + 1), p),
          "by %s while columns[1] is by %s, expected all by name (a file with a column line) or all by "
          "index (one without)",
          positional ? "name" : "index", positional ? "index" : "name");
  PATH(p, "dialects[%u].time_index", i + 1);
  if (has(v, p)) {
    if (!positional)
      return bad(v, p,
                 "without columns by index, expected time_column naming the time column of a file with a "
                 "column line");
    if (d->time_index < 1 || d->time_index > 4097)
      return bad(v, p, "%u, expected a position from 1", d->time_index);
    for (unsigned c = 0; c < d->columns_count; c++)
      if (d->columns[c].index == d->time_index)
        return bad(v, p, "%u is also columns[%u]'s index, expected each position once", d->time_index, c + 1);
  }
  for (unsigned c = 0; positional && c < d->columns_count; c++)
    for (unsigned k = 0; k < c; k++)
      if (d->columns[k].index == d->columns[c].index)
        return bad(v, (PATH(p, "dialects[%u].columns[%u].index", i + 1, c + 1), p),
                   "%u is also columns[%u]'s, expected each position once", d->columns[c].index, k + 1);
  if (positional && (d->time_column[0] || d->time_columns_count))
    return bad(v, (PATH(p, "dialects[%u].%s", i + 1, d->time_column[0] ? "time_column" : "time_columns"), p),
               "with columns by index, expected time_index (a time column in seconds by its position)");
  PATH(p, "dialects[%u].rate_from", i + 1);
  if (d->rate_from) {
    const char *f = strstr(d->rate_from, "%f");
    if (strlen(d->rate_from) >= 64 || !f || strstr(f + 2, "%f") || f == d->rate_from)
      return bad(
          v, p,
          "'%s', expected the text of a header line around the rate with one %%f for it, such as \"at %%f "
          "Hz\" (at most 63 characters, some text before %%f)",
          d->rate_from);
  }
  return SW_OK;
}

/* A variable of a MATLAB file: a name, or struct fields after dots ("rec.data"), at
 * most SW_MAT_MAX_DEPTH (sw_io.h: 4) names of letters, digits and '_'. */
static sw_status_t check_mat_variable(const vctx_t *v, const char *p, const char *name) {
  size_t parts = 1, n = strlen(name);
  bool ok = n > 0 && n < 64 && isalpha((unsigned char)name[0]);
  for (size_t k = 0; ok && k < n; k++) {
    unsigned char ch = (unsigned char)name[k];
    if (ch == '.') {
      parts++;
      ok = k + 1 < n && isalpha((unsigned char)name[k + 1]);
    } else {
      ok = isalnum(ch) || ch == '_';
    }
  }
  if (!ok || parts > 4)
    return bad(v, p,
               "'%s', expected a MATLAB variable name, or struct fields joined by dots (rec.data), at most 4 "
               "names, 63 characters",
               name);
  return SW_OK;
}

/* A MATLAB dialect: the layout's variables (labels, data and start needed; rate or
 * time, or the dialect's rate_hz), the span, and none of the CSV keys. */
static sw_status_t check_matlab(const vctx_t *v, const sw_cfg_dialect_t *d, unsigned i) {
  char p[256];
  PATH(p, "dialects[%u].matlab", i + 1);
  if (d->format != SW_CFG_FORMAT_MATLAB) {
    if (d->matlab) return bad(v, p, "without format: matlab, expected format: matlab with it");
    return SW_OK;
  }
  if (!d->matlab)
    return bad(
        v, (PATH(p, "dialects[%u].format", i + 1), p),
        "matlab without a matlab: mapping, expected matlab: {labels: ..., data: ..., rate: ..., start: ...}");
  static const char *const csv_keys[] = {"delimiter",   "decimal",      "header_lines", "comment_prefix",
                                         "time_column", "time_columns", "time_index",   "rate_from",
                                         "sidecar",     "keys"};
  for (size_t k = 0; k < sizeof csv_keys / sizeof csv_keys[0]; k++)
    if (has(v, (PATH(p, "dialects[%u].%s", i + 1, csv_keys[k]), p)))
      return bad(v, p, "a key of CSV files, expected none in a MATLAB dialect (its layout is matlab:)");
  const sw_cfg_matlab_t *m = d->matlab;
  const char *const names[] = {"labels", "data", "rate", "time", "start"};
  const char *const vals[] = {m->labels, m->data, m->rate, m->time, m->start};
  for (size_t k = 0; k < 5; k++) {
    PATH(p, "dialects[%u].matlab.%s", i + 1, names[k]);
    sw_status_t st;
    if (vals[k] && (st = check_mat_variable(v, p, vals[k]))) return st;
    if (!vals[k] && (k == 0 || k == 1 || k == 4))
      return bad(v, (PATH(p, "dialects[%u].matlab", i + 1), p), "no %s, expected the variable that holds %s",
                 names[k],
                 k == 0   ? sw_msg("the channel labels")
                 : k == 1 ? sw_msg("the samples")
                          : sw_msg("the start time (ISO 8601 text or a datenum)"));
  }
  PATH(p, "dialects[%u].matlab.time", i + 1);
  if (m->rate && m->time) return bad(v, p, "given with rate, expected one of them");
  if (!m->rate && !m->time && !has(v, (PATH(p, "dialects[%u].rate_hz", i + 1), p)))
    return bad(v, (PATH(p, "dialects[%u].matlab", i + 1), p),
               "no rate nor time, expected the variable of the sample rate (or of the sample times, or the "
               "dialect's rate_hz)");
  if (!has(v, (PATH(p, "dialects[%u].span", i + 1), p)))
    return bad(v, (PATH(p, "dialects[%u]", i + 1), p),
               "a MATLAB dialect without span, expected the span its files record");
  return SW_OK;
}

static sw_status_t check_dialects(const vctx_t *v, sw_config_t *cfg) {
  char p[256];
  sw_status_t st;
  for (unsigned i = 0; i < cfg->dialects_count; i++) {
    sw_cfg_dialect_t *d = &cfg->dialects[i];
    PATH(p, "dialects[%u].name", i + 1);
    if ((st = plain_name(v, p, d->name, 32))) return st;
    if (strcmp(d->name, "strainwatch-record") == 0 || strncmp(d->name, "strainwatch-record", 18) == 0)
      return bad(v, p, "'%s' is the built-in dialect's name, expected another", d->name);
    PATH(p, "dialects[%u].files", i + 1);
    if (!d->files[0]) return bad(v, p, "empty, expected a file-name pattern such as \"*.txt\"");
    if ((st = str_default(v, &d->delimiter, ","))) return st;
    if ((st = str_default(v, &d->decimal, "."))) return st;
    if ((st = str_default(v, &d->comment_prefix, ""))) return st;
    if ((st = str_default(v, &d->time_column, ""))) return st;
    if ((st = str_default(v, &d->bridge, ""))) return st;
    if ((st = str_default(v, &d->sidecar, ""))) return st;
    if ((st = str_default(v, &d->time_format, ""))) return st;
    if ((st = str_default(v, &d->time_zone, "UTC"))) return st;
    PATH(p, "dialects[%u].delimiter", i + 1);
    if (strcmp(d->delimiter, ",") && strcmp(d->delimiter, ";") && strcmp(d->delimiter, "tab") &&
        strcmp(d->delimiter, "whitespace"))
      return bad(v, p, "'%s', expected \",\", \";\", tab or whitespace", d->delimiter);
    PATH(p, "dialects[%u].decimal", i + 1);
    if (strcmp(d->decimal, ".") && strcmp(d->decimal, ","))
      return bad(v, p, "'%s', expected \".\" or \",\"", d->decimal);
    if (strcmp(d->decimal, d->delimiter) == 0)
      return bad(v, p, "the decimal separator equals the delimiter, expected them to differ");
    PATH(p, "dialects[%u].comment_prefix", i + 1);
    if (strlen(d->comment_prefix) >= 8)
      return bad(v, p, "'%s', expected at most 7 characters", d->comment_prefix);
    PATH(p, "dialects[%u].header_lines", i + 1);
    if (d->header_lines > 1000) return bad(v, p, "%u, expected at most 1000", d->header_lines);
    PATH(p, "dialects[%u].rate_hz", i + 1);
    if (has(v, p) && (st = in_range(v, p, d->rate_hz, 1.0, 100000.0, "a sample rate in Hz"))) return st;
    PATH(p, "dialects[%u].span", i + 1);
    if (has(v, p) && (d->span < 1 || d->span > cfg->bridge.spans_count))
      return bad(v, p, "span %u, expected a span from 1 to %u", d->span, cfg->bridge.spans_count);
    PATH(p, "dialects[%u].sidecar", i + 1);
    if (d->sidecar[0] && (d->sidecar[0] != '.' || strlen(d->sidecar) >= 16 || strchr(d->sidecar, '/')))
      return bad(v, p, "'%s', expected a file extension such as \".meta\"", d->sidecar);
    char **keys[] = {&d->keys.start_utc, &d->keys.passage, &d->keys.train,  &d->keys.speed_mps,
                     &d->keys.span,      &d->keys.rate_hz, &d->keys.bridge, &d->keys.temperature_c};
    static const char *const defaults[] = {"start_utc", "passage",        "train",  "speed_mps",
                                           "span",      "sample_rate_hz", "bridge", "temperature_c"};
    enum { N_KEYS = sizeof defaults / sizeof defaults[0] };
    for (size_t k = 0; k < N_KEYS; k++)
      if ((st = str_default(v, keys[k], defaults[k]))) return st;
    PATH(p, "dialects[%u].keys", i + 1);
    for (size_t k = 0; k < N_KEYS; k++)
      if (strlen(*keys[k]) >= 64) return bad(v, p, "key '%.20s...' too long", *keys[k]);
    for (unsigned c = 0; c < d->columns_count; c++)
      if ((st = check_column(v, cfg, i, c))) return st;
    if ((st = check_time_keys(v, d, i))) return st;
    if ((st = check_positions(v, d, i))) return st;
    if ((st = check_matlab(v, d, i))) return st;
    PATH(p, "dialects[%u].ignore_unknown_columns", i + 1);
    if (d->ignore_unknown_columns && !d->columns_count)
      return bad(v, p, "true without columns, expected a column map (without one every column is a sensor)");
    if (d->format == SW_CFG_FORMAT_CSV && !d->time_column[0] && !d->time_columns_count && !d->time_index &&
        !d->rate_from && !has(v, (PATH(p, "dialects[%u].rate_hz", i + 1), p)) &&
        !has(v, (PATH(p, "dialects[%u].keys.rate_hz", i + 1), p)))
      return bad(v, (PATH(p, "dialects[%u]", i + 1), p),
                 "no time_column, time_columns, time_index, rate_from nor rate_hz: expected one of them (or "
                 "keys.rate_hz "
                 "naming the header field)");
  }
  return SW_OK;
}

/* condition rules and the degradation calibration (defaults: the rules and the
 * paper's 5 ... 50 % in steps of 5 with a quadratic fit) */
static sw_status_t check_assessment(const vctx_t *v, sw_cfg_assessment_t *a) {
  sw_status_t st;
  sw_cfg_calibration_t *c = &a->calibration;
  if (!has(v, "assessment.alert_alpha_pct")) a->alert_alpha_pct = 25.0;
  if (!has(v, "assessment.watch_alpha_pct")) a->watch_alpha_pct = 10.0;
  if (!has(v, "assessment.watch_on_f1_drop")) a->watch_on_f1_drop = true;
  if (!has(v, "assessment.beta_max_halfwidth_pct")) a->beta_max_halfwidth_pct = 7.5;
  if (!has(v, "assessment.fault_separation_z")) a->fault_separation_z = 2 * 1.96;
  if (!has(v, "assessment.redundant_within_m")) a->redundant_within_m = 0.1;
  if (!has(v, "assessment.calibration.alpha_min_pct")) c->alpha_min_pct = 5.0;
  if (!has(v, "assessment.calibration.alpha_max_pct")) c->alpha_max_pct = 50.0;
  if (!has(v, "assessment.calibration.alpha_step_pct")) c->alpha_step_pct = 5.0;
  if (!has(v, "assessment.calibration.zone_length_m")) c->zone_length_m = 1.0;
  if (!has(v, "assessment.calibration.fit_degree")) c->fit_degree = 2;
  if (!has(v, "assessment.calibration.model_sigma_pct")) c->model_sigma_pct = 0.5;
  if ((st = in_range(v, "assessment.calibration.model_sigma_pct", c->model_sigma_pct, 0.0, 50.0,
                     "an uncertainty in percentage points")))
    return st;
  if ((st = in_range(v, "assessment.alert_alpha_pct", a->alert_alpha_pct, 0.0, 95.0, "a degree in percent")))
    return st;
  if ((st = in_range(v, "assessment.watch_alpha_pct", a->watch_alpha_pct, 0.0, a->alert_alpha_pct,
                     "a degree in percent, at most assessment.alert_alpha_pct")))
    return st;
  if ((st = in_range(v, "assessment.beta_max_halfwidth_pct", a->beta_max_halfwidth_pct, 0.0, 100.0,
                     "a half-width in percentage points of the degree")))
    return st;
  if ((st = in_range(v, "assessment.fault_separation_z", a->fault_separation_z, 0.5, 20.0,
                     "a number of standard errors")))
    return st;
  if ((st = in_range(v, "assessment.redundant_within_m", a->redundant_within_m, 0.0, 5.0,
                     "a distance along the span in metres")))
    return st;
  if ((st = in_range(v, "assessment.calibration.alpha_min_pct", c->alpha_min_pct, 0.1, 90.0,
                     "a degree in percent")))
    return st;
  if ((st = in_range(v, "assessment.calibration.alpha_max_pct", c->alpha_max_pct, c->alpha_min_pct, 95.0,
                     "a degree in percent, at least alpha_min_pct")))
    return st;
  if ((st = in_range(v, "assessment.calibration.alpha_step_pct", c->alpha_step_pct, 0.1, 50.0,
                     "a step in percent")))
    return st;
  if ((st = in_range(v, "assessment.calibration.zone_length_m", c->zone_length_m, 0.01, 50.0,
                     "a length in m")))
    return st;
  if (c->fit_degree != 1 && c->fit_degree != 2)
    return bad(v, "assessment.calibration.fit_degree", "%u, expected 1 (straight line) or 2 (quadratic)",
               c->fit_degree);
  if (a->baseline) {
    sw_ctx_t pctx;
    sw_ctx_init(&pctx);
    long long t0, t1;
    sw_period_unit_t unit;
    sw_time_range_t tr[SW_BASELINE_MAX_RANGES];
    size_t ntr;
    static const sw_period_unit_t want[3] = {SW_PERIOD_UNIT_MONTH, SW_PERIOD_UNIT_WEEK, SW_PERIOD_UNIT_DAY};
    bool one = sw_baseline_is_period(a->baseline);
    /* ranges and lists of periods may hold periods of any unit */
    if (!one && sw_baseline_parse(&pctx, a->baseline, tr, SW_BASELINE_MAX_RANGES, &ntr) != SW_OK)
      return bad(v, "assessment.baseline", "%s", pctx.msg);
    if (one && sw_period_parse(&pctx, a->baseline, &t0, &t1, &unit) != SW_OK)
      return bad(v, "assessment.baseline",
                 "'%s' is not a period id, expected e.g. 2026-10, 2026-W41 or 2026-10-05, or a range "
                 "2026-01..2026-12",
                 a->baseline);
    if (one && unit != want[a->period])
      return bad(v, "assessment.baseline", "'%s' is not a period of assessment.period, expected one like %s",
                 a->baseline,
                 a->period == SW_PERIOD_WEEK  ? "2026-W41"
                 : a->period == SW_PERIOD_DAY ? "2026-10-05"
                                              : "2026-10");
  }
  double n_pts = floor((c->alpha_max_pct - c->alpha_min_pct) / c->alpha_step_pct + 1e-9) + 1;
  if (n_pts < c->fit_degree + 2 || n_pts > 200)
    return bad(v, "assessment.calibration.alpha_step_pct",
               "gives %.0f degrees from %g to %g %%, expected %u to 200", n_pts, c->alpha_min_pct,
               c->alpha_max_pct, c->fit_degree + 2);
  return SW_OK;
}

/* The environment's keys: default, range and what a value means (README,
 * Configuration reference: the sources of the defaults are in the preset's
 * comments). The ranges keep the model meaningful: the annual and daily cosines
 * within the temperatures a record may carry (-80 to 100 degC), a modulus factor
 * 1 + E_per_c (T - reference) above zero for all of them. */
typedef struct env_key {
  const char *key;
  size_t offset;
  double def, lo, hi;
  const char *what;
} env_key_t;

/* k L / EI at each end that raises the preset's span-2 f1 by 6 % (computed with the
 * finite-element model, tests/test_environment.c checks it; the uniform beam's
 * characteristic equation gives 0.314 for the same jump) */
#define FROZEN_RESTRAINT_DEFAULT 0.31

#define ENV(k, d, lo, hi, what)                                                                              \
  { #k, offsetof(sw_cfg_environment_t, k), d, lo, hi, what }
static const env_key_t env_keys[] = {
    ENV(annual_mean_c, 14.0, -50.0, 40.0, "a temperature in degC"),
    ENV(annual_amplitude_c, 14.0, 0.0, 30.0, "a half-range in degC"),
    ENV(coldest_day, 20.0, 1.0, 365.0, "a day of the year"),
    ENV(daily_amplitude_c, 4.5, 0.0, 15.0, "a half-range in degC"),
    ENV(warmest_hour_utc, 7.0, 0.0, 24.0, "an hour of the day (UTC)"),
    ENV(weather_sd_c, 3.0, 0.0, 10.0, "a standard deviation in degC"),
    ENV(weather_correlation_days, 3.0, 0.1, 30.0, "a correlation time in days"),
    ENV(girder_lag_h, 6.0, 0.0, 240.0, "a lag in hours"),
    ENV(reference_c, 15.0, -50.0, 50.0, "a temperature in degC"),
    ENV(E_per_c, -0.002, -0.005, 0.0, "a relative modulus change per degC (negative)"),
    ENV(frozen_below_c, 0.0, -30.0, 10.0, "a temperature in degC"),
    ENV(freeze_ramp_c, 3.0, 0.1, 30.0, "a temperature span in degC"),
    /* full freeze raises the preset span's f1 by 6 % (README, The temperature model) */
    ENV(frozen_restraint, FROZEN_RESTRAINT_DEFAULT, 0.0, 1000.0, "a dimensionless restraint k L / EI"),
    ENV(temperature_noise_c, 0.3, 0.0, 10.0, "a standard deviation in degC"),
    ENV(temperature_channel_noise_c, 0.1, 0.0, 10.0, "a standard deviation in degC"),
};
#undef ENV

/* environment: the defaults filled in, every value in its range. Off by default
 * until the assessment normalises for temperature (issue 17). */
static sw_status_t check_environment(const vctx_t *v, sw_cfg_environment_t *env) {
  char p[256];
  sw_status_t st;
  if (!has(v, "environment.enabled")) env->enabled = false;
  for (size_t i = 0; i < sizeof env_keys / sizeof env_keys[0]; i++) {
    const env_key_t *k = &env_keys[i];
    double *x = (double *)((char *)env + k->offset);
    PATH(p, "environment.%s", k->key);
    if (!has(v, p)) *x = k->def;
    if ((st = in_range(v, p, *x, k->lo, k->hi, k->what))) return st;
  }
  return SW_OK;
}

/* ---- fatigue (issue 20) ---- */

/* The section's numbers: the defaults filled in (README, Configuration reference,
 * fatigue), each in its range. */
static sw_status_t check_fatigue_limits(const vctx_t *v, sw_cfg_fatigue_t *f) {
  if (!has(v, "fatigue.traffic_growth")) f->traffic_growth = 0;
  if (!has(v, "fatigue.trains_per_day")) f->trains_per_day = 0;
  if (!has(v, "fatigue.damage_before")) f->damage_before = 0;
  if (!has(v, "fatigue.damage_watch")) f->damage_watch = 0.5;
  if (!has(v, "fatigue.life_watch_years")) f->life_watch_years = 20;
  if (!has(v, "fatigue.life_cap_years")) f->life_cap_years = 1000;
  if (!has(v, "fatigue.gate_noise")) f->gate_noise = 4;
  if (!isfinite(f->traffic_growth) || f->traffic_growth <= -0.5 || f->traffic_growth >= 1)
    return bad(v, "fatigue.traffic_growth",
               "%g is out of range, expected a yearly growth in (-0.5, 1) (0.02: 2 %% a year)",
               f->traffic_growth);
  if (!isfinite(f->trains_per_day) || f->trains_per_day < 0)
    return bad(v, "fatigue.trains_per_day",
               "%g is not allowed, expected a number of trains a day >= 0 (0: the archived passages are all "
               "the traffic)",
               f->trains_per_day);
  if (!isfinite(f->damage_before) || f->damage_before < 0 || f->damage_before >= 1)
    return bad(v, "fatigue.damage_before",
               "%g is out of range, expected a Miner's sum done before the archive in [0, 1)",
               f->damage_before);
  if (!isfinite(f->damage_watch) || f->damage_watch <= 0 || f->damage_watch > 1)
    return bad(v, "fatigue.damage_watch", "%g is out of range, expected a Miner's sum in (0, 1]",
               f->damage_watch);
  if (!isfinite(f->life_watch_years) || f->life_watch_years <= 0)
    return bad(v, "fatigue.life_watch_years", "%g is not allowed, expected a remaining life in years > 0",
               f->life_watch_years);
  if (!isfinite(f->life_cap_years) || f->life_cap_years < f->life_watch_years)
    return bad(v, "fatigue.life_cap_years",
               "%g is out of range, expected years at least life_watch_years (%g)", f->life_cap_years,
               f->life_watch_years);
  if (!isfinite(f->gate_noise) || f->gate_noise < 0)
    return bad(v, "fatigue.gate_noise", "%g is not allowed, expected a number of noise levels >= 0",
               f->gate_noise);
  return SW_OK;
}

/* The built-in table's curve of this id, or NULL. */
static const sw_cfg_sn_curve_t *table_curve(const sw_sn_table_t *t, const char *id) {
  for (unsigned k = 0; k < t->curves_count; k++)
    if (strcmp(t->curves[k].id, id) == 0) return &t->curves[k];
  return NULL;
}

/* fatigue.curves: each curve by sw_sn_curve_check (absent partial factors 1), at the
 * field its message names; ids neither repeated nor the built-in table's. */
static sw_status_t check_fatigue_curves(const vctx_t *v, sw_cfg_fatigue_t *f, const sw_sn_table_t *t) {
  char p[256];
  for (unsigned i = 0; i < f->curves_count; i++) {
    sw_cfg_sn_curve_t *c = &f->curves[i];
    PATH(p, "fatigue.curves[%u].id", i + 1);
    if (!c->id[0]) return bad(v, p, "empty, expected the curve's id (the details name it in curve)");
    for (unsigned k = 0; k < i; k++)
      if (strcmp(f->curves[k].id, c->id) == 0)
        return bad(v, p, "'%s' is also fatigue.curves[%u]'s id, expected each curve id once", c->id, k + 1);
    if (table_curve(t, c->id))
      return bad(v, p,
                 "'%s' is a curve of the built-in table (assets/codes/fatigue-sn.yaml), expected an id of "
                 "its own",
                 c->id);
    PATH(p, "fatigue.curves[%u].gamma_M", i + 1);
    if (!has(v, p)) c->gamma_M = 1;
    PATH(p, "fatigue.curves[%u].gamma_F", i + 1);
    if (!has(v, p)) c->gamma_F = 1;
    const char *why = sw_sn_curve_check(c);
    if (why) {
      /* the message begins with the field it is about */
      PATH(p, "fatigue.curves[%u].%.*s", i + 1, (int)strcspn(why, " ,"), why);
      const sw_yaml_entry_t *e = config_yaml_index_find(v->idx, p);
      if (e && e->text) return bad(v, p, "curve '%s': %s (given: %s)", c->id, why, e->text);
      return bad(v, p, "curve '%s': %s", c->id, why);
    }
  }
  return SW_OK;
}

/* Where detail i's stress comes from: exactly one of gauge (a strain gauge of its
 * span) and the position x_m, z_m (both, within the span and the section). */
static sw_status_t check_detail_place(const vctx_t *v, const sw_config_t *cfg, unsigned i, double height_m) {
  char p[256], px[256], pz[256];
  sw_cfg_fatigue_detail_t *d = &cfg->fatigue.details[i];
  PATH(px, "fatigue.details[%u].x_m", i + 1);
  PATH(pz, "fatigue.details[%u].z_m", i + 1);
  bool hx = has(v, px), hz = has(v, pz);
  if (d->gauge) {
    if (hx || hz)
      return bad(v, hx ? px : pz, "given with gauge '%s', expected either gauge or x_m and z_m", d->gauge);
    d->x_m = d->z_m = NAN;
    PATH(p, "fatigue.details[%u].gauge", i + 1);
    const sw_cfg_sensor_t *s = NULL;
    for (unsigned k = 0; k < cfg->sensors_count && !s; k++)
      if (strcmp(cfg->sensors[k].id, d->gauge) == 0) s = &cfg->sensors[k];
    if (!s)
      return bad(v, p, "'%s' is not a sensor of the configuration, expected a strain gauge of span %u",
                 d->gauge, d->span);
    if (s->kind != SW_CFG_KIND_STRAIN)
      return bad(v, p, "sensor %s is not a strain gauge, expected a sensor of kind strain on span %u",
                 d->gauge, d->span);
    if (s->span != d->span)
      return bad(v, p, "sensor %s is on span %u, expected a strain gauge of the detail's span %u", d->gauge,
                 s->span, d->span);
    return SW_OK;
  }
  PATH(p, "fatigue.details[%u]", i + 1);
  if (!hx && !hz)
    return bad(v, p,
               "detail '%s' has neither gauge nor x_m and z_m, expected gauge (a strain gauge on the detail) "
               "or both x_m and z_m",
               d->name);
  if (!hx || !hz)
    return bad(v, hx ? px : pz, "%s without %s, expected both x_m and z_m (or gauge instead)",
               hx ? "x_m" : "z_m", hx ? "z_m" : "x_m");
  double L = cfg->bridge.spans[d->span - 1].span_m;
  if (!isfinite(d->x_m) || d->x_m < 0 || d->x_m > L)
    return bad(v, px,
               "detail '%s' at %g m lies outside span %u, expected within [0, %g] m from the fixed bearing",
               d->name, d->x_m, d->span, L);
  if (!isfinite(d->z_m) || d->z_m < 0 || d->z_m > height_m)
    return bad(v, pz, "%g m is outside the section, expected a height above the soffit within [0, %g] m",
               d->z_m, height_m);
  return SW_OK;
}

/* The message's list of known curve ids: the user's, then the table's first few. */
static void curve_ids(const sw_cfg_fatigue_t *f, const sw_sn_table_t *t, char *out, size_t n) {
  size_t len = 0;
  out[0] = '\0';
  for (unsigned k = 0; k < f->curves_count + t->curves_count && k < f->curves_count + 3; k++) {
    const char *id = k < f->curves_count ? f->curves[k].id : t->curves[k - f->curves_count].id;
    int w = snprintf(out + len, n - len, "%s%s", len ? ", " : "", id);
    if (w < 0 || (size_t)w >= n - len) return;
    len += (size_t)w;
  }
}

static sw_status_t check_fatigue_detail(const vctx_t *v, const sw_config_t *cfg, unsigned i,
                                        const sw_sn_table_t *t, double height_m) {
  char p[256];
  sw_status_t st;
  const sw_cfg_fatigue_t *f = &cfg->fatigue;
  sw_cfg_fatigue_detail_t *d = &f->details[i];
  PATH(p, "fatigue.details[%u].name", i + 1);
  if ((st = plain_name(v, p, d->name, 64))) return st;
  for (unsigned k = 0; k < i; k++)
    if (strcmp(f->details[k].name, d->name) == 0)
      return bad(v, p, "'%s' is also fatigue.details[%u]'s name, expected each detail name once", d->name,
                 k + 1);
  PATH(p, "fatigue.details[%u].span", i + 1);
  if (d->span < 1 || d->span > cfg->bridge.spans_count)
    return bad(v, p, "detail '%s' is on span %u, expected a span from 1 to %u", d->name, d->span,
               cfg->bridge.spans_count);
  if (!sw_config_span_sensed(cfg, d->span))
    return bad(
        v, p,
        "span %u has no strain gauges, expected a span with sensors of kind strain (the detail's stress "
        "comes from their strain)",
        d->span);
  if ((st = check_detail_place(v, cfg, i, height_m))) return st;
  PATH(p, "fatigue.details[%u].E_Pa", i + 1);
  if (!isfinite(d->E_Pa) || d->E_Pa < 1e10 || d->E_Pa > 1e12)
    return bad(v, p,
               "%g is out of range, expected the detail's modulus in Pa within [1e10, 1e12], e.g. 2.1e11 for "
               "steel",
               d->E_Pa);
  PATH(p, "fatigue.details[%u].curve", i + 1);
  bool known = table_curve(t, d->curve) != NULL;
  for (unsigned k = 0; k < f->curves_count && !known; k++)
    known = strcmp(f->curves[k].id, d->curve) == 0;
  if (!known) {
    char ids[512];
    curve_ids(f, t, ids, sizeof ids);
    return bad(v, p,
               "unknown curve '%s', expected an id of fatigue.curves or of assets/codes/fatigue-sn.yaml (%s, "
               "...)",
               d->curve, ids);
  }
  static const char *const factors[] = {"gamma_M", "gamma_F"};
  const double values[] = {d->gamma_M, d->gamma_F};
  for (int k = 0; k < 2; k++) {
    PATH(p, "fatigue.details[%u].%s", i + 1, factors[k]);
    if (!isfinite(values[k]) || values[k] < 0)
      return bad(v, p, "%g is not allowed, expected a partial factor >= 0 (0 or absent: the curve's)",
                 values[k]);
  }
  return SW_OK;
}

/* fatigue: the limits, the user's curves, the details; the built-in S-N table
 * loaded only when there are curves or details to check against it. */
static sw_status_t check_fatigue(const vctx_t *v, sw_config_t *cfg, double height_m) {
  sw_cfg_fatigue_t *f = &cfg->fatigue;
  sw_status_t st = check_fatigue_limits(v, f);
  if (st || (!f->curves_count && !f->details_count)) return st;
  sw_sn_table_t *t = NULL;
  if ((st = sw_sn_table_load(v->ctx, NULL, &t))) return st;
  st = check_fatigue_curves(v, f, t);
  for (unsigned i = 0; st == SW_OK && i < f->details_count; i++)
    st = check_fatigue_detail(v, cfg, i, t, height_m);
  sw_sn_table_destroy(t);
  return st;
}

/* ---- weighing (issue 21) ---- */

/* The section's numbers: the defaults filled in (README, Configuration reference,
 * weighing), each in its range. */
static sw_status_t check_weighing(const vctx_t *v, sw_cfg_weighing_t *w) {
  if (!has(v, "weighing.heavy_bogie_pct")) w->heavy_bogie_pct = 7;
  if (!has(v, "weighing.imbalance_pct")) w->imbalance_pct = 15;
  if (!has(v, "weighing.axle_limit_kN")) w->axle_limit_kN = 0;
  if (!has(v, "weighing.vehicle_limit_t")) w->vehicle_limit_t = 0;
  if (!has(v, "weighing.trusted_u_pct")) w->trusted_u_pct = SW_WEIGH_TRUSTED_U_PCT;
  if (!has(v, "weighing.model_u_pct")) w->model_u_pct = SW_WEIGH_MODEL_U_PCT;
  sw_status_t st;
  if ((st = in_range(v, "weighing.heavy_bogie_pct", w->heavy_bogie_pct, 0.5, 100, "a share in %"))) return st;
  if ((st = in_range(v, "weighing.imbalance_pct", w->imbalance_pct, 0.5, 100, "a share in %"))) return st;
  if ((st = in_range(v, "weighing.axle_limit_kN", w->axle_limit_kN, 0, 1000, "an axle load in kN (0: none)")))
    return st;
  if ((st = in_range(v, "weighing.vehicle_limit_t", w->vehicle_limit_t, 0, 1000,
                     "a vehicle's mass in t (0: none)")))
    return st;
  if ((st = in_range(v, "weighing.trusted_u_pct", w->trusted_u_pct, 0.01, 100, "a share in %"))) return st;
  return in_range(v, "weighing.model_u_pct", w->model_u_pct, 0, 10, "a share in %");
}

/* ---- notify (issue 24) ---- */

/* An e-mail address as it goes into a header: local@domain, printable ASCII
 * without blanks, quotes, commas or angle brackets (so nothing can add a header). */
static sw_status_t mail_address(const vctx_t *v, const char *path, const char *s) {
  /* the characters first: the value is quoted in the message only when it is printable */
  for (const char *c = s; *c; c++) {
    unsigned char u = (unsigned char)*c;
    if (u <= ' ' || u >= 0x7F || strchr("\"(),:;<>[]\\", u))
      return bad(v, path,
                 "has the character '%c' at position %zu, expected an address name@host without blanks, "
                 "control characters, quotes, commas or brackets",
                 isprint(u) && u != ' ' ? u : '?', (size_t)(c - s) + 1);
  }
  size_t n = strlen(s);
  const char *at = strchr(s, '@');
  if (n == 0 || n > 254 || !at || at == s || !at[1] || strchr(at + 1, '@'))
    return bad(v, path, "'%.60s' is not an e-mail address, expected name@host", s);
  return SW_OK;
}

/* The command's arguments not empty, each event once, a timeout, the mail's
 * addresses and an absolute sendmail path (default SW_CFG_SENDMAIL). */
static sw_status_t check_notify(const vctx_t *v, sw_cfg_notify_t *n) {
  char p[128];
  sw_status_t st;
  for (unsigned i = 0; i < n->command_count; i++) {
    PATH(p, "notify.command[%u]", i + 1);
    if (!n->command[i][0]) return bad(v, p, "empty, expected a program (then its arguments)");
  }
  if (!n->events) {
    n->events = sw_calloc(v->ctx, 2, sizeof *n->events);
    if (!n->events) return SW_ENOMEM;
    n->events[0] = SW_NOTIFY_ON_CONDITION, n->events[1] = SW_NOTIFY_ON_GAUGE;
    n->events_count = 2;
  }
  for (unsigned i = 0; i < n->events_count; i++)
    for (unsigned j = 0; j < i; j++)
      if (n->events[i] == n->events[j]) {
        PATH(p, "notify.events[%u]", i + 1);
        return bad(v, p, "'%s' twice, expected each of condition, gauge once",
                   config_enum_name(config_notify_on_sv, SW_NSV(config_notify_on_sv), (int)n->events[i]));
      }
  if (!has(v, "notify.timeout_s")) n->timeout_s = 60;
  if ((st = in_range(v, "notify.timeout_s", n->timeout_s, 0.1, 3600, "a time in s"))) return st;
  sw_cfg_mail_t *m = &n->mail;
  for (unsigned i = 0; i < m->to_count; i++) {
    PATH(p, "notify.mail.to[%u]", i + 1);
    if ((st = mail_address(v, p, m->to[i]))) return st;
  }
  if (m->from && (st = mail_address(v, "notify.mail.from", m->from))) return st;
  if (m->from && !m->to_count)
    return bad(v, "notify.mail.from", "given without notify.mail.to, expected the recipients in to: [...]");
  if (!m->sendmail && !(m->sendmail = sw_strdup(v->ctx, SW_CFG_SENDMAIL))) return SW_ENOMEM;
  if (m->sendmail[0] != '/')
    return bad(v, "notify.mail.sendmail", "'%.60s' is not an absolute path, expected e.g. %s", m->sendmail,
               SW_CFG_SENDMAIL);
  return SW_OK;
}

/* ---- the gauges' health (issue 24) ---- */

void sw_cfg_health_default(sw_cfg_health_t *h) {
  h->min_usable_pct = 80;
  h->noise_factor = 2;
  h->noise_floor_ue = 0.1;
  h->offset_drift_ue_month = 15;
  h->sensitivity_pct = 10;
  h->min_passages = 5;
}

/* The health section's keys not given take their defaults (sw_cfg_health_default;
 * README, "The gauges' health", says why each); each is checked in its range. */
static sw_status_t check_health(const vctx_t *v, sw_cfg_health_t *h) {
  sw_cfg_health_t d;
  sw_cfg_health_default(&d);
  if (!has(v, "health.min_usable_pct")) h->min_usable_pct = d.min_usable_pct;
  if (!has(v, "health.noise_factor")) h->noise_factor = d.noise_factor;
  if (!has(v, "health.noise_floor_ue")) h->noise_floor_ue = d.noise_floor_ue;
  if (!has(v, "health.offset_drift_ue_month")) h->offset_drift_ue_month = d.offset_drift_ue_month;
  if (!has(v, "health.sensitivity_pct")) h->sensitivity_pct = d.sensitivity_pct;
  if (!has(v, "health.min_passages")) h->min_passages = d.min_passages;
  sw_status_t st;
  if ((st = in_range(v, "health.min_usable_pct", h->min_usable_pct, 0, 100, "a share in %"))) return st;
  if ((st = in_range(v, "health.noise_factor", h->noise_factor, 1, 1000, "a factor on the baseline's noise")))
    return st;
  if ((st = in_range(v, "health.noise_floor_ue", h->noise_floor_ue, 0, 1000, "a noise level in microstrain")))
    return st;
  if ((st = in_range(v, "health.offset_drift_ue_month", h->offset_drift_ue_month, 0.01, 1e5,
                     "a drift in microstrain per month")))
    return st;
  if ((st = in_range(v, "health.sensitivity_pct", h->sensitivity_pct, 0.1, 1000, "a change in %"))) return st;
  return in_range(v, "health.min_passages", h->min_passages, 1, 100000, "a number of passages");
}

sw_status_t config_validate(sw_ctx_t *ctx, sw_config_t *cfg, const sw_yaml_index_t *idx) {
  vctx_t v = {ctx, idx, cfg->source};
  sw_status_t st;
  if ((st = plain_name(&v, "bridge.name", cfg->bridge.name, 64))) return st;
  if (!has(&v, "bridge.joint_gap_m")) cfg->bridge.joint_gap_m = 0.1;
  if ((st = in_range(&v, "bridge.joint_gap_m", cfg->bridge.joint_gap_m, 0.0, 10.0, "a gap in m"))) return st;
  double height_m = 0;
  if ((st = check_section(&v, &cfg->bridge.section, &height_m))) return st;
  if ((st = check_spans(&v, &cfg->bridge))) return st;
  if ((st = check_sensors(&v, cfg, height_m))) return st;
  if ((st = check_damage(&v, cfg))) return st;
  if ((st = check_trains(&v, "trains", cfg->trains, cfg->trains_count))) return st;
  if ((st = check_dialects(&v, cfg))) return st;
  if ((st = check_assessment(&v, &cfg->assessment))) return st;
  if ((st = check_environment(&v, &cfg->environment))) return st;
  if ((st = check_fatigue(&v, cfg, height_m))) return st;
  if ((st = check_weighing(&v, &cfg->weighing))) return st;
  if ((st = check_notify(&v, &cfg->notify))) return st;
  if ((st = check_health(&v, &cfg->health))) return st;
  return check_rest(&v, cfg);
}

/* A line file: a plain line name, a configuration per bridge, inbox subfolders that
 * stay inside the inbox. */
sw_status_t config_line_validate(sw_ctx_t *ctx, const sw_cfg_line_t *line, const sw_yaml_index_t *idx,
                                 const char *label) {
  vctx_t v = {ctx, idx, label};
  sw_status_t st;
  char p[128];
  if ((st = plain_name(&v, "line.name", line->name, 64))) return st;
  for (unsigned i = 0; i < line->bridges_count; i++) {
    const sw_cfg_line_bridge_t *b = &line->bridges[i];
    PATH(p, "line.bridges[%u].config", i + 1);
    if (!b->config[0]) return bad(&v, p, "empty, expected the path of a bridge configuration file");
    if (!b->inbox) continue;
    PATH(p, "line.bridges[%u].inbox", i + 1);
    if (b->inbox[0] == '/')
      return bad(&v, p, "'%s' is absolute, expected a folder inside run's --inbox", b->inbox);
    /* each component a plain name: no "..", no hidden folders */
    char part[256];
    const char *q = b->inbox;
    do {
      size_t n = strcspn(q, "/");
      if (n == 0 || n >= sizeof part)
        return bad(&v, p, "'%s': expected folder names separated by single '/'", b->inbox);
      memcpy(part, q, n);
      part[n] = '\0';
      if ((st = plain_name(&v, p, part, 128))) return st;
      q += n;
    } while (*q && *++q);
    if (q[-1] == '/') return bad(&v, p, "'%s' ends with '/', expected a folder name", b->inbox);
  }
  return SW_OK;
}
