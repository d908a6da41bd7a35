/* Model updating of a span to its healthy baseline (the first step of strainwatch
 * calibrate): the effective stiffness factor from the quasi-static strain of the
 * baseline's passages against the model's, then the mass per metre so the model's
 * first frequency is the baseline's. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"
#include "sw_signal.h"

/* at least this many frequencies before the mass is updated */
#define CAL_MIN_F1 3

/* assess-private.h */
const sw_train_model_t *assess_cached_train(assess_train_cache_t *c, const sw_config_t *cfg,
                                            const sw_train_library_t *lib, const char *name) {
  for (size_t i = 0; i < c->n; i++)
    if (strcmp(c->name[i], name) == 0) return c->t[i];
  if (c->n == ASSESS_MAX_TRAINS) return NULL;
  sw_ctx_t tctx;
  sw_ctx_init(&tctx);
  sw_train_model_t *t = NULL;
  if (sw_train_create(&tctx, cfg, lib, name, SW_LOAD_NORMAL, &t) != SW_OK) return NULL;
  snprintf(c->name[c->n], SW_ID_MAX, "%s", name);
  c->t[c->n++] = t;
  return t;
}

void assess_train_cache_free(assess_train_cache_t *c) {
  for (size_t i = 0; i < c->n; i++)
    sw_train_destroy(c->t[i]);
  c->n = 0;
}

/* assess-private.h */
void assess_static_profile(const sw_span_model_t *sp, const sw_train_model_t *t, double ref, int dir,
                           double *f, double *u, double *E) {
  memset(f, 0, sp->n_dof * sizeof *f);
  double lo = sp->x_node[0], hi = sp->x_node[sp->n_nodes - 1], L = sp->span_m;
  for (size_t a = 0; a < t->n_axles; a++) {
    double s = ref * L - t->axle_m[a];
    double x = dir >= 0 ? s : L - s;
    if (x >= lo && x <= hi) sw_span_add_point_load(sp, x, t->axle_load_N[a], f);
  }
  sw_span_static(sp, f, u);
  for (size_t j = 0; j < sp->n_sensors; j++)
    E[j] = 1e6 * sw_span_sensor_strain(sp, j, u);
}

