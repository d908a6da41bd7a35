/* strainwatch trains learn (sw_pipeline_trains_learn, sw_trains_learn_yaml): the
 * train written from a measured passage loads back as a configuration's custom train
 * whose axles and loads are the measured ones (within the printed millimetre and
 * newton), through the configuration and through the train model built from it; and
 * every error a user can meet: no such passage, a known train, loads not measured,
 * a bad name, a passage on several spans. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "sw_pipeline.h"

static char tmpdir[256];

/* A measured passage: `nv` vehicles, vehicle v with 4 axles (a 2.512 m bogie
 * wheelbase, bogie centres 9.6 + v m apart), 3.987 m between vehicles' neighbouring
 * axles; loads 150 kN + 1.25 kN an axle + 0.3 N. */
static sw_passage_features_t *measured(const char *id, unsigned span, unsigned nv) {
  sw_passage_features_t *f;
  if (sw_features_create(NULL, 2, 1, &f) != SW_OK) abort();
  snprintf(f->passage, sizeof f->passage, "%s", id);
  snprintf(f->bridge, sizeof f->bridge, "yang-zhuang");
  f->span = span;
  snprintf(f->start_utc, sizeof f->start_utc, "2026-11-04T06:30:00Z");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  double frac;
  if (sw_time_parse_utc(&ctx, f->start_utc, &f->start_s, &frac) != SW_OK) abort();
  snprintf(f->period, sizeof f->period, "2026-11");
  snprintf(f->train, sizeof f->train, "%s", SW_TRAIN_UNKNOWN);
  snprintf(f->method, sizeof f->method, "measured: axle kinks");
  f->speed_mps = 22.25;
  f->speed_u_mps = 0.31;
  f->direction = 1;
  snprintf(f->sensor[0].id, sizeof f->sensor[0].id, "S01");
  snprintf(f->sensor[1].id, sizeof f->sensor[1].id, "S02");
  f->n_ref = 1;
  f->ref_pos[0] = 0.5;
  f->n_vehicles = nv;
  f->n_axles = 4 * nv;
  double x = 0;
  for (unsigned v = 0; v < nv; v++) {
    double in[4] = {0, 2.512, 9.6 + v, 12.112 + v};
    for (unsigned k = 0; k < 4; k++) {
      unsigned a = 4 * v + k;
      f->axle_m[a] = x + in[k];
      f->axle_vehicle[a] = (unsigned char)v;
      f->axle_bogie[a] = (unsigned char)(2 * v + k / 2);
      f->axle_load_N[a] = 150e3 + 1250 * a + 0.3;
    }
    x += in[3] + 3.987;
  }
  return f;
}

static void put(sw_archive_t *a, const sw_passage_features_t *f, const char *what) {
  char sha[65];
  sw_sha256_hex(what, strlen(what), sha);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  if (sw_archive_put_passage(&ctx, a, f, what, sha) != SW_OK) {
    fprintf(stderr, "put %s: %s\n", what, ctx.msg);
    abort();
  }
}

/* The preset's configuration as YAML with the train's YAML appended (the preset has
 * no trains: of its own), loaded. */
static sw_config_t *with_train(const char *yaml) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) != SW_OK) return NULL;
  char *text = NULL;
  size_t len = 0;
  FILE *m = open_memstream(&text, &len);
  sw_config_write(cfg, m);
  fputs(yaml, m);
  fclose(m);
  sw_config_destroy(cfg);
  cfg = NULL;
  sw_status_t st = sw_config_load_string(&ctx, text, len, "preset + learned train", &cfg);
  if (st != SW_OK) fprintf(stderr, "%s\n---\n%s\n", ctx.msg, yaml);
  CHECK(st == SW_OK);
  free(text);
  return cfg;
}

