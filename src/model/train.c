/* Trains of the vertical model from the library or the configuration. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_model.h"

static const char *const load_names[] = {"empty", "partial", "normal", "full"};

int sw_load_class_parse(const char *name) {
  for (int i = 0; i < 4; i++)
    if (strcmp(name, load_names[i]) == 0) return i;
  return -1;
}

const char *sw_load_class_name(sw_load_class_t c) { return (unsigned)c < 4 ? load_names[c] : "?"; }

void sw_train_destroy(sw_train_model_t *t) {
  if (!t) return;
  free(t->cars);
  free(t->axle_m);
  free(t->axle_load_N);
  free(t);
}

static sw_status_t alloc_train(sw_ctx_t *ctx, size_t n_cars, size_t n_axles, sw_train_model_t **out) {
  sw_train_model_t *t = sw_calloc(ctx, 1, sizeof *t);
  if (!t) return SW_ENOMEM;
  t->cars = sw_calloc(ctx, n_cars, sizeof *t->cars);
  t->axle_m = sw_calloc(ctx, n_axles, sizeof *t->axle_m);
  t->axle_load_N = sw_calloc(ctx, n_axles, sizeof *t->axle_load_N);
  if (!t->cars || !t->axle_m || !t->axle_load_N) {
    sw_train_destroy(t);
    return SW_ENOMEM;
  }
  t->n_cars = n_cars;
  t->n_axles = n_axles;
  *out = t;
  return SW_OK;
}

static double load_factor(const sw_cfg_load_factors_t *f, sw_load_class_t c) {
  switch (c) {
  case SW_LOAD_EMPTY: return f->empty;
  case SW_LOAD_PARTIAL: return f->partial;
  case SW_LOAD_FULL: return f->full;
  default: return f->normal;
  }
}

static sw_status_t from_cfg(sw_ctx_t *ctx, const sw_cfg_train_t *ct, sw_load_class_t load,
                            sw_train_model_t **out) {
  size_t na = 0;
  for (unsigned c = 0; c < ct->cars_count; c++)
    na += ct->cars[c].axles_m_count;
  sw_train_model_t *t;
  sw_status_t st = alloc_train(ctx, ct->cars_count, na, &t);
  if (st != SW_OK) return st;
  snprintf(t->name, sizeof t->name, "%s", ct->name);
  t->load = load;
  double car_front = 0, first = 0;
  size_t k = 0;
  double pax = load_factor(&ct->load_factors, load) * ct->passenger_kg;
  for (unsigned c = 0; c < ct->cars_count; c++) {
    const sw_cfg_car_t *cc = &ct->cars[c];
    sw_car_model_t *car = &t->cars[c];
    car->first_axle = k;
    car->n_axles = cc->axles_m_count;
    for (unsigned a = 0; a < cc->axles_m_count; a++) {
      double x = car_front + cc->axles_m[a];
      if (k + a == 0) first = x;
      t->axle_m[k + a] = x - first;
    }
    if (cc->suspension) {
      const sw_cfg_suspension_t *s = NULL;
      for (unsigned q = 0; q < ct->suspensions_count; q++)
        if (strcmp(ct->suspensions[q].name, cc->suspension) == 0) s = &ct->suspensions[q];
      car->sprung = true;
      car->m_wheelset_kg = s->wheelset_kg;
      car->m_bogie_kg = s->bogie_kg;
      car->J_bogie_kgm2 = s->bogie_pitch_kgm2;
      car->m_body_kg = cc->curb_kg - 2 * s->bogie_kg - 4 * s->wheelset_kg + pax * cc->seats;
      car->J_body_kgm2 = car->m_body_kg * s->body_pitch_radius_m * s->body_pitch_radius_m;
      car->k1_N_m = s->k1_N_m;
      car->c1_Ns_m = s->c1_Ns_m;
      car->k2_N_m = s->k2_N_m;
      car->c2_Ns_m = s->c2_Ns_m;
      if (cc->axles_m_count == 1) {
        /* a sprung mass on one wheelset: the body is the curb mass less the wheelset */
        car->m_body_kg = cc->curb_kg - s->wheelset_kg + pax * cc->seats;
        car->m_bogie_kg = car->J_bogie_kgm2 = car->J_body_kgm2 = 0;
        car->centre_m = car_front + cc->axles_m[0] - first;
        t->axle_load_N[k] = SW_GRAVITY_MPS2 * (car->m_body_kg + car->m_wheelset_kg);
        t->mass_kg += car->m_body_kg + car->m_wheelset_kg;
        k += cc->axles_m_count;
        car_front += cc->length_m;
        continue;
      }
      const double *ax = cc->axles_m;
      double b1 = (ax[0] + ax[1]) / 2, b2 = (ax[2] + ax[3]) / 2;
      car->lc_m = (b2 - b1) / 2;
      car->lt_m = (ax[1] - ax[0]) / 2; /* both bogies alike; validated wheelbases may differ slightly */
      car->centre_m = car_front + (b1 + b2) / 2 - first;
      /* body centre midway between the bogies: each wheelset carries a quarter of
       * the body, half its bogie and itself */
      double P = SW_GRAVITY_MPS2 * (car->m_body_kg / 4 + car->m_bogie_kg / 2 + car->m_wheelset_kg);
      for (int a = 0; a < 4; a++)
        t->axle_load_N[k + (size_t)a] = P;
      t->mass_kg += car->m_body_kg + 2 * car->m_bogie_kg + 4 * car->m_wheelset_kg;
    } else {
      car->sprung = false;
      for (unsigned a = 0; a < cc->axles_m_count; a++) {
        t->axle_load_N[k + a] = cc->axle_loads_N[a];
        t->mass_kg += cc->axle_loads_N[a] / SW_GRAVITY_MPS2;
      }
      car->centre_m = car_front + cc->length_m / 2 - first;
    }
    k += cc->axles_m_count;
    car_front += cc->length_m;
  }
  t->length_m = t->axle_m[na - 1];
  *out = t;
  return SW_OK;
}

