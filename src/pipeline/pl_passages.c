/* passages: the archived passages of a period (or of every period) as a table or as
 * JSON, read through sw_archive_get_passages, so nobody needs sqlite3 to see them. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pipeline-private.h"

enum {
  COL_START,
  COL_PASSAGE,
  COL_SPAN,
  COL_TRAIN,
  COL_SPEED,
  COL_DIR,
  COL_AXLES,
  COL_VEH,
  COL_MASS,
  COL_FLAGS,
  N_COLS
};
#define CELL_MAX 160
#define FLAGS_MAX 512

typedef struct row {
  char cell[N_COLS - 1][CELL_MAX];
  char flags[FLAGS_MAX];
} row_t;

/* one train's line of the summary */
typedef struct train_sum {
  char name[SW_ID_MAX];
  size_t count, weighed;
  double mass_kg;
} train_sum_t;

void sw_passages_options_init(sw_passages_options_t *o) { memset(o, 0, sizeof *o); }

/* The width a UTF-8 string takes in a terminal: its code points (every character the
 * table prints, ± and —, is one column wide). */
static size_t text_width(const char *s) {
  size_t w = 0;
  for (; *s; s++)
    if (((unsigned char)*s & 0xC0) != 0x80) w++;
  return w;
}

static const char *direction_word(int direction) {
  return direction > 0 ? "up" : direction < 0 ? "down" : NULL;
}

static void append_flag(char *buf, size_t n, const char *flag) {
  size_t k = strlen(buf);
  if (k + 1 < n) snprintf(buf + k, n - k, "%s%s", k ? "," : "", flag);
}

/* A bogie carrying this much more than the others of its vehicle is flagged, without a
 * configuration (its weighing.heavy_bogie_pct's default). */
#define PASSAGES_HEAVY_BOGIE 0.07

/* The passage's flags (README, "passages"): train-disagrees, faulty:ID for every
 * faulty gauge, weak-free-vibration, heavy-bogie:V.B+X% for every bogie B of vehicle V
 * (1-based) carrying X % more than the others of its vehicle (sw_weigh_flags); ""
 * when none. */
static void passage_flags(const sw_passage_features_t *f, double heavy, char *buf, size_t n) {
  buf[0] = '\0';
  if (f->train_disagrees) append_flag(buf, n, "train-disagrees");
  for (size_t i = 0; i < f->n_sensors; i++) {
    if (!f->sensor[i].faulty) continue;
    char w[SW_ID_MAX + 8];
    snprintf(w, sizeof w, "faulty:%s", f->sensor[i].id);
    append_flag(buf, n, w);
  }
  if (f->free_weak) append_flag(buf, n, "weak-free-vibration");
  sw_weigh_flag_t wf[8];
  size_t nw = sw_weigh_flags(f, heavy, wf, 8);
  for (size_t k = 0; k < nw && k < 8; k++) {
    char w[48];
    snprintf(w, sizeof w, "heavy-bogie:%u.%u+%.0f%%", wf[k].vehicle + 1, wf[k].bogie_in_vehicle + 1,
             100 * wf[k].excess);
    append_flag(buf, n, w);
  }
}

static void value_u(char *buf, size_t n, double v, double u, int digits) {
  if (!isfinite(v))
    snprintf(buf, n, "—");
  else if (isfinite(u))
    snprintf(buf, n, "%.*f ± %.*f", digits, v, digits, u);
  else
    snprintf(buf, n, "%.*f", digits, v);
}

static void fill_row(const sw_passage_features_t *f, double heavy, row_t *r) {
  snprintf(r->cell[COL_START], CELL_MAX, "%s", f->start_utc);
  snprintf(r->cell[COL_PASSAGE], CELL_MAX, "%s", f->passage);
  snprintf(r->cell[COL_SPAN], CELL_MAX, "%u", f->span);
  if (!f->train[0])
    snprintf(r->cell[COL_TRAIN], CELL_MAX, "—");
  else if (f->train_disagrees && f->declared_train[0])
    snprintf(r->cell[COL_TRAIN], CELL_MAX, "%s [%s]", f->train, f->declared_train);
  else
    snprintf(r->cell[COL_TRAIN], CELL_MAX, "%s", f->train);
  value_u(r->cell[COL_SPEED], CELL_MAX, f->speed_mps, f->speed_u_mps, 2);
  const char *d = direction_word(f->direction);
  snprintf(r->cell[COL_DIR], CELL_MAX, "%s", d ? d : "—");
  snprintf(r->cell[COL_AXLES], CELL_MAX, "%u", f->n_axles);
  snprintf(r->cell[COL_VEH], CELL_MAX, "%u", f->n_vehicles);
  value_u(r->cell[COL_MASS], CELL_MAX, f->train_mass_kg / 1000.0, f->train_mass_u_kg / 1000.0, 1);
  passage_flags(f, heavy, r->flags, sizeof r->flags);
}

