/* Passage features from a strain record: faulty channels, trend, the passage's
 * stages, speed (gauge-pair lags) and axles (deconvolution of the strain, or the
 * kinks the axles put into it) of a train in no library, the train
 * recognised by its axle pattern, a gross-load index, peak strains, profiles at
 * reference positions, and the first mode from the free vibration. This file holds
 * the extractor's life cycle and tables, sw_extract_features and its stages;
 * the train signature fit is features_signature.c; a train in no library (lags,
 * kinks, layout fit) features_measured.c; the weighing and the influence-line sums
 * features_weigh.c (what they share: features-private.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "features-private.h"
#include <lapacke.h>

/* Below this noise (µε) a channel is noise-free (simulated): 0.001 µε is the
 * resolution of a record, whose rounding noise is 0.0003 µε. */
#define NOISE_FREE_UE 0.005
#define NOISE_STRIDE 8
/* Quiet record used on either side to fit the trend (s). */
#define TREND_FIT_S 8.0
/* The passage is where the activity (mean strain) exceeds ACTIVITY_EDGE of its
 * peak, gaps shorter than ACTIVITY_GAP_S bridged; the trend is fitted at least
 * ACTIVITY_MARGIN_S away from it. */
#define ACTIVITY_EDGE 0.05
#define ACTIVITY_GAP_S 0.5
#define ACTIVITY_MARGIN_S 1.0

void sw_feature_options_default(sw_feature_options_t *o) {
  memset(o, 0, sizeof *o);
  o->min_sensor_fraction = 0.5;
  o->flat_ue = 1e-3;
  o->clip_fraction = 0.002;
  o->max_abs_ue = 5000.0;
  o->dropout_s = 0.05;
  o->detect_snr = 8.0;
  o->edge_s = 0.25;
  o->kink_band_lo_hz = 3.0;
  o->kink_band_hi_hz = 25.0;
  /* 5 m/s: a freight train crawling over a bridge (18 km/h); the lags and the kinks
   * that measure an unknown train hold down to there, a known train's signature is
   * fitted from 0.8 of it */
  o->speed_min_mps = 5.0;
  o->speed_max_mps = 150.0;
  o->axle_min_gap_m = 1.2;
  /* the longest bogie wheelbase between consecutive axles of ordinary stock is about
   * 2.8 m (Co'Co' locomotives 1.8-2.1 m, freight bogies 1.8-2.0 m, passenger 2.5-2.8
   * m), the shortest gap between the bogies of coupled vehicles about 3.5 m */
  o->bogie_max_m = 3.0;
  o->train_match_m = 0.25;
  o->train_max_resid = 0.05;
  o->lowpass_hz = 20.0;
  o->free_s = 4.0;
  o->free_skip_s = 0.1;
  o->free_min_snr = 10.0;
  /* the first axle at half the span and then every half span up to four spans on:
   * from 1.0 on the span carries the train over its whole length */
  o->n_ref = 8;
  for (size_t k = 0; k < 8; k++)
    o->ref_pos[k] = 0.5 * (double)(k + 1);
}

/* The model's tables of x: influence lines, the calibration's nodes, the known trains'
 * patterns and templates (shared by sw_extractor_create_like). */
static void free_tables(sw_extractor_t *x) {
  if (x->infl)
    for (size_t i = 0; i < x->model->n_spans; i++)
      free(x->infl[i].G);
  free(x->infl);
  if (x->infl_f)
    for (size_t i = 0; i < x->model->n_spans; i++)
      free(x->infl_f[i].G);
  free(x->infl_f);
  if (x->ilg)
    for (size_t i = 0; i < x->model->n_spans; i++)
      free(x->ilg[i].x);
  free(x->ilg);
  if (x->tm)
    for (size_t i = 0; i < x->model->n_spans * x->n_pat; i++)
      for (int d = 0; d < 2; d++)
        free(x->tm[i].H[d]);
  free(x->tm);
  free(x->pat);
}

void sw_extractor_destroy(sw_extractor_t *x) {
  if (!x) return;
  fatigue_ws_free(&x->fat);
  if (!x->borrowed) free_tables(x);
  if (x->tmf)
    for (size_t i = 0; i < x->model->n_spans * x->n_pat * 2; i++)
      free(x->tmf[i]);
  free(x->tmf);
  free(x->wmix.G);
  if (x->wl)
    for (size_t i = 0; i < x->model->n_spans; i++)
      free(x->wl[i].G);
  free(x->wl);
  sw_filter_destroy(x->lp);
  sw_filter_destroy(x->band);
  sw_filter_destroy(x->act);
  for (size_t b = 0; b < x->n_fit_bands; b++)
    sw_filter_destroy(x->fit_lp[b]);
  sw_dsfit_destroy(x->fit);
  free(x->y);
  free(x->yl);
  free(x->kink);
  free(x->tmp);
  free(x->stack);
  free(x->pred);
  free(x->lag);
  free(x->chp);
  free(x->ch_sensor);
  free(x->rec_ch);
  free(x->sign);
  free(x->u);
  free(x->lm);
  free(x->resid);
  free(x->gf);
  free(x->vc);
  free(x->yf);
  free(x);
}

/* A known train's vehicles (its cars) and bogies (consecutive axles of a car closer
 * than bogie_max_m) into p. */
static void pattern_layout(const sw_train_model_t *t, double bogie_max_m, pattern_t *p) {
  unsigned nb = 0;
  for (size_t c = 0; c < t->n_cars; c++) {
    const sw_car_model_t *car = &t->cars[c];
    for (size_t k = 0; k < car->n_axles; k++) {
      size_t a = car->first_axle + k;
      if (a >= SW_MAX_AXLES) continue;
      if (k == 0 || t->axle_m[a] - t->axle_m[a - 1] > bogie_max_m) nb++;
      p->bogie[a] = (unsigned char)(nb - 1);
      p->vehicle[a] = (unsigned char)c;
    }
  }
  p->n_vehicles = (unsigned)t->n_cars;
}

static sw_status_t add_patterns(sw_ctx_t *ctx, sw_extractor_t *x, const sw_config_t *cfg,
                                const sw_train_library_t *lib) {
  size_t cap = (cfg ? cfg->trains_count : 0) + (lib ? lib->trains_count + lib->hslm_count : 0);
  x->pat = sw_calloc(ctx, cap, sizeof *x->pat);
  if (!x->pat) return SW_ENOMEM;
  for (unsigned pass = 0; pass < 3; pass++) {
    unsigned n = pass == 0   ? (cfg ? cfg->trains_count : 0)
                 : pass == 1 ? (lib ? lib->trains_count : 0)
                             : (lib ? lib->hslm_count : 0);
    for (unsigned i = 0; i < n; i++) {
      const char *name = pass == 0   ? cfg->trains[i].name
                         : pass == 1 ? lib->trains[i].name
                                     : lib->hslm[i].name;
      sw_train_model_t *t = NULL;
      sw_status_t st = sw_train_create(ctx, cfg, lib, name, SW_LOAD_NORMAL, &t);
      if (st != SW_OK) return st;
      if (t->n_axles <= SW_MAX_AXLES) {
        pattern_t *p = &x->pat[x->n_pat++];
        snprintf(p->name, sizeof p->name, "%s", t->name);
        p->n = t->n_axles;
        memcpy(p->axle_m, t->axle_m, t->n_axles * sizeof(double));
        memcpy(p->load_N, t->axle_load_N, t->n_axles * sizeof(double));
        pattern_layout(t, x->opt.bogie_max_m, p);
      }
      sw_train_destroy(t);
    }
  }
  return SW_OK;
}

/* G_s at local x (0 off the girder). */
double feat_infl_at(const span_infl_t *in, size_t j, double xx) {
  double g = (xx - in->x0) / INFL_STEP_M;
  if (g < 0 || g > (double)(in->n_grid - 1)) return 0;
  size_t i = (size_t)g;
  const double *G = in->G + j * in->n_grid;
  if (i >= in->n_grid - 1) return G[in->n_grid - 1];
  double fr = g - (double)i;
  return G[i] + fr * (G[i + 1] - G[i]);
}

/* The influence lines of span s into in, by reciprocity: the static strain at a
 * sensor for a unit load at x is N(x)·h with h = K⁻¹ (the sensor's strain row)ᵀ;
 * with the bearings' rotational restraint kappa (> 0: frozen bearings and track,
 * sw_span_static_restrained) where kappa > 0. */
static sw_status_t span_influence_lines(sw_ctx_t *ctx, const sw_span_model_t *s, double kappa,
                                        span_infl_t *in) {
  in->x0 = -s->overhang_start_m;
  in->n_grid = (size_t)floor((s->length_m) / INFL_STEP_M) + 1;
  in->G = sw_calloc(ctx, (s->n_sensors ? s->n_sensors : 1) * in->n_grid, sizeof(double));
  double *h = sw_calloc(ctx, s->n_dof ? s->n_dof : 1, sizeof(double));
  sw_status_t st = in->G && h ? SW_OK : SW_ENOMEM;
  for (size_t j = 0; st == SW_OK && j < s->n_sensors; j++) {
    st = sw_span_static_restrained(ctx, s, kappa, s->strain_op + j * s->n_dof, h);
    for (size_t g = 0; st == SW_OK && g < in->n_grid; g++)
      in->G[j * in->n_grid + g] = assess_influence_at(s, h, in->x0 + (double)g * INFL_STEP_M);
  }
  free(h);
  return st;
}

static sw_status_t make_filter(sw_ctx_t *ctx, sw_filter_kind_t kind, double lo, double hi, double rate,
                               size_t n, sw_filter_t **f) {
  sw_filter_opts_t o;
  sw_filter_opts_default(&o);
  o.kind = kind;
  o.f_low_hz = lo;
  o.f_high_hz = hi;
  o.rate_hz = rate;
  return sw_filter_create(ctx, &o, n, f);
}

/* The model's tables of x (free_tables): the known trains' patterns, the influence
 * lines of the free and the frozen girder, the calibration's nodes, the templates. */
static sw_status_t make_tables(sw_ctx_t *ctx, sw_extractor_t *x, const sw_train_library_t *lib) {
  const sw_bridge_model_t *model = x->model;
  sw_status_t st = add_patterns(ctx, x, model->cfg, lib);
  x->infl = st == SW_OK ? sw_calloc(ctx, model->n_spans, sizeof *x->infl) : NULL;
  if (st == SW_OK && !x->infl) st = SW_ENOMEM;
  x->infl_f = st == SW_OK ? sw_calloc(ctx, model->n_spans, sizeof *x->infl_f) : NULL;
  if (st == SW_OK && !x->infl_f) st = SW_ENOMEM;
  for (size_t i = 0; st == SW_OK && i < model->n_spans; i++) {
    st = span_influence_lines(ctx, &model->spans[i], 0, &x->infl[i]);
    if (st == SW_OK && x->frozen_kappa > 0)
      st = span_influence_lines(ctx, &model->spans[i], x->frozen_kappa, &x->infl_f[i]);
  }
  x->ilg = st == SW_OK ? sw_calloc(ctx, model->n_spans, sizeof *x->ilg) : NULL;
  if (st == SW_OK && !x->ilg) st = SW_ENOMEM;
  for (size_t i = 0; st == SW_OK && i < model->n_spans; i++)
    st = assess_infl_nodes(ctx, &model->spans[i], &x->ilg[i].x, &x->ilg[i].n);
  if (st == SW_OK) st = feat_build_templates(ctx, x);
  return st;
}

/* A new extractor's scalars; its tables made (make_tables) or, with like, borrowed
 * from like; then its own workspaces (extractor_buffers). */
static sw_status_t extractor_new(sw_ctx_t *ctx, const sw_bridge_model_t *model, const sw_train_library_t *lib,
                                 const sw_feature_options_t *opt, size_t max_samples,
                                 const sw_extractor_t *like, sw_extractor_t **out);

sw_status_t sw_extractor_create(sw_ctx_t *ctx, const sw_bridge_model_t *model, const sw_train_library_t *lib,
                                const sw_feature_options_t *opt, size_t max_samples, sw_extractor_t **out) {
  return extractor_new(ctx, model, lib, opt, max_samples, NULL, out);
}

sw_status_t sw_extractor_create_like(sw_ctx_t *ctx, const sw_extractor_t *like, sw_extractor_t **out) {
  return extractor_new(ctx, like->model, NULL, &like->opt, like->max_samples, like, out);
}

static sw_status_t extractor_buffers(sw_ctx_t *ctx, sw_extractor_t *x);

static sw_status_t extractor_new(sw_ctx_t *ctx, const sw_bridge_model_t *model, const sw_train_library_t *lib,
                                 const sw_feature_options_t *opt, size_t max_samples,
                                 const sw_extractor_t *like, sw_extractor_t **out) {
  *out = NULL;
  sw_extractor_t *x = sw_calloc(ctx, 1, sizeof *x);
  if (!x) return SW_ENOMEM;
  x->model = model;
  x->opt = *opt;
  x->rate_hz = model->cfg->records.rate_hz;
  x->max_samples = max_samples;
  sw_track_element_t track;
  sw_track_crts3(1.0, false, &track);
  x->spread_m = track.spread_half_m;
  for (size_t i = 0; i < model->n_spans; i++)
    if (model->spans[i].n_sensors > x->max_ch) x->max_ch = model->spans[i].n_sensors;
  if (x->max_ch == 0) x->max_ch = 1;
  x->frozen_kappa = model->cfg->environment.frozen_restraint;
  sw_status_t st = SW_OK;
  if (like) {
    x->borrowed = true;
    x->pat = like->pat;
    x->n_pat = like->n_pat;
    x->infl = like->infl;
    x->infl_f = like->infl_f;
    x->ilg = like->ilg;
    x->tm = like->tm;
  } else {
    st = make_tables(ctx, x, lib);
  }
  if (st == SW_OK) st = extractor_buffers(ctx, x);
  if (st != SW_OK) {
    sw_extractor_destroy(x);
    return st;
  }
  *out = x;
  return SW_OK;
}

/* x's own workspaces: the weighing's lines, the frozen templates' slots, the filters,
 * the free-vibration fit and the sample buffers. */
static sw_status_t extractor_buffers(sw_ctx_t *ctx, sw_extractor_t *x) {
  const sw_bridge_model_t *model = x->model;
  const sw_feature_options_t *opt = &x->opt;
  size_t max_samples = x->max_samples, n_mix = 0;
  for (size_t i = 0; i < model->n_spans; i++) {
    size_t nm = model->spans[i].n_sensors * x->infl[i].n_grid;
    if (nm > n_mix) n_mix = nm;
  }
  sw_status_t st = SW_OK;
  if (x->frozen_kappa > 0 && n_mix) {
    x->wmix.G = sw_calloc(ctx, n_mix, sizeof *x->wmix.G);
    x->tmf = sw_calloc(ctx, model->n_spans * (x->n_pat ? x->n_pat : 1) * 2, sizeof *x->tmf);
    if (!x->wmix.G || !x->tmf) st = SW_ENOMEM;
  }
  x->wl = st == SW_OK ? sw_calloc(ctx, model->n_spans, sizeof *x->wl) : NULL;
  if (st == SW_OK && !x->wl) st = SW_ENOMEM;
  if (st == SW_OK)
    st = make_filter(ctx, SW_FILTER_LOWPASS, 0, opt->lowpass_hz, x->rate_hz, max_samples, &x->lp);
  if (st == SW_OK)
    st = make_filter(ctx, SW_FILTER_BANDPASS, opt->kink_band_lo_hz, opt->kink_band_hi_hz, x->rate_hz,
                     max_samples, &x->band);
  if (st == SW_OK) st = make_filter(ctx, SW_FILTER_LOWPASS, 0, 5.0, x->rate_hz, max_samples, &x->act);
  for (double hz = opt->lowpass_hz * LAYOUT_BAND_RATIO * LAYOUT_BAND_RATIO;
       st == SW_OK && x->n_fit_bands < LAYOUT_BANDS && hz < LAYOUT_BAND_MAX * x->rate_hz;
       hz *= LAYOUT_BAND_RATIO) {
    st = make_filter(ctx, SW_FILTER_LOWPASS, 0, hz, x->rate_hz, max_samples, &x->fit_lp[x->n_fit_bands]);
    if (st == SW_OK) x->fit_hz[x->n_fit_bands++] = hz;
  }

  if (st == SW_OK) {
    sw_dsfit_opts_t fo;
    sw_dsfit_opts_default(&fo);
    size_t nfree = (size_t)ceil(opt->free_s * x->rate_hz) + 1;
    st = sw_dsfit_create(ctx, &fo, nfree, x->max_ch, &x->fit);
  }
  size_t nbuf = max_samples * x->max_ch;
  if (st == SW_OK) {
    x->y = sw_calloc(ctx, nbuf, sizeof(double));
    x->yl = sw_calloc(ctx, nbuf, sizeof(double));
    x->kink = sw_calloc(ctx, nbuf, sizeof(double));
    x->tmp = sw_calloc(ctx, max_samples, sizeof(double));
    x->stack = sw_calloc(ctx, max_samples, sizeof(double));
    x->pred = sw_calloc(ctx, max_samples, sizeof(double));
    x->lag = sw_calloc(ctx, nbuf, sizeof(double));
    x->chp = sw_calloc(ctx, x->max_ch, sizeof *x->chp);
    x->ch_sensor = sw_calloc(ctx, x->max_ch, sizeof(int));
    x->rec_ch = sw_calloc(ctx, x->max_ch, sizeof(size_t));
    x->sign = sw_calloc(ctx, x->max_ch, sizeof(double));
    x->u = sw_calloc(ctx, x->max_ch, sizeof(double));
    size_t npar = 2 * SW_MAX_AXLES + 1;
    x->lm = sw_calloc(ctx, 2 * npar + 2 * npar * npar + 3 * npar, sizeof(double));
    x->resid = sw_calloc(ctx, max_samples, LAYOUT_MAX_CH * sizeof(double));
    x->gf = sw_calloc(ctx, max_samples, LAYOUT_MAX_CH * sizeof(double));
    x->vc = sw_calloc(ctx, max_samples, sizeof(double));
    x->yf = sw_calloc(ctx, nbuf, sizeof(double));
    if (!x->y || !x->yl || !x->kink || !x->tmp || !x->stack || !x->pred || !x->lag || !x->chp ||
        !x->ch_sensor || !x->rec_ch || !x->sign || !x->u || !x->lm || !x->resid || !x->gf || !x->vc || !x->yf)
      st = SW_ENOMEM;
  }
  if (st == SW_OK && model->cfg && model->cfg->fatigue.details_count)
    st = fatigue_ws_init(ctx, &x->fat, max_samples, x->max_ch);
  return st;
}

