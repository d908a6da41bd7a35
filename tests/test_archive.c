/* Tests of the SQLite archive: schema creation and refusal of foreign or newer files,
 * exact round trips of passage features, idempotent ingest by content hash, queries,
 * transactions, crash safety under SIGKILL and waiting for another writer. */
#define _POSIX_C_SOURCE 200809L

#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <sqlite3.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"
#include "sw_io.h"

static char tmpdir[256];

static void path_in(char *buf, size_t n, const char *name) { snprintf(buf, n, "%s/%s", tmpdir, name); }

static void remove_archive(const char *path) {
  char p[600];
  remove(path);
  snprintf(p, sizeof p, "%s-wal", path);
  remove(p);
  snprintf(p, sizeof p, "%s-shm", path);
  remove(p);
}

static void sleep_ms(long ms) {
  struct timespec t = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, NULL);
}

static uint64_t bits(double x) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  return u;
}

static double from_bits(uint64_t u) {
  double x;
  memcpy(&x, &u, sizeof x);
  return x;
}

/* Same value to the bit, or both NaN: what a column (NaN stored as NULL) keeps. */
static int same(double a, double b) { return (isnan(a) && isnan(b)) || bits(a) == bits(b); }

static void sha_of(const char *text, char out[65]) { sw_sha256_hex(text, strlen(text), out); }

/* A passage with every field set to something distinctive, including -0.0, a
 * subnormal, infinities, NaNs (one with a payload in the profile) and faulty sensors. */
static sw_passage_features_t *make_passage(const char *id, unsigned span, long long start_s, size_t n_sensors,
                                           size_t n_ref, unsigned long long seed) {
  sw_passage_features_t *f;
  if (sw_features_create(NULL, n_sensors, n_ref, &f) != SW_OK) abort();
  sw_rng_t r;
  sw_rng_seed(&r, seed);
  snprintf(f->passage, sizeof f->passage, "%s", id);
  snprintf(f->bridge, sizeof f->bridge, "yang-zhuang");
  f->span = span;
  f->start_s = start_s;
  sw_time_format_utc(start_s, f->start_utc, sizeof f->start_utc);
  sw_period_id(start_s, SW_PERIOD_UNIT_MONTH, f->period, sizeof f->period);
  snprintf(f->declared_train, sizeof f->declared_train, "CRH2");
  f->declared_speed_mps = NAN;
  snprintf(f->train, sizeof f->train, "CRH380A");
  f->train_match = 0.1 * sw_rng_uniform(&r);
  f->train_disagrees = true;
  f->speed_mps = 60 + 30 * sw_rng_uniform(&r);
  f->direction = (seed & 1) ? 1 : -1;
  f->n_axles = 32;
  for (unsigned k = 0; k < f->n_axles; k++)
    f->axle_m[k] = 2.5 * k + 1e-3 * sw_rng_normal(&r);
  f->axle_m[0] = -0.0;
  f->load_index = 1 + 0.1 * sw_rng_normal(&r);
  f->t_enter_s = 0.5 + sw_rng_uniform(&r);
  f->t_leave_s = 3.0 + sw_rng_uniform(&r);
  f->f1_hz = 8.15 + 0.01 * sw_rng_normal(&r);
  f->damping_ratio = 0.02 + 1e-3 * sw_rng_normal(&r);
  f->free_snr_db = 20 + sw_rng_normal(&r);
  f->free_weak = (seed % 3) == 0;
  for (size_t k = 0; k < n_ref; k++)
    f->ref_pos[k] = (double)(k + 1) / (double)(n_ref + 1);
  for (size_t s = 0; s < n_sensors; s++) {
    sw_sensor_features_t *x = &f->sensor[s];
    snprintf(x->id, sizeof x->id, "S%02zu", s + 1);
    x->faulty = s % 7 == 3;
    if (x->faulty) snprintf(x->fault, sizeof x->fault, "clipped at %.1f ue", 1999.9);
    x->peak_ue = 40 * sw_rng_normal(&r);
    x->mode_amp = sw_rng_normal(&r);
    x->mode_phase_rad = SW_PI * sw_rng_uniform(&r);
    /* schema 9's zero level and noise (not drawn: the other draws stay those before) */
    x->offset_ue = x->faulty ? NAN : 3.0 - (double)s;
    x->noise_ue = x->faulty ? NAN : 0.5 + 0.01 * (double)s;
  }
  if (n_sensors > 3) {
    f->sensor[1].mode_amp = -0.0;
    f->sensor[2].mode_amp = 5e-324;
    f->sensor[3].peak_ue = -INFINITY;
    f->sensor[3].mode_phase_rad = NAN;
  }
  for (size_t k = 0; k < n_ref * n_sensors; k++)
    f->profile_ue[k] = 100 * sw_rng_normal(&r);
  if (n_ref * n_sensors > 2) {
    f->profile_ue[0] = -0.0;
    f->profile_ue[1] = from_bits(0x7ff8000000000123ULL); /* a NaN with a payload */
    f->profile_ue[2] = INFINITY;
  }
  /* a measured layout: 8 vehicles of two bogies of two axles, one load not measured */
  f->speed_u_mps = 0.2 + 0.1 * sw_rng_uniform(&r);
  snprintf(f->method, sizeof f->method, "measured: axle kinks, loads from the influence lines");
  f->n_vehicles = 8;
  for (unsigned k = 0; k < f->n_axles; k++) {
    f->axle_bogie[k] = (unsigned char)(k / 2);
    f->axle_vehicle[k] = (unsigned char)(k / 4);
    f->axle_load_N[k] = 140e3 + 5e3 * sw_rng_normal(&r);
  }
  f->axle_load_N[5] = NAN;
  f->axle_load_N[6] = -0.0;
  for (unsigned k = 0; k < f->n_axles; k++)
    f->axle_load_u_N[k] = k == 5 ? NAN : 2e3 + 10.0 * k;
  for (unsigned k = 1; k < f->n_axles; k++)
    f->axle_spacing_u_m[k] = k == 7 ? NAN : 0.01 + 1e-3 * k;
  f->train_mass_kg = 450e3 + 1e3 * sw_rng_normal(&r);
  f->train_mass_u_kg = 1.5e3;
  f->weigh_bogies_joined = 15;
  for (unsigned k = 0; k < f->n_vehicles; k++)
    f->vehicle_mass_u_kg[k] = k == 3 ? NAN : 800.0 + 25.0 * k;
  /* one auxiliary channel of each kind other than strain */
  static const sw_channel_kind_t kinds[] = {SW_KIND_DISPLACEMENT, SW_KIND_TEMPERATURE, SW_KIND_ACCELERATION};
  f->n_aux = 3;
  f->aux = calloc(f->n_aux, sizeof *f->aux);
  if (!f->aux) abort();
  for (size_t k = 0; k < f->n_aux; k++) {
    sw_aux_features_t *x = &f->aux[k];
    snprintf(x->id, sizeof x->id, "%s%zu", k == 0 ? "D" : k == 1 ? "T" : "A", k + 1);
    x->kind = kinds[k];
    x->peak = sw_rng_normal(&r);
    x->mean = 0.1 * sw_rng_normal(&r);
    x->quiet_median = 0.01 * sw_rng_normal(&r);
  }
  f->aux[1].quiet_median = NAN;
  f->aux[2].mean = -0.0;
  /* two fatigue details: one counted (a few hundred cycles, whole and half), one not */
  if (sw_features_alloc_fatigue(NULL, f, 2) != SW_OK) abort();
  snprintf(f->fatigue[0].detail, sizeof f->fatigue[0].detail, "tendon-mid");
  snprintf(f->fatigue[0].path, sizeof f->fatigue[0].path, "plane sections: S%02llu and S%02llu", seed % 7,
           seed % 5);
  f->fatigue[0].counted = true;
  /* a few hundred cycles whatever the seed (the crash test's seeds run to 3000) */
  for (size_t k = 0; k < 200 + 10 * (seed % 32); k++)
    sw_fatigue_counts_add_cycle(&f->fatigue[0], exp(4 * sw_rng_normal(&r)), k % 3 ? 1.0 : 0.5);
  snprintf(f->fatigue[1].detail, sizeof f->fatigue[1].detail, "flange");
  snprintf(f->fatigue[1].path, sizeof f->fatigue[1].path, "not counted: gauge S02 clipped");
  /* the girder's temperature, from the header */
  f->temperature_c = -3.0 + 0.5 * sw_rng_normal(&r);
  snprintf(f->temperature_source, sizeof f->temperature_source, "header");
  return f;
}

/* Two detail's counts are the same to the bit. */
static int fatigue_equal(const sw_fatigue_counts_t *g, const sw_fatigue_counts_t *w) {
  int ok = strcmp(g->detail, w->detail) == 0 && strcmp(g->path, w->path) == 0 && g->counted == w->counted &&
           bits(g->cycles) == bits(w->cycles) && bits(g->max_range_MPa) == bits(w->max_range_MPa);
  for (size_t b = 0; ok && b < SW_FATIGUE_BINS; b++)
    ok = bits(g->count[b]) == bits(w->count[b]) && bits(g->range_sum_MPa[b]) == bits(w->range_sum_MPa[b]);
  return ok;
}

/* Every field of got equals want: doubles to the bit (NaN as NaN in columns, to the
 * bit in the BLOBs), strings, flags, counts. */
