/* The archive: one SQLite database (WAL journal) holding every ingested passage with
 * its features, the files it came from (keyed by content hash), rejections and the
 * monitoring periods, under a versioned schema migrated forward on open. */
#include <errno.h>
#include <glib.h>
#include <math.h>
#include <openssl/evp.h>
#include <sqlite3.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sw_io.h"

/* PRAGMA application_id of a strainwatch archive: "SWAR". */
#define SW_ARCHIVE_APP_ID 0x53574152

/* ---- the schema ----
 * Floating-point columns are declared ANY in STRICT tables, not REAL: SQLite stores
 * an integral value of a REAL column as an integer and so turns -0.0 into +0.0;
 * an ANY column keeps the 8-byte double as given, so every double reads back bit
 * for bit. NAN is stored as NULL (SQLite has no NaN) and read back as NAN. The CHECKs
 * keep those columns to reals and NULLs. Arrays (axle positions, profiles) are BLOBs
 * of little-endian IEEE 754 float64, exact including NaN payloads. */

/* clang-format off */
#define F64(col) col " ANY CHECK (typeof(" col ") IN ('real', 'null'))"

static const char *const schema_v1[] = {
    "CREATE TABLE meta(\n"
    "  key   TEXT PRIMARY KEY,\n"
    "  value TEXT NOT NULL\n"
    ") STRICT;\n",
    "CREATE TABLE schema_migrations(\n"
    "  version     INTEGER PRIMARY KEY,\n"
    "  description TEXT NOT NULL,\n"
    "  applied_by  TEXT NOT NULL,\n" /* strainwatch version */
    "  applied_s   INTEGER NOT NULL\n"
    ") STRICT;\n",
    /* every file ever ingested, by content: a renamed copy is found by its hash */
    "CREATE TABLE files(\n"
    "  sha256           TEXT PRIMARY KEY CHECK (length(sha256) = 64),\n"
    "  path             TEXT NOT NULL,\n" /* where it was first seen */
    "  first_ingested_s INTEGER NOT NULL\n"
    ") STRICT;\n",
    "CREATE TABLE periods(\n"
    "  id      TEXT PRIMARY KEY,\n"
    "  unit    TEXT NOT NULL CHECK (unit IN ('month', 'week', 'day')),\n"
    "  start_s INTEGER NOT NULL,\n"
    "  end_s   INTEGER NOT NULL CHECK (end_s > start_s)\n"
    ") STRICT;\n",
    "CREATE TABLE passages(\n"
    "  id              INTEGER PRIMARY KEY,\n"
    "  bridge          TEXT NOT NULL CHECK (bridge <> ''),\n"
    "  span            INTEGER NOT NULL CHECK (span >= 1),\n"
    "  passage         TEXT NOT NULL CHECK (passage <> ''),\n"
    "  start_utc       TEXT NOT NULL,\n"
    "  start_s         INTEGER NOT NULL,\n"
    "  period          TEXT NOT NULL REFERENCES periods(id),\n"
    "  declared_train  TEXT NOT NULL,\n" /* '' if the record did not say */
    "  " F64("declared_speed_mps") ",\n"
    "  train           TEXT NOT NULL,\n" /* identified; '' if none matched */
    "  " F64("train_match") ",\n"
    "  train_disagrees INTEGER NOT NULL CHECK (train_disagrees IN (0, 1)),\n"
    "  " F64("speed_mps") ",\n"
    "  direction       INTEGER NOT NULL CHECK (direction IN (-1, 0, 1)),\n"
    "  n_axles         INTEGER NOT NULL CHECK (n_axles BETWEEN 0 AND 128),\n"
    "  axle_m          BLOB NOT NULL CHECK (length(axle_m) = 8 * n_axles),\n"
    "  " F64("load_index") ",\n"
    "  " F64("t_enter_s") ",\n"
    "  " F64("t_leave_s") ",\n"
    "  " F64("f1_hz") ",\n"
    "  " F64("damping_ratio") ",\n"
    "  " F64("free_snr_db") ",\n"
    "  free_weak       INTEGER NOT NULL CHECK (free_weak IN (0, 1)),\n"
    "  n_ref           INTEGER NOT NULL CHECK (n_ref BETWEEN 0 AND 8),\n"
    "  n_sensors       INTEGER NOT NULL CHECK (n_sensors >= 0),\n"
    "  source_path     TEXT NOT NULL,\n"
    "  sha256          TEXT NOT NULL REFERENCES files(sha256),\n"
    "  status          TEXT NOT NULL DEFAULT 'ok',\n" /* for later issues: 'ok', 'excluded', ... */
    "  ingested_s      INTEGER NOT NULL,\n"
    "  UNIQUE (bridge, span, passage)\n"
    ") STRICT;\n",
    "CREATE INDEX passages_by_span_period ON passages(span, period, start_s);\n",
    "CREATE INDEX passages_by_period ON passages(period, start_s);\n",
    "CREATE INDEX passages_by_sha256 ON passages(sha256);\n",
    "CREATE TABLE sensor_features(\n"
    "  passage_id INTEGER NOT NULL REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  idx        INTEGER NOT NULL CHECK (idx >= 0),\n" /* position in the passage's sensor list */
    "  sensor     TEXT NOT NULL CHECK (sensor <> ''),\n"
    "  faulty     INTEGER NOT NULL CHECK (faulty IN (0, 1)),\n"
    "  fault      TEXT NOT NULL,\n" /* why, '' if not faulty */
    "  " F64("peak_ue") ",\n"
    "  " F64("mode_amp") ",\n"
    "  " F64("mode_phase_rad") ",\n"
    "  PRIMARY KEY (passage_id, idx),\n"
    "  UNIQUE (passage_id, sensor)\n"
    ") STRICT, WITHOUT ROWID;\n",
    "CREATE VIEW faulty_sensors AS\n"
    "  SELECT p.bridge, p.span, p.passage, p.period, p.start_s, s.sensor, s.fault\n"
    "  FROM sensor_features s JOIN passages p ON p.id = s.passage_id WHERE s.faulty = 1;\n",
    /* strain at each sensor with the first axle at reference position ref_pos
     * (fraction of the span): n_sensors float64 in the order of sensor_features.idx */
    "CREATE TABLE profiles(\n"
    "  passage_id INTEGER NOT NULL REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  ref_index  INTEGER NOT NULL CHECK (ref_index >= 0),\n"
    "  ref_pos    ANY NOT NULL CHECK (typeof(ref_pos) = 'real'),\n"
    "  strain_ue  BLOB NOT NULL,\n"
    "  PRIMARY KEY (passage_id, ref_index)\n"
    ") STRICT, WITHOUT ROWID;\n",
    "CREATE TABLE rejections(\n"
    "  id         INTEGER PRIMARY KEY,\n"
    "  sha256     TEXT NOT NULL REFERENCES files(sha256),\n"
    "  path       TEXT NOT NULL,\n"
    "  reason     TEXT NOT NULL,\n"
    "  rejected_s INTEGER NOT NULL,\n"
    "  UNIQUE (sha256, reason)\n"
    ") STRICT;\n",
    /* room for the calibration and assessment issues; their migrations may add
     * columns */
    "CREATE TABLE baselines(\n"
    "  id        TEXT NOT NULL,\n"
    "  bridge    TEXT NOT NULL,\n"
    "  span      INTEGER NOT NULL,\n"
    "  created_s INTEGER NOT NULL,\n"
    "  passages  INTEGER NOT NULL DEFAULT 0,\n"
    "  " F64("f1_hz") ",\n"
    "  " F64("damping_ratio") ",\n"
    "  note      TEXT NOT NULL DEFAULT '',\n"
    "  PRIMARY KEY (id, bridge, span)\n"
    ") STRICT;\n",
    "CREATE TABLE baseline_periods(\n"
    "  baseline TEXT NOT NULL,\n"
    "  bridge   TEXT NOT NULL,\n"
    "  span     INTEGER NOT NULL,\n"
    "  period   TEXT NOT NULL REFERENCES periods(id),\n"
    "  PRIMARY KEY (baseline, bridge, span, period),\n"
    "  FOREIGN KEY (baseline, bridge, span) REFERENCES baselines(id, bridge, span) ON DELETE CASCADE\n"
    ") STRICT, WITHOUT ROWID;\n",
    "CREATE TABLE calibrations(\n"
    "  id         INTEGER PRIMARY KEY,\n"
    "  baseline   TEXT NOT NULL,\n"
    "  bridge     TEXT NOT NULL,\n"
    "  span       INTEGER NOT NULL,\n"
    "  created_s  INTEGER NOT NULL,\n"
    "  method     TEXT NOT NULL,\n"
    "  parameters TEXT NOT NULL DEFAULT '{}',\n" /* JSON: the updated model parameters */
    "  " F64("objective") ",\n"
    "  beta_alpha BLOB,\n" /* the beta(alpha) curve: (alpha, beta) pairs of little-endian float64 */
    "  FOREIGN KEY (baseline, bridge, span) REFERENCES baselines(id, bridge, span)\n"
    ") STRICT;\n",
    "CREATE TABLE assessments(\n"
    "  id                INTEGER PRIMARY KEY,\n"
    "  bridge            TEXT NOT NULL,\n"
    "  span              INTEGER NOT NULL,\n"
    "  period            TEXT NOT NULL REFERENCES periods(id),\n"
    "  baseline          TEXT NOT NULL,\n"
    "  created_s         INTEGER NOT NULL,\n"
    "  passages_used     INTEGER NOT NULL,\n"
    "  passages_rejected INTEGER NOT NULL,\n"
    "  condition         TEXT NOT NULL CHECK (condition IN ('good', 'watch', 'alert')),\n"
    "  result            TEXT NOT NULL,\n" /* the span's assessment JSON (README, The archive) */
    "  UNIQUE (bridge, span, period, baseline)\n"
    ") STRICT;\n",
    NULL};
/* clang-format on */

/* version 2: the strain area of a sensor in a passage (locating degradation by an
 * integral that does not depend on where the axles stand) */
static const char *const schema_v2[] = {
    "ALTER TABLE sensor_features ADD COLUMN area_ue_s ANY CHECK (typeof(area_ue_s) IN ('real', 'null'));\n",
    /* the largest mid-span deflection of the passage from its strain history (m) */
    "ALTER TABLE passages ADD COLUMN d_max_m ANY CHECK (typeof(d_max_m) IN ('real', 'null'));\n",
    /* the span and period of a rejected record when its header could be read */
    "ALTER TABLE rejections ADD COLUMN span INTEGER;\n", "ALTER TABLE rejections ADD COLUMN period TEXT;\n",
    "CREATE INDEX rejections_by_span_period ON rejections(span, period);\n",
    /* the reports written (strainwatch run): a span's period needs a new one when a
     * passage newer than last_passage_id arrived */
    "CREATE TABLE reports(\n"
    "  bridge          TEXT NOT NULL,\n"
    "  span            INTEGER NOT NULL,\n"
    "  period          TEXT NOT NULL REFERENCES periods(id),\n"
    "  last_passage_id INTEGER NOT NULL,\n"
    "  written_s       INTEGER NOT NULL,\n"
    "  PRIMARY KEY (bridge, span, period)\n"
    ") STRICT, WITHOUT ROWID;\n",
    NULL};

/* version 3 (issue 16, trains in no library): the speed's uncertainty and how train,
 * speed and axles were found; the measured layout of a passage, axle by axle (bogie,
 * vehicle, static load; the positions repeat passages.axle_m, which stays what is
 * read, for queries); the channels of other kinds than strain, per passage */
/* clang-format off */
static const char *const schema_v3[] = {
    "ALTER TABLE passages ADD COLUMN " F64("speed_u_mps") ";\n",
    "ALTER TABLE passages ADD COLUMN method TEXT NOT NULL DEFAULT '';\n",
    "ALTER TABLE passages ADD COLUMN n_vehicles INTEGER NOT NULL DEFAULT 0 CHECK (n_vehicles BETWEEN 0 AND 128);\n",
    "ALTER TABLE passages ADD COLUMN n_aux INTEGER NOT NULL DEFAULT 0 CHECK (n_aux >= 0);\n",
    "CREATE TABLE axles(\n"
    "  passage_id INTEGER NOT NULL REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  idx        INTEGER NOT NULL CHECK (idx BETWEEN 0 AND 127),\n" /* 0: the first axle */
    "  " F64("position_m") ",\n" /* behind the first axle */
    "  bogie      INTEGER NOT NULL CHECK (bogie BETWEEN 0 AND 255),\n"   /* 0-based over the train */
    "  vehicle    INTEGER NOT NULL CHECK (vehicle BETWEEN 0 AND 255),\n" /* 0-based */
    "  " F64("load_N") ",\n" /* measured static axle load; NULL: not measured */
    "  PRIMARY KEY (passage_id, idx)\n"
    ") STRICT, WITHOUT ROWID;\n",
    "CREATE TABLE aux_features(\n"
    "  passage_id   INTEGER NOT NULL REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  idx          INTEGER NOT NULL CHECK (idx >= 0),\n" /* position in the passage's aux list */
    "  channel      TEXT NOT NULL CHECK (channel <> ''),\n"
    "  kind         TEXT NOT NULL CHECK (kind IN ('displacement', 'temperature', 'acceleration')),\n"
    "  " F64("peak") ",\n"
    "  " F64("mean") ",\n"
    "  " F64("quiet_median") ",\n"
    "  PRIMARY KEY (passage_id, idx),\n"
    "  UNIQUE (passage_id, channel)\n"
    ") STRICT, WITHOUT ROWID;\n",
    NULL};
/* clang-format on */

/* version 4 (issue 17, seasons): the girder's temperature of each passage and where it
 * came from ('header': the record's temperature_c; 'channels': the median of its
 * temperature channels' quiet parts; '': not measured) */
/* clang-format off */
static const char *const schema_v4[] = {
    "ALTER TABLE passages ADD COLUMN " F64("temperature_c") ";\n",
    "ALTER TABLE passages ADD COLUMN temperature_source TEXT NOT NULL DEFAULT '' "
    "CHECK (temperature_source IN ('', 'header', 'channels'));\n",
    NULL};
/* clang-format on */

/* version 5 (issue 20, fatigue): per passage and configured detail, how its stress was
 * had and whether it could be counted, and the rainflow histogram of its stress ranges
 * (sw_fatigue_counts_t: the bins with a count, each with its count and the sum of its
 * ranges) */
/* clang-format off */
static const char *const schema_v5[] = {
    "ALTER TABLE passages ADD COLUMN n_fatigue INTEGER NOT NULL DEFAULT 0 CHECK (n_fatigue >= 0);\n",
    "CREATE TABLE fatigue_counts(\n"
    "  passage_id    INTEGER NOT NULL REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  idx           INTEGER NOT NULL CHECK (idx >= 0),\n" /* position in the passage's detail list */
    "  detail        TEXT NOT NULL CHECK (detail <> ''),\n"
    "  counted       INTEGER NOT NULL CHECK (counted IN (0, 1)),\n"
    "  path          TEXT NOT NULL,\n"
    "  cycles        ANY NOT NULL CHECK (typeof(cycles) = 'real' AND cycles >= 0),\n"
    "  max_range_MPa ANY NOT NULL CHECK (typeof(max_range_MPa) = 'real' AND max_range_MPa >= 0),\n"
    "  PRIMARY KEY (passage_id, idx),\n"
    "  UNIQUE (passage_id, detail)\n"
    ") STRICT, WITHOUT ROWID;\n",
    "CREATE TABLE fatigue_bins(\n"
    "  passage_id    INTEGER NOT NULL,\n"
    "  idx           INTEGER NOT NULL,\n"
    "  bin           INTEGER NOT NULL CHECK (bin BETWEEN 0 AND 239),\n" /* SW_FATIGUE_BINS - 1 */
    "  count         ANY NOT NULL CHECK (typeof(count) = 'real' AND count > 0),\n"
    "  range_sum_MPa ANY NOT NULL CHECK (typeof(range_sum_MPa) = 'real' AND range_sum_MPa >= 0),\n"
    "  PRIMARY KEY (passage_id, idx, bin),\n"
    "  FOREIGN KEY (passage_id, idx) REFERENCES fatigue_counts(passage_id, idx) ON DELETE CASCADE\n"
    ") STRICT, WITHOUT ROWID;\n",
    NULL};