static const char *cell_of(const row_t *r, int c) { return c == COL_FLAGS ? r->flags : r->cell[c]; }

static void put_cell(FILE *out, const char *s, size_t width, bool right, bool last) {
  size_t pad = width > text_width(s) ? width - text_width(s) : 0;
  if (right) fprintf(out, "%*s", (int)pad, "");
  fputs(s, out);
  if (!right && !last) fprintf(out, "%*s", (int)pad, "");
  if (!last) fputs("  ", out);
}

/* The header, one aligned line per row (numbers right-aligned), flags last. */
static void print_rows(FILE *out, const row_t *rows, size_t n) {
  static const char *const head[N_COLS] = {"start (UTC)", "passage", "span", "train",  "speed m/s",
                                           "dir",         "axles",   "veh",  "mass t", "flags"};
  static const bool right[N_COLS] = {false, false, true, false, true, false, true, true, true, false};
  size_t width[N_COLS];
  for (int c = 0; c < N_COLS; c++) {
    width[c] = text_width(head[c]);
    for (size_t i = 0; i < n; i++) {
      size_t w = text_width(cell_of(&rows[i], c));
      if (w > width[c]) width[c] = w;
    }
  }
  for (int c = 0; c < N_COLS; c++)
    put_cell(out, head[c], width[c], right[c], c == N_COLS - 1);
  fputc('\n', out);
  for (size_t i = 0; i < n; i++) {
    for (int c = 0; c < N_COLS; c++)
      put_cell(out, cell_of(&rows[i], c), width[c], right[c], c == N_COLS - 1);
    fputc('\n', out);
  }
}

static int train_sum_cmp(const void *a, const void *b) {
  return strcmp(((const train_sum_t *)a)->name, ((const train_sum_t *)b)->name);
}

/* "N passages; trains: A 3, B 1; mean train mass: A 512.3 t (3 weighed), B —" */
static sw_status_t print_summary(sw_ctx_t *ctx, FILE *out, sw_passage_features_t *const *p, size_t n) {
  train_sum_t *t = n ? sw_calloc(ctx, n, sizeof *t) : NULL;
  if (n && !t) return SW_ENOMEM;
  size_t nt = 0;
  for (size_t i = 0; i < n; i++) {
    const char *name = p[i]->train[0] ? p[i]->train : "unidentified";
    size_t k = 0;
    while (k < nt && strcmp(t[k].name, name) != 0)
      k++;
    if (k == nt) snprintf(t[nt++].name, sizeof t[0].name, "%s", name);
    t[k].count++;
    if (isfinite(p[i]->train_mass_kg)) t[k].weighed++, t[k].mass_kg += p[i]->train_mass_kg;
  }
  if (nt) qsort(t, nt, sizeof *t, train_sum_cmp);
  fprintf(out, "%zu passage%s", n, n == 1 ? "" : "s");
  for (size_t k = 0; k < nt; k++)
    fprintf(out, "%s%s %zu", k ? ", " : "; trains: ", t[k].name, t[k].count);
  for (size_t k = 0; k < nt; k++) {
    fprintf(out, "%s%s ", k ? ", " : "; mean train mass: ", t[k].name);
    if (t[k].weighed)
      fprintf(out, "%.1f t (%zu weighed)", t[k].mass_kg / (double)t[k].weighed / 1000.0, t[k].weighed);
    else
      fputs("—", out);
  }
  fputc('\n', out);
  free(t);
  return SW_OK;
}

