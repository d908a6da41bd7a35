/* The gauges' health over time (issue 24): per gauge and period the share of passages
 * it was usable in and why not, its zero level and that level's walk, its noise in the
 * quiet record, its sensitivity against the updated model and against its neighbours,
 * the trends of each over the stored periods, and whether it needs attention by the
 * configured rules (README, "The gauges' health"). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"
#include "sw_signal.h"

/* The mean Gregorian month (365.2425 days / 12) in seconds: the unit of a drift, as
 * simulate --sensor-fault's drift= (sim's SW_FAULT_MONTH_S). */
#define HEALTH_MONTH_S (365.2425 / 12 * 86400)
/* A gauge is judged for its sensitivity when its model strain at the reference
 * positions (mean |E|) is at least this share of the span's largest: near a bearing
 * the strain is too small for a ratio (the location's min_level, 0.2). */
#define HEALTH_MIN_LEVEL 0.2

/* The configuration's health section in the units the statistics use. */
static void rules_of(const sw_cfg_health_t *h, sw_health_rules_t *r) {
  r->min_usable_share = h->min_usable_pct / 100;
  r->noise_factor = h->noise_factor;
  r->noise_floor_ue = h->noise_floor_ue;
  r->offset_drift_ue_month = h->offset_drift_ue_month;
  r->sensitivity_share = h->sensitivity_pct / 100;
  r->min_passages = h->min_passages ? h->min_passages : 1;
}

void sw_health_rules_default(sw_health_rules_t *r) {
  sw_cfg_health_t d;
  sw_cfg_health_default(&d);
  rules_of(&d, r);
}

void sw_health_rules_from_config(const sw_config_t *cfg, sw_health_rules_t *r) {
  /* a configuration built without validation (zeros) keeps the defaults */
  if (cfg && cfg->health.noise_factor >= 1)
    rules_of(&cfg->health, r);
  else
    sw_health_rules_default(r);
}

const char *sw_health_reason_name(sw_health_reason_t r) {
  switch (r) {
  case SW_HEALTH_USABLE: return "usable_share";
  case SW_HEALTH_NOISE: return "noise";
  case SW_HEALTH_OFFSET_DRIFT: return "offset_drift";
  case SW_HEALTH_SENSITIVITY_MODEL: return "sensitivity_model";
  case SW_HEALTH_SENSITIVITY_NEIGHBOURS: return "sensitivity_neighbours";
  }
  return NULL;
}

static const char *const fault_kinds[SW_HEALTH_FAULT_KINDS] = {"flat", "clipped", "out of range", "dropout",
                                                               "other"};

const char *sw_health_fault_kind(size_t k) { return k < SW_HEALTH_FAULT_KINDS ? fault_kinds[k] : NULL; }

size_t sw_health_fault_kind_of(const char *fault) {
  for (size_t k = 0; k + 1 < SW_HEALTH_FAULT_KINDS; k++)
    if (strncmp(fault, fault_kinds[k], strlen(fault_kinds[k])) == 0) return k;
  return SW_HEALTH_FAULT_KINDS - 1;
}

void sw_health_passage_sensitivity(const sw_passage_features_t *p, const double *E, const bool *use,
                                   double *sens_model, double *sens_loo) {
  size_t ns = p->n_sensors, nr = p->n_ref;
  for (size_t j = 0; j < ns; j++) {
    /* against the model: Σ y E / Σ E² over the reference positions */
    double sye = 0, see = 0, spy = 0, spp = 0;
    for (size_t k = 0; use[j] && k < nr; k++) {
      double y = p->profile_ue[k * ns + j], e = E[k * ns + j];
      if (!isfinite(y) || !isfinite(e)) continue;
      sye += y * e, see += e * e;
      /* the others' scale at this position, and what it implies at j */
      double oye = 0, oee = 0;
      for (size_t i = 0; i < ns; i++) {
        double yi = p->profile_ue[k * ns + i], ei = E[k * ns + i];
        if (i == j || !use[i] || !isfinite(yi) || !isfinite(ei)) continue;
        oye += yi * ei, oee += ei * ei;
      }
      if (!(oee > 0)) continue;
      double pred = oye / oee * e;
      spy += pred * y, spp += pred * pred;
    }
    sens_model[j] = use[j] && see > 0 ? sye / see : NAN;
    sens_loo[j] = use[j] && spp > 0 ? spy / spp : NAN;
  }
}

