/* Rainflow counting (ASTM E1049-85, "Standard Practices for Cycle Counting in
 * Fatigue Analysis", 5.4.4) and the turning points it counts. One pass each: the
 * turning points are kept on a stack whose ranges shrink from the bottom up, so
 * that every point is pushed once and popped at most once. */
#include <math.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sw_signal.h"

/* Without a gate: every sample where the slope changes sign, a plateau's value once.
 * Branch-free (the sign of a noisy history's slope is a coin toss, which a branch
 * would mispredict half the time): each sample is written, and kept by the count.
 * Eight samples at a time, their slopes' signs as bits: when none of the eight
 * slopes is flat (or NaN) and the last slope before them was not flat, a sample is
 * a turning point when its slope's sign differs from the one before; otherwise the
 * eight are scanned one by one, the sign of the last slope that was not flat kept. */
static size_t turning_ungated(const double *x, size_t n, double *tp) {
  size_t m = 1;
  tp[0] = x[0];
  if (n < 2) return m;
  double e = x[1] - x[0];
  int sp = (e > 0) - (e < 0); /* the sign of the last slope that was not flat */
  size_t i = 1;
  for (; i + 8 < n; i += 8) {
    unsigned up = 0, moves = 0;
#if defined(__SSE2__)
    const __m128d zero = _mm_setzero_pd();
    for (unsigned j = 0; j < 8; j += 2) {
      __m128d d = _mm_sub_pd(_mm_loadu_pd(x + i + j + 1), _mm_loadu_pd(x + i + j));
      __m128d gt = _mm_cmpgt_pd(d, zero);
      up |= (unsigned)_mm_movemask_pd(gt) << j;
      moves |= (unsigned)_mm_movemask_pd(_mm_or_pd(gt, _mm_cmplt_pd(d, zero))) << j;
    }
#else
    for (unsigned j = 0; j < 8; j++) {
      double d = x[i + j + 1] - x[i + j];
      up |= (unsigned)(d > 0) << j;
      moves |= (unsigned)(d > 0 || d < 0) << j;
    }
#endif
    if (moves == 0xffu && sp) {
      unsigned turn = up ^ ((up << 1) | (unsigned)(sp > 0));
      for (unsigned j = 0; j < 8; j++) {
        tp[m] = x[i + j];
        m += (turn >> j) & 1u;
      }
      sp = (up >> 7) ? 1 : -1;
      continue;
    }
    for (unsigned j = 0; j < 8; j++) {
      double d = x[i + j + 1] - x[i + j];
      int sd = (d > 0) - (d < 0);
      tp[m] = x[i + j];
      m += (size_t)(sd * sp < 0);
      sp = sd ? sd : sp;
    }
  }
  for (; i + 1 < n; i++) {
    double d = x[i + 1] - x[i];
    int sd = (d > 0) - (d < 0);
    tp[m] = x[i];
    m += (size_t)(sd * sp < 0);
    sp = sd ? sd : sp;
  }
  /* the last sample, when the history moved at all since the last turning point */
  tp[m] = x[n - 1];
  m += (size_t)(x[n - 1] != tp[m - 1]);
  return m;
}

#if defined(__SSE2__)
/* The gated scan past the first reversal, without a branch a sample (a reversal
 * comes every few samples of a noisy history, at random). The history is looked at
 * in the current direction: y = v, or -v when going down (the sign bit flipped,
 * which is exact), so that one rule serves both ways: the extreme E is the largest
 * y since the last reversal, and the history reverses at y when E - y > gate; the
 * extreme is written anyway and kept by the count. A NaN sample is passed over as
 * by the plain scan (no comparison with it holds). */
static size_t gated_run(const double *x, size_t n, size_t i, int dir, double ext, double gate, double *tp,
                        size_t m) {
  const __m128d sb = _mm_set_sd(-0.0), g = _mm_set_sd(gate);
  __m128d sgn = dir > 0 ? _mm_setzero_pd() : sb;
  __m128d E = _mm_xor_pd(_mm_set_sd(ext), sgn);
  for (; i < n; i++) {
    __m128d y = _mm_xor_pd(_mm_load_sd(x + i), sgn);
    __m128d r = _mm_cmpgt_sd(_mm_sub_sd(E, y), g);
    E = _mm_max_sd(y, E); /* y > E ? y : E */
    _mm_store_sd(tp + m, _mm_xor_pd(E, sgn));
    m += (size_t)(_mm_movemask_pd(r) & 1);
    /* at a reversal: the other direction, from y */
    sgn = _mm_xor_pd(sgn, _mm_and_pd(r, sb));
    E = _mm_or_pd(_mm_and_pd(r, _mm_xor_pd(y, sb)), _mm_andnot_pd(r, E));
  }
  /* the last extreme: the samples after it lie within the gate of it */
  tp[m++] = _mm_cvtsd_f64(_mm_xor_pd(E, sgn));
  return m;
}
#else
/* The gated scan past the first reversal: one loop a direction, so that each sample
 * costs one branch (taken at a reversal) and the extreme is followed without one. */
