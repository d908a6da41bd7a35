/* What the files of the feature extraction (features*.c) share and nothing else
 * sees: the extractor's struct and its tables' types, the constants more than one of
 * them uses, and the functions one of them defines for the others (prefixed feat_;
 * each one's comment is at its definition). features.c: the extractor's life cycle
 * and tables, sw_extract_features and its stages; the train signature fit is
 * features_signature.c; a train in no library (lags, kinks, layout fit)
 * features_measured.c; its axles by deconvolution features_deconv.c; the weighing
 * and the influence-line sums features_weigh.c. */
#ifndef SW_FEATURES_PRIVATE_H
#define SW_FEATURES_PRIVATE_H

#include <stdbool.h>
#include <stddef.h>

#include "assess-private.h"
#include "sw_assess.h"
#include "sw_signal.h"

/* Grid of the tabulated influence lines (m). */
#define INFL_STEP_M 0.05
/* Sensors used in the coarse speed scan, spread over the span. */
#define COARSE_SENSORS 8
/* The quasi-static (low-passed) strain is made over the passage and this much
 * before (the noise floor is read there) and after it. */
#define LP_BEFORE_S 3.0
#define LP_AFTER_S 1.0
/* The layout fit of a measured train (measure_layout, features_measured.c, which says
 * what each is): the constants of it that the extractor and the deconvolution use too. */
#define LAYOUT_MAX_CH 4
#define LAYOUT_MIN_LOAD 0.4
#define LAYOUT_PAD_S 0.5
/* The layout fit's own low-passes, for high speeds (layout_band): lowpass_hz ·
 * LAYOUT_BAND_RATIO^k for k = 2 .. LAYOUT_BANDS + 1, those below LAYOUT_BAND_MAX of
 * the rate. */
#define LAYOUT_BANDS 3
#define LAYOUT_BAND_RATIO 1.5
#define LAYOUT_BAND_MAX 0.4

/* A known axle pattern. */
typedef struct pattern {
  char name[SW_ID_MAX];
  size_t n;
  double axle_m[SW_MAX_AXLES];
  double load_N[SW_MAX_AXLES];                              /* nominal static axle loads at normal load */
  unsigned char bogie[SW_MAX_AXLES], vehicle[SW_MAX_AXLES]; /* each axle's, 0-based over the train */
  unsigned n_vehicles;
} pattern_t;

/* A train's quasi-static strain signature at every sensor of a span as a function
 * of the distance u its first axle has travelled past the entry bearing:
 * H_s(u) = Σ_j P_j G_s(x_j(u)), for both directions. With it, the predicted strain
 * of a passage at speed v entering at t0 is H_s(v (t − t0)): one look-up. */
typedef struct tmpl {
  double u0;
  size_t n_grid;
  double *H[2]; /* [0] up (+1), [1] down (-1); n_sensors × n_grid */
} tmpl_t;

/* Influence lines of one span: static strain per newton at each sensor for a
 * load at grid point g (x = x0 + g·INFL_STEP_M). */
typedef struct span_infl {
  double x0;
  size_t n_grid;
  double *G;     /* n_sensors × n_grid */
  double temp_c; /* a calibration's weighing lines (wl): the girder temperature they hold at (NAN: not
                    known) */
} span_infl_t;

/* The nodes of a span's influence-line calibration (infl_sums). */
typedef struct il_grid {
  size_t n;
  double *x; /* local, ascending */
} il_grid_t;

