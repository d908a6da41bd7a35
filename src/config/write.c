/* "config show": the effective configuration written back as YAML, defaults
 * filled in, numbers in the shortest form that reads back exactly. */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "config-private.h"

static const char *num(char *buf, double x) {
  sw_format_double(buf, 32, x);
  return buf;
}

/* Strings are written double-quoted with YAML escapes, so any value reads back: the
 * characters YAML 1.1 does not allow in a file (C0 and C1 controls, DEL, U+FFFE,
 * U+FFFF) and those it reads as line breaks, which a quoted scalar folds (U+0085,
 * U+2028, U+2029), are escaped. Strings are UTF-8 as libyaml checked them. */
static void qstr(FILE *f, const char *s) {
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    unsigned char c = *p;
    int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0, k = 1;
    unsigned long cp = extra ? c & (0x3Fu >> extra) : c;
    for (; k <= extra && p[k]; k++)
      cp = cp << 6 | (p[k] & 0x3Fu);
    bool whole = k == extra + 1;
    if (c == '"' || c == '\\') {
      fprintf(f, "\\%c", c);
    } else if (c < 0x20 || c == 0x7F) {
      fprintf(f, "\\x%02x", c);
    } else if (extra && whole && cp >= 0x80 && cp <= 0x9F) {
      fprintf(f, "\\x%02lx", cp);
      p += extra;
    } else if (extra && whole && (cp == 0x2028 || cp == 0x2029 || cp == 0xFEFF || cp == 0xFFFE || cp == 0xFFFF)) {
      fprintf(f, "\\u%04lx", cp);
      p += extra;
    } else {
      fputc(c, f);
    }
  }
  fputc('"', f);
}

static void shares(FILE *f, const char *key, const sw_cfg_train_share_t *s, unsigned n) {
  char b[32];
  fprintf(f, "  %s:\n", key);
  for (unsigned i = 0; i < n; i++) {
    fprintf(f, "    - {name: ");
    qstr(f, s[i].name);
    fprintf(f, ", share: %s}\n", num(b, s[i].share));
  }
}