/* clang-format on */
_Static_assert(SW_FATIGUE_BINS == 240, "fatigue_bins.bin's CHECK");

/* version 6 (issue 21, weighing): each passage's weighed train mass and its standard
 * uncertainty, how many of its bogies' axle pairs the data could not tell apart;
 * each axle's load uncertainty */
/* clang-format off */
static const char *const schema_v6[] = {
    "ALTER TABLE passages ADD COLUMN " F64("train_mass_kg") ";\n",
    "ALTER TABLE passages ADD COLUMN " F64("train_mass_u_kg") ";\n",
    "ALTER TABLE passages ADD COLUMN weigh_bogies_joined INTEGER NOT NULL DEFAULT 0 "
    "CHECK (weigh_bogies_joined >= 0);\n",
    "ALTER TABLE axles ADD COLUMN " F64("load_u_N") ";\n",
    NULL};
/* clang-format on */

/* version 7 (issue 21): each weighed vehicle's mass uncertainty (its mass is the sum
 * of its axles' loads; the loads of a vehicle are correlated, so its uncertainty is
 * not theirs summed) */
/* clang-format off */
static const char *const schema_v7[] = {
    "CREATE TABLE vehicles(\n"
    "  passage_id INTEGER NOT NULL REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  idx        INTEGER NOT NULL CHECK (idx BETWEEN 0 AND 63),\n" /* 0-based over the train */
    "  " F64("mass_u_kg") ",\n" /* NULL: not weighed */
    "  PRIMARY KEY (passage_id, idx)\n"
    ") STRICT, WITHOUT ROWID;\n",
    NULL};
/* clang-format on */
_Static_assert(SW_MAX_VEHICLES == 64, "vehicles.idx's CHECK");

/* version 8 (issue 21): each identified train's passage's influence-line sums
 * (sw_infl_sums_t), for the calibration of the weighing's influence lines from the
 * baseline. BLOBs of little-endian IEEE 754 float64: nodes_m K values, A its upper
 * triangle row by row (K(K+1)/2), b n_sensors × K, yy, mb and mm n_sensors each (NaN:
 * the sensor unusable in the passage); sensors the ids, comma-separated, in that
 * order */
/* clang-format off */
static const char *const schema_v8[] = {
    "CREATE TABLE influence_sums(\n"
    "  passage_id INTEGER PRIMARY KEY REFERENCES passages(id) ON DELETE CASCADE,\n"
    "  " F64("nominal_kN") ",\n"
    "  " F64("n_eff") ",\n"
    "  " F64("n_obs") ",\n"
    "  n_nodes    INTEGER NOT NULL CHECK (n_nodes > 0),\n"
    "  n_sensors  INTEGER NOT NULL CHECK (n_sensors >= 0),\n"
    "  sensors    TEXT NOT NULL,\n"
    "  nodes_m    BLOB NOT NULL,\n"
    "  A          BLOB NOT NULL,\n"
    "  b          BLOB NOT NULL,\n"
    "  yy         BLOB NOT NULL,\n"
    "  mb         BLOB NOT NULL,\n"
    "  mm         BLOB NOT NULL\n"
    ") STRICT;\n",
    NULL};
/* clang-format on */

/* version 9 (issue 24, telling someone): what run told about — one row per event
 * notified (a span's condition changed, a gauge needs attention), with what the
 * command and the mail came to, so a rerun tells nobody twice */
/* clang-format off */
static const char *const schema_v9[] = {
    "CREATE TABLE notifications(\n"
    "  id            INTEGER PRIMARY KEY,\n"
    "  kind          TEXT NOT NULL CHECK (kind IN ('condition', 'gauge')),\n"
    "  bridge        TEXT NOT NULL,\n"
    "  span          INTEGER NOT NULL,\n"
    "  period        TEXT NOT NULL,\n"
    "  sensor        TEXT NOT NULL DEFAULT '',\n"
    "  old_condition TEXT NOT NULL DEFAULT '',\n"
    "  new_condition TEXT NOT NULL DEFAULT '',\n"
    "  reasons       TEXT NOT NULL DEFAULT '',\n"
    "  command       TEXT NOT NULL DEFAULT '',\n"
    "  mail          TEXT NOT NULL DEFAULT '',\n"
    "  notified_s    INTEGER NOT NULL\n"
    ") STRICT;\n",
    "CREATE INDEX notifications_event ON notifications(bridge, span, period, kind, sensor);\n",
    NULL};
/* clang-format on */

/* version 10 (issue 24, the gauges' health): each gauge's zero level and noise in the
 * quiet record of a passage; older rows NULL (not measured) */
static const char *const schema_v10[] = {
    "ALTER TABLE sensor_features ADD COLUMN " F64("offset_ue") " DEFAULT NULL;\n",
    "ALTER TABLE sensor_features ADD COLUMN " F64("noise_ue") " DEFAULT NULL;\n", NULL};

/* version 11 (issue 16): a measured axle's spacing from the one before, its standard
 * uncertainty; older rows and known trains' NULL (not estimated) */
static const char *const schema_v11[] = {
    "ALTER TABLE axles ADD COLUMN " F64("spacing_u_m") " DEFAULT NULL;\n", NULL};

/* Version 3's data step: every passage archived before gets its axle rows from
 * passages.axle_m (no layout, loads not measured), so each passage has n_axles of
 * them whatever version stored it. Inside the migration's transaction. */
static sw_status_t migrate_axles_v3(sw_ctx_t *ctx, sw_archive_t *a);

/* The migrations, in order: entry i takes the archive from version i to i + 1. A
 * later issue appends a step (ALTER TABLE, CREATE TABLE, data conversion) and bumps
 * SW_ARCHIVE_SCHEMA_VERSION. Each runs in its own transaction. */
typedef struct migration {
  const char *description;
  const char *const *sql;                             /* statements, NULL-terminated */
  sw_status_t (*convert)(sw_ctx_t *, sw_archive_t *); /* after the statements; NULL: none */
} migration_t;

static const migration_t migrations[] = {
    {"files, periods, passages, sensor features, profiles, rejections; room for baselines, calibrations, "
     "assessments",
     schema_v1, NULL},
    {"sensor_features.area_ue_s: quasi-static strain integrated over the passage; passages.d_max_m: largest "
     "mid-span deflection from the strain history; rejections.span, period; reports",
     schema_v2, NULL},
    {"passages.speed_u_mps, method, n_vehicles, n_aux; axles: each axle's position, bogie, vehicle and "
     "measured load; aux_features: displacement, temperature and acceleration channels per passage",
     schema_v3, migrate_axles_v3},
    {"passages.temperature_c, temperature_source: the girder's measured temperature", schema_v4, NULL},
    {"passages.n_fatigue; fatigue_counts, fatigue_bins: each configured detail's stress path and rainflow "
     "histogram per passage",
     schema_v5, NULL},
    {"passages.train_mass_kg, train_mass_u_kg, weigh_bogies_joined; axles.load_u_N: every passage weighed",
     schema_v6, NULL},
    {"vehicles: each weighed vehicle's mass uncertainty", schema_v7, NULL},
    {"influence_sums: each identified train's passage's influence-line normal equations", schema_v8, NULL},
    {"notifications: what run told about (condition changes, gauges needing attention)", schema_v9, NULL},
    {"sensor_features.offset_ue, noise_ue: each gauge's zero level and quiet-record noise", schema_v10, NULL},
    {"axles.spacing_u_m: a measured axle's spacing uncertainty", schema_v11, NULL},
};

_Static_assert(sizeof migrations / sizeof migrations[0] == SW_ARCHIVE_SCHEMA_VERSION,
               "one migration per schema version");

/* Tables (and views) sw_archive_count may count. */
static const char *const count_tables[] = {
    "files",         "periods",           "passages",     "sensor_features",  "faulty_sensors",
    "profiles",      "rejections",        "baselines",    "baseline_periods", "calibrations",
    "assessments",   "schema_migrations", "meta",         "reports",          "axles",
    "aux_features",  "fatigue_counts",    "fatigue_bins", "vehicles",         "influence_sums",
    "notifications",
};

/* ---- cached statements ---- */

enum {
  ST_BEGIN,
  ST_BEGIN_READ,
  ST_COMMIT,
  ST_ROLLBACK,
  ST_SAVEPOINT,
  ST_RELEASE,
  ST_ROLLBACK_TO,
  ST_FIND_PASSAGE,
  ST_INSERT_FILE,
  ST_INSERT_PERIOD,
  ST_INSERT_PASSAGE,
  ST_INSERT_SENSOR,
  ST_INSERT_PROFILE,
  ST_INSERT_AXLE,
  ST_INSERT_VEHICLE,
  ST_INSERT_AUX,
  ST_INSERT_FATIGUE,
  ST_INSERT_FATIGUE_BIN,
  ST_INSERT_REJECTION,
  ST_FIND_HASH,
  ST_GET_ALL,
  ST_GET_SPAN,
  ST_GET_PERIOD,
  ST_GET_SPAN_PERIOD,
  ST_GET_SPAN_TIME,
  ST_GET_SENSORS,
  ST_GET_PROFILES,
  ST_GET_AXLES,
  ST_GET_VEHICLES,
  ST_GET_AUX,
  ST_GET_FATIGUE,
  ST_GET_FATIGUE_BINS,
  ST_SUM_FATIGUE,
  ST_SUM_FATIGUE_BINS,
  ST_GET_BY_PASSAGE,
  ST_LIST_PERIODS,
  ST_INSERT_INFL,
  ST_GET_INFL_PERIOD,
  ST_GET_INFL_TIME,
  ST_COUNT
};

#define PASSAGE_COLUMNS                                                                                      \
  "id, passage, bridge, span, start_utc, start_s, period, declared_train, declared_speed_mps, train, "       \
  "train_match, train_disagrees, speed_mps, direction, n_axles, axle_m, load_index, t_enter_s, t_leave_s, "  \
  "f1_hz, damping_ratio, free_snr_db, free_weak, n_ref, n_sensors, d_max_m, speed_u_mps, method, "           \
  "n_vehicles, n_aux, temperature_c, temperature_source, n_fatigue, train_mass_kg, train_mass_u_kg, "        \
  "weigh_bogies_joined FROM passages "
#define PASSAGE_ORDER " ORDER BY start_s, passage, bridge, span"

static const char *const stmt_sql[ST_COUNT] = {
    [ST_BEGIN] = "BEGIN IMMEDIATE",
    [ST_BEGIN_READ] = "BEGIN",
    [ST_COMMIT] = "COMMIT",
    [ST_ROLLBACK] = "ROLLBACK",
    [ST_SAVEPOINT] = "SAVEPOINT sw_put",
    [ST_RELEASE] = "RELEASE sw_put",
    [ST_ROLLBACK_TO] = "ROLLBACK TO sw_put",
    [ST_FIND_PASSAGE] =
        "SELECT sha256, source_path FROM passages WHERE bridge = ?1 AND span = ?2 AND passage = ?3",
    [ST_INSERT_FILE] = "INSERT INTO files(sha256, path, first_ingested_s) VALUES (?1, ?2, ?3) "
                       "ON CONFLICT (sha256) DO NOTHING",
    [ST_INSERT_PERIOD] = "INSERT INTO periods(id, unit, start_s, end_s) VALUES (?1, ?2, ?3, ?4) "
                         "ON CONFLICT (id) DO NOTHING",
    [ST_INSERT_PASSAGE] =
        "INSERT INTO passages(bridge, span, passage, start_utc, start_s, period, declared_train, "
        "declared_speed_mps, train, train_match, train_disagrees, speed_mps, direction, n_axles, axle_m, "
        "load_index, t_enter_s, t_leave_s, f1_hz, damping_ratio, free_snr_db, free_weak, n_ref, n_sensors, "
        "source_path, sha256, ingested_s, d_max_m, speed_u_mps, method, n_vehicles, n_aux, temperature_c, "
        "temperature_source, n_fatigue, train_mass_kg, train_mass_u_kg, weigh_bogies_joined) VALUES (?1, ?2, "
        "?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, "
        "?24, "
        "?25, ?26, ?27, ?28, ?29, ?30, ?31, ?32, ?33, ?34, ?35, ?36, ?37, ?38)",
    [ST_INSERT_SENSOR] =
        "INSERT INTO sensor_features(passage_id, idx, sensor, faulty, fault, peak_ue, mode_amp, "
        "mode_phase_rad, area_ue_s, offset_ue, noise_ue) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, "
        "?11)",
    [ST_INSERT_PROFILE] =
        "INSERT INTO profiles(passage_id, ref_index, ref_pos, strain_ue) VALUES (?1, ?2, ?3, ?4)",
    [ST_INSERT_AXLE] =
        "INSERT INTO axles(passage_id, idx, position_m, bogie, vehicle, load_N, load_u_N, spacing_u_m) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
    [ST_INSERT_AUX] = "INSERT INTO aux_features(passage_id, idx, channel, kind, peak, mean, quiet_median) "
                      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
    [ST_INSERT_FATIGUE] = "INSERT INTO fatigue_counts(passage_id, idx, detail, counted, path, cycles, "
                          "max_range_MPa) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
    [ST_INSERT_FATIGUE_BIN] = "INSERT INTO fatigue_bins(passage_id, idx, bin, count, range_sum_MPa) "
                              "VALUES (?1, ?2, ?3, ?4, ?5)",
    [ST_INSERT_REJECTION] = "INSERT INTO rejections(sha256, path, reason, rejected_s, span, period) VALUES "
                            "(?1, ?2, ?3, ?4, ?5, ?6) "
                            "ON CONFLICT (sha256, reason) DO NOTHING",
    [ST_FIND_HASH] = "SELECT (SELECT p.passage FROM passages p WHERE p.sha256 = f.sha256 "
                     "ORDER BY p.start_s, p.passage LIMIT 1) FROM files f WHERE f.sha256 = ?1",
    [ST_GET_ALL] = "SELECT " PASSAGE_COLUMNS PASSAGE_ORDER,
    [ST_GET_SPAN] = "SELECT " PASSAGE_COLUMNS "WHERE span = ?1" PASSAGE_ORDER,
    [ST_GET_PERIOD] = "SELECT " PASSAGE_COLUMNS "WHERE period = ?2" PASSAGE_ORDER,
    [ST_GET_SPAN_PERIOD] = "SELECT " PASSAGE_COLUMNS "WHERE span = ?1 AND period = ?2" PASSAGE_ORDER,
    [ST_GET_SPAN_TIME] =
        "SELECT " PASSAGE_COLUMNS "WHERE span = ?1 AND start_s >= ?3 AND start_s < ?4" PASSAGE_ORDER,
    [ST_GET_SENSORS] = "SELECT idx, sensor, faulty, fault, peak_ue, mode_amp, mode_phase_rad, area_ue_s, "
                       "offset_ue, noise_ue FROM sensor_features WHERE passage_id = ?1 ORDER BY idx",
    [ST_GET_PROFILES] =
        "SELECT ref_index, ref_pos, strain_ue FROM profiles WHERE passage_id = ?1 ORDER BY ref_index",
    [ST_INSERT_VEHICLE] = "INSERT INTO vehicles(passage_id, idx, mass_u_kg) VALUES (?1, ?2, ?3)",
    [ST_GET_VEHICLES] = "SELECT idx, mass_u_kg FROM vehicles WHERE passage_id = ?1 ORDER BY idx",
    [ST_GET_AXLES] =
        "SELECT idx, bogie, vehicle, load_N, load_u_N, spacing_u_m FROM axles WHERE passage_id = ?1 ORDER BY "
        "idx",
    [ST_GET_AUX] = "SELECT idx, channel, kind, peak, mean, quiet_median FROM aux_features "
                   "WHERE passage_id = ?1 ORDER BY idx",
    [ST_GET_FATIGUE] = "SELECT idx, detail, counted, path, cycles, max_range_MPa FROM fatigue_counts "
                       "WHERE passage_id = ?1 ORDER BY idx",
    [ST_GET_FATIGUE_BINS] = "SELECT idx, bin, count, range_sum_MPa FROM fatigue_bins WHERE passage_id = ?1 "
                            "ORDER BY idx, bin",
    /* a detail's counts over the passages of span ?1 in period ?3 (?4 = 0) or in every
     * period that starts no later than it (?4 = 1) */
    [ST_SUM_FATIGUE] =
        "SELECT count(*), total(c.counted), total(c.cycles), max(c.max_range_MPa) "
        "FROM fatigue_counts c JOIN passages p ON p.id = c.passage_id "
        "WHERE p.span = ?1 AND c.detail = ?2 AND (CASE WHEN ?4 THEN p.period IN "
        "(SELECT id FROM periods WHERE start_s <= (SELECT start_s FROM periods WHERE id = ?3)) "
        "ELSE p.period = ?3 END)",
    [ST_SUM_FATIGUE_BINS] =
        "SELECT b.bin, total(b.count), total(b.range_sum_MPa) FROM fatigue_bins b "
        "JOIN fatigue_counts c ON c.passage_id = b.passage_id AND c.idx = b.idx "
        "JOIN passages p ON p.id = b.passage_id "
        "WHERE p.span = ?1 AND c.detail = ?2 AND (CASE WHEN ?4 THEN p.period IN "
        "(SELECT id FROM periods WHERE start_s <= (SELECT start_s FROM periods WHERE id = ?3)) "
        "ELSE p.period = ?3 END) GROUP BY b.bin ORDER BY b.bin",
    [ST_GET_BY_PASSAGE] = "SELECT " PASSAGE_COLUMNS "WHERE passage = ?1" PASSAGE_ORDER,
    [ST_LIST_PERIODS] = "SELECT p.period, p.span, count(*), min(p.start_s), max(p.start_s) "
                        "FROM passages p JOIN periods q ON q.id = p.period "
                        "GROUP BY p.span, p.period ORDER BY p.span, min(q.start_s), min(q.end_s), p.period",
    [ST_INSERT_INFL] =
        "INSERT INTO influence_sums(passage_id, nominal_kN, n_eff, n_nodes, n_sensors, sensors, "
        "nodes_m, A, b, yy, mb, mm, n_obs) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, "
        "?12, ?13)",
#define INFL_COLUMNS                                                                                         \
  "p.passage, p.train_mass_kg, s.nominal_kN, s.n_eff, s.n_nodes, s.n_sensors, s.sensors, s.nodes_m, s.A, "   \
  "s.b, s.yy, s.mb, s.mm, s.n_obs, p.temperature_c FROM influence_sums s JOIN passages p ON p.id = "         \
  "s.passage_id "
#define INFL_ORDER " ORDER BY p.start_s, p.passage, p.bridge"
    [ST_GET_INFL_PERIOD] = "SELECT " INFL_COLUMNS "WHERE p.span = ?1 AND p.period = ?2" INFL_ORDER,
    [ST_GET_INFL_TIME] =
        "SELECT " INFL_COLUMNS "WHERE p.span = ?1 AND p.start_s >= ?3 AND p.start_s < ?4" INFL_ORDER,
};