struct sw_extractor {
  const sw_bridge_model_t *model;
  sw_feature_options_t opt;
  double rate_hz;
  size_t max_samples, max_ch;
  double spread_m; /* the rail's load spreading at the girder ends, ±d (deconv_line_at) */
  span_infl_t *infl;
  span_infl_t *infl_f; /* the same with frozen bearings' restraint frozen_kappa (G NULL: none) */
  double frozen_kappa;
  span_infl_t wmix; /* the weighing's lines of a frozen passage (weigh_lines_frozen): room for any span's */
  span_infl_t *wl;  /* the weighing's lines (sw_extractor_set_weighing_lines); G NULL: infl's */
  il_grid_t *ilg;   /* per span */
  pattern_t *pat;
  size_t n_pat;
  tmpl_t *tm;    /* n_spans × n_pat */
  double **tmf;  /* n_spans × n_pat × 2: tm's H on the frozen girder (infl_f), built when first
                  * needed (frozen_template); the extractor's own */
  bool borrowed; /* model tables (patterns, lines, nodes, templates) another extractor's
                  * (sw_extractor_create_like) */
  sw_filter_t *lp, *band, *act;
  double weigh_s; /* the time spent weighing (sw_extractor_weigh_seconds) */
  double infl_s;  /* ... making influence-line sums (sw_extractor_infl_seconds) */
  sw_dsfit_t *fit;
  sw_corr_t *corr; /* the deconvolution's normal equations (deconv_normal) */
  double *y, *yl, *kink, *tmp, *stack, *pred;
  double *lag;    /* the curvature second differences of the lag speed, channel-major; before
                   * them, scratch of the passage's detection (energy_activity, measure_signs) */
  double **chp;   /* max_ch channel pointers, for the trend of many channels at once */
  int *ch_sensor; /* strain channel -> span sensor index */
  size_t *rec_ch; /* strain channel -> the record's channel */
  size_t n_strain;
  double *sign;  /* strain channel: +1 when its load strain is tension, -1 compression (measured) */
  double *u;     /* travel distance of each channel's sensor from the entry bearing */
  double *lm;    /* the layout fit's parameters and normal equations (measure_layout) */
  double *resid; /* the layout fit's residuals: LAYOUT_MAX_CH × max_samples */
  double *gf;    /* the layout fit's low-passed influence lines: LAYOUT_MAX_CH × max_samples */
  double *vc;    /* the layout fit's first-mode vibration, per sample (layout_vibration) */
  sw_filter_t *fit_lp[LAYOUT_BANDS]; /* the layout fit's wider low-passes, at fit_hz */
  double fit_hz[LAYOUT_BANDS];
  size_t n_fit_bands;
  double *yf; /* the strain low-passed by one of them, channel-major (feat_lowpass_yf) */
  struct {    /* what x->yf holds while a speed search keeps it (feat_lowpass_yf) */
    const sw_filter_t *lp;
    const size_t *ch;
    size_t nc, n, a, e;
    bool keep, valid;
  } yf_is;
  fatigue_ws_t fat; /* the fatigue counting's (fatigue_count.c), with fatigue details only */
};

/* The projection off the strain mode shapes of nm modes at nc sensors: their
 * shapes Ψ (nc × nm, row-major, the caller's) and the Cholesky factor of ΨᵀΨ. */
#define PROJ_MAX_M 8
typedef struct modal_proj {
  size_t nc, nm;
  const double *Psi;
  double Lc[PROJ_MAX_M * PROJ_MAX_M];
} modal_proj_t;

/* The best fit of the known trains' signatures (feat_template_search). */
typedef struct tresult {
  int found;
  size_t pattern;
  int dir;
  double v, t0, lambda, resid; /* resid: |y − λp|² / |y|², trimmed (tfit_trimmed_resid) */
  double frozen_share;         /* b / (a + b) of a mixed fit (tfit_solve); 0 without one */
  double full;                 /* the same over all sensors: the trains are told apart by it */
  double floor;                /* the share noise alone would leave */
} tresult_t;

/* What the gauge-pair lags give: ok when at least two pairs agree. */
typedef struct lag_result {
  int ok;
  double v, u; /* speed and its standard uncertainty (m/s) */
  int dir;     /* +1 up, -1 down */
  size_t n_pairs;
  bool fit;       /* v and u the deconvolution's (feat_deconv_speed) */
  double u_pairs; /* the pairs' spread over √(their effective number): u as it was taken before the
                   * pairs' shared triplets were (combine_pair_speeds); it decides whether the
                   * modes go into the deconvolution's kernels (feat_lags_uncertain) */
} lag_result_t;

/* ---- features.c ---- */
double feat_infl_at(const span_infl_t *in, size_t j, double xx);
double feat_select_kth(double *v, size_t n, size_t k);
double feat_at(const double *y, size_t n, double t);
double feat_kink_sign(const sw_span_model_t *sp, const sw_sensor_model_t *sm);
bool feat_modal_proj_init(modal_proj_t *p, const double *Psi, size_t nc, size_t nm);
void feat_modal_proj_apply(const modal_proj_t *p, double *v, size_t stride);
double feat_dot4(const double *a, const double *b, size_t m);
/* The strain x->y of the channels ch (nc) of a record of n samples over [w0, w1) and
 * LAYOUT_PAD_S either side (within the record) low-passed by lp into x->yf. While
 * x->yf_is.keep (a speed search, whose deconvolutions low-pass the same strain at
 * every speed) a call like the last is not filtered again. */
