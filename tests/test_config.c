/* Tests of the config module: the built-in preset, the round trip through
 * sw_config_write, documented defaults, damage SPECs, and errors of the loader that a
 * user can reach from the library API (the CLI's error messages are tested in
 * tests/cli/config_errors.sh). */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "sw_config.h"
#include "sw_core.h"

static sw_config_t *load_str(sw_ctx_t *ctx, const char *yaml, sw_status_t *st) {
  sw_config_t *cfg = NULL;
  *st = sw_config_load_string(ctx, yaml, strlen(yaml), "mem.yaml", &cfg);
  return cfg;
}

/* Everything sw_config_write prints, as a string (caller frees). */
static char *write_str(const sw_config_t *cfg) {
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) return NULL;
  sw_config_write(cfg, f);
  fclose(f);
  return buf;
}

/* The text without its "# from: ..." line, which names the source. */
static char *drop_source_line(const char *s) {
  char *out = malloc(strlen(s) + 1), *o = out;
  while (*s) {
    const char *eol = strchr(s, '\n');
    size_t n = eol ? (size_t)(eol - s) + 1 : strlen(s);
    if (strncmp(s, "# from: ", 8) != 0) {
      memcpy(o, s, n);
      o += n;
    }
    s += n;
  }
  *o = '\0';
  return out;
}

/* ---- the preset ---- */

static void test_preset(void) {
  const char *const *names = sw_config_presets();
  CHECK(names[0] != NULL);
  CHECK_STR(names[0], "yang-zhuang");
  CHECK(names[1] == NULL);
  CHECK_STR(SW_CONFIG_DEFAULT_PRESET, "yang-zhuang");
  CHECK(sw_asset_find("presets/yang-zhuang.yaml") != NULL);

  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  CHECK_CONTAINS(cfg->source, "yang-zhuang");
  const sw_cfg_bridge_t *b = &cfg->bridge;
  CHECK_STR(b->name, "yang-zhuang");
  CHECK(b->joint_gap_m == 0.1);
  /* paper §2.4: three simply supported girders, 32.6 m long on 31.5 m spans */
  CHECK(b->spans_count == 3);
  for (unsigned i = 0; i < b->spans_count; i++) {
    CHECK(b->spans[i].length_m == 32.6 && b->spans[i].span_m == 31.5);
    CHECK(b->spans[i].bearings.start == SW_BEARING_FIXED && b->spans[i].bearings.end == SW_BEARING_SLIDING);
    CHECK(!b->spans[i].has_stiffness_factor && !b->spans[i].has_mass && !b->spans[i].has_damping);
    CHECK(sw_config_span_stiffness_factor(cfg, i) == 2.392);
    CHECK(sw_config_span_mass(cfg, i) == 35000);
    CHECK(sw_config_span_damping(cfg, i) == 0.02);
  }
  CHECK(b->section.plates_count == 3);
  CHECK(b->section.mass_kg_m == 35000 && b->section.damping_ratio == 0.02 &&
        b->section.stiffness_factor == 2.392);
  unsigned bottom = 0;
  for (unsigned i = 0; i < b->section.plates_count; i++) {
    CHECK(b->section.plates[i].E_Pa == 3.55e10); /* C50, paper */
    bottom += b->section.plates[i].role == SW_PLATE_BOTTOM;
  }
  CHECK(bottom == 1);
  /* 32 soffit sensors on span 2 at 0.3 + k m from the fixed bearing, S01..S32 */
  CHECK(cfg->sensors_count == 32);
  int bad = 0;
  for (unsigned k = 0; k < cfg->sensors_count; k++) {
    const sw_cfg_sensor_t *s = &cfg->sensors[k];
    char id[16];
    snprintf(id, sizeof id, "S%02u", k + 1);
    if (strcmp(s->id, id) != 0 || s->span != 2 || fabs(s->x_m - (0.3 + k)) > 1e-12 ||
        strcmp(s->fibre, "bottom") != 0 || s->fibre_z_m != 0 || s->gauge_m != 0.1)
      bad++;
  }
  CHECK(bad == 0);
  /* the paper's sensor 5 is at 4.3 m (Fig. 12(3)) */
  CHECK(cfg->sensors_count >= 5 && cfg->sensors[4].x_m == 4.3);
  CHECK(cfg->damage_count == 0);
  CHECK(cfg->mesh.max_element_m == 0.5 && cfg->mesh.modes == 10);
  sw_config_destroy(cfg);

  cfg = (sw_config_t *)1;
  CHECK(sw_config_load_preset(&ctx, "no-such-bridge", &cfg) == SW_ECONFIG);
  CHECK(cfg == NULL);
  CHECK_CONTAINS(ctx.msg, "no-such-bridge");
  CHECK_CONTAINS(ctx.msg, "yang-zhuang");
  sw_config_destroy(NULL); /* accepted */
}

/* ---- defaults ---- */

static const char minimal_yaml[] =
    "bridge:\n"
    "  name: tiny\n"
    "  section:\n"
    "    plates:\n"
    "      - {name: slab, role: bottom, width_m: 2, thickness_m: 1, z_m: 0.5, E_Pa: 3e10}\n"
    "    mass_kg_m: 5000\n"
    "    damping_ratio: 0.01\n"
    "  spans:\n"
    "    - {length_m: 20, span_m: 19, bearings: {start: fixed, end: sliding}}\n"
    "    - {length_m: 20, span_m: 19, bearings: {start: sliding, end: fixed}, mass_kg_m: 6000}\n"
    "sensors:\n"
    "  - {id: A1, span: 1, x_m: 9.5}\n";

/* Defaults filled in for what a file leaves out, as documented in the "default" column
 * of README.md's configuration reference (and printed by `strainwatch config show`);
 * the paper's values where they come from the paper (trigger window §2.4). */