double assess_influence_at(const sw_span_model_t *s, const double *h, double xx) {
  double N[4];
  size_t e = sw_span_shape(s, xx, N, NULL, NULL);
  const int *d = s->dof + 2 * e;
  double v = 0;
  for (int k = 0; k < 4; k++)
    if (d[k] >= 0) v += N[k] * h[d[k]];
  return v;
}

/* Appends x to v (n of cap) unless one already there is within tol. */
static void node_add(double *v, size_t *n, size_t cap, double x, double tol) {
  for (size_t i = 0; i < *n; i++)
    if (fabs(v[i] - x) < tol) return;
  if (*n < cap) v[(*n)++] = x;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

sw_status_t assess_infl_nodes(sw_ctx_t *ctx, const sw_span_model_t *sp, double **out, size_t *n) {
  double x0 = -sp->overhang_start_m, x1 = sp->span_m + sp->overhang_end_m, h = SW_INFL_NODE_M;
  size_t cap = sp->n_sensors + 2 * (size_t)ceil((x1 - x0) / h) + 4, m = 0;
  double *v = sw_calloc(ctx, cap, sizeof *v);
  *out = NULL;
  *n = 0;
  if (!v) return SW_ENOMEM;
  /* the girder's ends and every sensor (its line's kink), then gaps filled */
  node_add(v, &m, cap, x0, 0);
  node_add(v, &m, cap, x1, 0.1 * h);
  for (size_t j = 0; j < sp->n_sensors; j++) {
    double xs = sp->sensors[j]->x_m;
    if (xs > x0 && xs < x1) node_add(v, &m, cap, xs, 0.1 * h);
  }
  qsort(v, m, sizeof *v, cmp_double);
  for (size_t i = 0, m0 = m; i + 1 < m0; i++) {
    size_t k = (size_t)ceil((v[i + 1] - v[i]) / h - 1e-9);
    for (size_t q = 1; q < k; q++)
      node_add(v, &m, cap, v[i] + (v[i + 1] - v[i]) * (double)q / (double)k, 0);
  }
  qsort(v, m, sizeof *v, cmp_double);
  *out = v;
  *n = m;
  return SW_OK;
}

/* ---- small helpers ---- */

/* The k-th smallest of v[0..n) (v is reordered): Hoare's quickselect with a
 * median-of-three pivot, O(n) — the medians of long records are taken often. */
double feat_select_kth(double *v, size_t n, size_t k) {
  size_t lo = 0, hi = n - 1;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    double a = v[lo], b = v[mid], c = v[hi];
    double piv = a < b ? (b < c ? b : (a < c ? c : a)) : (a < c ? a : (b < c ? c : b));
    size_t i = lo, j = hi;
    while (i <= j) {
      while (v[i] < piv)
        i++;
      while (v[j] > piv)
        j--;
      if (i <= j) {
        double t = v[i];
        v[i] = v[j];
        v[j] = t;
        i++;
        if (j == 0) break;
        j--;
      }
    }
    if (k <= j)
      hi = j;
    else if (k >= i)
      lo = i;
    else
      return v[k];
  }
  return v[k];
}

/* Robust standard deviation of white noise from second differences (which a
 * smooth strain signal barely moves): 1.4826·MAD/√6. */
double assess_noise_sigma(const double *y, size_t n, double *work) {
  if (n < 4) return 0;
  /* every NOISE_STRIDE-th difference: thousands are plenty for a median */
  size_t m = 0;
  for (size_t k = 1; k + 1 < n; k += NOISE_STRIDE)
    work[m++] = fabs(y[k + 1] - 2 * y[k] + y[k - 1]);
  return 1.4826 * feat_select_kth(work, m, m / 2) / sqrt(6.0);
}

/* Value of y at fractional index t (linear interpolation, 0 outside). */
double feat_at(const double *y, size_t n, double t) {
  if (!(t >= 0) || t > (double)(n - 1)) return 0;
  size_t i = (size_t)t;
  if (i >= n - 1) return y[n - 1];
  double f = t - (double)i;
  return y[i] + f * (y[i + 1] - y[i]);
}

/* The sign a kink signal gives a sensor's strain: tension below the neutral axis
 * counted positive (the fibre's side; as feat_kink_signals signs its signals). */
double feat_kink_sign(const sw_span_model_t *sp, const sw_sensor_model_t *sm) {
  return sm->fibre_z_m < sp->healthy.z_na_m ? 1.0 : -1.0;
}

/* p for the shapes Psi; false (and p->nm 0: nothing to project) when they are not
 * independent at these sensors. */
bool feat_modal_proj_init(modal_proj_t *p, const double *Psi, size_t nc, size_t nm) {
  p->nc = nc;
  p->nm = 0;
  p->Psi = Psi;
  double *Gm = p->Lc;
  for (size_t a = 0; a < nm; a++)
    for (size_t b = 0; b < nm; b++) {
      double v = 0;
      for (size_t q = 0; q < nc; q++)
        v += Psi[q * nm + a] * Psi[q * nm + b];
      Gm[a * nm + b] = v;
    }
  for (size_t j = 0; j < nm; j++) {
    double d = Gm[j * nm + j];
    for (size_t k = 0; k < j; k++)
      d -= Gm[j * nm + k] * Gm[j * nm + k];
    if (!(d > 0)) return false;
    Gm[j * nm + j] = sqrt(d);
    for (size_t i = j + 1; i < nm; i++) {
      double v = Gm[i * nm + j];
      for (size_t k = 0; k < j; k++)
        v -= Gm[i * nm + k] * Gm[j * nm + k];
      Gm[i * nm + j] = v / Gm[j * nm + j];
    }
  }
  p->nm = nm;
  return true;
}

/* v (p->nc values, stride apart) less its least-squares part in the shapes:
 * v ← v − Ψ (ΨᵀΨ)⁻¹ Ψᵀ v. */
void feat_modal_proj_apply(const modal_proj_t *p, double *v, size_t stride) {
  size_t nm = p->nm, nc = p->nc;
  const double *Psi = p->Psi, *Gm = p->Lc;
  if (!nm) return;
  double c[PROJ_MAX_M];
  for (size_t r = 0; r < nm; r++) {
    double s = 0;
    for (size_t q = 0; q < nc; q++)
      s += Psi[q * nm + r] * v[q * stride];
    c[r] = s;
  }
  for (size_t i = 0; i < nm; i++) { /* solve L Lᵀ c = Ψᵀv */
    for (size_t j = 0; j < i; j++)
      c[i] -= Gm[i * nm + j] * c[j];
    c[i] /= Gm[i * nm + i];
  }
  for (size_t i = nm; i-- > 0;) {
    for (size_t j = i + 1; j < nm; j++)
      c[i] -= Gm[j * nm + i] * c[j];
    c[i] /= Gm[i * nm + i];
  }
  for (size_t q = 0; q < nc; q++) {
    double s = 0;
    for (size_t r = 0; r < nm; r++)
      s += Psi[q * nm + r] * c[r];
    v[q * stride] -= s;
  }
}

/* Σ_d a[d] b[d] over d < m, in four running sums (independent, so the processor
 * overlaps them; the order is fixed, the result the same on every run). */
double feat_dot4(const double *a, const double *b, size_t m) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  size_t d = 0;
  for (; d + 4 <= m; d += 4) {
    s0 += a[d] * b[d];
    s1 += a[d + 1] * b[d + 1];
    s2 += a[d + 2] * b[d + 2];
    s3 += a[d + 3] * b[d + 3];
  }
  for (; d < m; d++)
    s0 += a[d] * b[d];
  return (s0 + s1) + (s2 + s3);
}

/* The median of the na > 0 loads P (tmp: room na): what the layout fit and the
 * deconvolution's split and merge of axles measure a load against. */
double feat_load_median(size_t na, const double *P, double *tmp) {
  memcpy(tmp, P, na * sizeof *tmp);
  return feat_select_kth(tmp, na, na / 2);
}

static void fault_reason(char *dst, size_t n, const char *fmt, double v) { snprintf(dst, n, fmt, v); }

/* Largest mid-span deflection of the passage from the low-passed strain of the
 * healthy channels (paper Eqs. 8-9). The linear sine-series fit is linear in the
 * strains, so the weight of each channel on the mid-span deflection is the fit of
 * its unit strain and the history over samples [k0, k1) is one weighted sum per
 * sample. The NLopt refinement (which starts from this solution) is left to the
 * drawn deflection curve: on the preset it changed d_max by at most 0.03 % and cost
 * 60 ms a passage, more than the rest of the features. NAN with fewer than 2
 * channels. */
static sw_status_t deflection_history(sw_ctx_t *ctx, const sw_span_model_t *sp, const sw_extractor_t *x,
                                      const size_t *chs, size_t nh, size_t n, size_t k0, size_t k1,
                                      double *out) {
  *out = NAN;
  unsigned terms = nh / 2 < 8 ? (unsigned)(nh / 2) : 8;
  if (terms < 1) return SW_OK;
  double *w = sw_calloc(ctx, 5 * nh, sizeof *w);
  if (!w) return SW_ENOMEM;
  double *xs = w + nh, *z = w + 2 * nh, *g = w + 3 * nh, *e = w + 4 * nh;
  for (size_t q = 0; q < nh; q++) {
    const sw_sensor_model_t *sm = sp->sensors[x->ch_sensor[chs[q]]];
    xs[q] = sm->x_m;
    z[q] = sp->healthy.z_na_m - sm->fibre_z_m;
    g[q] = sm->gauge_m;
  }
  sw_status_t st = SW_OK;
  for (size_t q = 0; q < nh && st == SW_OK; q++) {
    for (size_t r = 0; r < nh; r++)
      e[r] = r == q ? 1e-6 : 0; /* one microstrain */
    sw_deflection_t d;
    st = sw_deflection_fit(ctx, xs, z, g, e, nh, sp->span_m, terms, false, &d);
    if (st == SW_OK) w[q] = sw_deflection_eval(&d, 0.5 * sp->span_m);
  }
  if (st == SW_OK) {
    double best = -INFINITY;
    for (size_t k = k0; k < k1; k++) {
      double v = 0;
      for (size_t q = 0; q < nh; q++)
        v += w[q] * x->yl[chs[q] * n + k];
      best = fmax(best, v);
    }
    *out = isfinite(best) ? best : NAN;
  }
  free(w);
  return st == SW_EDATA ? SW_OK : st; /* a degenerate sensor layout: no deflection, not a failure */
}

/* ---- the stages of sw_extract_features, in their order ---- */

/* Stage 1: the record against the configuration (bridge, span, sample rate, length,
 * channels). *span gets the record's span, x->ch_sensor the sensor of each channel. */
static sw_status_t check_record(sw_ctx_t *ctx, sw_extractor_t *x, const sw_record_t *r,
                                const sw_span_model_t **span) {
  const sw_bridge_model_t *m = x->model;
  if (strcmp(r->bridge, m->name) != 0)
    return sw_fail(ctx, SW_EDATA, "bridge '%s', but the configuration is for '%s'", r->bridge, m->name);
  const sw_span_model_t *sp = sw_bridge_span(m, r->span);
  if (!sp) return sw_fail(ctx, SW_EDATA, "span %u, but %s has spans 1 to %zu", r->span, m->name, m->n_spans);
  if (!sp->n_sensors) return sw_fail(ctx, SW_EDATA, "span %u has no sensors in the configuration", r->span);
  if (fabs(r->rate_hz - x->rate_hz) > 1e-6 * x->rate_hz)
    return sw_fail(
        ctx, SW_EDATA,
        "sample-rate mismatch: the record is at %g Hz, the monitoring system of the configuration at %g Hz "
        "(records.rate_hz)",
        r->rate_hz, x->rate_hz);
  size_t n = r->n_samples, nch = 0;
  for (size_t c = 0; c < r->n_channels; c++)
    nch += r->kind[c] == SW_KIND_STRAIN;
  if (n > x->max_samples)
    return sw_fail(ctx, SW_EDATA, "%zu samples, more than the %zu (%.0f s at %g Hz) a record may have", n,
                   x->max_samples, (double)x->max_samples / x->rate_hz, x->rate_hz);
  if (nch > sp->n_sensors)
    return sw_fail(ctx, SW_EDATA, "%zu strain channels, but span %u has %zu strain gauges", nch, r->span,
                   sp->n_sensors);
  if (nch == 0) return sw_fail(ctx, SW_EDATA, "no strain channels, expected the span's strain gauges");
  double Ts = 1.0 / x->rate_hz;
  if ((double)n * Ts < 2.0)
    return sw_fail(ctx, SW_EDATA,
                   "record shorter than one passage: %.3f s, expected at least a train's passage",
                   (double)n * Ts);
  x->n_strain = 0;
  for (size_t rc = 0; rc < r->n_channels; rc++) {
    if (r->kind[rc] != SW_KIND_STRAIN) continue;
    size_t c = x->n_strain++;
    x->rec_ch[c] = rc;
    x->ch_sensor[c] = sw_span_sensor_index(sp, r->channel[rc]);
    if (x->ch_sensor[c] < 0)
      return sw_fail(ctx, SW_EDATA,
                     "unknown sensor column '%s': not a strain gauge of span %u in the configuration",
                     r->channel[rc], r->span);
  }
  *span = sp;
  return SW_OK;
}

/* Stage 2: the features of the record's passage (sw_features_create) with what the
 * record says of it (ids, start, period, declared train and speed) and the
 * reference positions of the options. */
static sw_status_t new_passage_features(sw_ctx_t *ctx, const sw_feature_options_t *o, const sw_record_t *r,
                                        sw_period_unit_t period_unit, sw_passage_features_t **out) {
  sw_passage_features_t *f = NULL;
  size_t n_strain = 0;
  for (size_t c = 0; c < r->n_channels; c++)
    n_strain += r->kind[c] == SW_KIND_STRAIN;
  sw_status_t st = sw_features_create(ctx, n_strain, o->n_ref, &f);
  if (st != SW_OK) return st;
  if (n_strain < r->n_channels) {
    f->aux = sw_calloc(ctx, r->n_channels - n_strain, sizeof *f->aux);
    if (!f->aux) {
      sw_features_destroy(f);
      return SW_ENOMEM;
    }
    for (size_t c = 0; c < r->n_channels; c++)
      if (r->kind[c] != SW_KIND_STRAIN) {
        sw_aux_features_t *ax = &f->aux[f->n_aux++];
        snprintf(ax->id, sizeof ax->id, "%s", r->channel[c]);
        ax->kind = r->kind[c];
        ax->peak = ax->mean = ax->quiet_median = NAN;
      }
  }
  snprintf(f->passage, sizeof f->passage, "%s", r->passage);
  snprintf(f->bridge, sizeof f->bridge, "%s", r->bridge);
  f->span = r->span;
  snprintf(f->start_utc, sizeof f->start_utc, "%s", r->start_utc);
  if (sw_time_parse_utc(NULL, r->start_utc, &f->start_s, NULL) != SW_OK) f->start_s = 0;
  sw_period_id(f->start_s, period_unit, f->period, sizeof f->period);
  snprintf(f->declared_train, sizeof f->declared_train, "%s", r->train);
  f->declared_speed_mps = r->speed_mps;
  for (size_t q = 0; q < o->n_ref; q++)
    f->ref_pos[q] = o->ref_pos[q];
  *out = f;
  return SW_OK;
}

/* Whether a channel (its n samples y, lo and hi their extremes) is faulty: flat,
 * clipped, out of range or dropping out; if so sf says why. work: scratch for n values. */