double sw_health_slope_per_month(const double *t_s, const double *v, size_t n) {
  double st = 0, sv = 0;
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i])) st += t_s[i], sv += v[i], m++;
  if (m < 2) return NAN;
  double mt = st / (double)m, mv = sv / (double)m, stt = 0, stv = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i])) {
      double dt = (t_s[i] - mt) / HEALTH_MONTH_S;
      stt += dt * dt, stv += dt * (v[i] - mv);
    }
  return stt > 0 ? stv / stt : NAN;
}

/* Passage p's library train (NULL: an unknown train, none in the library). */
static const sw_train_model_t *train_of(assess_train_cache_t *c, const sw_config_t *cfg,
                                        const sw_train_library_t *lib, const sw_passage_features_t *p) {
  if (!cfg || !p->train[0] || sw_match_is_unknown(p)) return NULL;
  return assess_cached_train(c, cfg, lib, p->train);
}

/* What one set of passages (the baseline's or the period's) says of each gauge, in
 * the span model's order: medians and counts. */
typedef struct gauge_stats {
  size_t n_passages, n_usable, faults[SW_HEALTH_FAULT_KINDS];
  size_t n_offset, n_noise, n_model, n_loo;
  double offset_ue, noise_ue, sens_model, sens_loo;
} gauge_stats_t;

/* The workspace of one set: per gauge and passage the values (ns × np), the model's
 * strain of a passage (n_ref × ns), its sensitivities, a solve's load vector and
 * displacements. */
typedef struct health_ws {
  size_t ns, np;
  double *offset, *noise, *model, *loo; /* ns × np */
  double *E, *Em, *sm, *sl, *f, *u;
  bool *use;
  int *col; /* the passage's column of each model gauge */
} health_ws_t;

static void ws_free(health_ws_t *w) {
  free(w->offset);
  free(w->noise);
  free(w->model);
  free(w->loo);
  free(w->E);
  free(w->Em);
  free(w->sm);
  free(w->sl);
  free(w->f);
  free(w->u);
  free(w->use);
  free(w->col);
}

static sw_status_t ws_alloc(sw_ctx_t *ctx, health_ws_t *w, const sw_span_model_t *sp, size_t np) {
  size_t ns = sp->n_sensors, nr = SW_MAX_REF_POSITIONS;
  memset(w, 0, sizeof *w);
  w->ns = ns, w->np = np ? np : 1;
  w->offset = sw_calloc(ctx, ns * w->np, sizeof *w->offset);
  w->noise = sw_calloc(ctx, ns * w->np, sizeof *w->noise);
  w->model = sw_calloc(ctx, ns * w->np, sizeof *w->model);
  w->loo = sw_calloc(ctx, ns * w->np, sizeof *w->loo);
  w->E = sw_calloc(ctx, nr * SW_HEALTH_MAX_GAUGES, sizeof *w->E);
  w->Em = sw_calloc(ctx, ns + 1, sizeof *w->Em);
  w->sm = sw_calloc(ctx, SW_HEALTH_MAX_GAUGES, sizeof *w->sm);
  w->sl = sw_calloc(ctx, SW_HEALTH_MAX_GAUGES, sizeof *w->sl);
  w->f = sw_calloc(ctx, sp->n_dof + 1, sizeof *w->f);
  w->u = sw_calloc(ctx, sp->n_dof + 1, sizeof *w->u);
  w->use = sw_calloc(ctx, SW_HEALTH_MAX_GAUGES, sizeof *w->use);
  w->col = sw_calloc(ctx, ns + 1, sizeof *w->col);
  if (w->offset && w->noise && w->model && w->loo && w->E && w->Em && w->sm && w->sl && w->f && w->u &&
      w->use && w->col)
    return SW_OK;
  ws_free(w);
  return SW_ENOMEM;
}

/* Whether every passage of a library train among p[0..n) was weighed within trusted_u
 * (then the model's strain is computed with the weighed loads). */
static bool all_weighed(assess_train_cache_t *tc, const sw_config_t *cfg, const sw_train_library_t *lib,
                        const sw_passage_features_t *const *p, size_t n) {
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    if (!train_of(tc, cfg, lib, p[i])) continue;
    if (!sw_weighing_trusted(p[i], SW_TRUSTED_U)) return false;
    m++;
  }
  return m > 0;
}