static void check_same_passage(const sw_passage_features_t *got, const sw_passage_features_t *want) {
  CHECK_STR(got->passage, want->passage);
  CHECK_STR(got->bridge, want->bridge);
  CHECK(got->span == want->span);
  CHECK_STR(got->start_utc, want->start_utc);
  CHECK(got->start_s == want->start_s);
  CHECK_STR(got->period, want->period);
  CHECK_STR(got->declared_train, want->declared_train);
  CHECK(same(got->declared_speed_mps, want->declared_speed_mps));
  CHECK_STR(got->train, want->train);
  CHECK(same(got->train_match, want->train_match));
  CHECK(got->train_disagrees == want->train_disagrees);
  CHECK(same(got->speed_mps, want->speed_mps));
  CHECK(got->direction == want->direction);
  CHECK(got->n_axles == want->n_axles);
  for (unsigned k = 0; k < want->n_axles && k < got->n_axles; k++)
    CHECK(bits(got->axle_m[k]) == bits(want->axle_m[k]));
  CHECK(same(got->load_index, want->load_index));
  CHECK(same(got->t_enter_s, want->t_enter_s));
  CHECK(same(got->t_leave_s, want->t_leave_s));
  CHECK(same(got->f1_hz, want->f1_hz));
  CHECK(same(got->damping_ratio, want->damping_ratio));
  CHECK(same(got->free_snr_db, want->free_snr_db));
  CHECK(got->free_weak == want->free_weak);
  CHECK(got->n_ref == want->n_ref);
  for (size_t k = 0; k < want->n_ref && k < got->n_ref; k++)
    CHECK(bits(got->ref_pos[k]) == bits(want->ref_pos[k]));
  CHECK(got->n_sensors == want->n_sensors);
  if (got->n_sensors != want->n_sensors || got->n_ref != want->n_ref) return;
  for (size_t s = 0; s < want->n_sensors; s++) {
    const sw_sensor_features_t *g = &got->sensor[s], *w = &want->sensor[s];
    CHECK_STR(g->id, w->id);
    CHECK(g->faulty == w->faulty);
    CHECK_STR(g->fault, w->fault);
    CHECK(same(g->peak_ue, w->peak_ue));
    CHECK(same(g->mode_amp, w->mode_amp));
    CHECK(same(g->mode_phase_rad, w->mode_phase_rad));
    CHECK(same(g->offset_ue, w->offset_ue));
    CHECK(same(g->noise_ue, w->noise_ue));
  }
  for (size_t k = 0; k < want->n_ref * want->n_sensors; k++)
    CHECK(bits(got->profile_ue[k]) == bits(want->profile_ue[k]));
  CHECK(same(got->speed_u_mps, want->speed_u_mps));
  CHECK_STR(got->method, want->method);
  CHECK(got->n_vehicles == want->n_vehicles);
  for (unsigned k = 0; k < want->n_axles && k < got->n_axles; k++) {
    CHECK(got->axle_bogie[k] == want->axle_bogie[k]);
    CHECK(got->axle_vehicle[k] == want->axle_vehicle[k]);
    CHECK(same(got->axle_load_N[k], want->axle_load_N[k]));
    CHECK(same(got->axle_load_u_N[k], want->axle_load_u_N[k]));
    CHECK(same(got->axle_spacing_u_m[k], want->axle_spacing_u_m[k]));
  }
  CHECK(same(got->train_mass_kg, want->train_mass_kg));
  CHECK(same(got->train_mass_u_kg, want->train_mass_u_kg));
  CHECK(got->weigh_bogies_joined == want->weigh_bogies_joined);
  for (unsigned k = 0; k < want->n_vehicles; k++)
    CHECK(same(got->vehicle_mass_u_kg[k], want->vehicle_mass_u_kg[k]));
  CHECK(got->n_aux == want->n_aux);
  for (size_t k = 0; k < want->n_aux && k < got->n_aux; k++) {
    const sw_aux_features_t *g = &got->aux[k], *w = &want->aux[k];
    CHECK_STR(g->id, w->id);
    CHECK(g->kind == w->kind);
    CHECK(same(g->peak, w->peak));
    CHECK(same(g->mean, w->mean));
    CHECK(same(g->quiet_median, w->quiet_median));
  }
  CHECK(same(got->temperature_c, want->temperature_c));
  CHECK_STR(got->temperature_source, want->temperature_source);
  CHECK(got->n_fatigue == want->n_fatigue);
  for (size_t k = 0; k < want->n_fatigue && k < got->n_fatigue; k++)
    CHECK(fatigue_equal(&got->fatigue[k], &want->fatigue[k]));
}

/* The same comparison as a yes/no, for loops over many passages. */
static int passage_equal(const sw_passage_features_t *g, const sw_passage_features_t *w) {
  int ok = strcmp(g->passage, w->passage) == 0 && strcmp(g->bridge, w->bridge) == 0 && g->span == w->span &&
           strcmp(g->start_utc, w->start_utc) == 0 && g->start_s == w->start_s &&
           strcmp(g->period, w->period) == 0 && strcmp(g->declared_train, w->declared_train) == 0 &&
           same(g->declared_speed_mps, w->declared_speed_mps) && strcmp(g->train, w->train) == 0 &&
           same(g->train_match, w->train_match) && g->train_disagrees == w->train_disagrees &&
           same(g->speed_mps, w->speed_mps) && g->direction == w->direction && g->n_axles == w->n_axles &&
           same(g->load_index, w->load_index) && same(g->t_enter_s, w->t_enter_s) &&
           same(g->t_leave_s, w->t_leave_s) && same(g->f1_hz, w->f1_hz) &&
           same(g->damping_ratio, w->damping_ratio) && same(g->free_snr_db, w->free_snr_db) &&
           g->free_weak == w->free_weak && g->n_ref == w->n_ref && g->n_sensors == w->n_sensors;
  for (unsigned k = 0; ok && k < w->n_axles; k++)
    ok = bits(g->axle_m[k]) == bits(w->axle_m[k]);
  for (size_t k = 0; ok && k < w->n_ref; k++)
    ok = bits(g->ref_pos[k]) == bits(w->ref_pos[k]);
  for (size_t s = 0; ok && s < w->n_sensors; s++)
    ok = strcmp(g->sensor[s].id, w->sensor[s].id) == 0 && g->sensor[s].faulty == w->sensor[s].faulty &&
         strcmp(g->sensor[s].fault, w->sensor[s].fault) == 0 &&
         same(g->sensor[s].peak_ue, w->sensor[s].peak_ue) &&
         same(g->sensor[s].mode_amp, w->sensor[s].mode_amp) &&
         same(g->sensor[s].mode_phase_rad, w->sensor[s].mode_phase_rad);
  for (size_t k = 0; ok && k < w->n_ref * w->n_sensors; k++)
    ok = bits(g->profile_ue[k]) == bits(w->profile_ue[k]);
  ok = ok && same(g->speed_u_mps, w->speed_u_mps) && strcmp(g->method, w->method) == 0 &&
       g->n_vehicles == w->n_vehicles && g->n_aux == w->n_aux;
  for (unsigned k = 0; ok && k < w->n_axles; k++)
    ok = g->axle_bogie[k] == w->axle_bogie[k] && g->axle_vehicle[k] == w->axle_vehicle[k] &&
         same(g->axle_load_N[k], w->axle_load_N[k]) && same(g->axle_load_u_N[k], w->axle_load_u_N[k]) &&
         same(g->axle_spacing_u_m[k], w->axle_spacing_u_m[k]);
  ok = ok && same(g->train_mass_kg, w->train_mass_kg) && same(g->train_mass_u_kg, w->train_mass_u_kg) &&
       g->weigh_bogies_joined == w->weigh_bogies_joined;
  for (unsigned k = 0; ok && k < w->n_vehicles; k++)
    ok = same(g->vehicle_mass_u_kg[k], w->vehicle_mass_u_kg[k]);
  for (size_t k = 0; ok && k < w->n_aux; k++)
    ok = strcmp(g->aux[k].id, w->aux[k].id) == 0 && g->aux[k].kind == w->aux[k].kind &&
         same(g->aux[k].peak, w->aux[k].peak) && same(g->aux[k].mean, w->aux[k].mean) &&
         same(g->aux[k].quiet_median, w->aux[k].quiet_median);
  ok = ok && g->n_fatigue == w->n_fatigue;
  for (size_t k = 0; ok && k < w->n_fatigue; k++)
    ok = fatigue_equal(&g->fatigue[k], &w->fatigue[k]);
  return ok;
}

static long long count(sw_archive_t *a, const char *table) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  long long n = -1;
  if (sw_archive_count(&ctx, a, table, &n) != SW_OK) {
    fprintf(stderr, "count %s: %s\n", table, ctx.msg);
    return -1;
  }
  return n;
}

/* One value of an SQL query on a raw connection ("" on error). */
static void raw_query(const char *path, const char *sql, char *out, size_t n) {
  sqlite3 *db;
  sqlite3_stmt *st = NULL;
  out[0] = '\0';
  if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE, NULL) == SQLITE_OK &&
      sqlite3_prepare_v2(db, sql, -1, &st, NULL) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) {
    const unsigned char *t = sqlite3_column_text(st, 0);
    snprintf(out, n, "%s", t ? (const char *)t : "NULL");
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
}

/* One double of an SQL query on a raw connection (NAN on error). */
static double raw_double(const char *path, const char *sql) {
  sqlite3 *db;
  sqlite3_stmt *st = NULL;
  double x = NAN;
  if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE, NULL) == SQLITE_OK &&
      sqlite3_prepare_v2(db, sql, -1, &st, NULL) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
    x = sqlite3_column_double(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return x;
}

static int raw_exec(const char *path, const char *sql) {
  sqlite3 *db;
  int rc = sqlite3_open(path, &db);
  if (rc == SQLITE_OK) rc = sqlite3_exec(db, sql, NULL, NULL, NULL);
  sqlite3_close(db);
  return rc;
}

/* ---- the tests ---- */

static void test_features_create(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_passage_features_t *f = NULL;
  CHECK(sw_features_create(&ctx, 4, SW_MAX_REF_POSITIONS + 1, &f) == SW_ESOFTWARE);
  CHECK(f == NULL);
  CHECK(sw_features_create(&ctx, 0, 0, &f) == SW_OK);
  CHECK(f && f->n_sensors == 0 && f->sensor && f->profile_ue);
  sw_features_destroy(f);
  CHECK(sw_features_create(&ctx, 3, 2, &f) == SW_OK);
  CHECK(f->n_sensors == 3 && f->n_ref == 2);
  CHECK(isnan(f->declared_speed_mps) && isnan(f->f1_hz) && isnan(f->sensor[2].peak_ue) &&
        isnan(f->profile_ue[5]));
  CHECK(f->direction == 0 && !f->sensor[0].faulty && f->sensor[0].id[0] == '\0');
  sw_features_destroy(f);
  sw_features_destroy(NULL);
}

static long long utc(const char *s) {
  long long t = 0;
  if (sw_time_parse_utc(NULL, s, &t, NULL) != SW_OK) abort();
  return t;
}

