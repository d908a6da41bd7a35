/* Tests of the model module: the finite-element span against closed forms of the
 * Euler-Bernoulli beam (frequencies, static deflection with and without overhangs),
 * eigenvector properties, the sensor strain operator, the layered section from a hand
 * calculation, damage zones, and the preset's calibration. No expected number here
 * comes from the program's own output. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"

static sw_config_t *load(const char *yaml) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_status_t st = sw_config_load_string(&ctx, yaml, strlen(yaml), "test", &cfg);
  if (st != SW_OK) fprintf(stderr, "config does not load: %s\n", ctx.msg);
  CHECK(st == SW_OK);
  return cfg;
}

static sw_bridge_model_t *build(const sw_config_t *cfg, const sw_cfg_damage_t *extra, size_t n_extra) {
  if (!cfg) return NULL;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_bridge_model_t *m = NULL;
  sw_status_t st = sw_bridge_model_create(&ctx, cfg, extra, n_extra, &m);
  if (st != SW_OK) fprintf(stderr, "model does not build: %s\n", ctx.msg);
  CHECK(st == SW_OK);
  return m;
}

/* Index of the node at x, or (size_t)-1. Nodes at mesh points are placed exactly
 * (bearings, sensors, zone edges) or by division of an interval: 1e-9 m is far below
 * any element length and far above rounding of coordinates of tens of metres. */
static size_t node_at(const sw_span_model_t *s, double x) {
  for (size_t i = 0; i < s->n_nodes; i++)
    if (fabs(s->x_node[i] - x) < 1e-9) return i;
  return (size_t)-1;
}

static double max_element(const sw_span_model_t *s) {
  double h = 0;
  for (size_t e = 0; e < s->n_elem; e++)
    h = fmax(h, s->x_node[e + 1] - s->x_node[e]);
  return h;
}

/* ---- a uniform span: one rectangular plate, no overhang ---- */

/* Rectangle 1.0 m wide, 2.0 m tall, E = 3e10 Pa: I = b t^3 / 12 = 2/3 m^4, so
 * EI = 2e10 N m^2 before the stiffness factor 1.5, 3e10 after. Neutral axis at
 * mid-height: y_b = 1.0 m. Mass 1e4 kg/m. */
#define U_L 30.0
#define U_MU 1.0e4
#define U_EI (1.5 * 3.0e10 * 1.0 * 2.0 * 2.0 * 2.0 / 12.0)
#define U_YB 1.0
#define U_SECTION                                                                                            \
  "bridge:\n"                                                                                                \
  "  name: uniform\n"                                                                                        \
  "  section:\n"                                                                                             \
  "    plates:\n"                                                                                            \
  "      - {name: block, role: bottom, width_m: 1.0, thickness_m: 2.0, z_m: 1.0, E_Pa: 3.0e10}\n"            \
  "    mass_kg_m: 10000\n"                                                                                   \
  "    damping_ratio: 0.02\n"                                                                                \
  "    stiffness_factor: 1.5\n"

static const char uniform_yaml[] =
    U_SECTION "  spans:\n"
              "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding}}\n"
              "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding},\n"
              "       stiffness_factor: 3.0, mass_kg_m: 5000, damping_ratio: 0.05}\n"
              "mesh: {max_element_m: 0.5, modes: 10}\n";

/* Exact deflections of a simply supported beam (w down, loads down). */
static double w_uniform(double q, double L, double EI, double x) {
  return q * x * (L * L * L - 2 * L * x * x + x * x * x) / (24 * EI); /* Roark, Table 8.1 case 2e */
}
static double w_point(double P, double a, double L, double EI, double x) {
  /* load at a from the left end, b = L - a; for x <= a: P b x (L^2 - b^2 - x^2) / 6 L EI */
  double b = L - a;
  if (x <= a) return P * b * x * (L * L - b * b - x * x) / (6 * L * EI);
  double xr = L - x;
  return P * a * xr * (L * L - a * a - xr * xr) / (6 * L * EI);
}

/* Hermite beam elements with consistent loads are nodally exact for a prismatic
 * Euler-Bernoulli beam (Tong 1969): the nodal values of w and dw/dx equal the exact
 * ones for any load. What remains is the rounding of a Cholesky solve of ~120
 * equations with condition number ~(L/h)^4 ~ 1e7: 1e-9 relative leaves a margin. */
#define NODAL_EXACT 1e-9

static void check_nodal(const sw_span_model_t *s, const double *u, double (*exact)(double), double scale) {
  int bad = 0;
  for (size_t i = 0; i < s->n_nodes; i++) {
    double x = s->x_node[i], w = sw_span_deflection(s, u, x), we = exact(x);
    if (!(fabs(w - we) <= NODAL_EXACT * fmax(fabs(we), 1e-3 * scale))) {
      if (bad++ < 3) fprintf(stderr, "  node x = %g: w = %.17g, exact %.17g\n", x, w, we);
    }
  }
  CHECK(bad == 0);
}

static double g_q, g_P, g_a, g_L, g_EI;
static double ex_uniform(double x) { return w_uniform(g_q, g_L, g_EI, x); }
static double ex_point(double x) { return w_point(g_P, g_a, g_L, g_EI, x); }

