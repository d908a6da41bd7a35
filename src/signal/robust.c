/* Median and median absolute deviation: the period summaries must not move with a
 * passage or two whose fit went astray. */
#include <math.h>
#include <stdlib.h>

#include "sw_signal.h"

double sw_median_sort(double *v, size_t n) {
  if (n == 0) return NAN;
  sw_sort_doubles(v, n);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double sw_mad_sigma(double *v, size_t n, double m) {
  if (n < 2) return 0;
  for (size_t i = 0; i < n; i++)
    v[i] = fabs(v[i] - m);
  /* 1 / Φ⁻¹(3/4): the MAD of a normal distribution is 0.6745 σ */
  return 1.482602218505602 * sw_median_sort(v, n);
}