static void test_sha256(void) {
  char h[65];
  sw_sha256_hex("", 0, h); /* FIPS 180-2 / NIST test vectors */
  CHECK_STR(h, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  sw_sha256_hex("abc", 3, h);
  CHECK_STR(h, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  char path[512], hf[65];
  path_in(path, sizeof path, "abc.txt");
  FILE *f = fopen(path, "wb");
  fputs("abc", f);
  fclose(f);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_sha256_file(&ctx, path, hf) == SW_OK);
  CHECK_STR(hf, h);
  path_in(path, sizeof path, "no-such-file.csv");
  CHECK(sw_sha256_file(&ctx, path, hf) == SW_ENOINPUT);
  CHECK_CONTAINS(ctx.msg, path);
}

static void test_create_reopen(void) {
  char path[512], v[64];
  path_in(path, sizeof path, "create.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  CHECK(sw_archive_schema_version(a) == SW_ARCHIVE_SCHEMA_VERSION);
  CHECK(count(a, "passages") == 0);
  CHECK(count(a, "schema_migrations") == SW_ARCHIVE_SCHEMA_VERSION);
  sw_archive_close(a);
  raw_query(path, "PRAGMA journal_mode", v, sizeof v);
  CHECK_STR(v, "wal");
  raw_query(path, "PRAGMA user_version", v, sizeof v);
  CHECK(atoi(v) == SW_ARCHIVE_SCHEMA_VERSION);
  raw_query(path, "PRAGMA application_id", v, sizeof v);
  CHECK_STR(v, "1398227282"); /* "SWAR" */
  raw_query(path, "SELECT value FROM meta WHERE key = 'written_by'", v, sizeof v);
  CHECK_STR(v, sw_version());
  /* every table of the issue is there */
  static const char *const tables[] = {
      "files",          "periods",        "passages",         "sensor_features", "profiles",
      "rejections",     "baselines",      "baseline_periods", "calibrations",    "assessments",
      "faulty_sensors", "axles",          "aux_features",     "fatigue_counts",  "fatigue_bins",
      "vehicles",       "influence_sums", "notifications"};
  for (size_t k = 0; k < sizeof tables / sizeof *tables; k++) {
    char sql[160];
    snprintf(sql, sizeof sql, "SELECT count(*) FROM sqlite_master WHERE name = '%s'", tables[k]);
    raw_query(path, sql, v, sizeof v);
    CHECK_STR(v, "1");
  }
  a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK); /* reopening migrates nothing */
  if (!a) return;
  CHECK(sw_archive_schema_version(a) == SW_ARCHIVE_SCHEMA_VERSION);
  CHECK(count(a, "schema_migrations") == SW_ARCHIVE_SCHEMA_VERSION);
  sw_archive_close(a);
  /* an archive of version 1 (as the first release wrote it: no strain areas) is
   * migrated to 2 on opening, in its own transaction */
  CHECK(
      raw_exec(
          path,
          "ALTER TABLE sensor_features DROP COLUMN area_ue_s; ALTER TABLE passages DROP COLUMN d_max_m; "
          "DROP INDEX rejections_by_span_period; ALTER TABLE rejections DROP COLUMN span; "
          "ALTER TABLE rejections DROP COLUMN period; DROP TABLE reports; "
          "DROP TABLE axles; DROP TABLE aux_features; ALTER TABLE passages DROP COLUMN speed_u_mps; "
          "ALTER TABLE passages DROP COLUMN method; ALTER TABLE passages DROP COLUMN n_vehicles; "
          "ALTER TABLE passages DROP COLUMN n_aux; ALTER TABLE passages DROP COLUMN temperature_c; "
          "ALTER TABLE passages DROP COLUMN temperature_source; DROP TABLE fatigue_bins; "
          "DROP TABLE fatigue_counts; ALTER TABLE passages DROP COLUMN n_fatigue; "
          "ALTER TABLE passages DROP COLUMN train_mass_kg; ALTER TABLE passages DROP COLUMN train_mass_u_kg; "
          "ALTER TABLE passages DROP COLUMN weigh_bogies_joined; DROP TABLE vehicles; DROP TABLE "
          "influence_sums; DROP TABLE notifications; ALTER TABLE sensor_features DROP COLUMN offset_ue; "
          "ALTER TABLE sensor_features DROP COLUMN noise_ue; "
          "DELETE FROM schema_migrations "
          "WHERE version >= 2; PRAGMA user_version = 1;") == SQLITE_OK);
  raw_query(path, "SELECT count(*) FROM pragma_table_info('sensor_features') WHERE name = 'area_ue_s'", v,
            sizeof v);
  CHECK_STR(v, "0");
  a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  CHECK(sw_archive_schema_version(a) == SW_ARCHIVE_SCHEMA_VERSION);
  CHECK(count(a, "schema_migrations") == SW_ARCHIVE_SCHEMA_VERSION);
  sw_archive_close(a);
  raw_query(path, "SELECT count(*) FROM pragma_table_info('sensor_features') WHERE name = 'area_ue_s'", v,
            sizeof v);
  CHECK_STR(v, "1");
  /* a zero-length file (touch, mktemp) is a new archive */
  path_in(path, sizeof path, "empty.db");
  fclose(fopen(path, "wb"));
  a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (a) CHECK(sw_archive_schema_version(a) == SW_ARCHIVE_SCHEMA_VERSION);
  sw_archive_close(a);
}

static void test_round_trip(void) {
  char path[512], sha[65], v[64];
  path_in(path, sizeof path, "roundtrip.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *f =
      make_passage("2026-11-03T08:15:02Z-0042", 2, utc("2026-11-03T08:15:02Z"), 32, 5, 42);
  sha_of("record 42", sha);
  CHECK(sw_archive_put_passage(&ctx, a, f, "inbox/2026-11-03/span2-0042.csv", sha) == SW_OK);
  for (int pass = 0; pass < 2; pass++) { /* from the open connection, then from disk */
    sw_passage_features_t **got = NULL;
    size_t n = 0;
    CHECK(sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n) == SW_OK);
    CHECK(n == 1);
    if (n == 1) check_same_passage(got[0], f);
    sw_archive_free_passages(got, n);
    sw_archive_close(a);
    a = NULL;
    CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
    if (!a) break;
  }
  CHECK(count(a, "sensor_features") == 32);
  CHECK(count(a, "faulty_sensors") == 5); /* sensors 4, 11, 18, 25, 32 */
  CHECK(count(a, "profiles") == 5);
  CHECK(count(a, "files") == 1);
  CHECK(count(a, "periods") == 1);
  sw_archive_close(a);
  /* how it is stored: NaN as NULL, -0.0 as a real with its sign, the source and hash */
  raw_query(path, "SELECT declared_speed_mps IS NULL FROM passages", v, sizeof v);
  CHECK_STR(v, "1");
  raw_query(path, "SELECT typeof(mode_amp) FROM sensor_features WHERE sensor = 'S02'", v, sizeof v);
  CHECK_STR(v, "real");
  CHECK(bits(raw_double(path, "SELECT mode_amp FROM sensor_features WHERE sensor = 'S02'")) == bits(-0.0));
  raw_query(path, "SELECT source_path FROM passages", v, sizeof v);
  CHECK_STR(v, "inbox/2026-11-03/span2-0042.csv");
  raw_query(path, "SELECT length(strain_ue) FROM profiles WHERE ref_index = 4", v, sizeof v);
  CHECK_STR(v, "256");
  raw_query(path, "SELECT fault FROM faulty_sensors WHERE sensor = 'S11'", v, sizeof v);
  CHECK_STR(v, "clipped at 1999.9 ue");
  sw_features_destroy(f);
}

/* The measured layout and the auxiliary channels: a passage with no axles and one
 * with SW_MAX_AXLES, every new field including NAN and -0.0, the rows as stored, the
 * lookup by passage id, and the integrity rules (a strain channel among the auxiliary
 * ones, an axle on a vehicle the layout does not have, a failure half-way through the
 * rows: nothing stored). */
static void test_layout_aux(void) {
  char path[512], sha[3][65], v[128];
  path_in(path, sizeof path, "layout.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *none = make_passage("L-0", 1, utc("2026-11-04T01:00:00Z"), 4, 2, 7);
  none->n_axles = 0;
  none->n_vehicles = 0;
  none->n_aux = 0;
  snprintf(none->train, sizeof none->train, "%s", SW_TRAIN_UNKNOWN);
  sw_passage_features_t *full = make_passage("L-128", 1, utc("2026-11-04T02:00:00Z"), 4, 2, 8);
  full->n_axles = SW_MAX_AXLES;
  full->n_vehicles = SW_MAX_AXLES / 4;
  for (unsigned k = 0; k < SW_MAX_AXLES; k++) {
    full->axle_m[k] = 2.5 * k;
    full->axle_bogie[k] = (unsigned char)(k / 2);
    full->axle_vehicle[k] = (unsigned char)(k / 4);
    full->axle_load_N[k] = k % 9 == 4 ? NAN : 100e3 + 250.5 * k;
  }
  full->axle_load_N[SW_MAX_AXLES - 1] = 5e-324;
  full->speed_u_mps = NAN;
  snprintf(full->train, sizeof full->train, "%s", SW_TRAIN_UNKNOWN);
  sha_of("layout 0", sha[0]);
  sha_of("layout 128", sha[1]);
  sha_of("layout bad", sha[2]);
  CHECK(sw_archive_put_passage(&ctx, a, none, "l0.csv", sha[0]) == SW_OK);
  CHECK(sw_archive_put_passage(&ctx, a, full, "l128.csv", sha[1]) == SW_OK);
  for (int pass = 0; pass < 2; pass++) { /* from the open connection, then from disk */
    sw_passage_features_t **got = NULL;
    size_t n = 0;
    CHECK(sw_archive_get_passages(&ctx, a, 1, "2026-11", &got, &n) == SW_OK);
    CHECK(n == 2);
    if (n == 2) {
      check_same_passage(got[0], none);
      check_same_passage(got[1], full);
      CHECK(got[0]->n_aux == 0 && got[0]->n_axles == 0);
    }
    sw_archive_free_passages(got, n);
    sw_archive_close(a);
    a = NULL;
    CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
    if (!a) break;
  }
  if (!a) return;
  /* found by its id */
  sw_passage_features_t **got = NULL;
  size_t n = 9;
  CHECK(sw_archive_find_passages(&ctx, a, "L-128", &got, &n) == SW_OK);
  CHECK(n == 1);
  if (n == 1) check_same_passage(got[0], full);
  sw_archive_free_passages(got, n);
  CHECK(sw_archive_find_passages(&ctx, a, "no-such-passage", &got, &n) == SW_OK);
  CHECK(n == 0 && got == NULL);
  CHECK(count(a, "axles") == SW_MAX_AXLES);
  CHECK(count(a, "aux_features") == 3); /* L-0 has none */
  sw_archive_close(a);
  a = NULL;
  /* as stored: loads not measured as NULL, kinds as words, positions repeated */
  raw_query(path, "SELECT count(*) FROM axles WHERE load_N IS NULL", v, sizeof v);
  CHECK_STR(v, "14"); /* k % 9 == 4 for k < 128 */
  raw_query(path,
            "SELECT group_concat(kind, ' ') FROM (SELECT kind FROM aux_features ORDER BY passage_id, idx)", v,
            sizeof v);
  CHECK_STR(v, "displacement temperature acceleration");
  raw_query(path, "SELECT position_m || ' ' || vehicle || ' ' || bogie FROM axles WHERE idx = 127", v,
            sizeof v);
  CHECK_STR(v, "317.5 31 63");
  raw_query(path, "SELECT method || '|' || n_vehicles || '|' || n_aux FROM passages WHERE passage = 'L-128'",
            v, sizeof v);
  CHECK_STR(v, "measured: axle kinks, loads from the influence lines|32|3");
  raw_query(path, "SELECT speed_u_mps IS NULL FROM passages WHERE passage = 'L-128'", v, sizeof v);
  CHECK_STR(v, "1");
  /* the schema refuses what the program would never write */
  CHECK(raw_exec(path, "UPDATE axles SET bogie = 256 WHERE idx = 0") != SQLITE_OK);
  CHECK(raw_exec(path, "UPDATE axles SET load_N = 'heavy' WHERE idx = 0") != SQLITE_OK);
  CHECK(raw_exec(path, "UPDATE aux_features SET kind = 'strain' WHERE idx = 0") != SQLITE_OK);
  CHECK(raw_exec(path, "UPDATE passages SET n_vehicles = 129") != SQLITE_OK);

  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *bad = make_passage("L-bad", 1, utc("2026-11-04T03:00:00Z"), 4, 2, 9);
  /* a strain channel among the auxiliary ones */
  bad->aux[1].kind = SW_KIND_STRAIN;
  CHECK(sw_archive_put_passage(&ctx, a, bad, "bad.csv", sha[2]) == SW_ESOFTWARE);
  CHECK_CONTAINS(ctx.msg, "T2");
  bad->aux[1].kind = SW_KIND_TEMPERATURE;
  /* the same channel twice */
  snprintf(bad->aux[2].id, sizeof bad->aux[2].id, "D1");
  CHECK(sw_archive_put_passage(&ctx, a, bad, "bad.csv", sha[2]) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "D1 appears twice");
  snprintf(bad->aux[2].id, sizeof bad->aux[2].id, "A3");
  /* an axle on a vehicle beyond the layout's */
  bad->axle_vehicle[31] = 8;
  CHECK(sw_archive_put_passage(&ctx, a, bad, "bad.csv", sha[2]) == SW_ESOFTWARE);
  bad->axle_vehicle[31] = 7;
  /* a failure after the passage row, its axles and two channels went in: nothing stays */
  sw_archive_close(a);
  a = NULL;
  CHECK(raw_exec(path, "CREATE TRIGGER fail_aux BEFORE INSERT ON aux_features WHEN NEW.idx = 2 "
                       "BEGIN SELECT RAISE(ABORT, 'injected failure'); END;") == SQLITE_OK);
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  CHECK(sw_archive_put_passage(&ctx, a, bad, "bad.csv", sha[2]) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "injected failure");
  CHECK(count(a, "passages") == 2);
  CHECK(count(a, "axles") == SW_MAX_AXLES);
  CHECK(count(a, "aux_features") == 3);
  CHECK(count(a, "sensor_features") == 8);
  CHECK(count(a, "files") == 2);
  sw_archive_close(a);
  CHECK(raw_exec(path, "DROP TRIGGER fail_aux") == SQLITE_OK);
  a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (a) CHECK(sw_archive_put_passage(&ctx, a, bad, "bad.csv", sha[2]) == SW_OK);
  if (a) CHECK(count(a, "aux_features") == 6);
  sw_archive_close(a);
  sw_features_destroy(none);
  sw_features_destroy(full);
  sw_features_destroy(bad);
}

/* The SQL dump tests/data/archive/NAME (an archive a previous version wrote) loaded
 * into a new database at path; false (and said) when it cannot be read. */
static bool load_dump(const char *name, const char *path) {
  const char *data = getenv("SW_TEST_DATA");
  char sql_path[512];
  snprintf(sql_path, sizeof sql_path, "%s/archive/%s", data ? data : "tests/data", name);
  char *sql = NULL;
  size_t len = 0;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_file_read_all(&ctx, sql_path, 1 << 20, &sql, &len) == SW_OK);
  if (!sql) {
    fprintf(stderr, "%s\n", ctx.msg);
    return false;
  }
  CHECK(raw_exec(path, sql) == SQLITE_OK);
  free(sql);
  return true;
}

/* An archive that the previous version (schema 2) wrote, from its SQL dump
 * (tests/data/archive/schema-v2.sql), opened with this one: migrated to 3 in one
 * step, its passage read back with its axles (no layout, no loads measured), and new
 * passages stored beside it. */
static void test_migrate_v2(void) {
  char path[512], v[128], sha[65];
  path_in(path, sizeof path, "v2.db");
  if (!load_dump("schema-v2.sql", path)) return;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  raw_query(path, "PRAGMA user_version", v, sizeof v);
  CHECK_STR(v, "2");
  raw_query(path, "SELECT count(*) FROM sqlite_master WHERE name = 'axles'", v, sizeof v);
  CHECK_STR(v, "0");
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  CHECK(sw_archive_schema_version(a) == SW_ARCHIVE_SCHEMA_VERSION);
  CHECK(count(a, "schema_migrations") == SW_ARCHIVE_SCHEMA_VERSION);
  CHECK(count(a, "axles") == 32);
  CHECK(count(a, "aux_features") == 0);
  sw_passage_features_t **got = NULL;
  size_t n = 0;
  CHECK(sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n) == SW_OK);
  CHECK(n == 1);
  if (n == 1) {
    const sw_passage_features_t *f = got[0];
    CHECK_STR(f->passage, "2026-11-21T17:31:49Z-0001");
    CHECK_STR(f->train, "CRH2");
    CHECK(f->n_axles == 32 && f->n_sensors == 32 && f->n_ref == 8);
    CHECK_ABS(f->axle_m[0], 0.0, 0);
    CHECK_ABS(f->axle_m[1], 2.5, 1e-12);
    CHECK_ABS(f->axle_m[2], 17.5, 1e-12);
    CHECK(isnan(f->speed_u_mps));
    CHECK_STR(f->method, "");
    CHECK(f->n_vehicles == 0 && f->n_aux == 0);
    int layout_zero = 1, loads_nan = 1;
    for (unsigned k = 0; k < f->n_axles; k++) {
      layout_zero = layout_zero && f->axle_bogie[k] == 0 && f->axle_vehicle[k] == 0;
      loads_nan = loads_nan && isnan(f->axle_load_N[k]);
    }
    CHECK(layout_zero);
    CHECK(loads_nan);
    CHECK(isfinite(f->d_max_m) && isfinite(f->sensor[15].area_ue_s));       /* version 2's columns kept */
    CHECK(isnan(f->temperature_c) && f->temperature_source[0] == '\0');     /* version 4's: not measured */
    CHECK(isnan(f->sensor[15].offset_ue) && isnan(f->sensor[15].noise_ue)); /* version 9's: likewise */
  }
  sw_archive_free_passages(got, n);
  /* the positions of the rows are those of the BLOB */
  sw_archive_close(a);
  a = NULL;
  raw_query(path, "SELECT position_m FROM axles WHERE idx = 3", v, sizeof v);
  CHECK_STR(v, "20.0");
  raw_query(path, "SELECT applied_by FROM schema_migrations WHERE version = 3", v, sizeof v);
  CHECK_STR(v, sw_version());
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *f = make_passage("after-migration", 2, utc("2026-11-22T10:00:00Z"), 32, 8, 11);
  sha_of("after migration", sha);
  CHECK(sw_archive_put_passage(&ctx, a, f, "new.csv", sha) == SW_OK);
  CHECK(sw_archive_find_passages(&ctx, a, "after-migration", &got, &n) == SW_OK);
  CHECK(n == 1);
  if (n == 1) check_same_passage(got[0], f);
  sw_archive_free_passages(got, n);
  sw_features_destroy(f);
  sw_archive_close(a);
}

