/* A long record -- a logger's file of an hour, holding many passages -- split into
 * its passages at the quiet gaps between them. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"

void sw_split_options_default(sw_split_options_t *o) {
  o->min_record_s = 120.0;
  o->detect_snr = 8.0;
  o->min_share = 0.02;
  o->min_rise = 0.5;
  o->gap_s = 10.0;
  o->before_s = 10.0;
  o->after_s = 12.0;
  o->base_s = 61.0;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of v[0..n) (reordered). */
static double median(double *v, size_t n) {
  qsort(v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The quiet level at window w of the window means m[0..nw): their median over the
 * 2 hb + 1 windows centred on w. Near the record's ends the windows are shifted
 * inside it, and a drift (a straight line through the medians of their first and
 * last thirds) is taken off before the median: a one-sided median of a drifting
 * record would lag it by half the window's drift. work: 2 hb + 1 values. */
static double running_base(const double *m, size_t nw, size_t w, size_t hb, double *work) {
  size_t len = 2 * hb + 1 < nw ? 2 * hb + 1 : nw;
  size_t w0 = w > hb ? w - hb : 0;
  if (w0 + len > nw) w0 = nw - len;
  double slope = 0;
  size_t third = len / 3;
  if ((w0 + hb != w) && third >= 2) {
    memcpy(work, m + w0, third * sizeof *work);
    double first = median(work, third);
    memcpy(work, m + w0 + len - third, third * sizeof *work);
    double last = median(work, third);
    slope = (last - first) / (double)(len - third);
  }
  for (size_t i = 0; i < len; i++)
    work[i] = m[w0 + i] - slope * ((double)(w0 + i) - (double)w);
  return median(work, len);
}

/* The quiet level at window w of the window means m[0..nw) once the active windows
 * are known (quiet[w] nonzero where quiet): the median of the quiet means within
 * QUIET_H windows of w; an active window's, the straight line between the nearest
 * quiet windows' on either side (the one on its side at the record's ends). A drift
 * whose slope changes (from one day's sun to a cloud) is followed closely, which a
 * wide running median is not. work: 2 QUIET_H + 1 values. */
#define QUIET_H 5
static double quiet_mean(const double *m, const unsigned char *quiet, size_t nw, size_t w, double *work) {
  size_t w0 = w > QUIET_H ? w - QUIET_H : 0, w1 = w + QUIET_H + 1 < nw ? w + QUIET_H + 1 : nw, nq = 0;
  for (size_t i = w0; i < w1; i++)
    if (quiet[i]) work[nq++] = m[i];
  return nq ? median(work, nq) : NAN;
}

static void quiet_base(const double *m, const unsigned char *quiet, size_t nw, double *base, double *work) {
  for (size_t w = 0; w < nw; w++)
    base[w] = quiet[w] ? quiet_mean(m, quiet, nw, w, work) : NAN;
  size_t prev = nw; /* the last quiet window seen */
  for (size_t w = 0; w < nw; w++) {
    if (quiet[w]) {
      prev = w;
      continue;
    }
    size_t next = w + 1;
    while (next < nw && !quiet[next])
      next++;
    for (size_t i = w; i < next; i++) {
      if (prev < nw && next < nw)
        base[i] = base[prev] + (base[next] - base[prev]) * (double)(i - prev) / (double)(next - prev);
      else
        base[i] = prev < nw ? base[prev] : next < nw ? base[next] : 0.0;
    }
    w = next - 1;
  }
}

/* The activity of every window of W samples: the root mean square over the strain
 * channels and the window's samples of the strain less its quiet level. Without
 * quiet (the first look) that level is a running median of the window means over
 * hb windows on either side (offset and thermal drift follow it; a passage of a few
 * seconds does not); with it, quiet_base. a: nw values. */
static sw_status_t window_activity(sw_ctx_t *ctx, const sw_record_t *r, size_t W, size_t nw, size_t hb,
                                   const unsigned char *quiet, double *a) {
  size_t n = r->n_samples, nc = r->n_channels, ns = 0;
  double *m = sw_calloc(ctx, nw, sizeof *m), *base = sw_calloc(ctx, nw, sizeof *base),
         *work = sw_calloc(ctx, 2 * (hb > QUIET_H ? hb : QUIET_H) + 1, sizeof *work);
  if (!m || !base || !work) {
    free(m);
    free(base);
    free(work);
    return SW_ENOMEM;
  }
  memset(a, 0, nw * sizeof *a);
  for (size_t c = 0; c < nc; c++) {
    if (r->kind[c] != SW_KIND_STRAIN) continue;
    ns++;
    for (size_t w = 0; w < nw; w++) {
      size_t k0 = w * W, k1 = k0 + W < n ? k0 + W : n;
      double s = 0;
      for (size_t k = k0; k < k1; k++)
        s += r->ue[k * nc + c];
      m[w] = s / (double)(k1 - k0);
    }
    if (quiet)
      quiet_base(m, quiet, nw, base, work);
    else
      for (size_t w = 0; w < nw; w++)
        base[w] = running_base(m, nw, w, hb, work);
    for (size_t w = 0; w < nw; w++) {
      size_t k0 = w * W, k1 = k0 + W < n ? k0 + W : n;
      double s = 0;
      for (size_t k = k0; k < k1; k++) {
        double d = r->ue[k * nc + c] - base[w];
        s += d * d;
      }
      a[w] += s / (double)(k1 - k0);
    }
  }
  for (size_t w = 0; w < nw; w++)
    a[w] = sqrt(a[w] / (double)(ns ? ns : 1));
  free(m);
  free(base);
  free(work);
  return SW_OK;
}

/* The activity above which a window is active (a: nw values; work: nw values):
 * above the quiet level (the median) by detect_snr times its spread, by min_share of
 * the largest activity (a noise-free record has no spread) and by min_rise of the
 * level (the activity of steady noise, a root mean square over thousands of values,
 * hardly spreads: a drift's small residue would stand out of it). */
static double active_threshold(const sw_split_options_t *o, const double *a, size_t nw, double *work) {
  memcpy(work, a, nw * sizeof *a);
  double level = median(work, nw), amax = work[nw - 1];
  for (size_t w = 0; w < nw; w++)
    work[w] = fabs(a[w] - level);
  double spread = 1.4826 * median(work, nw);
  return level + fmax(fmax(o->detect_snr * spread, o->min_share * (amax - level)), o->min_rise * level);
}

/* Windows this close to an active one are not quiet either (the rise and fall of a
 * passage's strain) when the quiet level is estimated again. */
#define QUIET_PAD 3

sw_status_t sw_record_split(sw_ctx_t *ctx, const sw_record_t *r, const sw_split_options_t *o,
                            sw_index_range_t **out, size_t *n_out) {
  *out = NULL;
  *n_out = 0;
  size_t n = r->n_samples;
  sw_index_range_t *seg = NULL;
  if (!((double)n / r->rate_hz > o->min_record_s)) {
    /* a record of one passage, as the simulator and most loggers write them */
    seg = sw_calloc(ctx, 1, sizeof *seg);
    if (!seg) return SW_ENOMEM;
    seg[0] = (sw_index_range_t){0, n};
    *out = seg;
    *n_out = 1;
    return SW_OK;
  }
  /* windows of one second (of whole samples: at an integer rate the windows, and so
   * the passages' starts, fall on whole seconds of the record) */
  size_t W = (size_t)llround(r->rate_hz);
  if (W < 1) W = 1;
  size_t nw = (n + W - 1) / W, hb = (size_t)(0.5 * o->base_s);
  double *a = sw_calloc(ctx, nw, sizeof *a), *sorted = sw_calloc(ctx, nw, sizeof *sorted);
  unsigned char *quiet = sw_calloc(ctx, nw, 1);
  seg = sw_calloc(ctx, nw, sizeof *seg);
  sw_status_t st = a && sorted && quiet && seg ? SW_OK : SW_ENOMEM;
  /* a first look with a wide running median for the quiet level; then the level
   * again from the windows away from what stood out, and the final look */
  double thr = 0;
  if (st == SW_OK) st = window_activity(ctx, r, W, nw, hb, NULL, a);
  if (st == SW_OK) {
    thr = active_threshold(o, a, nw, sorted);
    for (size_t w = 0; w < nw; w++)
      quiet[w] = 1;
    for (size_t w = 0; w < nw; w++)
      if (a[w] > thr)
        for (size_t i = w > QUIET_PAD ? w - QUIET_PAD : 0; i <= w + QUIET_PAD && i < nw; i++)
          quiet[i] = 0;
    st = window_activity(ctx, r, W, nw, hb, quiet, a);
  }
  free(quiet);
  if (st != SW_OK) {
    free(a);
    free(sorted);
    free(seg);
    return st;
  }
  thr = active_threshold(o, a, nw, sorted);
  /* the active windows grouped: a quiet gap shorter than gap_s joins two */
  size_t gap = (size_t)ceil(o->gap_s), ng = 0;
  size_t *ga = (size_t *)sorted, *gb = ga + nw / 2 + 1; /* sorted is free now: at most nw/2 + 1 groups */
  for (size_t w = 0; w < nw; w++) {
    if (!(a[w] > thr)) continue;
    if (ng && w - gb[ng - 1] <= gap) {
      gb[ng - 1] = w;
    } else if (ng < nw / 2 + 1) {
      ga[ng] = gb[ng] = w;
      ng++;
    }
  }
  if (ng == 0) {
    seg[0] = (sw_index_range_t){0, n}; /* no train: the extraction says so */
    ng = 1;
  } else {
    size_t before = (size_t)ceil(o->before_s), after = (size_t)ceil(o->after_s);
    for (size_t g = 0; g < ng; g++) {
      /* padded with quiet record, at most up to the middle of the gap to a neighbour */
      size_t lo = ga[g] > before ? ga[g] - before : 0, hi = gb[g] + 1 + after;
      if (g > 0) {
        size_t mid = (gb[g - 1] + 1 + ga[g]) / 2;
        if (lo < mid) lo = mid;
      }
      if (g + 1 < ng) {
        size_t mid = (gb[g] + 1 + ga[g + 1]) / 2;
        if (hi > mid) hi = mid;
      }
      seg[g].begin = lo * W;
      seg[g].end = hi * W < n ? hi * W : n;
    }
  }
  free(a);
  free(sorted);
  *out = seg;
  *n_out = ng;
  return SW_OK;
}