static void test_uniform_span(void) {
  sw_config_t *cfg = load(uniform_yaml);
  sw_bridge_model_t *m = build(cfg, NULL, 0);
  if (!m) {
    sw_config_destroy(cfg);
    return;
  }
  const sw_span_model_t *s = sw_bridge_span(m, 1);
  CHECK(s != NULL && sw_bridge_span(m, 0) == NULL && sw_bridge_span(m, 3) == NULL);
  CHECK(s->n_elem == 60 && s->n_nodes == 61);
  CHECK(node_at(s, U_L / 2) != (size_t)-1);
  CHECK(max_element(s) <= 0.5 + 1e-12);
  CHECK_REL(s->healthy.EI_Nm2, U_EI, 1e-14);
  CHECK_REL(s->healthy.z_na_m, U_YB, 1e-14);
  CHECK(s->overhang_start_m == 0 && s->overhang_end_m == 0);
  /* bearings remove the two end deflections: 2 DOF per node minus 2 */
  CHECK(s->n_dof == 2 * s->n_nodes - 2);
  CHECK(s->n_modes == 10);

  /* Frequencies: f_n = (n^2 pi / 2L^2) sqrt(EI/mu). The consistent-mass Hermite
   * element converges from above (Rayleigh-Ritz) with a relative error of order
   * (n pi h / L)^4 / 2880: 1.6e-6 for n = 5 and h = L/60, so 0.1 % (the brief) is
   * loose and 1e-5 still has a margin of 6. */
  for (unsigned n = 1; n <= 5; n++) {
    double fe = n * n * SW_PI / (2 * U_L * U_L) * sqrt(U_EI / U_MU);
    CHECK_REL(s->freq_hz[n - 1], fe, 1e-3);
    CHECK_REL(s->freq_hz[n - 1], fe, 1e-5);
    CHECK(s->freq_hz[n - 1] >= fe * (1 - 1e-12));
    CHECK_REL(s->omega_rad_s[n - 1], 2 * SW_PI * fe, 1e-5);
  }
  for (size_t r = 1; r < s->n_modes; r++)
    CHECK(s->freq_hz[r] > s->freq_hz[r - 1]);

  /* Span 2 overrides stiffness factor (3.0 instead of 1.5) and mass (5000 instead of
   * 1e4): f scales by sqrt(2 * 2) = 2. Same mesh, so only rounding differs: an
   * eigenvalue carries about eps * lambda_max / lambda_1 ~ 1e-16 * 1e8 relative. */
  const sw_span_model_t *s2 = sw_bridge_span(m, 2);
  CHECK_REL(s2->freq_hz[0], 2 * s->freq_hz[0], 1e-7);
  CHECK_REL(s2->healthy.EI_Nm2, 2 * U_EI, 1e-14);
  CHECK(s2->mass_kg_m == 5000 && s2->damping_ratio == 0.05 && s2->stiffness_factor == 3.0);
  CHECK(s->mass_kg_m == U_MU && s->damping_ratio == 0.02 && s->stiffness_factor == 1.5);

  size_t n = s->n_dof, nm = s->n_modes;
  double *f = calloc(n, sizeof *f), *u = calloc(n, sizeof *u);
  double *t = calloc(n, sizeof *t);

  /* Uniform load: 5 q L^4 / 384 EI at mid-span, the exact curve at every node, and
   * the end slope q L^3 / 24 EI. */
  g_q = 2.0e5, g_L = U_L, g_EI = U_EI;
  sw_span_add_uniform_load(s, g_q, f);
  double sum = 0;
  for (size_t i = 0; i < s->n_nodes; i++)
    if (s->dof[2 * i] >= 0) sum += f[s->dof[2 * i]];
  /* consistent loads of the interior nodes carry qL minus the halves of the two end
   * elements that go straight into the bearings */
  CHECK_REL(sum, g_q * (U_L - 0.5), 1e-12);
  sw_span_static(s, f, u);
  double wmid = 5 * g_q * pow(U_L, 4) / (384 * U_EI);
  CHECK_REL(sw_span_deflection(s, u, U_L / 2), wmid, NODAL_EXACT);
  check_nodal(s, u, ex_uniform, wmid);
  CHECK_REL(sw_span_slope(s, u, 0.0), g_q * pow(U_L, 3) / (24 * U_EI), NODAL_EXACT);
  CHECK_REL(sw_span_slope(s, u, U_L), -g_q * pow(U_L, 3) / (24 * U_EI), NODAL_EXACT);
  CHECK_ABS(sw_span_deflection(s, u, 0.0), 0.0, 1e-15);
  /* in place (u and f alias) gives the same */
  memset(t, 0, n * sizeof *t);
  sw_span_add_uniform_load(s, g_q, t);
  sw_span_static(s, t, t);
  double dmax = 0;
  for (size_t i = 0; i < n; i++)
    dmax = fmax(dmax, fabs(t[i] - u[i]));
  CHECK(dmax == 0);

  /* Point load at mid-span: P L^3 / 48 EI, and the exact curve. */
  g_P = 1.0e6, g_a = U_L / 2;
  memset(f, 0, n * sizeof *f);
  sw_span_add_point_load(s, g_a, g_P, f);
  sw_span_static(s, f, u);
  double wp = g_P * pow(U_L, 3) / (48 * U_EI);
  CHECK_REL(sw_span_deflection(s, u, U_L / 2), wp, NODAL_EXACT);
  check_nodal(s, u, ex_point, wp);
  /* ... off-centre at a node and between nodes: nodal exactness holds for both */
  double at[2] = {7.5, 7.3};
  for (int k = 0; k < 2; k++) {
    g_a = at[k];
    memset(f, 0, n * sizeof *f);
    sw_span_add_point_load(s, g_a, g_P, f);
    sw_span_static(s, f, u);
    check_nodal(s, u, ex_point, wp);
  }
  /* a force over a bearing goes into it */
  memset(f, 0, n * sizeof *f);
  sw_span_add_point_load(s, 0.0, g_P, f);
  sw_span_add_point_load(s, U_L, g_P, f);
  dmax = 0;
  for (size_t i = 0; i < n; i++)
    dmax = fmax(dmax, fabs(f[i]));
  CHECK(dmax == 0);

  /* M-orthonormality: LAPACK dsygvd returns Z' M Z = I to rounding (~n eps). */
  double orth = 0;
  for (size_t a = 0; a < nm; a++) {
    for (size_t b = 0; b < nm; b++) {
      double acc = 0;
      for (size_t i = 0; i < n; i++) {
        double Mb = 0;
        for (size_t j = 0; j < n; j++)
          Mb += s->M[j * n + i] * s->phi[b * n + j];
        acc += s->phi[a * n + i] * Mb;
      }
      orth = fmax(orth, fabs(acc - (a == b ? 1.0 : 0.0)));
    }
  }
  CHECK(orth < 1e-10);
  if (!(orth < 1e-10)) fprintf(stderr, "  max |phi'M phi - I| = %g\n", orth);

  /* Eigen-residual ||K phi - w^2 M phi|| / ||K phi||: a backward-stable solver leaves a
   * residual of about eps ||K|| ||phi||, and ||K phi|| = lambda ||M phi||, so the ratio
   * is about eps * lambda_max / lambda. For Hermite elements lambda_max ~ 720 EI /
   * (mu h^4) against lambda_1 = pi^4 EI / (mu L^4): a ratio ~1e8, so ~2e-8 for mode 1.
   * 1e-6 leaves a margin; a wrong mode (a swapped column, a lost sign) gives O(1). */
  double worst = 0;
  for (size_t r = 0; r < nm; r++) {
    double lam = s->omega_rad_s[r] * s->omega_rad_s[r], num = 0, den = 0;
    for (size_t i = 0; i < n; i++) {
      double Kp = 0, Mp = 0;
      for (size_t j = 0; j < n; j++) {
        Kp += s->K[j * n + i] * s->phi[r * n + j];
        Mp += s->M[j * n + i] * s->phi[r * n + j];
      }
      num += (Kp - lam * Mp) * (Kp - lam * Mp);
      den += Kp * Kp;
    }
    worst = fmax(worst, sqrt(num / den));
  }
  CHECK(worst < 1e-6);
  if (!(worst < 1e-6)) fprintf(stderr, "  worst eigen-residual %g\n", worst);

  /* K and M symmetric, as assembled */
  double asym = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < i; j++)
      asym = fmax(asym, fabs(s->K[j * n + i] - s->K[i * n + j]) + fabs(s->M[j * n + i] - s->M[i * n + j]));
  CHECK(asym == 0);

  /* Mode 1 is sin(pi x / L) with unit modal mass: integral mu phi^2 = 1 gives the
   * amplitude sqrt(2 / (mu L)); sign convention: positive (down) at mid-span. The
   * FE mode differs from the exact one by O((h/L)^4): 1e-5 relative is generous. */
  double A = sqrt(2 / (U_MU * U_L)), sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < s->n_nodes; i++) {
    double x = s->x_node[i], p = sw_span_deflection(s, s->phi, x), e = sin(SW_PI * x / U_L);
    sxy += p * e, sxx += p * p, syy += e * e;
  }
  CHECK(sxy * sxy / (sxx * syy) > 0.99999);
  CHECK_REL(sw_span_deflection(s, s->phi, U_L / 2), A, 1e-5);
  /* mode 2 is antisymmetric: zero at mid-span, its largest deflection positive */
  CHECK_ABS(sw_span_deflection(s, s->phi + n, U_L / 2), 0.0, 1e-8 * A);
  CHECK_REL(fmax(sw_span_deflection(s, s->phi + n, U_L / 4), sw_span_deflection(s, s->phi + n, 3 * U_L / 4)),
            A, 1e-4);

  free(f);
  free(u);
  free(t);
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* ---- overhangs ---- */

