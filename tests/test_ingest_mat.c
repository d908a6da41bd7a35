/* MATLAB files through ingest: simulated passages of the preset written as a
 * campaign would publish them (one .mat a passage, written here with libmatio: MAT v5
 * compressed with a struct of labels, samples x channels and the rate, the start a
 * datenum; MAT v7.3 with top-level variables, channels x samples in single precision,
 * a time vector, the start as ISO text and one gauge as a half bridge's output in
 * V/V), ingested by a configuration with their dialects: the trains identified, the
 * features those of the same passages read from strainwatch's own CSV, a damaged file
 * rejected with its reason while the others go in. */
#include <math.h>
#include <matio.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "sw_config.h"
#include "sw_io.h"
#include "sw_pipeline.h"

static char dir[256];

/* The first record file under folder sub of dir (a simulated passage), parsed. */
static sw_record_t *read_record(const char *sub) {
  char cmd[512], path[512] = "";
  snprintf(cmd, sizeof cmd, "ls %s/%s/*.csv | head -1", dir, sub);
  FILE *p = popen(cmd, "r");
  if (!p || !fgets(path, sizeof path, p)) {
    if (p) pclose(p);
    return NULL;
  }
  pclose(p);
  path[strcspn(path, "\n")] = '\0';
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char *data = NULL;
  size_t len = 0;
  sw_record_t *r = NULL;
  sw_dialect_t d;
  sw_dialect_default(&d);
  if (sw_file_read_all(&ctx, path, SW_RECORD_MAX_BYTES, &data, &len) == SW_OK)
    (void)sw_record_parse_csv(&ctx, data, len, path, &d, NULL, 0, &r);
  free(data);
  return r;
}

/* A cell array of the record's channel ids renamed "SG01" ... (S01 -> SG01). */
static matvar_t *labels_cell(const char *name, const sw_record_t *r) {
  size_t dims[2] = {1, r->n_channels};
  matvar_t **cells = calloc(r->n_channels, sizeof *cells);
  for (size_t c = 0; c < r->n_channels; c++) {
    char lab[SW_ID_MAX];
    snprintf(lab, sizeof lab, "SG%s", r->channel[c] + 1);
    size_t cd[2] = {1, strlen(lab)};
    cells[c] = Mat_VarCreate(NULL, MAT_C_CHAR, MAT_T_UINT8, 2, cd, lab, 0);
  }
  matvar_t *v = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, cells, 0);
  free(cells); /* the cell variable owns the elements */
  return v;
}

static matvar_t *scalar(const char *name, double x) {
  size_t dims[2] = {1, 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &x, 0);
}

/* MAT v5, compressed: rec = struct(labels, data (samples x channels, microstrain), fs,
 * start (datenum)). */
static int write_v5(const sw_record_t *r, const char *path) {
  mat_t *m = Mat_CreateVer(path, NULL, MAT_FT_MAT5);
  if (!m) return -1;
  size_t ns = r->n_samples, nc = r->n_channels;
  double *col = malloc(ns * nc * sizeof *col); /* column-major: samples down, channels across */
  for (size_t s = 0; s < ns; s++)
    for (size_t c = 0; c < nc; c++)
      col[c * ns + s] = r->ue[s * nc + c];
  size_t ddims[2] = {ns, nc}, one[2] = {1, 1};
  long long t0;
  sw_time_parse_utc(NULL, r->start_utc, &t0, NULL);
  const char *fields[] = {"labels", "data", "fs", "start"};
  matvar_t *st = Mat_VarCreateStruct("rec", 2, one, fields, 4);
  Mat_VarSetStructFieldByName(st, "labels", 0, labels_cell("labels", r));
  Mat_VarSetStructFieldByName(st, "data", 0,
                              Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, ddims, col, 0));
  Mat_VarSetStructFieldByName(st, "fs", 0, scalar("fs", r->rate_hz));
  Mat_VarSetStructFieldByName(st, "start", 0, scalar("start", 719529.0 + (double)t0 / 86400.0));
  int rc = Mat_VarWrite(m, st, MAT_COMPRESSION_ZLIB);
  Mat_VarFree(st);
  Mat_Close(m);
  free(col);
  return rc;
}

