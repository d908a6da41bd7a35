/* Degradation degree: the index β of the paper's §3.2, the least-squares fit of
 * β(α) against normal equations solved here by Cramer's rule, and its inverse. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

/* the paper's Eq. (10) */
static double eq10(double a) { return 0.02501 * a * a + 0.568 * a + 2.718; }

static double det3(double m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);

  /* β: a global scale of the degraded shape cancels, a local rise shows */
  double ph[5] = {1, 2, 3, 4, 2.5}, pd[5];
  for (int i = 0; i < 5; i++)
    pd[i] = 0.7 * ph[i];
  pd[2] *= 1.2;
  for (size_t j = 0; j < 5; j++)
    CHECK_ABS(sw_beta_index(ph, pd, 3, j), j == 2 ? 20.0 : 0.0, 1e-12);
  double zero[5] = {0};
  CHECK(isnan(sw_beta_index(ph, zero, 3, 2)));

  /* the reference: largest |φ| away from the flagged ones, never a faulty one */
  double x[5] = {2, 6, 10, 14, 18};
  bool fl[5] = {0, 0, 1, 0, 0}, fa[5] = {0};
  CHECK(sw_beta_reference(ph, x, fl, NULL, 5, 2.0) == 3); /* 14 m: 4 from the flagged 10 m */
  CHECK(sw_beta_reference(ph, x, fl, NULL, 5, 5.0) == 4); /* 14 m too near now; 18 m (2.5) beats 2 m (1) */
  fa[4] = 1;
  CHECK(sw_beta_reference(ph, x, fl, fa, 5, 5.0) == 0);
  CHECK(sw_beta_reference(ph, x, fl, fa, 5, 100.0) == SIZE_MAX);

  /* exact quadratic: the coefficients back, correlation 1 */
  double al[10], be[10];
  for (int i = 0; i < 10; i++)
    al[i] = 5.0 * (i + 1), be[i] = eq10(al[i]);
  sw_beta_fit_t f;
  CHECK(sw_beta_fit(&ctx, al, be, 10, 2, &f) == SW_OK);
  CHECK_ABS(f.c[0], 2.718, 1e-9);
  CHECK_ABS(f.c[1], 0.568, 1e-10);
  CHECK_ABS(f.c[2], 0.02501, 1e-12);
  CHECK_ABS(f.correlation, 1, 1e-12);
  CHECK(f.rms < 1e-9 && f.n == 10 && f.degree == 2);

  /* perturbed: the same coefficients as the normal equations (Cramer) */
  for (int i = 0; i < 10; i++)
    be[i] = eq10(al[i]) + 0.8 * sin(1.7 * i);
  CHECK(sw_beta_fit(&ctx, al, be, 10, 2, &f) == SW_OK);
  double S[5] = {0}, T[3] = {0};
  for (int i = 0; i < 10; i++)
    for (int k = 0; k < 5; k++) {
      S[k] += pow(al[i], k);
      if (k < 3) T[k] += be[i] * pow(al[i], k);
    }
  double N[3][3] = {{S[0], S[1], S[2]}, {S[1], S[2], S[3]}, {S[2], S[3], S[4]}}, D = det3(N);
  for (int k = 0; k < 3; k++) {
    double M[3][3];
    memcpy(M, N, sizeof M);
    for (int r = 0; r < 3; r++)
      M[r][k] = T[r];
    CHECK_REL(f.c[k], det3(M) / D, 1e-8);
  }
  double rr = 0;
  for (int i = 0; i < 10; i++)
    rr += pow(be[i] - (f.c[0] + f.c[1] * al[i] + f.c[2] * al[i] * al[i]), 2);
  CHECK_REL(f.rms, sqrt(rr / 10), 1e-12);
  CHECK(f.correlation > 0.99 && f.correlation < 1);

  /* linear */
  for (int i = 0; i < 10; i++)
    be[i] = 1.5 + 0.9 * al[i];
  CHECK(sw_beta_fit(&ctx, al, be, 10, 1, &f) == SW_OK);
  CHECK_ABS(f.c[0], 1.5, 1e-10);
  CHECK_ABS(f.c[1], 0.9, 1e-12);
  CHECK_ABS(f.c[2], 0, 0);
  CHECK_ABS(sw_beta_invert(&f, 1.5 + 0.9 * 17, 5, 50), 17, 1e-10);

  /* inverse of Eq. (10) over 5 … 50 %, clamped outside, refused where it falls */
  for (int i = 0; i < 10; i++)
    be[i] = eq10(al[i]);
  CHECK(sw_beta_fit(&ctx, al, be, 10, 2, &f) == SW_OK);
  for (double a = 5; a <= 50; a += 2.5)
    CHECK_ABS(sw_beta_invert(&f, eq10(a), 5, 50), a, 1e-8);
  CHECK_ABS(sw_beta_invert(&f, 0, 5, 50), 5, 0);
  CHECK_ABS(sw_beta_invert(&f, 1e3, 5, 50), 50, 0);
  sw_beta_fit_t down = {2, {10, -0.5, 0}, 1, 0, 3};
  CHECK(isnan(sw_beta_invert(&down, 5, 5, 50)));

  /* what cannot be fitted says why */
  CHECK(sw_beta_fit(&ctx, al, be, 10, 3, &f) == SW_EDATA);
  CHECK(strstr(ctx.msg, "expected 1 (linear) or 2 (quadratic)") != NULL);
  CHECK(sw_beta_fit(&ctx, al, be, 3, 2, &f) == SW_EDATA);
  CHECK(strstr(ctx.msg, "at least 4") != NULL);
  return check_summary();
}