static void test_defaults(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_status_t st;
  sw_config_t *cfg = load_str(&ctx, minimal_yaml, &st);
  CHECK(st == SW_OK);
  if (!cfg) {
    fprintf(stderr, "  %s\n", ctx.msg);
    return;
  }
  CHECK_STR(cfg->source, "mem.yaml");
  CHECK(cfg->bridge.joint_gap_m == 0.1);
  CHECK(cfg->bridge.section.stiffness_factor == 1.0); /* no calibration unless asked */
  /* per-span overrides only where given; the rest fall back to the section */
  CHECK(!cfg->bridge.spans[0].has_mass && cfg->bridge.spans[1].has_mass);
  CHECK(!cfg->bridge.spans[1].has_stiffness_factor && !cfg->bridge.spans[1].has_damping);
  CHECK(sw_config_span_mass(cfg, 0) == 5000 && sw_config_span_mass(cfg, 1) == 6000);
  CHECK(sw_config_span_stiffness_factor(cfg, 1) == 1.0 && sw_config_span_damping(cfg, 1) == 0.01);
  /* sensor: soffit, 0.1 m gauge */
  CHECK(cfg->sensors_count == 1);
  CHECK_STR(cfg->sensors[0].fibre, "bottom");
  CHECK(cfg->sensors[0].fibre_z_m == 0 && cfg->sensors[0].gauge_m == 0.1);
  CHECK(cfg->damage_count == 0);
  /* mesh */
  CHECK(cfg->mesh.max_element_m == 0.5 && cfg->mesh.modes == 10);
  /* traffic: the paper's mix and speed band (72-83 m/s) */
  const sw_cfg_traffic_t *t = &cfg->traffic;
  CHECK(t->trains_count == 2);
  if (t->trains_count == 2) {
    CHECK_STR(t->trains[0].name, "CRH2");
    CHECK_STR(t->trains[1].name, "CRH380A");
    CHECK(t->trains[0].share == 0.8 && t->trains[1].share == 0.2);
  }
  CHECK(t->speed_min_mps == 72.0 && t->speed_max_mps == 83.0);
  CHECK(t->loads_count == 4);
  if (t->loads_count == 4) {
    static const char *const n[] = {"normal", "full", "partial", "empty"};
    static const double sh[] = {0.6, 0.2, 0.15, 0.05};
    for (unsigned i = 0; i < 4; i++) {
      CHECK_STR(t->loads[i].name, n[i]);
      CHECK(t->loads[i].share == sh[i]);
    }
  }
  CHECK(cfg->track.model == SW_TRACK_CRTS3 && cfg->track.contact == SW_CONTACT_ELASTIC);
  /* irregularity: TB/T 3352-2014 over 2-80 m */
  CHECK(cfg->irregularity.spectrum == SW_SPECTRUM_TBT3352);
  CHECK(cfg->irregularity.min_wavelength_m == 2.0 && cfg->irregularity.max_wavelength_m == 80.0);
  /* records: the paper's trigger window, 400 Hz, 40 s, 500 m */
  const sw_cfg_records_t *r = &cfg->records;
  CHECK(r->rate_hz == 400 && r->window_s == 40 && r->trigger_distance_m == 500);
  CHECK(r->noise_ue == 0.5 && r->drift_ue == 2.0);
  CHECK_STR(r->dialect, "strainwatch-record 1");
  CHECK(cfg->assessment.period == SW_PERIOD_MONTH);
  /* gauge fault or degradation (issue 24) */
  CHECK(cfg->assessment.fault_separation_z == 2 * 1.96 && cfg->assessment.redundant_within_m == 0.1);
  sw_config_destroy(cfg);

  /* an explicit value equal to zero is kept, not replaced by the default */
  static const char zero_yaml[] =
      "bridge:\n"
      "  name: tiny\n"
      "  joint_gap_m: 0\n"
      "  section:\n"
      "    plates:\n"
      "      - {name: slab, role: bottom, width_m: 2, thickness_m: 1, z_m: 0.5, E_Pa: 3e10}\n"
      "    mass_kg_m: 5000\n"
      "    damping_ratio: 0\n"
      "  spans:\n"
      "    - {length_m: 20, span_m: 20, bearings: {start: fixed, end: sliding}, damping_ratio: 0}\n"
      "records: {noise_ue: 0, drift_ue: 0}\n";
  cfg = load_str(&ctx, zero_yaml, &st);
  CHECK(st == SW_OK);
  if (cfg) {
    CHECK(cfg->bridge.joint_gap_m == 0 && cfg->records.noise_ue == 0 && cfg->records.drift_ue == 0);
    CHECK(cfg->bridge.spans[0].has_damping && sw_config_span_damping(cfg, 0) == 0);
  }
  sw_config_destroy(cfg);
}

/* ---- round trip ---- */

/* Every section a file can hold, values off the defaults, numbers that need all 17
 * digits, a name with characters that must be escaped. */
static const char full_yaml[] =
    "bridge:\n"
    "  name: rt-bridge.1\n"
    "  joint_gap_m: 0.25\n"
    "  section:\n"
    "    plates:\n"
    "      - {name: \"deck \\\"A\\\" \\\\ 1\", role: top, width_m: 11.9, thickness_m: 0.30000000000000004, "
    "z_m: 2.9, E_Pa: 3.45e10}\n"
    "      - {name: webs, role: web, width_m: 1.2, thickness_m: 2.45, z_m: 1.525, E_Pa: 3.55e10}\n"
    "      - {name: bottom, role: bottom, width_m: 5.4, thickness_m: 0.3, z_m: 0.15, E_Pa: 3.6e10}\n"
    "      - {name: rail, role: other, width_m: 0.1, thickness_m: 0.1, z_m: 3.2, E_Pa: 2.06e11}\n"
    "    mass_kg_m: 34567.25\n"
    "    damping_ratio: 0.015\n"
    "    stiffness_factor: 2.5\n"
    "  spans:\n"
    "    - {length_m: 24.6, span_m: 23.5, bearings: {start: sliding, end: fixed}}\n"
    "    - {length_m: 32.6, span_m: 31.5, bearings: {start: fixed, end: sliding},\n"
    "       stiffness_factor: 2.25, mass_kg_m: 36000, damping_ratio: 0.03}\n"
    "    - {length_m: 1e1, span_m: 9.999999999999998, bearings: {start: fixed, end: sliding}, mass_kg_m: "
    "1e5}\n"
    "sensors:\n"
    "  - {id: S01, span: 1, x_m: 4.3}\n"
    "  - {id: T-2.b, span: 2, x_m: 15.75, fibre: \"1.25\", gauge_m: 0.5}\n"
    "  - {id: U_3, span: 3, x_m: 0.05, fibre: bottom, gauge_m: 0.1}\n"
    "damage:\n"
    "  - {span: 2, x_m: 16, length_m: 1.5, alpha: 0.35}\n"
    "  - {span: 1, x_m: 3, length_m: 1, alpha: 0}\n"
    "  - {span: 3, x_m: 5, length_m: 1, alpha: 0.95}\n"
    "mesh: {max_element_m: 0.4, modes: 12}\n"
    "traffic:\n"
    "  trains: [{name: CRH380A, share: 1}, {name: CRH2, share: 3}]\n"
    "  speed_min_mps: 60.5\n"
    "  speed_max_mps: 80\n"
    "  loads: [{name: full, share: 1}, {name: empty, share: 0}]\n"
    "track: {model: crts3, contact: rigid}\n"
    "irregularity: {spectrum: german-low, min_wavelength_m: 3, max_wavelength_m: 120}\n"
    "records: {rate_hz: 500, window_s: 30, trigger_distance_m: 400, noise_ue: 0.75, drift_ue: 0,\n"
    "          dialect: \"strainwatch-record 1\"}\n"
    "assessment: {period: week}\n"
    "fatigue:\n"
    "  curves:\n"
    "    - {id: my-curve, N_ref: 2.0e6, delta_sigma_ref_MPa: 71, m1: 3, N_knee: 5.0e6, m2: 5, N_cutoff: "
    "1.0e8}\n"
    "    - {id: \"bar:bent\", name: \"bent bar, D/phi 10\", source: \"EN 1992-1-1:2004, Table 6.3N\", "
    "N_ref: 1e6,\n"
    "       delta_sigma_ref_MPa: 99.125, m1: 5, gamma_M: 1.15, gamma_F: 1.1}\n"
    "  details:\n"
    "    - {name: tendon-mid, span: 2, x_m: 15.75, z_m: 0.2, E_Pa: 1.95e11, curve: "
    "\"EN1992-1-1:6.4N:curved-steel-ducts\"}\n"
    "    - {name: flange-T, span: 2, gauge: T-2.b, E_Pa: 2.1e11, curve: my-curve, gamma_M: 1.25, gamma_F: "
    "0}\n"
    "    - {name: bar.3, span: 3, x_m: 0, z_m: 3.25, E_Pa: 2e11, curve: \"bar:bent\"}\n"
    "  traffic_growth: -0.015\n"
    "  trains_per_day: 96.5\n"
    "  damage_before: 0.125\n"
    "  damage_watch: 1\n"
    "  life_watch_years: 30\n"
    "  life_cap_years: 30\n"
    "  gate_noise: 0\n";

/* NAN equal to NAN: a detail's x_m and z_m with a gauge */
static int same(double a, double b) { return a == b || (isnan(a) && isnan(b)); }