static bool channel_faulty(const sw_feature_options_t *o, double Ts, const double *y, size_t n, double lo,
                           double hi, double *work, sw_sensor_features_t *sf) {
  size_t at_lo = 0, at_hi = 0, run = 1, longest = 1;
  for (size_t k = 0; k < n; k++) {
    at_lo += y[k] == lo;
    at_hi += y[k] == hi;
    if (k && y[k] == y[k - 1]) {
      if (++run > longest) longest = run;
    } else {
      run = 1;
    }
  }
  double sig = assess_noise_sigma(y, n, work);
  if (hi - lo < o->flat_ue) {
    sf->faulty = true;
    fault_reason(sf->fault, sizeof sf->fault, "flat (spread %.3g ue)", hi - lo);
  } else if ((double)at_hi >= o->clip_fraction * (double)n && at_hi >= 5) {
    sf->faulty = true;
    fault_reason(sf->fault, sizeof sf->fault, "clipped at %.6g ue", hi);
  } else if ((double)at_lo >= o->clip_fraction * (double)n && at_lo >= 5) {
    sf->faulty = true;
    fault_reason(sf->fault, sizeof sf->fault, "clipped at %.6g ue", lo);
  } else if (lo > o->max_abs_ue || hi < -o->max_abs_ue) {
    sf->faulty = true;
    fault_reason(sf->fault, sizeof sf->fault, "out of range: reads %.6g ue", 0.5 * (lo + hi));
  } else if (sig > NOISE_FREE_UE && (double)longest * Ts >= o->dropout_s) {
    /* a noisy channel holding one value exactly: the interrogator lost it (a
     * noise-free simulated channel holds its zero legitimately) */
    sf->faulty = true;
    fault_reason(sf->fault, sizeof sf->fault, "dropout: one value held for %.3g s", (double)longest * Ts);
  }
  return sf->faulty;
}

/* Stage 3: the record's channels copied channel-major into x->y, each named in f
 * and screened (channel_faulty). Returns how many are healthy. */
static size_t screen_channels(sw_extractor_t *x, const sw_record_t *r, sw_passage_features_t *f) {
  size_t n = r->n_samples, nch = x->n_strain, nrc = r->n_channels, n_ok = 0;
  double Ts = 1.0 / x->rate_hz;
  for (size_t c = 0; c < nch; c++) {
    sw_sensor_features_t *sf = &f->sensor[c];
    size_t rc = x->rec_ch[c];
    snprintf(sf->id, sizeof sf->id, "%s", r->channel[rc]);
    double *y = x->y + c * n;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < n; k++) {
      y[k] = r->ue[k * nrc + rc];
      lo = fmin(lo, y[k]);
      hi = fmax(hi, y[k]);
    }
    if (!channel_faulty(&x->opt, Ts, y, n, lo, hi, x->tmp, sf)) n_ok++;
  }
  return n_ok;
}

/* Stage 4: the healthy channels of f (n_ok of them) listed in *chs (the caller's to
 * free), *nh of them; SW_EDATA naming the faulty ones when too few are left. */
static sw_status_t healthy_channels(sw_ctx_t *ctx, const sw_feature_options_t *o,
                                    const sw_passage_features_t *f, size_t n_ok, size_t **chs, size_t *nh) {
  size_t nch = f->n_sensors;
  if (n_ok < 2 || (double)n_ok < o->min_sensor_fraction * (double)nch) {
    char list[512] = "";
    size_t len = 0;
    for (size_t c = 0; c < nch && len < sizeof list - 80; c++)
      if (f->sensor[c].faulty)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s %s", len ? "; " : "", f->sensor[c].id,
                                f->sensor[c].fault);
    return sw_fail(ctx, SW_EDATA, "only %zu of %zu sensors usable (at least %.0f %% needed): %s", n_ok, nch,
                   100 * o->min_sensor_fraction, list);
  }
  size_t *list = sw_calloc(ctx, nch, sizeof *list);
  if (!list) return SW_ENOMEM;
  size_t m = 0;
  for (size_t c = 0; c < nch; c++) {
    if (f->sensor[c].faulty) continue;
    list[m++] = c;
  }
  *chs = list;
  *nh = m;
  return SW_OK;
}

/* The energy is looked at in blocks of about ENERGY_BLOCK_S: a train's quasi-static
 * strain and the first mode are far slower, and the trend is then fitted on a
 * tenth of the samples or fewer. */
#define ENERGY_BLOCK_S 0.02

/* The strain of the healthy channels averaged over blocks of ENERGY_BLOCK_S (*bs
 * samples; *nd blocks, the last maybe shorter) less a trend of the given order
 * fitted over the blocks inside the ranges rg: channel q's in x->chp[q] (in x->lag). */
static sw_status_t block_trends(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                                unsigned order, const sw_index_range_t *rg, size_t nrg, size_t *bs_out,
                                size_t *nd_out) {
  size_t bs = (size_t)fmax(1.0, floor(ENERGY_BLOCK_S * x->rate_hz)), nd = (n + bs - 1) / bs;
  *bs_out = bs;
  *nd_out = nd;
  for (size_t q = 0; q < nh; q++) {
    const double *y = x->y + chs[q] * n;
    double *d = x->chp[q] = x->lag + q * nd;
    for (size_t b = 0; b < nd; b++) {
      size_t k0 = b * bs, k1 = k0 + bs < n ? k0 + bs : n;
      double sum = 0;
      for (size_t k = k0; k < k1; k++)
        sum += y[k];
      d[b] = sum / (double)(k1 - k0);
    }
  }
  /* the ranges in blocks: those whose samples are all in a range */
  sw_index_range_t rb[2];
  size_t nrb = 0;
  for (size_t g = 0; g < nrg && nrb < 2; g++) {
    size_t b0 = (rg[g].begin + bs - 1) / bs, b1 = rg[g].end / bs;
    if (rg[g].end == n) b1 = nd;
    if (b1 > b0) rb[nrb++] = (sw_index_range_t){b0, b1};
  }
  if (!nrb) return sw_fail(ctx, SW_EDATA, "no quiet record around the passage to fit the trend on");
  return sw_detrend_poly_channels(ctx, x->chp, nh, nd, order, rb, nrb, NULL);
}

/* The activity into x->stack: the root mean square over the healthy channels of
 * their strain less a trend (a polynomial of the given order fitted over the ranges
 * rg), low-passed at 5 Hz. It is sign-free: gauges in compression, on webs or
 * diagonals, or declared on the wrong fibre add to it like the others, where a mean
 * of signed strains would cancel. The strain is averaged over blocks of
 * ENERGY_BLOCK_S first (the noise's share then smaller), the activity held over each
 * block. x->lag and x->tmp are scratch. */
static sw_status_t energy_activity(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                                   unsigned order, const sw_index_range_t *rg, size_t nrg) {
  size_t bs, nd;
  sw_status_t st = block_trends(ctx, x, chs, nh, n, order, rg, nrg, &bs, &nd);
  if (st != SW_OK) return st;
  double *A = x->stack, *E = x->tmp;
  memset(E, 0, nd * sizeof *E);
  for (size_t q = 0; q < nh; q++) {
    const double *d = x->chp[q];
    for (size_t b = 0; b < nd; b++)
      E[b] += d[b] * d[b] / (double)nh;
  }
  for (size_t b = 0; b < nd; b++) {
    size_t k1 = (b + 1) * bs < n ? (b + 1) * bs : n;
    for (size_t k = b * bs; k < k1; k++)
      A[k] = E[b];
  }
  st = sw_filter_apply(ctx, x->act, A, n);
  for (size_t k = 0; k < n; k++)
    A[k] = sqrt(fmax(A[k], 0.0));
  return st;
}

/* The passage in R (the activity less its trend, n samples): around the peak, as
 * long as the activity stays above ACTIVITY_EDGE of it somewhere within the next
 * agap samples: [*ka, *kb]. Returns the peak. */
static double passage_around_peak(const double *R, size_t n, size_t agap, size_t *ka, size_t *kb) {
  size_t kmax = 0;
  for (size_t k = 0; k < n; k++)
    if (R[k] > R[kmax]) kmax = k;
  double amax = R[kmax];
  double thr = ACTIVITY_EDGE * amax;
  size_t a = kmax, b = kmax;
  for (size_t k = kmax; k-- > 0;) {
    if (R[k] > thr) a = k;
    if (a - k > agap) break;
  }
  for (size_t k = kmax; k < n; k++) {
    if (R[k] > thr) b = k;
    if (k - b > agap) break;
  }
  *ka = a;
  *kb = b;
  return amax;
}

/* The quiet ranges around the passage [ka, kb] (margin samples away from it): *nrg
 * of them into rg, and the order of the trend they support (a quadratic with quiet
 * record on both sides, else a constant). */
static unsigned quiet_ranges(size_t n, size_t ka, size_t kb, size_t margin, sw_index_range_t rg[2],
                             size_t *nrg) {
  *nrg = 0;
  if (ka > margin + 10) rg[(*nrg)++] = (sw_index_range_t){0, ka - margin};
  if (kb + margin + 10 < n) rg[(*nrg)++] = (sw_index_range_t){kb + margin, n};
  return *nrg == 2 ? 2 : 0;
}

/* The passage by the sign-free activity (its root mean square over the channels):
 * [*ka, *kb], its peak *amax over the quiet level and the noise *sA of the quiet
 * parts; fitted, the passage found and left out, fitted again on what is quiet. */
static sw_status_t passage_by_energy(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                                     size_t *ka, size_t *kb, double *amax, double *sA) {
  double Ts = 1.0 / x->rate_hz;
  const size_t agap = (size_t)(ACTIVITY_GAP_S / Ts), margin = (size_t)(ACTIVITY_MARGIN_S / Ts);
  double *R = x->pred; /* the activity less its quiet level */
  sw_status_t st = SW_OK;
  *ka = 0;
  *kb = n - 1;
  for (int it = 0; st == SW_OK && it < 4; it++) {
    sw_index_range_t rg[2];
    size_t nrg = 0;
    unsigned order = 0;
    if (it == 0) {
      /* at first a straight line through the record's first and last tenths, which a
       * triggered record has quiet: squared, what a trend fitted through the passage
       * leaves would count as activity */
      rg[nrg++] = (sw_index_range_t){0, n / 10 + 1};
      rg[nrg++] = (sw_index_range_t){n - n / 10 - 1, n};
      order = 1;
    } else {
      order = quiet_ranges(n, *ka, *kb, margin, rg, &nrg);
    }
    if (!nrg) break;
    st = energy_activity(ctx, x, chs, nh, n, order, rg, nrg);
    if (st != SW_OK) break;
    /* the quiet level: the activity's median over the quiet ranges */
    size_t nq = 0;
    for (size_t g = 0; g < nrg; g++)
      for (size_t k = rg[g].begin; k < rg[g].end; k++)
        x->tmp[nq++] = x->stack[k];
    double level = feat_select_kth(x->tmp, nq, nq / 2);
    for (size_t k = 0; k < n; k++)
      R[k] = x->stack[k] - level;
    size_t a0 = *ka, b0 = *kb;
    *amax = passage_around_peak(R, n, agap, ka, kb);
    /* the same passage again: the next look would fit the same quiet ranges */
    if (it > 0 && *ka == a0 && *kb == b0) break;
  }
  if (st != SW_OK) return st;
  /* noise of the activity from the quiet parts (robust) */
  size_t nq = 0;
  for (size_t k = 0; k < n; k++)
    if (k + margin < *ka || k > *kb + margin) x->tmp[nq++] = fabs(R[k]);
  *sA = nq > 10 ? 1.4826 * feat_select_kth(x->tmp, nq, nq / 2) : NAN;
  return SW_OK;
}

/* Each healthy channel's sign under load (x->sign) is the one its declared fibre
 * implies (tension below the neutral axis, +1). A channel whose larger excursion over
 * the passage [ka, kb] (in blocks, trend removed on the quiet record around it) clearly has the
 * other sign (SIGN_CLEAR times the other excursion and SIGN_MIN_SNR times its noise)
 * is marked in f and turned round in x->y. */
#define SIGN_CLEAR 2.0
#define SIGN_MIN_SNR 8.0
static sw_status_t measure_signs(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                 const size_t *chs, size_t nh, size_t n, size_t ka, size_t kb,
                                 sw_passage_features_t *f) {
  const size_t margin = (size_t)(ACTIVITY_MARGIN_S * x->rate_hz);
  sw_index_range_t rg[2];
  size_t nrg;
  unsigned order = quiet_ranges(n, ka, kb, margin, rg, &nrg);
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    x->sign[c] = feat_kink_sign(sp, sp->sensors[x->ch_sensor[c]]);
    f->sensor[c].sign_disagrees = false;
  }
  if (!nrg) return SW_OK;
  /* the excursions of the strain in blocks of ENERGY_BLOCK_S (a low-pass), against
   * the noise left in the blocks before the passage */
  size_t bs, nd;
  sw_status_t st = block_trends(ctx, x, chs, nh, n, order, rg, nrg, &bs, &nd);
  if (st != SW_OK) return st;
  size_t ba = ka / bs, bb = kb / bs;
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    double declared = x->sign[c], *d = x->chp[q];
    double sig = assess_noise_sigma(d, ba > 16 ? ba : nd, x->stack);
    double hi = 0, lo = 0;
    for (size_t b = ba; b <= bb && b < nd; b++) {
      hi = fmax(hi, d[b]);
      lo = fmin(lo, d[b]);
    }
    double big = fmax(hi, -lo), small = fmin(hi, -lo);
    if (!(big > SIGN_CLEAR * small) || !(big > SIGN_MIN_SNR * sig)) continue;
    double measured = hi > -lo ? 1.0 : -1.0;
    if (measured == declared) continue;
    /* read the other way round: marked, and turned to what the fibre implies, so
     * the train's signature, the kinks and the comparison with the baseline see the
     * gauge as declared (its peak is then the declared sign's; the reading was its
     * negative) */
    f->sensor[c].sign_disagrees = true;
    double *y = x->y + c * n;
    for (size_t k = 0; k < n; k++)
      y[k] = -y[k];
  }
  return SW_OK;
}

/* The signed activity into x->stack: the mean strain of the healthy channels, each
 * with its sign under load (x->sign), low-passed at 5 Hz. */
static sw_status_t signed_activity(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n) {
  double *A = x->stack;
  memset(A, 0, n * sizeof *A);
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    const double *y = x->y + c * n;
    for (size_t k = 0; k < n; k++)
      A[k] += x->sign[c] * y[k] / (double)nh;
  }
  return sw_filter_apply(ctx, x->act, A, n);
}

/* Stage 5: the passage [*ka_out, *kb_out]. A train is detected from the sign-free
 * activity (passage_by_energy): SW_EDATA when none stands out of its noise or the
 * train is on the span at the record's start or end. Each channel's sign under load
 * is then measured (measure_signs), and the passage's edges are taken from the
 * signed activity less a quadratic trend (offset and thermal drift) fitted
 * robustly: fitted, the passage found and left out, fitted again on what is quiet. */
static sw_status_t find_passage(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                const size_t *chs, size_t nh, size_t n, sw_passage_features_t *f,
                                size_t *ka_out, size_t *kb_out) {
  const sw_feature_options_t *o = &x->opt;
  double Ts = 1.0 / x->rate_hz;
  size_t ka = 0, kb = n - 1;
  double amax = 0, sA = NAN;
  sw_status_t st = passage_by_energy(ctx, x, chs, nh, n, &ka, &kb, &amax, &sA);
  if (st != SW_OK) return st;
  if (!(amax > o->detect_snr * sA) || amax <= 0)
    return sw_fail(
        ctx, SW_EDATA,
        "no train in the record: the strain never rises above the quiet level (peak %.3g ue rms over "
        "the gauges, noise %.3g ue)",
        amax, sA);
  if ((double)ka * Ts < o->edge_s || (double)(n - 1 - kb) * Ts < o->edge_s)
    return (double)ka * Ts < o->edge_s
               ? sw_fail(ctx, SW_EDATA,
                         "record shorter than one passage: the train is on the span at the start of "
                         "the record")
               : sw_fail(
                     ctx, SW_EDATA,
                     "record shorter than one passage: the train is on the span at the end of the record");
  st = measure_signs(ctx, x, sp, chs, nh, n, ka, kb, f);
  if (st == SW_OK) st = signed_activity(ctx, x, chs, nh, n);
  const double *A = x->stack;
  const size_t agap = (size_t)(ACTIVITY_GAP_S / Ts), margin = (size_t)(ACTIVITY_MARGIN_S / Ts);
  double *R = x->pred; /* A less its trend */
  size_t ea = ka, eb = kb;
  for (int it = 0; st == SW_OK && it < 4; it++) {
    sw_index_range_t rg[2];
    size_t nrg = 0;
    if (it == 0) {
      rg[nrg++] = (sw_index_range_t){0, n};
    } else {
      if (ka > margin + 10) rg[nrg++] = (sw_index_range_t){0, ka - margin};
      if (kb + margin + 10 < n) rg[nrg++] = (sw_index_range_t){kb + margin, n};
    }
    memcpy(R, A, n * sizeof *R);
    double coef[SW_DETREND_MAX_ORDER + 1];
    if (nrg) st = sw_detrend_poly(ctx, R, n, nrg == 2 || it == 0 ? 2 : 0, rg, nrg, coef);
    if (st != SW_OK) break;
    passage_around_peak(R, n, agap, &ka, &kb);
  }
  if (st != SW_OK) return st;
  /* the signed edges stay where the energy put the train: a record too short for them
   * keeps the energy's */
  if ((double)ka * Ts < o->edge_s || (double)(n - 1 - kb) * Ts < o->edge_s || kb <= ka) {
    ka = ea;
    kb = eb;
  }
  *ka_out = ka;
  *kb_out = kb;
  return SW_OK;
}

