/* Design-code checks against hand-computed limits (paper Table 5, EN 1991-2). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

static const sw_code_check_t *find(const sw_code_check_t *c, size_t n, const char *code,
                                   sw_check_quantity_t q, sw_check_sense_t s) {
  for (size_t i = 0; i < n; i++)
    if (strcmp(c[i].code, code) == 0 && c[i].quantity == q && c[i].sense == s) return &c[i];
  return NULL;
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_code_table_t *t = NULL;
  CHECK(sw_code_table_load(&ctx, NULL, &t) == SW_OK);
  if (!t) {
    fprintf(stderr, "%s\n", ctx.msg);
    return check_summary();
  }
  const double L = 31.5, f1 = 8.158, d = 1.8e-3; /* the paper's healthy bridge (Table 6) */
  sw_code_check_t c[64];
  size_t n = sw_code_checks(t, L, f1, d, c, 64);
  CHECK(n >= 14);
  /* limits by hand at L = 31.5 m */
  const sw_code_check_t *k;
  k = find(c, n, "CN-300-350", SW_CHECK_FREQUENCY, SW_CHECK_AT_LEAST);
  CHECK(k && fabs(k->limit - 120.0 / 31.5) < 1e-12);
  k = find(c, n, "UIC", SW_CHECK_FREQUENCY, SW_CHECK_AT_LEAST);
  CHECK(k && fabs(k->limit - 23.58 * pow(31.5, -0.592)) < 1e-12);
  CHECK(k && fabs(k->limit - 3.0597) < 1e-3); /* EN 1991-2 §6.4.4: 3.06 Hz at 31.5 m */
  k = find(c, n, "JP-260-300", SW_CHECK_FREQUENCY, SW_CHECK_AT_LEAST);
  CHECK(k && fabs(k->limit - 80 * pow(31.5, -0.8)) < 1e-12);
  CHECK(k && fabs(k->limit - 5.06) < 0.01); /* the paper rounds 80 L^-0.8 to "5 Hz" */
  k = find(c, n, "DE", SW_CHECK_DEFLECTION, SW_CHECK_AT_MOST);
  CHECK(k && fabs(k->limit - 31.5 / 1700) < 1e-15); /* the paper's L/1700 = 0.0189 m (it writes 0.0189) */
  CHECK(k && k->pass && fabs(k->margin - (31.5 / 1700 - d) / (31.5 / 1700)) < 1e-12);
  k = find(c, n, "EN1991-2-band", SW_CHECK_FREQUENCY, SW_CHECK_AT_MOST);
  CHECK(k && fabs(k->limit - 94.76 * pow(31.5, -0.748)) < 1e-12);
  CHECK(k && fabs(k->limit - 7.18) < 0.01); /* EN 1991-2 §6.4.4: 7.18 Hz */
  CHECK(k && !k->pass && k->informative);   /* 8.158 Hz is above the band: a dynamic analysis is needed */
  /* the paper: every index is met by the healthy bridge (§4.2) */
  for (size_t i = 0; i < n; i++)
    if (!c[i].informative) CHECK(c[i].pass);
  /* a 10 m span uses the EN short-span rule 80/L */
  sw_code_check_t s[64];
  size_t ns = sw_code_checks(t, 10.0, 9.0, NAN, s, 64);
  k = find(s, ns, "EN1991-2-band", SW_CHECK_FREQUENCY, SW_CHECK_AT_LEAST);
  CHECK(k && fabs(k->limit - 8.0) < 1e-12);
  k = find(s, ns, "UIC", SW_CHECK_DEFLECTION, SW_CHECK_AT_MOST);
  CHECK(k && !k->evaluated && isnan(k->margin)); /* no deflection measured */
  /* failing values fail */
  size_t nf = sw_code_checks(t, L, 2.0, 0.03, c, 64);
  int failed = 0;
  for (size_t i = 0; i < nf; i++)
    failed += !c[i].pass;
  CHECK(failed >= 10);
  sw_code_table_destroy(t);
  /* a broken table is refused with its file and code named */
  FILE *f = fopen("/tmp/sw-codes-bad.yaml", "w");
  if (f) {
    fputs("codes:\n  - {id: X, name: x, source: s, frequency: {a: -1, b: 1}}\n", f);
    fclose(f);
    CHECK(sw_code_table_load(&ctx, "/tmp/sw-codes-bad.yaml", &t) == SW_ECONFIG);
    CHECK_CONTAINS(ctx.msg, "code X");
    remove("/tmp/sw-codes-bad.yaml");
  }
  CHECK(sw_code_table_load(&ctx, "/nonexistent/codes.yaml", &t) == SW_ENOINPUT);
  return check_summary();
}
