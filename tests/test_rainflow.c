/* Rainflow counting (sw_turning_points, sw_rainflow): the example of ASTM E1049-85
 * with its published cycles, sines whose cycles are known, a residue of half cycles,
 * and random histories against a deliberately simple counting written here (the
 * same rules applied by scanning the whole list again after every removal). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_core.h"
#include "sw_signal.h"

/* Counts of the cycles of ranges r (within tol), summed. */
static double count_of(const sw_cycle_t *c, size_t n, double r, double tol) {
  double s = 0;
  for (size_t i = 0; i < n; i++)
    if (fabs(c[i].range - r) <= tol) s += c[i].count;
  return s;
}

static void test_astm_example(void) {
  /* ASTM E1049-85, Fig. 6: -2, 1, -3, 5, -1, 3, -4, 4, -2; its Table 4 (rainflow):
   * range 3: 0.5 cycle, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5, none of 5 or 7 */
  const double x[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  double tp[9], w[9];
  sw_cycle_t c[9];
  size_t m = sw_turning_points(x, 9, 0, tp);
  CHECK(m == 9);
  size_t k = sw_rainflow(tp, m, w, c);
  CHECK(k == 7);
  CHECK_ABS(count_of(c, k, 3, 0), 0.5, 0);
  CHECK_ABS(count_of(c, k, 4, 0), 1.5, 0);
  CHECK_ABS(count_of(c, k, 6, 0), 0.5, 0);
  CHECK_ABS(count_of(c, k, 8, 0), 1.0, 0);
  CHECK_ABS(count_of(c, k, 9, 0), 0.5, 0);
  CHECK_ABS(count_of(c, k, 5, 0) + count_of(c, k, 7, 0), 0, 0);
  /* the whole cycle is -1 to 3 (mean 1), closed when -4 is read, after the half
   * cycles -2 to 1 and 1 to -3 */
  CHECK_ABS(c[0].range, 3, 0);
  CHECK_ABS(c[0].count, 0.5, 0);
  CHECK_ABS(c[2].range, 4, 0);
  CHECK_ABS(c[2].mean, 1, 0);
  CHECK_ABS(c[2].count, 1, 0);
}

static void test_turning_points(void) {
  const double x[] = {0, 1, 1, 2, 1, 0, 0, 3, 3};
  double tp[9];
  size_t m = sw_turning_points(x, 9, 0, tp);
  CHECK(m == 4);
  CHECK(tp[0] == 0 && tp[1] == 2 && tp[2] == 0 && tp[3] == 3);
  /* a gate of 1.5: the dip from 2 to 1 is no reversal, nor a rise of 1 */
  const double y[] = {0, 2, 1, 4, 0.5, 1.5, -1, 0};
  m = sw_turning_points(y, 8, 1.5, tp);
  /* 0, 4, -1: the end (0) within the gate of the last extreme, which is the last point */
  CHECK(m == 3);
  CHECK(tp[0] == 0 && tp[1] == 4 && tp[2] == -1);
  /* flat: one point, no cycles */
  const double z[] = {2, 2, 2};
  CHECK(sw_turning_points(z, 3, 0, tp) == 1);
}

/* A sine of amplitude A over N whole periods from phase 0: turning points 0, A, -A,
 * ..., -A, 0; N - 1/2 cycles of range 2A (2N - 1 halves: the starting point moves
 * with every peak) and one of range A (the two ends). */
static void test_sine(void) {
  const double A = 37.5, fs = 400;
  const size_t N = 12, n = N * 400 + 1;
  double *x = malloc(n * sizeof *x), *tp = malloc(n * sizeof *tp), *w = malloc(n * sizeof *w);
  sw_cycle_t *c = malloc(n * sizeof *c);
  for (size_t i = 0; i < n; i++)
    x[i] = A * sin(2 * SW_PI * (double)i / fs);
  size_t m = sw_turning_points(x, n, 0, tp);
  CHECK(m == 2 * N + 2);
  size_t k = sw_rainflow(tp, m, w, c);
  CHECK_ABS(count_of(c, k, 2 * A, 1e-9), (double)N - 0.5, 0);
  CHECK_ABS(count_of(c, k, A, 1e-9), 1.0, 0);
  double total = 0;
  for (size_t i = 0; i < k; i++)
    total += c[i].count;
  CHECK_ABS(total, (double)N + 0.5, 0);
  free(x);
  free(tp);
  free(w);
  free(c);
}

/* A history whose every range is larger than the one before: no whole cycle, every
 * range half a cycle (the residue of the standard's step 6). */
static void test_residue(void) {
  double x[40], tp[40], w[40];
  sw_cycle_t c[40];
  for (size_t i = 0; i < 40; i++)
    x[i] = (i % 2 ? -1.0 : 1.0) * (double)(i + 1);
  size_t m = sw_turning_points(x, 40, 0, tp);
  CHECK(m == 40);
  size_t k = sw_rainflow(tp, m, w, c);
  CHECK(k == 39);
  for (size_t i = 0; i < k; i++)
    CHECK(c[i].count == 0.5);
  /* the ranges 3, 5, ..., 79 */
  CHECK_ABS(c[0].range, 3, 0);
  CHECK_ABS(c[38].range, 79, 0);
}

/* The counting by hand's rules on a plain list: find the first place where a range
 * is at least the one before it; count the one before (half a cycle if it starts at
 * the list's first point, which then goes; a whole one otherwise, both its points
 * go); start over. What is left: half cycles. */
static size_t brute_rainflow(const double *tp, size_t n, sw_cycle_t *c) {
  double *l = malloc((n ? n : 1) * sizeof *l);
  memcpy(l, tp, n * sizeof *l);
  size_t len = n, k = 0;
  for (;;) {
    size_t at = 0;
    for (size_t j = 2; j < len && !at; j++)
      if (fabs(l[j] - l[j - 1]) >= fabs(l[j - 1] - l[j - 2])) at = j;
    if (!at) break;
    double a = l[at - 2], b = l[at - 1];
    c[k].range = fabs(a - b), c[k].mean = (a + b) / 2;
    if (at == 2) {
      c[k++].count = 0.5;
      memmove(l, l + 1, (len - 1) * sizeof *l);
      len -= 1;
    } else {
      c[k++].count = 1;
      memmove(l + at - 2, l + at, (len - at) * sizeof *l);
      len -= 2;
    }
  }
  for (size_t j = 0; j + 1 < len; j++) {
    c[k].range = fabs(l[j] - l[j + 1]), c[k].mean = (l[j] + l[j + 1]) / 2;
    c[k++].count = 0.5;
  }
  free(l);
  return k;
}

static int cmp_cycle(const void *pa, const void *pb) {
  const sw_cycle_t *a = pa, *b = pb;
  if (a->range != b->range) return a->range < b->range ? -1 : 1;
  if (a->mean != b->mean) return a->mean < b->mean ? -1 : 1;
  return (a->count > b->count) - (a->count < b->count);
}

static void test_random_against_brute_force(void) {
  unsigned long long s = 0x9E3779B97F4A7C15ull;
  size_t histories = 0, cycles = 0, equal = 0;
  for (int h = 0; h < 400; h++) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    size_t n = 2 + (size_t)(s >> 33) % 400;
    double *x = malloc(n * sizeof *x), *tp = malloc(n * sizeof *tp), *w = malloc(n * sizeof *w);
    sw_cycle_t *c1 = malloc(n * sizeof *c1), *c2 = malloc(n * sizeof *c2);
    double walk = 0;
    for (size_t i = 0; i < n; i++) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      /* whole numbers, so that ties (equal ranges, plateaus) happen; a random walk for
       * half the histories, noise for the others */
      double r = (double)((s >> 40) % 21) - 10.0;
      walk = h % 2 ? walk + r : r;
      x[i] = walk;
    }
    double gate = h % 3 == 0 ? 2.5 : 0;
    size_t m = sw_turning_points(x, n, gate, tp);
    size_t k1 = sw_rainflow(tp, m, w, c1), k2 = brute_rainflow(tp, m, c2);
    qsort(c1, k1, sizeof *c1, cmp_cycle);
    qsort(c2, k2, sizeof *c2, cmp_cycle);
    bool same = k1 == k2;
    for (size_t i = 0; same && i < k1; i++)
      same = c1[i].range == c2[i].range && c1[i].mean == c2[i].mean && c1[i].count == c2[i].count;
    CHECK(same);
    /* turning points alternate: every range of them is above the gate */
    bool alternating = true;
    for (size_t i = 2; i < m; i++)
      alternating &= (tp[i] - tp[i - 1]) * (tp[i - 1] - tp[i - 2]) < 0;
    for (size_t i = 1; i < m; i++)
      alternating &= fabs(tp[i] - tp[i - 1]) > gate;
    CHECK(alternating);
    /* every point of the history but the ends' half ranges is counted: the counts'
     * ranges sum to half the total variation of the turning points, twice */
    double var = 0, counted = 0;
    for (size_t i = 1; i < m; i++)
      var += fabs(tp[i] - tp[i - 1]);
    for (size_t i = 0; i < k1; i++)
      counted += c1[i].range * 2 * c1[i].count;
    CHECK_ABS(counted, var, 1e-9 * (var + 1));
    histories++, cycles += k1, equal += same;
    free(x);
    free(tp);
    free(w);
    free(c1);
    free(c2);
  }
  printf("rainflow: %zu random histories, %zu cycle entries, %zu equal to the simple counting\n", histories,
         cycles, equal);
}