static sw_status_t print_table(sw_ctx_t *ctx, FILE *out, sw_passage_features_t *const *p, size_t n,
                               double heavy) {
  row_t *rows = n ? sw_calloc(ctx, n, sizeof *rows) : NULL;
  if (n && !rows) return SW_ENOMEM;
  for (size_t i = 0; i < n; i++)
    fill_row(p[i], heavy, &rows[i]);
  print_rows(out, rows, n);
  free(rows);
  return print_summary(ctx, out, p, n);
}

/* ---- JSON ---- */

static json_t *jnum(double x) { return isfinite(x) ? json_real(x) : json_null(); }
static json_t *jstr(const char *s) { return s && s[0] ? json_string(s) : json_null(); }

static json_t *axles_json(const sw_passage_features_t *f) {
  json_t *a = json_array();
  for (unsigned k = 0; k < f->n_axles && k < SW_MAX_AXLES; k++)
    json_array_append_new(
        a, json_pack("{s:o, s:o, s:i, s:i, s:o, s:o}", "position_m", jnum(f->axle_m[k]), "spacing_u_m",
                     jnum(f->axle_spacing_u_m[k]), "bogie", (json_int_t)f->axle_bogie[k], "vehicle",
                     (json_int_t)f->axle_vehicle[k], "load_kN", jnum(f->axle_load_N[k] / 1000.0), "load_u_kN",
                     jnum(f->axle_load_u_N[k] / 1000.0)));
  return a;
}

/* Per vehicle its mass (the sum of its axles' loads / g; null when one is not
 * weighed) and the mass's standard uncertainty (the weighing's, with the correlations
 * of its axles' loads; null in archives before schema version 7). */
static json_t *vehicles_json(const sw_passage_features_t *f) {
  json_t *a = json_array();
  for (unsigned v = 0; v < f->n_vehicles; v++) {
    unsigned axles = 0;
    for (unsigned k = 0; k < f->n_axles && k < SW_MAX_AXLES; k++)
      axles += f->axle_vehicle[k] == v;
    double u = v < SW_MAX_VEHICLES ? f->vehicle_mass_u_kg[v] : NAN;
    json_array_append_new(
        a, json_pack("{s:i, s:i, s:o, s:o}", "index", (json_int_t)v, "axles", (json_int_t)axles, "mass_t",
                     jnum(sw_features_vehicle_mass_kg(f, v) / 1000.0), "mass_u_t", jnum(u / 1000.0)));
  }
  return a;
}

static json_t *passage_json(const sw_passage_features_t *f, double heavy) {
  json_t *o = json_pack("{s:s, s:s, s:s, s:s, s:i}", "passage", f->passage, "start_utc", f->start_utc,
                        "period", f->period, "bridge", f->bridge, "span", (json_int_t)f->span);
  json_object_set_new(o, "train", jstr(f->train));
  json_object_set_new(o, "declared_train", jstr(f->declared_train));
  json_object_set_new(o, "train_disagrees", json_boolean(f->train_disagrees));
  json_object_set_new(o, "speed_mps", jnum(f->speed_mps));
  json_object_set_new(o, "speed_u_mps", jnum(f->speed_u_mps));
  json_object_set_new(o, "direction", jstr(direction_word(f->direction)));
  json_object_set_new(o, "method", jstr(f->method));
  json_object_set_new(o, "n_axles", json_integer(f->n_axles));
  json_object_set_new(o, "n_vehicles", json_integer(f->n_vehicles));
  json_object_set_new(o, "train_mass_kg", jnum(f->train_mass_kg));
  json_object_set_new(o, "train_mass_u_kg", jnum(f->train_mass_u_kg));
  json_object_set_new(o, "weigh_bogies_joined", json_integer(f->weigh_bogies_joined));
  json_object_set_new(o, "load_index", jnum(f->load_index));
  json_object_set_new(o, "f1_hz", jnum(f->f1_hz));
  json_object_set_new(o, "free_weak", json_boolean(f->free_weak));
  json_object_set_new(o, "d_max_m", jnum(f->d_max_m));
  json_object_set_new(o, "temperature_c", jnum(f->temperature_c));
  json_t *faulty = json_array();
  for (size_t i = 0; i < f->n_sensors; i++)
    if (f->sensor[i].faulty)
      json_array_append_new(faulty,
                            json_pack("{s:s, s:s}", "id", f->sensor[i].id, "fault", f->sensor[i].fault));
  json_object_set_new(o, "faulty_sensors", faulty);
  json_object_set_new(o, "n_fatigue", json_integer((json_int_t)f->n_fatigue));
  char flags[FLAGS_MAX];
  passage_flags(f, heavy, flags, sizeof flags);
  json_t *fl = json_array();
  for (char *save = NULL, *w = strtok_r(flags, ",", &save); w; w = strtok_r(NULL, ",", &save))
    json_array_append_new(fl, json_string(w));
  json_object_set_new(o, "flags", fl);
  json_object_set_new(o, "axles", axles_json(f));
  json_object_set_new(o, "vehicles", vehicles_json(f));
  return o;
}