/* HSLM-A geometry (EN 1991-2 Fig. E.1 as commonly reproduced, see the library):
 * power car axles 0, 3, 14, 17 m; 3.525 m overhangs; end coach with a bogie of 3 m
 * wheelbase; N coaches of length D on articulated bogies of spacing d. */
static sw_status_t from_hslm(sw_ctx_t *ctx, const sw_cfg_hslm_t *h, sw_train_model_t **out) {
  size_t n_art = h->coaches + 1; /* articulated bogies between coaches and end coaches */
  size_t na = 8 + 4 + 2 * n_art;
  sw_train_model_t *t;
  sw_status_t st = alloc_train(ctx, 1, na, &t);
  if (st != SW_OK) return st;
  snprintf(t->name, sizeof t->name, "%s", h->name);
  t->load = SW_LOAD_NORMAL;
  size_t k = 0;
  const double pc[4] = {0, 3, 14, 17};
  const double overhangs_m = 2 * 3.525, gap_m = h->coach_m / 2; /* gap: end coach to first articulation */
  for (int a = 0; a < 4; a++)
    t->axle_m[k++] = pc[a];
  double x = 17 + overhangs_m; /* leading end-coach bogie */
  t->axle_m[k++] = x;
  t->axle_m[k++] = x + 3.0;
  for (size_t b = 0; b < n_art; b++) {
    double c = x + 3.0 + gap_m + (double)b * h->coach_m;
    t->axle_m[k++] = c - h->bogie_axle_m / 2;
    t->axle_m[k++] = c + h->bogie_axle_m / 2;
  }
  x = x + 3.0 + gap_m + (double)(n_art - 1) * h->coach_m + gap_m; /* trailing end-coach bogie */
  t->axle_m[k++] = x;
  t->axle_m[k++] = x + 3.0;
  x += 3.0 + overhangs_m;
  for (int a = 0; a < 4; a++)
    t->axle_m[k++] = x + pc[a];
  for (size_t a = 0; a < na; a++) {
    t->axle_load_N[a] = h->axle_kN * 1e3;
    t->mass_kg += t->axle_load_N[a] / SW_GRAVITY_MPS2;
  }
  t->cars[0] =
      (sw_car_model_t){.sprung = false, .first_axle = 0, .n_axles = na, .centre_m = t->axle_m[na - 1] / 2};
  t->length_m = t->axle_m[na - 1];
  *out = t;
  return SW_OK;
}

sw_status_t sw_train_create(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_train_library_t *lib,
                            const char *name, sw_load_class_t load, sw_train_model_t **out) {
  *out = NULL;
  if (cfg)
    for (unsigned i = 0; i < cfg->trains_count; i++)
      if (strcmp(cfg->trains[i].name, name) == 0) return from_cfg(ctx, &cfg->trains[i], load, out);
  if (lib) {
    for (unsigned i = 0; i < lib->trains_count; i++)
      if (strcmp(lib->trains[i].name, name) == 0) return from_cfg(ctx, &lib->trains[i], load, out);
    for (unsigned i = 0; i < lib->hslm_count; i++)
      if (strcmp(lib->hslm[i].name, name) == 0) return from_hslm(ctx, &lib->hslm[i], out);
  }
  char known[1024] = "";
  size_t len = 0;
  for (unsigned pass = 0; pass < 3; pass++) {
    unsigned n = pass == 0   ? (cfg ? cfg->trains_count : 0)
                 : pass == 1 ? (lib ? lib->trains_count : 0)
                             : (lib ? lib->hslm_count : 0);
    for (unsigned i = 0; i < n; i++) {
      const char *nm = pass == 0 ? cfg->trains[i].name : pass == 1 ? lib->trains[i].name : lib->hslm[i].name;
      int w = snprintf(known + len, sizeof known - len, "%s%s", len ? ", " : "", nm);
      if (w > 0 && (size_t)w < sizeof known - len) len += (size_t)w;
    }
  }
  return sw_fail(ctx, SW_EUSAGE, "unknown train '%s', expected one of: %s", name, known);
}