sw_status_t sw_model_update(sw_ctx_t *ctx, sw_config_t *cfg, const sw_train_library_t *lib, unsigned span,
                            const sw_passage_features_t *const *base, size_t nb, sw_model_update_t *out) {
  memset(out, 0, sizeof *out);
  out->strain_scale = out->strain_scale_spread = out->shape_residual = NAN;
  out->f1_measured_hz = out->f1_model_before_hz = out->f1_model_hz = NAN;
  if (span < 1 || span > cfg->bridge.spans_count)
    return sw_fail(ctx, SW_EUSAGE, "model updating: span %u, the bridge has %u", span,
                   cfg->bridge.spans_count);
  sw_bridge_model_t *m = NULL;
  sw_status_t st = sw_bridge_model_create(ctx, cfg, NULL, 0, &m);
  if (st) return st;
  const sw_span_model_t *sp = &m->spans[span - 1];
  size_t ns = sp->n_sensors, nd = sp->n_dof;
  assess_train_cache_t tc = {0};
  double *f = sw_calloc(ctx, nd, sizeof *f), *u = sw_calloc(ctx, nd, sizeof *u);
  double *E = sw_calloc(ctx, (ns + 1) * SW_MAX_REF_POSITIONS, sizeof *E);
  double *scale = sw_calloc(ctx, nb + 1, sizeof *scale), *resid = sw_calloc(ctx, nb + 1, sizeof *resid);
  int *idx = sw_calloc(ctx, ns + 1, sizeof *idx);
  st = f && u && E && scale && resid && idx ? SW_OK : SW_ENOMEM;
  out->stiffness_factor_before = out->stiffness_factor = sp->stiffness_factor;
  out->mass_before_kg_m = out->mass_kg_m = sp->mass_kg_m;
  out->f1_model_before_hz = sp->n_modes ? sp->freq_hz[0] : NAN;

  /* each passage's best scale s = Σ y·E / Σ E² over its sensors and reference
   * positions, and what the scaled model leaves unexplained */
  size_t n = 0;
  for (size_t i = 0; st == SW_OK && i < nb; i++) {
    const sw_passage_features_t *p = base[i];
    /* a train in no library (measured) has no nominal load to set the model's strain */
    if (p->span != span || !p->train[0] || sw_match_is_unknown(p)) continue;
    const sw_train_model_t *t = assess_cached_train(&tc, cfg, lib, p->train);
    if (!t) continue;
    for (size_t j = 0; j < p->n_sensors && j < ns + 1; j++)
      idx[j] = sw_span_sensor_index(sp, p->sensor[j].id);
    double sye = 0, see = 0, syy = 0;
    for (size_t k = 0; k < p->n_ref && k < SW_MAX_REF_POSITIONS; k++) {
      assess_static_profile(sp, t, p->ref_pos[k], p->direction, f, u, E);
      for (size_t j = 0; j < p->n_sensors && j < ns + 1; j++) {
        double y = p->profile_ue[k * p->n_sensors + j];
        if (idx[j] < 0 || p->sensor[j].faulty || !isfinite(y)) continue;
        double e = E[idx[j]];
        sye += y * e, see += e * e, syy += y * y;
      }
    }
    if (!(see > 0) || !(syy > 0)) continue;
    double s = sye / see;
    scale[n] = s;
    resid[n] = sqrt(fmax(0.0, syy - 2 * s * sye + s * s * see) / syy);
    n++;
  }
  out->n_passages = n;
  if (st == SW_OK && n == 0)
    st = sw_fail(
        ctx, SW_EDATA,
        "model updating of span %u: none of the %zu baseline passages has an identified train, so its "
        "strain cannot be compared with the model",
        span, nb);
  if (st == SW_OK) {
    out->shape_residual = sw_median_sort(resid, n);
    out->strain_scale = sw_median_sort(scale, n);
    out->strain_scale_spread = n > 1 ? sw_mad_sigma(scale, n, out->strain_scale) : 0;
  }
  /* the stiffness: static strain goes as 1/EI, so the model's strains scaled by s
   * come from the factor divided by s */
  if (st == SW_OK && out->strain_scale > 0) {
    out->stiffness_factor = sp->stiffness_factor / out->strain_scale;
    out->stiffness_updated = true;
  }
  /* the mass: f1 goes as sqrt(EI/m) */
  if (st == SW_OK) {
    sw_frequency_summary_t fq;
    sw_ctx_t fctx;
    sw_ctx_init(&fctx);
    bool have = sw_frequency_summary(&fctx, NULL, 0, base, nb, 3.0, &fq) == SW_OK && fq.n_used >= CAL_MIN_F1;
    if (have) {
      out->f1_measured_hz = fq.f1_hz;
      double f1_scaled = out->f1_model_before_hz * sqrt(out->stiffness_factor / sp->stiffness_factor);
      out->mass_kg_m = sp->mass_kg_m * (f1_scaled / fq.f1_hz) * (f1_scaled / fq.f1_hz);
      out->mass_updated = true;
      if (fq.from_weak)
        snprintf(out->note, sizeof out->note,
                 "f1 from weak free vibrations only (too few trusted ones in the baseline)");
    } else {
      snprintf(out->note, sizeof out->note,
               "mass kept: fewer than %d baseline passages gave a first frequency", CAL_MIN_F1);
    }
  }
  if (st == SW_OK) {
    sw_cfg_span_t *cs = &cfg->bridge.spans[span - 1];
    cs->stiffness_factor = out->stiffness_factor;
    cs->has_stiffness_factor = true;
    cs->mass_kg_m = out->mass_kg_m;
    cs->has_mass = true;
  }
  assess_train_cache_free(&tc);
  free(f);
  free(u);
  free(E);
  free(scale);
  free(resid);
  free(idx);
  sw_bridge_model_destroy(m);
  if (st) return st;
  /* the updated model's own f1 */
  st = sw_bridge_model_create(ctx, cfg, NULL, 0, &m);
  if (st) return st;
  out->f1_model_hz = m->spans[span - 1].n_modes ? m->spans[span - 1].freq_hz[0] : NAN;
  sw_bridge_model_destroy(m);
  return SW_OK;
}
