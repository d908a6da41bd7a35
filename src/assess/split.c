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

/* The activity of every window of W samples: the root mean square over the strain
 * channels and the window's samples of the strain less its quiet level, a running
 * median of the window means over hb windows on either side (offset and thermal
 * drift follow it; a passage of a few seconds does not). a: nw values. */
static sw_status_t window_activity(sw_ctx_t *ctx, const sw_record_t *r, size_t W, size_t nw, size_t hb,
                                   double *a) {
  size_t n = r->n_samples, nc = r->n_channels, ns = 0;
  double *m = sw_calloc(ctx, nw, sizeof *m), *base = sw_calloc(ctx, nw, sizeof *base),
         *work = sw_calloc(ctx, 2 * hb + 1, sizeof *work);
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
    for (size_t w = 0; w < nw; w++) {
      size_t w0 = w > hb ? w - hb : 0, w1 = w + hb + 1 < nw ? w + hb + 1 : nw;
      memcpy(work, m + w0, (w1 - w0) * sizeof *work);
      base[w] = median(work, w1 - w0);
    }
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
  seg = sw_calloc(ctx, nw, sizeof *seg);
  sw_status_t st = a && sorted && seg ? SW_OK : SW_ENOMEM;
  if (st == SW_OK) st = window_activity(ctx, r, W, nw, hb, a);
  if (st != SW_OK) {
    free(a);
    free(sorted);
    free(seg);
    return st;
  }
  /* active: above the quiet level by detect_snr times its spread, and by min_share
   * of the largest activity (a noise-free record has no spread) */
  memcpy(sorted, a, nw * sizeof *a);
  double level = median(sorted, nw), amax = sorted[nw - 1];
  for (size_t w = 0; w < nw; w++)
    sorted[w] = fabs(a[w] - level);
  double spread = 1.4826 * median(sorted, nw);
  double thr = level + fmax(o->detect_snr * spread, o->min_share * (amax - level));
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