struct sw_archive {
  sqlite3 *db;
  char *path;
  int schema_version;
  int busy_ms;
  bool in_tx;                   /* inside sw_archive_begin */
  sqlite3_stmt *stmt[ST_COUNT]; /* prepared on first use */
  unsigned char *buf;           /* profile row encoding, grown as needed */
  size_t buf_cap;
};

/* ---- small helpers ---- */

/* Ingest time stamps: SOURCE_DATE_EPOCH when set (reproducible archives in CI),
 * else the clock. */
static long long archive_now_s(void) {
  const char *e = getenv("SOURCE_DATE_EPOCH");
  if (e && *e) {
    char *end;
    errno = 0;
    long long v = strtoll(e, &end, 10);
    if (!*end && !errno && v >= 0) return v;
  }
  return (long long)time(NULL);
}

static void put_le64(unsigned char *p, double x) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  for (int k = 0; k < 8; k++)
    p[k] = (unsigned char)(u >> (8 * k));
}

static double get_le64(const unsigned char *p) {
  uint64_t u = 0;
  for (int k = 0; k < 8; k++)
    u |= (uint64_t)p[k] << (8 * k);
  double x;
  memcpy(&x, &u, sizeof x);
  return x;
}

static bool terminated(const char *s, size_t cap) { return memchr(s, '\0', cap) != NULL; }

static bool sha_ok(const char *h) {
  if (!h) return false;
  for (int k = 0; k < 64; k++)
    if (!((h[k] >= '0' && h[k] <= '9') || (h[k] >= 'a' && h[k] <= 'f'))) return false;
  return h[64] == '\0';
}

/* Records a failure of an SQLite call with the archive's path and what was being
 * done; the status follows from the SQLite code. */
static sw_status_t db_fail(sw_ctx_t *ctx, const sw_archive_t *a, int rc, const char *what) {
  const char *why = a->db ? sqlite3_errmsg(a->db) : sqlite3_errstr(rc);
  switch (rc & 0xff) {
  case SQLITE_BUSY:
    return sw_fail(ctx, SW_EIO, "%s: %s: archive is locked by another strainwatch process (waited %.1f s)",
                   a->path, what, a->busy_ms / 1000.0);
  case SQLITE_NOTADB: return sw_fail(ctx, SW_EIO, "%s: not a strainwatch archive: %s", a->path, why);
  case SQLITE_CORRUPT:
    return sw_fail(ctx, SW_EIO, "%s: %s: archive is corrupt (%s); restore it from a backup", a->path, what,
                   why);
  case SQLITE_FULL: return sw_fail(ctx, SW_EIO, "%s: %s: disk full (%s)", a->path, what, why);
  case SQLITE_READONLY: return sw_fail(ctx, SW_EIO, "%s: %s: archive is read-only (%s)", a->path, what, why);
  case SQLITE_NOMEM: return sw_fail(ctx, SW_ENOMEM, "%s: %s: out of memory", a->path, what);
  case SQLITE_CONSTRAINT: return sw_fail(ctx, SW_EDATA, "%s: %s: %s", a->path, what, why);
  case SQLITE_IOERR: {
    /* the system's reason: a file size limit, a vanished disk */
    int e = a->db ? sqlite3_system_errno(a->db) : 0;
    if (e) return sw_fail(ctx, SW_EIO, "%s: %s: %s (%s)", a->path, what, why, strerror(e));
    return sw_fail(ctx, SW_EIO, "%s: %s: %s", a->path, what, why);
  }
  default: return sw_fail(ctx, SW_EIO, "%s: %s: %s", a->path, what, why);
  }
}

static sw_status_t stmt_get(sw_ctx_t *ctx, sw_archive_t *a, int which, sqlite3_stmt **out) {
  if (!a->stmt[which]) {
    int rc = sqlite3_prepare_v3(a->db, stmt_sql[which], -1, SQLITE_PREPARE_PERSISTENT, &a->stmt[which], NULL);
    if (rc != SQLITE_OK) {
      a->stmt[which] = NULL;
      *out = NULL;
      return db_fail(ctx, a, rc, "preparing a statement");
    }
  }
  *out = a->stmt[which];
  return SW_OK;
}

static void stmt_done(sqlite3_stmt *st) {
  if (!st) return;
  sqlite3_reset(st);
  sqlite3_clear_bindings(st);
}

/* Runs a statement to its end (rows are not wanted) and resets it; SQLite code. */
static int step_done(sqlite3_stmt *st) {
  int rc = sqlite3_step(st);
  if (rc == SQLITE_DONE || rc == SQLITE_ROW) rc = SQLITE_OK;
  stmt_done(st);
  return rc;
}

/* Runs one of the cached transaction-control statements. */
static sw_status_t run(sw_ctx_t *ctx, sw_archive_t *a, int which, const char *what) {
  sqlite3_stmt *st;
  sw_status_t s = stmt_get(ctx, a, which, &st);
  if (s) return s;
  int rc = step_done(st);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, what);
}

static void bind_f64(sqlite3_stmt *st, int i, double x) {
  if (isnan(x))
    sqlite3_bind_null(st, i);
  else
    sqlite3_bind_double(st, i, x);
}

static double column_f64(sqlite3_stmt *st, int i) {
  return sqlite3_column_type(st, i) == SQLITE_NULL ? NAN : sqlite3_column_double(st, i);
}

static void bind_str(sqlite3_stmt *st, int i, const char *s) {
  sqlite3_bind_text(st, i, s, -1, SQLITE_STATIC);
}

/* Copies a text column into a fixed buffer; false if it does not fit. */
static bool column_str(sqlite3_stmt *st, int i, char *dst, size_t cap) {
  const unsigned char *s = sqlite3_column_text(st, i);
  size_t n = (size_t)sqlite3_column_bytes(st, i);
  if (n >= cap) return false;
  if (n) memcpy(dst, s, n);
  dst[n] = '\0';
  return true;
}

/* Starts the write transaction of one put: its own (BEGIN IMMEDIATE, which takes
 * the write lock up front, waiting for it under the busy timeout) or, inside
 * sw_archive_begin, a savepoint. */
static sw_status_t tx_begin(sw_ctx_t *ctx, sw_archive_t *a, bool *own, const char *what) {
  *own = sqlite3_get_autocommit(a->db) != 0;
  return run(ctx, a, *own ? ST_BEGIN : ST_SAVEPOINT, what);
}

static void tx_abort(sw_archive_t *a, bool own) {
  if (sqlite3_get_autocommit(a->db)) return; /* SQLite already rolled back */
  if (own) {
    run(NULL, a, ST_ROLLBACK, "rolling back");
  } else {
    run(NULL, a, ST_ROLLBACK_TO, "rolling back");
    run(NULL, a, ST_RELEASE, "rolling back");
  }
}

static sw_status_t tx_end(sw_ctx_t *ctx, sw_archive_t *a, bool own, const char *what) {
  sw_status_t s = run(ctx, a, own ? ST_COMMIT : ST_RELEASE, what);
  if (s) tx_abort(a, own);
  return s;
}

/* ---- open, migrate, close ---- */

static sw_status_t pragma_int(sw_ctx_t *ctx, sw_archive_t *a, const char *sql, long long *v,
                              const char *what) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(a->db, sql, -1, &st, NULL);
  if (rc == SQLITE_OK) {
    rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      *v = sqlite3_column_int64(st, 0);
      rc = SQLITE_OK;
    } else if (rc == SQLITE_DONE) {
      *v = 0;
      rc = SQLITE_OK;
    }
  }
  sqlite3_finalize(st);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, what);
}

static sw_status_t exec(sw_ctx_t *ctx, sw_archive_t *a, const char *sql, const char *what) {
  int rc = sqlite3_exec(a->db, sql, NULL, NULL, NULL);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, what);
}

static sw_status_t migrate_axles_v3(sw_ctx_t *ctx, sw_archive_t *a) {
  const char *what = "migrating the archive to schema version 3: the axles of the archived passages";
  sqlite3_stmt *sel = NULL, *ins = NULL;
  int rc = sqlite3_prepare_v2(a->db, "SELECT id, n_axles, axle_m FROM passages ORDER BY id", -1, &sel, NULL);
  if (rc == SQLITE_OK)
    rc = sqlite3_prepare_v2(a->db,
                            "INSERT INTO axles(passage_id, idx, position_m, bogie, vehicle, load_N) "
                            "VALUES (?1, ?2, ?3, 0, 0, NULL)",
                            -1, &ins, NULL);
  while ((rc == SQLITE_OK || rc == SQLITE_ROW) && (rc = sqlite3_step(sel)) == SQLITE_ROW) {
    sqlite3_int64 id = sqlite3_column_int64(sel, 0), n = sqlite3_column_int64(sel, 1);
    const unsigned char *b = sqlite3_column_blob(sel, 2);
    if (n < 0 || n > SW_MAX_AXLES || sqlite3_column_bytes(sel, 2) != 8 * n) {
      sqlite3_finalize(sel);
      sqlite3_finalize(ins);
      return sw_fail(ctx, SW_EIO, "%s: %s: passage row %lld has %lld axles in %d bytes", a->path, what,
                     (long long)id, (long long)n, sqlite3_column_bytes(sel, 2));
    }
    for (sqlite3_int64 k = 0; rc == SQLITE_ROW && k < n; k++) {
      sqlite3_bind_int64(ins, 1, id);
      sqlite3_bind_int64(ins, 2, k);
      bind_f64(ins, 3, get_le64(b + 8 * k));
      if ((rc = step_done(ins)) == SQLITE_OK) rc = SQLITE_ROW; /* go on */
    }
  }
  if (rc == SQLITE_DONE) rc = SQLITE_OK;
  sqlite3_finalize(sel);
  sqlite3_finalize(ins);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, what);
}

/* The strainwatch version that last migrated an archive, for the message about a
 * newer archive ("" if unknown). */
static void written_by(sw_archive_t *a, char *buf, size_t n) {
  buf[0] = '\0';
  sqlite3_stmt *st = NULL;
  if (sqlite3_prepare_v2(a->db, "SELECT value FROM meta WHERE key = 'written_by'", -1, &st, NULL) ==
          SQLITE_OK &&
      sqlite3_step(st) == SQLITE_ROW)
    snprintf(buf, n, "%s", (const char *)sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
}

static sw_status_t refuse_newer(sw_ctx_t *ctx, sw_archive_t *a, long long version) {
  char by[64];
  written_by(a, by, sizeof by);
  return sw_fail(ctx, SW_EDATA,
                 "%s: archive has schema version %lld%s%s%s, newer than version %d of this strainwatch %s; "
                 "use a newer strainwatch",
                 a->path, version, by[0] ? sw_msg(" (written by strainwatch ") : "", by, by[0] ? ")" : "",
                 SW_ARCHIVE_SCHEMA_VERSION, sw_version());
}

static sw_status_t migrate_one(sw_ctx_t *ctx, sw_archive_t *a, int version, long long *current) {
  char what[96];
  snprintf(what, sizeof what, "migrating the archive to schema version %d", version);
  sw_status_t s = exec(ctx, a, "BEGIN IMMEDIATE", what);
  if (s) return s;
  /* another process may have migrated it while we waited for the lock */
  long long now = 0;
  s = pragma_int(ctx, a, "PRAGMA user_version", &now, what);
  if (!s && now > SW_ARCHIVE_SCHEMA_VERSION) s = refuse_newer(ctx, a, now);
  if (!s && now >= version) {
    *current = now;
    return exec(ctx, a, "COMMIT", what);
  }
  for (const char *const *q = migrations[version - 1].sql; !s && *q; q++)
    s = exec(ctx, a, *q, what);
  if (!s && migrations[version - 1].convert) s = migrations[version - 1].convert(ctx, a);
  if (!s) {
    char *sql = sqlite3_mprintf("INSERT INTO schema_migrations(version, description, applied_by, applied_s) "
                                "VALUES (%d, %Q, %Q, %lld);"
                                "INSERT INTO meta(key, value) VALUES ('written_by', %Q) "
                                "ON CONFLICT (key) DO UPDATE SET value = excluded.value;"
                                "PRAGMA application_id = %d;"
                                "PRAGMA user_version = %d;",
                                version, migrations[version - 1].description, sw_version(), archive_now_s(),
                                sw_version(), SW_ARCHIVE_APP_ID, version);
    if (!sql)
      s = sw_fail(ctx, SW_ENOMEM, "%s: %s: out of memory", a->path, what);
    else
      s = exec(ctx, a, sql, what);
    sqlite3_free(sql);
  }
  if (!s) s = exec(ctx, a, "COMMIT", what);
  if (s) {
    if (!sqlite3_get_autocommit(a->db)) sqlite3_exec(a->db, "ROLLBACK", NULL, NULL, NULL);
    return s;
  }
  *current = version;
  return SW_OK;
}

sw_status_t sw_archive_open(sw_ctx_t *ctx, const char *path, sw_archive_t **out) {
  *out = NULL;
  sw_archive_t *a = sw_calloc(ctx, 1, sizeof *a);
  if (!a) return SW_ENOMEM;
  a->path = sw_strdup(ctx, path);
  if (!a->path) {
    sw_archive_close(a);
    return SW_ENOMEM;
  }
  FILE *probe = fopen(path, "rb");
  bool existed = probe != NULL;
  if (probe) fclose(probe);
  int rc = sqlite3_open_v2(path, &a->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, NULL);
  if (rc != SQLITE_OK) {
    const char *why = a->db ? sqlite3_errmsg(a->db) : sqlite3_errstr(rc);
    sw_status_t s = existed ? sw_fail(ctx, SW_EIO, "%s: cannot open the archive: %s", path, why)
                            : sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create the archive: %s", path, why);
    sw_archive_close(a);
    return s;
  }
  sqlite3_extended_result_codes(a->db, 1);
  sw_archive_set_busy_timeout(a, SW_ARCHIVE_BUSY_TIMEOUT_MS);

  /* Is it ours? Checked before anything is written, so another program's database
   * is left exactly as it was. */
  long long app_id = 0, version = 0, objects = 0;
  sw_status_t s = pragma_int(ctx, a, "PRAGMA application_id", &app_id, "opening the archive");
  if (!s) s = pragma_int(ctx, a, "PRAGMA user_version", &version, "opening the archive");
  if (!s) s = pragma_int(ctx, a, "SELECT count(*) FROM sqlite_master", &objects, "opening the archive");
  if (!s && app_id != 0 && app_id != SW_ARCHIVE_APP_ID)
    s = sw_fail(ctx, SW_EIO,
                "%s: not a strainwatch archive (SQLite database of another application, id 0x%08llx)", path,
                (unsigned long long)app_id & 0xffffffffULL);
  else if (!s && version == 0 && objects > 0)
    s = sw_fail(ctx, SW_EIO, "%s: not a strainwatch archive (SQLite database with %lld tables of its own)",
                path, objects);
  else if (!s && version > SW_ARCHIVE_SCHEMA_VERSION)
    s = refuse_newer(ctx, a, version);
  if (s) {
    sw_archive_close(a);
    return s;
  }

  /* WAL: readers never block the writer and a killed writer leaves the database as of
   * its last commit. synchronous = NORMAL is the setting for WAL: a commit is atomic
   * and the database never corrupt; a power cut may lose the last commits, which the
   * rerun of the ingest stores again. */
  sqlite3_stmt *st = NULL;
  rc = sqlite3_prepare_v2(a->db, "PRAGMA journal_mode = WAL", -1, &st, NULL);
  if (rc == SQLITE_OK) rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    const char *mode = (const char *)sqlite3_column_text(st, 0);
    bool in_memory = strcmp(path, ":memory:") == 0 && mode && strcmp(mode, "memory") == 0; /* for tests */
    if (!in_memory && (!mode || strcmp(mode, "wal") != 0))
      s = sw_fail(
          ctx, SW_EIO,
          "%s: the archive cannot use write-ahead logging (journal mode stays '%s'); is it on a network "
          "file system?",
          path, mode ? mode : "?");
  } else {
    s = db_fail(ctx, a, rc, "switching the archive to write-ahead logging");
  }
  sqlite3_finalize(st);
  if (!s) s = exec(ctx, a, "PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;", "opening the archive");
  for (int v = (int)version + 1; !s && v <= SW_ARCHIVE_SCHEMA_VERSION; v++)
    if (v > version) s = migrate_one(ctx, a, v, &version);
  if (s) {
    sw_archive_close(a);
    return s;
  }
  a->schema_version = (int)version;
  *out = a;
  return SW_OK;
}