/* The model's strain of passage p at its reference positions into w->E (the passage's
 * sensor order; NAN for a sensor the model lacks), in the updated model's scale and
 * with the train's loads (scale: model ratio × weighed over nominal mass), and which of
 * its gauges are judged (w->use). false when the passage gives no sensitivity. */
static bool passage_model(const sw_span_model_t *sp, const sw_train_model_t *t,
                          const sw_passage_features_t *p, double scale, health_ws_t *w) {
  size_t ns = p->n_sensors;
  if (!t || ns > SW_HEALTH_MAX_GAUGES || !p->profile_ue || !(scale > 0)) return false;
  double level[SW_HEALTH_MAX_GAUGES], peak = 0;
  for (size_t j = 0; j < ns; j++)
    level[j] = 0;
  for (size_t k = 0; k < p->n_ref && k < SW_MAX_REF_POSITIONS; k++) {
    assess_static_profile(sp, t, p->ref_pos[k], p->direction, w->f, w->u, w->Em);
    for (size_t j = 0; j < ns; j++) {
      int m = sw_span_sensor_index(sp, p->sensor[j].id);
      double e = m >= 0 ? scale * w->Em[m] : NAN;
      w->E[k * ns + j] = e;
      if (isfinite(e)) level[j] += fabs(e);
    }
  }
  for (size_t j = 0; j < ns; j++)
    peak = fmax(peak, level[j]);
  for (size_t j = 0; j < ns; j++)
    w->use[j] = !p->sensor[j].faulty && peak > 0 && level[j] >= HEALTH_MIN_LEVEL * peak;
  return peak > 0;
}

/* The medians of gauge m's np values v (NAN left out) into *med, their count returned. */
static size_t median_of(double *v, size_t np, double *med) {
  size_t n = 0;
  for (size_t i = 0; i < np; i++)
    if (isfinite(v[i])) v[n++] = v[i];
  *med = n ? sw_median_sort(v, n) : NAN;
  return n;
}

/* Gathers what passages p[0..n) say of each gauge of sp into st[ns] and their median
 * passage time into *time_s. */
static void gather(const sw_span_model_t *sp, const sw_config_t *cfg, const sw_train_library_t *lib,
                   assess_train_cache_t *tc, double ratio, double lines_c, bool weighed,
                   const sw_passage_features_t *const *p, size_t n, health_ws_t *w, gauge_stats_t *st,
                   long long *time_s) {
  size_t ns = sp->n_sensors;
  memset(st, 0, ns * sizeof *st);
  for (size_t v = 0; v < ns * w->np; v++)
    w->offset[v] = w->noise[v] = w->model[v] = w->loo[v] = NAN;
  for (size_t i = 0; i < n; i++) {
    const sw_passage_features_t *q = p[i];
    for (size_t m = 0; m < ns; m++)
      w->col[m] = -1;
    for (size_t j = 0; j < q->n_sensors; j++) {
      int m = sw_span_sensor_index(sp, q->sensor[j].id);
      if (m >= 0) w->col[m] = (int)j;
    }
    const sw_train_model_t *t = train_of(tc, cfg, lib, q);
    /* the weighed mass as the updated model's strain sees it: at the passage's modulus
     * against the model's, that of the baseline's median temperature lines_c */
    double load = weighed && t && t->mass_kg > 0
                      ? q->train_mass_kg / t->mass_kg * assess_modulus_factor(cfg, lines_c) /
                            assess_modulus_factor(cfg, q->temperature_c)
                      : 1.0;
    bool sens = passage_model(sp, t, q, ratio * load, w);
    if (sens) sw_health_passage_sensitivity(q, w->E, w->use, w->sm, w->sl);
    for (size_t m = 0; m < ns; m++) {
      if (w->col[m] < 0) continue;
      const sw_sensor_features_t *sf = &q->sensor[w->col[m]];
      st[m].n_passages++;
      if (sf->faulty) {
        st[m].faults[sw_health_fault_kind_of(sf->fault)]++;
        continue;
      }
      st[m].n_usable++;
      w->offset[m * w->np + i] = sf->offset_ue;
      w->noise[m * w->np + i] = sf->noise_ue;
      if (sens) w->model[m * w->np + i] = w->sm[w->col[m]], w->loo[m * w->np + i] = w->sl[w->col[m]];
    }
  }
  for (size_t m = 0; m < ns; m++) {
    st[m].n_offset = median_of(w->offset + m * w->np, n, &st[m].offset_ue);
    st[m].n_noise = median_of(w->noise + m * w->np, n, &st[m].noise_ue);
    st[m].n_model = median_of(w->model + m * w->np, n, &st[m].sens_model);
    st[m].n_loo = median_of(w->loo + m * w->np, n, &st[m].sens_loo);
  }
  for (size_t i = 0; i < n; i++)
    w->offset[i] = (double)p[i]->start_s;
  *time_s = n ? (long long)sw_median_sort(w->offset, n) : 0;
}