static void compare_fatigue(const sw_cfg_fatigue_t *a, const sw_cfg_fatigue_t *b) {
  CHECK(a->curves_count == b->curves_count);
  for (unsigned i = 0; i < a->curves_count && i < b->curves_count; i++) {
    const sw_cfg_sn_curve_t *p = &a->curves[i], *q = &b->curves[i];
    CHECK_STR(p->id, q->id);
    CHECK((p->name == NULL) == (q->name == NULL) && (p->source == NULL) == (q->source == NULL));
    if (p->name && q->name) CHECK_STR(p->name, q->name);
    if (p->source && q->source) CHECK_STR(p->source, q->source);
    CHECK(p->N_ref == q->N_ref && p->delta_sigma_ref_MPa == q->delta_sigma_ref_MPa && p->m1 == q->m1);
    CHECK(p->N_knee == q->N_knee && p->m2 == q->m2 && p->N_cutoff == q->N_cutoff);
    CHECK(p->gamma_M == q->gamma_M && p->gamma_F == q->gamma_F);
  }
  CHECK(a->details_count == b->details_count);
  for (unsigned i = 0; i < a->details_count && i < b->details_count; i++) {
    const sw_cfg_fatigue_detail_t *p = &a->details[i], *q = &b->details[i];
    CHECK_STR(p->name, q->name);
    CHECK_STR(p->curve, q->curve);
    CHECK((p->gauge == NULL) == (q->gauge == NULL));
    if (p->gauge && q->gauge) CHECK_STR(p->gauge, q->gauge);
    CHECK(p->span == q->span && same(p->x_m, q->x_m) && same(p->z_m, q->z_m) && p->E_Pa == q->E_Pa);
    CHECK(p->gamma_M == q->gamma_M && p->gamma_F == q->gamma_F);
  }
  CHECK(a->traffic_growth == b->traffic_growth && a->trains_per_day == b->trains_per_day);
  CHECK(a->damage_before == b->damage_before && a->damage_watch == b->damage_watch);
  CHECK(a->life_watch_years == b->life_watch_years && a->life_cap_years == b->life_cap_years);
  CHECK(a->gate_noise == b->gate_noise);
}

static void compare_shares(const sw_cfg_train_share_t *a, unsigned na, const sw_cfg_train_share_t *b,
                           unsigned nb) {
  CHECK(na == nb);
  for (unsigned i = 0; i < na && i < nb; i++) {
    CHECK_STR(a[i].name, b[i].name);
    CHECK(a[i].share == b[i].share);
  }
}

/* Field by field; numbers exactly (sw_format_double writes the shortest decimal that
 * reads back to the same double). */
static void compare_configs(const sw_config_t *a, const sw_config_t *b) {
  const sw_cfg_bridge_t *x = &a->bridge, *y = &b->bridge;
  CHECK_STR(x->name, y->name);
  CHECK(x->joint_gap_m == y->joint_gap_m);
  CHECK(x->section.plates_count == y->section.plates_count);
  for (unsigned i = 0; i < x->section.plates_count && i < y->section.plates_count; i++) {
    const sw_cfg_plate_t *p = &x->section.plates[i], *q = &y->section.plates[i];
    CHECK_STR(p->name, q->name);
    CHECK(p->role == q->role);
    CHECK(p->width_m == q->width_m && p->thickness_m == q->thickness_m && p->z_m == q->z_m &&
          p->E_Pa == q->E_Pa);
  }
  CHECK(x->section.mass_kg_m == y->section.mass_kg_m);
  CHECK(x->section.damping_ratio == y->section.damping_ratio);
  CHECK(x->section.stiffness_factor == y->section.stiffness_factor);
  CHECK(x->spans_count == y->spans_count);
  for (unsigned i = 0; i < x->spans_count && i < y->spans_count; i++) {
    const sw_cfg_span_t *p = &x->spans[i], *q = &y->spans[i];
    CHECK(p->length_m == q->length_m && p->span_m == q->span_m);
    CHECK(p->bearings.start == q->bearings.start && p->bearings.end == q->bearings.end);
    CHECK(p->has_stiffness_factor == q->has_stiffness_factor && p->has_mass == q->has_mass &&
          p->has_damping == q->has_damping);
    CHECK(sw_config_span_stiffness_factor(a, i) == sw_config_span_stiffness_factor(b, i));
    CHECK(sw_config_span_mass(a, i) == sw_config_span_mass(b, i));
    CHECK(sw_config_span_damping(a, i) == sw_config_span_damping(b, i));
  }
  CHECK(a->sensors_count == b->sensors_count);
  for (unsigned i = 0; i < a->sensors_count && i < b->sensors_count; i++) {
    const sw_cfg_sensor_t *p = &a->sensors[i], *q = &b->sensors[i];
    CHECK_STR(p->id, q->id);
    if (p->fibre || q->fibre) CHECK_STR(p->fibre, q->fibre); /* none on sensors other than strain gauges */
    CHECK(p->kind == q->kind);
    CHECK(p->span == q->span && p->x_m == q->x_m && p->gauge_m == q->gauge_m && p->fibre_z_m == q->fibre_z_m);
  }
  CHECK(a->damage_count == b->damage_count);
  for (unsigned i = 0; i < a->damage_count && i < b->damage_count; i++) {
    const sw_cfg_damage_t *p = &a->damage[i], *q = &b->damage[i];
    CHECK(p->span == q->span && p->x_m == q->x_m && p->length_m == q->length_m && p->alpha == q->alpha);
  }
  CHECK(a->mesh.max_element_m == b->mesh.max_element_m && a->mesh.modes == b->mesh.modes);
  compare_shares(a->traffic.trains, a->traffic.trains_count, b->traffic.trains, b->traffic.trains_count);
  compare_shares(a->traffic.loads, a->traffic.loads_count, b->traffic.loads, b->traffic.loads_count);
  CHECK(a->traffic.speed_min_mps == b->traffic.speed_min_mps);
  CHECK(a->traffic.speed_max_mps == b->traffic.speed_max_mps);
  CHECK(a->track.model == b->track.model && a->track.contact == b->track.contact);
  CHECK(a->irregularity.spectrum == b->irregularity.spectrum);
  CHECK(a->irregularity.min_wavelength_m == b->irregularity.min_wavelength_m);
  CHECK(a->irregularity.max_wavelength_m == b->irregularity.max_wavelength_m);
  const sw_cfg_records_t *r = &a->records, *s = &b->records;
  CHECK(r->rate_hz == s->rate_hz && r->window_s == s->window_s &&
        r->trigger_distance_m == s->trigger_distance_m);
  CHECK(r->noise_ue == s->noise_ue && r->drift_ue == s->drift_ue);
  CHECK_STR(r->dialect, s->dialect);
  CHECK(a->assessment.period == b->assessment.period);
  compare_fatigue(&a->fatigue, &b->fatigue);
}

static void round_trip(const sw_config_t *cfg) {
  char *text = write_str(cfg);
  CHECK(text != NULL);
  if (!text) return;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *back = NULL;
  sw_status_t st = sw_config_load_string(&ctx, text, strlen(text), "written.yaml", &back);
  CHECK(st == SW_OK);
  if (st != SW_OK) fprintf(stderr, "  written configuration does not load: %s\n", ctx.msg);
  if (back) {
    compare_configs(cfg, back);
    /* writing the reloaded one gives the same text, but for the source line; this also
     * covers any field the comparison above does not name */
    char *again = write_str(back);
    char *t1 = drop_source_line(text), *t2 = drop_source_line(again);
    CHECK(strcmp(t1, t2) == 0);
    free(t1);
    free(t2);
    free(again);
  }
  sw_config_destroy(back);
  free(text);
}