/* A girder 32 m long on a 30 m span: a = 1 m each side, uniform q on the whole girder.
 * Superposition: the span carries q (5qL^4/384EI down at mid-span) and the two
 * overhangs put hogging moments M0 = q a^2 / 2 at the bearings. Equal end moments on
 * a simply supported beam give EI w'' = M0 (w down), w = M0 x (x - L) / 2EI: up by
 * M0 L^2 / 8EI = 24 q a^2 L^2 / 384 EI at mid-span. Together
 *   w(L/2) = q L^2 (5 L^2 - 24 a^2) / (384 EI),
 * and along the span w(x) = w_uniform(x) + M0 x (x - L) / (2 EI). At the bearing the
 * slope is theta0 = q L^3 / 24EI - M0 L / 2EI; the overhang tip moves by -a theta0
 * (rigid rotation, up) plus the cantilever's own q a^4 / 8EI (down). */
static void test_overhangs(void) {
  static const char yaml[] =
      U_SECTION "  spans:\n"
                "    - {length_m: 32, span_m: 30, bearings: {start: fixed, end: sliding}}\n"
                "mesh: {max_element_m: 0.5, modes: 4}\n";
  sw_config_t *cfg = load(yaml);
  sw_bridge_model_t *m = build(cfg, NULL, 0);
  if (!m) {
    sw_config_destroy(cfg);
    return;
  }
  const sw_span_model_t *s = &m->spans[0];
  const double L = 30, a = 1, q = 2.0e5, EI = U_EI, M0 = q * a * a / 2;
  CHECK(s->overhang_start_m == a && s->overhang_end_m == a);
  CHECK(s->x_node[0] == -a && s->x_node[s->n_nodes - 1] == L + a);
  CHECK(node_at(s, 0.0) != (size_t)-1 && node_at(s, L) != (size_t)-1 && node_at(s, L / 2) != (size_t)-1);
  /* every node free except the two bearing deflections */
  CHECK(s->n_dof == 2 * s->n_nodes - 2);
  double *f = calloc(s->n_dof, sizeof *f);
  sw_span_add_uniform_load(s, q, f);
  sw_span_static(s, f, f);
  CHECK_REL(sw_span_deflection(s, f, L / 2), q * L * L * (5 * L * L - 24 * a * a) / (384 * EI), NODAL_EXACT);
  int bad = 0;
  for (size_t i = 0; i < s->n_nodes; i++) {
    double x = s->x_node[i];
    if (x < 0 || x > L) continue;
    double we = w_uniform(q, L, EI, x) + M0 * x * (x - L) / (2 * EI);
    if (!(fabs(sw_span_deflection(s, f, x) - we) <=
          NODAL_EXACT * fmax(fabs(we), 1e-3 * fabs(w_uniform(q, L, EI, L / 2)))))
      bad++;
  }
  CHECK(bad == 0);
  double theta0 = q * L * L * L / (24 * EI) - M0 * L / (2 * EI);
  double tip = -a * theta0 + q * a * a * a * a / (8 * EI);
  CHECK(tip < 0); /* the tips rise */
  CHECK_REL(sw_span_slope(s, f, 0.0), theta0, NODAL_EXACT);
  CHECK_REL(sw_span_deflection(s, f, -a), tip, NODAL_EXACT);
  CHECK_REL(sw_span_deflection(s, f, L + a), tip, NODAL_EXACT);
  free(f);

  /* line geometry: a single girder, its bearing a from its start */
  CHECK(m->line_length_m == 32.0);
  CHECK(s->line_start_m == a);
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* ---- sensor strain operator ---- */

/* Sensors S01..S30 on the soffit of span 1 at 0.3 + k m (as in the preset), a 2 m
 * long-gauge sensor L11 centred on S11 (its ends fall on the sensor nodes at 9.3 and
 * 11.3 m), T16 on the fibre 1.5 m above the soffit, and on span 2, whose fixed bearing
 * is at its end, R05 4.3 m from the fixed bearing. */
static void append(char **buf, size_t *len, size_t *cap, const char *s) {
  size_t n = strlen(s);
  if (*len + n + 1 > *cap) {
    *cap = 2 * (*len + n + 1);
    *buf = realloc(*buf, *cap);
  }
  memcpy(*buf + *len, s, n + 1);
  *len += n;
}

static char *sensor_yaml(void) {
  char *buf = NULL, line[256];
  size_t len = 0, cap = 0;
  append(&buf, &len, &cap,
         U_SECTION "  spans:\n"
                   "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding}}\n"
                   "    - {length_m: 30, span_m: 30, bearings: {start: sliding, end: fixed}}\n"
                   "mesh: {max_element_m: 0.5, modes: 6}\n"
                   "sensors:\n");
  for (int k = 0; k < 30; k++) {
    snprintf(line, sizeof line, "  - {id: S%02d, span: 1, x_m: %.1f, fibre: bottom, gauge_m: 0.1}\n", k + 1,
             0.3 + k);
    append(&buf, &len, &cap, line);
  }
  append(&buf, &len, &cap,
         "  - {id: L11, span: 1, x_m: 10.3, fibre: bottom, gauge_m: 2.0}\n"
         "  - {id: T16, span: 1, x_m: 15.3, fibre: \"1.5\", gauge_m: 0.1}\n"
         "  - {id: R05, span: 2, x_m: 4.3}\n");
  return buf;
}

static void test_sensor_strain(void) {
  char *yaml = sensor_yaml();
  sw_config_t *cfg = load(yaml);
  free(yaml);
  sw_bridge_model_t *m = build(cfg, NULL, 0);
  if (!m) {
    sw_config_destroy(cfg);
    return;
  }
  const sw_span_model_t *s = &m->spans[0];
  const double L = U_L, EI = U_EI, q = 2.0e5;
  CHECK(s->n_sensors == 32 && m->spans[1].n_sensors == 1 && m->n_sensors == 33);
  for (size_t j = 0; j < s->n_sensors; j++)
    CHECK(node_at(s, s->sensors[j]->x_m) != (size_t)-1);
  CHECK(max_element(s) <= 0.5 + 1e-12);

  double *u = calloc(s->n_dof, sizeof *u);
  sw_span_add_uniform_load(s, q, u);
  sw_span_static(s, u, u);
  /* Exact: epsilon = M y / EI, tension positive, y = z_na - z_fibre, with the gauge
   * mean of M = q x (L - x) / 2 over [x - g/2, x + g/2]: q/2 (x (L - x) - g^2/12).
   *
   * FE: nodal w and theta are exact, but the strain operator takes the slope at the
   * gauge ends inside elements, where the Hermite cubic misses the quartic exact
   * deflection by e = (q / 24EI) xi^2 (h - xi)^2 (xi from the element's left node;
   * the quartic term q x^4 / 24EI is all the cubic cannot follow). Its slope error
   * e' = (q / 12EI) xi (h - xi)(h - 2 xi). With the sensor on a node between elements
   * hL and hR and its gauge ends g/2 into them, the operator (theta(b) - theta(a))/g
   * is off by
   *   d_eps = y q / (24 EI) [(hR - g/2)(hR - g) + (hL - g/2)(hL - g)],
   * at most y q (h - g/2)(h - g) / 12EI = 5e-9 for h = 0.5 m, g = 0.1 m: 1.3e-4 of
   * the mid-span strain, 3e-3 of the strain at 0.3 m. That bound is the tolerance.
   * (A mesh with nodes at the gauge ends too has hL = hR = g/2 and d_eps = 0.) The
   * exact d_eps is checked as well, to rounding: elements of 0.05 m (gauge halves)
   * next to 0.5 m ones raise the condition number of K to ~1e11 and leave ~3e-9 of
   * the largest slope in every nodal slope; over a 0.1 m gauge that is up to 5e-8 of
   * the strain (measured), over the 2 m of L11 4e-8. 5e-7 leaves a margin of 10 for
   * another LAPACK and is still far below any error of the operator itself. */
#define STRAIN_ROUNDING 5e-7
  int within = 0, predicted = 0, positive = 0, n_bottom = 0;
  for (size_t j = 0; j < s->n_sensors; j++) {
    const sw_sensor_model_t *sen = s->sensors[j];
    double x = sen->x_m, g = sen->gauge_m, y = s->healthy.z_na_m - sen->fibre_z_m;
    double eps = sw_span_sensor_strain(s, j, u);
    double exact = y / EI * q / 2 * (x * (L - x) - g * g / 12);
    size_t i = node_at(s, x);
    if (strcmp(sen->id, "L11") == 0) {
      /* gauge ends on nodes: slopes exact there, and so the mean strain */
      CHECK_REL(eps, exact, STRAIN_ROUNDING);
      CHECK_REL(exact, U_YB / EI * q / 2 * (10.3 * 19.7 - 4.0 / 12), 1e-15);
      continue;
    }
    if (i == (size_t)-1 || i == 0 || i + 1 >= s->n_nodes) {
      CHECK(!"sensor centre on an interior node");
      continue;
    }
    double hL = s->x_node[i] - s->x_node[i - 1], hR = s->x_node[i + 1] - s->x_node[i];
    double d = y * q / (24 * EI) * ((hR - g / 2) * (hR - g) + (hL - g / 2) * (hL - g));
    double bound = fabs(y) * q * (0.5 - g / 2) * (0.5 - g) / (12 * EI);
    /* the bound is attained where hL = hR = 0.5 m: allow rounding on top */
    if (fabs(eps - exact) <= bound + STRAIN_ROUNDING * fabs(exact))
      within++;
    else
      fprintf(stderr, "  %s: |eps - exact| = %.3g > bound %.3g\n", sen->id, fabs(eps - exact), bound);
    if (fabs(eps - (exact + d)) <= STRAIN_ROUNDING * fabs(exact))
      predicted++;
    else
      fprintf(stderr, "  %s: eps %.17g, exact %.17g + predicted FE error %.3g\n", sen->id, eps, exact, d);
    if (strcmp(sen->id, "T16") == 0) {
      /* 1.5 m above the soffit is 0.5 m above the neutral axis: compression */
      CHECK(eps < 0);
      CHECK_REL(y, -0.5, 1e-14);
    } else {
      n_bottom++;
      if (eps > 0) positive++;
    }
  }
  CHECK(within == 31);
  CHECK(predicted == 31);
  CHECK(positive == 30 && n_bottom == 30);

  /* Strain mode shape of mode 1 at the soffit sensors: -y w'' of sin(pi x/L) is
   * y (pi/L)^2 sin(pi x/L) > 0 (sign fixed by the deflection convention). The gauge
   * mean of sin over 0.1 m differs from its centre value by (pi g / L)^2 / 24 ~ 5e-6:
   * shape MAC > 0.9999 and amplitude y (pi/L)^2 sqrt(2/(mu L)) to 1e-3. */
  double sxy = 0, sxx = 0, syy = 0;
  int pos = 0;
  size_t nm = s->n_modes;
  const double amp = U_YB * (SW_PI / L) * (SW_PI / L) * sqrt(2 / (U_MU * L));
  for (size_t j = 0; j < 30; j++) {
    double e = s->mode_strain[j * nm], w = sin(SW_PI * s->sensors[j]->x_m / L);
    sxy += e * w, sxx += e * e, syy += w * w;
    if (e > 0) pos++;
    if (strcmp(s->sensors[j]->id, "S15") == 0) CHECK_REL(e, amp * sin(SW_PI * 14.3 / L), 1e-3);
    /* and it is the operator applied to the mode */
    CHECK_REL(e, sw_span_sensor_strain(s, j, s->phi), 1e-14);
    /* the displacement mode shape at the sensor */
    CHECK_REL(s->mode_disp[j * nm], sqrt(2 / (U_MU * L)) * w, 1e-4);
  }
  CHECK(sxy * sxy / (sxx * syy) > 0.9999);
  CHECK(pos == 30);
  free(u);

  /* Span 2 has its fixed bearing at the end: R05, 4.3 m from it, is at local
   * x = 30 - 4.3 = 25.7. A point load P at local x = 5 gives M = P 5 (L - x) / L on
   * [5, L], linear, so its gauge mean is the centre value; no distributed load, so the
   * exact w is cubic in every element and the Hermite slopes are exact. */
  const sw_span_model_t *s2 = &m->spans[1];
  CHECK(!s2->fixed_at_start);
  CHECK(s2->n_sensors == 1);
  const sw_sensor_model_t *r = s2->sensors[0];
  CHECK_STR(r->id, "R05");
  CHECK(r->x_fixed_m == 4.3);
  CHECK_REL(r->x_m, 25.7, 1e-15);
  CHECK(r->gauge_m == 0.1 && r->fibre_z_m == 0.0 && r->index == 32);
  CHECK_REL(sw_span_local_x(s2, 4.3), 25.7, 1e-15);
  CHECK(sw_span_local_x(s, 4.3) == 4.3);
  double *u2 = calloc(s2->n_dof, sizeof *u2);
  const double P = 1e6;
  sw_span_add_point_load(s2, 5.0, P, u2);
  sw_span_static(s2, u2, u2);
  CHECK_REL(sw_span_sensor_strain(s2, 0, u2), U_YB * P * 5.0 * (L - 25.7) / (L * EI), STRAIN_ROUNDING);
  free(u2);

  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* ---- the layered section ---- */

/* The preset's plates (assets/presets/yang-zhuang.yaml), written out here. */
static const sw_cfg_plate_t preset_plates[3] = {
    {"top slab", SW_PLATE_TOP, 12.0, 0.353, 2.8735, 3.55e10},
    {"webs", SW_PLATE_WEB, 1.274, 2.409, 1.4925, 3.55e10},
    {"bottom slab", SW_PLATE_BOTTOM, 5.5, 0.288, 0.144, 3.55e10},
};

/* Hand calculation, all plates E = 3.55e10 Pa:
 *   plate    A = b t (m^2)   A z (m^3)      b t^3/12 (m^4)
 *   top      4.236           12.172146      0.043987
 *   webs     3.069066         4.580581      1.484221
 *   bottom   1.584            0.228096      0.010949
 *   sum      8.889066        16.980823
 * z_na = 16.980823 / 8.889066 = 1.910305 m (the published centroid 1.91 m; 1.14 m
 * below the deck of 3.05 m). Parallel axis, A (z - z_na)^2: top 3.929930, webs
 * 0.535738, bottom 4.941813; I = 0.043987 + 1.484221 + 0.010949 + 9.407481 =
 * 10.946638 m^4 (published 10.947), EI = 3.886057e11 N m^2.
 *
 * Bottom slab at half modulus (transformed width 2.75 m): A = 8.097066,
 * A z = 16.866775, z_na = 2.083072 m; I_transformed = 0.043987 + 4.236 (0.790428)^2 +
 * 1.484221 + 3.069066 (0.590572)^2 + 0.005474 + 0.792 (1.939072)^2 = 8.228570 m^4,
 * EI = 2.921142e11 N m^2: -24.83 %. Bottom-fibre strain per unit moment y_b / EI:
 * 1.910305 / 3.886057e11 = 4.915792e-12 healthy, 2.083072 / 2.921142e11 =
 * 7.131020e-12 degraded: +45.06 %. */
static void test_section(void) {
  sw_cfg_plate_t plates[3];
  memcpy(plates, preset_plates, sizeof plates);
  sw_cfg_section_t sec = {.plates = plates,
                          .plates_count = 3,
                          .mass_kg_m = 35000,
                          .damping_ratio = 0.02,
                          .stiffness_factor = 2.392};
  sw_section_props_t p, d, f;
  sw_section_compute(&sec, 1.0, 1.0, &p);
  /* the table's 6-7 digits: 2e-6 relative */
  CHECK_REL(p.EA_N, 3.55e10 * 8.889066, 1e-12);
  CHECK_REL(p.z_na_m, 1.910305, 2e-6);
  CHECK_REL(p.EI_Nm2 / 3.55e10, 10.946638, 2e-6);
  CHECK_REL(p.EI_Nm2, 3.886057e11, 2e-6);
  CHECK_REL(p.bottom_fibre_m, p.z_na_m, 1e-15);
  CHECK_REL(p.height_m, 3.05, 1e-12);
  /* against the published section properties (the standard 32 m PC box girder of the
   * Beijing–Shanghai line, as a public 3×32 m train–bridge code gives them), which the plates were
   * chosen to reproduce: A 8.889 m^2, I 10.947 m^4, centroid 1.91 m */
  CHECK_REL(p.EA_N / 3.55e10, 8.889, 1e-4);
  CHECK_REL(p.EI_Nm2 / 3.55e10, 10.947, 1e-4);
  CHECK_ABS(p.z_na_m, 1.91, 0.005);
  /* the same again in full precision, written plate by plate */
  {
    double A1 = 12.0 * 0.353, A2 = 1.274 * 2.409, A3 = 5.5 * 0.288;
    double zna = (A1 * 2.8735 + A2 * 1.4925 + A3 * 0.144) / (A1 + A2 + A3);
    double I = 12.0 * pow(0.353, 3) / 12 + A1 * pow(2.8735 - zna, 2) + 1.274 * pow(2.409, 3) / 12 +
               A2 * pow(1.4925 - zna, 2) + 5.5 * pow(0.288, 3) / 12 + A3 * pow(0.144 - zna, 2);
    CHECK_REL(p.z_na_m, zna, 1e-13);
    CHECK_REL(p.EI_Nm2, 3.55e10 * I, 1e-13);
  }
  /* the stiffness factor scales EI only */
  sw_section_compute(&sec, 1.0, 2.392, &f);
  CHECK_REL(f.EI_Nm2, 2.392 * p.EI_Nm2, 1e-15);
  CHECK(f.z_na_m == p.z_na_m && f.EA_N == p.EA_N);

  sw_section_compute(&sec, 0.5, 1.0, &d);
  CHECK_REL(d.z_na_m, 2.083072, 2e-6);
  CHECK_REL(d.EI_Nm2, 2.921142e11, 2e-6);
  CHECK_REL(d.EA_N, 3.55e10 * 8.097066, 1e-12);
  double dEI = d.EI_Nm2 / p.EI_Nm2 - 1,
         dstrain = (d.bottom_fibre_m / d.EI_Nm2) / (p.bottom_fibre_m / p.EI_Nm2) - 1;
  CHECK_ABS(dEI, -0.2483, 1e-4);
  CHECK_ABS(dstrain, 0.4506, 1e-4);
  /* the moduli of the other plates are untouched by the bottom factor */
  plates[2].role = SW_PLATE_OTHER;
  sw_section_compute(&sec, 0.5, 1.0, &d);
  CHECK_REL(d.EI_Nm2, p.EI_Nm2, 1e-15);

  /* the preset holds exactly these plates */
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  CHECK(cfg->bridge.section.plates_count == 3);
  for (unsigned i = 0; i < 3 && i < cfg->bridge.section.plates_count; i++) {
    const sw_cfg_plate_t *a = &cfg->bridge.section.plates[i], *b = &preset_plates[i];
    CHECK_STR(a->name, b->name);
    CHECK(a->role == b->role && a->width_m == b->width_m && a->thickness_m == b->thickness_m &&
          a->z_m == b->z_m && a->E_Pa == b->E_Pa);
  }
  sw_config_destroy(cfg);
}

/* ---- the preset, damage zones, the mesh ---- */

static char *preset_with_damage(const char *zone) {
  const sw_asset_t *a = sw_asset_find("presets/yang-zhuang.yaml");
  CHECK(a != NULL);
  if (!a) return NULL;
  const char *hole = strstr((const char *)a->data, "damage: []");
  CHECK(hole != NULL);
  if (!hole) return NULL;
  size_t head = (size_t)(hole - (const char *)a->data), tail = a->size - head - strlen("damage: []");
  char *out = malloc(a->size + strlen(zone) + 16);
  memcpy(out, a->data, head);
  size_t n = head + (size_t)sprintf(out + head, "damage:\n  - %s", zone);
  memcpy(out + n, hole + strlen("damage: []"), tail);
  out[n + tail] = '\0';
  return out;
}

static void check_sensor_spacing(const sw_span_model_t *s, double hmax) {
  /* at least two elements between neighbouring sensors, none longer than hmax */
  int bad = 0;
  for (size_t j = 1; j < s->n_sensors; j++) {
    size_t a = node_at(s, s->sensors[j - 1]->x_m), b = node_at(s, s->sensors[j]->x_m);
    if (a == (size_t)-1 || b == (size_t)-1 || (a > b ? a - b : b - a) < 2) bad++;
  }
  CHECK(bad == 0);
  CHECK(max_element(s) <= hmax + 1e-12);
}

/* Exact first frequency of a simply supported beam of uniform mass made of uniform
 * segments (EI_k over length l_k), by transfer matrices of the Euler-Bernoulli
 * equation EI w'''' = mu omega^2 w on the state (w, w', M = EI w'', Q = EI w''') and
 * bisection on the determinant of the two end conditions w(L) = M(L) = 0 for the
 * unknowns w'(0), Q(0) (Pestel & Leckie 1963). An independent method, not FE. */
typedef struct seg {
  double EI, l;
} seg_t;

static double tm_det(const seg_t *sg, size_t n, double mu, double omega) {
  double P[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (size_t k = 0; k < n; k++) {
    double EI = sg[k].EI, b = pow(mu * omega * omega / EI, 0.25), x = b * sg[k].l;
    double S = (cosh(x) + cos(x)) / 2, T = (sinh(x) + sin(x)) / 2, U = (cosh(x) - cos(x)) / 2,
           V = (sinh(x) - sin(x)) / 2;
    double F[4][4] = {{S, T / b, U / (b * b * EI), V / (b * b * b * EI)},
                      {b * V, S, T / (b * EI), U / (b * b * EI)},
                      {EI * b * b * U, EI * b * V, S, T / b},
                      {EI * b * b * b * T, EI * b * b * U, b * V, S}};
    double R[4][4];
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < 4; j++) {
        R[i][j] = 0;
        for (int q = 0; q < 4; q++)
          R[i][j] += F[i][q] * P[q][j];
      }
    memcpy(P, R, sizeof P);
  }
  return P[0][1] * P[2][3] - P[0][3] * P[2][1];
}

static double tm_f1(const seg_t *sg, size_t n, double mu, double f_lo, double f_hi) {
  double a = 2 * SW_PI * f_lo, b = 2 * SW_PI * f_hi, da = tm_det(sg, n, mu, a);
  CHECK((da > 0) != (tm_det(sg, n, mu, b) > 0)); /* one root bracketed */
  for (int it = 0; it < 200; it++) {
    double c = (a + b) / 2, dc = tm_det(sg, n, mu, c);
    if ((dc > 0) == (da > 0)) {
      a = c;
      da = dc;
    } else {
      b = c;
    }
  }
  return (a + b) / (4 * SW_PI);
}

/* The preset's section, with the girder as long as the span (no overhang). */
static const char plain_preset_yaml[] =
    "bridge:\n"
    "  name: plain\n"
    "  section:\n"
    "    plates:\n"
    "      - {name: top slab, role: top, width_m: 12.0, thickness_m: 0.353, z_m: 2.8735, E_Pa: 3.55e10}\n"
    "      - {name: webs, role: web, width_m: 1.274, thickness_m: 2.409, z_m: 1.4925, E_Pa: 3.55e10}\n"
    "      - {name: bottom slab, role: bottom, width_m: 5.5, thickness_m: 0.288, z_m: 0.144, E_Pa: 3.55e10}\n"
    "    mass_kg_m: 35000\n"
    "    damping_ratio: 0.02\n"
    "    stiffness_factor: 2.392\n"
    "  spans:\n"
    "    - {length_m: 31.5, span_m: 31.5, bearings: {start: fixed, end: sliding}}\n"
    "damage:\n"
    "  - {span: 1, x_m: 15.75, length_m: 1.0, alpha: 0.5}\n"
    "mesh: {max_element_m: 0.5, modes: 3}\n";

/* A 1 m zone at mid-span with the bottom flange at 50 %: against the exact solution.
 * FE frequencies are within (kh)^4 / 2880 ~ 2e-9 of the exact ones for h = 0.5 m. */
static double exact_drop = NAN; /* 1 - f1 damaged / f1 healthy, by transfer matrices */

static void test_damage_exact(void) {
  sw_config_t *cfg = load(plain_preset_yaml);
  sw_bridge_model_t *m = build(cfg, NULL, 0);
  if (m) {
    sw_cfg_plate_t plates[3];
    memcpy(plates, preset_plates, sizeof plates);
    sw_cfg_section_t sec = {.plates = plates,
                            .plates_count = 3,
                            .mass_kg_m = 35000,
                            .damping_ratio = 0.02,
                            .stiffness_factor = 2.392};
    sw_section_props_t h, d;
    sw_section_compute(&sec, 1.0, 2.392, &h);
    sw_section_compute(&sec, 0.5, 2.392, &d);
    const double L = 31.5, mu = 35000;
    seg_t healthy[1] = {{h.EI_Nm2, L}};
    seg_t damaged[3] = {{h.EI_Nm2, L / 2 - 0.5}, {d.EI_Nm2, 1.0}, {h.EI_Nm2, L / 2 - 0.5}};
    double fh = tm_f1(healthy, 1, mu, 7, 9), fd = tm_f1(damaged, 3, mu, 7, 9);
    /* the transfer matrices reproduce the closed form for the uniform beam */
    CHECK_REL(fh, SW_PI / (2 * L * L) * sqrt(h.EI_Nm2 / mu), 1e-10);
    CHECK_REL(m->spans[0].freq_hz[0], fd, 1e-6);
    /* Why the drop is 1.03 % and not the 0.79 % of a stiffness-weighted Rayleigh
     * estimate (0.248 * 2 * 1 m / 31.5 m / 2): the moment is continuous, so the
     * curvature concentrates in the soft zone, and its flexibility, +33 %, is what
     * counts: 0.330 * 2 / 31.5 / 2 = 1.05 %. */
    double drop = 1 - fd / fh;
    CHECK(drop > 0.0100 && drop < 0.0106);
    exact_drop = drop;
  }
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

static void test_preset_and_damage(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  sw_bridge_model_t *m = build(cfg, NULL, 0);
  if (!m) {
    sw_config_destroy(cfg);
    return;
  }
  CHECK(m->n_spans == 3 && m->n_sensors == 32);
  const sw_span_model_t *h = sw_bridge_span(m, 2);
  /* calibrated to the paper's healthy f1 (§4.1) */
  CHECK_ABS(h->freq_hz[0], 8.158, 0.005);
  /* and it is the closed form for 31.5 m, EI = 2.392 x the hand-calculated 3.886057e11
   * N m^2, 35 t/m; the 0.55 m overhangs add mass and stiffness where mode 1 barely
   * moves or bends: 1e-3 */
  CHECK_REL(h->freq_hz[0], SW_PI / (2 * 31.5 * 31.5) * sqrt(2.392 * 3.886057e11 / 35000), 1e-3);
  CHECK(h->n_sensors == 32);
  check_sensor_spacing(h, 0.5);
  /* line geometry: three 32.6 m girders with 0.1 m joints */
  CHECK_REL(m->line_length_m, 3 * 32.6 + 2 * 0.1, 1e-14);
  CHECK_REL(h->line_start_m, 32.6 + 0.1 + 0.55, 1e-14);

  /* 1 m zone at mid-span, bottom flange at 50 %: tenths of a percent, not tens (paper
   * Table 6: -0.4 %). The exact solution of test_damage_exact gives 1.03 % for this
   * zone on the plain span, so the bound is 0.01 % < drop < 2 %, and the preset's drop
   * (overhangs add mass where mode 1 hardly moves) is within 2 % of the exact one. A
   * zone that degraded the whole section by alpha (EI x 0.5: flexibility +100 %) would
   * give ~3 %; one over the whole span ~13 %. */
  sw_cfg_damage_t zone = {.span = 2, .x_m = 15.75, .length_m = 1.0, .alpha = 0.5};
  sw_bridge_model_t *dm = build(cfg, &zone, 1);
  char *yaml = preset_with_damage("{span: 2, x_m: 15.75, length_m: 1.0, alpha: 0.5}\n");
  sw_config_t *cfg_y = yaml ? load(yaml) : NULL;
  free(yaml);
  sw_bridge_model_t *ym = build(cfg_y, NULL, 0);
  if (dm) {
    const sw_span_model_t *s = sw_bridge_span(dm, 2);
    double drop = 1 - s->freq_hz[0] / h->freq_hz[0];
    CHECK(drop > 1e-4 && drop < 2e-2);
    CHECK_REL(drop, exact_drop, 0.02);
    /* the other spans are untouched */
    CHECK(sw_bridge_span(dm, 1)->freq_hz[0] == sw_bridge_span(m, 1)->freq_hz[0]);
    /* element boundaries at the zone edges, damaged section inside, healthy outside */
    CHECK(node_at(s, 15.25) != (size_t)-1 && node_at(s, 16.25) != (size_t)-1);
    sw_section_props_t dp;
    sw_section_compute(&cfg->bridge.section, 0.5, 2.392, &dp);
    int bad = 0, inside = 0;
    for (size_t e = 0; e < s->n_elem; e++) {
      double c = (s->x_node[e] + s->x_node[e + 1]) / 2;
      int in = c > 15.25 && c < 16.25;
      inside += in;
      double EI = in ? dp.EI_Nm2 : s->healthy.EI_Nm2, z = in ? dp.z_na_m : s->healthy.z_na_m;
      if (fabs(s->EI_elem[e] - EI) > 1e-12 * EI || fabs(s->z_na_elem[e] - z) > 1e-12) bad++;
    }
    CHECK(bad == 0);
    CHECK(inside >= 2);
    check_sensor_spacing(s, 0.5);

    /* Statically determinate: the same load gives the same moment, so S16 (15.3 m,
     * inside the zone) reads y_b/EI higher by the section's +45.06 %. The FE strain
     * error (see test_sensor_strain) is ~1e-4 of the mid-span strain and differs
     * between the two meshes (the zone edge 15.25 m moves a node next to S16): 1e-3.
     * A sensor far from the zone (S05 at 4.3 m) reads the same to that error. */
    double *u0 = calloc(h->n_dof, sizeof *u0), *u1 = calloc(s->n_dof, sizeof *u1);
    sw_span_add_uniform_load(h, 1e5, u0);
    sw_span_static(h, u0, u0);
    sw_span_add_uniform_load(s, 1e5, u1);
    sw_span_static(s, u1, u1);
    CHECK_STR(s->sensors[15]->id, "S16");
    CHECK_REL(sw_span_sensor_strain(s, 15, u1) / sw_span_sensor_strain(h, 15, u0), 1.4506, 1e-3);
    CHECK_REL(sw_span_sensor_strain(s, 4, u1), sw_span_sensor_strain(h, 4, u0), 1e-3);
    /* Mid-span deflection, unit-load method (exact for this determinate beam):
     * w = integral M m / EI, m = x/2 the moment of a unit load at mid-span. The zone
     * adds (EI_h / EI_d - 1) = 0.33032 times its share of integral M m, 0.074956
     * (numerical quadrature): +2.476 % (paper Table 6: +2.5 %). The 0.55 m overhangs
     * shift that by 3e-4 of itself; the deflection between nodes by ~1e-9. */
    double wr = sw_span_deflection(s, u1, 15.75) / sw_span_deflection(h, u0, 15.75) - 1;
    CHECK_ABS(wr, 0.02476, 1e-4);
    free(u0);
    free(u1);
  }
  /* the zone through `extra` equals the zone in the YAML */
  if (dm && ym) {
    for (unsigned k = 1; k <= 3; k++) {
      const sw_span_model_t *a = sw_bridge_span(dm, k), *b = sw_bridge_span(ym, k);
      CHECK(a->n_nodes == b->n_nodes && a->n_dof == b->n_dof && a->n_modes == b->n_modes);
      if (a->n_nodes != b->n_nodes || a->n_dof != b->n_dof || a->n_modes != b->n_modes) continue;
      int diff = 0;
      for (size_t i = 0; i < a->n_nodes; i++)
        diff += a->x_node[i] != b->x_node[i];
      for (size_t e = 0; e < a->n_elem; e++)
        diff += a->EI_elem[e] != b->EI_elem[e];
      for (size_t r = 0; r < a->n_modes; r++)
        diff += a->freq_hz[r] != b->freq_hz[r];
      for (size_t i = 0; i < a->n_sensors * a->n_dof; i++)
        diff += a->strain_op[i] != b->strain_op[i];
      for (size_t i = 0; i < a->n_sensors * a->n_modes; i++)
        diff += a->mode_strain[i] != b->mode_strain[i];
      CHECK(diff == 0);
    }
  }
  sw_bridge_model_destroy(ym);
  sw_config_destroy(cfg_y);
  sw_bridge_model_destroy(dm);

  /* zone on a span whose fixed bearing is at the end: 5 m from the fixed bearing is
   * local [24.5, 25.5] */
  static const char yaml2[] =
      U_SECTION "  spans:\n"
                "    - {length_m: 30, span_m: 30, bearings: {start: sliding, end: fixed}}\n"
                "mesh: {max_element_m: 0.7, modes: 2}\n"
                "damage:\n"
                "  - {span: 1, x_m: 5.0, length_m: 1.0, alpha: 0.3}\n";
  sw_config_t *c2 = load(yaml2);
  sw_bridge_model_t *m2 = build(c2, NULL, 0);
  if (m2) {
    const sw_span_model_t *s = &m2->spans[0];
    CHECK(node_at(s, 24.5) != (size_t)-1 && node_at(s, 25.5) != (size_t)-1);
    CHECK(node_at(s, 4.5) == (size_t)-1);
    CHECK(max_element(s) <= 0.7 + 1e-12);
    int bad = 0;
    for (size_t e = 0; e < s->n_elem; e++) {
      double c = (s->x_node[e] + s->x_node[e + 1]) / 2;
      int in = c > 24.5 && c < 25.5;
      /* one plate, all bottom: EI scales with the factor 0.7 */
      double EI = in ? 0.7 * U_EI : U_EI;
      if (fabs(s->EI_elem[e] - EI) > 1e-12 * EI) bad++;
    }
    CHECK(bad == 0);
  }
  sw_bridge_model_destroy(m2);
  sw_config_destroy(c2);

  /* sensors closer than two elements: the mesh refines between them (gauges of 1 cm,
   * whose ends are too close to be nodes of their own, so only the rule puts nodes
   * between the sensors). The refinement applies to the whole span: 0.075 m
   * elements, 400 of them on 30 m, whose dense eigenproblem (802 DOF) is most of
   * this program's time; the reduced mode (check.h) puts the same sensors on a 12 m
   * span (160 elements), the same rule and check. */
#define SENSORS3                                                                                             \
  "mesh: {max_element_m: 0.5, modes: 2}\n"                                                                   \
  "sensors:\n"                                                                                               \
  "  - {id: A, span: 1, x_m: 10.0, gauge_m: 0.01}\n"                                                         \
  "  - {id: B, span: 1, x_m: 10.3, gauge_m: 0.01}\n"                                                         \
  "  - {id: C, span: 1, x_m: 10.45, gauge_m: 0.01}\n"
  static const char yaml3[] =
      U_SECTION "  spans:\n"
                "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding}}\n" SENSORS3;
  static const char yaml3_short[] =
      U_SECTION "  spans:\n"
                "    - {length_m: 12, span_m: 12, bearings: {start: fixed, end: sliding}}\n" SENSORS3;
  sw_config_t *c3 = load(check_reduced() ? yaml3_short : yaml3);
  sw_bridge_model_t *m3 = build(c3, NULL, 0);
  if (m3) check_sensor_spacing(&m3->spans[0], 0.5);
  sw_bridge_model_destroy(m3);
  sw_config_destroy(c3);

  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* ---- no element much shorter than the others ---- */

static double min_element(const sw_span_model_t *s) {
  double h = INFINITY;
  for (size_t e = 0; e < s->n_elem; e++)
    h = fmin(h, s->x_node[e + 1] - s->x_node[e]);
  return h;
}

/* Mesh points that nearly coincide (a zone edge 0.4 mm from a gauge end, the ends of
 * a 5 mm foil gauge) once made elements of a fraction of a millimetre next to 0.5 m
 * ones: K and M became so ill-conditioned that f1 came out as 14.6 Hz, or 0, instead of
 * 8.1 Hz. Such points are now merged (no element below max_element_m / 10); the zone
 * or gauge then ends inside an element, which costs the accuracy of test_sensor_strain
 * (~1e-4), not the answer. */
static void test_short_elements(void) {
  /* a zone 0.4 mm off the gauge ends of S16/S17 behaves like the one on them: moving a
   * 1 m zone by 0.4 mm changes f1 by ~(0.4e-3 / 31.5)^2 relative, nothing; what
   * remains is the overlap weighting of one 0.05 m element, ~1e-5 */
  double f[2] = {0, 0};
  const char *zones[2] = {"{span: 2, x_m: 15.75, length_m: 1.0, alpha: 0.5}\n",
                          "{span: 2, x_m: 15.7504, length_m: 1.0, alpha: 0.5}\n"};
  for (int k = 0; k < 2; k++) {
    char *yaml = preset_with_damage(zones[k]);
    sw_config_t *cfg = yaml ? load(yaml) : NULL;
    free(yaml);
    sw_bridge_model_t *m = build(cfg, NULL, 0);
    if (m) {
      f[k] = m->spans[1].freq_hz[0];
      CHECK(min_element(&m->spans[1]) >= 0.05 - 1e-6);
    }
    sw_bridge_model_destroy(m);
    sw_config_destroy(cfg);
  }
  CHECK_REL(f[1], f[0], 1e-4);
  CHECK(f[1] < 8.158 && f[1] > 8.0);

  /* a 5 mm gauge on the uniform span: f1 from the closed form as in test_uniform_span,
   * and the strain within the discretisation bound of test_sensor_strain */
  static const char yaml[] =
      U_SECTION "  spans:\n"
                "    - {length_m: 30, span_m: 30, bearings: {start: fixed, end: sliding}}\n"
                "mesh: {max_element_m: 0.5, modes: 3}\n"
                "sensors:\n"
                "  - {id: F1, span: 1, x_m: 12.0, gauge_m: 0.005}\n"
                "  - {id: F2, span: 1, x_m: 12.0004, gauge_m: 0.005}\n"
                /* gauge ends 1 cm from a bearing, on either side of the span */
                "  - {id: E1, span: 1, x_m: 0.06, gauge_m: 0.1}\n"
                "  - {id: E2, span: 1, x_m: 29.94, gauge_m: 0.1}\n";
  sw_config_t *cfg = load(yaml);
  sw_bridge_model_t *m = build(cfg, NULL, 0);
  if (m) {
    const sw_span_model_t *s = &m->spans[0];
    CHECK(min_element(s) >= 0.05 - 1e-6);
    CHECK_REL(s->freq_hz[0], SW_PI / (2 * U_L * U_L) * sqrt(U_EI / U_MU), 1e-5);
    double *u = calloc(s->n_dof, sizeof *u), q = 2.0e5;
    sw_span_add_uniform_load(s, q, u);
    sw_span_static(s, u, u);
    CHECK(node_at(s, 0.0) != (size_t)-1 && node_at(s, U_L) != (size_t)-1);
    for (size_t j = 0; j < 4; j++) {
      double x = s->sensors[j]->x_m, g = s->sensors[j]->gauge_m;
      double exact = U_YB / U_EI * q / 2 * (x * (U_L - x) - g * g / 12);
      /* the bound of test_sensor_strain for elements up to 0.5 m; E1 and E2 have a
       * gauge end inside an element that starts at a bearing */
      double bound = U_YB * q * (0.5 - g / 2) * (0.5 - g) / (12 * U_EI) + 0.5 * 0.5 * U_YB * q / (24 * U_EI);
      CHECK_ABS(sw_span_sensor_strain(s, j, u), exact, bound + STRAIN_ROUNDING * exact);
    }
    free(u);
  }
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

/* One span built alone (the calibration's degraded models) is the same span, to the
 * bit, as in the whole bridge; the others are left unbuilt. */
static void test_single_span(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_bridge_model_t *all = NULL, *one = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  sw_cfg_damage_t z = {2, 4.3, 1.0, 0.3};
  CHECK(sw_bridge_model_create(&ctx, cfg, &z, 1, &all) == SW_OK);
  CHECK(sw_bridge_model_create_span(&ctx, cfg, &z, 1, 2, &one) == SW_OK);
  if (all && one) {
    const sw_span_model_t *a = &all->spans[1], *b = &one->spans[1];
    CHECK(a->n_dof == b->n_dof && a->n_modes == b->n_modes && a->n_sensors == b->n_sensors);
    if (a->n_dof == b->n_dof && a->n_modes == b->n_modes && a->n_sensors == b->n_sensors) {
      CHECK(memcmp(a->freq_hz, b->freq_hz, a->n_modes * sizeof *a->freq_hz) == 0);
      CHECK(memcmp(a->mode_strain, b->mode_strain, a->n_sensors * a->n_modes * sizeof *a->mode_strain) == 0);
      CHECK(memcmp(a->strain_op, b->strain_op, a->n_sensors * a->n_dof * sizeof *a->strain_op) == 0);
    }
    CHECK(one->spans[0].n_nodes == 0 && one->spans[0].n_modes == 0 && one->spans[2].n_dof == 0);
    CHECK(one->spans[0].span_m == all->spans[0].span_m && one->line_length_m == all->line_length_m);
  }
  sw_bridge_model_destroy(all);
  sw_bridge_model_destroy(one);
  sw_config_destroy(cfg);
}

int main(void) {
  sw_bridge_model_destroy(NULL); /* accepted, does nothing */
  test_single_span();
  test_uniform_span();
  test_overhangs();
  test_sensor_strain();
  test_section();
  test_damage_exact();
  test_preset_and_damage();
  test_short_elements();
  return check_summary();
}