/* The turning points without a gate by their definition, one sample at a time: a
 * sample is kept when its slope's sign is the opposite of the last slope that was
 * not flat (a NaN slope counts as flat); the last sample when it differs from the
 * last point kept. */
static size_t simple_turning(const double *x, size_t n, double *tp) {
  if (n == 0) return 0;
  size_t m = 0;
  tp[m++] = x[0];
  int sp = 0;
  for (size_t i = 0; i + 1 < n; i++) {
    double d = x[i + 1] - x[i];
    int sd = d > 0 ? 1 : d < 0 ? -1 : 0;
    if (i > 0 && sd != 0 && sp != 0 && sd != sp) tp[m++] = x[i];
    if (sd != 0) sp = sd;
  }
  if (n > 1 && x[n - 1] != tp[m - 1]) tp[m++] = x[n - 1];
  return m;
}

/* The stack counting of ASTM E1049-85 5.4.4 written plainly: read a point, then
 * while there are three points compare X (the newest range) with Y (the one
 * before); X >= Y counts Y (half a cycle, and the starting point goes, if Y holds
 * it; else a whole cycle, its two points go). */
static size_t simple_rainflow(const double *tp, size_t n, sw_cycle_t *c) {
  double *s = malloc((n ? n : 1) * sizeof *s);
  size_t top = 0, k = 0;
  for (size_t i = 0; i < n; i++) {
    s[top++] = tp[i];
    while (top >= 3) {
      double X = fabs(s[top - 1] - s[top - 2]), Y = fabs(s[top - 2] - s[top - 3]);
      if (X < Y) break;
      double a = s[top - 3], b = s[top - 2];
      c[k].range = fabs(a - b), c[k].mean = 0.5 * (a + b);
      if (top == 3) {
        c[k++].count = 0.5;
        s[0] = s[1], s[1] = s[2], top = 2;
      } else {
        c[k++].count = 1;
        s[top - 3] = s[top - 1], top -= 2;
      }
    }
  }
  for (size_t j = 0; j + 1 < top; j++) {
    c[k].range = fabs(s[j] - s[j + 1]), c[k].mean = 0.5 * (s[j] + s[j + 1]);
    c[k++].count = 0.5;
  }
  free(s);
  return k;
}