void sw_archive_close(sw_archive_t *a) {
  if (!a) return;
  if (a->db) {
    if (!sqlite3_get_autocommit(a->db)) sqlite3_exec(a->db, "ROLLBACK", NULL, NULL, NULL);
    for (int k = 0; k < ST_COUNT; k++)
      sqlite3_finalize(a->stmt[k]);
    sqlite3_close(a->db);
  }
  free(a->buf);
  free(a->path);
  free(a);
}

int sw_archive_schema_version(const sw_archive_t *a) { return a->schema_version; }

void sw_archive_set_busy_timeout(sw_archive_t *a, int ms) {
  a->busy_ms = ms < 0 ? 0 : ms;
  sqlite3_busy_timeout(a->db, a->busy_ms);
}

sw_status_t sw_archive_begin(sw_ctx_t *ctx, sw_archive_t *a) {
  if (a->in_tx || !sqlite3_get_autocommit(a->db))
    return sw_fail(ctx, SW_ESOFTWARE, "%s: a transaction is already open", a->path);
  sw_status_t s = run(ctx, a, ST_BEGIN, "starting a transaction");
  if (!s) a->in_tx = true;
  return s;
}

sw_status_t sw_archive_commit(sw_ctx_t *ctx, sw_archive_t *a) {
  if (!a->in_tx) return sw_fail(ctx, SW_ESOFTWARE, "%s: commit without a transaction", a->path);
  a->in_tx = false;
  if (sqlite3_get_autocommit(a->db))
    return sw_fail(ctx, SW_EIO,
                   "%s: the transaction was rolled back after an earlier error; none of it is stored",
                   a->path);
  sw_status_t s = run(ctx, a, ST_COMMIT, "committing");
  if (s && !sqlite3_get_autocommit(a->db)) run(NULL, a, ST_ROLLBACK, "rolling back");
  return s;
}

void sw_archive_rollback(sw_archive_t *a) {
  if (!a) return;
  a->in_tx = false;
  if (!sqlite3_get_autocommit(a->db)) run(NULL, a, ST_ROLLBACK, "rolling back");
}

/* ---- hashes ---- */

/* SHA-256 by OpenSSL's libcrypto (with the processor's SHA instructions where it has
 * them: some 1.5 GB/s against glib's 0.3, a tenth of a record's ingest before) */
static void hex_digest(const unsigned char *md, char out[65]) {
  static const char hex[] = "0123456789abcdef";
  for (int i = 0; i < 32; i++) {
    out[2 * i] = hex[md[i] >> 4];
    out[2 * i + 1] = hex[md[i] & 15];
  }
  out[64] = '\0';
}

void sw_sha256_hex(const void *data, size_t n, char out[65]) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (!EVP_Digest(data, n, md, &len, EVP_sha256(), NULL) || len != 32) {
    out[0] = '\0'; /* libcrypto out of memory: no hash, so no duplicate is recognised */
    return;
  }
  hex_digest(md, out);
}

sw_status_t sw_sha256_file(sw_ctx_t *ctx, const char *path, char out[65]) {
  out[0] = '\0';
  FILE *f = fopen(path, "rb");
  if (!f) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open: %s", path, strerror(errno));
  EVP_MD_CTX *c = EVP_MD_CTX_new();
  if (!c || !EVP_DigestInit_ex(c, EVP_sha256(), NULL)) {
    EVP_MD_CTX_free(c);
    fclose(f);
    return sw_fail(ctx, SW_ENOMEM, "%s: cannot start its SHA-256", path);
  }
  unsigned char buf[1 << 15];
  size_t k;
  int ok = 1;
  while (ok && (k = fread(buf, 1, sizeof buf, f)) > 0)
    ok = EVP_DigestUpdate(c, buf, k);
  int bad = ferror(f), e = errno;
  fclose(f);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (!bad && ok && EVP_DigestFinal_ex(c, md, &len) && len == 32) hex_digest(md, out);
  EVP_MD_CTX_free(c);
  if (bad) return sw_fail(ctx, SW_EIO, "%s: read error: %s", path, strerror(e));
  return out[0] ? SW_OK : sw_fail(ctx, SW_ENOMEM, "%s: its SHA-256 failed", path);
}

sw_status_t sw_archive_find_hash(sw_ctx_t *ctx, sw_archive_t *a, const char *sha256_hex, bool *known,
                                 char *passage, size_t n) {
  *known = false;
  if (passage && n) passage[0] = '\0';
  if (!sha_ok(sha256_hex))
    return sw_fail(ctx, SW_ESOFTWARE, "%s: '%.80s' is not a SHA-256 in lowercase hex", a->path,
                   sha256_hex ? sha256_hex : "(null)");
  sqlite3_stmt *st;
  sw_status_t s = stmt_get(ctx, a, ST_FIND_HASH, &st);
  if (s) return s;
  bind_str(st, 1, sha256_hex);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    *known = true;
    if (passage && n) {
      const char *p = (const char *)sqlite3_column_text(st, 0);
      snprintf(passage, n, "%s", p ? p : "");
    }
    rc = SQLITE_OK;
  } else if (rc == SQLITE_DONE) {
    rc = SQLITE_OK;
  }
  stmt_done(st);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, "looking up a file hash");
}

/* ---- storing ---- */

static const char *const unit_name[] = {"month", "week", "day"};

/* What the schema cannot say: the struct is complete, its strings terminated, its
 * counts in range, its times consistent with each other and with the period. */
static sw_status_t check_passage(sw_ctx_t *ctx, const sw_passage_features_t *f, const char *path,
                                 const char *sha, sw_period_unit_t *unit, long long *p0, long long *p1) {
  if (!f || !path) return sw_fail(ctx, SW_ESOFTWARE, "archive: passage or source path missing");
  if (!sha_ok(sha))
    return sw_fail(ctx, SW_ESOFTWARE, "%s: '%.80s' is not a SHA-256 in lowercase hex", path,
                   sha ? sha : "(null)");
  if (!terminated(f->passage, sizeof f->passage) || !terminated(f->bridge, sizeof f->bridge) ||
      !terminated(f->start_utc, sizeof f->start_utc) || !terminated(f->period, sizeof f->period) ||
      !terminated(f->declared_train, sizeof f->declared_train) || !terminated(f->train, sizeof f->train) ||
      !terminated(f->method, sizeof f->method))
    return sw_fail(ctx, SW_ESOFTWARE, "%s: passage features with an unterminated string", path);
  if (!f->passage[0] || !f->bridge[0] || f->span < 1)
    return sw_fail(ctx, SW_EDATA,
                   "%s: passage '%s' of bridge '%s', span %u: passage id, bridge and span (>= 1) "
                   "are required",
                   path, f->passage, f->bridge, f->span);
  if (f->n_axles > SW_MAX_AXLES || f->n_ref > SW_MAX_REF_POSITIONS || f->direction < -1 || f->direction > 1)
    return sw_fail(ctx, SW_ESOFTWARE,
                   "%s: passage %s: %u axles (at most %d), %zu reference positions (at most %d), "
                   "direction %d (expected -1, 0 or +1)",
                   path, f->passage, f->n_axles, SW_MAX_AXLES, f->n_ref, SW_MAX_REF_POSITIONS, f->direction);
  if ((f->n_sensors && !f->sensor) || (f->n_sensors && f->n_ref && !f->profile_ue) ||
      f->n_sensors > (size_t)1 << 20)
    return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: %zu sensors but no sensor or profile array", path,
                   f->passage, f->n_sensors);
  for (size_t k = 0; k < f->n_sensors; k++) {
    const sw_sensor_features_t *s = &f->sensor[k];
    if (!terminated(s->id, sizeof s->id) || !terminated(s->fault, sizeof s->fault))
      return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: sensor %zu has an unterminated string", path,
                     f->passage, k);
    if (!s->id[0]) return sw_fail(ctx, SW_EDATA, "%s: passage %s: sensor %zu has no id", path, f->passage, k);
    for (size_t j = 0; j < k; j++)
      if (strcmp(f->sensor[j].id, s->id) == 0)
        return sw_fail(ctx, SW_EDATA, "%s: passage %s: sensor %s appears twice", path, f->passage, s->id);
  }
  if (f->n_vehicles > SW_MAX_VEHICLES)
    return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: %u vehicles (at most %d)", path, f->passage,
                   f->n_vehicles, SW_MAX_VEHICLES);
  for (unsigned k = 0; f->n_vehicles && k < f->n_axles; k++)
    if (f->axle_vehicle[k] >= f->n_vehicles)
      return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: axle %u on vehicle %u of %u", path, f->passage, k,
                     f->axle_vehicle[k], f->n_vehicles);
  const char *ts = f->temperature_source;
  if (!terminated(ts, sizeof f->temperature_source) ||
      (ts[0] && strcmp(ts, "header") != 0 && strcmp(ts, "channels") != 0) ||
      (!ts[0] && !isnan(f->temperature_c)))
    return sw_fail(ctx, SW_ESOFTWARE,
                   "%s: passage %s: temperature source '%.15s' (expected header, channels, "
                   "or none with no temperature)",
                   path, f->passage, ts);
  if ((f->n_aux && !f->aux) || f->n_aux > SW_RECORD_MAX_CHANNELS)
    return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: %zu auxiliary channels but no array (at most %d)",
                   path, f->passage, f->n_aux, SW_RECORD_MAX_CHANNELS);
  for (size_t k = 0; k < f->n_aux; k++) {
    const sw_aux_features_t *x = &f->aux[k];
    if (!terminated(x->id, sizeof x->id))
      return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: auxiliary channel %zu has an unterminated id", path,
                     f->passage, k);
    if (!x->id[0])
      return sw_fail(ctx, SW_EDATA, "%s: passage %s: auxiliary channel %zu has no id", path, f->passage, k);
    if (x->kind == SW_KIND_STRAIN || (int)x->kind < 0 || (int)x->kind >= SW_KIND_COUNT)
      return sw_fail(ctx, SW_ESOFTWARE,
                     "%s: passage %s: auxiliary channel %s of kind %d, expected displacement, temperature or "
                     "acceleration",
                     path, f->passage, x->id, (int)x->kind);
    for (size_t j = 0; j < k; j++)
      if (strcmp(f->aux[j].id, x->id) == 0)
        return sw_fail(ctx, SW_EDATA, "%s: passage %s: auxiliary channel %s appears twice", path, f->passage,
                       x->id);
  }
  if (f->n_fatigue && !f->fatigue)
    return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: %zu fatigue details but no array", path, f->passage,
                   f->n_fatigue);
  for (size_t k = 0; k < f->n_fatigue; k++) {
    const sw_fatigue_counts_t *c = &f->fatigue[k];
    if (!terminated(c->detail, sizeof c->detail) || !terminated(c->path, sizeof c->path) || !c->detail[0])
      return sw_fail(ctx, SW_ESOFTWARE,
                     "%s: passage %s: fatigue detail %zu has no name or an unterminated one", path,
                     f->passage, k);
    for (size_t j = 0; j < k; j++)
      if (strcmp(f->fatigue[j].detail, c->detail) == 0)
        return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: fatigue detail %s appears twice", path, f->passage,
                       c->detail);
    bool ok = c->cycles >= 0 && c->max_range_MPa >= 0 && isfinite(c->cycles) && isfinite(c->max_range_MPa);
    for (size_t b = 0; ok && b < SW_FATIGUE_BINS; b++)
      ok = c->count[b] >= 0 && c->range_sum_MPa[b] >= 0 && isfinite(c->count[b]) &&
           isfinite(c->range_sum_MPa[b]);
    if (!ok)
      return sw_fail(ctx, SW_ESOFTWARE,
                     "%s: passage %s: fatigue detail %s has a negative or non-finite count", path, f->passage,
                     c->detail);
  }
  for (size_t k = 0; k < f->n_ref; k++)
    if (isnan(f->ref_pos[k]))
      return sw_fail(ctx, SW_ESOFTWARE, "%s: passage %s: reference position %zu is NaN", path, f->passage, k);
  sw_ctx_t tmp;
  sw_ctx_init(&tmp);
  tmp.log = NULL;
  if (sw_period_parse(&tmp, f->period, p0, p1, unit) != SW_OK)
    return sw_fail(ctx, SW_EDATA, "%s: passage %s: %s", path, f->passage, tmp.msg);
  long long t;
  double frac;
  if (sw_time_parse_utc(&tmp, f->start_utc, &t, &frac) != SW_OK)
    return sw_fail(ctx, SW_EDATA, "%s: passage %s: start: %s", path, f->passage, tmp.msg);
  if (t != f->start_s)
    return sw_fail(ctx, SW_EDATA, "%s: passage %s: start %s and start_s %lld disagree", path, f->passage,
                   f->start_utc, f->start_s);
  if (f->start_s < *p0 || f->start_s >= *p1)
    return sw_fail(ctx, SW_EDATA, "%s: passage %s starts at %s, outside its period %s", path, f->passage,
                   f->start_utc, f->period);
  return SW_OK;
}

static sw_status_t insert_file(sw_ctx_t *ctx, sw_archive_t *a, const char *sha, const char *path,
                               long long now) {
  sqlite3_stmt *st;
  sw_status_t s = stmt_get(ctx, a, ST_INSERT_FILE, &st);
  if (s) return s;
  bind_str(st, 1, sha);
  bind_str(st, 2, path);
  sqlite3_bind_int64(st, 3, now);
  int rc = step_done(st);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, "storing the file hash");
}

/* The fatigue rows of passage id (its details, then their histograms' bins with a
 * count). */