/* The value of a statistic of min_passages or more, else NAN. */
static double judged(double v, size_t n, size_t min_passages) { return n >= min_passages ? v : NAN; }

/* The zero level's walk of gauge g: from the latest earlier period of hist (the
 * baseline's when none) to this period's, per month; and the trends of every
 * quantity over the earlier periods and this one. */
static void gauge_history(const sw_gauge_history_t *hist, size_t nh, long long t_now, long long t_base,
                          sw_gauge_health_t *g) {
  double prev = g->offset_baseline_ue, t_prev = (double)t_base;
  bool have_prev = false;
  size_t np = 0;
  for (size_t i = 0; i < nh; i++)
    if (strcmp(hist[i].id, g->id) == 0 && hist[i].time_s < t_now) {
      np++;
      if (isfinite(hist[i].offset_ue) && (!have_prev || (double)hist[i].time_s > t_prev))
        prev = hist[i].offset_ue, t_prev = (double)hist[i].time_s, have_prev = true;
    }
  double months = ((double)t_now - t_prev) / HEALTH_MONTH_S;
  g->offset_drift_ue_per_month = months > 1.0 / 30 ? (g->offset_ue - prev) / months : NAN;
  g->n_periods = np + 1;
  double *t = malloc((np + 1) * sizeof *t), *v = malloc((np + 1) * 5 * sizeof *v);
  if (!t || !v) { /* the trends are left out, not the assessment */
    free(t);
    free(v);
    g->usable_trend_per_month = g->offset_trend_ue_per_month = g->noise_trend_ue_per_month = NAN;
    g->sensitivity_model_trend_per_month = g->sensitivity_neighbours_trend_per_month = NAN;
    return;
  }
  size_t k = 0;
  for (size_t i = 0; i < nh; i++)
    if (strcmp(hist[i].id, g->id) == 0 && hist[i].time_s < t_now) {
      t[k] = (double)hist[i].time_s;
      double h[5] = {hist[i].usable_share, hist[i].offset_ue, hist[i].noise_ue, hist[i].sensitivity_model,
                     hist[i].sensitivity_neighbours};
      for (size_t q = 0; q < 5; q++)
        v[q * (np + 1) + k] = h[q];
      k++;
    }
  t[k] = (double)t_now;
  double h[5] = {g->usable_share, g->offset_ue, g->noise_ue, g->sensitivity_model, g->sensitivity_neighbours};
  for (size_t q = 0; q < 5; q++)
    v[q * (np + 1) + k] = h[q];
  double *out[5] = {&g->usable_trend_per_month, &g->offset_trend_ue_per_month, &g->noise_trend_ue_per_month,
                    &g->sensitivity_model_trend_per_month, &g->sensitivity_neighbours_trend_per_month};
  for (size_t q = 0; q < 5; q++)
    *out[q] = sw_health_slope_per_month(t, v + q * (np + 1), np + 1);
  free(t);
  free(v);
}

/* Appends a reason to g: its bit and its words. */
/* appends "; words" (or words when first) to why */
static void add_words(char *why, size_t n, const char *words) {
  size_t len = strlen(why);
  if (len + 1 < n) snprintf(why + len, n - len, "%s%s", len ? "; " : "", words);
}

