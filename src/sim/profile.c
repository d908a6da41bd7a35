/* Track irregularity: a random vertical profile with a given spectrum. */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sw_sim.h"

void sw_profile_destroy(sw_profile_t *p) {
  if (!p) return;
  free(p->r_m);
  free(p);
}

sw_status_t sw_profile_create(sw_ctx_t *ctx, sw_spectrum_t spectrum, double lmin, double lmax, double s0,
                              double s1, double ds, unsigned long long seed, sw_profile_t **out) {
  *out = NULL;
  if (!(ds > 0) || !(s1 > s0) || !(lmin > 0) || !(lmax > lmin))
    return sw_fail(ctx, SW_EUSAGE, "profile: need ds > 0, s1 > s0, 0 < min wavelength < max wavelength");
  if (lmin < 2 * ds)
    return sw_fail(ctx, SW_EUSAGE, "profile: shortest wavelength %g m needs a grid finer than %g m", lmin,
                   lmin / 2);
  /* the period must hold the longest wavelength twice so its component is resolved */
  double len = fmax(s1 - s0, 2 * lmax);
  size_t n = (size_t)ceil(len / ds) + 1;
  if (n % 2) n++;
  sw_profile_t *p = sw_calloc(ctx, 1, sizeof *p);
  if (!p) return SW_ENOMEM;
  p->s0_m = s0;
  p->ds_m = ds;
  p->n = n;
  p->r_m = sw_calloc(ctx, n, sizeof(double));
  if (!p->r_m) {
    sw_profile_destroy(p);
    return SW_ENOMEM;
  }
  if (spectrum != SW_SPECTRUM_NONE) {
    size_t nc = n / 2 + 1;
    fftw_complex *X = fftw_alloc_complex(nc);
    double *x = fftw_alloc_real(n);
    if (!X || !x) {
      fftw_free(X);
      fftw_free(x);
      sw_profile_destroy(p);
      return sw_fail(ctx, SW_ENOMEM, "profile: out of memory");
    }
    fftw_plan plan = fftw_plan_dft_c2r_1d((int)n, X, x, FFTW_ESTIMATE);
    memset(X, 0, nc * sizeof *X);
    sw_rng_t rng;
    sw_rng_seed(&rng, seed);
    double dn = 1.0 / ((double)n * ds);
    for (size_t k = 1; k < nc - 1; k++) {
      double phase = 2 * SW_PI * sw_rng_uniform(&rng); /* drawn for every k: same seed, same phases */
      double f = (double)k * dn;
      if (f < 1.0 / lmax || f > 1.0 / lmin) continue;
      double A = sqrt(2 * sw_irregularity_psd(spectrum, f) * dn);
      /* FFTW's c2r sums X_k e^{+i..} + conj: X_k = (A/2) e^{iφ} gives A cos(2π n_k s + φ) */
      X[k][0] = A / 2 * cos(phase);
      X[k][1] = A / 2 * sin(phase);
    }
    fftw_execute(plan);
    memcpy(p->r_m, x, n * sizeof(double));
    fftw_destroy_plan(plan);
    fftw_free(X);
    fftw_free(x);
  }
  *out = p;
  return SW_OK;
}

void sw_profile_eval(const sw_profile_t *p, double s, double *r, double *drds) {
  double u = (s - p->s0_m) / p->ds_m;
  if (!(u >= 0) || u >= (double)(p->n - 1)) {
    *r = 0;
    *drds = 0;
    return;
  }
  size_t i = (size_t)u;
  double f = u - (double)i;
  double a = p->r_m[i], b = p->r_m[i + 1];
  *r = a + f * (b - a);
  *drds = (b - a) / p->ds_m;
}