static sw_status_t put_fatigue(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id,
                               const sw_passage_features_t *f, const char *what) {
  sqlite3_stmt *st, *sb;
  int rc;
  sw_status_t s = stmt_get(ctx, a, ST_INSERT_FATIGUE, &st);
  if (!s) s = stmt_get(ctx, a, ST_INSERT_FATIGUE_BIN, &sb);
  for (size_t k = 0; !s && k < f->n_fatigue; k++) {
    const sw_fatigue_counts_t *c = &f->fatigue[k];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, (sqlite3_int64)k);
    bind_str(st, 3, c->detail);
    sqlite3_bind_int(st, 4, c->counted);
    bind_str(st, 5, c->path);
    sqlite3_bind_double(st, 6, c->cycles);
    sqlite3_bind_double(st, 7, c->max_range_MPa);
    if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
    for (size_t b = 0; b < SW_FATIGUE_BINS; b++) {
      if (!(c->count[b] > 0)) continue;
      sqlite3_bind_int64(sb, 1, id);
      sqlite3_bind_int64(sb, 2, (sqlite3_int64)k);
      sqlite3_bind_int64(sb, 3, (sqlite3_int64)b);
      sqlite3_bind_double(sb, 4, c->count[b]);
      sqlite3_bind_double(sb, 5, c->range_sum_MPa[b]);
      if ((rc = step_done(sb)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
    }
  }
  return s;
}

/* The axle and vehicle rows of passage id: each axle's position, bogie, vehicle and
 * weighed load, each vehicle's mass uncertainty. */
static sw_status_t put_layout(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id,
                              const sw_passage_features_t *f, const char *what) {
  sqlite3_stmt *st;
  int rc;
  sw_status_t s;
  s = stmt_get(ctx, a, ST_INSERT_AXLE, &st);
  if (s) return s;
  for (unsigned k = 0; k < f->n_axles; k++) {
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, k);
    bind_f64(st, 3, f->axle_m[k]);
    sqlite3_bind_int(st, 4, f->axle_bogie[k]);
    sqlite3_bind_int(st, 5, f->axle_vehicle[k]);
    bind_f64(st, 6, f->axle_load_N[k]);
    bind_f64(st, 7, f->axle_load_u_N[k]);
    bind_f64(st, 8, f->axle_spacing_u_m[k]);
    if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  }

  s = stmt_get(ctx, a, ST_INSERT_VEHICLE, &st);
  if (s) return s;
  for (unsigned k = 0; k < f->n_vehicles; k++) {
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, k);
    bind_f64(st, 3, f->vehicle_mass_u_kg[k]);
    if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  }
  return SW_OK;
}

/* n doubles as a BLOB of little-endian float64 into a->buf (grown); false when out of
 * memory. */
static bool blob_f64(sw_ctx_t *ctx, sw_archive_t *a, const double *v, size_t n) {
  size_t need = 8 * (n ? n : 1);
  if (need > a->buf_cap) {
    unsigned char *b = sw_realloc(ctx, a->buf, need, 1);
    if (!b) return false;
    a->buf = b;
    a->buf_cap = need;
  }
  for (size_t k = 0; k < n; k++)
    put_le64(a->buf + 8 * k, v[k]);
  return true;
}

/* Binds n doubles as a BLOB (SQLITE_TRANSIENT: a->buf is reused). */
static sw_status_t bind_blob_f64(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_stmt *st, int i, const double *v,
                                 size_t n) {
  if (!blob_f64(ctx, a, v, n)) return SW_ENOMEM;
  sqlite3_bind_blob(st, i, a->buf, (int)(8 * n), SQLITE_TRANSIENT);
  return SW_OK;
}

/* The influence-line sums of passage id, when it has them. */
static sw_status_t put_infl(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id, const sw_infl_sums_t *m,
                            const char *what) {
  if (!m) return SW_OK;
  sqlite3_stmt *st;
  sw_status_t s = stmt_get(ctx, a, ST_INSERT_INFL, &st);
  if (s) return s;
  size_t K = m->n_nodes, ns = m->n_sensors;
  GString *ids = g_string_new(NULL);
  for (size_t j = 0; j < ns; j++)
    g_string_append_printf(ids, "%s%s", j ? "," : "", m->sensor[j]);
  double *up = sw_calloc(ctx, K * (K + 1) / 2, sizeof *up);
  if (!up) {
    g_string_free(ids, TRUE);
    stmt_done(st);
    return SW_ENOMEM;
  }
  size_t q = 0;
  for (size_t i = 0; i < K; i++)
    for (size_t j = i; j < K; j++)
      up[q++] = m->A[i * K + j];
  sqlite3_bind_int64(st, 1, id);
  bind_f64(st, 2, m->nominal_kN);
  bind_f64(st, 3, m->n_eff);
  sqlite3_bind_int64(st, 4, (sqlite3_int64)K);
  sqlite3_bind_int64(st, 5, (sqlite3_int64)ns);
  sqlite3_bind_text(st, 6, ids->str, -1, SQLITE_TRANSIENT);
  s = bind_blob_f64(ctx, a, st, 7, m->node_m, K);
  if (!s) s = bind_blob_f64(ctx, a, st, 8, up, q);
  if (!s) s = bind_blob_f64(ctx, a, st, 9, m->b, ns * K);
  if (!s) s = bind_blob_f64(ctx, a, st, 10, m->yy, ns);
  if (!s) s = bind_blob_f64(ctx, a, st, 11, m->mb, ns);
  if (!s) s = bind_blob_f64(ctx, a, st, 12, m->mm, ns);
  bind_f64(st, 13, m->n_obs);
  free(up);
  g_string_free(ids, TRUE);
  int rc;
  if (!s && (rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  if (s) stmt_done(st);
  return s;
}

/* The body of sw_archive_put_passage, inside its transaction. */
static sw_status_t put_passage_tx(sw_ctx_t *ctx, sw_archive_t *a, const sw_passage_features_t *f,
                                  const char *path, const char *sha, sw_period_unit_t unit, long long p0,
                                  long long p1) {
  sqlite3_stmt *st;
  int rc;
  char what[160];
  snprintf(what, sizeof what, "storing passage %s from %s", f->passage, path);

  /* already there? the same content again is a no-op, other content is refused */
  sw_status_t s = stmt_get(ctx, a, ST_FIND_PASSAGE, &st);
  if (s) return s;
  bind_str(st, 1, f->bridge);
  sqlite3_bind_int64(st, 2, f->span);
  bind_str(st, 3, f->passage);
  rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    const char *old_sha = (const char *)sqlite3_column_text(st, 0);
    const char *old_path = (const char *)sqlite3_column_text(st, 1);
    if (old_sha && strcmp(old_sha, sha) == 0) {
      sw_log(ctx, SW_LOG_DEBUG, "%s: passage %s is already archived from %s", path, f->passage,
             old_path ? old_path : "?");
      stmt_done(st);
      return SW_OK;
    }
    s = sw_fail(ctx, SW_EDATA,
                "%s: passage %s (bridge %s, span %u) is already archived from %s, whose content differs "
                "(sha256 %.12s... there, %.12s... here); refusing to replace it",
                path, f->passage, f->bridge, f->span, old_path ? old_path : "?", old_sha ? old_sha : "?",
                sha);
    stmt_done(st);
    return s;
  }
  stmt_done(st);
  if (rc != SQLITE_DONE) return db_fail(ctx, a, rc, what);

  long long now = archive_now_s();
  s = insert_file(ctx, a, sha, path, now);
  if (s) return s;

  s = stmt_get(ctx, a, ST_INSERT_PERIOD, &st);
  if (s) return s;
  bind_str(st, 1, f->period);
  bind_str(st, 2, unit_name[unit]);
  sqlite3_bind_int64(st, 3, p0);
  sqlite3_bind_int64(st, 4, p1);
  if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);

  unsigned char axles[8 * SW_MAX_AXLES];
  for (unsigned k = 0; k < f->n_axles; k++)
    put_le64(axles + 8 * k, f->axle_m[k]);
  s = stmt_get(ctx, a, ST_INSERT_PASSAGE, &st);
  if (s) return s;
  bind_str(st, 1, f->bridge);
  sqlite3_bind_int64(st, 2, f->span);
  bind_str(st, 3, f->passage);
  bind_str(st, 4, f->start_utc);
  sqlite3_bind_int64(st, 5, f->start_s);
  bind_str(st, 6, f->period);
  bind_str(st, 7, f->declared_train);
  bind_f64(st, 8, f->declared_speed_mps);
  bind_str(st, 9, f->train);
  bind_f64(st, 10, f->train_match);
  sqlite3_bind_int(st, 11, f->train_disagrees);
  bind_f64(st, 12, f->speed_mps);
  sqlite3_bind_int(st, 13, f->direction);
  sqlite3_bind_int64(st, 14, f->n_axles);
  sqlite3_bind_blob(st, 15, axles, (int)(8 * f->n_axles), SQLITE_STATIC); /* non-NULL: empty blob, not NULL */
  bind_f64(st, 16, f->load_index);
  bind_f64(st, 17, f->t_enter_s);
  bind_f64(st, 18, f->t_leave_s);
  bind_f64(st, 19, f->f1_hz);
  bind_f64(st, 20, f->damping_ratio);
  bind_f64(st, 21, f->free_snr_db);
  sqlite3_bind_int(st, 22, f->free_weak);
  sqlite3_bind_int64(st, 23, (sqlite3_int64)f->n_ref);
  sqlite3_bind_int64(st, 24, (sqlite3_int64)f->n_sensors);
  bind_str(st, 25, path);
  bind_str(st, 26, sha);
  sqlite3_bind_int64(st, 27, now);
  bind_f64(st, 28, f->d_max_m);
  bind_f64(st, 29, f->speed_u_mps);
  bind_str(st, 30, f->method);
  sqlite3_bind_int64(st, 31, f->n_vehicles);
  sqlite3_bind_int64(st, 32, (sqlite3_int64)f->n_aux);
  bind_f64(st, 33, f->temperature_c);
  bind_str(st, 34, f->temperature_source);
  sqlite3_bind_int64(st, 35, (sqlite3_int64)f->n_fatigue);
  bind_f64(st, 36, f->train_mass_kg);
  bind_f64(st, 37, f->train_mass_u_kg);
  sqlite3_bind_int64(st, 38, f->weigh_bogies_joined);
  if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  sqlite3_int64 id = sqlite3_last_insert_rowid(a->db);
  s = put_fatigue(ctx, a, id, f, what);
  if (s) return s;

  s = put_layout(ctx, a, id, f, what);
  if (s) return s;
  s = put_infl(ctx, a, id, f->infl, what);
  if (s) return s;

  s = stmt_get(ctx, a, ST_INSERT_AUX, &st);
  if (s) return s;
  for (size_t k = 0; k < f->n_aux; k++) {
    const sw_aux_features_t *x = &f->aux[k];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, (sqlite3_int64)k);
    bind_str(st, 3, x->id);
    bind_str(st, 4, sw_channel_kind_name(x->kind));
    bind_f64(st, 5, x->peak);
    bind_f64(st, 6, x->mean);
    bind_f64(st, 7, x->quiet_median);
    if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  }

  s = stmt_get(ctx, a, ST_INSERT_SENSOR, &st);
  if (s) return s;
  for (size_t k = 0; k < f->n_sensors; k++) {
    const sw_sensor_features_t *x = &f->sensor[k];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, (sqlite3_int64)k);
    bind_str(st, 3, x->id);
    sqlite3_bind_int(st, 4, x->faulty);
    bind_str(st, 5, x->fault);
    bind_f64(st, 6, x->peak_ue);
    bind_f64(st, 7, x->mode_amp);
    bind_f64(st, 8, x->mode_phase_rad);
    bind_f64(st, 9, x->area_ue_s);
    bind_f64(st, 10, x->offset_ue);
    bind_f64(st, 11, x->noise_ue);
    if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  }

  s = stmt_get(ctx, a, ST_INSERT_PROFILE, &st);
  if (s) return s;
  for (size_t r = 0; r < f->n_ref; r++) {
    for (size_t k = 0; k < f->n_sensors; k++)
      put_le64(a->buf + 8 * k, f->profile_ue[r * f->n_sensors + k]);
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int64(st, 2, (sqlite3_int64)r);
    sqlite3_bind_double(st, 3, f->ref_pos[r]);
    sqlite3_bind_blob(st, 4, a->buf, (int)(8 * f->n_sensors), SQLITE_STATIC);
    if ((rc = step_done(st)) != SQLITE_OK) return db_fail(ctx, a, rc, what);
  }
  return SW_OK;
}

sw_status_t sw_archive_put_passage(sw_ctx_t *ctx, sw_archive_t *a, const sw_passage_features_t *f,
                                   const char *source_path, const char *sha256_hex) {
  sw_period_unit_t unit;
  long long p0, p1;
  sw_status_t s = check_passage(ctx, f, source_path, sha256_hex, &unit, &p0, &p1);
  if (s) return s;
  size_t need = 8 * (f->n_sensors ? f->n_sensors : 1);
  if (need > a->buf_cap) {
    unsigned char *b = sw_realloc(ctx, a->buf, need, 1);
    if (!b) return SW_ENOMEM;
    a->buf = b;
    a->buf_cap = need;
  }
  char what[160];
  snprintf(what, sizeof what, "storing passage %s from %s", f->passage, source_path);
  bool own;
  s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  s = put_passage_tx(ctx, a, f, source_path, sha256_hex, unit, p0, p1);
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

sw_status_t sw_archive_put_rejection(sw_ctx_t *ctx, sw_archive_t *a, const char *source_path,
                                     const char *sha256_hex, const char *reason) {
  return sw_archive_put_rejection_at(ctx, a, source_path, sha256_hex, reason, 0, NULL);
}

sw_status_t sw_archive_put_rejection_at(sw_ctx_t *ctx, sw_archive_t *a, const char *source_path,
                                        const char *sha256_hex, const char *reason, unsigned span,
                                        const char *period) {
  if (!source_path || !reason || !reason[0])
    return sw_fail(ctx, SW_ESOFTWARE, "%s: a rejection needs a source path and a reason", a->path);
  if (!sha_ok(sha256_hex))
    return sw_fail(ctx, SW_ESOFTWARE, "%s: '%.80s' is not a SHA-256 in lowercase hex", source_path,
                   sha256_hex ? sha256_hex : "(null)");
  char what[160];
  snprintf(what, sizeof what, "storing the rejection of %s", source_path);
  bool own;
  sw_status_t s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  long long now = archive_now_s();
  s = insert_file(ctx, a, sha256_hex, source_path, now);
  sqlite3_stmt *st;
  if (!s) s = stmt_get(ctx, a, ST_INSERT_REJECTION, &st);
  if (!s) {
    bind_str(st, 1, sha256_hex);
    bind_str(st, 2, source_path);
    bind_str(st, 3, reason);
    sqlite3_bind_int64(st, 4, now);
    if (span)
      sqlite3_bind_int64(st, 5, span);
    else
      sqlite3_bind_null(st, 5);
    if (period && period[0])
      bind_str(st, 6, period);
    else
      sqlite3_bind_null(st, 6);
    int rc = step_done(st);
    if (rc != SQLITE_OK) s = db_fail(ctx, a, rc, what);
  }
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

/* ---- reading ---- */

static sw_status_t inconsistent(sw_ctx_t *ctx, const sw_archive_t *a, const char *passage, const char *why) {
  return sw_fail(ctx, SW_EIO, "%s: passage %s: archive is inconsistent: %s", a->path, passage, why);
}

/* The axle rows of passage id: one per axle, in order (bogie, vehicle, load; the
 * positions are the row's axle_m). */
static sw_status_t read_axles(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id, const char *pid,
                              sw_passage_features_t *f) {
  sqlite3_stmt *q;
  sw_status_t s = stmt_get(ctx, a, ST_GET_AXLES, &q);
  if (s) return s;
  sqlite3_bind_int64(q, 1, id);
  unsigned k = 0;
  int rc;
  while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
    sqlite3_int64 bogie = sqlite3_column_int64(q, 1), vehicle = sqlite3_column_int64(q, 2);
    if (k >= f->n_axles || sqlite3_column_int64(q, 0) != (sqlite3_int64)k || bogie < 0 || bogie > 255 ||
        vehicle < 0 || vehicle > 255 || (f->n_vehicles && vehicle >= f->n_vehicles)) {
      s = inconsistent(ctx, a, pid, "axle rows do not match its axle and vehicle counts");
      break;
    }
    f->axle_bogie[k] = (unsigned char)bogie;
    f->axle_vehicle[k] = (unsigned char)vehicle;
    f->axle_load_N[k] = column_f64(q, 3);
    f->axle_load_u_N[k] = column_f64(q, 4);
    f->axle_spacing_u_m[k] = column_f64(q, 5);
    k++;
  }
  if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading axles");
  if (!s && k != f->n_axles) s = inconsistent(ctx, a, pid, "axle rows missing");
  stmt_done(q);
  return s;
}

/* The vehicle rows of passage id: none (archived before schema version 7) or one per
 * vehicle, in order. */
static sw_status_t read_vehicles(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id, const char *pid,
                                 sw_passage_features_t *f) {
  sqlite3_stmt *q;
  sw_status_t s = stmt_get(ctx, a, ST_GET_VEHICLES, &q);
  if (s) return s;
  sqlite3_bind_int64(q, 1, id);
  unsigned k = 0;
  int rc;
  while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
    if (k >= f->n_vehicles || sqlite3_column_int64(q, 0) != (sqlite3_int64)k) {
      s = inconsistent(ctx, a, pid, "vehicle rows do not match its vehicle count");
      break;
    }
    f->vehicle_mass_u_kg[k++] = column_f64(q, 1);
  }
  if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading vehicles");
  if (!s && k && k != f->n_vehicles) s = inconsistent(ctx, a, pid, "vehicle rows missing");
  stmt_done(q);
  return s;
}