/* The quiet ranges the trend is fitted on (remove_trend): up to TREND_FIT_S before
 * the passage [ka, kb] (ending 1 s before it) and after its free vibration has died
 * out (from 4 s after it); *nr of them into rg (the one before first when there is
 * one), the order of the trend they support returned. */
static unsigned trend_ranges(const sw_extractor_t *x, size_t n, size_t ka, size_t kb, sw_index_range_t rg[2],
                             size_t *nr) {
  double Ts = 1.0 / x->rate_hz;
  size_t q0 = ka > (size_t)(1.0 / Ts) ? ka - (size_t)(1.0 / Ts) : ka / 2;
  size_t q1 = kb + (size_t)(4.0 / Ts);
  *nr = 0;
  /* a quadratic needs no more than TREND_FIT_S of quiet record on either side */
  size_t tfit = (size_t)(TREND_FIT_S / Ts);
  if (q0 >= 10) rg[(*nr)++] = (sw_index_range_t){q0 > tfit ? q0 - tfit : 0, q0};
  if (q1 + 10 < n) rg[(*nr)++] = (sw_index_range_t){q1, q1 + tfit < n ? q1 + tfit : n};
  return *nr == 2 && (double)q0 * Ts > 2 && (double)(n - q1) * Ts > 2 ? 2 : 0;
}

/* Stage 6: the trend (offset and thermal drift) of the healthy channels in x->y, a
 * quadratic fitted on the quiet parts before the passage [ka, kb] and after its free
 * vibration has died out, subtracted everywhere. Each healthy gauge's zero level
 * (offset_ue: the mean of the quiet part before the passage, else after it, as read)
 * and its noise (noise_ue: the rms of that part less the trend) go into f on the way:
 * two passes over every NOISE_STRIDE-th sample of at most TREND_FIT_S of record a
 * gauge, for the gauges' health (issue 24, assess/health.c). */
static sw_status_t remove_trend(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                                size_t ka, size_t kb, sw_passage_features_t *f) {
  sw_index_range_t ranges[2];
  size_t nr = 0;
  unsigned order = trend_ranges(x, n, ka, kb, ranges, &nr);
  if (!nr) return SW_OK;
  /* the quiet part the levels are read from: the one before the train when there is
   * one (the free vibration after it may not have died out entirely) */
  sw_index_range_t qr = ranges[0];
  /* every NOISE_STRIDE-th sample: hundreds give the level and the rms within a few per
   * cent, and the median over a period's passages within one */
  size_t m = (qr.end - qr.begin + NOISE_STRIDE - 1) / NOISE_STRIDE;
  double inv_m = 1.0 / (double)m;
  for (size_t q = 0; q < nh; q++) {
    x->chp[q] = x->y + chs[q] * n;
    double sum = 0;
    for (size_t k = qr.begin; k < qr.end; k += NOISE_STRIDE)
      sum += x->chp[q][k];
    f->sensor[chs[q]].offset_ue = sum * inv_m;
  }
  sw_status_t st = sw_detrend_poly_channels(ctx, x->chp, nh, n, order, ranges, nr, NULL);
  for (size_t q = 0; st == SW_OK && q < nh; q++) {
    double ss = 0;
    for (size_t k = qr.begin; k < qr.end; k += NOISE_STRIDE)
      ss += x->chp[q][k] * x->chp[q][k];
    f->sensor[chs[q]].noise_ue = sqrt(ss * inv_m);
  }
  return st;
}

/* Stage 7: the quasi-static strain of the healthy channels into x->yl: x->y
 * low-passed over the passage [ka, kb] and a few seconds around it, 0 elsewhere. */
static sw_status_t quasi_static_strain(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh,
                                       size_t n, size_t ka, size_t kb) {
  double Ts = 1.0 / x->rate_hz;
  size_t lp0 = ka > (size_t)(LP_BEFORE_S / Ts) ? ka - (size_t)(LP_BEFORE_S / Ts) : 0;
  size_t lp1 = kb + (size_t)(LP_AFTER_S / Ts) < n ? kb + (size_t)(LP_AFTER_S / Ts) : n;
  sw_status_t st = SW_OK;
  for (size_t q = 0; st == SW_OK && q < nh; q++) {
    size_t c = chs[q];
    double *yl = x->yl + c * n;
    memset(yl, 0, n * sizeof *yl);
    memcpy(yl + lp0, x->y + c * n + lp0, (lp1 - lp0) * sizeof *yl);
    st = sw_filter_apply(ctx, x->lp, yl + lp0, lp1 - lp0);
  }
  return st;
}

/* (Stage 8, the train by its signature, is feat_template_search.) */

/* x->u: the travel distance of each of the nch channels' sensors from the entry
 * bearing for the direction dir (+1 up, -1 down). */
void feat_travel_distances(sw_extractor_t *x, const sw_span_model_t *sp, size_t nch, int dir) {
  double L = sp->span_m;
  for (size_t q = 0; q < nch; q++) {
    double xs = sp->sensors[x->ch_sensor[q]]->x_m;
    x->u[q] = dir > 0 ? xs : L - xs;
  }
}

/* Stage 11, a train recognised by its signature: its axles at the fitted speed v and
 * entry time, its name and match in f; *bp its pattern. Returns the number of axles,
 * their times at the entry bearing in peak_t. */
static size_t axles_from_signature(const sw_extractor_t *x, const tresult_t *tr, double v,
                                   sw_passage_features_t *f, double *peak_t, const pattern_t **bp) {
  const pattern_t *p = &x->pat[tr->pattern];
  size_t np = p->n;
  for (size_t a = 0; a < np; a++) {
    peak_t[a] = tr->t0 + p->axle_m[a] / v;
    f->axle_m[a] = p->axle_m[a];
    f->axle_bogie[a] = p->bogie[a];
    f->axle_vehicle[a] = p->vehicle[a];
  }
  f->n_axles = (unsigned)np;
  f->n_vehicles = p->n_vehicles;
  snprintf(f->train, sizeof f->train, "%s", p->name);
  f->train_match = tr->resid;
  *bp = p;
  return np;
}

/* Stage 12: whether the train disagrees with the declared one, and the passage's
 * stages in f: the first axle enters at peak_t[0], the last leaves (axles[np − 1] +
 * L)/v later. Without axles (np = 0: neither a known train's signature nor the axle
 * kinks) the passage is kept for what needs no speed (peaks, the free vibration):
 * no speed (*v NAN), its stages from the activity [ka, kb]. Returns the axle
 * positions used from here on: the recognised pattern bp's, else the axles found. */
static const double *passage_stages(sw_passage_features_t *f, const pattern_t *bp, size_t np, size_t ka,
                                    size_t kb, double Ts, double L, double *v, double *peak_t) {
  f->train_disagrees = f->declared_train[0] && strcmp(f->declared_train, f->train) != 0;
  if (np == 0) {
    *v = NAN;
    f->speed_mps = NAN;
    f->n_axles = 0;
    f->t_enter_s = (double)ka * Ts;
    f->t_leave_s = (double)kb * Ts;
    peak_t[0] = f->t_enter_s;
  }
  const double *axles = bp && strcmp(f->train, bp->name) == 0 ? bp->axle_m : f->axle_m;
  double t0 = peak_t[0];
  f->t_enter_s = t0;
  if (np) f->t_leave_s = t0 + (axles[np - 1] + L) / *v;
  return axles;
}

/* Stage 13: per healthy channel its peak quasi-static strain and strain area over
 * samples [f0, f1), and its profile (the strain with the first axle at each
 * reference position; the first axle entering at t0, speed v). Without axles (np =
 * 0) no area and no profile. */
static void strain_features(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                            size_t n, size_t f0, size_t f1, size_t np, double v, double t0,
                            sw_passage_features_t *f) {
  const sw_feature_options_t *o = &x->opt;
  double Ts = 1.0 / x->rate_hz, L = sp->span_m;
  size_t nch = f->n_sensors;
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    const double *yl = x->yl + c * n;
    /* the extreme under load: the largest tension, or the largest compression of a
     * gauge in compression (x->sign) */
    double pk = -INFINITY;
    for (size_t k = f0; k < f1; k++)
      pk = fmax(pk, x->sign[c] * yl[k]);
    pk *= x->sign[c];
    f->sensor[c].peak_ue = pk;
    /* the strain area over the passage (enter − 0.2 s to leave + 0.2 s) */
    double area = 0;
    for (size_t k = f0; k < f1; k++)
      area += yl[k];
    f->sensor[c].area_ue_s = np && f1 > f0 ? area * Ts : NAN;
    for (size_t p = 0; p < o->n_ref; p++) {
      double kref = (t0 + o->ref_pos[p] * L / v) / Ts;
      f->profile_ue[p * nch + c] = np ? feat_at(yl, n, kref) : NAN;
    }
  }
}

/* Stage 13: NAN peaks, areas and profiles for the faulty channels. */
static void blank_faulty_channels(sw_passage_features_t *f) {
  size_t nch = f->n_sensors;
  for (size_t c = 0; c < nch; c++)
    if (f->sensor[c].faulty) {
      f->sensor[c].peak_ue = NAN;
      f->sensor[c].area_ue_s = NAN;
      for (size_t p = 0; p < f->n_ref; p++)
        f->profile_ue[p * nch + c] = NAN;
    }
}

/* The static strain (µε) at the sensor of influence line G of a newton on each of the
 * np axles (positions axles behind the first) at time tt, the first axle entering at
 * t0 at speed v in the direction dir. */
static double axles_unit_strain(const span_infl_t *in, const double *G, const double *axles, size_t np,
                                double v, double tt, double t0, int dir, double L) {
  double E = 0;
  for (size_t a = 0; a < np; a++) {
    double uu = v * (tt - t0) - axles[a];
    double xx = dir > 0 ? uu : L - uu;
    double g = (xx - in->x0) / INFL_STEP_M;
    if (g < 0 || g > (double)(in->n_grid - 1)) continue;
    E += feat_at(G, in->n_grid, g);
  }
  E *= 1e6; /* microstrain per newton */
  return E;
}

/* Stage 13, axles from the kinks: the gross-load index, the mean axle load (kN) that
 * best explains the quasi-static strain over samples [f0, f1) with the model's
 * influence lines, λ = Σ y·E / Σ E²; NAN if nothing explains it. */
static double kink_load_index(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t f0, size_t f1, const double *axles, size_t np,
                              double v, double t0, int dir) {
  double Ts = 1.0 / x->rate_hz, L = sp->span_m;
  const span_infl_t *in = &x->infl[sp->number - 1];
  double sye = 0, see = 0;
  for (size_t q = 0; q < nh; q++) {
    size_t c = chs[q];
    size_t j = (size_t)x->ch_sensor[c];
    const double *G = in->G + j * in->n_grid;
    const double *yl = x->yl + c * n;
    for (size_t k = f0; k < f1; k++) {
      double tt = (double)k * Ts;
      double E = axles_unit_strain(in, G, axles, np, v, tt, t0, dir, L);
      sye += yl[k] * E;
      see += E * E;
    }
  }
  return see > 0 ? sye / see / 1e3 : NAN;
}

/* Stage 13, a train recognised by its signature: the gross-load index from the fitted
 * multiple lambda of its nominal loads (bp), as a mean axle load (kN). */
static double signature_load_index(const pattern_t *bp, double lambda) {
  double P = 0;
  for (size_t a = 0; a < bp->n; a++)
    P += bp->load_N[a] / (double)bp->n;
  return lambda * P / 1e3;
}

/* Stage 14: the free vibration after the train leaves (f->t_leave_s): the first mode
 * fitted to every healthy channel at once — f1, damping, the mode shape, its SNR and
 * whether it is too weak to trust. */
static void free_vibration(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                           size_t n, sw_passage_features_t *f) {
  const sw_feature_options_t *o = &x->opt;
  double Ts = 1.0 / x->rate_hz;
  size_t nch = f->n_sensors;
  size_t k0 = (size_t)ceil((f->t_leave_s + o->free_skip_s) / Ts), nf = (size_t)(o->free_s / Ts);
  if (k0 + nf > n) nf = k0 < n ? n - k0 : 0;
  f->f1_hz = f->damping_ratio = NAN;
  f->free_snr_db = -INFINITY;
  f->free_weak = true;
  for (size_t c = 0; c < nch; c++)
    f->sensor[c].mode_amp = f->sensor[c].mode_phase_rad = NAN;
  if (!((double)nf * Ts >= 1.0)) return;
  /* the view strides over the channel-major buffer; when some channels are
   * faulty the healthy ones are packed side by side first */
  sw_signal_view_t view = {x->y + k0, nf, nh, 1, n, x->rate_hz};
  if (nh != nch) {
    for (size_t q = 0; q < nh; q++)
      memcpy(x->kink + q * nf, x->y + chs[q] * n + k0, nf * sizeof(double));
    view = (sw_signal_view_t){x->kink, nf, nh, 1, nf, x->rate_hz};
  }
  double f1m = sp->freq_hz[0];
  sw_dsfit_result_t res;
  sw_ctx_t fctx;
  sw_ctx_init(&fctx);
  if (sw_dsfit_run(&fctx, x->fit, &view, 0.6 * f1m, 1.6 * f1m, &res) != SW_OK) return;
  f->f1_hz = res.freq_hz;
  f->damping_ratio = res.zeta;
  double a2 = 0;
  for (size_t q = 0; q < nh; q++) {
    f->sensor[chs[q]].mode_amp = res.amplitude[q];
    f->sensor[chs[q]].mode_phase_rad = res.phase_rad[q];
    a2 += res.amplitude[q] * res.amplitude[q];
  }
  double snr = res.rms_residual > 0 ? sqrt(a2) / res.rms_residual : INFINITY;
  f->free_snr_db = 20 * log10(snr);
  f->free_weak = !(snr >= o->free_min_snr) || res.freq_at_bound || res.zeta_at_bound;
}

/* Stage 15: the channels of other kinds than strain (displacement, temperature,
 * acceleration) over the passage [f0, f1) of the record r: the median of the quiet
 * record before it (up to k_quiet), the mean over the passage and the largest
 * departure from that median. Trend not removed: a temperature is a level. */
static void aux_features(const sw_extractor_t *x, const sw_record_t *r, size_t f0, size_t f1, size_t k_quiet,
                         sw_passage_features_t *f) {
  size_t n = r->n_samples, nrc = r->n_channels, a = 0;
  for (size_t rc = 0; rc < nrc && a < f->n_aux; rc++) {
    if (r->kind[rc] == SW_KIND_STRAIN) continue;
    sw_aux_features_t *ax = &f->aux[a++];
    size_t nq = 0;
    for (size_t k = 0; k < k_quiet && k < n; k++)
      x->tmp[nq++] = r->ue[k * nrc + rc];
    ax->quiet_median = nq ? feat_select_kth(x->tmp, nq, nq / 2) : NAN;
    double sum = 0, dev = 0;
    size_t m = 0;
    for (size_t k = f0; k < f1 && k < n; k++, m++) {
      double v = r->ue[k * nrc + rc];
      sum += v;
      if (nq && fabs(v - ax->quiet_median) > fabs(dev)) dev = v - ax->quiet_median;
    }
    ax->mean = m ? sum / (double)m : NAN;
    ax->peak = nq && m ? ax->quiet_median + dev : NAN;
  }
}

/* Stage 16: the girder's temperature of the passage: the record header's
 * temperature_c when it has one, else the median over its temperature channels of
 * each one's level (the quiet part's median, or the passage mean without a quiet
 * part); NAN and no source without either. */
static void passage_temperature(sw_extractor_t *x, const sw_record_t *r, sw_passage_features_t *f) {
  f->temperature_c = NAN;
  f->temperature_source[0] = '\0';
  if (isfinite(r->temperature_c)) {
    f->temperature_c = r->temperature_c;
    snprintf(f->temperature_source, sizeof f->temperature_source, "header");
    return;
  }
  size_t m = 0;
  for (size_t a = 0; a < f->n_aux; a++) {
    const sw_aux_features_t *ax = &f->aux[a];
    double level = isfinite(ax->quiet_median) ? ax->quiet_median : ax->mean;
    if (ax->kind == SW_KIND_TEMPERATURE && isfinite(level)) x->tmp[m++] = level;
  }
  if (!m) return;
  f->temperature_c = sw_median_sort(x->tmp, m);
  snprintf(f->temperature_source, sizeof f->temperature_source, "channels");
}

/* A measured train's load index: the mean of its weighed axle loads in kN. */
static double mean_axle_load_kN(const sw_passage_features_t *f) {
  double P = 0;
  for (size_t a = 0; a < f->n_axles; a++)
    P += f->axle_load_N[a] / (double)f->n_axles;
  return f->n_axles ? P / 1e3 : NAN;
}