/* An archive of schema 3 (tests/data/archive/schema-v3.sql, the dump of one the
 * previous version wrote) opened with this one: migrated to 4 in one step, its
 * passage without a temperature, new passages with one stored beside it. */
static void test_migrate_v3(void) {
  char path[512], v[128], sha[65];
  path_in(path, sizeof path, "v3.db");
  if (!load_dump("schema-v3.sql", path)) return;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  raw_query(path, "PRAGMA user_version", v, sizeof v);
  CHECK_STR(v, "3");
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  CHECK(sw_archive_schema_version(a) == SW_ARCHIVE_SCHEMA_VERSION);
  CHECK(count(a, "schema_migrations") == SW_ARCHIVE_SCHEMA_VERSION);
  sw_passage_features_t **got = NULL;
  size_t n = 0;
  CHECK(sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n) == SW_OK);
  CHECK(n == 1);
  if (n == 1) {
    CHECK_STR(got[0]->train, "CRH2");
    CHECK(isnan(got[0]->temperature_c));
    CHECK_STR(got[0]->temperature_source, "");
    CHECK(isfinite(got[0]->speed_mps) && got[0]->n_axles == 32); /* version 3's columns kept */
  }
  sw_archive_free_passages(got, n);
  sw_passage_features_t *f = make_passage("after-v3", 2, utc("2026-11-22T10:00:00Z"), 32, 8, 12);
  sha_of("after v3", sha);
  CHECK(sw_archive_put_passage(&ctx, a, f, "new.csv", sha) == SW_OK);
  CHECK(sw_archive_find_passages(&ctx, a, "after-v3", &got, &n) == SW_OK);
  CHECK(n == 1);
  if (n == 1) check_same_passage(got[0], f);
  sw_archive_free_passages(got, n);
  /* a temperature without its source is the program's error, not stored */
  snprintf(f->passage, sizeof f->passage, "no-source");
  f->temperature_source[0] = '\0';
  sha_of("no source", sha);
  CHECK(sw_archive_put_passage(&ctx, a, f, "bad.csv", sha) == SW_ESOFTWARE);
  CHECK_CONTAINS(ctx.msg, "temperature source");
  sw_features_destroy(f);
  sw_archive_close(a);
  raw_query(path, "SELECT description FROM schema_migrations WHERE version = 4", v, sizeof v);
  CHECK_CONTAINS(v, "temperature_c");
}