/* MAT v7.3: labels (cell), data (single, channels x samples: row-major of the record
 * is column-major of it), t (s), start (ISO text); channel hb as a half bridge
 * (bending) of gauge factor 2 in V/V: r = GF ε / 2. */
static int write_v73(const sw_record_t *r, const char *path, size_t hb) {
  mat_t *m = Mat_CreateVer(path, NULL, MAT_FT_MAT73);
  if (!m) return -1;
  size_t ns = r->n_samples, nc = r->n_channels;
  float *d = malloc(ns * nc * sizeof *d);
  double *t = malloc(ns * sizeof *t);
  for (size_t s = 0; s < ns; s++) {
    t[s] = (double)s / r->rate_hz;
    for (size_t c = 0; c < nc; c++)
      d[s * nc + c] = (float)(c == hb ? 2.0 * r->ue[s * nc + c] * 1e-6 / 2.0 : r->ue[s * nc + c]);
  }
  size_t ddims[2] = {nc, ns}, tdims[2] = {ns, 1}, sdims[2] = {1, strlen(r->start_utc)};
  matvar_t *v[4] = {labels_cell("labels", r),
                    Mat_VarCreate("data", MAT_C_SINGLE, MAT_T_SINGLE, 2, ddims, d, 0),
                    Mat_VarCreate("t", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, tdims, t, 0),
                    Mat_VarCreate("start", MAT_C_CHAR, MAT_T_UINT8, 2, sdims, (void *)r->start_utc, 0)};
  int rc = 0;
  for (size_t k = 0; k < 4; k++) {
    rc |= Mat_VarWrite(m, v[k], MAT_COMPRESSION_NONE);
    Mat_VarFree(v[k]);
  }
  Mat_Close(m);
  free(d);
  free(t);
  return rc;
}

/* The configuration: the preset and the two dialects (the v7.3 one with channel hb's
 * bridge), written to dir/mat.yaml. */
static int write_config(const sw_record_t *r, size_t hb) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (sw_config_load_preset(&ctx, SW_CONFIG_DEFAULT_PRESET, &cfg) != SW_OK) return -1;
  char path[300];
  snprintf(path, sizeof path, "%s/mat.yaml", dir);
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  sw_config_write(cfg, f);
  sw_config_destroy(cfg);
  fprintf(f,
          "dialects:\n"
          "  - name: campaign-v5\n    files: \"*-v5.mat\"\n    format: matlab\n    span: 2\n"
          "    matlab: {labels: rec.labels, data: rec.data, rate: rec.fs, start: rec.start}\n    columns:\n");
  for (size_t c = 0; c < r->n_channels; c++)
    fprintf(f, "      - {column: SG%s, id: %s}\n", r->channel[c] + 1, r->channel[c]);
  fprintf(f, "  - name: campaign-v73\n    files: \"*-v73.mat\"\n    format: matlab\n    span: 2\n"
             "    matlab: {labels: labels, data: data, time: t, start: start}\n    columns:\n");
  for (size_t c = 0; c < r->n_channels; c++)
    fprintf(f, "      - {column: SG%s, id: %s%s}\n", r->channel[c] + 1, r->channel[c],
            c == hb ? ", unit: V/V, bridge: half-bending, gauge_factor: 2.0" : "");
  return fclose(f);
}

static sw_status_t ingest(const char *sub, const char *db, sw_ingest_stats_t *stats) {
  char in[300], cfgp[300], arch[300];
  snprintf(in, sizeof in, "%s/%s", dir, sub);
  snprintf(cfgp, sizeof cfgp, "%s/mat.yaml", dir);
  snprintf(arch, sizeof arch, "%s/%s", dir, db);
  sw_ingest_options_t o;
  sw_ingest_options_init(&o);
  o.config_path = cfgp;
  o.archive = arch;
  const char *paths[1] = {in};
  o.paths = paths;
  o.n_paths = 1;
  o.jobs = 1;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  sw_status_t st = sw_pipeline_ingest(&ctx, &o, stats);
  if (st != SW_OK) fprintf(stderr, "ingest %s: %s\n", sub, ctx.msg);
  return st;
}