/* A measured train's axles by deconvolution (bridge weigh-in-motion after Moses,
 * with the axle positions free): with the speed v known, the quasi-static strain of
 * the healthy channels is y_s(t) = Σ_j q_j G_s(v (t − τ_j)) for loads q_j ≥ 0 at
 * passage times τ_j on a grid every DECONV_STEP_M of travel. The loads by
 * non-negative least squares over every healthy channel at once: the normal
 * equations are Toeplitz in j (one autocorrelation of the low-passed influence
 * lines, summed over the channels) and banded (loads farther apart than the girder
 * do not meet). The girder's first-mode vibration is in the strain but no load's:
 * the influence lines are taken less their part in the strain shapes of the modes
 * under the low-pass at every instant (then so is the strain, in their
 * correlation). The axles are the clusters of the non-zero loads, refined off the
 * grid. On the preset (32 gauges, 0.5 µε noise, a 32 m span) this found every axle
 * of two- and three-car railcars at 10-40 m/s (four seeds each) where the kinks and
 * the layout fit found 1-5 of 8 and 1-8 of 12, and all 62 of a freight train where
 * they found 12-15: a kink of a 15 t axle is 0.3 µε/m, its stack over the gauges
 * under the noise, while the least squares weighs all of each axle's strain at
 * every gauge. */
#define DECONV_STEP_M 0.2
/* the influence lines padded by the low-pass's reach either side (s) */
#define DECONV_PAD_S 0.1
#define DECONV_MAX_ACTIVE (3 * SW_MAX_AXLES)
/* grid loads that would take less than DECONV_TOL of the best one's share off the
 * squared residual do not enter; at most DECONV_ROUNDS growths of the active set */
#define DECONV_TOL 1e-10
#define DECONV_ROUNDS 12
/* the typical axle load: the median of the clusters above DECONV_STRONG of the
 * largest */
#define DECONV_STRONG 0.25
/* the refinement: each axle moved within ±DECONV_MOVE_M, scanned every
 * DECONV_SCAN_M and then every DECONV_FINE_M about the best, at most DECONV_SWEEPS
 * sweeps */
#define DECONV_MOVE_M 0.6
#define DECONV_SCAN_M 0.1
#define DECONV_FINE_M 0.02
#define DECONV_SWEEPS 10
/* two neighbours within a bogie carrying less than this many typical loads between
 * them are one axle (deconv_merge_split) */
#define DECONV_PAIR_LOAD 1.4
/* an axle carrying this many typical loads or more is tried as two, and split when
 * the two take DECONV_SPLIT_Z times the noise more off the residual
 * (deconv_split_heavy) */
#define DECONV_SPLIT_LOAD 1.4
#define DECONV_SPLIT_Z 10.0
/* two neighbours within a bogie carrying less than this many typical loads between
 * them (DECONV_PAIR_LOAD or more) are tried as one (deconv_merge_light) */
#define DECONV_TRY_LOAD 1.6

typedef struct deconv {
  size_t s;        /* samples per grid step */
  double h;        /* the grid step (m of travel) */
  size_t nd;       /* the kernel's length: the girder and a pad either side */
  double p0;       /* the travel past the entry bearing of the kernel's first value */
  long kb;         /* the sample of grid load 0 at kernel index 0 */
  size_t J;        /* grid loads */
  double *R;       /* nd: the kernels' autocorrelation, summed over the channels */
  double *b;       /* J: the kernels' correlation with the strain */
  sw_filter_t *lp; /* the low-pass of the strain and the kernels (deconv_band) */
  const double *Y; /* the strain so low-passed, channel-major */
  double lp_hz;    /* its corner */
  bool cubic;      /* loads between grid places: cubic, else linear (deconv_weights) */
  bool dyn;        /* the modes under the low-pass in the kernels, not projected out */
} deconv_t;

/* The projection off the strain shapes (at the channels chs; Psi: room nh ·
 * PROJ_MAX_M) of the modes under dc's low-pass, which the deconvolution takes out of
 * its kernels and of the strain (the girder's vibration is no axle's). False when
 * there are none, or too few channels to tell them from the axles, or the kernels
 * hold the modes' response (dc->dyn). */
static bool deconv_modes(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                         const deconv_t *dc, double *Psi, modal_proj_t *mp) {
  double lp_hz = dc->lp_hz;
  if (dc->dyn) return false;
  size_t nm = 0;
  while (nm < sp->n_modes && nm < PROJ_MAX_M && sp->freq_hz[nm] < lp_hz)
    nm++;
  if (!nm || nh < 2 * nm + 2) return false;
  for (size_t q = 0; q < nh; q++)
    for (size_t r = 0; r < nm; r++)
      Psi[q * nm + r] = sp->mode_strain[(size_t)x->ch_sensor[chs[q]] * sp->n_modes + r];
  return feat_modal_proj_init(mp, Psi, nh, nm);
}

/* G_j at local x of a wheel on the rail: the rail spreads a wheel's load over ±d at
 * the girder's ends [g0, g1], which take the share min(1, (x − g0 + d) / 2d) ·
 * min(1, (g1 + d − x) / 2d) of it at their nearest point (as the simulator's
 * locate_axles does, d = π / 2β of the rail on its fasteners: 1.3 m). On the 16 m span
 * of tests/test_unknown_train.c without noise the lines without it put the speed
 * +0.25 to +0.34 % off at 80 m/s and the freight train's wheelbases 0.02 m short. */
static double deconv_line_at(const span_infl_t *in, size_t j, double xx, double d) {
  double g0 = in->x0, g1 = in->x0 + (double)(in->n_grid - 1) * INFL_STEP_M;
  if (!(d > 0)) return feat_infl_at(in, j, xx);
  double f = fmin(1.0, (xx - g0 + d) / (2 * d)) * fmin(1.0, (g1 + d - xx) / (2 * d));
  return f > 0 ? f * feat_infl_at(in, j, fmin(fmax(xx, g0), g1)) : 0;
}

/* Mode m's deflection (per unit modal coordinate, M-orthonormal) at x on span sp. */
static double mode_at(const sw_span_model_t *sp, size_t m, double xx) {
  double N[4];
  size_t e = sw_span_shape(sp, xx, N, NULL, NULL);
  const int *d = sp->dof + 2 * e;
  double w = 0;
  for (int k = 0; k < 4; k++)
    if (d[k] >= 0) w += N[k] * sp->phi[m * sp->n_dof + (size_t)d[k]];
  return w;
}

/* The dynamic part of mode m's response to a wheel of 1 N on the rail (its share on
 * the girder as deconv_line_at's) moving at v in the direction dir from travel p0
 * (before the girder, at rest): the modal coordinate less its static part, every
 * Ts, nu values into u. Newmark's average acceleration in DECONV_DYN_SUB steps a
 * sample (at 250 Hz a 10 Hz mode's period would lengthen by 0.5 % in one: 20° over
 * the second of free vibration the kernels hold). */
#define DECONV_DYN_SUB 8
static void mode_unit_dynamic(const span_infl_t *in, double d_sp, const sw_span_model_t *sp, size_t m,
                              double v, int dir, double p0, double Ts, size_t nu, double *u) {
  double w = sp->omega_rad_s[m], c = 2 * sp->damping_ratio * w, k = w * w, L = sp->span_m;
  double h = Ts / DECONV_DYN_SUB, keff = k + 2 * c / h + 4 / (h * h);
  double g0 = in->x0, g1 = in->x0 + (double)(in->n_grid - 1) * INFL_STEP_M;
  double q = 0, qd = 0, qdd = 0;
  for (size_t i = 0; i < nu * DECONV_DYN_SUB; i++) {
    double p = p0 + v * h * (double)i, xx = dir > 0 ? p : L - p;
    double f = d_sp > 0 ? fmin(1.0, (xx - g0 + d_sp) / (2 * d_sp)) * fmin(1.0, (g1 + d_sp - xx) / (2 * d_sp))
                        : (xx >= g0 && xx <= g1);
    double F = f > 0 ? f * mode_at(sp, m, fmin(fmax(xx, g0), g1)) : 0;
    double pe = F + (4 / (h * h) * q + 4 / h * qd + qdd) + c * (2 / h * q + qd);
    double q1 = pe / keff, qd1 = 2 / h * (q1 - q) - qd;
    qdd = 4 / (h * h) * (q1 - q) - 4 / h * qd - qdd;
    q = q1, qd = qd1;
    if (i % DECONV_DYN_SUB == 0) u[i / DECONV_DYN_SUB] = q - F / k;
  }
}

/* The kernels (nh × nd, into c) of the channels chs at speed v in the direction dir:
 * the influence lines of a wheel on the rail (µε per kN, deconv_line_at) at travel
 * p0 + d·h, low-passed as the strain (dc->lp, sampled every v·Ts into line: room
 * (nd − 1)·s + 1 and nh·PROJ_MAX_M, (PROJ_MAX_M + 1) times that with dc->dyn), less
 * their part in the strain shapes of the modes under the low-pass; with dc->dyn
 * instead those modes' own response to the moving wheel added (ψ_m times
 * mode_unit_dynamic, ψ_m the mode's strain at the channel), the girder's vibration
 * explained rather than taken out. */
static sw_status_t deconv_kernels(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                  const size_t *chs, size_t nh, int dir, double v, const deconv_t *dc,
                                  double *c, double *line) {
  const span_infl_t *in = &x->infl[sp->number - 1];
  double step = v / x->rate_hz, L = sp->span_m;
  size_t nl = (dc->nd - 1) * dc->s + 1, nm = 0;
  double *dyn = line + nl; /* the modes' dynamic parts, nm × nl */
  while (dc->dyn && nm < sp->n_modes && nm < PROJ_MAX_M && sp->freq_hz[nm] < dc->lp_hz)
    nm++;
  for (size_t m = 0; m < nm; m++)
    mode_unit_dynamic(in, x->spread_m, sp, m, v, dir, dc->p0, 1.0 / x->rate_hz, nl, dyn + m * nl);
  for (size_t q = 0; q < nh; q++) {
    size_t j = (size_t)x->ch_sensor[chs[q]];
    const double *psi = sp->mode_strain + j * sp->n_modes;
    for (size_t i = 0; i < nl; i++) {
      double p = dc->p0 + (double)i * step, e = deconv_line_at(in, j, dir > 0 ? p : L - p, x->spread_m);
      for (size_t m = 0; m < nm; m++)
        e += psi[m] * dyn[m * nl + i];
      line[i] = e * 1e9;
    }
    sw_status_t st = sw_filter_apply(ctx, dc->lp, line, nl);
    if (st != SW_OK) return st;
    for (size_t d = 0; d < dc->nd; d++)
      c[q * dc->nd + d] = line[d * dc->s];
  }
  modal_proj_t mp;
  if (deconv_modes(x, sp, chs, nh, dc, line, &mp))
    for (size_t d = 0; d < dc->nd; d++)
      feat_modal_proj_apply(&mp, c + d, dc->nd);
  return SW_OK;
}

/* dc's autocorrelation R and correlation b of the kernels c with the quasi-static
 * strain dc->Y of the channels chs over samples [w0, w1) (0 outside), sampled on the
 * grid into yd (room J + nd). */
static void deconv_normal(const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, const double *c,
                          deconv_t *dc, double *yd) {
  size_t nd = dc->nd, ny = dc->J + nd;
  memset(dc->R, 0, nd * sizeof *dc->R);
  memset(dc->b, 0, dc->J * sizeof *dc->b);
  for (size_t q = 0; q < nh; q++) {
    const double *cq = c + q * nd, *y = dc->Y + chs[q] * n;
    for (size_t l = 0; l < nd; l++)
      dc->R[l] += feat_dot4(cq, cq + l, nd - l);
    /* grid load j meets sample kb + (j + d)·s at kernel value d */
    for (size_t i = 0; i < ny; i++) {
      long k = dc->kb + (long)(i * dc->s);
      yd[i] = k >= (long)w0 && k < (long)w1 ? y[k] : 0;
    }
    for (size_t j = 0; j < dc->J; j++)
      dc->b[j] += feat_dot4(cq, yd + j, nd);
  }
}

/* Q_ij of the grid loads i and j. */
static double deconv_q(const deconv_t *dc, size_t i, size_t j) {
  size_t l = i > j ? i - j : j - i;
  return l < dc->nd ? dc->R[l] : 0;
}

/* Whether the grid load j is a candidate to enter the active set: not in it (in), w_j
 * positive, a largest within r grid loads either side and worth at least tol
 * (w_j² / Q_jj: what it alone would take off the squared residual). */
static bool deconv_candidate(const deconv_t *dc, const double *w, const bool *in, size_t j, size_t r,
                             double tol) {
  if (in[j] || !(w[j] > 0) || w[j] * w[j] / dc->R[0] < tol) return false;
  size_t a = j > r ? j - r : 0, e = j + r < dc->J ? j + r + 1 : dc->J;
  for (size_t k = a; k < e; k++)
    if (w[k] > w[j] || (w[k] == w[j] && k < j)) return false;
  return true;
}

/* The band of the normal equations at the active grid loads act (na, ascending): the
 * most loads apart (in act) that a kernel's length still joins. */
static size_t deconv_band_width(const deconv_t *dc, const size_t *act, size_t na) {
  size_t kd = 0;
  for (size_t a = 0; a < na; a++)
    for (size_t e = a + 1; e < na && act[e] - act[a] < dc->nd; e++)
      if (e - a > kd) kd = e - a;
  return kd;
}

/* The least-squares loads z of the active grid loads act (na) from the normal
 * equations Q z = b, Q banded (kd, at least deconv_band_width), by its Cholesky
 * factor L in LAPACK's lower band storage (L[(p − j) + j·ld], ld = kd + 1): the
 * columns before i0 are kept from the last solve (deconv_drop), the trailing block
 * from i0 on is Q's less their part (the updates they would have made, in their
 * order), factored by LAPACK's dpbtrf, and the whole factor solved by dpbtrs. The
 * NNLS's inner loop drops a load at a time and solves again (some 150 solves of
 * 100-180 loads a passage on bench_assess's freight train): the columns before the
 * first dropped load stay, about half the work. False when Q is not positive
 * definite. */
static bool deconv_solve(const deconv_t *dc, const size_t *act, size_t na, size_t kd, size_t i0, double *L,
                         double *z) {
  size_t ld = kd + 1;
  for (size_t j = i0; j < na; j++)
    for (size_t p = j; p < na && p <= j + kd; p++)
      L[(p - j) + j * ld] = deconv_q(dc, act[p], act[j]);
  for (size_t k = i0 > kd ? i0 - kd : 0; k < i0; k++) {
    const double *col = L + k * ld;
    size_t kn = kd < na - 1 - k ? kd : na - 1 - k;
    for (size_t jo = i0 - k; jo <= kn; jo++) { /* the rank-one update of column k */
      if (col[jo] == 0) continue;
      double t = -col[jo], *cj = L + (k + jo) * ld;
      for (size_t io = jo; io <= kn; io++)
        cj[io - jo] += col[io] * t;
    }
  }
  if (i0 < na && LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'L', (lapack_int)(na - i0), (lapack_int)kd, L + i0 * ld,
                                (lapack_int)ld) != 0)
    return false;
  for (size_t a = 0; a < na; a++)
    z[a] = dc->b[act[a]];
  return LAPACKE_dpbtrs(LAPACK_COL_MAJOR, 'L', (lapack_int)na, (lapack_int)kd, 1, L, (lapack_int)ld, z,
                        (lapack_int)na) == 0;
}

/* The factor L of deconv_solve (band kd) with the loads marked in drop (na) taken
 * out of act (na) and qa: the columns before the first dropped one kept, their rows
 * of the dropped loads removed. Returns the new count; *i0 the first dropped one (the
 * column deconv_solve starts again from). */
static size_t deconv_drop(size_t na, const bool *drop, size_t kd, size_t *act, double *qa, double *L,
                          size_t *i0) {
  size_t ld = kd + 1, first = na;
  for (size_t a = 0; a < na && first == na; a++)
    if (drop[a]) first = a;
  *i0 = first;
  if (first == na) return na;
  for (size_t j = first > kd ? first - kd : 0; j < first; j++) {
    double *col = L + j * ld;
    size_t o = first - j; /* the offsets below it shift up past the dropped rows */
    for (size_t src = o; src <= kd; src++) {
      if (j + src >= na || drop[j + src]) continue;
      col[o++] = col[src];
    }
    for (; o <= kd; o++)
      col[o] = 0;
  }
  size_t k = first;
  for (size_t a = first; a < na; a++)
    if (!drop[a]) {
      act[k] = act[a];
      qa[k++] = qa[a];
    }
  return k;
}

/* The active set act (na, ascending by grid index, loads qa) with the candidates of w
 * added at load 0 (deconv_candidate; at most DECONV_MAX_ACTIVE in all), marked in
 * in. Returns the new na; na when none was added. */
