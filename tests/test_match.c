/* Matching passages by identified train, speed band and load band: every rule of
 * sw_match_passages checked on hand-made features, the edges of the bands included;
 * trains in no library (measured layouts) matched by their layout, and the span
 * assessment leaving out those without a baseline partner. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

#define NB 6

static sw_passage_features_t *mk(sw_ctx_t *ctx, const char *train, unsigned span, double v, double load) {
  sw_passage_features_t *f = NULL;
  if (sw_features_create(ctx, 2, 1, &f) != SW_OK) return NULL;
  snprintf(f->train, sizeof f->train, "%s", train);
  f->span = span;
  f->speed_mps = v;
  f->load_index = load;
  return f;
}

/* A measured freight train (SW_TRAIN_UNKNOWN): `wagons` four-axle wagons, bogie
 * wheelbase 1.8 m, bogie centres 9.0 m apart, 14.0 m over the buffers; shift_m added
 * to the spacing of axles `at` and `at` - 1 (none when at is 0). */
static sw_passage_features_t *freight(sw_ctx_t *ctx, unsigned wagons, double v, unsigned at, double shift_m) {
  sw_passage_features_t *f = mk(ctx, SW_TRAIN_UNKNOWN, 2, v, NAN);
  if (!f) return NULL;
  f->n_axles = 4 * wagons;
  f->n_vehicles = wagons;
  static const double in_wagon[4] = {0.0, 1.8, 9.0, 10.8}; /* from the first axle of the wagon */
  for (unsigned k = 0; k < f->n_axles; k++) {
    f->axle_m[k] = 14.0 * (k / 4) + in_wagon[k % 4];
    f->axle_vehicle[k] = (unsigned char)(k / 4);
    f->axle_bogie[k] = (unsigned char)(k / 2);
  }
  for (unsigned k = at; at && k < f->n_axles; k++)
    f->axle_m[k] += shift_m;
  return f;
}