static void test_round_trip(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_status_t st;
  sw_config_t *cfg = load_str(&ctx, full_yaml, &st);
  CHECK(st == SW_OK);
  if (!cfg) {
    fprintf(stderr, "  %s\n", ctx.msg);
    return;
  }
  /* the values are what the file says (so the comparison after the trip means something) */
  CHECK_STR(cfg->bridge.section.plates[0].name, "deck \"A\" \\ 1");
  CHECK(cfg->bridge.section.plates[0].thickness_m == 0.30000000000000004);
  CHECK(cfg->bridge.section.plates[0].thickness_m != 0.3);
  CHECK(cfg->bridge.spans[2].span_m == 9.999999999999998);
  CHECK(cfg->bridge.spans[0].bearings.start == SW_BEARING_SLIDING);
  CHECK(cfg->bridge.spans[1].has_stiffness_factor && cfg->bridge.spans[1].has_mass &&
        cfg->bridge.spans[1].has_damping && cfg->bridge.spans[2].has_mass &&
        !cfg->bridge.spans[2].has_damping);
  CHECK(cfg->sensors[1].fibre_z_m == 1.25 && cfg->sensors[1].gauge_m == 0.5);
  CHECK(cfg->damage_count == 3 && cfg->damage[2].alpha == 0.95);
  CHECK(cfg->traffic.trains_count == 2 && cfg->traffic.loads_count == 2);
  CHECK(cfg->track.contact == SW_CONTACT_RIGID && cfg->irregularity.spectrum == SW_SPECTRUM_GERMAN_LOW);
  CHECK(cfg->records.rate_hz == 500 && cfg->assessment.period == SW_PERIOD_WEEK);
  CHECK(cfg->fatigue.curves_count == 2 && cfg->fatigue.details_count == 3);
  CHECK(cfg->fatigue.traffic_growth == -0.015 && cfg->fatigue.gate_noise == 0);

  /* numbers in the shortest form that reads back: all 17 digits only where needed */
  char *text = write_str(cfg);
  CHECK_CONTAINS(text, "thickness_m: 0.30000000000000004,");
  CHECK_CONTAINS(text, "span_m: 9.999999999999998\n");
  CHECK_CONTAINS(text, "length_m: 10\n");
  CHECK_CONTAINS(text, "mass_kg_m: 34567.25\n");
  /* a detail on a gauge has no position written (x_m, z_m are NAN) */
  CHECK_CONTAINS(text, "{name: \"flange-T\", span: 2, gauge: \"T-2.b\", E_Pa: 210000000000, curve: "
                       "\"my-curve\", gamma_M: 1.25, gamma_F: 0}");
  CHECK_CONTAINS(text, "\n  life_cap_years: 30\n");
  free(text);
  round_trip(cfg);
  sw_config_destroy(cfg);

  /* the preset and the defaults of a minimal file */
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (cfg) {
    text = write_str(cfg);
    CHECK_CONTAINS(text, "\n      span_m: 31.5\n");
    CHECK_CONTAINS(text, "stiffness_factor: 2.392\n");
    CHECK_CONTAINS(text, "x_m: 4.3,");
    CHECK_CONTAINS(text, "E_Pa: 35500000000}");
    CHECK_CONTAINS(text, "# from: preset yang-zhuang");
    free(text);
    round_trip(cfg);
  }
  sw_config_destroy(cfg);
  cfg = load_str(&ctx, minimal_yaml, &st);
  if (cfg) round_trip(cfg);
  sw_config_destroy(cfg);
}

/* Strings with characters a YAML file may not hold raw (DEL, C1 controls, U+FFFE) or
 * that it reads as line breaks (U+0085, U+2028): written escaped, they read back
 * (found by tests/fuzz/fuzz_yaml; crasher tests/fuzz/crashers/yaml/). */
static void test_round_trip_escapes(void) {
  const char *from = "name: rail,", *to = "name: \"r\\x7fa\\x85i\\u2028l\\ufffe\\x9f\",";
  const char *at = strstr(full_yaml, from);
  CHECK(at != NULL);
  if (!at) return;
  char yaml[sizeof full_yaml + 64];
  snprintf(yaml, sizeof yaml, "%.*s%s%s", (int)(at - full_yaml), full_yaml, to, at + strlen(from));
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_status_t st;
  sw_config_t *cfg = load_str(&ctx, yaml, &st);
  CHECK(st == SW_OK);
  if (!cfg) {
    fprintf(stderr, "  %s\n", ctx.msg);
    return;
  }
  CHECK_STR(cfg->bridge.section.plates[3].name, "r\x7f"
                                                "a\xc2\x85i\xe2\x80\xa8l\xef\xbf\xbe\xc2\x9f");
  char *text = write_str(cfg);
  CHECK_CONTAINS(text, "{name: \"r\\x7fa\\x85i\\u2028l\\ufffe\\x9f\", role: other");
  free(text);
  round_trip(cfg);
  sw_config_destroy(cfg);
}

/* ---- damage SPECs (README: span=2,x=16.0,length=1.0,alpha=0.30) ---- */

static void bad_spec(const sw_config_t *cfg, const char *spec, const char *fragment) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_cfg_damage_t d;
  sw_status_t st = sw_config_parse_damage(&ctx, cfg, spec, &d);
  CHECK(st == SW_EUSAGE);
  if (st != SW_EUSAGE) fprintf(stderr, "  spec '%s' was accepted\n", spec);
  CHECK_CONTAINS(ctx.msg, fragment);
}

static void test_parse_damage(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  sw_cfg_damage_t d;
  CHECK(sw_config_parse_damage(&ctx, cfg, "span=2,x=16.0,length=1.0,alpha=0.30", &d) == SW_OK);
  CHECK(d.span == 2 && d.x_m == 16.0 && d.length_m == 1.0 && d.alpha == 0.30);
  /* any order; the limits themselves are allowed */
  CHECK(sw_config_parse_damage(&ctx, cfg, "alpha=0.95,length=1,x=0.5,span=1", &d) == SW_OK);
  CHECK(d.span == 1 && d.x_m == 0.5 && d.length_m == 1 && d.alpha == 0.95);
  CHECK(sw_config_parse_damage(&ctx, cfg, "span=3,x=31,length=1,alpha=0", &d) == SW_OK);
  CHECK(d.span == 3 && d.x_m == 31 && d.alpha == 0);

  bad_spec(cfg, "span=2,x=16,lenght=1,alpha=0.3", "unknown key 'lenght'");
  bad_spec(cfg, "span=2,x=16,length=1", "missing alpha=");
  bad_spec(cfg, "x=16,length=1,alpha=0.3", "missing span=");
  bad_spec(cfg, "", "missing span=");
  bad_spec(cfg, "span=2,x=16,length=1,alpha=0.96", "alpha=0.96");
  bad_spec(cfg, "span=2,x=16,length=1,alpha=-0.1", "[0, 0.95]");
  bad_spec(cfg, "span=2,x=31.2,length=1,alpha=0.3", "outside span 2");
  bad_spec(cfg, "span=2,x=0.4,length=1,alpha=0.3", "outside span 2");
  bad_spec(cfg, "span=0,x=16,length=1,alpha=0.3", "span=0");
  bad_spec(cfg, "span=4,x=16,length=1,alpha=0.3", "from 1 to 3");
  bad_spec(cfg, "span=2.5,x=16,length=1,alpha=0.3", "span=2.5");
  bad_spec(cfg, "span=2,x=16,length=0,alpha=0.3", "length=0");
  bad_spec(cfg, "span=2,x=sixteen,length=1,alpha=0.3", "not a number");
  bad_spec(cfg, "span=2,x=16m,length=1,alpha=0.3", "not a number");
  bad_spec(cfg, "span=2,x=nan,length=1,alpha=0.3", "not a number");
  bad_spec(cfg, "span=2,x,length=1,alpha=0.3", "not key=value");
  bad_spec(cfg, "span=2,x=16,length=1,alpha=0.3,alpha=0.5", "twice");
  /* the message quotes the whole spec, for the user to find it on the command line */
  bad_spec(cfg, "span=2,x=16,length=1,alpha=0.99", "--damage 'span=2,x=16,length=1,alpha=0.99'");
  sw_config_destroy(cfg);
}