void sw_config_write(const sw_config_t *cfg, FILE *f) {
  char b1[32], b2[32], b3[32], b4[32];
  const sw_cfg_bridge_t *br = &cfg->bridge;
  const sw_cfg_section_t *sec = &br->section;
  fprintf(f, "# strainwatch configuration (effective values, defaults filled in)\n");
  fprintf(f, "# from: %s\n", cfg->source ? cfg->source : "(memory)");
  fprintf(f, "bridge:\n  name: ");
  qstr(f, br->name);
  fprintf(f, "\n  joint_gap_m: %s  # gap between neighbouring girders, m\n", num(b1, br->joint_gap_m));
  fprintf(f, "  section:\n    plates:  # width_m horizontal, thickness_m vertical, z_m centroid above soffit\n");
  for (unsigned i = 0; i < sec->plates_count; i++) {
    const sw_cfg_plate_t *p = &sec->plates[i];
    fprintf(f, "      - {name: ");
    qstr(f, p->name);
    fprintf(f, ", role: %s, width_m: %s, thickness_m: %s, z_m: %s, E_Pa: %s}\n",
            sw_cfg_enum_name(sw_cfg_role_sv, SW_NSV(sw_cfg_role_sv), (int)p->role), num(b1, p->width_m),
            num(b2, p->thickness_m), num(b3, p->z_m), num(b4, p->E_Pa));
  }
  fprintf(f, "    mass_kg_m: %s\n", num(b1, sec->mass_kg_m));
  fprintf(f, "    damping_ratio: %s\n", num(b1, sec->damping_ratio));
  fprintf(f, "    stiffness_factor: %s\n", num(b1, sec->stiffness_factor));
  fprintf(f, "  spans:\n");
  for (unsigned i = 0; i < br->spans_count; i++) {
    const sw_cfg_span_t *s = &br->spans[i];
    fprintf(f, "    - length_m: %s\n      span_m: %s\n      bearings: {start: %s, end: %s}\n",
            num(b1, s->length_m), num(b2, s->span_m),
            sw_cfg_enum_name(sw_cfg_bearing_sv, 2, (int)s->bearings.start),
            sw_cfg_enum_name(sw_cfg_bearing_sv, 2, (int)s->bearings.end));
    if (s->has_stiffness_factor) fprintf(f, "      stiffness_factor: %s\n", num(b1, s->stiffness_factor));
    if (s->has_mass) fprintf(f, "      mass_kg_m: %s\n", num(b1, s->mass_kg_m));
    if (s->has_damping) fprintf(f, "      damping_ratio: %s\n", num(b1, s->damping_ratio));
  }
  if (cfg->sensors_count) {
    fprintf(f, "sensors:  # x_m from the fixed bearing; fibre: bottom or height above soffit, m\n");
    for (unsigned i = 0; i < cfg->sensors_count; i++) {
      const sw_cfg_sensor_t *s = &cfg->sensors[i];
      fprintf(f, "  - {id: ");
      qstr(f, s->id);
      fprintf(f, ", span: %u, x_m: %s, fibre: ", s->span, num(b1, s->x_m));
      qstr(f, s->fibre);
      fprintf(f, ", gauge_m: %s}\n", num(b2, s->gauge_m));
    }
  } else {
    fprintf(f, "sensors: []\n");
  }
  if (cfg->damage_count) {
    fprintf(f, "damage:  # bottom-flange modulus reduced by alpha over length_m centred at x_m\n");
    for (unsigned i = 0; i < cfg->damage_count; i++) {
      const sw_cfg_damage_t *d = &cfg->damage[i];
      fprintf(f, "  - {span: %u, x_m: %s, length_m: %s, alpha: %s}\n", d->span, num(b1, d->x_m),
              num(b2, d->length_m), num(b3, d->alpha));
    }
  } else {
    fprintf(f, "damage: []\n");
  }
  fprintf(f, "mesh:\n  max_element_m: %s\n  modes: %u\n", num(b1, cfg->mesh.max_element_m), cfg->mesh.modes);
  const sw_cfg_traffic_t *t = &cfg->traffic;
  fprintf(f, "traffic:\n");
  shares(f, "trains", t->trains, t->trains_count);
  fprintf(f, "  speed_min_mps: %s\n  speed_max_mps: %s\n", num(b1, t->speed_min_mps), num(b2, t->speed_max_mps));
  shares(f, "loads", t->loads, t->loads_count);
  fprintf(f, "track:\n  model: %s\n  contact: %s\n",
          sw_cfg_enum_name(sw_cfg_track_sv, SW_NSV(sw_cfg_track_sv), (int)cfg->track.model),
          sw_cfg_enum_name(sw_cfg_contact_sv, SW_NSV(sw_cfg_contact_sv), (int)cfg->track.contact));
  fprintf(f, "irregularity:\n  spectrum: %s\n  min_wavelength_m: %s\n  max_wavelength_m: %s\n",
          sw_cfg_enum_name(sw_cfg_spectrum_sv, SW_NSV(sw_cfg_spectrum_sv), (int)cfg->irregularity.spectrum),
          num(b1, cfg->irregularity.min_wavelength_m), num(b2, cfg->irregularity.max_wavelength_m));
  const sw_cfg_records_t *r = &cfg->records;
  fprintf(f, "records:\n  rate_hz: %s\n  window_s: %s\n  trigger_distance_m: %s\n  noise_ue: %s\n",
          num(b1, r->rate_hz), num(b2, r->window_s), num(b3, r->trigger_distance_m), num(b4, r->noise_ue));
  fprintf(f, "  drift_ue: %s\n  offset_ue: %s\n  dialect: ", num(b1, r->drift_ue), num(b2, r->offset_ue));
  qstr(f, r->dialect);
  fprintf(f, "\nsimulation:\n  step_s: %s  # 0: a quarter of the sample interval\n  approach_m: %s\n  modes_max_hz: %s\n",
          num(b1, cfg->simulation.step_s), num(b2, cfg->simulation.approach_m), num(b3, cfg->simulation.modes_max_hz));
  if (cfg->trains_count) {
    fprintf(f, "trains:\n");
    for (unsigned i = 0; i < cfg->trains_count; i++) {
      const sw_cfg_train_t *tn = &cfg->trains[i];
      fprintf(f, "  - name: ");
      qstr(f, tn->name);
      if (tn->source) {
        fprintf(f, "\n    source: ");
        qstr(f, tn->source);
      }
      fprintf(f, "\n    passenger_kg: %s\n", num(b1, tn->passenger_kg));
      fprintf(f, "    load_factors: {empty: %s, partial: %s, normal: %s, full: %s}\n", num(b1, tn->load_factors.empty),
              num(b2, tn->load_factors.partial), num(b3, tn->load_factors.normal), num(b4, tn->load_factors.full));
      if (tn->suspensions_count) fprintf(f, "    suspensions:\n");
      for (unsigned k = 0; k < tn->suspensions_count; k++) {
        const sw_cfg_suspension_t *su = &tn->suspensions[k];
        fprintf(f, "      - {name: ");
        qstr(f, su->name);
        fprintf(f, ", wheelset_kg: %s, bogie_kg: %s, bogie_pitch_kgm2: %s,", num(b1, su->wheelset_kg),
                num(b2, su->bogie_kg), num(b3, su->bogie_pitch_kgm2));
        fprintf(f, " body_pitch_radius_m: %s,\n         k1_N_m: %s,", num(b1, su->body_pitch_radius_m),
                num(b2, su->k1_N_m));
        fprintf(f, " c1_Ns_m: %s, k2_N_m: %s,", num(b1, su->c1_Ns_m), num(b2, su->k2_N_m));
        fprintf(f, " c2_Ns_m: %s}\n", num(b1, su->c2_Ns_m));
      }
      fprintf(f, "    cars:\n");
      for (unsigned c = 0; c < tn->cars_count; c++) {
        const sw_cfg_car_t *car = &tn->cars[c];
        fprintf(f, "      - {");
        if (car->name) {
          fprintf(f, "name: ");
          qstr(f, car->name);
          fprintf(f, ", ");
        }
        fprintf(f, "length_m: %s, axles_m: [", num(b1, car->length_m));
        for (unsigned a = 0; a < car->axles_m_count; a++) fprintf(f, "%s%s", a ? ", " : "", num(b1, car->axles_m[a]));
        fprintf(f, "]");
        if (car->suspension) {
          fprintf(f, ", curb_kg: %s, seats: %u, suspension: ", num(b1, car->curb_kg), car->seats);
          qstr(f, car->suspension);
        }
        if (car->axle_loads_N) {
          fprintf(f, ", axle_loads_N: [");
          for (unsigned a = 0; a < car->axle_loads_N_count; a++)
            fprintf(f, "%s%s", a ? ", " : "", num(b1, car->axle_loads_N[a]));
          fprintf(f, "]");
        }
        fprintf(f, "}\n");
      }
    }
  }
  if (cfg->dialects_count) {
    static const char *const units[] = {"microstrain", "strain", "nanostrain"};
    fprintf(f, "dialects:\n");
    for (unsigned i = 0; i < cfg->dialects_count; i++) {
      const sw_cfg_dialect_t *d = &cfg->dialects[i];
      fprintf(f, "  - name: ");
      qstr(f, d->name);
      fprintf(f, "\n    files: ");
      qstr(f, d->files);
      fprintf(f, "\n    delimiter: ");
      qstr(f, d->delimiter);
      fprintf(f, "\n    decimal: ");
      qstr(f, d->decimal);
      fprintf(f, "\n    header_lines: %u\n    comment_prefix: ", d->header_lines);
      qstr(f, d->comment_prefix);
      fprintf(f, "\n    unit_in_names: %s\n    unit: %s\n    time_column: ", d->unit_in_names ? "true" : "false",
              units[d->unit]);
      qstr(f, d->time_column);
      fputc('\n', f);
      if (d->rate_hz > 0) fprintf(f, "    rate_hz: %s\n", num(b1, d->rate_hz)); /* 0: from the file */
      if (d->span > 0) fprintf(f, "    span: %u\n", d->span);
      fprintf(f, "    bridge: ");
      qstr(f, d->bridge);
      fprintf(f, "\n    sidecar: ");
      qstr(f, d->sidecar);
      fprintf(f, "\n    keys:\n");
      const char *kn[] = {"start_utc", "passage", "train", "speed_mps", "span", "rate_hz", "bridge"};
      const char *kv[] = {d->keys.start_utc, d->keys.passage, d->keys.train, d->keys.speed_mps,
                          d->keys.span,      d->keys.rate_hz, d->keys.bridge};
      for (int k = 0; k < 7; k++) {
        fprintf(f, "      %s: ", kn[k]);
        qstr(f, kv[k]);
        fputc('\n', f);
      }
      if (d->columns_count) fprintf(f, "    columns:\n");
      for (unsigned c = 0; c < d->columns_count; c++) {
        fprintf(f, "      - {column: ");
        qstr(f, d->columns[c].column);
        fprintf(f, ", sensor: ");
        qstr(f, d->columns[c].sensor);
        fprintf(f, "}\n");
      }
    }
  }
  const sw_cfg_assessment_t *as = &cfg->assessment;
  const sw_cfg_calibration_t *ca = &as->calibration;
  fprintf(f, "assessment:\n  period: %s\n",
          sw_cfg_enum_name(sw_cfg_period_sv, SW_NSV(sw_cfg_period_sv), (int)as->period));
  fprintf(f, "  alert_alpha_pct: %s\n  watch_alpha_pct: %s\n  watch_on_f1_drop: %s\n", num(b1, as->alert_alpha_pct),
          num(b2, as->watch_alpha_pct), as->watch_on_f1_drop ? "true" : "false");
  if (as->baseline) {
    fprintf(f, "  baseline: ");
    qstr(f, as->baseline);
    fprintf(f, "\n");
  }
  fprintf(f, "  calibration:\n    alpha_min_pct: %s\n    alpha_max_pct: %s\n", num(b1, ca->alpha_min_pct),
          num(b2, ca->alpha_max_pct));
  fprintf(f, "    alpha_step_pct: %s\n    zone_length_m: %s\n    fit_degree: %u\n    model_sigma_pct: %s\n",
          num(b1, ca->alpha_step_pct), num(b2, ca->zone_length_m), ca->fit_degree, num(b3, ca->model_sigma_pct));
}