static void test_find_hash(void) {
  char path[512], h1[65], h2[65], h3[65], pid[SW_ID_MAX];
  path_in(path, sizeof path, "hash.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sha_of("file one", h1);
  sha_of("file two", h2);
  sha_of("file three", h3);
  sw_passage_features_t *f = make_passage("P-1", 1, utc("2026-11-05T10:00:00Z"), 8, 3, 1);
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/one.csv", h1) == SW_OK);
  bool known = true;
  CHECK(sw_archive_find_hash(&ctx, a, h1, &known, pid, sizeof pid) == SW_OK);
  CHECK(known);
  CHECK_STR(pid, "P-1");
  CHECK(sw_archive_find_hash(&ctx, a, h2, &known, pid, sizeof pid) == SW_OK);
  CHECK(!known);
  CHECK_STR(pid, "");
  CHECK(sw_archive_put_rejection(&ctx, a, "in/three.csv", h3,
                                 "in/three.csv:7: column S05: 'x' is not a number") == SW_OK);
  CHECK(sw_archive_find_hash(&ctx, a, h3, &known, pid, sizeof pid) == SW_OK);
  CHECK(known);
  CHECK_STR(pid, "");
  /* the same rejection again (a rerun) and the same file renamed: no-ops */
  CHECK(sw_archive_put_rejection(&ctx, a, "in/three.csv", h3,
                                 "in/three.csv:7: column S05: 'x' is not a number") == SW_OK);
  CHECK(count(a, "rejections") == 1);
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/renamed-one.csv", h1) == SW_OK);
  CHECK(count(a, "passages") == 1);
  CHECK(count(a, "sensor_features") == 8);
  CHECK(count(a, "files") == 2);
  /* a file holding two passages (HDF5): both are stored, the hash names the first */
  sw_passage_features_t *g = make_passage("P-0", 1, utc("2026-11-05T09:00:00Z"), 8, 3, 2);
  CHECK(sw_archive_put_passage(&ctx, a, g, "in/one.csv", h1) == SW_OK);
  CHECK(count(a, "passages") == 2);
  CHECK(sw_archive_find_hash(&ctx, a, h1, &known, pid, sizeof pid) == SW_OK);
  CHECK_STR(pid, "P-0");
  /* bad hashes are refused */
  CHECK(sw_archive_find_hash(&ctx, a, "ABC", &known, pid, sizeof pid) == SW_ESOFTWARE);
  CHECK(sw_archive_put_rejection(&ctx, a, "in/x.csv", "00zz", "why") == SW_ESOFTWARE);
  CHECK_CONTAINS(ctx.msg, "in/x.csv");
  sw_features_destroy(f);
  sw_features_destroy(g);
  sw_archive_close(a);
}

static void test_duplicate_passage(void) {
  char path[512], h1[65], h2[65], pid[SW_ID_MAX];
  path_in(path, sizeof path, "dup.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sha_of("first content", h1);
  sha_of("other content", h2);
  sw_passage_features_t *f = make_passage("P-7", 3, utc("2026-11-07T07:07:07Z"), 6, 2, 7);
  CHECK(sw_archive_put_passage(&ctx, a, f, "day1/span3-7.csv", h1) == SW_OK);
  sw_passage_features_t *g = make_passage("P-7", 3, utc("2026-11-07T07:07:07Z"), 6, 2, 8);
  CHECK(sw_archive_put_passage(&ctx, a, g, "day2/span3-7-resent.csv", h2) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "day1/span3-7.csv");
  CHECK_CONTAINS(ctx.msg, "day2/span3-7-resent.csv");
  CHECK_CONTAINS(ctx.msg, "P-7");
  /* nothing of the refused one is left, not even its file row */
  CHECK(count(a, "passages") == 1);
  CHECK(count(a, "files") == 1);
  bool known = true;
  CHECK(sw_archive_find_hash(&ctx, a, h2, &known, pid, sizeof pid) == SW_OK);
  CHECK(!known);
  /* the same passage id on another span is another passage */
  g->span = 2;
  CHECK(sw_archive_put_passage(&ctx, a, g, "day2/span2-7.csv", h2) == SW_OK);
  CHECK(count(a, "passages") == 2);
  /* and the stored one is still the first */
  sw_passage_features_t **got = NULL;
  size_t n = 0;
  CHECK(sw_archive_get_passages(&ctx, a, 3, NULL, &got, &n) == SW_OK);
  CHECK(n == 1);
  if (n == 1) CHECK(passage_equal(got[0], f));
  sw_archive_free_passages(got, n);
  sw_features_destroy(f);
  sw_features_destroy(g);
  sw_archive_close(a);
}

static void check_order(sw_passage_features_t **got, size_t n, const char *const *want, size_t nw) {
  CHECK(n == nw);
  for (size_t k = 0; k < n && k < nw; k++)
    CHECK_STR(got[k]->passage, want[k]);
}

static void test_queries(void) {
  char path[512], sha[65];
  path_in(path, sizeof path, "queries.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  static const struct {
    const char *id;
    unsigned span;
    const char *start, *period;
  } rows[] = {
      /* stored in this order, not in time order */
      {"P-D", 2, "2026-12-01T00:00:00Z", NULL},       {"P-B", 2, "2026-11-03T08:00:00Z", NULL},
      {"P-A", 1, "2026-11-03T08:00:00Z", NULL},       {"P-F", 1, "2026-10-31T23:59:59Z", NULL},
      {"P-0", 2, "2026-11-03T08:00:00Z", NULL},       {"P-C", 2, "2026-11-02T10:00:00Z", NULL},
      {"P-G", 2, "2026-12-02T00:00:00Z", "2026-W49"}, /* a week period: Monday 30 Nov to 6 Dec */
  };
  size_t nsens = 0;
  for (size_t k = 0; k < sizeof rows / sizeof *rows; k++) {
    sw_passage_features_t *f = make_passage(rows[k].id, rows[k].span, utc(rows[k].start), 4 + k, 2, k);
    if (rows[k].period) snprintf(f->period, sizeof f->period, "%s", rows[k].period);
    nsens += f->n_sensors;
    sha_of(rows[k].id, sha);
    CHECK(sw_archive_put_passage(&ctx, a, f, rows[k].id, sha) == SW_OK);
    sw_features_destroy(f);
  }
  sw_passage_features_t **got = NULL;
  size_t n = 0;
  CHECK(sw_archive_get_passages(&ctx, a, 2, "2026-11", &got, &n) == SW_OK);
  check_order(got, n, (const char *const[]){"P-C", "P-0", "P-B"}, 3);
  sw_archive_free_passages(got, n);
  CHECK(sw_archive_get_passages(&ctx, a, 0, "2026-11", &got, &n) == SW_OK);
  check_order(got, n, (const char *const[]){"P-C", "P-0", "P-A", "P-B"}, 4);
  sw_archive_free_passages(got, n);
  CHECK(sw_archive_get_passages(&ctx, a, 2, NULL, &got, &n) == SW_OK);
  check_order(got, n, (const char *const[]){"P-C", "P-0", "P-B", "P-D", "P-G"}, 5);
  sw_archive_free_passages(got, n);
  CHECK(sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n) == SW_OK);
  check_order(got, n, (const char *const[]){"P-F", "P-C", "P-0", "P-A", "P-B", "P-D", "P-G"}, 7);
  if (n == 7) CHECK(got[6]->n_sensors == 10 && got[0]->n_sensors == 7);
  sw_archive_free_passages(got, n);
  CHECK(sw_archive_get_passages(&ctx, a, 3, NULL, &got, &n) == SW_OK);
  CHECK(n == 0 && got == NULL);
  CHECK(sw_archive_get_passages(&ctx, a, 0, "2027-01", &got, &n) == SW_OK);
  CHECK(n == 0);

  sw_period_info_t *p = NULL;
  size_t np = 0;
  CHECK(sw_archive_list_periods(&ctx, a, &p, &np) == SW_OK);
  /* by span, then chronologically: the week 2026-W49 starts before the month 2026-12 */
  static const struct {
    unsigned span;
    const char *id;
    long long n;
    const char *first, *last;
  } want[] = {
      {1, "2026-10", 1, "2026-10-31T23:59:59Z", "2026-10-31T23:59:59Z"},
      {1, "2026-11", 1, "2026-11-03T08:00:00Z", "2026-11-03T08:00:00Z"},
      {2, "2026-11", 3, "2026-11-02T10:00:00Z", "2026-11-03T08:00:00Z"},
      {2, "2026-W49", 1, "2026-12-02T00:00:00Z", "2026-12-02T00:00:00Z"},
      {2, "2026-12", 1, "2026-12-01T00:00:00Z", "2026-12-01T00:00:00Z"},
  };
  CHECK(np == sizeof want / sizeof *want);
  for (size_t k = 0; k < np && k < sizeof want / sizeof *want; k++) {
    CHECK(p[k].span == want[k].span);
    CHECK_STR(p[k].id, want[k].id);
    CHECK(p[k].passages == want[k].n);
    CHECK(p[k].first_start_s == utc(want[k].first));
    CHECK(p[k].last_start_s == utc(want[k].last));
  }
  free(p);

  /* a detail's counts summed in the archive: over a period's passages, and over every
   * period that starts no later than it (the week 2026-W49 starts before 2026-12) */
  static const struct {
    const char *period;
    bool cumulative;
    size_t n, rows[7];
  } sums[] = {{"2026-11", false, 3, {5, 1, 4}},
              {"2026-11", true, 3, {5, 1, 4}},
              {"2026-12", false, 1, {0}},
              {"2026-12", true, 5, {5, 1, 4, 0, 6}},
              {"2026-W49", true, 4, {5, 1, 4, 6}}};
  for (size_t q = 0; q < sizeof sums / sizeof *sums; q++) {
    sw_fatigue_counts_t exp_c;
    memset(&exp_c, 0, sizeof exp_c);
    size_t nw = 0;
    for (size_t j = 0; j < sums[q].n; j++) {
      size_t k = sums[q].rows[j];
      sw_passage_features_t *f = make_passage(rows[k].id, rows[k].span, utc(rows[k].start), 4 + k, 2, k);
      sw_fatigue_counts_add(&exp_c, &f->fatigue[0]);
      sw_features_destroy(f);
      nw++;
    }
    sw_fatigue_sum_t sum;
    CHECK(sw_archive_fatigue_sum(&ctx, a, 2, "tendon-mid", sums[q].period, sums[q].cumulative, &sum) ==
          SW_OK);
    CHECK(sum.passages == nw && sum.counted == nw && sum.counts.counted);
    CHECK_REL(sum.counts.cycles, exp_c.cycles, 1e-12);
    CHECK(sum.counts.max_range_MPa == exp_c.max_range_MPa);
    int bins_ok = 1;
    for (size_t b = 0; b < SW_FATIGUE_BINS; b++)
      bins_ok =
          bins_ok && fabs(sum.counts.count[b] - exp_c.count[b]) <= 1e-9 * (1 + exp_c.count[b]) &&
          fabs(sum.counts.range_sum_MPa[b] - exp_c.range_sum_MPa[b]) <= 1e-9 * (1 + exp_c.range_sum_MPa[b]);
    CHECK(bins_ok);
    CHECK(sw_archive_fatigue_sum(&ctx, a, 2, "flange", sums[q].period, sums[q].cumulative, &sum) == SW_OK);
    CHECK(sum.passages == nw && sum.counted == 0 && !sum.counts.counted && sum.counts.cycles == 0);
  }
  CHECK(count(a, "fatigue_counts") == 14);

  CHECK(count(a, "passages") == 7);
  CHECK(count(a, "sensor_features") == (long long)nsens);
  CHECK(count(a, "profiles") == 14);
  CHECK(count(a, "periods") == 4);
  CHECK(count(a, "files") == 7);
  CHECK(count(a, "rejections") == 0);
  CHECK(count(a, "assessments") == 0);
  long long c = 0;
  CHECK(sw_archive_count(&ctx, a, "nonsense", &c) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "nonsense");
  CHECK(sw_archive_count(&ctx, a, "passages; DROP TABLE passages", &c) == SW_EUSAGE);
  CHECK(count(a, "passages") == 7);
  sw_archive_close(a);
}

static void test_bad_passages(void) {
  char path[512], sha[65];
  path_in(path, sizeof path, "bad.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sha_of("bad", sha);
  long long t = utc("2026-11-03T08:15:02Z");
  sw_passage_features_t *f = make_passage("P-1", 1, t, 5, 2, 3);

  snprintf(f->period, sizeof f->period, "2026-12");
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "in/p1.csv");
  CHECK_CONTAINS(ctx.msg, "outside its period 2026-12");
  snprintf(f->period, sizeof f->period, "2026-13");
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "2026-13");
  snprintf(f->period, sizeof f->period, "2026-11");

  f->start_s = t + 3600;
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "disagree");
  f->start_s = t;

  f->passage[0] = '\0';
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_EDATA);
  snprintf(f->passage, sizeof f->passage, "P-1");

  f->span = 0;
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_EDATA);
  f->span = 1;

  snprintf(f->sensor[2].id, sizeof f->sensor[2].id, "S01");
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "S01 appears twice");
  snprintf(f->sensor[2].id, sizeof f->sensor[2].id, "S03");

  f->n_axles = SW_MAX_AXLES + 1;
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_ESOFTWARE);
  f->n_axles = 32;
  f->direction = 2;
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_ESOFTWARE);
  f->direction = 1;
  memset(f->train, 'x', sizeof f->train);
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_ESOFTWARE);
  snprintf(f->train, sizeof f->train, "CRH2");

  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", "not-a-hash") == SW_ESOFTWARE);
  CHECK(sw_archive_put_rejection(&ctx, a, "in/p1.csv", sha, "") == SW_ESOFTWARE);

  /* nothing of the refused calls is stored; the repaired passage is */
  CHECK(count(a, "passages") == 0);
  CHECK(count(a, "files") == 0);
  CHECK(count(a, "periods") == 0);
  CHECK(count(a, "sensor_features") == 0);
  CHECK(sw_archive_put_passage(&ctx, a, f, "in/p1.csv", sha) == SW_OK);
  CHECK(count(a, "passages") == 1);
  sw_features_destroy(f);
  sw_archive_close(a);
}