static size_t deconv_grow(const deconv_t *dc, const double *w, size_t r, double tol, size_t na, size_t *act,
                          double *qa, bool *in) {
  size_t m = na;
  for (size_t j = 0; j < dc->J && m < DECONV_MAX_ACTIVE; j++)
    if (deconv_candidate(dc, w, in, j, r, tol)) {
      act[m] = j;
      qa[m++] = 0;
    }
  for (size_t a = na; a < m; a++)
    in[act[a]] = true;
  for (size_t i = 1; i < m; i++) /* insertion sort by grid index */
    for (size_t k = i; k > 0 && act[k - 1] > act[k]; k--) {
      size_t t = act[k];
      act[k] = act[k - 1];
      act[k - 1] = t;
      double u = qa[k];
      qa[k] = qa[k - 1];
      qa[k - 1] = u;
    }
  return m;
}

/* The non-negative least-squares loads of dc (Lawson and Hanson 1974, ch. 23, on the
 * normal equations), the active set grown by every candidate at once
 * (deconv_candidate, r grid loads apart) rather than one at a time: on the preset's
 * freight train (62 axles) one at a time took 160 solves and 135 ms. The active grid
 * loads into act (room DECONV_MAX_ACTIVE, ascending), their loads into qa; w (J), in
 * (J) and work (DECONV_MAX_ACTIVE² + 2 DECONV_MAX_ACTIVE) scratch. Returns how many
 * are active (0 when the equations are singular). */
static size_t deconv_nnls(const deconv_t *dc, size_t r, double tol, size_t *act, double *qa, double *w,
                          bool *in, double *work) {
  size_t na = 0, J = dc->J;
  double *M = work, *z = work + DECONV_MAX_ACTIVE * DECONV_MAX_ACTIVE;
  bool drop[DECONV_MAX_ACTIVE];
  memcpy(w, dc->b, J * sizeof *w);
  memset(in, 0, J * sizeof *in);
  for (int it = 0; it < DECONV_ROUNDS; it++) {
    size_t m = deconv_grow(dc, w, r, tol, na, act, qa, in);
    if (m == na) break;
    na = m;
    /* the least-squares step, cut short where a load would turn negative; those
     * leave the set (Lawson and Hanson's inner loop) */
    size_t kd = deconv_band_width(dc, act, na), i0 = 0;
    for (int inner = 0; inner < 4 * DECONV_ROUNDS && na; inner++) {
      if (!deconv_solve(dc, act, na, kd, i0, M, z)) return 0;
      double alpha = 1;
      for (size_t a = 0; a < na; a++)
        if (z[a] <= 0) alpha = fmin(alpha, qa[a] / (qa[a] - z[a]));
      for (size_t a = 0; a < na; a++)
        qa[a] += alpha * (z[a] - qa[a]);
      if (alpha >= 1) break;
      for (size_t a = 0; a < na; a++) {
        drop[a] = z[a] <= 0 && qa[a] <= 1e-12 * (qa[a] - z[a]);
        if (drop[a]) in[act[a]] = false;
      }
      na = deconv_drop(na, drop, kd, act, qa, M, &i0);
    }
    /* w = b − Q q, each active load reaching a kernel's length either side */
    memcpy(w, dc->b, J * sizeof *w);
    for (size_t a = 0; a < na; a++) {
      size_t j = act[a], lo = j + 1 > dc->nd ? j + 1 - dc->nd : 0, hi = j + dc->nd < J ? j + dc->nd : J;
      for (size_t k = lo; k < hi; k++)
        w[k] -= dc->R[k > j ? k - j : j - k] * qa[a];
    }
  }
  return na;
}

/* The axles of the na active grid loads (act ascending, loads qa): runs closer than
 * gap (grid units) merged, each at its load-weighted place with its summed load; of
 * those under LAYOUT_MIN_LOAD of the typical load (DECONV_STRONG) the ones within
 * bogie (grid units) of a heavier one added to the nearest (a load that changed while
 * the axle crossed the span spreads it), the rest dropped. Places (grid units) into
 * pos, loads (kN) into load (room SW_MAX_AXLES); tmp: scratch for na. Returns how
 * many; 0 when more than SW_MAX_AXLES (a wrong speed, or a noisy record). */
static size_t deconv_cluster(size_t na, const size_t *act, const double *qa, double gap, double bogie,
                             double *pos, double *load, double *tmp) {
  double cpos[DECONV_MAX_ACTIVE], cm[DECONV_MAX_ACTIVE];
  size_t nc = 0;
  for (size_t a = 0; a < na; a++) {
    cpos[nc] = (double)act[a];
    cm[nc++] = qa[a];
  }
  for (;;) { /* the closest two first */
    size_t best = nc;
    double dmin = gap;
    for (size_t i = 0; i + 1 < nc; i++)
      if (cpos[i + 1] - cpos[i] < dmin) dmin = cpos[i + 1] - cpos[i], best = i;
    if (best == nc) break;
    double m = cm[best] + cm[best + 1];
    cpos[best] = (cpos[best] * cm[best] + cpos[best + 1] * cm[best + 1]) / m;
    cm[best] = m;
    for (size_t i = best + 1; i + 1 < nc; i++)
      cpos[i] = cpos[i + 1], cm[i] = cm[i + 1];
    nc--;
  }
  if (!nc) return 0;
  double cmax = 0;
  for (size_t i = 0; i < nc; i++)
    cmax = fmax(cmax, cm[i]);
  size_t ns = 0;
  for (size_t i = 0; i < nc; i++)
    if (cm[i] >= DECONV_STRONG * cmax) tmp[ns++] = cm[i];
  double med = feat_select_kth(tmp, ns, ns / 2);
  double sp[DECONV_MAX_ACTIVE], sm[DECONV_MAX_ACTIVE];
  for (size_t i = 0; i < nc; i++) {
    bool strong = cm[i] >= LAYOUT_MIN_LOAD * med;
    sp[i] = strong ? cpos[i] * cm[i] : 0;
    sm[i] = strong ? cm[i] : 0;
  }
  for (size_t i = 0; i < nc; i++) {
    if (sm[i] > 0) continue;
    size_t nb = nc;
    double dbest = bogie;
    for (size_t k = 0; k < nc; k++)
      if (cm[k] >= LAYOUT_MIN_LOAD * med && fabs(cpos[k] - cpos[i]) < dbest)
        dbest = fabs(cpos[k] - cpos[i]), nb = k;
    if (nb == nc) continue;
    sp[nb] += cpos[i] * cm[i];
    sm[nb] += cm[i];
  }
  size_t m = 0;
  for (size_t i = 0; i < nc; i++)
    if (cm[i] >= LAYOUT_MIN_LOAD * med) {
      if (m == SW_MAX_AXLES) return 0; /* more than a train has: no axles */
      pos[m] = sp[i] / sm[i];
      load[m++] = sm[i];
    }
  return m;
}

/* The weights w (4) of the grid loads j − 1 … j + 2 that stand for a load at the
 * fractional grid place pos, j = ⌊pos⌋: the cubic Lagrange interpolation of the
 * kernels between the grid places. Returns j − 1. */
static long deconv_weights(double pos, double *w) {
  double j = floor(pos), t = pos - j;
  w[0] = -t * (t - 1) * (t - 2) / 6;
  w[1] = (t + 1) * (t - 1) * (t - 2) / 2;
  w[2] = -(t + 1) * t * (t - 2) / 2;
  w[3] = (t + 1) * t * (t - 1) / 6;
  return (long)j - 1;
}

/* b at the fractional grid place pos (a load there shared by the grid loads about
 * it: linearly by the two either side, or dc->cubic, deconv_weights); 0 off the
 * grid. */
static double deconv_b_at(const deconv_t *dc, double pos) {
  if (dc->cubic) {
    if (!(pos >= 1) || pos >= (double)(dc->J - 2)) return 0;
    double w[4], s = 0;
    long j = deconv_weights(pos, w);
    for (size_t i = 0; i < 4; i++)
      s += w[i] * dc->b[(size_t)j + i];
    return s;
  }
  if (!(pos >= 0) || pos >= (double)(dc->J - 1)) return 0;
  size_t j = (size_t)pos;
  double fr = pos - (double)j;
  return (1 - fr) * dc->b[j] + fr * dc->b[j + 1];
}

/* Q between loads at the fractional grid places pa and pb (as deconv_b_at). */
static double deconv_q_at(const deconv_t *dc, double pa, double pb) {
  double s = 0;
  if (dc->cubic) {
    double wa[4], wb[4];
    long ja = deconv_weights(pa, wa), jb = deconv_weights(pb, wb);
    for (size_t i = 0; i < 4; i++)
      for (size_t k = 0; k < 4; k++) {
        long l = labs((ja + (long)i) - (jb + (long)k));
        if (l < (long)dc->nd) s += wa[i] * wb[k] * dc->R[l];
      }
    return s;
  }
  size_t ja = (size_t)fmax(0.0, pa), jb = (size_t)fmax(0.0, pb);
  double fa = pa - (double)ja, fb = pb - (double)jb;
  double wa[2] = {1 - fa, fa}, wb[2] = {1 - fb, fb};
  for (size_t i = 0; i < 2; i++)
    for (size_t k = 0; k < 2; k++)
      s += wa[i] * wb[k] * deconv_q(dc, ja + i, jb + k);
  return s;
}

/* The loads P of the na axles at the grid places pos by least squares (the normal
 * equations from dc; M: room na² + na); false when singular. */
static bool deconv_loads(const deconv_t *dc, size_t na, const double *pos, double *P, double *M) {
  double *z = M + na * na;
  for (size_t a = 0; a < na; a++) {
    z[a] = deconv_b_at(dc, pos[a]);
    for (size_t e = 0; e < na; e++)
      M[a * na + e] = fabs(pos[a] - pos[e]) < (double)dc->nd ? deconv_q_at(dc, pos[a], pos[e]) : 0;
  }
  if (LAPACKE_dposv(LAPACK_ROW_MAJOR, 'U', (lapack_int)na, 1, M, (lapack_int)na, z, 1) != 0) return false;
  memcpy(P, z, na * sizeof *P);
  return true;
}

/* What axle a of na (grid places pos, loads P) at the place p takes off the squared
 * residual the others leave, (c·r)² / c·c, and its load c·r / c·c (*Pa); -1 when it
 * takes nothing. Only the axles a kernel's length away meet it. */
static double deconv_gain(const deconv_t *dc, size_t na, const double *pos, const double *P, size_t a,
                          double p, double *Pa) {
  double c = deconv_b_at(dc, p), qq = deconv_q_at(dc, p, p), reach = (double)dc->nd + 1;
  for (size_t e = a; e-- > 0 && p - pos[e] < reach;)
    c -= P[e] * deconv_q_at(dc, p, pos[e]);
  for (size_t e = a + 1; e < na && pos[e] - p < reach; e++)
    c -= P[e] * deconv_q_at(dc, p, pos[e]);
  if (!(qq > 0) || !(c > 0)) return -1;
  *Pa = c / qq;
  return c * c / qq;
}

/* The na axles' places pos (grid units, ascending) refined off the grid: each in
 * turn moved within ±DECONV_MOVE_M to where, the others held, it takes most off the
 * squared residual (deconv_gain; scanned every DECONV_SCAN_M, then every
 * DECONV_FINE_M about the best), kept gap (grid units) from its neighbours; then all
 * loads P (kN) by least squares; DECONV_SWEEPS times at most. M: room na² + na. */
static void deconv_refine(const deconv_t *dc, size_t na, double *pos, double *P, double gap, double *M) {
  double move = DECONV_MOVE_M / dc->h, coarse = DECONV_SCAN_M / dc->h, fine = DECONV_FINE_M / dc->h;
  if (!deconv_loads(dc, na, pos, P, M)) return;
  for (int sweep = 0; sweep < DECONV_SWEEPS; sweep++) {
    double moved = 0;
    for (size_t a = 0; a < na; a++) {
      double lo = pos[a] - move, hi = pos[a] + move;
      if (a > 0) lo = fmax(lo, pos[a - 1] + gap);
      if (a + 1 < na) hi = fmin(hi, pos[a + 1] - gap);
      double Pa = 0, best = deconv_gain(dc, na, pos, P, a, pos[a], &Pa), bp = pos[a], bP = P[a];
      if (best > 0) bP = Pa;
      for (int pass = 0; pass < 2; pass++) {
        double st = pass ? fine : coarse, c0 = pass ? fmax(lo, bp - coarse) : lo,
               c1 = pass ? fmin(hi, bp + coarse) : hi;
        for (double p = c0; p <= c1; p += st) {
          double g = deconv_gain(dc, na, pos, P, a, p, &Pa);
          if (g > best) best = g, bp = p, bP = Pa;
        }
      }
      moved = fmax(moved, fabs(bp - pos[a]));
      pos[a] = bp;
      P[a] = bP;
    }
    if (!deconv_loads(dc, na, pos, P, M)) return;
    if (moved < 0.5 * fine) break;
  }
}

/* Of the na refined axles (grid places pos, loads P) the neighbours closer than
 * bogie (grid units) that carry less than DECONV_PAIR_LOAD median loads between them
 * are one axle split (a load that changed while it crossed, or the noise, took a
 * second place near it; a bogie's two axles carry two loads): merged at their
 * load-weighted place, the lightest pair first. On the preset at 40 m/s this took
 * the two railcars from 9 of 8 and 13 of 12 axles to 8 and 12. Returns the new na. */
static size_t deconv_merge_split(size_t na, double *pos, double *P, double bogie, double *tmp) {
  while (na >= 3) {
    double med = feat_load_median(na, P, tmp), lightest = DECONV_PAIR_LOAD * med;
    size_t best = na;
    for (size_t a = 0; a + 1 < na; a++)
      if (pos[a + 1] - pos[a] < bogie && P[a] + P[a + 1] < lightest) lightest = P[a] + P[a + 1], best = a;
    if (best == na || !(lightest > 0)) break;
    pos[best] = (pos[best] * P[best] + pos[best + 1] * P[best + 1]) / lightest;
    P[best] = lightest;
    for (size_t a = best + 1; a + 1 < na; a++)
      pos[a] = pos[a + 1], P[a] = P[a + 1];
    na--;
  }
  return na;
}

/* What two axles at the grid places p1 < p2 in place of axle a of na (places pos,
 * loads P; the others held) take off the squared residual the others leave, their
 * least-squares loads into L2; -1 when either load is not positive. */
static double deconv_pair_gain(const deconv_t *dc, size_t na, const double *pos, const double *P, size_t a,
                               double p1, double p2, double L2[2]) {
  double c[2] = {deconv_b_at(dc, p1), deconv_b_at(dc, p2)}, pp[2] = {p1, p2}, reach = (double)dc->nd + 1;
  for (size_t k = 0; k < 2; k++) {
    for (size_t e = a; e-- > 0 && pp[k] - pos[e] < reach;)
      c[k] -= P[e] * deconv_q_at(dc, pp[k], pos[e]);
    for (size_t e = a + 1; e < na && pos[e] - pp[k] < reach; e++)
      c[k] -= P[e] * deconv_q_at(dc, pp[k], pos[e]);
  }
  double q11 = deconv_q_at(dc, p1, p1), q22 = deconv_q_at(dc, p2, p2), q12 = deconv_q_at(dc, p1, p2);
  double det = q11 * q22 - q12 * q12;
  if (!(det > 0)) return -1;
  L2[0] = (q22 * c[0] - q12 * c[1]) / det;
  L2[1] = (q11 * c[1] - q12 * c[0]) / det;
  if (!(L2[0] > 0) || !(L2[1] > 0)) return -1;
  return c[0] * L2[0] + c[1] * L2[1];
}

/* Whether any of the na loads P carries DECONV_SPLIT_LOAD median loads or more
 * (deconv_split_heavy has work; tmp: room na). */
static bool deconv_any_heavy(size_t na, const double *P, double *tmp) {
  if (na < 3) return false;
  double med = feat_load_median(na, P, tmp);
  for (size_t a = 0; a < na; a++)
    if (P[a] >= DECONV_SPLIT_LOAD * med) return true;
  return false;
}

/* Of the na refined axles (grid places pos, loads P, room SW_MAX_AXLES) each that
 * carries DECONV_SPLIT_LOAD median loads or more is tried as two axles gap to bogie
 * (grid units) apart, kept gap from its neighbours, in DECONV_SCAN_M steps of either
 * place, each of the two loads at least LAYOUT_MIN_LOAD of the median: split where
 * the best pair takes more than DECONV_SPLIT_Z times noise (the noise's share of
 * what one axle takes off the squared residual) off it than the axle alone
 * (deconv_gain, deconv_pair_gain; the others held, refined after). The inverse of
 * deconv_merge_split: on the preset's 32 m girder at 40 m/s the noise smears the
 * non-negative loads of a bogie's two axles 1.8 m apart into one run now and then,
 * which deconv_cluster's merging of neighbours closer than axle_min_gap_m takes for
 * one axle of twice the load (61 of the freight train's 62 axles on 2 of 16 seeds,
 * 1.84-1.95 median loads; such a pair took 24-50 times the noise more than the one
 * axle, the heavy axles that were one at most -18 times). Returns the new na. */