/* Many random histories of random lengths (0 to 5000): noise, random walks and
 * plateaus, in whole numbers of a few values (ties of ranges, equal neighbours) or
 * in doubles of every bit; turning points against the definition, bit for bit, and
 * the counting against the plain one: the same cycles in the same order, and the
 * same multiset (sorted) as well. */
static void test_random_against_simple(void) {
  unsigned long long s = 0xD1B54A32D192ED03ull;
  size_t histories = 0, same_tp = 0, same_order = 0, same_set = 0;
  const size_t nmax = 5000;
  double *x = malloc(nmax * sizeof *x), *tp1 = malloc(nmax * sizeof *tp1), *tp2 = malloc(nmax * sizeof *tp2),
         *w = malloc(nmax * sizeof *w);
  sw_cycle_t *c1 = malloc(nmax * sizeof *c1), *c2 = malloc(nmax * sizeof *c2);
#define NEXT() (s = s * 6364136223846793005ull + 1442695040888963407ull, s >> 11)
  for (int h = 0; h < 3000; h++) {
    size_t n = (size_t)(NEXT() % (nmax + 1));
    if (h % 7 == 0) n %= 40; /* many short ones */
    int kind = (int)(NEXT() % 4);
    unsigned vals = 2 + (unsigned)(NEXT() % 12);
    unsigned flat = (unsigned)(NEXT() % 4); /* a plateau sample one in 2..4, or none */
    double walk = 0;
    for (size_t i = 0; i < n; i++) {
      double r = kind == 3 ? ((double)NEXT() / 9007199254740992.0 - 0.5) * 1e3 : (double)(NEXT() % vals);
      if (kind == 1) r = walk += r - (double)(vals / 2);
      if (kind == 2) r = 50 * sin(0.01 * (double)i) + r;
      if (flat && i > 0 && NEXT() % (flat + 1) == 0) r = x[i - 1];
      x[i] = r;
    }
    size_t m1 = sw_turning_points(x, n, 0, tp1), m2 = simple_turning(x, n, tp2);
    bool st = m1 == m2 && (m1 == 0 || memcmp(tp1, tp2, m1 * sizeof *tp1) == 0);
    CHECK(st);
    size_t k1 = sw_rainflow(tp1, m1, w, c1), k2 = simple_rainflow(tp1, m1, c2);
    bool so = k1 == k2 && (k1 == 0 || memcmp(c1, c2, k1 * sizeof *c1) == 0);
    CHECK(so);
    qsort(c1, k1, sizeof *c1, cmp_cycle);
    qsort(c2, k2, sizeof *c2, cmp_cycle);
    bool ss = k1 == k2 && (k1 == 0 || memcmp(c1, c2, k1 * sizeof *c1) == 0);
    CHECK(ss);
    histories++, same_tp += st, same_order += so, same_set += ss;
  }
#undef NEXT
  /* NaN samples: passed over as flat, as the definition has it */
  const double nan = NAN;
  const double y[] = {0, 2, nan, 1, 3, nan, nan, 0, 4, 1, 5, 2, 6, 3, 7, 4, 8, 5, nan};
  size_t m1 = sw_turning_points(y, 19, 0, tp1), m2 = simple_turning(y, 19, tp2);
  CHECK(m1 == m2);
  bool nan_same = m1 == m2;
  for (size_t i = 0; nan_same && i < m1; i++)
    nan_same = tp1[i] == tp2[i] || (isnan(tp1[i]) && isnan(tp2[i]));
  CHECK(nan_same);
  printf("rainflow: %zu random histories (0 to %zu samples): turning points equal %zu, cycles in the same "
         "order %zu, same multiset %zu\n",
         histories, nmax, same_tp, same_order, same_set);
  free(x);
  free(tp1);
  free(tp2);
  free(w);
  free(c1);
  free(c2);
}

