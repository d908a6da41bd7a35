/* "config show": the effective configuration written back as YAML, defaults
 * filled in, numbers in the shortest form that reads back exactly. What is written
 * comes from the loader's schema (config.c): its keys in its order, each value read
 * from the struct at the field's offset and written by its type; mappings and
 * sequences the schema marks CYAML_FLAG_FLOW on one line. What the schema cannot
 * say is in the table of exceptions below. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "config-private.h"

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
    } else if (extra && whole &&
               (cp == 0x2028 || cp == 0x2029 || cp == 0xFEFF || cp == 0xFFFE || cp == 0xFFFF)) {
      fprintf(f, "\\u%04lx", cp);
      p += extra;
    } else {
      fputc(c, f);
    }
  }
  fputc('"', f);
}

/* ---- what the schema cannot say ---- */

static bool span_has_stiffness(const void *s) { return ((const sw_cfg_span_t *)s)->has_stiffness_factor; }
static bool span_has_mass(const void *s) { return ((const sw_cfg_span_t *)s)->has_mass; }
static bool span_has_damping(const void *s) { return ((const sw_cfg_span_t *)s)->has_damping; }
static bool dialect_has_rate(const void *d) {
  return ((const sw_cfg_dialect_t *)d)->rate_hz > 0;
} /* 0: from the file */
static bool dialect_has_span(const void *d) { return ((const sw_cfg_dialect_t *)d)->span > 0; }
static bool dialect_has_stamps(const void *d) {
  return ((const sw_cfg_dialect_t *)d)->time_columns_count > 0;
}
static bool sensor_is_strain(const void *s) {
  return ((const sw_cfg_sensor_t *)s)->kind == SW_CFG_KIND_STRAIN;
}
static bool sensor_not_strain(const void *s) {
  return ((const sw_cfg_sensor_t *)s)->kind != SW_CFG_KIND_STRAIN;
}
static bool column_by_index(const void *c) { return ((const sw_cfg_column_t *)c)->index > 0; }
static bool column_bridged(const void *c) {
  return ((const sw_cfg_column_t *)c)->bridge != SW_CFG_GAUGE_BRIDGE_NONE;
}
static bool column_poisson(const void *c) {
  sw_cfg_gauge_bridge_t b = ((const sw_cfg_column_t *)c)->bridge;
  return b == SW_CFG_GAUGE_BRIDGE_HALF_POISSON || b == SW_CFG_GAUGE_BRIDGE_FULL_POISSON;
}
static bool dialect_has_time_index(const void *d) { return ((const sw_cfg_dialect_t *)d)->time_index > 0; }
static bool dialect_is_matlab(const void *d) {
  return ((const sw_cfg_dialect_t *)d)->format == SW_CFG_FORMAT_MATLAB;
}
static bool dialect_is_csv(const void *d) { return !dialect_is_matlab(d); }
static bool car_has_suspension(const void *c) { return ((const sw_cfg_car_t *)c)->suspension != NULL; }
/* a fatigue detail has either a gauge or a position (x_m, z_m: NAN with a gauge) */
static bool detail_by_position(const void *d) { return ((const sw_cfg_fatigue_detail_t *)d)->gauge == NULL; }

/* By field path: keys joined by '.', "[]" for an entry of a sequence. */
typedef struct exception {
  const char *path;
  const char *comment;              /* "# ..." after the key (and a scalar's value) */
  bool (*written)(const void *obj); /* NULL: always; else only when true of the mapping holding the key */
  bool break_before;                /* in a flow mapping: the line is broken before this key */
} exception_t;