void sw_gauge_health_why(const sw_gauge_health_t *g, const sw_health_rules_t *r, const sw_tr_t *tr, char *why,
                         size_t n) {
  if (!n) return;
  why[0] = '\0';
  char w[256];
  if (g->reasons & SW_HEALTH_USABLE) {
    snprintf(w, sizeof w, sw_tr(tr, "usable in %.0f %% of the passages (at least %.0f %% wanted)"),
             100 * g->usable_share, 100 * r->min_usable_share);
    add_words(why, n, w);
  }
  if (g->reasons & SW_HEALTH_NOISE) {
    snprintf(w, sizeof w, sw_tr(tr, "noise %.2f ue, %.1f x the baseline's %.2f ue"), g->noise_ue,
             g->noise_ue / g->noise_baseline_ue, g->noise_baseline_ue);
    add_words(why, n, w);
  }
  if (g->reasons & SW_HEALTH_OFFSET_DRIFT) {
    snprintf(w, sizeof w,
             sw_tr(tr, "zero level walking %+.1f ue a month apart from the others (%.1f ue now)"),
             g->offset_drift_rel_ue_per_month, g->offset_ue);
    add_words(why, n, w);
  }
  if (g->reasons & SW_HEALTH_SENSITIVITY_MODEL) {
    snprintf(w, sizeof w, sw_tr(tr, "sensitivity against the model %+.1f %% from the baseline's"),
             100 * (g->sensitivity_model / g->sensitivity_model_baseline - 1));
    add_words(why, n, w);
  }
  if (g->reasons & SW_HEALTH_SENSITIVITY_NEIGHBOURS) {
    snprintf(w, sizeof w, sw_tr(tr, "sensitivity against the neighbours %+.1f %% from the baseline's"),
             100 * (g->sensitivity_neighbours / g->sensitivity_neighbours_baseline - 1));
    add_words(why, n, w);
  }
}

/* The rules on gauge g (a NAN compares false: not judged); its why in English (the
 * stored assessment's; the report's language: sw_gauge_health_why). */
static void judge(const sw_health_rules_t *r, sw_gauge_health_t *g) {
  if (g->n_passages >= r->min_passages && g->usable_share < r->min_usable_share)
    g->reasons |= SW_HEALTH_USABLE;
  if (g->noise_ue > r->noise_factor * g->noise_baseline_ue && g->noise_ue > r->noise_floor_ue)
    g->reasons |= SW_HEALTH_NOISE;
  if (fabs(g->offset_drift_rel_ue_per_month) > r->offset_drift_ue_month) g->reasons |= SW_HEALTH_OFFSET_DRIFT;
  if (fabs(g->sensitivity_model / g->sensitivity_model_baseline - 1) > r->sensitivity_share)
    g->reasons |= SW_HEALTH_SENSITIVITY_MODEL;
  if (fabs(g->sensitivity_neighbours / g->sensitivity_neighbours_baseline - 1) > r->sensitivity_share)
    g->reasons |= SW_HEALTH_SENSITIVITY_NEIGHBOURS;
  g->attention = g->reasons != 0;
  sw_gauge_health_why(g, r, NULL, g->why, sizeof g->why);
}

/* The gauge's record of the period from the two sets' statistics. */
static void gauge_fill(const sw_span_model_t *sp, size_t m, const gauge_stats_t *c, const gauge_stats_t *b,
                       size_t min_p, sw_gauge_health_t *g) {
  memset(g, 0, sizeof *g);
  snprintf(g->id, sizeof g->id, "%s", sp->sensors[m]->id);
  g->x_m = sp->sensors[m]->x_m;
  g->n_passages = c->n_passages;
  g->n_usable = c->n_usable;
  g->usable_share = c->n_passages ? (double)c->n_usable / (double)c->n_passages : NAN;
  memcpy(g->faults, c->faults, sizeof g->faults);
  g->offset_ue = judged(c->offset_ue, c->n_offset, min_p);
  g->offset_baseline_ue = judged(b->offset_ue, b->n_offset, min_p);
  g->noise_ue = judged(c->noise_ue, c->n_noise, min_p);
  g->noise_baseline_ue = judged(b->noise_ue, b->n_noise, min_p);
  g->sensitivity_model = judged(c->sens_model, c->n_model, min_p);
  g->sensitivity_model_baseline = judged(b->sens_model, b->n_model, min_p);
  g->sensitivity_neighbours = judged(c->sens_loo, c->n_loo, min_p);
  g->sensitivity_neighbours_baseline = judged(b->sens_loo, b->n_loo, min_p);
}