static sw_status_t print_json(sw_ctx_t *ctx, FILE *out, sw_passage_features_t *const *p, size_t n,
                              double heavy) {
  json_t *a = json_array();
  if (!a) return sw_fail(ctx, SW_ENOMEM, "passages: out of memory");
  for (size_t i = 0; i < n; i++) {
    json_t *o = passage_json(p[i], heavy);
    if (!o || json_array_append_new(a, o) != 0) {
      json_decref(a);
      return sw_fail(ctx, SW_ENOMEM, "passages: out of memory");
    }
  }
  int rc = json_dumpf(a, out, JSON_INDENT(2) | JSON_REAL_PRECISION(15));
  json_decref(a);
  if (rc != 0 || fputc('\n', out) == EOF) return sw_fail(ctx, SW_EIO, "passages: cannot write the list");
  return SW_OK;
}

/* The note on stderr when nothing matched: which periods the archive has. */
static void note_empty(sw_ctx_t *ctx, sw_archive_t *a, const sw_passages_options_t *o) {
  sw_period_info_t *pi = NULL;
  size_t np = 0;
  char have[512] = "";
  size_t k = 0;
  if (sw_archive_list_periods(ctx, a, &pi, &np) == SW_OK)
    for (size_t i = 0; i < np && k + 40 < sizeof have; i++)
      if (!o->span || pi[i].span == o->span)
        k += (size_t)snprintf(have + k, sizeof have - k, "%s%s (span %u, %lld)", k ? ", " : "", pi[i].id,
                              pi[i].span, pi[i].passages);
  free(pi);
  char span[32] = "";
  if (o->span) snprintf(span, sizeof span, " of span %u", o->span);
  if (o->period)
    sw_log(ctx, SW_LOG_INFO, "%s: no passages%s in period %s (archived: %s)", o->archive, span, o->period,
           k ? have : sw_msg("none"));
  else
    sw_log(ctx, SW_LOG_INFO, "%s: no passages%s archived", o->archive, span);
  sw_ctx_clear(ctx);
}

sw_status_t sw_pipeline_passages(sw_ctx_t *ctx, const sw_passages_options_t *o) {
  if (!o->archive) return sw_fail(ctx, SW_EUSAGE, "passages: the archive is required");
  if (o->period) {
    long long t0, t1;
    sw_period_unit_t u;
    sw_status_t st = sw_period_parse(ctx, o->period, &t0, &t1, &u);
    if (st) return st;
  }
  sw_archive_t *a = NULL;
  sw_passage_features_t **p = NULL;
  size_t n = 0;
  /* the heavy-bogie flag's level: the configuration's when the command has one */
  double heavy = PASSAGES_HEAVY_BOGIE;
  pl_setup_t s = {0};
  sw_status_t st = SW_OK;
  if (o->config || o->config_path) {
    st = pl_setup_open(ctx, &s, o->config, o->config_path, 0);
    if (st == SW_OK) heavy = s.cfg->weighing.heavy_bogie_pct / 100;
  }
  if (st == SW_OK) st = pl_archive_open_existing(ctx, o->archive, &a);
  if (st == SW_OK) st = sw_archive_get_passages(ctx, a, o->span, o->period, &p, &n);
  if (st == SW_OK && n == 0) note_empty(ctx, a, o);
  if (st == SW_OK && o->out)
    st = o->json ? print_json(ctx, o->out, p, n, heavy) : print_table(ctx, o->out, p, n, heavy);
  if (st == SW_OK && o->out && fflush(o->out) != 0)
    st = sw_fail(ctx, SW_EIO, "passages: cannot write the list");
  sw_archive_free_passages(p, n);
  sw_archive_close(a);
  pl_setup_close(&s);
  return st;
}