/* The train named name of cfg gives back f's axles (behind the first) and loads. */
static void check_train(const sw_config_t *cfg, const char *name, const sw_passage_features_t *f) {
  const sw_cfg_train_t *t = NULL;
  for (unsigned i = 0; cfg && i < cfg->trains_count; i++)
    if (strcmp(cfg->trains[i].name, name) == 0) t = &cfg->trains[i];
  CHECK(t != NULL);
  if (!t) return;
  CHECK(t->cars_count == f->n_vehicles);
  CHECK(strstr(t->source, f->passage) != NULL && strstr(t->source, "span 2") != NULL &&
        strstr(t->source, "22.2 m/s") != NULL && strstr(t->source, "2026-11-04") != NULL);
  double front = 0, first = NAN;
  unsigned a = 0;
  /* printed to 1 mm and 1 N: positions within half of each (the car lengths are
   * whole millimetres, so they do not add up errors), loads within 0.5 N */
  for (unsigned c = 0; c < t->cars_count; c++) {
    const sw_cfg_car_t *car = &t->cars[c];
    CHECK(car->axles_m_count == 4 && car->axle_loads_N_count == 4 && !car->suspension);
    for (unsigned k = 0; k < car->axles_m_count && a < f->n_axles; k++, a++) {
      double x = front + car->axles_m[k];
      if (a == 0) first = x;
      CHECK_ABS(x - first, f->axle_m[a] - f->axle_m[0], 0.0005 + 1e-9);
      CHECK_ABS(car->axle_loads_N[k], f->axle_load_N[a], 0.5);
      CHECK(car->axles_m[k] >= 0 && car->axles_m[k] <= car->length_m);
    }
    front += car->length_m;
  }
  CHECK(a == f->n_axles);
  /* the model built from it: the same axles and loads */
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_train_library_t *lib = NULL;
  sw_train_model_t *m = NULL;
  CHECK(sw_train_library_load(&ctx, &lib) == SW_OK);
  CHECK(sw_train_create(&ctx, cfg, lib, name, SW_LOAD_NORMAL, &m) == SW_OK);
  if (m) {
    CHECK(m->n_axles == f->n_axles);
    for (size_t k = 0; k < m->n_axles && k < f->n_axles; k++) {
      CHECK_ABS(m->axle_m[k], f->axle_m[k] - f->axle_m[0], 0.0005 + 1e-9);
      CHECK_ABS(m->axle_load_N[k], f->axle_load_N[k], 0.5);
    }
  }
  sw_train_destroy(m);
  sw_train_library_destroy(lib);
}

static char *read_text(const char *path) {
  char *data = NULL;
  size_t n = 0;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  return sw_file_read_all(&ctx, path, 1 << 20, &data, &n) == SW_OK ? data : NULL;
}