/* One text or number from archive db by query q (first column of the first row). */
static void query(const char *db, const char *q, char *out, size_t n) {
  char path[300];
  snprintf(path, sizeof path, "%s/%s", dir, db);
  sqlite3 *s = NULL;
  out[0] = '\0';
  if (sqlite3_open_v2(path, &s, SQLITE_OPEN_READONLY, NULL) == SQLITE_OK) {
    sqlite3_stmt *stmt = NULL;
    if (sqlite3_prepare_v2(s, q, -1, &stmt, NULL) == SQLITE_OK && sqlite3_step(stmt) == SQLITE_ROW &&
        sqlite3_column_text(stmt, 0))
      snprintf(out, n, "%s", (const char *)sqlite3_column_text(stmt, 0));
    sqlite3_finalize(stmt);
  }
  sqlite3_close(s);
}

static double qnum(const char *db, const char *q) {
  char b[128];
  query(db, q, b, sizeof b);
  return b[0] ? strtod(b, NULL) : NAN;
}

int main(void) {
  snprintf(dir, sizeof dir, "/tmp/sw-test-ingest-mat-XXXXXX");
  if (!CHECK_SETUP(mkdtemp(dir) == NULL, "mkdtemp")) return check_summary();
  /* two passages of the preset: a CRH2 at 70 m/s, a CRH380A at 85 m/s */
  static const struct {
    const char *train, *sub;
    double v;
  } pass[2] = {{"CRH2", "a", 70.0}, {"CRH380A", "b", 85.0}};
  sw_record_t *rec[2] = {NULL, NULL};
  for (size_t i = 0; i < 2; i++) {
    char out[300];
    snprintf(out, sizeof out, "%s/csv/%s", dir, pass[i].sub);
    sw_simulate_options_t so;
    sw_simulate_options_init(&so);
    so.out_dir = out;
    so.period = "2026-03";
    so.passages = 1;
    so.seed = 7 + i;
    so.train = pass[i].train;
    so.speed_mps = pass[i].v;
    so.jobs = 1;
    FILE *devnull = fopen("/dev/null", "w");
    so.out = devnull;
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    ctx.log = NULL;
    CHECK_SETUP(sw_pipeline_simulate(&ctx, &so), ctx.msg);
    fclose(devnull);
    char sub[32];
    snprintf(sub, sizeof sub, "csv/%s", pass[i].sub);
    rec[i] = read_record(sub);
  }
  if (!CHECK_SETUP(rec[0] == NULL || rec[1] == NULL, "the simulated records")) return check_summary();
  const size_t hb = 15; /* S16, at mid-span */
  char p[400];
  snprintf(p, sizeof p, "%s/mat", dir);
  mkdir(p, 0755);
  snprintf(p, sizeof p, "%s/mat/a-v5.mat", dir);
  CHECK(write_v5(rec[0], p) == 0);
  snprintf(p, sizeof p, "%s/mat/b-v73.mat", dir);
  CHECK(write_v73(rec[1], p, hb) == 0);
  /* a damaged copy: the v5 file cut in half */
  snprintf(p, sizeof p, "%s/mat/a-v5.mat", dir);
  struct stat sb;
  CHECK(stat(p, &sb) == 0);
  char cut[400];
  snprintf(cut, sizeof cut, "cd %s/mat && head -c %lld a-v5.mat > cut-v5.mat", dir,
           (long long)sb.st_size / 2);
  CHECK(system(cut) == 0);
  /* a FIFO with a MATLAB file's name: refused without waiting for a writer */
  snprintf(cut, sizeof cut, "cd %s/mat && mkfifo pipe-v5.mat", dir);
  CHECK(system(cut) == 0);
  /* a MATLAB file no dialect's pattern matches */
  snprintf(cut, sizeof cut, "cd %s/mat && cp b-v73.mat other.mat", dir);
  CHECK(system(cut) == 0);
  CHECK(write_config(rec[0], hb) == 0);

  sw_ingest_stats_t st_csv = {0}, st_mat = {0};
  CHECK(ingest("csv", "csv.db", &st_csv) == SW_OK);
  CHECK(ingest("mat", "mat.db", &st_mat) == SW_OK);
  CHECK(st_csv.ingested == 2);
  CHECK(st_mat.files == 5);
  CHECK(st_mat.ingested == 2);
  CHECK(st_mat.rejected == 3);
  char b[512];
  query("mat.db", "select reason from rejections where reason like '%cut-v5.mat%'", b, sizeof b);
  CHECK_CONTAINS(b, "truncated");
  printf("the cut file: %s\n", b);
  query("mat.db", "select reason from rejections where reason like '%other.mat%'", b, sizeof b);
  CHECK_CONTAINS(b, "a MATLAB file, but no dialect with format: matlab reads files of this name");
  query("mat.db", "select reason from rejections where reason like '%pipe-v5.mat%'", b, sizeof b);
  CHECK_CONTAINS(b, "not a regular file");
  for (size_t i = 0; i < 2; i++) {
    char q[512];
    snprintf(q, sizeof q, "select speed_mps from passages where train = '%s'", pass[i].train);
    double v_mat = qnum("mat.db", q), v_csv = qnum("csv.db", q);
    CHECK_REL(v_mat, pass[i].v, 0.02);
    /* the same passage read from its CSV: the same speed (single precision in the v7.3
     * file: 6e-8 of each sample) */
    CHECK_REL(v_mat, v_csv, 1e-4);
    snprintf(q, sizeof q, "select start_utc from passages where train = '%s'", pass[i].train);
    char s_mat[64], s_csv[64];
    query("mat.db", q, s_mat, sizeof s_mat);
    query("csv.db", q, s_csv, sizeof s_csv);
    CHECK_STR(s_mat, s_csv);
    CHECK_STR(s_mat, rec[i]->start_utc);
    /* every gauge's peak as from the CSV (S16 of the v7.3 file through its bridge),
     * compared by attaching the CSV archive */
    char path[300], cpath[300];
    snprintf(path, sizeof path, "%s/mat.db", dir);
    snprintf(cpath, sizeof cpath, "%s/csv.db", dir);
    sqlite3 *s = NULL;
    CHECK(sqlite3_open(path, &s) == SQLITE_OK);
    char att[400];
    snprintf(att, sizeof att, "attach '%s' as c", cpath);
    CHECK(sqlite3_exec(s, att, NULL, NULL, NULL) == SQLITE_OK);
    snprintf(q, sizeof q,
             "select max(abs(a.peak_ue - b.peak_ue)), count(*) from sensor_features a join passages pa on "
             "a.passage_id = pa.id, c.sensor_features b join c.passages pb on b.passage_id = pb.id where "
             "pa.train = '%s' and pb.train = pa.train and a.sensor = b.sensor",
             pass[i].train);
    sqlite3_stmt *stmt = NULL;
    CHECK(sqlite3_prepare_v2(s, q, -1, &stmt, NULL) == SQLITE_OK);
    if (stmt && sqlite3_step(stmt) == SQLITE_ROW) {
      CHECK(sqlite3_column_int(stmt, 1) == 32);
      CHECK(sqlite3_column_double(stmt, 0) < 1e-3);
      printf("%s: %d gauges, largest peak difference against the CSV %.2e ue\n", pass[i].train,
             sqlite3_column_int(stmt, 1), sqlite3_column_double(stmt, 0));
    }
    sqlite3_finalize(stmt);
    sqlite3_close(s);
  }
  sw_record_destroy(rec[0]);
  sw_record_destroy(rec[1]);
  char rm[300];
  snprintf(rm, sizeof rm, "rm -rf %s", dir);
  if (system(rm) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return check_summary();
}