sw_status_t feat_lowpass_yf(sw_ctx_t *ctx, sw_extractor_t *x, sw_filter_t *lp, const size_t *ch, size_t nc,
                            size_t n, size_t w0, size_t w1);
/* The layout fit's low-pass (x->fit_lp) for a measured train at v (m/s): the
 * narrowest that reaches v / axle_min_gap_m (the widest when none does); -1 where
 * lowpass_hz keeps axles axle_min_gap_m apart within twice its band, or there are
 * none. Shared by the layout fit (layout_band) and the deconvolution (deconv_band). */
int feat_fit_band(const sw_extractor_t *x, double v);
double feat_load_median(size_t na, const double *P, double *tmp);
void feat_travel_distances(sw_extractor_t *x, const sw_span_model_t *sp, size_t nch, int dir);

/* ---- features_signature.c ---- */
sw_status_t feat_build_templates(sw_ctx_t *ctx, sw_extractor_t *x);
void feat_template_search(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                          size_t n, size_t ka, size_t kb, tresult_t *res);

/* ---- features_measured.c ---- */
sw_status_t feat_kink_signals(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n);
double feat_kink_speed(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh, size_t nch,
                       size_t n, size_t w0, size_t w1, int *dir);
size_t feat_inner_channels(const sw_extractor_t *x, double L, const size_t *chs, size_t nh, size_t *out);
double feat_stack_noise(sw_extractor_t *x, const size_t *chs, size_t nh, size_t n, size_t k0, size_t k1,
                        double v);
size_t feat_axles_from_kinks(sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs, size_t nh,
                             size_t n, size_t w0, size_t w1, double *v, double noise,
                             sw_passage_features_t *f, double *peak_t, const pattern_t **bp);
size_t feat_axles_from_deconv(const sw_extractor_t *x, size_t np, const double *t_d, const double *P_d,
                              double *v, sw_passage_features_t *f, double *peak_t, const pattern_t **bp);
sw_status_t feat_lag_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                           size_t nh, size_t n, size_t w0, size_t w1, lag_result_t *res);
sw_status_t feat_scale_kink_signals(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                    const size_t *chs, size_t nh, size_t n, double v);
void feat_group_axles(double bogie_max_m, sw_passage_features_t *f);
void feat_measured_train(const sw_extractor_t *x, const lag_result_t *lag, const char *how, const double *u_t,
                         sw_passage_features_t *f);
sw_status_t feat_refit_kink_layout(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp,
                                   const size_t *chs, size_t nh, size_t n, size_t w0, size_t w1, int dir,
                                   double v, size_t *np, double *peak_t, sw_passage_features_t *f,
                                   bool *fitted);

/* ---- features_weigh.c ---- */
void feat_girder_travel(const span_infl_t *in, double L, int dir, double *lo, double *hi);
sw_status_t feat_weigh_timed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                             size_t nh, size_t n, size_t f0, size_t f1, double v, double t0, int dir,
                             const double *axle_m, const pattern_t *bp, bool measured, double phi,
                             sw_passage_features_t *f);
sw_status_t feat_layout_ssr(sw_ctx_t *ctx, const sw_extractor_t *x, const sw_span_model_t *sp,
                            const size_t *chs, size_t nh, size_t n, size_t f0, size_t f1, double v, double t0,
                            int dir, const double *axle_m, size_t na, double *ssr);

/* ---- features_deconv.c ---- */
sw_status_t feat_deconv_axles(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t w0, size_t w1, int dir, double v, bool dyn,
                              size_t *np, double *peak_t, double *load, double *tu);
bool feat_lags_uncertain(const lag_result_t *lag);
sw_status_t feat_deconv_speed(sw_ctx_t *ctx, sw_extractor_t *x, const sw_span_model_t *sp, const size_t *chs,
                              size_t nh, size_t n, size_t w0, size_t w1, bool dyn, lag_result_t *lag,
                              size_t *np_v, double *t_v, double *P_v, double *u_v);

#endif