/* The auxiliary channel rows of passage id into f->aux (allocated for f->n_aux). */
static sw_status_t read_aux(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id, const char *pid,
                            sw_passage_features_t *f) {
  sqlite3_stmt *q;
  sw_status_t s = stmt_get(ctx, a, ST_GET_AUX, &q);
  if (s) return s;
  sqlite3_bind_int64(q, 1, id);
  size_t k = 0;
  int rc;
  while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
    if (k >= f->n_aux || sqlite3_column_int64(q, 0) != (sqlite3_int64)k) {
      s = inconsistent(ctx, a, pid, "auxiliary channel rows do not match its channel count");
      break;
    }
    sw_aux_features_t *x = &f->aux[k];
    const char *kind = (const char *)sqlite3_column_text(q, 2);
    int kk = SW_KIND_COUNT;
    for (int j = SW_KIND_DISPLACEMENT; kind && j < SW_KIND_COUNT; j++)
      if (strcmp(kind, sw_channel_kind_name((sw_channel_kind_t)j)) == 0) kk = j;
    if (!column_str(q, 1, x->id, sizeof x->id) || kk == SW_KIND_COUNT) {
      s = inconsistent(ctx, a, pid, "an auxiliary channel id is too long or its kind unknown");
      break;
    }
    x->kind = (sw_channel_kind_t)kk;
    x->peak = column_f64(q, 3);
    x->mean = column_f64(q, 4);
    x->quiet_median = column_f64(q, 5);
    k++;
  }
  if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading auxiliary channels");
  if (!s && k != f->n_aux) s = inconsistent(ctx, a, pid, "auxiliary channel rows missing");
  stmt_done(q);
  return s;
}

/* The fatigue rows of passage id into f->fatigue (allocated for f->n_fatigue). */
static sw_status_t read_fatigue(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_int64 id, const char *pid,
                                sw_passage_features_t *f) {
  sqlite3_stmt *q;
  sw_status_t s = stmt_get(ctx, a, ST_GET_FATIGUE, &q);
  if (s) return s;
  sqlite3_bind_int64(q, 1, id);
  size_t k = 0;
  int rc;
  while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
    sw_fatigue_counts_t *c = k < f->n_fatigue ? &f->fatigue[k] : NULL;
    if (!c || sqlite3_column_int64(q, 0) != (sqlite3_int64)k ||
        !column_str(q, 1, c->detail, sizeof c->detail) || !column_str(q, 3, c->path, sizeof c->path)) {
      s = inconsistent(ctx, a, pid, "fatigue rows do not match its detail count, or a text is too long");
      break;
    }
    c->counted = sqlite3_column_int(q, 2) != 0;
    c->cycles = sqlite3_column_double(q, 4);
    c->max_range_MPa = sqlite3_column_double(q, 5);
    k++;
  }
  if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading fatigue counts");
  if (!s && k != f->n_fatigue) s = inconsistent(ctx, a, pid, "fatigue rows missing");
  stmt_done(q);
  if (s || !f->n_fatigue) return s;
  if ((s = stmt_get(ctx, a, ST_GET_FATIGUE_BINS, &q))) return s;
  sqlite3_bind_int64(q, 1, id);
  while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
    sqlite3_int64 i = sqlite3_column_int64(q, 0), b = sqlite3_column_int64(q, 1);
    if (i < 0 || (size_t)i >= f->n_fatigue || b < 0 || b >= SW_FATIGUE_BINS) {
      s = inconsistent(ctx, a, pid, "a fatigue bin out of range");
      break;
    }
    f->fatigue[i].count[b] = sqlite3_column_double(q, 2);
    f->fatigue[i].range_sum_MPa[b] = sqlite3_column_double(q, 3);
  }
  if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading fatigue bins");
  stmt_done(q);
  return s;
}

/* Reads the passage row under st, then its sensors and profiles, into a new *out. */
static sw_status_t read_passage(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_stmt *st,
                                sw_passage_features_t **out) {
  *out = NULL;
  sqlite3_int64 id = sqlite3_column_int64(st, 0);
  sqlite3_int64 n_ref = sqlite3_column_int64(st, 23), n_sensors = sqlite3_column_int64(st, 24);
  sqlite3_int64 n_axles = sqlite3_column_int64(st, 14);
  sqlite3_int64 n_vehicles = sqlite3_column_int64(st, 28), n_aux = sqlite3_column_int64(st, 29);
  char pid[SW_ID_MAX];
  if (!column_str(st, 1, pid, sizeof pid)) snprintf(pid, sizeof pid, "(row %lld)", (long long)id);
  if (n_ref < 0 || n_ref > SW_MAX_REF_POSITIONS || n_sensors < 0 || n_sensors > (1 << 20) || n_axles < 0 ||
      n_axles > SW_MAX_AXLES || sqlite3_column_bytes(st, 15) != 8 * n_axles || n_vehicles < 0 ||
      n_vehicles > SW_MAX_AXLES || n_aux < 0 || n_aux > SW_RECORD_MAX_CHANNELS ||
      sqlite3_column_int64(st, 32) < 0 || sqlite3_column_int64(st, 32) > 4096)
    return inconsistent(ctx, a, pid,
                        "sensor, reference, axle, vehicle or auxiliary channel count out of range");
  sw_passage_features_t *f;
  sw_status_t s = sw_features_create(ctx, (size_t)n_sensors, (size_t)n_ref, &f);
  if (s) return s;
  bool ok = column_str(st, 1, f->passage, sizeof f->passage) &&
            column_str(st, 2, f->bridge, sizeof f->bridge) &&
            column_str(st, 4, f->start_utc, sizeof f->start_utc) &&
            column_str(st, 6, f->period, sizeof f->period) &&
            column_str(st, 7, f->declared_train, sizeof f->declared_train) &&
            column_str(st, 9, f->train, sizeof f->train);
  f->span = (unsigned)sqlite3_column_int64(st, 3);
  f->start_s = sqlite3_column_int64(st, 5);
  f->declared_speed_mps = column_f64(st, 8);
  f->train_match = column_f64(st, 10);
  f->train_disagrees = sqlite3_column_int(st, 11) != 0;
  f->speed_mps = column_f64(st, 12);
  f->direction = sqlite3_column_int(st, 13);
  f->n_axles = (unsigned)n_axles;
  const unsigned char *ax = sqlite3_column_blob(st, 15);
  for (unsigned k = 0; k < f->n_axles; k++)
    f->axle_m[k] = get_le64(ax + 8 * k);
  f->load_index = column_f64(st, 16);
  f->t_enter_s = column_f64(st, 17);
  f->t_leave_s = column_f64(st, 18);
  f->f1_hz = column_f64(st, 19);
  f->damping_ratio = column_f64(st, 20);
  f->free_snr_db = column_f64(st, 21);
  f->free_weak = sqlite3_column_int(st, 22) != 0;
  f->d_max_m = column_f64(st, 25);
  f->speed_u_mps = column_f64(st, 26);
  ok = ok && column_str(st, 27, f->method, sizeof f->method);
  f->temperature_c = column_f64(st, 30);
  ok = ok && column_str(st, 31, f->temperature_source, sizeof f->temperature_source);
  f->n_vehicles = (unsigned)n_vehicles;
  f->n_aux = (size_t)n_aux;
  sqlite3_int64 n_fatigue = sqlite3_column_int64(st, 32);
  f->train_mass_kg = column_f64(st, 33);
  f->train_mass_u_kg = column_f64(st, 34);
  f->weigh_bogies_joined = (unsigned)sqlite3_column_int64(st, 35);
  if ((n_aux > 0 && !(f->aux = sw_calloc(ctx, (size_t)n_aux, sizeof *f->aux))) ||
      (n_fatigue > 0 && sw_features_alloc_fatigue(ctx, f, (size_t)n_fatigue) != SW_OK)) {
    sw_features_destroy(f);
    return SW_ENOMEM;
  }
  if (!ok) {
    sw_features_destroy(f);
    return inconsistent(ctx, a, pid, "a text field is too long");
  }

  sqlite3_stmt *q;
  size_t k = 0;
  int rc;
  s = stmt_get(ctx, a, ST_GET_SENSORS, &q);
  if (!s) {
    sqlite3_bind_int64(q, 1, id);
    while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
      if (k >= f->n_sensors || sqlite3_column_int64(q, 0) != (sqlite3_int64)k) {
        s = inconsistent(ctx, a, pid, "sensor rows do not match its sensor count");
        break;
      }
      sw_sensor_features_t *x = &f->sensor[k];
      if (!column_str(q, 1, x->id, sizeof x->id) || !column_str(q, 3, x->fault, sizeof x->fault)) {
        s = inconsistent(ctx, a, pid, "a sensor id or fault text is too long");
        break;
      }
      x->faulty = sqlite3_column_int(q, 2) != 0;
      x->peak_ue = column_f64(q, 4);
      x->mode_amp = column_f64(q, 5);
      x->mode_phase_rad = column_f64(q, 6);
      x->area_ue_s = column_f64(q, 7);
      x->offset_ue = column_f64(q, 8);
      x->noise_ue = column_f64(q, 9);
      k++;
    }
    if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading sensor features");
    if (!s && k != f->n_sensors) s = inconsistent(ctx, a, pid, "sensor rows missing");
    stmt_done(q);
  }
  if (!s) s = stmt_get(ctx, a, ST_GET_PROFILES, &q);
  if (!s) {
    size_t r = 0;
    sqlite3_bind_int64(q, 1, id);
    while (!s && (rc = sqlite3_step(q)) == SQLITE_ROW) {
      if (r >= f->n_ref || sqlite3_column_int64(q, 0) != (sqlite3_int64)r ||
          (size_t)sqlite3_column_bytes(q, 2) != 8 * f->n_sensors) {
        s = inconsistent(ctx, a, pid, "profile rows do not match its reference and sensor counts");
        break;
      }
      f->ref_pos[r] = column_f64(q, 1);
      const unsigned char *b = sqlite3_column_blob(q, 2);
      for (size_t j = 0; j < f->n_sensors; j++)
        f->profile_ue[r * f->n_sensors + j] = get_le64(b + 8 * j);
      r++;
    }
    if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading profiles");
    if (!s && r != f->n_ref) s = inconsistent(ctx, a, pid, "profile rows missing");
    stmt_done(q);
  }
  if (!s) s = read_axles(ctx, a, id, pid, f);
  if (!s) s = read_vehicles(ctx, a, id, pid, f);
  if (!s) s = read_aux(ctx, a, id, pid, f);
  if (!s) s = read_fatigue(ctx, a, id, pid, f);
  if (s) {
    sw_features_destroy(f);
    return s;
  }
  *out = f;
  return SW_OK;
}

/* The passages of statement which (ST_GET_*), its parameters ?1 span (0: not
 * bound), ?2 period and, for ST_GET_BY_PASSAGE, ?1 the passage id. */
/* The passages of query which (its parameters: span, period, passage, and for
 * ST_GET_SPAN_TIME the time ranges tr[0..ntr), one query each, appended in order). */
static sw_status_t collect_passages(sw_ctx_t *ctx, sw_archive_t *a, int which, unsigned span,
                                    const char *period, const char *passage, const sw_time_range_t *tr,
                                    size_t ntr, sw_passage_features_t ***out, size_t *n) {
  *out = NULL;
  *n = 0;
  /* one read transaction: a consistent snapshot while an ingest writes */
  bool own = sqlite3_get_autocommit(a->db) != 0;
  sw_status_t s = own ? run(ctx, a, ST_BEGIN_READ, "reading passages") : SW_OK;
  if (s) return s;
  sqlite3_stmt *st;
  sw_passage_features_t **v = NULL;
  size_t nv = 0, cap = 0;
  for (size_t q = 0; !s && q < (tr ? ntr : 1); q++) {
    s = stmt_get(ctx, a, which, &st);
    if (s) break;
    if (span) sqlite3_bind_int64(st, 1, span);
    if (period) bind_str(st, 2, period);
    if (passage) bind_str(st, 1, passage);
    if (tr) {
      sqlite3_bind_int64(st, 3, tr[q].start_s);
      sqlite3_bind_int64(st, 4, tr[q].end_s);
    }
    int rc;
    while (!s && (rc = sqlite3_step(st)) == SQLITE_ROW) {
      if (nv == cap) {
        size_t nc = cap ? 2 * cap : 64;
        sw_passage_features_t **w = sw_realloc(ctx, v, nc, sizeof *v);
        if (!w) {
          s = SW_ENOMEM;
          break;
        }
        v = w;
        cap = nc;
      }
      s = read_passage(ctx, a, st, &v[nv]);
      if (!s) nv++;
    }
    if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading passages");
    stmt_done(st);
  }
  if (own) run(NULL, a, ST_COMMIT, "ending a read");
  if (s) {
    sw_archive_free_passages(v, nv);
    return s;
  }
  *out = v;
  *n = nv;
  return SW_OK;
}

sw_status_t sw_archive_get_passages(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *period,
                                    sw_passage_features_t ***out, size_t *n) {
  int which = span ? (period ? ST_GET_SPAN_PERIOD : ST_GET_SPAN) : (period ? ST_GET_PERIOD : ST_GET_ALL);
  return collect_passages(ctx, a, which, span, period, NULL, NULL, 0, out, n);
}

sw_status_t sw_archive_get_baseline_passages(sw_ctx_t *ctx, sw_archive_t *a, unsigned span,
                                             const char *baseline, sw_passage_features_t ***out, size_t *n) {
  *out = NULL;
  *n = 0;
  if (baseline && sw_baseline_is_period(baseline))
    return sw_archive_get_passages(ctx, a, span, baseline, out, n);
  sw_time_range_t tr[SW_BASELINE_MAX_RANGES];
  size_t ntr = 0;
  sw_status_t s = sw_baseline_parse(ctx, baseline, tr, SW_BASELINE_MAX_RANGES, &ntr);
  if (s) return s;
  return collect_passages(ctx, a, ST_GET_SPAN_TIME, span, NULL, NULL, tr, ntr, out, n);
}

sw_status_t sw_archive_find_passages(sw_ctx_t *ctx, sw_archive_t *a, const char *passage,
                                     sw_passage_features_t ***out, size_t *n) {
  *out = NULL;
  *n = 0;
  if (!passage) return sw_fail(ctx, SW_ESOFTWARE, "%s: no passage id to look up", a->path);
  return collect_passages(ctx, a, ST_GET_BY_PASSAGE, 0, NULL, passage, NULL, 0, out, n);
}

void sw_archive_free_passages(sw_passage_features_t **p, size_t n) {
  if (!p) return;
  for (size_t k = 0; k < n; k++)
    sw_features_destroy(p[k]);
  free(p);
}

void sw_archive_free_infl_sums(sw_infl_sums_t **s, size_t n) {
  if (!s) return;
  for (size_t k = 0; k < n; k++)
    sw_infl_sums_destroy(s[k]);
  free(s);
}