static void test_unknown_trains(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_match_options_t o;
  sw_match_options_default(&o);
  CHECK_ABS(o.layout_tol_m, SW_MATCH_LAYOUT_TOL_M, 0);
  CHECK_ABS(SW_MATCH_LAYOUT_TOL_M, 0.3, 0);
  /* baseline: four measured five-wagon freight trains at 20 m/s (one with spacings
   * 0.2 m off), one of another wagon (a spacing 0.5 m longer), three CRH2 */
  enum { B = 8, C = 7 };
  sw_passage_features_t *b[B] = {freight(&ctx, 5, 20.0, 0, 0),   freight(&ctx, 5, 20.0, 0, 0),
                                 freight(&ctx, 5, 20.0, 0, 0),   freight(&ctx, 5, 20.0, 9, 0.2),
                                 freight(&ctx, 5, 20.0, 9, 0.5), mk(&ctx, "CRH2", 2, 80, 1.0),
                                 mk(&ctx, "CRH2", 2, 80, 1.0),   mk(&ctx, "CRH2", 2, 80, 1.0)};
  sw_passage_features_t *c[C] = {
      freight(&ctx, 5, 20.5, 13, -0.25),         /* 0: 2.5 % faster, a spacing 0.25 m short: b0-b3 */
      freight(&ctx, 5, 20.0, 9, 0.4),            /* 1: a spacing 0.4 m longer: only b3, b4 -> too few */
      freight(&ctx, 5, 21.4, 0, 0),              /* 2: 7 % faster -> none */
      freight(&ctx, 4, 20.0, 0, 0),              /* 3: four wagons: 16 axles -> none */
      mk(&ctx, "CRH2", 2, 80, 1.0),              /* 4: a library train: its own baseline, as before */
      freight(&ctx, 5, 19.2, 0, 0),              /* 5: 4 % slower: b0-b3 */
      mk(&ctx, SW_TRAIN_UNKNOWN, 2, 20.0, NAN)}; /* 6: no axles measured -> none */
  for (size_t i = 0; i < B; i++)
    CHECK(b[i] != NULL);
  for (size_t i = 0; i < C; i++)
    CHECK(c[i] != NULL);
  if (!b[0] || !c[0]) return;
  c[6]->n_axles = 0;
  /* the layout rule itself */
  CHECK(sw_match_same_layout(c[0], b[0], 0.3));
  CHECK(!sw_match_same_layout(c[0], b[0], 0.2));
  CHECK(!sw_match_same_layout(c[1], b[0], 0.3));
  CHECK(sw_match_same_layout(c[1], b[4], 0.3));
  CHECK(!sw_match_same_layout(c[3], b[0], 0.3));
  CHECK(!sw_match_same_layout(c[6], c[6], 0.3));
  /* with the spacings' uncertainties: c1's 0.4 m longer spacing (9) is within four of
   * the difference's where each passage's is 0.08 m (4 · 0.113 = 0.45 m), not where
   * they are 0.06 m (0.34 m), nor when only one of them measured its own; a spacing
   * 0.25 m off stays within the 0.3 m where the uncertainties are smaller */
  sw_passage_features_t *u0 = freight(&ctx, 5, 20.0, 0, 0), *u1 = freight(&ctx, 5, 20.0, 9, 0.4),
                        *u2 = freight(&ctx, 5, 20.0, 13, -0.25);
  CHECK(u0 && u1 && u2);
  if (u0 && u1 && u2) {
    for (unsigned k = 1; k < u0->n_axles; k++)
      u0->axle_spacing_u_m[k] = u1->axle_spacing_u_m[k] = u2->axle_spacing_u_m[k] = 0.08;
    CHECK(sw_match_same_layout(u1, u0, 0.3));
    CHECK(sw_match_same_layout(u0, u1, 0.3));
    u1->axle_spacing_u_m[9] = NAN;
    CHECK(!sw_match_same_layout(u1, u0, 0.3));
    u1->axle_spacing_u_m[9] = u0->axle_spacing_u_m[9] = 0.06;
    CHECK(!sw_match_same_layout(u1, u0, 0.3));
    u2->axle_spacing_u_m[13] = u0->axle_spacing_u_m[13] = 0.01;
    CHECK(sw_match_same_layout(u2, u0, 0.3));
    CHECK(!sw_match_same_layout(u2, u0, 0.2));
  }
  sw_features_destroy(u0);
  sw_features_destroy(u1);
  sw_features_destroy(u2);
  CHECK(sw_match_is_unknown(c[0]) && !sw_match_is_unknown(c[4]));

  bool m[C * B];
  size_t n[C];
  size_t got = sw_match_passages((const sw_passage_features_t *const *)b, B,
                                 (const sw_passage_features_t *const *)c, C, &o, m, n);
  static const bool want[C][B] = {{1, 1, 1, 1, 0, 0, 0, 0}, {0}, {0}, {0}, {0, 0, 0, 0, 0, 1, 1, 1},
                                  {1, 1, 1, 1, 0, 0, 0, 0}, {0}};
  static const size_t want_n[C] = {4, 0, 0, 0, 3, 4, 0};
  for (size_t i = 0; i < C; i++) {
    CHECK(n[i] == want_n[i]);
    for (size_t j = 0; j < B; j++)
      CHECK(m[i * B + j] == want[i][j]);
  }
  CHECK(got == 3);
  /* with one partner enough, 1 pairs with b3 (0.2 m apart) and the other wagon b4 (0.1 m) */
  o.min_base = 1;
  sw_match_passages((const sw_passage_features_t *const *)b, B, (const sw_passage_features_t *const *)c, C,
                    &o, m, n);
  CHECK(n[1] == 2 && m[1 * B + 3] && m[1 * B + 4]);
  CHECK(n[2] == 0 && n[3] == 0 && n[6] == 0);
  /* a load index, when both have one, is compared too */
  o.min_base = 3;
  c[5]->load_index = 1.0;
  for (size_t j = 0; j < 4; j++)
    b[j]->load_index = j < 2 ? 1.3 : 1.05;
  sw_match_passages((const sw_passage_features_t *const *)b, B, (const sw_passage_features_t *const *)c, C,
                    &o, m, n);
  CHECK(n[5] == 0); /* b2, b3 only: too few */
  CHECK(n[0] == 4); /* no load index of its own: layout and speed decide */
  for (size_t i = 0; i < B; i++)
    sw_features_destroy(b[i]);
  for (size_t i = 0; i < C; i++)
    sw_features_destroy(c[i]);
}