static size_t deconv_split_heavy(const deconv_t *dc, size_t na, double *pos, double *P, double gap,
                                 double bogie, double noise, double *tmp) {
  if (na < 3) return na;
  double med = feat_load_median(na, P, tmp), step = DECONV_SCAN_M / dc->h;
  for (size_t a = 0; a < na && na < SW_MAX_AXLES; a++) {
    if (!(P[a] >= DECONV_SPLIT_LOAD * med)) continue;
    double Pa = 0, g1 = deconv_gain(dc, na, pos, P, a, pos[a], &Pa), best = -1, b1 = 0, b2 = 0, L2[2];
    double lo = a > 0 ? pos[a - 1] + gap : -INFINITY, hi = a + 1 < na ? pos[a + 1] - gap : INFINITY;
    for (double d = gap; d <= bogie + 1e-9; d += step)
      for (double p1 = pos[a] - d; p1 <= pos[a] + 1e-9; p1 += step) {
        double p2 = p1 + d;
        if (p1 < lo || p2 > hi || p2 < pos[a] - 1e-9) continue;
        double g = deconv_pair_gain(dc, na, pos, P, a, p1, p2, L2);
        if (g > best && L2[0] >= LAYOUT_MIN_LOAD * med && L2[1] >= LAYOUT_MIN_LOAD * med)
          best = g, b1 = p1, b2 = p2;
      }
    if (!(best - fmax(g1, 0) > DECONV_SPLIT_Z * noise)) continue;
    for (size_t e = na; e > a + 1; e--)
      pos[e] = pos[e - 1], P[e] = P[e - 1];
    deconv_pair_gain(dc, na, pos, P, a, b1, b2, L2);
    pos[a] = b1, P[a] = L2[0];
    pos[a + 1] = b2, P[a + 1] = L2[1];
    na++;
    a++;
  }
  return na;
}

/* The share of the quasi-static strain of the channels chs on dc's grid samples in
 * [w0, w1), less its part in the modes under the low-pass (as the kernels:
 * deconv_modes), that the na axles at the grid places pos with their least-squares
 * loads P (deconv_loads) leave unexplained: (y⊥ᵀy⊥ − Pᵀz) / y⊥ᵀy⊥, z the kernels'
 * correlation with the strain at pos. NAN without strain. work: room nh ·
 * (PROJ_MAX_M + 1). The unexplained part itself (y⊥ᵀy⊥ − Pᵀz) into *ssr and how
 * many values it sums (grid samples times channels) into *m, each when not NULL. */
static double deconv_residual(const sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t w0, size_t w1, const deconv_t *dc, size_t na,
                              const double *pos, const double *P, double *work, double *ssr, size_t *m) {
  double *vec = work + nh * PROJ_MAX_M, yy = 0, pz = 0;
  size_t cnt = 0;
  modal_proj_t mp;
  bool proj = deconv_modes(x, sp, chs, nh, dc, work, &mp);
  for (size_t i = 0; i < dc->J + dc->nd; i++) {
    long k = dc->kb + (long)(i * dc->s);
    if (k < (long)w0 || k >= (long)w1) continue;
    for (size_t q = 0; q < nh; q++)
      vec[q] = dc->Y[chs[q] * n + (size_t)k];
    if (proj) feat_modal_proj_apply(&mp, vec, 1);
    for (size_t q = 0; q < nh; q++)
      yy += vec[q] * vec[q];
    cnt += nh;
  }
  for (size_t a = 0; a < na; a++)
    pz += P[a] * deconv_b_at(dc, pos[a]);
  if (ssr) *ssr = yy - pz;
  if (m) *m = cnt;
  return yy > 0 ? (yy - pz) / yy : NAN;
}

/* Whether two neighbours of the na axles (grid places pos, loads P) closer than
 * bogie (grid units) carry under DECONV_TRY_LOAD median loads (tmp: room na). */
static bool deconv_any_light(size_t na, const double *pos, const double *P, double bogie, double *tmp) {
  if (na < 3) return false;
  double med = feat_load_median(na, P, tmp);
  for (size_t a = 0; a + 1 < na; a++)
    if (pos[a + 1] - pos[a] < bogie && P[a] + P[a + 1] < DECONV_TRY_LOAD * med) return true;
  return false;
}

/* What deconv_merge_light needs of the deconvolution: the channels, the window, the
 * grid, the axles' least gap and a bogie's length (grid units), the noise scale. */
typedef struct deconv_trial {
  const sw_extractor_t *x;
  const sw_span_model_t *sp;
  const size_t *chs;
  size_t nh, n, w0, w1;
  const deconv_t *dc;
  double gap, bogie, noise;
} deconv_trial_t;

/* Of the na refined axles (grid places pos, loads P; *ssr the squared residual they
 * leave) two neighbours closer than a bogie that carry under DECONV_TRY_LOAD median
 * loads between them are tried as one (at their load-weighted place, all axles
 * refined again): merged where that leaves less than DECONV_SPLIT_Z times the noise
 * more residual, the least first (the inverse of deconv_split_heavy; deconv_merge_split
 * by the loads alone misses what the noise gives a little more: on the preset's 32 m
 * girder a two-car railcar's bogie of 2.6 m at 20 m/s was found as three axles 1.45 m
 * apart, 1.40 and 1.44 median loads a pair, 5.3 and 6.1 times the noise merged; over
 * 96 passages the true pairs with an axle under 0.8 median loads carried 1.71 or
 * more, 19.7 times the noise or more merged). *ssr updated; line (room nh ·
 * (PROJ_MAX_M + 1) and na) and work (deconv_refine's) scratch. Returns the new na. */
static size_t deconv_merge_light(const deconv_trial_t *t, size_t na, double *pos, double *P, double *ssr,
                                 double *line, double *work) {
  double qp[SW_MAX_AXLES], qP[SW_MAX_AXLES], bp[SW_MAX_AXLES], bP[SW_MAX_AXLES];
  while (na >= 3) {
    double med = feat_load_median(na, P, line), least = DECONV_SPLIT_Z * t->noise, r_best = 0;
    size_t best = na;
    for (size_t a = 0; a + 1 < na; a++) {
      if (!(pos[a + 1] - pos[a] < t->bogie) || !(P[a] + P[a + 1] < DECONV_TRY_LOAD * med)) continue;
      size_t k = 0;
      for (size_t e = 0; e < na; e++) {
        if (e == a + 1) continue;
        qp[k] = e == a ? (pos[a] * P[a] + pos[a + 1] * P[a + 1]) / (P[a] + P[a + 1]) : pos[e];
        qP[k++] = e == a ? P[a] + P[a + 1] : P[e];
      }
      deconv_refine(t->dc, k, qp, qP, t->gap, work);
      double r1 = 0;
      (void)deconv_residual(t->x, t->sp, t->chs, t->nh, t->n, t->w0, t->w1, t->dc, k, qp, qP, line, &r1,
                            NULL);
      if (r1 - *ssr < least) {
        least = r1 - *ssr, best = a, r_best = r1;
        memcpy(bp, qp, k * sizeof *bp);
        memcpy(bP, qP, k * sizeof *bP);
      }
    }
    if (best == na) break;
    na--;
    memcpy(pos, bp, na * sizeof *pos);
    memcpy(P, bP, na * sizeof *P);
    *ssr = r_best;
  }
  return na;
}

/* The grid of dc for speed v in the direction dir over samples [w0, w1) of span sp:
 * a grid step of about DECONV_STEP_M of travel (whole samples), the kernel over the
 * girder and DECONV_PAD_S either side. False when its influence lines do not fit
 * the extractor's workspace (x->max_samples) at this speed. */
static bool deconv_grid(const sw_extractor_t *x, const sw_span_model_t *sp, int dir, double v, size_t w0,
                        size_t w1, double ext_s, deconv_t *dc) {
  double Ts = 1.0 / x->rate_hz, lo, hi;
  feat_girder_travel(&x->infl[sp->number - 1], sp->span_m, dir, &lo, &hi);
  lo -= x->spread_m, hi += x->spread_m; /* the rail's load spreading (deconv_line_at) */
  memset(dc, 0, sizeof *dc);
  dc->s = (size_t)fmax(1.0, floor(DECONV_STEP_M / (v * Ts) + 0.5));
  dc->h = (double)dc->s * v * Ts;
  double pad = DECONV_PAD_S * v;
  dc->p0 = lo - pad;
  dc->nd = (size_t)ceil((hi + pad + ext_s * v - dc->p0) / dc->h) + 1;
  dc->dyn = ext_s > 0;
  if ((dc->nd - 1) * dc->s + 1 > x->max_samples) return false;
  dc->kb = (long)w0 - (long)((dc->nd - 1) * dc->s);
  dc->J = (size_t)(((long)w1 - dc->kb) / (long)dc->s) + 1;
  return true;
}

/* The low-pass of dc: x->lp and x->yl while that keeps axles axle_min_gap_m apart
 * within twice its band, as the layout fit's (layout_band); above (48 m/s with the
 * defaults), the strain of the channels chs over [w0, w1) and LAYOUT_PAD_S either
 * side low-passed by the narrowest of the fit's low-passes that reaches v /
 * axle_min_gap_m into x->yf, and the modes under it out (deconv_modes). At 80 m/s
 * on the 16 m span of tests/test_unknown_train.c 20 Hz spans 4 m of travel and a
 * bogie's two axles 1.8 m apart blur into one: the freight train's spacings were
 * 0.31-0.58 m over eight seeds (0.23-0.27 m without noise, every wheelbase 0.1 m
 * short), at 67.5 Hz 0.12-0.29 m (0.07 m); the railcar's 0.10-0.25 m, 0.07-0.20 m. */
static sw_status_t deconv_band(sw_ctx_t *ctx, sw_extractor_t *x, const size_t *chs, size_t nh, size_t n,
                               size_t w0, size_t w1, double v, deconv_t *dc) {
  double want = v / x->opt.axle_min_gap_m;
  dc->lp = x->lp;
  dc->Y = x->yl;
  dc->lp_hz = x->opt.lowpass_hz;
  bool wide = x->n_fit_bands && want > 2 * x->opt.lowpass_hz;
  /* x->yl ends LP_AFTER_S after the passage: the kernels with the modes reach further
   * (deconv_axles), their strain is low-passed here */
  if (!wide && !dc->dyn) return SW_OK;
  size_t b = 0;
  while (wide && b + 1 < x->n_fit_bands && x->fit_hz[b] < want)
    b++;
  if (wide) {
    dc->lp = x->fit_lp[b];
    dc->lp_hz = x->fit_hz[b];
    dc->cubic = true;
  }
  dc->Y = x->yf;
  size_t pad = (size_t)(LAYOUT_PAD_S * x->rate_hz), a = w0 > pad ? w0 - pad : 0,
         e = w1 + pad < n ? w1 + pad : n;
  for (size_t q = 0; q < nh; q++) {
    double *yf = x->yf + chs[q] * n;
    memcpy(yf + a, x->y + chs[q] * n + a, (e - a) * sizeof *yf);
    sw_status_t st = sw_filter_apply(ctx, dc->lp, yf + a, e - a);
    if (st != SW_OK) return st;
  }
  return SW_OK;
}

/* How far past the window [.., w1) of a record of n samples the kernels with the
 * modes in them reach (s): the free vibration a wheel leaves, until it has decayed
 * to DECONV_DYN_DECAY (ζω₁t = −ln of it: 2.3 s for a 10 Hz girder damped 2 %), at
 * most DECONV_DYN_MAX_S; what the record holds after the window (less LAYOUT_PAD_S
 * for the low-pass); 0 (the modes projected out) under DECONV_DYN_MIN_S. */
#define DECONV_DYN_DECAY 0.05
#define DECONV_DYN_MAX_S 5.0
#define DECONV_DYN_MIN_S 1.0
static double deconv_dyn_seconds(const sw_extractor_t *x, const sw_span_model_t *sp, size_t n, size_t w1) {
  if (!sp->n_modes || !(sp->damping_ratio > 0)) return 0;
  double t = fmin(-log(DECONV_DYN_DECAY) / (sp->damping_ratio * sp->omega_rad_s[0]), DECONV_DYN_MAX_S);
  double room = ((double)n - (double)w1) / x->rate_hz - LAYOUT_PAD_S;
  t = fmin(t, room);
  return t >= DECONV_DYN_MIN_S ? t : 0;
}

/* Stage 11, a measured speed: the axles by deconvolution of the quasi-static strain
 * of the healthy channels chs over samples [w0, w1) at speed v, direction dir: their
 * number (*np; 0 when none, or the girder does not fit the workspace), passage times
 * at the entry bearing (peak_t), loads (load, kN) and, when ssr is not NULL, the
 * share of the strain they leave unexplained (*ssr, deconv_residual; NAN without
 * axles). With dyn the kernels hold the response of the modes under the low-pass
 * instead of having them projected out (deconv_kernels) and reach
 * deconv_dyn_seconds past w1: taking the modes out at every instant also takes out
 * most of the quasi-static strain (a wheel's bending of the girder is mostly its
 * first mode's shape) and with it the best part of what places the axles. On the
 * 16 m span of tests/test_unknown_train.c at 80 m/s, where the girder's dynamic
 * strain is half the strain (1.7 of 3.5 µε rms for the railcar), over 32 seeds: the
 * worst spacing 0.22 -> 0.18 m (freight) and 0.25 -> 0.16 m (railcar), their rms
 * 0.062 -> 0.044 m and 0.069 -> 0.042 m, the speed's rms 0.12 -> 0.03 % and 0.32 ->
 * 0.10 %. It costs: the kernels are seconds long, the bands of the normal equations
 * wider (on bench_assess's freight train it made the passage 3.5 times a known
 * train's, not under twice); so only where the lags leave the speed uncertain
 * (lags_uncertain: short spans, high speeds), where the records are short. */
static sw_status_t deconv_axles(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                double v, bool dyn, size_t *np, double *peak_t, double *load, double *ssr) {
  *np = 0;
  if (ssr) *ssr = NAN;
  double ext = dyn ? deconv_dyn_seconds(x, sp, n, w1) : 0;
  w1 += (size_t)(ext * x->rate_hz);
  deconv_t dc;
  if (!deconv_grid(x, sp, dir, v, w0, w1, ext, &dc)) return SW_OK;
  sw_status_t sb = deconv_band(ctx, x, chs, nh, n, w0, w1, v, &dc);
  if (sb != SW_OK) return sb;
  size_t nl = (dc.nd - 1) * dc.s + 1, nline = nl > nh * (PROJ_MAX_M + 1) ? nl : nh * (PROJ_MAX_M + 1);
  if (dc.dyn) nline = nl * (PROJ_MAX_M + 1);           /* the modes' dynamic parts (deconv_kernels) */
  nline = nline > dc.J + dc.nd ? nline : dc.J + dc.nd; /* also the strain on the grid */
  size_t nw = nh * dc.nd + nline + dc.nd + 2 * dc.J + DECONV_MAX_ACTIVE * (DECONV_MAX_ACTIVE + 3);
  double *c = sw_calloc(ctx, nw, sizeof *c);
  size_t *act = sw_calloc(ctx, DECONV_MAX_ACTIVE, sizeof *act);
  bool *in = sw_calloc(ctx, dc.J, sizeof *in);
  if (!c || !act || !in) {
    free(c);
    free(act);
    free(in);
    return SW_ENOMEM;
  }
  double *line = c + nh * dc.nd, *w = line + nline;
  dc.R = w + dc.J;
  dc.b = dc.R + dc.nd;
  double *qa = dc.b + dc.J, *work = qa + DECONV_MAX_ACTIVE;
  sw_status_t st = deconv_kernels(ctx, x, sp, chs, nh, dir, v, &dc, c, line);
  if (st == SW_OK) {
    deconv_normal(chs, nh, n, w0, w1, c, &dc, line);
    double bmax = 0;
    for (size_t j = 0; j < dc.J; j++)
      bmax = fmax(bmax, dc.b[j]);
    double gap = x->opt.axle_min_gap_m / dc.h, bogie = x->opt.bogie_max_m / dc.h;
    size_t r = (size_t)fmax(1.0, floor(0.5 * gap));
    size_t na = deconv_nnls(&dc, r, DECONV_TOL * bmax * bmax / dc.R[0], act, qa, w, in, work);
    double pos[SW_MAX_AXLES];
    *np = deconv_cluster(na, act, qa, gap, bogie, pos, load, line);
    if (*np) {
      deconv_refine(&dc, *np, pos, load, gap, work);
      size_t nm = deconv_merge_split(*np, pos, load, bogie, line);
      if (nm < *np) deconv_refine(&dc, nm, pos, load, gap, work);
      *np = nm;
      /* the residual a grid sample and channel, times the grid samples the low-pass
       * correlates: the noise scale of what an axle takes off the residual */
      double res = 0, share = NAN, noise = 0;
      size_t mres = 0, ns = *np;
      bool heavy = deconv_any_heavy(ns, load, line), light = deconv_any_light(ns, pos, load, bogie, line);
      if (heavy || light) {
        share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, &res, &mres);
        double ell = fmax(1.0, x->rate_hz / (2 * dc.lp_hz) / (double)dc.s);
        noise = mres && res > 0 ? res / (double)mres * ell : 0;
      }
      size_t s2 = heavy && noise > 0 ? deconv_split_heavy(&dc, ns, pos, load, gap, bogie, noise, line) : ns;
      if (s2 > ns) {
        deconv_refine(&dc, s2, pos, load, gap, work);
        ns = s2;
        share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, &res, NULL);
      }
      if (noise > 0 && deconv_any_light(ns, pos, load, bogie, line)) {
        deconv_trial_t tr = {x, sp, chs, nh, n, w0, w1, &dc, gap, bogie, noise};
        size_t s3 = deconv_merge_light(&tr, ns, pos, load, &res, line, work);
        if (s3 < ns) share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, s3, pos, load, line, NULL, NULL);
        ns = s3;
      }
      if (ssr && isnan(share))
        share = deconv_residual(x, sp, chs, nh, n, w0, w1, &dc, ns, pos, load, line, NULL, NULL);
      *np = ns;
      if (ssr) *ssr = share;
    }
    double dtau = (double)dc.s / x->rate_hz, tau0 = (double)dc.kb / x->rate_hz - dc.p0 / v;
    for (size_t a = 0; a < *np; a++)
      peak_t[a] = tau0 + pos[a] * dtau;
  }
  free(c);
  free(act);
  free(in);
  return st;
}