static void test_transactions(void) {
  char path[512], sha[4][65];
  path_in(path, sizeof path, "tx.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *f[4];
  for (int k = 0; k < 4; k++) {
    char id[16], text[16];
    snprintf(id, sizeof id, "T-%d", k);
    snprintf(text, sizeof text, "tx %d", k);
    f[k] = make_passage(id, 1, utc("2026-11-10T00:00:00Z") + k, 6, 3, (unsigned long long)k);
    sha_of(text, sha[k]);
  }
  /* a rolled-back file leaves nothing */
  CHECK(sw_archive_begin(&ctx, a) == SW_OK);
  CHECK(sw_archive_begin(&ctx, a) == SW_ESOFTWARE);
  CHECK(sw_archive_put_passage(&ctx, a, f[0], "h5/a.h5", sha[0]) == SW_OK);
  CHECK(sw_archive_put_passage(&ctx, a, f[1], "h5/a.h5", sha[0]) == SW_OK);
  sw_archive_rollback(a);
  CHECK(count(a, "passages") == 0);
  CHECK(count(a, "files") == 0);
  CHECK(sw_archive_commit(&ctx, a) == SW_ESOFTWARE);
  /* a failed put inside undoes only itself */
  CHECK(sw_archive_put_passage(&ctx, a, f[2], "c.csv", sha[2]) == SW_OK);
  CHECK(sw_archive_begin(&ctx, a) == SW_OK);
  CHECK(sw_archive_put_passage(&ctx, a, f[0], "h5/a.h5", sha[0]) == SW_OK);
  snprintf(f[3]->passage, sizeof f[3]->passage, "T-2"); /* T-2 from other content */
  CHECK(sw_archive_put_passage(&ctx, a, f[3], "h5/a.h5", sha[0]) == SW_EDATA);
  snprintf(f[3]->passage, sizeof f[3]->passage, "T-3");
  CHECK(sw_archive_put_passage(&ctx, a, f[1], "h5/a.h5", sha[0]) == SW_OK);
  CHECK(sw_archive_put_rejection(&ctx, a, "h5/a.h5", sha[0], "group /passages/T-9: no strain_ue") == SW_OK);
  CHECK(sw_archive_commit(&ctx, a) == SW_OK);
  CHECK(count(a, "passages") == 3);
  CHECK(count(a, "rejections") == 1);
  CHECK(count(a, "sensor_features") == 18);
  /* closing with a transaction open rolls it back */
  CHECK(sw_archive_begin(&ctx, a) == SW_OK);
  CHECK(sw_archive_put_passage(&ctx, a, f[3], "d.csv", sha[3]) == SW_OK);
  sw_archive_close(a);
  a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (a) CHECK(count(a, "passages") == 3);
  sw_archive_close(a);
  for (int k = 0; k < 4; k++)
    sw_features_destroy(f[k]);
}

static void write_file(const char *path, const void *data, size_t n) {
  FILE *f = fopen(path, "wb");
  if (!f) abort();
  fwrite(data, 1, n, f);
  fclose(f);
}

static void test_refusals(void) {
  char path[512], v[64];
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = (sw_archive_t *)(uintptr_t)1; /* must become NULL */

  /* made by a newer strainwatch */
  path_in(path, sizeof path, "newer.db");
  char sql[256], newer[32];
  snprintf(sql, sizeof sql,
           "PRAGMA application_id = 1398227282; PRAGMA user_version = %d;"
           "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
           "INSERT INTO meta VALUES ('written_by', '9.9.9');",
           SW_ARCHIVE_SCHEMA_VERSION + 1);
  snprintf(newer, sizeof newer, "schema version %d", SW_ARCHIVE_SCHEMA_VERSION + 1);
  CHECK(raw_exec(path, sql) == SQLITE_OK);
  CHECK(sw_archive_open(&ctx, path, &a) == SW_EDATA);
  CHECK(a == NULL);
  CHECK_CONTAINS(ctx.msg, path);
  CHECK_CONTAINS(ctx.msg, newer);
  CHECK_CONTAINS(ctx.msg, "9.9.9");
  CHECK_CONTAINS(ctx.msg, "newer");
  raw_query(path, "PRAGMA user_version", v, sizeof v);
  CHECK(atoi(v) == SW_ARCHIVE_SCHEMA_VERSION + 1);

  /* not SQLite at all: left as it was */
  path_in(path, sizeof path, "record.csv");
  static const char csv[] = "# strainwatch-record: 1\n# bridge: yang-zhuang\ntime_s,S01\n0.0000,0.12\n";
  write_file(path, csv, sizeof csv - 1);
  CHECK(sw_archive_open(&ctx, path, &a) == SW_EIO);
  CHECK_CONTAINS(ctx.msg, path);
  CHECK_CONTAINS(ctx.msg, "not a strainwatch archive");
  char back[256] = {0};
  FILE *fp = fopen(path, "rb");
  size_t nb = fread(back, 1, sizeof back - 1, fp);
  fclose(fp);
  CHECK(nb == sizeof csv - 1 && memcmp(back, csv, nb) == 0);

  /* another program's SQLite database: not touched, not even switched to WAL */
  path_in(path, sizeof path, "other.db");
  CHECK(raw_exec(path, "CREATE TABLE customers(id INTEGER PRIMARY KEY, name TEXT);") == SQLITE_OK);
  CHECK(sw_archive_open(&ctx, path, &a) == SW_EIO);
  CHECK_CONTAINS(ctx.msg, path);
  CHECK_CONTAINS(ctx.msg, "not a strainwatch archive");
  raw_query(path, "PRAGMA journal_mode", v, sizeof v);
  CHECK_STR(v, "delete");
  raw_query(path, "SELECT count(*) FROM sqlite_master", v, sizeof v);
  CHECK_STR(v, "1");
  path_in(path, sizeof path, "other-app.db");
  CHECK(raw_exec(path, "PRAGMA application_id = 1234;") == SQLITE_OK);
  CHECK(sw_archive_open(&ctx, path, &a) == SW_EIO);
  CHECK_CONTAINS(ctx.msg, "another application");

  /* cannot be created */
  path_in(path, sizeof path, "no-such-dir/archive.db");
  CHECK(sw_archive_open(&ctx, path, &a) == SW_ECANTCREAT);
  CHECK_CONTAINS(ctx.msg, path);

  /* corrupt: a good archive with its pages after the first overwritten */
  path_in(path, sizeof path, "corrupt.db");
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  char sha[65];
  for (int k = 0; k < 20; k++) {
    char id[16];
    snprintf(id, sizeof id, "K-%02d", k);
    sw_passage_features_t *f =
        make_passage(id, 1, utc("2026-11-10T00:00:00Z") + k, 16, 4, (unsigned long long)k);
    sha_of(id, sha);
    CHECK(sw_archive_put_passage(&ctx, a, f, id, sha) == SW_OK);
    sw_features_destroy(f);
  }
  sw_archive_close(a); /* checkpoints the WAL into the file */
  a = NULL;
  struct stat stt;
  CHECK(stat(path, &stt) == 0 && stt.st_size > 16384);
  int fd = open(path, O_WRONLY);
  unsigned char junk[4096];
  memset(junk, 0xa5, sizeof junk);
  for (off_t off = 4096; off < stt.st_size; off += 4096)
    CHECK(pwrite(fd, junk, sizeof junk, off) == 4096);
  close(fd);
  sw_status_t st = sw_archive_open(&ctx, path, &a);
  if (st == SW_OK) {
    sw_passage_features_t **got = NULL;
    size_t n = 0;
    st = sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n);
    sw_archive_free_passages(got, n);
    sw_archive_close(a);
  }
  CHECK(st == SW_EIO);
  CHECK_CONTAINS(ctx.msg, path);
  CHECK_CONTAINS(ctx.msg, "corrupt");
}