static size_t gated_run(const double *x, size_t n, size_t i, int dir, double ext, double gate, double *tp,
                        size_t m) {
  if (dir < 0) goto down;
up:
  for (; i < n; i++) {
    double v = x[i];
    ext = v > ext ? v : ext;
    if (ext - v > gate) {
      tp[m++] = ext, ext = v, i++;
      goto down;
    }
  }
  goto end;
down:
  for (; i < n; i++) {
    double v = x[i];
    ext = v < ext ? v : ext;
    if (v - ext > gate) {
      tp[m++] = ext, ext = v, i++;
      goto up;
    }
  }
end:
  /* the last extreme: the samples after it lie within the gate of it */
  tp[m++] = ext;
  return m;
}
#endif

/* With a gate: the extreme in the current direction followed, a reversal when the
 * history has come back from it by more than the gate. */
static size_t turning_gated(const double *x, size_t n, double gate, double *tp) {
  size_t m = 0;
  tp[m++] = x[0];
  size_t i = 1;
  /* the first move beyond the gate sets the direction */
  int dir = 0;
  double ext = x[0];
  for (; i < n && !dir; i++) {
    if (x[i] - tp[0] > gate)
      dir = 1, ext = x[i];
    else if (tp[0] - x[i] > gate)
      dir = -1, ext = x[i];
  }
  if (dir == 0) return m;
  return gated_run(x, n, i, dir, ext, gate, tp, m);
}

size_t sw_turning_points(const double *x, size_t n, double gate, double *tp) {
  if (n == 0) return 0;
  return gate > 0 ? turning_gated(x, n, gate, tp) : turning_ungated(x, n, tp);
}

static inline void put(sw_cycle_t *c, size_t *k, double a, double b, double count) {
  c[*k].range = fabs(a - b);
  c[*k].mean = 0.5 * (a + b);
  c[*k].count = count;
  (*k)++;
}

/* A choice between doubles without a branch: compilers turn `c ? x : y` on doubles
 * into one, which a coin-toss condition mispredicts half the time. The condition
 * is "x not below y", so that (as ever here) a range compared with a NaN closes. */
#if defined(__SSE2__)
typedef __m128d sw_mask_t;
static inline sw_mask_t mask_nlt(double x, double y) { return _mm_cmpnlt_sd(_mm_set_sd(x), _mm_set_sd(y)); }
static inline size_t mask_bit(sw_mask_t m) { return (size_t)(_mm_movemask_pd(m) & 1); }
static inline double pick(sw_mask_t m, double x, double y) {
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(m, _mm_set_sd(x)), _mm_andnot_pd(m, _mm_set_sd(y))));
}
#else
typedef int sw_mask_t;
static inline sw_mask_t mask_nlt(double x, double y) { return !(x < y); }
static inline size_t mask_bit(sw_mask_t m) { return (size_t)m; }
static inline double pick(sw_mask_t m, double x, double y) { return m ? x : y; }
#endif

size_t sw_rainflow(const double *tp, size_t n, double *s, sw_cycle_t *cycles) {
  /* s[0..top): the points not yet counted, s[0] the starting point. The newest point
   * p is held apart until the ranges it closes are counted. */
  size_t top = 0, k = 0;
  /* with top >= 3, also in registers: b = s[top - 1], a = s[top - 2], c = s[top - 3]
   * and Y = |b - a|, the range the next point's is compared with */
  double a = 0, b = 0, c = 0, Y = 0;
  for (size_t i = 0; i < n; i++) {
    double p = tp[i];
    if (top >= 3) {
      /* The first comparison without a branch: the cycle is written anyway and kept
       * by the count, the stack shrinks by two or not. Y cannot hold the starting
       * point here. What the next comparison needs is ready on both ways, so that
       * only the choice between them waits for this one. */
      double X = fabs(p - b), Z = fabs(p - c);
      sw_mask_t cl = mask_nlt(X, Y);
      cycles[k].range = Y;
      cycles[k].mean = 0.5 * (a + b);
      cycles[k].count = 1.0;
      size_t closed = mask_bit(cl);
      k += closed;
      double d = s[top >= 4 ? top - 4 : 0];
      double nb = pick(cl, c, b), na = pick(cl, d, a);
      top -= 2 * closed;
      /* a further cycle closed by p (rare; when none was, this repeats the comparison
       * above and fails): counted by the rules in full below */
      if (top < 2 || fabs(p - nb) < fabs(nb - na)) {
        s[top++] = p;
        /* the stack now ends na, nb, p (top >= 2; c = na is of use only when top >= 3) */
        c = na;
        a = nb;
        b = p;
        Y = pick(cl, Z, X);
        continue;
      }
      b = nb;
      a = na;
    } else if (top >= 1) {
      b = s[top - 1];
      a = top >= 2 ? s[top - 2] : b;
    }
    while (top >= 2 && !(fabs(p - b) < fabs(b - a))) {
      if (top == 2) {
        /* Y holds the starting point: half a cycle, the start moves to Y's second point */
        put(cycles, &k, a, b, 0.5);
        s[0] = b;
        top = 1;
      } else {
        put(cycles, &k, a, b, 1.0);
        top -= 2;
        b = s[top - 1];
        a = top >= 2 ? s[top - 2] : b;
      }
    }
    s[top++] = p;
    if (top >= 3) {
      b = p;
      a = s[top - 2];
      c = s[top - 3];
      Y = fabs(b - a);
    }
  }
  for (size_t j = 0; j + 1 < top; j++)
    put(cycles, &k, s[j], s[j + 1], 0.5);
  return k;
}
