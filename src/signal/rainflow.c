/* Rainflow counting (ASTM E1049-85, "Standard Practices for Cycle Counting in
 * Fatigue Analysis", 5.4.4) and the turning points it counts. One pass each: the
 * turning points are kept on a stack whose ranges shrink from the bottom up, so
 * that every point is pushed once and popped at most once. */
#include <math.h>

#include "sw_signal.h"

/* Without a gate: every sample where the slope changes sign, a plateau's value once.
 * Branch-free (the sign of a noisy history's slope is a coin toss, which a branch
 * would mispredict half the time): each sample is written, and kept by the count. */
static size_t turning_ungated(const double *x, size_t n, double *tp) {
  size_t m = 1;
  tp[0] = x[0];
  if (n < 2) return m;
  double e = x[1] - x[0];
  int sp = (e > 0) - (e < 0); /* the sign of the last slope that was not flat */
  for (size_t i = 1; i + 1 < n; i++) {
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

/* With a gate: the extreme in the current direction followed (branch-free), a
 * reversal (rare) when the history has come back from it by more than the gate. */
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
  for (; i < n; i++) {
    double v = x[i];
    if (dir > 0) {
      ext = v > ext ? v : ext;
      if (ext - v > gate) tp[m++] = ext, ext = v, dir = -1;
    } else {
      ext = v < ext ? v : ext;
      if (v - ext > gate) tp[m++] = ext, ext = v, dir = 1;
    }
  }
  /* the last extreme: the samples after it lie within the gate of it */
  if (dir != 0) tp[m++] = ext;
  return m;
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

size_t sw_rainflow(const double *tp, size_t n, double *s, sw_cycle_t *cycles) {
  /* s[0..top): the points not yet counted, s[0] the starting point; the newest point
   * p is held apart until the ranges it closes are counted */
  size_t top = 0, k = 0;
  for (size_t i = 0; i < n; i++) {
    double p = tp[i];
    while (top >= 2) {
      double a = s[top - 2], b = s[top - 1];
      if (fabs(p - b) < fabs(b - a)) break;
      if (top == 2) {
        /* Y holds the starting point: half a cycle, the start moves to Y's second point */
        put(cycles, &k, a, b, 0.5);
        s[0] = b;
        top = 1;
      } else {
        put(cycles, &k, a, b, 1.0);
        top -= 2;
      }
    }
    s[top++] = p;
  }
  for (size_t j = 0; j + 1 < top; j++)
    put(cycles, &k, s[j], s[j + 1], 0.5);
  return k;
}