/* Column i, a BLOB of n float64, into v; false when its size differs. */
static bool column_blob_f64(sqlite3_stmt *q, int i, double *v, size_t n) {
  const unsigned char *p = sqlite3_column_blob(q, i);
  if ((size_t)sqlite3_column_bytes(q, i) != 8 * n || (n && !p)) return false;
  for (size_t k = 0; k < n; k++)
    v[k] = get_le64(p + 8 * k);
  return true;
}

/* One influence_sums row of q (INFL_COLUMNS) into *out. */
static sw_status_t read_infl(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_stmt *q, sw_infl_sums_t **out) {
  char pid[SW_ID_MAX] = "?";
  column_str(q, 0, pid, sizeof pid);
  sqlite3_int64 K = sqlite3_column_int64(q, 4), ns = sqlite3_column_int64(q, 5);
  if (K < 1 || K > 4096 || ns < 0 || ns > 4096) return inconsistent(ctx, a, pid, "influence sums' sizes");
  sw_infl_sums_t *m;
  sw_status_t s = sw_infl_sums_create(ctx, (size_t)K, (size_t)ns, &m);
  if (s) return s;
  size_t k = (size_t)K, n = (size_t)ns;
  double mass = column_f64(q, 1);
  m->weighed_kN = mass * SW_GRAVITY_MPS2 / 1e3;
  m->nominal_kN = column_f64(q, 2);
  m->n_eff = column_f64(q, 3);
  m->n_obs = column_f64(q, 13);
  m->temperature_c = column_f64(q, 14);
  const char *ids = (const char *)sqlite3_column_text(q, 6);
  size_t j = 0;
  for (const char *c = ids; c && *c && j < n; j++) {
    size_t len = strcspn(c, ",");
    if (len >= SW_ID_MAX) break;
    memcpy(m->sensor[j], c, len);
    m->sensor[j][len] = '\0';
    c += len + (c[len] == ',');
  }
  double *up = sw_calloc(ctx, k * (k + 1) / 2, sizeof *up);
  if (!up) {
    sw_infl_sums_destroy(m);
    return SW_ENOMEM;
  }
  bool ok = j == n && column_blob_f64(q, 7, m->node_m, k) && column_blob_f64(q, 8, up, k * (k + 1) / 2) &&
            column_blob_f64(q, 9, m->b, n * k) && column_blob_f64(q, 10, m->yy, n) &&
            column_blob_f64(q, 11, m->mb, n) && column_blob_f64(q, 12, m->mm, n);
  size_t r = 0;
  for (size_t i = 0; ok && i < k; i++)
    for (size_t c = i; c < k; c++, r++)
      m->A[i * k + c] = m->A[c * k + i] = up[r];
  free(up);
  if (!ok) {
    sw_infl_sums_destroy(m);
    return inconsistent(ctx, a, pid, "influence sums' arrays do not match their sizes");
  }
  *out = m;
  return SW_OK;
}

sw_status_t sw_archive_get_baseline_infl_sums(sw_ctx_t *ctx, sw_archive_t *a, unsigned span,
                                              const char *baseline, sw_infl_sums_t ***out, size_t *n) {
  *out = NULL;
  *n = 0;
  sw_time_range_t tr[SW_BASELINE_MAX_RANGES];
  size_t ntr = 0;
  bool period = baseline && sw_baseline_is_period(baseline);
  sw_status_t s = period ? SW_OK : sw_baseline_parse(ctx, baseline, tr, SW_BASELINE_MAX_RANGES, &ntr);
  if (s) return s;
  bool own = sqlite3_get_autocommit(a->db) != 0;
  s = own ? run(ctx, a, ST_BEGIN_READ, "reading influence sums") : SW_OK;
  if (s) return s;
  sw_infl_sums_t **v = NULL;
  size_t nv = 0, cap = 0;
  for (size_t r = 0; !s && r < (period ? 1 : ntr); r++) {
    sqlite3_stmt *st;
    s = stmt_get(ctx, a, period ? ST_GET_INFL_PERIOD : ST_GET_INFL_TIME, &st);
    if (s) break;
    sqlite3_bind_int64(st, 1, span);
    if (period) bind_str(st, 2, baseline);
    if (!period) {
      sqlite3_bind_int64(st, 3, tr[r].start_s);
      sqlite3_bind_int64(st, 4, tr[r].end_s);
    }
    int rc;
    while (!s && (rc = sqlite3_step(st)) == SQLITE_ROW) {
      if (nv == cap) {
        size_t nc = cap ? 2 * cap : 64;
        sw_infl_sums_t **w = sw_realloc(ctx, v, nc, sizeof *v);
        if (!w) {
          s = SW_ENOMEM;
          break;
        }
        v = w;
        cap = nc;
      }
      s = read_infl(ctx, a, st, &v[nv]);
      if (!s) nv++;
    }
    if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "reading influence sums");
    stmt_done(st);
  }
  if (own) run(NULL, a, ST_COMMIT, "ending a read");
  if (s) {
    sw_archive_free_infl_sums(v, nv);
    return s;
  }
  *out = v;
  *n = nv;
  return SW_OK;
}

sw_status_t sw_archive_list_periods(sw_ctx_t *ctx, sw_archive_t *a, sw_period_info_t **out, size_t *n) {
  *out = NULL;
  *n = 0;
  sqlite3_stmt *st;
  sw_status_t s = stmt_get(ctx, a, ST_LIST_PERIODS, &st);
  if (s) return s;
  sw_period_info_t *v = NULL;
  size_t nv = 0, cap = 0;
  int rc;
  while (!s && (rc = sqlite3_step(st)) == SQLITE_ROW) {
    if (nv == cap) {
      size_t nc = cap ? 2 * cap : 16;
      sw_period_info_t *w = sw_realloc(ctx, v, nc, sizeof *v);
      if (!w) {
        s = SW_ENOMEM;
        break;
      }
      v = w;
      cap = nc;
    }
    sw_period_info_t *p = &v[nv];
    memset(p, 0, sizeof *p);
    if (!column_str(st, 0, p->id, sizeof p->id)) {
      s = inconsistent(ctx, a, "(any)", "a period id is too long");
      break;
    }
    p->span = (unsigned)sqlite3_column_int64(st, 1);
    p->passages = sqlite3_column_int64(st, 2);
    p->first_start_s = sqlite3_column_int64(st, 3);
    p->last_start_s = sqlite3_column_int64(st, 4);
    nv++;
  }
  if (!s && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, "listing periods");
  stmt_done(st);
  if (s) {
    free(v);
    return s;
  }
  *out = v;
  *n = nv;
  return SW_OK;
}

sw_status_t sw_archive_count(sw_ctx_t *ctx, sw_archive_t *a, const char *table, long long *n) {
  *n = 0;
  size_t k, nt = sizeof count_tables / sizeof count_tables[0];
  for (k = 0; k < nt; k++)
    if (table && strcmp(table, count_tables[k]) == 0) break;
  if (k == nt)
    return sw_fail(ctx, SW_EUSAGE,
                   "%s: no table '%s' in the archive (tables: files, periods, passages, "
                   "sensor_features, faulty_sensors, profiles, rejections, baselines, baseline_periods, "
                   "calibrations, assessments, schema_migrations, meta, reports, axles, aux_features)",
                   a->path, table ? table : "(null)");
  char sql[96];
  snprintf(sql, sizeof sql, "SELECT count(*) FROM \"%s\"", count_tables[k]);
  char what[96];
  snprintf(what, sizeof what, "counting %s", count_tables[k]);
  return pragma_int(ctx, a, sql, n, what);
}

/* ---- baselines, calibrations and assessments ---- */

/* Prepares sql once for a rarely used statement; finalize with sqlite3_finalize. */
static sw_status_t prepare(sw_ctx_t *ctx, sw_archive_t *a, const char *sql, sqlite3_stmt **st,
                           const char *what) {
  int rc = sqlite3_prepare_v2(a->db, sql, -1, st, NULL);
  return rc == SQLITE_OK ? SW_OK : db_fail(ctx, a, rc, what);
}

/* Runs sql with the bindings set by bind (user data u) to its end, inside the
 * caller's transaction. */
static sw_status_t exec_bound(sw_ctx_t *ctx, sw_archive_t *a, const char *sql,
                              void (*bind)(sqlite3_stmt *, const void *), const void *u, const char *what) {
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a, sql, &st, what);
  if (s) return s;
  bind(st, u);
  int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  return rc == SQLITE_DONE || rc == SQLITE_ROW ? SW_OK : db_fail(ctx, a, rc, what);
}

typedef struct baseline_row {
  const char *period, *bridge, *note;
  unsigned span;
  long long passages, now;
  double f1, damping;
  sw_time_range_t range; /* of a baseline of several periods: the one being recorded */
} baseline_row_t;

static void bind_baseline(sqlite3_stmt *st, const void *u) {
  const baseline_row_t *r = u;
  bind_str(st, 1, r->period);
  bind_str(st, 2, r->bridge);
  sqlite3_bind_int64(st, 3, r->span);
  sqlite3_bind_int64(st, 4, r->now);
  sqlite3_bind_int64(st, 5, r->passages);
  bind_f64(st, 6, r->f1);
  bind_f64(st, 7, r->damping);
  bind_str(st, 8, r->note ? r->note : "");
}

static void bind_baseline_period(sqlite3_stmt *st, const void *u) {
  const baseline_row_t *r = u;
  bind_str(st, 1, r->period);
  bind_str(st, 2, r->bridge);
  sqlite3_bind_int64(st, 3, r->span);
}

static void bind_baseline_range(sqlite3_stmt *st, const void *u) {
  const baseline_row_t *r = u;
  bind_baseline_period(st, u);
  sqlite3_bind_int64(st, 4, r->range.start_s);
  sqlite3_bind_int64(st, 5, r->range.end_s);
}

sw_status_t sw_archive_put_baseline(sw_ctx_t *ctx, sw_archive_t *a, const char *period, const char *bridge,
                                    unsigned span, long long passages, double f1_hz, double damping_ratio,
                                    const char *note) {
  char what[160];
  snprintf(what, sizeof what, "marking period %s as the baseline of span %u", period, span);
  baseline_row_t r = {period, bridge, note, span, passages, archive_now_s(), f1_hz, damping_ratio, {0, 0}};
  sw_time_range_t tr[SW_BASELINE_MAX_RANGES];
  size_t ntr = 0;
  bool one = sw_baseline_is_period(period);
  sw_status_t s = one ? SW_OK : sw_baseline_parse(ctx, period, tr, SW_BASELINE_MAX_RANGES, &ntr);
  if (s) return s;
  bool own;
  s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  s = exec_bound(ctx, a,
                 "INSERT INTO baselines(id, bridge, span, created_s, passages, f1_hz, damping_ratio, note) "
                 "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) ON CONFLICT(id, bridge, span) DO UPDATE SET "
                 "created_s = excluded.created_s, passages = excluded.passages, f1_hz = excluded.f1_hz, "
                 "damping_ratio = excluded.damping_ratio, note = excluded.note",
                 bind_baseline, &r, what);
  if (!s && one)
    s = exec_bound(
        ctx, a,
        "INSERT OR IGNORE INTO baseline_periods(baseline, bridge, span, period) VALUES (?1, ?2, ?3, ?1)",
        bind_baseline_period, &r, what);
  /* a baseline of several periods: each period of the span's passages in its ranges */
  for (size_t k = 0; !s && k < ntr; k++) {
    r.range = tr[k];
    s = exec_bound(
        ctx, a,
        "INSERT OR IGNORE INTO baseline_periods(baseline, bridge, span, period) SELECT DISTINCT ?1, ?2, "
        "?3, period FROM passages WHERE span = ?3 AND start_s >= ?4 AND start_s < ?5",
        bind_baseline_range, &r, what);
  }
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

typedef struct calibration_row {
  const char *baseline, *bridge, *method, *json;
  unsigned span;
  long long now;
  double objective;
} calibration_row_t;

static void bind_calibration(sqlite3_stmt *st, const void *u) {
  const calibration_row_t *r = u;
  bind_str(st, 1, r->baseline);
  bind_str(st, 2, r->bridge);
  sqlite3_bind_int64(st, 3, r->span);
  sqlite3_bind_int64(st, 4, r->now);
  bind_str(st, 5, r->method);
  bind_str(st, 6, r->json);
  bind_f64(st, 7, r->objective);
}

sw_status_t sw_archive_put_calibration(sw_ctx_t *ctx, sw_archive_t *a, const char *baseline,
                                       const char *bridge, unsigned span, const char *method,
                                       const char *parameters_json, double objective) {
  char what[160];
  snprintf(what, sizeof what, "storing the calibration of span %u against %s", span, baseline);
  calibration_row_t r = {baseline, bridge, method, parameters_json, span, archive_now_s(), objective};
  bool own;
  sw_status_t s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  s = exec_bound(ctx, a,
                 "INSERT INTO calibrations(baseline, bridge, span, created_s, method, parameters, objective) "
                 "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
                 bind_calibration, &r, what);
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

sw_status_t sw_archive_get_calibration(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                       const char *baseline, bool *found, char *baseline_out,
                                       size_t baseline_len, char **parameters_json) {
  *found = false;
  *parameters_json = NULL;
  char what[160];
  snprintf(what, sizeof what, "reading the calibration of span %u", span);
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a,
                          "SELECT baseline, parameters FROM calibrations WHERE bridge = ?1 AND span = ?2 "
                          "AND (?3 IS NULL OR baseline = ?3) ORDER BY id DESC LIMIT 1",
                          &st, what);
  if (s) return s;
  bind_str(st, 1, bridge);
  sqlite3_bind_int64(st, 2, span);
  if (baseline)
    bind_str(st, 3, baseline);
  else
    sqlite3_bind_null(st, 3);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    const char *b = (const char *)sqlite3_column_text(st, 0), *j = (const char *)sqlite3_column_text(st, 1);
    snprintf(baseline_out, baseline_len, "%s", b ? b : "");
    *parameters_json = sw_strdup(ctx, j ? j : "{}");
    s = *parameters_json ? SW_OK : SW_ENOMEM;
    *found = s == SW_OK;
  } else if (rc != SQLITE_DONE) {
    s = db_fail(ctx, a, rc, what);
  }
  sqlite3_finalize(st);
  return s;
}

typedef struct assessment_row {
  const char *bridge, *period, *baseline, *condition, *json;
  unsigned span;
  long long now, used, rejected;
} assessment_row_t;

static void bind_assessment(sqlite3_stmt *st, const void *u) {
  const assessment_row_t *r = u;
  bind_str(st, 1, r->bridge);
  sqlite3_bind_int64(st, 2, r->span);
  bind_str(st, 3, r->period);
  bind_str(st, 4, r->baseline);
  sqlite3_bind_int64(st, 5, r->now);
  sqlite3_bind_int64(st, 6, r->used);
  sqlite3_bind_int64(st, 7, r->rejected);
  bind_str(st, 8, r->condition);
  bind_str(st, 9, r->json);
}

sw_status_t sw_archive_put_assessment(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                      const char *period, const char *baseline, long long passages_used,
                                      long long passages_rejected, const char *condition,
                                      const char *result_json) {
  char what[160];
  snprintf(what, sizeof what, "storing the assessment of span %u for %s", span, period);
  assessment_row_t r = {bridge, period,          baseline,      condition,        result_json,
                        span,   archive_now_s(), passages_used, passages_rejected};
  bool own;
  sw_status_t s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  s = exec_bound(ctx, a,
                 "INSERT INTO assessments(bridge, span, period, baseline, created_s, passages_used, "
                 "passages_rejected, condition, result) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) "
                 "ON CONFLICT(bridge, span, period, baseline) DO UPDATE SET created_s = excluded.created_s, "
                 "passages_used = excluded.passages_used, passages_rejected = excluded.passages_rejected, "
                 "condition = excluded.condition, result = excluded.result",
                 bind_assessment, &r, what);
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

sw_status_t sw_archive_count_rejections(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *period,
                                        long long *n) {
  *n = 0;
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a, "SELECT count(*) FROM rejections WHERE span = ?1 AND period = ?2", &st,
                          "counting rejections");
  if (s) return s;
  sqlite3_bind_int64(st, 1, span);
  bind_str(st, 2, period);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW)
    *n = sqlite3_column_int64(st, 0);
  else
    s = db_fail(ctx, a, rc, "counting rejections");
  sqlite3_finalize(st);
  return s;
}