/* The deconvolution's own speed, for a train in no library whose lags leave the
 * speed uncertain by more than DECONV_SPEED_REL (the lags' u): on a short span at
 * high speed the lags are few samples and the girder's first mode, near resonance,
 * is in them (the railcar of tests/test_unknown_train.c at 80 m/s: pairs from 63 to
 * 114 m/s without noise, combined 6 % low), while the deconvolution takes that mode
 * out of the strain and its kernels. Its residual share (deconv_axles) is scanned at
 * 2 DECONV_SPEED_N + 1 speeds over ±3u (within DECONV_SPEED_MIN and DECONV_SPEED_MAX
 * of the lags' speed), then at DECONV_SPEED_N + 1 speeds over a step of that scan
 * either side of the parabola through the best and its neighbours; the speed is the
 * vertex of the least-squares parabola through the points within a step of the
 * first vertex. Its uncertainty: the residual's rise, u² = r_min / (m_eff c) for
 * r(v) ≈ r_min + c (v − v̂)², m_eff the independent samples of the strain (two per
 * period of the low-pass, every channel), and in quadrature the fit's own bias
 * taken as uniform within ±DECONV_SPEED_BIAS: without noise on that span it was
 * +0.2 % at 20 m/s, +0.15 to +0.4 % at 40 m/s and 0 to +0.6 % at 80 m/s (+0.3 to
 * +0.4 % with the wider low-pass there, deconv_band; the residual's rise alone gave
 * 0.07 m/s at 80 m/s where the error was 0.43). Those biases were the rail's load
 * spreading at the girder's ends, which the kernels lacked (deconv_line_at): with it
 * and the modes in the kernels (deconv_axles) the fit is within ±0.03 % there
 * without noise, and ±0.2 % is kept (over 32 seeds at 80 m/s the errors were within
 * 0.39 u for the freight train and 0.63 u for the railcar). The
 * threshold: lags less certain than that bias. The search costs 15 deconvolutions;
 * on the preset's 32 gauges the lags' u is 0.1-0.6 % (bench_assess's freight train
 * at 40 m/s: 0.08 %, not searched). */
#define DECONV_SPEED_REL 0.005
/* fewer pairs than this say too little of the lags' error by their scatter: the
 * freight train of tests/test_unknown_train.c at 80 m/s, three pairs, was -0.8 to
 * -1.3 % off with u 0.4-0.5 % on three of eight seeds (the fit: -0.2 to +0.6 %) */
#define DECONV_SPEED_PAIRS 4
#define DECONV_SPEED_BIAS 0.002
#define DECONV_SPEED_MIN 0.02
#define DECONV_SPEED_MAX 0.10
#define DECONV_SPEED_N 4
#define DECONV_SPEED_PTS (3 * DECONV_SPEED_N + 2)

/* Whether the lags leave the speed uncertain (see above): the deconvolution's own
 * speed is searched, and its kernels hold the modes (deconv_axles). */
static bool lags_uncertain(const lag_result_t *lag) {
  return lag->ok && (lag->u > DECONV_SPEED_REL * lag->v || lag->n_pairs < DECONV_SPEED_PAIRS);
}

/* The vertex of the least-squares parabola through the n points (vs[i], rs[i]) with
 * |vs[i] − vc| ≤ hw (NAN residuals left out); *c its curvature, *rmin its least
 * value. NAN when fewer than three points or no minimum inside ±hw. */
static double parabola_vertex(const double *vs, const double *rs, size_t n, double vc, double hw, double *c,
                              double *rmin) {
  double S[5] = {0}, T[3] = {0};
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    double d = (vs[i] - vc) / hw;
    if (!isfinite(rs[i]) || fabs(d) > 1 + 1e-9) continue;
    double p = 1;
    for (size_t k = 0; k < 5; k++) {
      S[k] += p;
      if (k < 3) T[k] += p * rs[i];
      p *= d;
    }
    m++;
  }
  if (m < 3) return NAN;
  /* the normal equations of r = a + b d + e d², by Cramer's rule */
  double A[9] = {S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]};
  double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
               A[2] * (A[3] * A[7] - A[4] * A[6]);
  if (!(fabs(det) > 0)) return NAN;
  double co[3];
  for (size_t j = 0; j < 3; j++) {
    double B[9];
    memcpy(B, A, sizeof B);
    for (size_t i = 0; i < 3; i++)
      B[3 * i + j] = T[i];
    co[j] = (B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
             B[2] * (B[3] * B[7] - B[4] * B[6])) /
            det;
  }
  if (!(co[2] > 0)) return NAN;
  double dv = -co[1] / (2 * co[2]);
  if (fabs(dv) > 1) return NAN;
  *c = co[2] / (hw * hw);
  *rmin = co[0] + co[1] * dv + co[2] * dv * dv;
  return vc + dv * hw;
}

/* The lags' speed lag->v and its uncertainty lag->u refined by the deconvolution
 * (see above) over samples [w0, w1) of the channels chs, lag->fit set; left alone
 * when the lags are precise enough (and at least DECONV_SPEED_PAIRS) or the residual
 * shows no minimum. */
static sw_status_t deconv_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, bool dyn,
                                lag_result_t *lag) {
  if (!lags_uncertain(lag)) return SW_OK;
  double vs[DECONV_SPEED_PTS], rs[DECONV_SPEED_PTS], t_d[SW_MAX_AXLES], P_d[SW_MAX_AXLES];
  size_t m = 0, na;
  double hw = fmin(fmax(3 * lag->u / lag->v, DECONV_SPEED_MIN), DECONV_SPEED_MAX) * lag->v;
  double step = hw / DECONV_SPEED_N;
  size_t best = 0;
  for (int k = -DECONV_SPEED_N; k <= DECONV_SPEED_N; k++, m++) {
    vs[m] = lag->v + (double)k * step;
    sw_status_t st =
        deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, vs[m], dyn, &na, t_d, P_d, &rs[m]);
    if (st != SW_OK) return st;
    if (na < 2) rs[m] = NAN;
    if (isfinite(rs[m]) && !(rs[m] >= rs[best])) best = m;
  }
  if (!isfinite(rs[best])) return SW_OK;
  double c, rmin, v1 = parabola_vertex(vs, rs, m, vs[best], step, &c, &rmin);
  bool v1_ok = isfinite(v1);
  if (!v1_ok) v1 = vs[best];
  for (int k = -DECONV_SPEED_N / 2; k <= DECONV_SPEED_N / 2; k++, m++) {
    vs[m] = v1 + (double)k * (2 * step / DECONV_SPEED_N);
    sw_status_t st =
        deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, lag->dir, vs[m], dyn, &na, t_d, P_d, &rs[m]);
    if (st != SW_OK) return st;
    if (na < 2) rs[m] = NAN;
  }
  /* the residual is rough at the scale of the second scan's steps (the axles move in
   * steps of DECONV_FINE_M) and may show it no minimum: then the first scan's vertex
   * and curvature (parabola_vertex leaves c and rmin alone when it finds none); at 80
   * m/s on the test span one of eight seeds of the freight train, whose lags' speed
   * was 1.0 % off for u 0.5 % */
  double v2 = parabola_vertex(vs, rs, m, v1, step, &c, &rmin);
  if (!isfinite(v2) && v1_ok) v2 = v1;
  if (!isfinite(v2) || !(rmin > 0)) return SW_OK;
  double m_eff = (double)nh * (double)(w1 - w0) / x->rate_hz * 2 * x->opt.lowpass_hz;
  lag->v = v2;
  double bias = DECONV_SPEED_BIAS * v2 / sqrt(3.0);
  lag->u = sqrt(rmin / (m_eff * c) + bias * bias);
  lag->fit = true;
  return SW_OK;
}

/* The features of a failed extraction and its list of healthy channels freed; st. */
static sw_status_t discard(sw_passage_features_t *f, size_t *chs, sw_status_t st) {
  free(chs);
  sw_features_destroy(f);
  return st;
}

sw_status_t sw_extract_features(sw_ctx_t *ctx, sw_extractor_t *x, const sw_record_t *r,
                                sw_period_unit_t period_unit, sw_passage_features_t **out) {
  *out = NULL;
  const sw_feature_options_t *o = &x->opt;
  const sw_span_model_t *sp = NULL;
  sw_status_t st = check_record(ctx, x, r, &sp);
  if (st != SW_OK) return st;
  size_t n = r->n_samples, nch = x->n_strain;
  double Ts = 1.0 / x->rate_hz, L = sp->span_m;
  sw_passage_features_t *f = NULL;
  st = new_passage_features(ctx, o, r, period_unit, &f);
  if (st != SW_OK) return st;

  /* the healthy channels, the passage in the record, the strain less its trend and
   * low-passed */
  size_t *chs = NULL, nh = 0, ka = 0, kb = 0;
  st = healthy_channels(ctx, o, f, screen_channels(x, r, f), &chs, &nh);
  if (st == SW_OK) st = find_passage(ctx, x, sp, chs, nh, n, f, &ka, &kb);
  if (st == SW_OK) st = remove_trend(ctx, x, chs, nh, n, ka, kb, f);
  if (st == SW_OK) st = quasi_static_strain(ctx, x, chs, nh, n, ka, kb);
  if (st != SW_OK) return discard(f, chs, st);

  /* the train by its signature: every known train's quasi-static strain fitted to
   * the record; a good fit gives the train, its speed and entry time at once; else
   * the speed and direction from the lags between the gauges (the axle kinks when
   * those cannot tell); with the lags' speed the axles by deconvolution of the strain,
   * else from the kinks in a band that follows the speed */
  size_t w0 = ka > (size_t)(0.5 / Ts) ? ka - (size_t)(0.5 / Ts) : 0,
         w1 = kb + (size_t)(0.5 / Ts) < n ? kb + (size_t)(0.5 / Ts) : n;
  tresult_t tr;
  feat_template_search(x, sp, chs, nh, n, ka, kb, &tr);
  int have_t = tr.found && tr.resid <= tr.floor + o->train_max_resid;
  double v = tr.v;
  int dir = tr.dir;
  lag_result_t lag = {0, NAN, NAN, 0, 0, false};
  bool deconv_dyn = false;
  if (!have_t) {
    st = feat_lag_speed(ctx, x, sp, chs, nh, n, w0, w1, &lag);
    deconv_dyn = lags_uncertain(&lag);
    if (st == SW_OK) st = deconv_speed(ctx, x, sp, chs, nh, n, w0, w1, deconv_dyn, &lag);
    if (st != SW_OK) return discard(f, chs, st);
    if (lag.ok) v = lag.v, dir = lag.dir;
  }
  /* with the lags' speed (or the deconvolution's: deconv_speed) the axles by
   * deconvolution (deconv_axles); else, or when that finds fewer than two, kinks */
  size_t nd_ax = 0;
  double t_d[SW_MAX_AXLES], P_d[SW_MAX_AXLES];
  if (!have_t && lag.ok)
    st = deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, dir, v, deconv_dyn, &nd_ax, t_d, P_d, NULL);
  if (st != SW_OK) return discard(f, chs, st);
  bool deconv = nd_ax >= 2;
  if (!have_t && !deconv) {
    st = lag.ok ? feat_scale_kink_signals(ctx, x, sp, chs, nh, n, lag.v)
                : feat_kink_signals(ctx, x, sp, chs, nh, n);
    if (st != SW_OK) return discard(f, chs, st);
    if (!lag.ok) v = feat_kink_speed(x, sp, chs, nh, nch, n, w0, w1, &dir);
  }
  feat_travel_distances(x, sp, nch, dir);
  /* a measured train's kinks stand out of the noise of the quiet record before it
   * (a long train keeps the stack busy over most of its window) */
  double kink_noise = NAN;
  size_t *kchs = NULL, nk = nh;
  if (lag.ok && !deconv) {
    kchs = sw_calloc(ctx, nh, sizeof *kchs);
    if (!kchs) return discard(f, chs, SW_ENOMEM);
    nk = feat_inner_channels(x, L, chs, nh, kchs);
    kink_noise =
        feat_stack_noise(x, kchs, nk, n, w0 > (size_t)(2.0 / Ts) ? w0 - (size_t)(2.0 / Ts) : 0, w0, v);
  }
  f->speed_mps = v;
  f->direction = dir;

  /* the axles and the train, the passage's stages */
  double peak_t[SW_MAX_AXLES * 2];
  const pattern_t *bp = NULL;
  size_t np = have_t   ? axles_from_signature(x, &tr, v, f, peak_t, &bp)
              : deconv ? feat_axles_from_deconv(x, nd_ax, t_d, P_d, &v, f, peak_t, &bp)
                       : feat_axles_from_kinks(x, sp, kchs ? kchs : chs, nk, n, w0, w1, &v, kink_noise, f,
                                               peak_t, &bp);
  free(kchs);
  /* the deconvolution's loads are the measured ones */
  bool fitted = deconv;
  /* a train in no library, its axles from the kinks: refitted to the strain */
  if (!deconv && !have_t && lag.ok && !f->train[0]) {
    st = feat_refit_kink_layout(ctx, x, sp, chs, nh, n, w0, w1, dir, v, &np, peak_t, f, &fitted);
    if (st != SW_OK) return discard(f, chs, st);
  }
  /* a train in no library: its layout measured */
  int measured = !have_t && np && !f->train[0];
  if (measured) feat_measured_train(x, &lag, deconv ? "deconvolved" : fitted ? "fitted" : "from kinks", f);
  if (have_t) snprintf(f->method, sizeof f->method, "signature");
  if (!have_t && f->train[0] && !measured) snprintf(f->method, sizeof f->method, "axle pattern");
  const double *axles = passage_stages(f, bp, np, ka, kb, Ts, L, &v, peak_t);
  if (!np && lag.ok) {
    /* the lags measured the speed, but no axle stood out of the kinks: the speed
     * and direction are kept, the rest stays as for no axles */
    f->speed_mps = lag.v;
    f->speed_u_mps = lag.u;
    f->direction = lag.dir;
    snprintf(f->train, sizeof f->train, "%s", SW_TRAIN_UNKNOWN);
    snprintf(f->method, sizeof f->method, "measured: speed from %zu gauge-pair lags, no axles found",
             lag.n_pairs);
  }
  double t0 = peak_t[0];

  /* peaks, areas, profiles, the largest deflection and the gross-load index over the
   * passage (enter − 0.2 s to leave + 0.2 s) */
  size_t f0 = (size_t)fmax(0.0, floor((f->t_enter_s - 0.2) / Ts)),
         f1 = (size_t)fmin((double)n, ceil((f->t_leave_s + 0.2) / Ts));
  strain_features(x, sp, chs, nh, n, f0, f1, np, v, t0, f);
  /* not checked: an allocation failure there leaves d_max NAN (as before the stages
   * were split out of this function) */
  if (np) (void)deflection_history(ctx, sp, x, chs, nh, n, f0, f1, &f->d_max_m);
  blank_faulty_channels(f);
  /* every axle weighed, the train known or measured; the load index */
  if (np)
    st = feat_weigh_timed(ctx, x, sp, chs, nh, n, f0, f1, v, t0, dir, axles, bp, measured,
                          have_t ? tr.frozen_share : 0, f);
  if (st != SW_OK) return discard(f, chs, st);
  f->load_index = have_t     ? signature_load_index(bp, tr.lambda)
                  : measured ? mean_axle_load_kN(f)
                  : np       ? kink_load_index(x, sp, chs, nh, n, f0, f1, axles, np, v, t0, dir)
                             : NAN;

  free_vibration(x, sp, chs, nh, n, f);
  size_t k_quiet = ka > (size_t)(ACTIVITY_MARGIN_S / Ts) ? ka - (size_t)(ACTIVITY_MARGIN_S / Ts) : 0;
  aux_features(x, r, f0, f1, k_quiet, f);
  passage_temperature(x, r, f);
  if (x->fat.cap) {
    fatigue_input_t fin = {x->y, n, chs, nh, x->ch_sensor};
    st = fatigue_count(ctx, x->model->cfg, sp, &fin, &x->fat, f);
    if (st != SW_OK) return discard(f, chs, st);
  }
  free(chs);
  *out = f;
  return SW_OK;
}