/* ---- errors through the API ---- */

static void bad_yaml(const char *yaml, size_t len, const char *fragment) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = (sw_config_t *)1;
  sw_status_t st = sw_config_load_string(&ctx, yaml, len, "bad.yaml", &cfg);
  CHECK(st == SW_ECONFIG);
  CHECK(cfg == NULL);
  CHECK_CONTAINS(ctx.msg, "bad.yaml");
  CHECK_CONTAINS(ctx.msg, fragment);
  if (st == SW_OK) sw_config_destroy(cfg);
}

/* A one-span bridge of one slab: the head of the small configurations below (9 lines). */
#define TINY_BRIDGE                                                                                          \
  "bridge:\n"                                                                                                \
  "  name: tiny\n"                                                                                           \
  "  section:\n"                                                                                             \
  "    plates:\n"                                                                                            \
  "      - {name: slab, role: bottom, width_m: 2, thickness_m: 1, z_m: 0.5, E_Pa: 3e10}\n"                   \
  "    mass_kg_m: 5000\n"                                                                                    \
  "    damping_ratio: 0.01\n"                                                                                \
  "  spans:\n"                                                                                               \
  "    - {length_m: 20, span_m: 19, bearings: {start: fixed, end: sliding}}\n"

static void test_errors(void) {
  /* no document at all: these crashed once (libcyaml returns success and NULL) */
  bad_yaml("", 0, "bad.yaml:1:1:");
  bad_yaml("# only a comment\n", 17, "no YAML document");
  bad_yaml("  \n\n", 4, "no YAML document");
  bad_yaml("bridge:\0", 8, "NUL byte");
  bad_yaml("- 1\n- 2\n", 8, "MAPPING");
  /* the message names FILE:LINE:COLUMN and the field path */
  static const char typo[] =
      "bridge:\n"
      "  name: tiny\n"
      "  section:\n"
      "    plates:\n"
      "      - {name: slab, role: bottom, width_m: 2, thickness_m: 1, z_m: 0.5, E_Pa: 3e10}\n"
      "    mass_kg_m: 5000\n"
      "    damping_ratio: 0.01\n"
      "  spans:\n"
      "    - length_m: 20\n"
      "      span_m: 19\n"
      "      lenght_m: 20\n"
      "      bearings: {start: fixed, end: sliding}\n";
  bad_yaml(typo, strlen(typo), "bad.yaml:11:7: bridge.spans[1]: unknown key 'lenght_m'");
  static const char gauge[] = TINY_BRIDGE "sensors:\n"
                                          "  - {id: A1, span: 1, x_m: 9.5, gauge_m: -0.1}\n";
  bad_yaml(gauge, strlen(gauge), "bad.yaml:11:42: sensors[1].gauge_m");
  /* a custom train may not take the name of trains measured from the strain */
  static const char unknown[] =
      TINY_BRIDGE "trains:\n"
                  "  - name: unknown\n"
                  "    cars:\n"
                  "      - {length_m: 20, axles_m: [2.5, 17.5], axle_loads_N: [100000, 100000]}\n";
  bad_yaml(unknown, strlen(unknown),
           "bad.yaml:11:11: trains[1].name: 'unknown' is the name of trains in no library");

  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = (sw_config_t *)1;
  CHECK(sw_config_load_file(&ctx, "/nonexistent/dir/bridge.yaml", &cfg) == SW_ENOINPUT);
  CHECK(cfg == NULL);
  CHECK_CONTAINS(ctx.msg, "/nonexistent/dir/bridge.yaml");
  /* a file that loads: the source is its path */
  const char *dir = getenv("SW_TEST_DATA");
  if (dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/config/good-minimal.yaml", dir);
    CHECK(sw_config_load_file(&ctx, path, &cfg) == SW_OK);
    if (cfg) CHECK_STR(cfg->source, path);
    sw_config_destroy(cfg);
  }
}

/* ---- line files ---- */

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (!f) return;
  fputs(text, f);
  fclose(f);
}

/* the minimal bridge under another name, with or without a sensor on span 2 */
static void write_bridge(const char *dir, const char *file, const char *name, bool span2) {
  char path[512], *text = malloc(sizeof minimal_yaml + 256);
  const char *rest = strstr(minimal_yaml, "  section:");
  snprintf(text, sizeof minimal_yaml + 256, "bridge:\n  name: %s\n%s%s", name, rest,
           span2 ? "  - {id: B1, span: 2, x_m: 9.5}\n" : "");
  snprintf(path, sizeof path, "%s/%s", dir, file);
  write_text(path, text);
  free(text);
}

static sw_status_t load_line(const char *dir, const char *text, sw_line_t **line, sw_ctx_t *ctx) {
  char path[512];
  snprintf(path, sizeof path, "%s/line.yaml", dir);
  write_text(path, text);
  sw_ctx_init(ctx);
  return sw_line_load_file(ctx, path, line);
}

static void bad_line(const char *dir, const char *text, sw_status_t want, const char *fragment) {
  sw_ctx_t ctx;
  sw_line_t *line = (sw_line_t *)1;
  sw_status_t st = load_line(dir, text, &line, &ctx);
  CHECK(st == want);
  CHECK(line == NULL);
  CHECK_CONTAINS(ctx.msg, "line.yaml");
  CHECK_CONTAINS(ctx.msg, fragment);
  if (st == SW_OK) sw_line_destroy(line);
}