/* The edges: no sample, one, two; equal neighbours (plateaus at the ends, equal
 * ranges, which close: X >= Y). */
static void test_edges(void) {
  double tp[16], w[16];
  sw_cycle_t c[16];
  const double one[] = {3}, two[] = {1, 3}, flat2[] = {3, 3};
  CHECK(sw_turning_points(one, 0, 0, tp) == 0);
  CHECK(sw_turning_points(one, 0, 1, tp) == 0);
  CHECK(sw_rainflow(tp, 0, w, c) == 0);
  CHECK(sw_turning_points(one, 1, 0, tp) == 1 && tp[0] == 3);
  CHECK(sw_turning_points(one, 1, 1, tp) == 1 && tp[0] == 3);
  CHECK(sw_rainflow(tp, 1, w, c) == 0);
  /* two samples: both kept, one half cycle; equal ones are one point */
  CHECK(sw_turning_points(two, 2, 0, tp) == 2 && tp[0] == 1 && tp[1] == 3);
  CHECK(sw_rainflow(tp, 2, w, c) == 1);
  CHECK(c[0].range == 2 && c[0].mean == 2 && c[0].count == 0.5);
  CHECK(sw_turning_points(two, 2, 1, tp) == 2 && tp[1] == 3);
  CHECK(sw_turning_points(two, 2, 2.5, tp) == 1 && tp[0] == 1);
  CHECK(sw_turning_points(flat2, 2, 0, tp) == 1 && tp[0] == 3);
  /* plateaus at both ends and on top */
  const double p[] = {1, 1, 2, 2, 2, 1, 1};
  CHECK(sw_turning_points(p, 7, 0, tp) == 3);
  CHECK(tp[0] == 1 && tp[1] == 2 && tp[2] == 1);
  /* equal ranges: 0 2 0 2 closes each as it is read, the start moving on */
  const double e[] = {0, 2, 0, 2};
  CHECK(sw_turning_points(e, 4, 0, tp) == 4);
  CHECK(sw_rainflow(tp, 4, w, c) == 3);
  CHECK(count_of(c, 3, 2, 0) == 1.5);
  /* a stack deeper than three, an equal range closed (2-8 by 8-2), then a cascade
   * read at -1: 2-8, 1-9, and 0-10 as a half cycle, the start moving to 10 */
  const double d[] = {0, 10, 1, 9, 2, 8, 2, 8, -1};
  size_t m = sw_turning_points(d, 9, 0, tp);
  CHECK(m == 9);
  size_t k = sw_rainflow(tp, m, w, c);
  CHECK(k == 5);
  CHECK(c[0].range == 6 && c[0].mean == 5 && c[0].count == 1);
  CHECK(c[1].range == 6 && c[1].mean == 5 && c[1].count == 1);
  CHECK(c[2].range == 8 && c[2].mean == 5 && c[2].count == 1);
  CHECK(c[3].range == 10 && c[3].mean == 5 && c[3].count == 0.5);
  CHECK(c[4].range == 11 && c[4].mean == 4.5 && c[4].count == 0.5);
  double total = 0;
  for (size_t i = 0; i < k; i++)
    total += c[i].range * 2 * c[i].count;
  double var = 0;
  for (size_t i = 1; i < m; i++)
    var += fabs(tp[i] - tp[i - 1]);
  CHECK_ABS(total, var, 0);
}

int main(void) {
  test_astm_example();
  test_turning_points();
  test_sine();
  test_residue();
  test_edges();
  test_random_against_brute_force();
  test_random_against_simple();
  return check_summary();
}