static const exception_t exceptions[] = {
    {"bridge.joint_gap_m", "gap between neighbouring girders, m", NULL, false},
    {"bridge.section.plates", "width_m horizontal, thickness_m vertical, z_m centroid above soffit", NULL,
     false},
    /* a span's values that override the section's are written only where the file gave them */
    {"bridge.spans[].stiffness_factor", NULL, span_has_stiffness, false},
    {"bridge.spans[].mass_kg_m", NULL, span_has_mass, false},
    {"bridge.spans[].damping_ratio", NULL, span_has_damping, false},
    {"sensors", "x_m from the fixed bearing; fibre: bottom or height above soffit, m", NULL, false},
    {"damage", "bottom-flange modulus reduced by alpha over length_m centred at x_m", NULL, false},
    {"simulation.step_s", "0: a quarter of the sample interval", NULL, false},
    {"trains[].suspensions[].k1_N_m", NULL, NULL, true},
    /* a car's mass and seats go with its suspension (the passenger model) */
    {"trains[].cars[].curb_kg", NULL, car_has_suspension, false},
    {"trains[].cars[].seats", NULL, car_has_suspension, false},
    {"dialects[].rate_hz", NULL, dialect_has_rate, false},
    {"dialects[].span", NULL, dialect_has_span, false},
    /* the time-stamp keys go with time_columns, and are refused without them */
    {"dialects[].time_format", NULL, dialect_has_stamps, false},
    {"dialects[].time_zone", NULL, dialect_has_stamps, false},
    {"dialects[].time_tolerance", NULL, dialect_has_stamps, false},
    /* columns by position, the bridge's numbers with a bridge; a MATLAB dialect has none of the CSV keys */
    {"dialects[].columns[].index", NULL, column_by_index, false},
    {"dialects[].columns[].bridge", NULL, column_bridged, false},
    {"dialects[].columns[].gauge_factor", NULL, column_bridged, false},
    {"dialects[].columns[].poisson", NULL, column_poisson, false},
    {"dialects[].columns[].linearised", NULL, column_bridged, false},
    {"dialects[].columns[].invert", NULL, column_bridged, false},
    {"dialects[].time_index", NULL, dialect_has_time_index, false},
    {"dialects[].format", NULL, dialect_is_matlab, false},
    {"dialects[].delimiter", NULL, dialect_is_csv, false},
    {"dialects[].decimal", NULL, dialect_is_csv, false},
    {"dialects[].header_lines", NULL, dialect_is_csv, false},
    {"dialects[].comment_prefix", NULL, dialect_is_csv, false},
    {"dialects[].time_column", NULL, dialect_is_csv, false},
    {"dialects[].sidecar", NULL, dialect_is_csv, false},
    {"dialects[].keys", NULL, dialect_is_csv, false},
    /* a strain gauge's gauge length is refused on other kinds; strain, the default, is not written */
    {"sensors[].gauge_m", NULL, sensor_is_strain, false},
    {"sensors[].kind", NULL, sensor_not_strain, false},
    {"fatigue.curves", "S-N curves beside assets/codes/fatigue-sn.yaml's", NULL, false},
    {"fatigue.details", "gauge on the detail, or x_m from the fixed bearing and z_m above soffit, m", NULL,
     false},
    {"fatigue.details[].x_m", NULL, detail_by_position, false},
    {"fatigue.details[].z_m", NULL, detail_by_position, false},
};

static const exception_t *exception_at(const char *path) {
  for (size_t i = 0; i < sizeof exceptions / sizeof exceptions[0]; i++)
    if (strcmp(exceptions[i].path, path) == 0) return &exceptions[i];
  return NULL;
}

/* ---- the walk of the schema ---- */

typedef struct writer {
  FILE *f;
  char path[256];
} writer_t;

/* Appends ".key" (or "[]" for key NULL) to the path; returns the old length to cut back to. */
static size_t path_push(writer_t *w, const char *key) {
  size_t n = strlen(w->path);
  snprintf(w->path + n, sizeof w->path - n, "%s%s", key && n ? "." : "", key ? key : "[]");
  return n;
}

static void indent(FILE *f, unsigned n) { fprintf(f, "%*s", (int)n, ""); }

static unsigned long long read_uint(const void *p, uint32_t size) {
  switch (size) {
  case 1: return *(const uint8_t *)p;
  case 2: return *(const uint16_t *)p;
  case 4: return *(const uint32_t *)p;
  default: return *(const uint64_t *)p;
  }
}