sw_status_t sw_archive_passage_source(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                      const char *passage, bool *found, char *path, size_t path_len) {
  *found = false;
  sqlite3_stmt *st = NULL;
  sw_status_t s =
      prepare(ctx, a, "SELECT source_path FROM passages WHERE bridge = ?1 AND span = ?2 AND passage = ?3",
              &st, "reading a passage's source");
  if (s) return s;
  bind_str(st, 1, bridge);
  sqlite3_bind_int64(st, 2, span);
  bind_str(st, 3, passage);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    const char *p = (const char *)sqlite3_column_text(st, 0);
    snprintf(path, path_len, "%s", p ? p : "");
    *found = true;
  } else if (rc != SQLITE_DONE) {
    s = db_fail(ctx, a, rc, "reading a passage's source");
  }
  sqlite3_finalize(st);
  return s;
}

void sw_archive_free_strings(char **s, size_t n) {
  for (size_t i = 0; s && i < n; i++)
    free(s[i]);
  free(s);
}

/* Steps st to its end, collecting its first ncols (≤ 4) text columns of every row
 * into cols[c] (arrays of *n malloc'd strings; freed with sw_archive_free_strings). */
static sw_status_t collect_text_rows(sw_ctx_t *ctx, sw_archive_t *a, sqlite3_stmt *st, size_t ncols,
                                     char ***cols, size_t *n, const char *what) {
  for (size_t c = 0; c < ncols; c++)
    cols[c] = NULL;
  *n = 0;
  size_t cap = 0;
  sw_status_t s = SW_OK;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    if (*n == cap) {
      size_t nc = cap ? 2 * cap : 16;
      for (size_t c = 0; c < ncols && s == SW_OK; c++) {
        char **p = realloc(cols[c], nc * sizeof *p);
        if (p)
          cols[c] = p;
        else
          s = sw_fail(ctx, SW_ENOMEM, "out of memory %s", what);
      }
      if (s) break;
      cap = nc;
    }
    for (size_t c = 0; c < ncols; c++) {
      const char *t = (const char *)sqlite3_column_text(st, (int)c);
      cols[c][*n] = sw_strdup(ctx, t ? t : "");
      if (!cols[c][*n]) s = SW_ENOMEM;
    }
    (*n)++;
    if (s) break;
  }
  if (s == SW_OK && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, what);
  if (s) {
    for (size_t c = 0; c < ncols; c++) {
      sw_archive_free_strings(cols[c], *n);
      cols[c] = NULL;
    }
    *n = 0;
  }
  return s;
}

sw_status_t sw_archive_get_assessments(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                       const char *baseline, const char *up_to, char ***periods,
                                       char ***results, size_t *n) {
  *periods = *results = NULL;
  *n = 0;
  const char *what = "reading the span's assessments";
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a,
                          "SELECT s.period, s.result FROM assessments s JOIN periods p ON p.id = s.period "
                          "WHERE s.bridge = ?1 AND s.span = ?2 AND s.baseline = ?3 AND p.start_s <= "
                          "(SELECT start_s FROM periods WHERE id = ?4) ORDER BY p.start_s, s.period",
                          &st, what);
  if (s) return s;
  bind_str(st, 1, bridge);
  sqlite3_bind_int64(st, 2, span);
  bind_str(st, 3, baseline);
  bind_str(st, 4, up_to);
  char **cols[2];
  s = collect_text_rows(ctx, a, st, 2, cols, n, what);
  sqlite3_finalize(st);
  *periods = cols[0];
  *results = cols[1];
  return s;
}

sw_status_t sw_archive_stale_reports(sw_ctx_t *ctx, sw_archive_t *a, sw_report_due_t **out, size_t *n) {
  *out = NULL;
  *n = 0;
  const char *what = "finding the periods with new passages";
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(
      ctx, a,
      "SELECT p.bridge, p.span, p.period, max(p.id) FROM passages p JOIN periods q ON q.id = "
      "p.period LEFT JOIN reports r ON r.bridge = p.bridge AND r.span = p.span AND r.period = "
      "p.period GROUP BY p.bridge, p.span, p.period HAVING max(p.id) > coalesce(max(r.last_passage_id), 0) "
      "ORDER BY p.bridge, p.span, min(q.start_s)",
      &st, what);
  if (s) return s;
  size_t cap = 0;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    if (*n == cap) {
      size_t nc = cap ? 2 * cap : 16;
      sw_report_due_t *p = realloc(*out, nc * sizeof *p);
      if (!p) {
        s = sw_fail(ctx, SW_ENOMEM, "out of memory %s", what);
        break;
      }
      *out = p;
      cap = nc;
    }
    sw_report_due_t *d = &(*out)[(*n)++];
    const char *b = (const char *)sqlite3_column_text(st, 0), *pe = (const char *)sqlite3_column_text(st, 2);
    snprintf(d->bridge, sizeof d->bridge, "%s", b ? b : "");
    d->span = (unsigned)sqlite3_column_int64(st, 1);
    snprintf(d->period, sizeof d->period, "%s", pe ? pe : "");
    d->last_passage_id = sqlite3_column_int64(st, 3);
  }
  if (s == SW_OK && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, what);
  sqlite3_finalize(st);
  if (s) {
    free(*out);
    *out = NULL;
    *n = 0;
  }
  return s;
}

typedef struct report_row {
  const sw_report_due_t *d;
  long long now;
} report_row_t;

static void bind_report(sqlite3_stmt *st, const void *u) {
  const report_row_t *r = u;
  bind_str(st, 1, r->d->bridge);
  sqlite3_bind_int64(st, 2, r->d->span);
  bind_str(st, 3, r->d->period);
  sqlite3_bind_int64(st, 4, r->d->last_passage_id);
  sqlite3_bind_int64(st, 5, r->now);
}

sw_status_t sw_archive_put_report(sw_ctx_t *ctx, sw_archive_t *a, const sw_report_due_t *d) {
  char what[160];
  snprintf(what, sizeof what, "recording the report of span %u for %s", d->span, d->period);
  report_row_t r = {d, archive_now_s()};
  bool own;
  sw_status_t s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  s = exec_bound(
      ctx, a,
      "INSERT INTO reports(bridge, span, period, last_passage_id, written_s) VALUES (?1, ?2, ?3, ?4, ?5) "
      "ON CONFLICT(bridge, span, period) DO UPDATE SET last_passage_id = excluded.last_passage_id, "
      "written_s = excluded.written_s",
      bind_report, &r, what);
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

sw_status_t sw_archive_latest_assessments(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge,
                                          unsigned **spans, char ***periods, char ***baselines,
                                          char ***results, size_t *n) {
  *spans = NULL;
  *periods = *baselines = *results = NULL;
  *n = 0;
  const char *what = "reading the latest assessments";
  sqlite3_stmt *st = NULL;
  sw_status_t s =
      prepare(ctx, a,
              "SELECT s.span, s.period, s.baseline, s.result FROM assessments s JOIN periods p ON p.id = "
              "s.period WHERE s.bridge = ?1 ORDER BY s.span, p.start_s DESC, s.created_s DESC, s.id DESC",
              &st, what);
  if (s) return s;
  bind_str(st, 1, bridge);
  size_t cap = 0;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    unsigned span = (unsigned)sqlite3_column_int64(st, 0);
    if (*n && (*spans)[*n - 1] == span) continue; /* the first row of a span is its latest */
    if (*n == cap) {
      size_t nc = cap ? 2 * cap : 16;
      unsigned *sp = realloc(*spans, nc * sizeof *sp);
      if (sp) *spans = sp;
      char **p = sp ? realloc(*periods, nc * sizeof *p) : NULL;
      if (p) *periods = p;
      char **b = p ? realloc(*baselines, nc * sizeof *b) : NULL;
      if (b) *baselines = b;
      char **r = b ? realloc(*results, nc * sizeof *r) : NULL;
      if (r) *results = r;
      if (!r) {
        s = sw_fail(ctx, SW_ENOMEM, "out of memory %s", what);
        break;
      }
      cap = nc;
    }
    const char *pe = (const char *)sqlite3_column_text(st, 1), *ba = (const char *)sqlite3_column_text(st, 2),
               *re = (const char *)sqlite3_column_text(st, 3);
    (*spans)[*n] = span;
    (*periods)[*n] = sw_strdup(ctx, pe ? pe : "");
    (*baselines)[*n] = sw_strdup(ctx, ba ? ba : "");
    (*results)[*n] = sw_strdup(ctx, re ? re : "{}");
    (*n)++;
    if (!(*periods)[*n - 1] || !(*baselines)[*n - 1] || !(*results)[*n - 1]) {
      s = SW_ENOMEM;
      break;
    }
  }
  if (s == SW_OK && rc != SQLITE_DONE) s = db_fail(ctx, a, rc, what);
  sqlite3_finalize(st);
  if (s) {
    free(*spans);
    sw_archive_free_strings(*periods, *n);
    sw_archive_free_strings(*baselines, *n);
    sw_archive_free_strings(*results, *n);
    *spans = NULL;
    *periods = *baselines = *results = NULL;
    *n = 0;
  }
  return s;
}

sw_status_t sw_archive_get_rejections(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *period,
                                      char ***paths, char ***reasons, size_t *n) {
  *paths = *reasons = NULL;
  *n = 0;
  const char *what = "reading the rejections";
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(
      ctx, a, "SELECT path, reason FROM rejections WHERE span = ?1 AND period = ?2 ORDER BY rejected_s, id",
      &st, what);
  if (s) return s;
  sqlite3_bind_int64(st, 1, span);
  bind_str(st, 2, period);
  char **cols[2];
  s = collect_text_rows(ctx, a, st, 2, cols, n, what);
  sqlite3_finalize(st);
  *paths = cols[0];
  *reasons = cols[1];
  return s;
}

sw_status_t sw_archive_fatigue_sum(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *detail,
                                   const char *period, bool cumulative, sw_fatigue_sum_t *out) {
  memset(out, 0, sizeof *out);
  snprintf(out->counts.detail, sizeof out->counts.detail, "%s", detail);
  char what[160];
  snprintf(what, sizeof what, "summing the fatigue counts of detail %s over span %u, period %s", detail, span,
           period);
  sqlite3_stmt *q;
  bool own = sqlite3_get_autocommit(a->db) != 0;
  sw_status_t s = own ? run(ctx, a, ST_BEGIN_READ, what) : SW_OK;
  if (s) return s;
  int rc = SQLITE_DONE;
  for (int which = ST_SUM_FATIGUE; !s && which <= ST_SUM_FATIGUE_BINS; which++) {
    if ((s = stmt_get(ctx, a, which, &q))) break;
    sqlite3_bind_int64(q, 1, span);
    bind_str(q, 2, detail);
    bind_str(q, 3, period);
    sqlite3_bind_int(q, 4, cumulative);
    while ((rc = sqlite3_step(q)) == SQLITE_ROW) {
      if (which == ST_SUM_FATIGUE) {
        out->passages = (size_t)sqlite3_column_int64(q, 0);
        out->counted = (size_t)sqlite3_column_double(q, 1);
        out->counts.cycles = sqlite3_column_double(q, 2);
        out->counts.max_range_MPa = sqlite3_column_double(q, 3);
      } else {
        sqlite3_int64 b = sqlite3_column_int64(q, 0);
        if (b < 0 || b >= SW_FATIGUE_BINS) continue; /* the table's CHECK keeps them in */
        out->counts.count[b] = sqlite3_column_double(q, 1);
        out->counts.range_sum_MPa[b] = sqlite3_column_double(q, 2);
      }
    }
    stmt_done(q);
    if (rc != SQLITE_DONE) s = db_fail(ctx, a, rc, what);
  }
  if (own) run(NULL, a, ST_COMMIT, "ending a read");
  out->counts.counted = out->counted > 0;
  return s;
}

/* ---- notifications (issue 24) ---- */

sw_status_t sw_archive_previous_condition(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                          const char *period, bool *found, char *period_out,
                                          size_t period_len, char *condition, size_t condition_len) {
  *found = false;
  const char *what = "reading the previous period's condition";
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a,
                          "SELECT s.period, s.condition FROM assessments s JOIN periods p ON p.id = s.period "
                          "WHERE s.bridge = ?1 AND s.span = ?2 AND p.start_s < (SELECT start_s FROM periods "
                          "WHERE id = ?3) ORDER BY p.start_s DESC, s.created_s DESC, s.id DESC LIMIT 1",
                          &st, what);
  if (s) return s;
  bind_str(st, 1, bridge);
  sqlite3_bind_int64(st, 2, span);
  bind_str(st, 3, period);
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    *found = column_str(st, 0, period_out, period_len) && column_str(st, 1, condition, condition_len);
    if (!*found) s = sw_fail(ctx, SW_EDATA, "%s: %s: a stored value too long", a->path, what);
  } else if (rc != SQLITE_DONE) {
    s = db_fail(ctx, a, rc, what);
  }
  sqlite3_finalize(st);
  return s;
}

sw_status_t sw_archive_notified(sw_ctx_t *ctx, sw_archive_t *a, const char *kind, const char *bridge,
                                unsigned span, const char *period, const char *sensor, bool *found,
                                char *new_condition, size_t n) {
  *found = false;
  const char *what = "reading what was notified";
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a,
                          "SELECT new_condition FROM notifications WHERE bridge = ?1 AND span = ?2 AND "
                          "period = ?3 AND kind = ?4 AND sensor = ?5 ORDER BY id DESC LIMIT 1",
                          &st, what);
  if (s) return s;
  bind_str(st, 1, bridge);
  sqlite3_bind_int64(st, 2, span);
  bind_str(st, 3, period);
  bind_str(st, 4, kind);
  bind_str(st, 5, sensor ? sensor : "");
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    *found = true;
    if (!column_str(st, 0, new_condition, n))
      s = sw_fail(ctx, SW_EDATA, "%s: %s: a stored value too long", a->path, what);
  } else if (rc != SQLITE_DONE) {
    s = db_fail(ctx, a, rc, what);
  }
  sqlite3_finalize(st);
  return s;
}

static void bind_notification(sqlite3_stmt *st, const void *u) {
  const sw_notification_t *r = u;
  bind_str(st, 1, r->kind);
  bind_str(st, 2, r->bridge);
  sqlite3_bind_int64(st, 3, r->span);
  bind_str(st, 4, r->period);
  bind_str(st, 5, r->sensor ? r->sensor : "");
  bind_str(st, 6, r->old_condition ? r->old_condition : "");
  bind_str(st, 7, r->new_condition ? r->new_condition : "");
  bind_str(st, 8, r->reasons ? r->reasons : "");
  bind_str(st, 9, r->command ? r->command : "");
  bind_str(st, 10, r->mail ? r->mail : "");
  sqlite3_bind_int64(st, 11, archive_now_s());
}

sw_status_t sw_archive_put_notification(sw_ctx_t *ctx, sw_archive_t *a, const sw_notification_t *r) {
  const char *what = "recording a notification";
  bool own;
  sw_status_t s = tx_begin(ctx, a, &own, what);
  if (s) return s;
  s = exec_bound(
      ctx, a,
      "INSERT INTO notifications(kind, bridge, span, period, sensor, old_condition, new_condition, "
      "reasons, command, mail, notified_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
      bind_notification, r, what);
  if (s) {
    tx_abort(a, own);
    return s;
  }
  return tx_end(ctx, a, own, what);
}

sw_status_t sw_archive_rejections_after(sw_ctx_t *ctx, sw_archive_t *a, long long after_id,
                                        long long *last_id, char ***paths, char ***reasons, size_t *n) {
  *paths = *reasons = NULL;
  *n = 0;
  const char *what = "reading the new rejections";
  sqlite3_stmt *st = NULL;
  sw_status_t s = prepare(ctx, a, "SELECT coalesce(max(id), 0) FROM rejections", &st, what);
  if (s) return s;
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) *last_id = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  if (rc != SQLITE_ROW) return db_fail(ctx, a, rc, what);
  if (after_id < 0) return SW_OK;
  s = prepare(ctx, a, "SELECT path, reason FROM rejections WHERE id > ?1 AND id <= ?2 ORDER BY id", &st,
              what);
  if (s) return s;
  sqlite3_bind_int64(st, 1, after_id);
  sqlite3_bind_int64(st, 2, *last_id);
  char **cols[2];
  s = collect_text_rows(ctx, a, st, 2, cols, n, what);
  sqlite3_finalize(st);
  *paths = cols[0];
  *reasons = cols[1];
  return s;
}