static void test_line(void) {
  char dir[] = "/tmp/sw-test-line-XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  char sub[600];
  snprintf(sub, sizeof sub, "%s/conf", dir);
  CHECK(mkdir(sub, 0777) == 0);
  write_bridge(sub, "a.yaml", "bridge-a", true);
  write_bridge(dir, "b.yaml", "bridge-b", false);
  write_bridge(dir, "c.yaml", "bridge-a", false);
  sw_ctx_t ctx;
  sw_line_t *line = NULL;
  CHECK(load_line(dir,
                  "line:\n  name: l-1\n  bridges:\n    - {config: conf/a.yaml, inbox: a/in}\n"
                  "    - {config: b.yaml}\n",
                  &line, &ctx) == SW_OK);
  if (line) {
    CHECK_STR(line->file->name, "l-1");
    CHECK(line->file->bridges_count == 2);
    CHECK_STR(line->cfg[0]->bridge.name, "bridge-a");
    CHECK_STR(line->file->bridges[0].inbox, "a/in");
    CHECK(line->file->bridges[1].inbox == NULL);
    /* configurations relative to the line file's folder */
    char want[600];
    snprintf(want, sizeof want, "%s/conf/a.yaml", dir);
    CHECK_STR(line->config_path[0], want);
    /* units: spans with sensors, bridge by bridge, spans ascending */
    CHECK(line->n_units == 3);
    if (line->n_units == 3) {
      CHECK(line->units[0].bridge == 0 && line->units[0].span == 1);
      CHECK(line->units[1].bridge == 0 && line->units[1].span == 2);
      CHECK(line->units[2].bridge == 1 && line->units[2].span == 1);
    }
  }
  sw_line_destroy(line);
  sw_line_destroy(NULL);
  bad_line(dir, "line:\n  name: l\n  bridges:\n    - {config: conf/a.yaml}\n    - {config: c.yaml}\n",
           SW_ECONFIG, "line.yaml:5:16: bridge 'bridge-a' is in the line twice (bridges 1 and 2)");
  bad_line(dir, "line:\n  name: l\n  bridges:\n    - {config: none.yaml}\n", SW_ENOINPUT,
           "line.yaml:4:16: bridge 1:");
  bad_line(dir, "line:\n  name: ../up\n  bridges:\n    - {config: b.yaml}\n", SW_ECONFIG, "line.name");
  static const char *const inboxes[] = {"/abs", "../x", "a/../b", "a//b", "a/", ".hidden", "a b"};
  for (size_t i = 0; i < sizeof inboxes / sizeof inboxes[0]; i++) {
    char text[256];
    snprintf(text, sizeof text, "line:\n  name: l\n  bridges:\n    - {config: b.yaml, inbox: \"%s\"}\n",
             inboxes[i]);
    bad_line(dir, text, SW_ECONFIG, "line.bridges[1].inbox");
  }
  bad_line(dir, "line:\n  name: l\n  bridges: []\n", SW_ECONFIG, "line.yaml:3:");
  bad_line(dir, "line:\n  name: l\n  bridge:\n    - {config: b.yaml}\n", SW_ECONFIG, "line.yaml:3:");
  bad_line(dir, "", SW_ECONFIG, "empty file");
  /* a bridge's own error names its file */
  char bad_cfg[700];
  snprintf(bad_cfg, sizeof bad_cfg, "%s/broken.yaml", dir);
  write_text(bad_cfg, "bridge:\n  name: x\n");
  bad_line(dir, "line:\n  name: l\n  bridges:\n    - {config: broken.yaml}\n", SW_ECONFIG, "broken.yaml");
  /* a bridge with no sensed span gives no unit; a line of such none at all */
  write_text(bad_cfg, minimal_yaml);
  char nos[700];
  snprintf(nos, sizeof nos, "%s/nosens.yaml", dir);
  {
    char *t = strdup(minimal_yaml);
    char *cut = strstr(t, "sensors:");
    *cut = '\0';
    write_text(nos, t);
    free(t);
  }
  bad_line(dir, "line:\n  name: l\n  bridges:\n    - {config: nosens.yaml}\n", SW_ECONFIG,
           "no bridge of line 'l' has a span with sensors");
  /* the baseline period of a configuration */
  sw_config_t *cfg = NULL;
  char *y = malloc(sizeof minimal_yaml + 64);
  snprintf(y, sizeof minimal_yaml + 64, "%sassessment: {baseline: \"2026-10\"}\n", minimal_yaml);
  sw_ctx_init(&ctx);
  CHECK(sw_config_load_string(&ctx, y, strlen(y), "b.yaml", &cfg) == SW_OK);
  if (cfg) CHECK_STR(cfg->assessment.baseline, "2026-10");
  sw_config_destroy(cfg);
  snprintf(y, sizeof minimal_yaml + 64, "%sassessment: {baseline: \"2026-W41\"}\n", minimal_yaml);
  bad_yaml(y, strlen(y), "not a period of assessment.period");
  snprintf(y, sizeof minimal_yaml + 64, "%sassessment: {baseline: \"October\"}\n", minimal_yaml);
  bad_yaml(y, strlen(y), "assessment.baseline: 'October' is not a period id");
  /* the rules of gauge fault or degradation: kept when given, out of range located */
  snprintf(y, sizeof minimal_yaml + 64, "%sassessment: {fault_separation_z: 3, redundant_within_m: 0.3}\n",
           minimal_yaml);
  sw_ctx_init(&ctx);
  CHECK(sw_config_load_string(&ctx, y, strlen(y), "b.yaml", &cfg) == SW_OK);
  if (cfg) CHECK(cfg->assessment.fault_separation_z == 3 && cfg->assessment.redundant_within_m == 0.3);
  sw_config_destroy(cfg);
  snprintf(y, sizeof minimal_yaml + 64, "%sassessment: {fault_separation_z: 0.1}\n", minimal_yaml);
  bad_yaml(y, strlen(y), "assessment.fault_separation_z");
  bad_yaml(y, strlen(y), "a number of standard errors");
  snprintf(y, sizeof minimal_yaml + 64, "%sassessment: {redundant_within_m: -1}\n", minimal_yaml);
  bad_yaml(y, strlen(y), "assessment.redundant_within_m");
  free(y);
  char cmd[700];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  CHECK(system(cmd) == 0);
}

/* ---- dialect keys and sensor kinds (issue 16) ---- */

/* A bridge with a strain gauge and a displacement transducer; lines 1 to 15, the
 * dialect's keys follow from line 16. */
#define KIND_HEAD                                                                                            \
  "bridge:\n"                                                                                                \
  "  name: tiny\n"                                                                                           \
  "  section:\n"                                                                                             \
  "    plates:\n"                                                                                            \
  "      - {name: slab, role: bottom, width_m: 2, thickness_m: 1, z_m: 0.5, E_Pa: 3e10}\n"                   \
  "    mass_kg_m: 5000\n"                                                                                    \
  "    damping_ratio: 0.01\n"                                                                                \
  "  spans:\n"                                                                                               \
  "    - {length_m: 20, span_m: 19, bearings: {start: fixed, end: sliding}}\n"                               \
  "sensors:\n"                                                                                               \
  "  - {id: S07, span: 1, x_m: 9.5}\n"                                                                       \
  "  - {id: D05, span: 1, x_m: 9.5, kind: displacement}\n"                                                   \
  "dialects:\n"                                                                                              \
  "  - name: monitor\n"                                                                                      \
  "    files: \"*.txt\"\n"

static void test_dialect_keys(void) {
  static const char yaml[] = KIND_HEAD "    delimiter: tab\n"
                                       "    header_lines: 1\n"
                                       "    unit_in_names: true\n"
                                       "    time_columns: [Date, Time]\n"
                                       "    time_format: \"%d-%m-%Y %H:%M:%S\"\n"
                                       "    time_zone: \"+08:00\"\n"
                                       "    span: 1\n"
                                       "    ignore_unknown_columns: true\n"
                                       "    columns:\n"
                                       "      - {column: \"d5 (mm)\", kind: displacement, id: D05}\n"
                                       "      - {column: \"G7 (m/m)\", sensor: S07}\n"
                                       "      - {column: \"Battery (V)\", kind: ignore}\n";
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_status_t st;
  sw_config_t *cfg = load_str(&ctx, yaml, &st);
  CHECK(st == SW_OK);
  if (!cfg) {
    fprintf(stderr, "  %s\n", ctx.msg);
    return;
  }
  CHECK(cfg->sensors[0].kind == SW_CFG_KIND_STRAIN && cfg->sensors[0].gauge_m == 0.1);
  CHECK(cfg->sensors[1].kind == SW_CFG_KIND_DISPLACEMENT);
  CHECK(cfg->sensors[1].fibre == NULL); /* no strain-gauge defaults on a displacement sensor */
  CHECK(sw_config_span_sensed(cfg, 1));
  const sw_cfg_dialect_t *d = &cfg->dialects[0];
  CHECK_STR(d->delimiter, "tab");
  CHECK(d->time_columns_count == 2);
  if (d->time_columns_count == 2) {
    CHECK_STR(d->time_columns[0], "Date");
    CHECK_STR(d->time_columns[1], "Time");
  }
  CHECK_STR(d->time_format, "%d-%m-%Y %H:%M:%S");
  CHECK_STR(d->time_zone, "+08:00");
  CHECK(d->time_tolerance == 0.1); /* the default */
  CHECK(d->ignore_unknown_columns);
  CHECK(d->columns_count == 3);
  CHECK(d->columns[0].kind == SW_CFG_KIND_DISPLACEMENT);
  CHECK_STR(d->columns[0].id, "D05");
  CHECK(d->columns[0].sensor == NULL);
  CHECK_STR(d->columns[1].sensor, "S07"); /* the older key */
  CHECK(d->columns[1].kind == SW_CFG_KIND_STRAIN);
  CHECK(d->columns[2].kind == SW_CFG_KIND_IGNORE);
  char *text = write_str(cfg);
  CHECK_CONTAINS(text, "time_columns: [\"Date\", \"Time\"]\n");
  CHECK_CONTAINS(text, "time_zone: \"+08:00\"\n");
  CHECK_CONTAINS(text, "{id: \"D05\", span: 1, x_m: 9.5, kind: displacement}");
  CHECK_CONTAINS(text, "{column: \"Battery (V)\", kind: ignore}");
  free(text);
  round_trip(cfg);
  sw_config_destroy(cfg);

  /* whitespace, ISO stamps (no time_format), a zone as +0800 */
  cfg = load_str(
      &ctx, KIND_HEAD "    delimiter: whitespace\n    time_columns: [Zeit]\n    time_zone: \"-0500\"\n", &st);
  CHECK(st == SW_OK);
  if (cfg) {
    CHECK_STR(cfg->dialects[0].delimiter, "whitespace");
    CHECK_STR(cfg->dialects[0].time_format, "");
    round_trip(cfg);
  }
  sw_config_destroy(cfg);
}