static long long read_int(const void *p, uint32_t size) {
  switch (size) {
  case 1: return *(const int8_t *)p;
  case 2: return *(const int16_t *)p;
  case 4: return *(const int32_t *)p;
  default: return *(const int64_t *)p;
  }
}

/* A scalar of schema v at p (for a string: the characters). */
static void write_scalar(FILE *f, const cyaml_schema_value_t *v, const void *p) {
  char b[32];
  switch (v->type) {
  case CYAML_FLOAT:
    sw_format_double(b, sizeof b,
                     v->data_size == sizeof(float) ? (double)*(const float *)p : *(const double *)p);
    fputs(b, f);
    break;
  case CYAML_UINT: fprintf(f, "%llu", read_uint(p, v->data_size)); break;
  case CYAML_INT: fprintf(f, "%lld", read_int(p, v->data_size)); break;
  case CYAML_BOOL: fputs(read_uint(p, v->data_size) ? "true" : "false", f); break;
  case CYAML_ENUM:
    fputs(config_enum_name(v->enumeration.strings, v->enumeration.count, (int)read_int(p, v->data_size)), f);
    break;
  case CYAML_STRING: qstr(f, p); break;
  default: break; /* the configuration's schema has no other scalars */
  }
}

static bool is_scalar(const cyaml_schema_value_t *v) {
  return v->type != CYAML_MAPPING && v->type != CYAML_SEQUENCE;
}

/* A field's data in the mapping at obj: NULL for a pointer that is not set. */
static const void *field_data(const cyaml_schema_field_t *fd, const void *obj) {
  const char *p = (const char *)obj + fd->data_offset;
  return fd->value.flags & CYAML_FLAG_POINTER ? *(const void *const *)p : p;
}

/* Whether a field of the mapping at obj is written: set, not empty (unless its
 * sequence may be empty: "[]"), and not left out by an exception. */
static bool field_written(const cyaml_schema_field_t *fd, const void *obj, const exception_t *x,
                          size_t *count) {
  *count = 0;
  if (x && x->written && !x->written(obj)) return false;
  const void *data = field_data(fd, obj);
  if (fd->value.type == CYAML_SEQUENCE) {
    *count = (size_t)read_uint((const char *)obj + fd->count_offset, fd->count_size);
    return *count > 0 || fd->value.sequence.min == 0;
  }
  return data != NULL;
}

static void write_flow_value(writer_t *w, const cyaml_schema_value_t *v, const void *data, size_t count,
                             unsigned col);

/* {key: value, ...}: the mapping of fields at obj; col is the column of the '{'. */
static void write_flow_mapping(writer_t *w, const cyaml_schema_field_t *fields, const void *obj,
                               unsigned col) {
  fputc('{', w->f);
  bool first = true;
  for (const cyaml_schema_field_t *fd = fields; fd->key; fd++) {
    size_t old = path_push(w, fd->key), count;
    const exception_t *x = exception_at(w->path);
    if (field_written(fd, obj, x, &count)) {
      if (!first) fputs(x && x->break_before ? ",\n" : ", ", w->f);
      if (!first && x && x->break_before) indent(w->f, col + 1);
      fprintf(w->f, "%s: ", fd->key);
      write_flow_value(w, &fd->value, field_data(fd, obj), count, col);
      first = false;
    }
    w->path[old] = '\0';
  }
  fputc('}', w->f);
}