int main(void) {
  snprintf(tmpdir, sizeof tmpdir, "/tmp/sw-test-trains-XXXXXX");
  if (!mkdtemp(tmpdir)) return 1;
  char db[512], out[512];
  snprintf(db, sizeof db, "%s/a.db", tmpdir);
  snprintf(out, sizeof out, "%s/train.yaml", tmpdir);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_archive_t *a = NULL;
  CHECK(sw_archive_open(&ctx, db, &a) == SW_OK);
  if (!a) return check_summary();
  sw_passage_features_t *f = measured("P-freight", 2, 5);
  sw_passage_features_t *one = measured("P-one", 2, 1);
  sw_passage_features_t *known = measured("P-known", 2, 2);
  snprintf(known->train, sizeof known->train, "CRH2");
  snprintf(known->method, sizeof known->method, "signature");
  sw_passage_features_t *noload = measured("P-noload", 2, 2);
  for (unsigned k = 0; k < noload->n_axles; k++)
    noload->axle_load_N[k] = NAN;
  sw_passage_features_t *someload = measured("P-someload", 2, 2);
  someload->axle_load_N[5] = NAN;
  sw_passage_features_t *two1 = measured("P-twice", 1, 3), *two3 = measured("P-twice", 3, 3);
  put(a, f, "freight");
  put(a, one, "one");
  put(a, known, "known");
  put(a, noload, "noload");
  put(a, someload, "someload");
  put(a, two1, "twice 1");
  put(a, two3, "twice 3");
  sw_archive_close(a);

  /* written to a file (its path printed) and to a stream: the same YAML, which loads */
  sw_trains_learn_options_t o;
  sw_trains_learn_options_init(&o);
  char *printed = NULL, *streamed = NULL;
  size_t np = 0, ns = 0;
  o.archive = db, o.passage = "P-freight", o.name = "freight-5", o.output = out;
  o.out = open_memstream(&printed, &np);
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_OK);
  fclose(o.out);
  char want[600];
  snprintf(want, sizeof want, "%s\n", out);
  CHECK_STR(printed, want);
  char *yaml = read_text(out);
  CHECK(yaml != NULL);
  o.output = NULL;
  o.out = open_memstream(&streamed, &ns);
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_OK);
  fclose(o.out);
  CHECK_STR(streamed, yaml);
  if (yaml) {
    CHECK(strncmp(yaml, "# A train measured", 18) == 0);
    CHECK(strstr(yaml, "\ntrains:\n  - name: freight-5\n") != NULL);
    sw_config_t *cfg = with_train(yaml);
    check_train(cfg, "freight-5", f);
    /* the car ends: halfway across the 3.987 m gaps (1.993 + 1.994 m in whole mm) */
    if (cfg && cfg->trains_count == 1 && cfg->trains[0].cars_count == 5) {
      CHECK_ABS(cfg->trains[0].cars[0].axles_m[0], 1.993, 1e-9);
      CHECK_ABS(cfg->trains[0].cars[0].length_m, 1.993 + 12.112 + 1.993, 1e-9);
      CHECK_ABS(cfg->trains[0].cars[4].length_m, 1.994 + 16.112 + 1.993, 1e-9);
    }
    sw_config_destroy(cfg);
  }
  free(yaml);
  free(printed);
  free(streamed);

  /* one vehicle: its ends SW_TRAINS_LEARN_END_M beyond the outer axles */
  yaml = NULL;
  CHECK(sw_trains_learn_yaml(&ctx, one, "wagon_1", &yaml) == SW_OK);
  if (yaml) {
    sw_config_t *cfg = with_train(yaml);
    check_train(cfg, "wagon_1", one);
    if (cfg && cfg->trains_count == 1 && cfg->trains[0].cars_count == 1) {
      CHECK_ABS(cfg->trains[0].cars[0].axles_m[0], SW_TRAINS_LEARN_END_M, 1e-9);
      CHECK_ABS(cfg->trains[0].cars[0].length_m, 12.112 + 2 * SW_TRAINS_LEARN_END_M, 1e-9);
    }
    sw_config_destroy(cfg);
  }
  free(yaml);

  /* a passage on two spans: --span chooses */
  o.out = NULL;
  o.passage = "P-twice";
  sw_ctx_init(&ctx);
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "span 1, yang-zhuang span 3; choose one with --span");
  o.span = 3;
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_OK);
  o.span = 2;
  sw_ctx_init(&ctx);
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "is not archived for span 2");
  o.span = 0;

  /* the errors */
  struct {
    const char *passage, *name;
    sw_status_t st;
    const char *msg;
  } bad[] = {
      {"P-nothere", "x", SW_EDATA, "no passage 'P-nothere' in the archive"},
      {"P-known", "x", SW_EDATA, "is of the known train CRH2"},
      {"P-noload", "x", SW_EDATA, "its axle loads were not measured"},
      {"P-someload", "x", SW_EDATA, "1 of its 8 axle loads were not measured (the first: axle 6)"},
      {"P-freight", "unknown", SW_EUSAGE, "the name of every train in no library"},
      {"P-freight", "-x", SW_EUSAGE, "expected a letter or digit first"},
      {"P-freight", "a b", SW_EUSAGE, "the character ' '"},
      {"P-freight", "a23456789012345678901234567890123", SW_EUSAGE, "expected at most 32"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    sw_ctx_init(&ctx);
    o.passage = bad[i].passage, o.name = bad[i].name;
    CHECK(sw_pipeline_trains_learn(&ctx, &o) == bad[i].st);
    CHECK_CONTAINS(ctx.msg, bad[i].msg);
  }
  /* a missing archive is not created */
  char missing[512];
  snprintf(missing, sizeof missing, "%s/none.db", tmpdir);
  o.archive = missing, o.passage = "P-freight", o.name = "x";
  sw_ctx_init(&ctx);
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_ENOINPUT);
  CHECK(access(missing, F_OK) != 0);
  /* an output that cannot be created leaves nothing */
  char nodir[600];
  snprintf(nodir, sizeof nodir, "%s/no/such/dir/t.yaml", tmpdir);
  o.archive = db, o.output = nodir;
  sw_ctx_init(&ctx);
  CHECK(sw_pipeline_trains_learn(&ctx, &o) == SW_ECANTCREAT);

  sw_features_destroy(f);
  sw_features_destroy(one);
  sw_features_destroy(known);
  sw_features_destroy(noload);
  sw_features_destroy(someload);
  sw_features_destroy(two1);
  sw_features_destroy(two3);
  remove(out);
  remove(db);
  char p[600];
  snprintf(p, sizeof p, "%s-wal", db);
  remove(p);
  snprintf(p, sizeof p, "%s-shm", db);
  remove(p);
  rmdir(tmpdir);
  return check_summary();
}