/* ---- crash safety ---- */

#define CRASH_SENSORS 8
#define CRASH_REFS 3

static sw_passage_features_t *crash_passage(size_t i, char sha[65]) {
  char id[32], text[48];
  snprintf(id, sizeof id, "C-%05zu", i);
  snprintf(text, sizeof text, "crash record %zu", i);
  sha_of(text, sha);
  return make_passage(id, 1 + (unsigned)(i % 3), utc("2026-11-01T00:00:00Z") + 60 * (long long)i,
                      CRASH_SENSORS, CRASH_REFS, i);
}

/* Stores passages 0 .. n-1 (those already there are no-ops) and exits; writes a
 * byte to opened (when >= 0) once the archive is open, its schema committed. */
static void crash_writer(const char *path, size_t n, int opened) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a;
  if (sw_archive_open(&ctx, path, &a) != SW_OK) {
    fprintf(stderr, "writer: %s\n", ctx.msg);
    _exit(3);
  }
  if (opened >= 0 && write(opened, "o", 1) != 1) _exit(5);
  for (size_t i = 0; i < n; i++) {
    char sha[65];
    sw_passage_features_t *f = crash_passage(i, sha);
    if (sw_archive_put_passage(&ctx, a, f, "inbox/crash.csv", sha) != SW_OK) {
      fprintf(stderr, "writer: %s\n", ctx.msg);
      _exit(4);
    }
    sw_features_destroy(f);
  }
  sw_archive_close(a);
  _exit(0);
}

/* Every archived passage is complete and equal to what was put. A writer killed
 * before it created the file leaves none; one killed before its schema transaction
 * committed (the first open of the file) leaves an empty database: schema version 0
 * and no table at all, nothing half made. The open below then creates the schema. */
static void check_complete(const char *path, long long *n_out) {
  char v[256];
  if (access(path, F_OK) == 0) {
    raw_query(path, "PRAGMA integrity_check", v, sizeof v);
    CHECK_STR(v, "ok");
    raw_query(path, "SELECT count(*) FROM pragma_foreign_key_check", v, sizeof v);
    CHECK_STR(v, "0");
    raw_query(path, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'passages'", v,
              sizeof v);
    if (strcmp(v, "0") == 0) {
      raw_query(path, "SELECT count(*) FROM sqlite_master", v, sizeof v);
      CHECK_STR(v, "0");
      raw_query(path, "PRAGMA user_version", v, sizeof v);
      CHECK_STR(v, "0");
    } else {
      raw_query(path,
                "SELECT count(*) FROM passages p WHERE "
                "(SELECT count(*) FROM sensor_features s WHERE s.passage_id = p.id) <> p.n_sensors OR "
                "(SELECT count(*) FROM profiles r WHERE r.passage_id = p.id) <> p.n_ref OR "
                "NOT EXISTS (SELECT 1 FROM files f WHERE f.sha256 = p.sha256)",
                v, sizeof v);
      CHECK_STR(v, "0");
    }
  }
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t **got = NULL;
  size_t n = 0, bad = 0;
  CHECK(sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n) == SW_OK);
  for (size_t k = 0; k < n; k++) {
    char sha[65];
    sw_passage_features_t *want = crash_passage(k, sha); /* ids are stored in order */
    if (!passage_equal(got[k], want)) bad++;
    sw_features_destroy(want);
  }
  CHECK(bad == 0);
  CHECK(count(a, "sensor_features") == (long long)n * CRASH_SENSORS);
  CHECK(count(a, "profiles") == (long long)n * CRASH_REFS);
  *n_out = (long long)n;
  sw_archive_free_passages(got, n);
  sw_archive_close(a);
}

/* Eight writers killed with SIGKILL at random moments: the even rounds from the
 * fork (anywhere, the schema's creation included), the odd ones from the moment the
 * writer has the archive open, so that at least four land among the puts however
 * slowly the writer starts (memcheck takes longer than 200 ms to open it). */
static void test_crash_safety(void) {
  char path[512];
  path_in(path, sizeof path, "crash.db");
  /* reduced mode: 1500 passages, half the rerun's work under memcheck; still
   * more than eight rounds store without it (100-250 a round natively, a few under
   * memcheck), so the writers are killed among their puts */
  const size_t n_total = check_reduced() ? 1500 : 3000;
  sw_rng_t r;
  sw_rng_seed(&r, 20261103);
  int killed = 0, opened[2];
  long long before = 0;
  CHECK(pipe(opened) == 0);
  for (int round = 0; round < 8; round++) {
    pid_t pid = fork();
    if (pid == 0) {
      close(opened[0]);
      crash_writer(path, n_total, round % 2 ? opened[1] : -1);
    }
    CHECK(pid > 0);
    if (pid < 0) return;
    char c;
    if (round % 2) CHECK(read(opened[0], &c, 1) == 1);
    sleep_ms(20 + (long)(180 * sw_rng_uniform(&r)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status))
      killed++;
    else
      CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    long long n = 0;
    check_complete(path, &n);
    CHECK(n >= before); /* progress is never lost */
    before = n;
  }
  printf("crash safety: %d of 8 writers killed, %lld of %zu passages archived before the rerun\n", killed,
         before, n_total);
  CHECK(killed >= 4);
  close(opened[0]);
  close(opened[1]);
  /* the rerun completes the work */
  pid_t pid = fork();
  if (pid == 0) crash_writer(path, n_total, -1);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  long long n = 0;
  check_complete(path, &n);
  CHECK(n == (long long)n_total);
}

/* ---- two writers ---- */

/* Holds the write lock (with a passage put) and tells the parent through ready;
 * releases after hold_ms, or when the parent writes to go if hold_ms < 0. */
static void lock_holder(const char *path, const char *id, int ready, int go, long hold_ms) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a;
  char sha[65];
  if (sw_archive_open(&ctx, path, &a) != SW_OK || sw_archive_begin(&ctx, a) != SW_OK) _exit(3);
  sw_passage_features_t *f = make_passage(id, 1, utc("2026-11-20T12:00:00Z"), 4, 2, 99);
  sha_of(id, sha);
  if (sw_archive_put_passage(&ctx, a, f, id, sha) != SW_OK) _exit(4);
  if (write(ready, "x", 1) != 1) _exit(5);
  char c;
  if (hold_ms >= 0) {
    sleep_ms(hold_ms);
    if (sw_archive_commit(&ctx, a) != SW_OK) _exit(6);
  } else {
    if (read(go, &c, 1) != 1) _exit(7);
    sw_archive_rollback(a);
  }
  sw_archive_close(a);
  sw_features_destroy(f);
  _exit(0);
}