sw_status_t sw_config_parse_damage(sw_ctx_t *ctx, const sw_config_t *cfg, const char *spec,
                                   sw_cfg_damage_t *out) {
  memset(out, 0, sizeof *out);
  int seen[4] = {0, 0, 0, 0};
  static const char *const keys[4] = {"span", "x", "length", "alpha"};
  const char *p = spec;
  while (*p) {
    size_t n = strcspn(p, ",");
    char item[128];
    if (n >= sizeof item)
      return sw_fail(ctx, SW_EUSAGE, "--damage '%s': item too long", spec);
    memcpy(item, p, n);
    item[n] = '\0';
    char *eq = strchr(item, '=');
    if (!eq)
      return sw_fail(ctx, SW_EUSAGE, "--damage '%s': '%s' is not key=value, expected span=S,x=X,length=L,alpha=A",
                     spec, item);
    *eq = '\0';
    int k = 0;
    while (k < 4 && strcmp(item, keys[k]) != 0) k++;
    if (k == 4)
      return sw_fail(ctx, SW_EUSAGE, "--damage '%s': unknown key '%s', expected span, x, length, alpha", spec,
                     item);
    if (seen[k])
      return sw_fail(ctx, SW_EUSAGE, "--damage '%s': %s= given twice, expected each key once", spec, item);
    char *end = NULL;
    double val = strtod(eq + 1, &end);
    if (end == eq + 1 || *end || !isfinite(val))
      return sw_fail(ctx, SW_EUSAGE, "--damage '%s': %s='%s' is not a number", spec, item, eq + 1);
    seen[k] = 1;
    if (k == 0) {
      if (val < 1 || val > cfg->bridge.spans_count || val != floor(val))
        return sw_fail(ctx, SW_EUSAGE, "--damage '%s': span=%g, expected a span from 1 to %u", spec, val,
                       cfg->bridge.spans_count);
      out->span = (unsigned)val;
    } else if (k == 1) {
      out->x_m = val;
    } else if (k == 2) {
      out->length_m = val;
    } else {
      out->alpha = val;
    }
    p += n;
    if (*p == ',') p++;
  }
  for (int k = 0; k < 4; k++)
    if (!seen[k])
      return sw_fail(ctx, SW_EUSAGE, "--damage '%s': missing %s=, expected span=S,x=X,length=L,alpha=A", spec,
                     keys[k]);
  if (!(out->length_m > 0))
    return sw_fail(ctx, SW_EUSAGE, "--damage '%s': length=%g, expected > 0 m", spec, out->length_m);
  if (out->alpha < 0 || out->alpha > 0.95)
    return sw_fail(ctx, SW_EUSAGE, "--damage '%s': alpha=%g, expected a reduction in [0, 0.95]", spec,
                   out->alpha);
  double L = cfg->bridge.spans[out->span - 1].span_m;
  if (out->x_m - out->length_m / 2 < 0 || out->x_m + out->length_m / 2 > L)
    return sw_fail(ctx, SW_EUSAGE, "--damage '%s': zone [%g, %g] m lies outside span %u (0 to %g m)", spec,
                   out->x_m - out->length_m / 2, out->x_m + out->length_m / 2, out->span, L);
  return SW_OK;
}
