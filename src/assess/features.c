/* Passage features from a strain record: faulty channels, trend, the passage's
 * stages, speed (gauge-pair lags) and axles (deconvolution of the strain, or the
 * kinks the axles put into it) of a train in no library, the train
 * recognised by its axle pattern, a gross-load index, peak strains, profiles at
 * reference positions, and the first mode from the free vibration. This file holds
 * the extractor's life cycle and tables, sw_extract_features and its stages;
 * the train signature fit is features_signature.c; a train in no library (lags,
 * kinks, layout fit) features_measured.c; its axles by deconvolution
 * features_deconv.c; the weighing and the influence-line sums features_weigh.c (what
 * they share: features-private.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "features-private.h"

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
/* The first look at the sign-free activity (passage_by_energy) fits a straight line
 * through the record's ends; a quadratic drift leaves a bow over the record that can
 * stand above ACTIVITY_EDGE of a weak passage's peak (a two-car railcar at 80 m/s on
 * the preset's 32 m girder: 3.2 µε rms at the peak, the drift ±2 µε a record). When
 * that look leaves less than ACTIVITY_FIRST_QUIET of the record quiet either side, it
 * takes the passage where the activity exceeds ACTIVITY_CORE of its peak instead, and
 * the next looks fit the quadratic on what is around it. */
#define ACTIVITY_FIRST_QUIET 0.05
#define ACTIVITY_CORE 0.3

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
  sw_corr_destroy(x->corr);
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
  /* a deconvolution's kernel and grid are each within the record (deconv_grid): its
   * correlations reach three records' length at most */
  if (st == SW_OK) st = sw_corr_create(ctx, 3 * max_samples, &x->corr);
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

int feat_fit_band(const sw_extractor_t *x, double v) {
  double want = v / x->opt.axle_min_gap_m;
  if (!x->n_fit_bands || !(want > 2 * x->opt.lowpass_hz)) return -1;
  size_t b = 0;
  while (b + 1 < x->n_fit_bands && x->fit_hz[b] < want)
    b++;
  return (int)b;
}

sw_status_t feat_lowpass_yf(sw_ctx_t *ctx, sw_extractor_t *x, sw_filter_t *lp, const size_t *ch, size_t nc,
                            size_t n, size_t w0, size_t w1) {
  size_t pad = (size_t)(LAYOUT_PAD_S * x->rate_hz), a = w0 > pad ? w0 - pad : 0,
         e = w1 + pad < n ? w1 + pad : n;
  if (x->yf_is.keep && x->yf_is.valid && x->yf_is.lp == lp && x->yf_is.ch == ch && x->yf_is.nc == nc &&
      x->yf_is.n == n && x->yf_is.a == a && x->yf_is.e == e)
    return SW_OK;
  x->yf_is.valid = false;
  for (size_t q = 0; q < nc; q++) {
    double *yf = x->yf + ch[q] * n;
    memcpy(yf + a, x->y + ch[q] * n + a, (e - a) * sizeof *yf);
    sw_status_t st = sw_filter_apply(ctx, lp, yf + a, e - a);
    if (st != SW_OK) return st;
  }
  x->yf_is.lp = lp, x->yf_is.ch = ch, x->yf_is.nc = nc, x->yf_is.n = n, x->yf_is.a = a, x->yf_is.e = e;
  x->yf_is.valid = x->yf_is.keep;
  return SW_OK;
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
 * long as the activity stays above edge (ACTIVITY_EDGE) of it somewhere within the
 * next agap samples: [*ka, *kb]. Returns the peak. */
static double passage_around_peak(const double *R, size_t n, size_t agap, double edge, size_t *ka,
                                  size_t *kb) {
  size_t kmax = 0;
  for (size_t k = 0; k < n; k++)
    if (R[k] > R[kmax]) kmax = k;
  double amax = R[kmax];
  double thr = edge * amax;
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
    *amax = passage_around_peak(R, n, agap, ACTIVITY_EDGE, ka, kb);
    size_t quiet = (size_t)(ACTIVITY_FIRST_QUIET * (double)n) + margin;
    if (it == 0 && (*ka < quiet || *kb + quiet >= n))
      *amax = passage_around_peak(R, n, agap, ACTIVITY_CORE, ka, kb);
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
    passage_around_peak(R, n, agap, ACTIVITY_EDGE, &ka, &kb);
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

/* (Stage 8, the train by its signature, is feat_template_search, features_signature.c;
 * stages 9 to 11 of a train in no library are in features_measured.c, its axles by
 * deconvolution in features_deconv.c.) */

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

/* Stage 12b: the channels of other kinds than strain (displacement, temperature,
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

/* Stage 12c (the weighing, stage 13, needs it): the girder's temperature of the passage: the record header's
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
  lag_result_t lag = {0, NAN, NAN, 0, 0, false, NAN};
  bool deconv_dyn = false;
  /* with the lags' speed (or the deconvolution's: feat_deconv_speed, which may have
   * deconvolved at it already) the axles by deconvolution (feat_deconv_axles); else,
   * or when that finds fewer than two, kinks */
  size_t nd_ax = 0;
  double t_d[SW_MAX_AXLES], P_d[SW_MAX_AXLES], u_d[SW_MAX_AXLES];
  if (!have_t) {
    st = feat_lag_speed(ctx, x, sp, chs, nh, n, w0, w1, &lag);
    deconv_dyn = feat_lags_uncertain(&lag);
    if (st == SW_OK)
      st = feat_deconv_speed(ctx, x, sp, chs, nh, n, w0, w1, deconv_dyn, &lag, &nd_ax, t_d, P_d, u_d);
    if (st != SW_OK) return discard(f, chs, st);
    if (lag.ok) v = lag.v, dir = lag.dir;
  }
  if (!have_t && lag.ok && !nd_ax)
    st = feat_deconv_axles(ctx, x, sp, chs, nh, n, w0, w1, dir, v, deconv_dyn, &nd_ax, t_d, P_d, u_d);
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
  if (measured)
    feat_measured_train(x, &lag,
                        deconv   ? "deconvolved"
                        : fitted ? "fitted"
                                 : "from kinks",
                        deconv ? u_d : NULL, f);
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
  /* the other channels and the girder's temperature, which the weighing needs */
  size_t k_quiet = ka > (size_t)(ACTIVITY_MARGIN_S / Ts) ? ka - (size_t)(ACTIVITY_MARGIN_S / Ts) : 0;
  aux_features(x, r, f0, f1, k_quiet, f);
  passage_temperature(x, r, f);
  /* every axle weighed, the train known or measured, at the girder's temperature; the
   * load index */
  if (np)
    st = feat_weigh_timed(ctx, x, sp, chs, nh, n, f0, f1, v, t0, dir, axles, bp, measured,
                          have_t ? tr.frozen_share : 0, f);
  if (st != SW_OK) return discard(f, chs, st);
  f->load_index = have_t     ? signature_load_index(bp, tr.lambda)
                  : measured ? mean_axle_load_kN(f)
                  : np       ? kink_load_index(x, sp, chs, nh, n, f0, f1, axles, np, v, t0, dir)
                             : NAN;

  free_vibration(x, sp, chs, nh, n, f);
  if (x->fat.cap) {
    fatigue_input_t fin = {x->y, n, chs, nh, x->ch_sensor};
    st = fatigue_count(ctx, x->model->cfg, sp, &fin, &x->fat, f);
    if (st != SW_OK) return discard(f, chs, st);
  }
  free(chs);
  *out = f;
  return SW_OK;
}