/* A value in flow style: a scalar, {...} or [...]. */
static void write_flow_value(writer_t *w, const cyaml_schema_value_t *v, const void *data, size_t count,
                             unsigned col) {
  if (v->type == CYAML_MAPPING) {
    write_flow_mapping(w, v->mapping.fields, data, col);
  } else if (v->type == CYAML_SEQUENCE) {
    const cyaml_schema_value_t *e = v->sequence.entry;
    size_t old = path_push(w, NULL);
    fputc('[', w->f);
    for (size_t i = 0; i < count; i++) {
      if (i) fputs(", ", w->f);
      /* entries held by pointer (strings) are an array of pointers */
      const void *item = e->flags & CYAML_FLAG_POINTER ? ((const void *const *)data)[i]
                                                       : (const char *)data + i * e->data_size;
      write_flow_value(w, e, item, 0, col);
    }
    fputc(']', w->f);
    w->path[old] = '\0';
  } else {
    write_scalar(w->f, v, data);
  }
}

static void write_block_mapping(writer_t *w, const cyaml_schema_field_t *fields, const void *obj,
                                unsigned ind, bool entry);

/* The entries of a block sequence under a key at column ind. */
static void write_block_sequence(writer_t *w, const cyaml_schema_value_t *v, const void *data, size_t count,
                                 unsigned ind) {
  const cyaml_schema_value_t *e = v->sequence.entry;
  size_t old = path_push(w, NULL);
  for (size_t i = 0; i < count; i++) {
    const void *item = (const char *)data + i * e->data_size;
    if (e->type == CYAML_MAPPING && !(e->flags & CYAML_FLAG_FLOW)) {
      write_block_mapping(w, e->mapping.fields, item, ind + 4, true);
      continue;
    }
    indent(w->f, ind + 2);
    fputs("- ", w->f);
    write_flow_value(w, e, item, 0, ind + 4);
    fputc('\n', w->f);
  }
  w->path[old] = '\0';
}

/* The fields of the mapping at obj, one a line at column ind; entry: the mapping is
 * an entry of a block sequence, its first line begins "- " two columns before. */
static void write_block_mapping(writer_t *w, const cyaml_schema_field_t *fields, const void *obj,
                                unsigned ind, bool entry) {
  for (const cyaml_schema_field_t *fd = fields; fd->key; fd++) {
    size_t old = path_push(w, fd->key), count;
    const exception_t *x = exception_at(w->path);
    if (field_written(fd, obj, x, &count)) {
      const cyaml_schema_value_t *v = &fd->value;
      const void *data = field_data(fd, obj);
      indent(w->f, entry ? ind - 2 : ind);
      fprintf(w->f, "%s%s:", entry ? "- " : "", fd->key);
      entry = false;
      bool block =
          !is_scalar(v) && !(v->flags & CYAML_FLAG_FLOW) && !(v->type == CYAML_SEQUENCE && count == 0);
      if (!block) {
        fputc(' ', w->f);
        write_flow_value(w, v, data, count, ind + (unsigned)strlen(fd->key) + 2);
      }
      if (x && x->comment && (block || is_scalar(v))) fprintf(w->f, "  # %s", x->comment);
      fputc('\n', w->f);
      if (block && v->type == CYAML_MAPPING) write_block_mapping(w, v->mapping.fields, data, ind + 2, false);
      if (block && v->type == CYAML_SEQUENCE) write_block_sequence(w, v, data, count, ind);
    }
    w->path[old] = '\0';
  }
}

void sw_config_write(const sw_config_t *cfg, FILE *f) {
  fprintf(f, "# strainwatch configuration (effective values, defaults filled in)\n");
  fprintf(f, "# from: %s\n", cfg->source ? cfg->source : "(memory)");
  writer_t w = {f, ""};
  write_block_mapping(&w, config_top_fields, cfg, 0, false);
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
    if (n >= sizeof item) return sw_fail(ctx, SW_EUSAGE, "--damage '%s': item too long", spec);
    memcpy(item, p, n);
    item[n] = '\0';
    char *eq = strchr(item, '=');
    if (!eq)
      return sw_fail(ctx, SW_EUSAGE,
                     "--damage '%s': '%s' is not key=value, expected span=S,x=X,length=L,alpha=A", spec,
                     item);
    *eq = '\0';
    int k = 0;
    while (k < 4 && strcmp(item, keys[k]) != 0)
      k++;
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