sw_status_t sw_span_health_assess(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_config_t *cfg,
                                  const sw_train_library_t *lib, const sw_span_calibration_t *cal,
                                  const sw_health_rules_t *rules, const sw_passage_features_t *const *base,
                                  size_t nb, const sw_passage_features_t *const *cur, size_t nc,
                                  const sw_gauge_history_t *hist, size_t nh, sw_span_health_t *out) {
  memset(out, 0, sizeof *out);
  sw_health_rules_t def;
  sw_health_rules_default(&def);
  out->rules = rules ? *rules : def;
  size_t ns = sp->n_sensors < SW_HEALTH_MAX_GAUGES ? sp->n_sensors : SW_HEALTH_MAX_GAUGES;
  const sw_model_update_t *up = cal ? &cal->update : NULL;
  out->model_ratio = up && up->stiffness_updated && up->stiffness_factor > 0
                         ? up->stiffness_factor_before / up->stiffness_factor
                         : 1.0;
  assess_train_cache_t tc = {0};
  bool weighed = all_weighed(&tc, cfg, lib, base, nb) && all_weighed(&tc, cfg, lib, cur, nc);
  snprintf(out->load_basis, sizeof out->load_basis, "%s",
           weighed ? SW_N_("weighed loads") : SW_N_("nominal loads"));
  health_ws_t w;
  gauge_stats_t *sc = sw_calloc(ctx, ns + 1, sizeof *sc), *sb = sw_calloc(ctx, ns + 1, sizeof *sb);
  sw_status_t st = sc && sb ? ws_alloc(ctx, &w, sp, nc > nb ? nc : nb) : SW_ENOMEM;
  if (st == SW_OK) {
    long long t_base = 0;
    double lines_c = cal && cal->infl.n_lines ? cal->infl.lines_temperature_c : NAN;
    gather(sp, cfg, lib, &tc, out->model_ratio, lines_c, weighed, base, nb, &w, sb, &t_base);
    gather(sp, cfg, lib, &tc, out->model_ratio, lines_c, weighed, cur, nc, &w, sc, &out->time_s);
    out->n = ns;
    double *drift = w.offset; /* reused: ns ≤ ns × np */
    size_t nd = 0;
    for (size_t m = 0; m < ns; m++) {
      sw_gauge_health_t *g = &out->gauge[m];
      gauge_fill(sp, m, &sc[m], &sb[m], out->rules.min_passages, g);
      gauge_history(hist, nh, out->time_s, t_base, g);
      if (isfinite(g->offset_drift_ue_per_month)) drift[nd++] = g->offset_drift_ue_per_month;
    }
    /* the girder's temperature moves every gauge's zero alike: the span's median walk */
    out->span_drift_ue_per_month = nd ? sw_median_sort(drift, nd) : NAN;
    for (size_t m = 0; m < ns; m++) {
      sw_gauge_health_t *g = &out->gauge[m];
      g->offset_drift_rel_ue_per_month = g->offset_drift_ue_per_month - out->span_drift_ue_per_month;
      judge(&out->rules, g);
      out->n_attention += g->attention;
    }
    out->assessed = true;
    ws_free(&w);
  }
  assess_train_cache_free(&tc);
  free(sc);
  free(sb);
  return st;
}

void sw_span_health_explain(sw_span_health_t *h, const sw_span_assessment_t *a) {
  const unsigned sens = SW_HEALTH_SENSITIVITY_MODEL | SW_HEALTH_SENSITIVITY_NEIGHBOURS;
  for (size_t m = 0; h->assessed && m < h->n; m++) {
    sw_gauge_health_t *g = &h->gauge[m];
    if (!g->attention || (g->reasons & ~sens)) continue;
    for (size_t i = 0; i < a->n_findings; i++) {
      const sw_damage_finding_t *d = &a->finding[i];
      if (d->evidence.cls != SW_FINDING_DEGRADATION || d->sensor >= a->location.n_sensors ||
          strcmp(a->location.sensor[d->sensor].id, g->id) != 0)
        continue;
      g->reasons &= ~sens;
      g->attention = false;
      h->n_attention--;
      snprintf(g->why, sizeof g->why,
               "its sensitivity change is the degradation located here (degree %.1f %%, classed degradation)",
               d->alpha_pct);
      break;
    }
  }
}