/* Every dialect key's errors, at the value's line and column. */
static void test_dialect_key_errors(void) {
  static const struct {
    const char *body, *msg;
  } bad[] = {
      {"    delimiter: blanks\n",
       "bad.yaml:16:16: dialects[1].delimiter: 'blanks', expected \",\", \";\", tab or "
       "whitespace"},
      {"    time_columns: [Date, Time]\n    time_column: t\n",
       "bad.yaml:16:19: dialects[1].time_columns: given with time_column 't', expected one of them"},
      {"    time_columns: [Date, Date]\n",
       "bad.yaml:16:26: dialects[1].time_columns[2]: 'Date' twice, expected each time column once"},
      {"    time_columns: [a, b, c, d, e]\n", "bad.yaml:16:"},
      {"    rate_hz: 100\n    time_format: \"%d\"\n",
       "bad.yaml:17:18: dialects[1].time_format: without time_columns, expected time_columns naming"},
      {"    time_columns: [Zeit]\n    time_format: \"%d.%m.%Y %H:%M:%S %p\"\n",
       "bad.yaml:17:18: dialects[1].time_format: '%d.%m.%Y %H:%M:%S %p' has %p, expected only %Y %y %m %d %H "
       "%M "
       "%S %b"},
      {"    time_columns: [Zeit]\n    time_format: \"%d.%m.%Y %H:%M\"\n",
       "bad.yaml:17:18: dialects[1].time_format: '%d.%m.%Y %H:%M' has no %S, expected the seconds"},
      {"    time_columns: [Zeit]\n    time_zone: Europe/Berlin\n",
       "bad.yaml:17:16: dialects[1].time_zone: 'Europe/Berlin', expected UTC, Z or a fixed offset such as "
       "+08:00, +0800 or -05:00 (named zones are not read"},
      {"    time_columns: [Zeit]\n    time_tolerance: 0.7\n",
       "bad.yaml:17:21: dialects[1].time_tolerance: 0.7, expected a fraction of the sample interval in (0, "
       "0.5)"},
      {"    rate_hz: 100\n    ignore_unknown_columns: true\n",
       "bad.yaml:17:29: dialects[1].ignore_unknown_columns: true without columns, expected a column map"},
      {"    rate_hz: 100\n    columns:\n      - {column: G7, id: S07, sensor: S07}\n",
       "bad.yaml:18:9: dialects[1].columns[1]: both id 'S07' and sensor 'S07', expected one of them"},
      {"    rate_hz: 100\n    columns:\n      - {column: G7}\n",
       "bad.yaml:18:9: dialects[1].columns[1]: no id, expected the sensor id of column 'G7' (or kind: "
       "ignore)"},
      {"    rate_hz: 100\n    columns:\n      - {column: G7, id: X9}\n",
       "bad.yaml:18:26: dialects[1].columns[1].id: 'X9' is not a sensor of the configuration"},
      {"    rate_hz: 100\n    columns:\n      - {column: G7, id: D05}\n",
       "bad.yaml:18:9: dialects[1].columns[1].kind: column 'G7' is read as strain, but sensor D05 is a "
       "displacement sensor: expected kind: displacement"},
      {"    time_columns: [Zeit]\n    columns:\n      - {column: d5, kind: temperature, id: D05}\n",
       "expected kind: displacement"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char y[4096];
    snprintf(y, sizeof y, "%s%s", KIND_HEAD, bad[i].body);
    bad_yaml(y, strlen(y), bad[i].msg);
  }
}

/* Sensor kinds: ignore is for columns; no strain-gauge keys on the other kinds; a span
 * with only a displacement sensor has no strain gauge. */
static void test_sensor_kinds(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_status_t st;
  sw_config_t *cfg;
  static const char sensors_head[] = TINY_BRIDGE "sensors:\n";
  static const struct {
    const char *line, *msg;
  } bad_sensor[] = {
      {"  - {id: A1, span: 1, x_m: 9.5, kind: ignore}\n",
       "bad.yaml:11:39: sensors[1].kind: 'ignore' is for a dialect's columns, expected strain, displacement"},
      {"  - {id: D1, span: 1, x_m: 9.5, kind: displacement, gauge_m: 0.1}\n",
       "bad.yaml:11:62: sensors[1].gauge_m: sensor D1 is a displacement sensor: a gauge length is a strain "
       "gauge's, expected none"},
      {"  - {id: T1, span: 1, x_m: 9.5, kind: temperature, fibre: bottom}\n",
       "sensors[1].fibre: sensor T1 is a temperature sensor: a fibre is a strain gauge's, expected none"},
      {"  - {id: A1, span: 1, x_m: 19.5, kind: acceleration}\n",
       "bad.yaml:11:28: sensors[1].x_m: sensor A1 at 19.5 m lies outside span 1, expected within [0, 19] m"},
  };
  for (size_t i = 0; i < sizeof bad_sensor / sizeof bad_sensor[0]; i++) {
    char y[4096];
    snprintf(y, sizeof y, "%s%s", sensors_head, bad_sensor[i].line);
    bad_yaml(y, strlen(y), bad_sensor[i].msg);
  }
  /* a span with only a displacement sensor has no strain gauge */
  static const char only_disp[] = TINY_BRIDGE "sensors:\n"
                                              "  - {id: D1, span: 1, x_m: 0, kind: displacement}\n";
  cfg = load_str(&ctx, only_disp, &st);
  CHECK(st == SW_OK);
  if (cfg) CHECK(!sw_config_span_sensed(cfg, 1));
  sw_config_destroy(cfg);
}

/* environment: the documented defaults when absent, the preset's climate (off),
 * values kept, the range errors located, and the block through "config show". */
static void test_environment(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  static const char tiny[] = TINY_BRIDGE;
  if (CHECK_SETUP(sw_config_load_string(&ctx, tiny, strlen(tiny), "tiny.yaml", &cfg), ctx.msg)) {
    const sw_cfg_environment_t *e = &cfg->environment;
    /* the README's defaults */
    CHECK(!e->enabled);
    CHECK(e->annual_mean_c == 14.0 && e->annual_amplitude_c == 14.0 && e->coldest_day == 20.0);
    CHECK(e->daily_amplitude_c == 4.5 && e->warmest_hour_utc == 7.0);
    CHECK(e->weather_sd_c == 3.0 && e->weather_correlation_days == 3.0 && e->girder_lag_h == 6.0);
    CHECK(e->reference_c == 15.0 && e->E_per_c == -0.002);
    CHECK(e->frozen_below_c == 0.0 && e->freeze_ramp_c == 3.0 && e->frozen_restraint == 0.31);
    CHECK(e->temperature_noise_c == 0.3 && e->temperature_channel_noise_c == 0.1);
  }
  sw_config_destroy(cfg);
  cfg = NULL;
  /* the preset carries the climate, switched off */
  if (CHECK_SETUP(sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg), ctx.msg)) {
    CHECK(!cfg->environment.enabled);
    CHECK(cfg->environment.annual_mean_c == 14.0 && cfg->environment.E_per_c == -0.002);
  }
  sw_config_destroy(cfg);
  cfg = NULL;
  static const char on[] = TINY_BRIDGE "environment: {enabled: true, annual_mean_c: 9.5, girder_lag_h: 0}\n";
  if (CHECK_SETUP(sw_config_load_string(&ctx, on, strlen(on), "on.yaml", &cfg), ctx.msg)) {
    CHECK(cfg->environment.enabled && cfg->environment.annual_mean_c == 9.5);
    CHECK(cfg->environment.girder_lag_h == 0.0 && cfg->environment.reference_c == 15.0);
    char *text = write_str(cfg);
    CHECK(text && strstr(text, "environment:\n  enabled: true\n  annual_mean_c: 9.5\n"));
    free(text);
    round_trip(cfg);
  }
  sw_config_destroy(cfg);
  static const char lag[] = TINY_BRIDGE "environment:\n  girder_lag_h: -1\n";
  bad_yaml(lag, strlen(lag),
           "bad.yaml:11:17: environment.girder_lag_h: -1 is out of range, expected a lag in hours");
  static const char warm[] = TINY_BRIDGE "environment: {E_per_c: 0.01}\n";
  bad_yaml(warm, strlen(warm), "bad.yaml:10:24: environment.E_per_c: 0.01 is out of range");
  static const char ramp[] = TINY_BRIDGE "environment: {freeze_ramp_c: 0}\n";
  bad_yaml(ramp, strlen(ramp), "environment.freeze_ramp_c: 0 is out of range");
  static const char day[] = TINY_BRIDGE "environment: {coldest_day: 400}\n";
  bad_yaml(day, strlen(day),
           "environment.coldest_day: 400 is out of range, expected a day of the year in [1, 365]");
  static const char typo[] = TINY_BRIDGE "environment: {enabeld: true}\n";
  bad_yaml(typo, strlen(typo), "unknown key 'enabeld'");
}