static void test_two_writers(void) {
  char path[512], sha[65];
  path_in(path, sizeof path, "writers.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK); /* created before the others start */
  if (!a) return;
  /* no connection is open across fork (SQLite's rule) */
  sw_archive_close(a);
  a = NULL;
  int ready[2], go[2];
  CHECK(pipe(ready) == 0 && pipe(go) == 0);

  /* the second writer waits for the first instead of failing */
  pid_t pid = fork();
  if (pid == 0) lock_holder(path, "W-1", ready[1], go[0], 500);
  char c;
  CHECK(read(ready[0], &c, 1) == 1);
  /* timed from the holder's signal, which it sends with the lock held 500 ms more:
   * timed from the put alone, a slow open (memcheck on a busy machine took over
   * 200 ms) would eat the margin */
  double t0 = sw_clock_s();
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *f = make_passage("W-2", 1, utc("2026-11-20T13:00:00Z"), 4, 2, 100);
  sha_of("W-2", sha);
  CHECK(sw_archive_put_passage(&ctx, a, f, "W-2", sha) == SW_OK);
  double waited = sw_clock_s() - t0;
  CHECK(waited >= 0.3); /* lower bound only: it cannot have gone through while the lock was held */
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  CHECK(count(a, "passages") == 2);
  sw_features_destroy(f);

  /* a reader is not blocked by a writer (WAL), even with no busy timeout at all;
   * a writer gives up after its timeout with a clear message */
  sw_archive_close(a);
  a = NULL;
  pid = fork();
  if (pid == 0) lock_holder(path, "W-3", ready[1], go[0], -1);
  CHECK(read(ready[0], &c, 1) == 1);
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_archive_set_busy_timeout(a, 0);
  sw_passage_features_t **got = NULL;
  size_t n = 0;
  CHECK(sw_archive_get_passages(&ctx, a, 0, NULL, &got, &n) == SW_OK);
  CHECK(n == 2);
  sw_archive_free_passages(got, n);
  sw_archive_set_busy_timeout(a, 300);
  f = make_passage("W-4", 1, utc("2026-11-20T14:00:00Z"), 4, 2, 101);
  sha_of("W-4", sha);
  t0 = sw_clock_s();
  CHECK(sw_archive_put_passage(&ctx, a, f, "W-4", sha) == SW_EIO);
  waited = sw_clock_s() - t0;
  CHECK(waited >= 0.25);
  CHECK_CONTAINS(ctx.msg, "archive is locked by another strainwatch process");
  CHECK_CONTAINS(ctx.msg, path);
  CHECK(write(go[1], "x", 1) == 1);
  waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  sw_archive_set_busy_timeout(a, SW_ARCHIVE_BUSY_TIMEOUT_MS);
  CHECK(sw_archive_put_passage(&ctx, a, f, "W-4", sha) == SW_OK); /* the rerun goes through */
  CHECK(count(a, "passages") == 3);                               /* W-1, W-2, W-4; W-3 rolled back */
  sw_features_destroy(f);
  sw_archive_close(a);
  close(ready[0]);
  close(ready[1]);
  close(go[0]);
  close(go[1]);
}

/* Timings for the report (SW_ARCHIVE_TIMING=1); never asserted. */
static void timings(void) {
  char path[512], sha[65];
  path_in(path, sizeof path, "timing.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  if (sw_archive_open(&ctx, path, &a) != SW_OK) return;
  const size_t n = 2000;
  sw_passage_features_t **f = calloc(n, sizeof *f);
  for (size_t k = 0; k < n; k++) {
    char id[32];
    snprintf(id, sizeof id, "X-%05zu", k);
    f[k] =
        make_passage(id, 1, utc("2026-10-30T14:40:00Z") + 600 * (long long)k, 32, 5, k); /* 200 in 2026-10 */
  }
  double t0 = sw_clock_s();
  for (size_t k = 0; k < n; k++) {
    char text[32];
    snprintf(text, sizeof text, "t%zu", k);
    sha_of(text, sha);
    sw_archive_put_passage(&ctx, a, f[k], "x.csv", sha);
  }
  double put = sw_clock_s() - t0;
  t0 = sw_clock_s();
  for (size_t k = 0; k < n; k++) {
    char text[32];
    snprintf(text, sizeof text, "t%zu", k);
    sha_of(text, sha);
    sw_archive_put_passage(&ctx, a, f[k], "x.csv", sha);
  }
  double again = sw_clock_s() - t0;
  t0 = sw_clock_s();
  sw_passage_features_t **got = NULL;
  size_t ng = 0;
  sw_archive_get_passages(&ctx, a, 1, "2026-10", &got, &ng);
  double get = sw_clock_s() - t0;
  sw_archive_free_passages(got, ng);
  t0 = sw_clock_s();
  size_t nall = 0;
  sw_archive_get_passages(&ctx, a, 0, NULL, &got, &nall);
  double get_all = sw_clock_s() - t0;
  sw_archive_free_passages(got, nall);
  sw_archive_close(a);
  /* the same passages in one enclosing transaction (one HDF5 file) */
  path_in(path, sizeof path, "timing2.db");
  if (!CHECK_SETUP(sw_archive_open(&ctx, path, &a), ctx.msg)) {
    for (size_t k = 0; k < n; k++)
      sw_features_destroy(f[k]);
    free(f);
    return;
  }
  t0 = sw_clock_s();
  sw_archive_begin(&ctx, a);
  for (size_t k = 0; k < n; k++) {
    char text[32];
    snprintf(text, sizeof text, "t%zu", k);
    sha_of(text, sha);
    sw_archive_put_passage(&ctx, a, f[k], "x.h5", sha);
  }
  sw_archive_commit(&ctx, a);
  double batch = sw_clock_s() - t0;
  printf(
      "timing: put_passage (32 sensors, 5 positions): %.1f us each, %.1f us inside one transaction, %.1f us "
      "again (no-op); get_passages of %zu: %.2f ms, of %zu: %.2f ms\n",
      1e6 * put / (double)n, 1e6 * batch / (double)n, 1e6 * again / (double)n, ng, 1e3 * get, nall,
      1e3 * get_all);
  for (size_t k = 0; k < n; k++)
    sw_features_destroy(f[k]);
  free(f);
  sw_archive_close(a);
}

/* Influence-line sums (schema 8): stored with a passage and read back for a baseline
 * (a period, and a range of periods) bit for bit, NaN of an unusable sensor included;
 * a passage without sums has no row; the weighed mass comes with them. */
static void test_infl_sums(void) {
  char path[512], sha[2][65];
  path_in(path, sizeof path, "infl.db");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, path, &a) == SW_OK);
  if (!a) return;
  sw_passage_features_t *f = make_passage("I-1", 2, utc("2026-11-05T01:00:00Z"), 3, 2, 11);
  sw_passage_features_t *g = make_passage("I-2", 2, utc("2026-11-05T02:00:00Z"), 3, 2, 12);
  f->train_mass_kg = 408123.5;
  CHECK(sw_infl_sums_create(&ctx, 4, 3, &f->infl) == SW_OK);
  sw_infl_sums_t *m = f->infl;
  if (m) {
    m->nominal_kN = 4001.25, m->n_eff = 130.5, m->n_obs = 321;
    for (size_t i = 0; i < 4; i++) {
      m->node_m[i] = -0.55 + 10.2 * (double)i;
      for (size_t j = 0; j < 4; j++)
        m->A[i * 4 + j] = m->A[j * 4 + i] = 1.0 / (1.0 + (double)(i + j)) + (i == j);
    }
    for (size_t j = 0; j < 3; j++) {
      snprintf(m->sensor[j], SW_ID_MAX, "S%02zu", j + 1);
      for (size_t i = 0; i < 4; i++)
        m->b[j * 4 + i] = j == 1 ? NAN : 0.1 * (double)(j * 4 + i) - 0.3;
      m->yy[j] = j == 1 ? NAN : 2.0 + (double)j;
      m->mb[j] = j == 1 ? NAN : -0.0;
      m->mm[j] = j == 1 ? NAN : 5e-324;
    }
  }
  sha_of("infl 1", sha[0]);
  sha_of("infl 2", sha[1]);
  CHECK(sw_archive_put_passage(&ctx, a, f, "i1.csv", sha[0]) == SW_OK);
  CHECK(sw_archive_put_passage(&ctx, a, g, "i2.csv", sha[1]) == SW_OK);
  for (int q = 0; q < 2; q++) {
    sw_infl_sums_t **got = NULL;
    size_t n = 0;
    CHECK(sw_archive_get_baseline_infl_sums(&ctx, a, 2, q ? "2026-10..2026-12" : "2026-11", &got, &n) ==
          SW_OK);
    CHECK(n == 1);
    if (n == 1 && m) {
      const sw_infl_sums_t *r = got[0];
      CHECK(r->n_nodes == 4 && r->n_sensors == 3);
      CHECK(r->nominal_kN == m->nominal_kN && r->n_eff == m->n_eff && r->n_obs == m->n_obs);
      CHECK_REL(r->weighed_kN, 408123.5 * SW_GRAVITY_MPS2 / 1e3, 1e-15);
      CHECK(memcmp(r->node_m, m->node_m, 4 * sizeof(double)) == 0);
      CHECK(memcmp(r->A, m->A, 16 * sizeof(double)) == 0);
      CHECK(memcmp(r->b, m->b, 12 * sizeof(double)) == 0);
      CHECK(memcmp(r->yy, m->yy, 3 * sizeof(double)) == 0);
      CHECK(memcmp(r->mb, m->mb, 3 * sizeof(double)) == 0 && signbit(r->mb[0]));
      CHECK(memcmp(r->mm, m->mm, 3 * sizeof(double)) == 0);
      CHECK_STR(r->sensor[2], "S03");
    }
    sw_archive_free_infl_sums(got, n);
  }
  sw_infl_sums_t **none = NULL;
  size_t nn = 9;
  CHECK(sw_archive_get_baseline_infl_sums(&ctx, a, 1, "2026-11", &none, &nn) == SW_OK && nn == 0);
  sw_archive_free_infl_sums(none, nn);
  sw_features_destroy(f);
  sw_features_destroy(g);
  sw_archive_close(a);
}

int main(void) {
  snprintf(tmpdir, sizeof tmpdir, "/tmp/sw-test-archive-XXXXXX");
  if (!mkdtemp(tmpdir)) {
    perror("mkdtemp");
    return 1;
  }
  setenv("SOURCE_DATE_EPOCH", "1793750400", 1);
  test_features_create();
  test_sha256();
  test_create_reopen();
  test_round_trip();
  test_layout_aux();
  test_infl_sums();
  test_migrate_v2();
  test_migrate_v3();
  test_find_hash();
  test_duplicate_passage();
  test_queries();
  test_bad_passages();
  test_transactions();
  test_refusals();
  test_crash_safety();
  test_two_writers();
  const char *t = getenv("SW_ARCHIVE_TIMING");
  if (t && *t == '1') timings();
  /* clean up the folder (named files only) */
  static const char *const dbs[] = {"create.db",    "empty.db",   "roundtrip.db", "hash.db",    "dup.db",
                                    "queries.db",   "bad.db",     "tx.db",        "newer.db",   "other.db",
                                    "other-app.db", "corrupt.db", "crash.db",     "writers.db", "timing.db",
                                    "timing2.db",   "layout.db",  "v2.db",        "infl.db"};
  char p[512];
  for (size_t k = 0; k < sizeof dbs / sizeof *dbs; k++) {
    path_in(p, sizeof p, dbs[k]);
    remove_archive(p);
  }
  path_in(p, sizeof p, "abc.txt");
  remove(p);
  path_in(p, sizeof p, "record.csv");
  remove(p);
  rmdir(tmpdir);
  return check_summary();
}