/* The span assessment with measured trains in both periods: those with baseline
 * partners are used like library trains, the others are left out of everything (their
 * planted f1 of 5 Hz would pull the period's median down) and counted apart, and the
 * stored JSON says how many and why. */
static void test_span_left_out(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_bridge_model_t *model = NULL;
  sw_code_table_t *codes = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (cfg) CHECK(sw_bridge_model_create_span(&ctx, cfg, NULL, 0, 2, &model) == SW_OK);
  CHECK(sw_code_table_load(&ctx, NULL, &codes) == SW_OK);
  if (!model || !codes) {
    fprintf(stderr, "%s\n", ctx.msg);
    return;
  }
  const sw_span_model_t *sp = sw_bridge_span(model, 2);
  enum { SB = 8, SC = 9 };
  sw_passage_features_t *b[SB], *c[SC];
  for (int i = 0; i < SB; i++) /* 4 freight trains and 4 CRH2 */
    b[i] = i < 4 ? freight(&ctx, 5, 20.0, 0, 0) : mk(&ctx, "CRH2", 2, 80, 1.0);
  for (int i = 0; i < SC;
       i++) /* 3 freight like the baseline's, 2 faster by 7 %, 1 of another wagon, 3 CRH2 */
    c[i] = i < 3   ? freight(&ctx, 5, 20.2, 0, 0)
           : i < 5 ? freight(&ctx, 5, 21.4, 0, 0)
           : i < 6 ? freight(&ctx, 5, 20.0, 5, 0.6)
                   : mk(&ctx, "CRH2", 2, 80, 1.0);
  sw_passage_features_t *all[SB + SC];
  memcpy(all, b, sizeof b);
  memcpy(all + SB, c, sizeof c);
  for (int i = 0; i < SB + SC; i++) {
    if (!all[i]) return;
    sw_passage_features_t *f = all[i];
    f->f1_hz = i >= SB + 3 && i < SB + 6 ? 5.0 : 8.0 + 0.001 * (i % 5); /* the left-out ones at 5 Hz */
    f->damping_ratio = 0.02;
    f->free_weak = false;
    f->d_max_m = i >= SB + 3 && i < SB + 6 ? 9e-3 : 4e-4;
  }
  sw_span_assessment_t *a = NULL;
  CHECK(sw_assess_span(&ctx, sp, codes, NULL, NULL, (const sw_passage_features_t *const *)b, SB,
                       (const sw_passage_features_t *const *)c, SC, &a) == SW_OK);
  if (a) {
    CHECK(a->n_passages == SC);
    CHECK(a->n_used == 6);     /* 3 freight, 3 CRH2 */
    CHECK(a->n_left_out == 3); /* 2 too fast, 1 of another wagon */
    CHECK(a->have_frequency);
    CHECK(a->freq.n_used == 6);
    CHECK(a->freq.f1_hz >= 8.0 && a->freq.f1_hz <= 8.004);
    CHECK_ABS(a->d_max_m, 4e-4, 1e-12);
    json_t *j = sw_assessment_to_json(a, "2026-10", NULL, 0);
    CHECK(j != NULL);
    CHECK(json_integer_value(json_object_get(j, "passages")) == SC);
    CHECK(json_integer_value(json_object_get(j, "passages_used")) == 6);
    CHECK(json_integer_value(json_object_get(j, "passages_unmatched")) == 0);
    CHECK(json_integer_value(json_object_get(j, "passages_left_out")) == 3);
    const char *why = json_string_value(json_object_get(j, "passages_left_out_reason"));
    CHECK(why != NULL);
    if (why) CHECK_CONTAINS(why, "same layout");
    json_decref(j);
  }
  free(a);
  /* without measured trains nothing is left out */
  a = NULL;
  CHECK(sw_assess_span(&ctx, sp, codes, NULL, NULL, (const sw_passage_features_t *const *)b + 4, 4,
                       (const sw_passage_features_t *const *)c + 6, 3, &a) == SW_OK);
  if (a) CHECK(a->n_left_out == 0 && a->n_used == 3 && a->n_passages == 3);
  free(a);
  for (int i = 0; i < SB + SC; i++)
    sw_features_destroy(all[i]);
  sw_code_table_destroy(codes);
  sw_bridge_model_destroy(model);
  sw_config_destroy(cfg);
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_match_options_t o;
  sw_match_options_default(&o);
  CHECK_ABS(o.speed_band, 0.05, 0);
  CHECK_ABS(o.load_band, 0.10, 0);
  CHECK(o.min_base == 3);

  /* baseline: four CRH2 at 80 m/s, load 1.0 (one of them 1.2), one CRH380A, one
   * on another span */
  sw_passage_features_t *b[NB] = {mk(&ctx, "CRH2", 2, 80, 1.0),    mk(&ctx, "CRH2", 2, 78, 1.05),
                                  mk(&ctx, "CRH2", 2, 82, 0.95),   mk(&ctx, "CRH2", 2, 80, 1.2),
                                  mk(&ctx, "CRH380A", 2, 80, 1.0), mk(&ctx, "CRH2", 3, 80, 1.0)};
  enum { NC = 8 };
  sw_passage_features_t *c[NC] = {
      mk(&ctx, "CRH2", 2, 80, 1.0),    /* 0: matches b0 b1 b2 (b3's load is 20 % off) */
      mk(&ctx, "CRH2", 2, 80, 1.2),    /* 1: matches b3 only (b1 1.05: 14.3 % off) -> too few */
      mk(&ctx, "CRH380A", 2, 80, 1.0), /* 2: one baseline CRH380A -> too few */
      mk(&ctx, "", 2, 80, 1.0),        /* 3: not recognised -> nothing */
      mk(&ctx, "CRH2", 2, 86.2, 1.0),  /* 4: 86.2 is 7.75 % above 80, 5.1 % above 82 -> none */
      mk(&ctx, "CRH2", 2, NAN, 1.0),   /* 5: no speed -> nothing */
      mk(&ctx, "CRH2", 2, 81, 1.04),   /* 6: b0 (1.3 %, 4 %), b1 (3.8 %, 1 %), b2 (1.2 %, 9.5 %) in */
      mk(&ctx, "CRH2", 2, 80, 1.09)};  /* 7: loads: b0 9 %, b1 3.8 %, b3 9.2 % in, b2 14.7 % out */
  for (size_t i = 0; i < NB; i++)
    CHECK(b[i] != NULL);
  for (size_t i = 0; i < NC; i++)
    CHECK(c[i] != NULL);
  bool m[NC * NB];
  size_t n[NC];
  memset(m, 1, sizeof m);
  size_t got = sw_match_passages((const sw_passage_features_t *const *)b, NB,
                                 (const sw_passage_features_t *const *)c, NC, &o, m, n);
  static const bool want[NC][NB] = {{1, 1, 1, 0, 0, 0}, {0}, {0}, {0}, {0}, {0}, {1, 1, 1, 0, 0, 0},
                                    {1, 1, 0, 1, 0, 0}};
  static const size_t want_n[NC] = {3, 0, 0, 0, 0, 0, 3, 3};
  for (size_t i = 0; i < NC; i++) {
    CHECK(n[i] == want_n[i]);
    for (size_t j = 0; j < NB; j++)
      CHECK(m[i * NB + j] == want[i][j]);
  }
  CHECK(got == 3);

  /* with min_base 1 the lone matches count */
  o.min_base = 1;
  got = sw_match_passages((const sw_passage_features_t *const *)b, NB,
                          (const sw_passage_features_t *const *)c, NC, &o, m, n);
  CHECK(n[1] == 1 && m[1 * NB + 3]);
  CHECK(n[2] == 1 && m[2 * NB + 4]);
  CHECK(n[3] == 0 && n[4] == 0 && n[5] == 0);
  CHECK(got == 5);

  /* a wider speed band takes passage 4 in against b2 (5.1 %) only */
  o.speed_band = 0.06;
  sw_match_passages((const sw_passage_features_t *const *)b, NB, (const sw_passage_features_t *const *)c, NC,
                    &o, m, n);
  CHECK(n[4] == 1 && m[4 * NB + 2]);

  for (size_t i = 0; i < NB; i++)
    sw_features_destroy(b[i]);
  for (size_t i = 0; i < NC; i++)
    sw_features_destroy(c[i]);
  test_unknown_trains();
  test_span_left_out();
  return check_summary();
}