/* fatigue (issue 20): the README's defaults without the section, the user's curves'
 * partial factors, a detail on a gauge without a position, the preset's two details. */
static void test_fatigue(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  static const char tiny[] = TINY_BRIDGE;
  if (CHECK_SETUP(sw_config_load_string(&ctx, tiny, strlen(tiny), "tiny.yaml", &cfg), ctx.msg)) {
    const sw_cfg_fatigue_t *f = &cfg->fatigue;
    CHECK(f->curves_count == 0 && f->details_count == 0);
    CHECK(f->traffic_growth == 0 && f->trains_per_day == 0 && f->damage_before == 0);
    CHECK(f->damage_watch == 0.5 && f->life_watch_years == 20 && f->life_cap_years == 1000);
    CHECK(f->gate_noise == 4);
  }
  sw_config_destroy(cfg);
  cfg = NULL;
  static const char some[] =
      TINY_BRIDGE "sensors:\n"
                  "  - {id: A1, span: 1, x_m: 9.5}\n"
                  "fatigue:\n"
                  "  curves:\n"
                  "    - {id: c1, N_ref: 2e6, delta_sigma_ref_MPa: 80, m1: 3}\n"
                  "  details:\n"
                  "    - {name: on-gauge, span: 1, gauge: A1, E_Pa: 2.1e11, curve: c1}\n"
                  "    - {name: at, span: 1, x_m: 9.5, z_m: 0.1, E_Pa: 2.1e11,\n"
                  "       curve: \"EN1993-1-9:71\", gamma_M: 1.5}\n"
                  "  damage_watch: 0.8\n";
  if (CHECK_SETUP(sw_config_load_string(&ctx, some, strlen(some), "some.yaml", &cfg), ctx.msg)) {
    const sw_cfg_fatigue_t *f = &cfg->fatigue;
    CHECK(f->curves_count == 1 && f->details_count == 2);
    if (f->curves_count == 1) {
      const sw_cfg_sn_curve_t *c = &f->curves[0];
      CHECK(c->gamma_M == 1 && c->gamma_F == 1); /* absent: 1, as in the built-in table */
      CHECK(c->N_knee == 0 && c->m2 == 0 && c->N_cutoff == 0 && c->name == NULL && c->source == NULL);
    }
    if (f->details_count == 2) {
      CHECK_STR(f->details[0].gauge, "A1");
      CHECK(isnan(f->details[0].x_m) && isnan(f->details[0].z_m));
      CHECK(f->details[0].gamma_M == 0 && f->details[0].gamma_F == 0); /* the curve's */
      CHECK(f->details[1].gauge == NULL && f->details[1].x_m == 9.5 && f->details[1].z_m == 0.1);
      CHECK(f->details[1].gamma_M == 1.5 && f->details[1].gamma_F == 0);
    }
    CHECK(f->damage_watch == 0.8 && f->life_watch_years == 20 && f->gate_noise == 4);
    char *text = write_str(cfg);
    CHECK_CONTAINS(text, "{name: \"on-gauge\", span: 1, gauge: \"A1\", E_Pa: 210000000000, curve: \"c1\", "
                         "gamma_M: 0, gamma_F: 0}");
    free(text);
    round_trip(cfg);
  }
  sw_config_destroy(cfg);
  cfg = NULL;
  /* the preset: a tendon and a bar of the bottom flange at the middle of span 2 */
  if (CHECK_SETUP(sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg), ctx.msg)) {
    const sw_cfg_fatigue_t *f = &cfg->fatigue;
    CHECK(f->curves_count == 0 && f->details_count == 2);
    if (f->details_count == 2) {
      const sw_cfg_fatigue_detail_t *t = &f->details[0], *b = &f->details[1];
      double mid = cfg->bridge.spans[1].span_m / 2;
      CHECK_STR(t->name, "tendon-mid");
      CHECK(t->span == 2 && t->x_m == mid && t->x_m == 15.75 && t->z_m == 0.20 && t->E_Pa == 1.95e11);
      CHECK_STR(t->curve, "EN1992-1-1:6.4N:curved-steel-ducts");
      CHECK_STR(b->name, "rebar-mid");
      CHECK(b->span == 2 && b->x_m == mid && b->z_m == 0.05 && b->E_Pa == 2.0e11);
      CHECK_STR(b->curve, "EN1992-1-1:6.3N:straight-bent-bars");
      CHECK(t->gauge == NULL && b->gauge == NULL);
    }
  }
  sw_config_destroy(cfg);
  /* a user curve's own error, at the field sw_sn_curve_check names */
  static const char knee[] =
      TINY_BRIDGE "fatigue:\n"
                  "  curves:\n"
                  "    - {id: c1, N_ref: 2e6, delta_sigma_ref_MPa: 80, m1: 3, N_knee: 5e6}\n";
  bad_yaml(knee, strlen(knee), "bad.yaml:12:68: fatigue.curves[1].N_knee: curve 'c1': N_knee without m2");
  static const char typo[] = TINY_BRIDGE "fatigue: {damage_wach: 0.5}\n";
  bad_yaml(typo, strlen(typo), "unknown key 'damage_wach', expected one of: curves, details, traffic_growth");
  static const char word[] = TINY_BRIDGE "fatigue: {gate_noise: four}\n";
  bad_yaml(word, strlen(word), "expected a number of noise levels, >= 0");
}

int main(void) {
  test_line();
  test_preset();
  test_defaults();
  test_round_trip();
  test_round_trip_escapes();
  test_dialect_keys();
  test_dialect_key_errors();
  test_sensor_kinds();
  test_parse_damage();
  test_errors();
  test_environment();
  test_fatigue();
  return check_summary();
}
