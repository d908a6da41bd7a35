/* Finite-element model of the simply supported spans: mesh, Hermite-cubic beam
 * elements with consistent mass, LAPACK eigensolution, sensor strain operators. */
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sw_model.h"

/* Points closer than this are one mesh point (m). */
#define MESH_MERGE_TOL_M 1e-6
/* Shortest element made by placing mesh points, as a fraction of max_element_m. A
 * sensor, zone edge or gauge end closer than this to a point already placed is left
 * out; girder ends and bearings are placed first and always stay, then sensors and
 * zone edges, then gauge ends. Much shorter elements ruin the
 * conditioning of K and M (elements of 0.4 mm next to 0.5 m ones gave f1 = 14.6 Hz
 * instead of 8.1 Hz on the preset; at 1/10 the static solution keeps ~1e-9 and f1
 * ~1e-6). A zone or gauge that then ends inside an element is still right: the
 * strain operator integrates over parts of elements and a part-damaged element's
 * modulus is weighted by the overlap. */
#define MESH_MIN_FRACTION 0.1

typedef struct mesh_pt {
  double x;
  int rank; /* 2 girder end or bearing, 1 sensor or zone edge, 0 gauge end */
  int keep;
} mesh_pt_t;

static int cmp_mesh_pt(const void *a, const void *b) {
  const mesh_pt_t *p = a, *q = b;
  if (p->x != q->x) return (p->x > q->x) - (p->x < q->x);
  return q->rank - p->rank; /* higher rank first among equals */
}

double sw_span_local_x(const sw_span_model_t *s, double x_from_fixed_m) {
  return s->fixed_at_start ? x_from_fixed_m : s->span_m - x_from_fixed_m;
}

size_t sw_span_mid_sensor(const sw_span_model_t *s) {
  size_t best = SIZE_MAX;
  for (size_t j = 0; j < s->n_sensors; j++)
    if (best == SIZE_MAX ||
        fabs(s->sensors[j]->x_m - 0.5 * s->span_m) < fabs(s->sensors[best]->x_m - 0.5 * s->span_m))
      best = j;
  return best;
}

const sw_span_model_t *sw_bridge_span(const sw_bridge_model_t *m, unsigned number) {
  if (number < 1 || number > m->n_spans) return NULL;
  return &m->spans[number - 1];
}

/* Hermite cubic shape functions of an element of length h at t = (x - x_i)/h, and
 * their first and second x-derivatives; any output may be NULL. */
static void hermite(double h, double t, double N[4], double dN[4], double ddN[4]) {
  double t2 = t * t, t3 = t2 * t;
  if (N) {
    N[0] = 1 - 3 * t2 + 2 * t3;
    N[1] = h * (t - 2 * t2 + t3);
    N[2] = 3 * t2 - 2 * t3;
    N[3] = h * (-t2 + t3);
  }
  if (dN) {
    dN[0] = (-6 * t + 6 * t2) / h;
    dN[1] = 1 - 4 * t + 3 * t2;
    dN[2] = (6 * t - 6 * t2) / h;
    dN[3] = -2 * t + 3 * t2;
  }
  if (ddN) {
    ddN[0] = (-6 + 12 * t) / (h * h);
    ddN[1] = (-4 + 6 * t) / h;
    ddN[2] = (6 - 12 * t) / (h * h);
    ddN[3] = (-2 + 6 * t) / h;
  }
}

size_t sw_span_shape(const sw_span_model_t *s, double x, double N[4], double dN[4], double ddN[4]) {
  const double *xn = s->x_node;
  if (x < xn[0]) x = xn[0];
  if (x > xn[s->n_nodes - 1]) x = xn[s->n_nodes - 1];
  /* binary search for the element [xn[e], xn[e+1]] holding x */
  size_t lo = 0, hi = s->n_elem - 1;
  while (lo < hi) {
    size_t mid = (lo + hi + 1) / 2;
    if (xn[mid] <= x)
      lo = mid;
    else
      hi = mid - 1;
  }
  size_t e = lo;
  hermite(xn[e + 1] - xn[e], (x - xn[e]) / (xn[e + 1] - xn[e]), N, dN, ddN);
  return e;
}

/* Free-DOF indices of element e's (w_i, θ_i, w_j, θ_j); -1 where fixed. */
static void elem_dofs(const sw_span_model_t *s, size_t e, int d[4]) {
  d[0] = s->dof[2 * e];
  d[1] = s->dof[2 * e + 1];
  d[2] = s->dof[2 * e + 2];
  d[3] = s->dof[2 * e + 3];
}

static double interp(const sw_span_model_t *s, const double *u, double x, int deriv) {
  double N[4];
  size_t e = deriv ? sw_span_shape(s, x, NULL, N, NULL) : sw_span_shape(s, x, N, NULL, NULL);
  int d[4];
  elem_dofs(s, e, d);
  double w = 0;
  for (int k = 0; k < 4; k++)
    if (d[k] >= 0) w += N[k] * u[d[k]];
  return w;
}

double sw_span_deflection(const sw_span_model_t *s, const double *u, double x) { return interp(s, u, x, 0); }
double sw_span_slope(const sw_span_model_t *s, const double *u, double x) { return interp(s, u, x, 1); }

void sw_span_add_point_load(const sw_span_model_t *s, double x, double P_N, double *f) {
  double N[4];
  size_t e = sw_span_shape(s, x, N, NULL, NULL);
  int d[4];
  elem_dofs(s, e, d);
  for (int k = 0; k < 4; k++)
    if (d[k] >= 0) f[d[k]] += N[k] * P_N;
}

void sw_span_add_uniform_load(const sw_span_model_t *s, double q, double *f) {
  for (size_t e = 0; e < s->n_elem; e++) {
    double h = s->x_node[e + 1] - s->x_node[e];
    /* consistent nodal loads of a uniform load on a Hermite element */
    double fe[4] = {q * h / 2, q * h * h / 12, q * h / 2, -q * h * h / 12};
    int d[4];
    elem_dofs(s, e, d);
    for (int k = 0; k < 4; k++)
      if (d[k] >= 0) f[d[k]] += fe[k];
  }
}

void sw_span_static(const sw_span_model_t *s, const double *f, double *u) {
  if (u != f) memcpy(u, f, s->n_dof * sizeof *u);
  LAPACKE_dpbtrs(LAPACK_COL_MAJOR, 'L', (lapack_int)s->n_dof, (lapack_int)s->kd, 1, s->K_chol,
                 (lapack_int)(s->kd + 1), u, (lapack_int)s->n_dof);
}

/* The rotation DOFs of the two bearing nodes (their deflection DOF removed); how
 * many (2 on a span with both bearings meshed). */
static size_t bearing_rotation_dofs(const sw_span_model_t *s, size_t d[2]) {
  size_t nb = 0;
  for (size_t i = 0; i < s->n_nodes && nb < 2; i++)
    if (s->dof[2 * i] < 0 && s->dof[2 * i + 1] >= 0) d[nb++] = (size_t)s->dof[2 * i + 1];
  return nb;
}

/* By the Woodbury identity: with U the two bearing rotations' unit vectors and k
 * the spring, (K + k U Uᵀ)⁻¹ f = u₀ − Z (I/k + Uᵀ Z)⁻¹ Uᵀ u₀, u₀ = K⁻¹ f, Z = K⁻¹ U. */
sw_status_t sw_span_static_restrained(sw_ctx_t *ctx, const sw_span_model_t *s, double kappa, const double *f,
                                      double *u) {
  if (!(kappa >= 0) || !isfinite(kappa))
    return sw_fail(ctx, SW_EUSAGE, "end restraint %g: expected a restraint >= 0", kappa);
  sw_span_static(s, f, u);
  size_t d[2], nb = bearing_rotation_dofs(s, d);
  double k = kappa * s->healthy.EI_Nm2 / s->span_m;
  if (!(k > 0) || nb == 0) return SW_OK;
  double *Z = sw_calloc(ctx, nb * s->n_dof, sizeof *Z);
  if (!Z) return SW_ENOMEM;
  for (size_t b = 0; b < nb; b++) {
    Z[b * s->n_dof + d[b]] = 1.0;
    sw_span_static(s, Z + b * s->n_dof, Z + b * s->n_dof);
  }
  /* the capacitance C = I/k + Uᵀ Z (nb × nb, symmetric) and y = C⁻¹ Uᵀ u₀ */
  double C[4] = {0}, y[2];
  for (size_t a = 0; a < nb; a++) {
    for (size_t b = 0; b < nb; b++)
      C[a * nb + b] = Z[b * s->n_dof + d[a]] + (a == b ? 1.0 / k : 0.0);
    y[a] = u[d[a]];
  }
  if (nb == 1) {
    y[0] /= C[0];
  } else {
    double det = C[0] * C[3] - C[1] * C[2], y0 = y[0];
    y[0] = (C[3] * y0 - C[1] * y[1]) / det;
    y[1] = (C[0] * y[1] - C[2] * y0) / det;
  }
  for (size_t b = 0; b < nb; b++)
    for (size_t i = 0; i < s->n_dof; i++)
      u[i] -= Z[b * s->n_dof + i] * y[b];
  free(Z);
  return SW_OK;
}

int sw_span_sensor_index(const sw_span_model_t *s, const char *id) {
  for (size_t j = 0; j < s->n_sensors; j++)
    if (strcmp(s->sensors[j]->id, id) == 0) return (int)j;
  return -1;
}

double sw_span_sensor_strain(const sw_span_model_t *s, size_t j, const double *u) {
  const double *row = s->strain_op + j * s->n_dof;
  double e = 0;
  for (size_t d = 0; d < s->n_dof; d++)
    e += row[d] * u[d];
  return e;
}

static void span_free(sw_span_model_t *s) {
  free(s->x_node);
  free(s->EI_elem);
  free(s->z_na_elem);
  free(s->dof);
  free(s->K);
  free(s->M);
  free(s->K_chol);
  free(s->omega_rad_s);
  free(s->freq_hz);
  free(s->phi);
  free(s->sensors);
  free(s->strain_op);
  free(s->mode_strain);
  free(s->mode_disp);
}

void sw_bridge_model_destroy(sw_bridge_model_t *m) {
  if (!m) return;
  if (m->spans)
    for (size_t i = 0; i < m->n_spans; i++)
      span_free(&m->spans[i]);
  free(m->spans);
  free(m->sensors);
  free(m);
}

typedef struct zone {
  double a, b, alpha; /* local coordinates */
} zone_t;

/* Mesh points of a span: girder ends, bearings, sensors and their gauge ends,
 * damage-zone edges, then
 * intervals split so no element exceeds hmax and neighbouring sensors have at least
 * two elements between them. */
static sw_status_t build_mesh(sw_ctx_t *ctx, sw_span_model_t *s, double hmax, const zone_t *z, size_t nz) {
  size_t cap = 4 + 3 * s->n_sensors + 2 * nz;
  mesh_pt_t *pt = sw_calloc(ctx, cap, sizeof *pt);
  if (!pt) return SW_ENOMEM;
  size_t np = 0;
  pt[np++] = (mesh_pt_t){-s->overhang_start_m, 2, 0};
  pt[np++] = (mesh_pt_t){0.0, 2, 0};
  pt[np++] = (mesh_pt_t){s->span_m, 2, 0};
  pt[np++] = (mesh_pt_t){s->span_m + s->overhang_end_m, 2, 0};
  /* nodes at each sensor and at both ends of its gauge: the gauge's mean strain is
   * then the difference of two nodal slopes, which Hermite elements get exactly */
  for (size_t j = 0; j < s->n_sensors; j++) {
    pt[np++] = (mesh_pt_t){s->sensors[j]->x_m, 1, 0};
    pt[np++] = (mesh_pt_t){s->sensors[j]->x_m - s->sensors[j]->gauge_m / 2, 0, 0};
    pt[np++] = (mesh_pt_t){s->sensors[j]->x_m + s->sensors[j]->gauge_m / 2, 0, 0};
  }
  for (size_t k = 0; k < nz; k++) {
    pt[np++] = (mesh_pt_t){z[k].a, 1, 0};
    pt[np++] = (mesh_pt_t){z[k].b, 1, 0};
  }
  qsort(pt, np, sizeof *pt, cmp_mesh_pt);
  const double hmin = MESH_MIN_FRACTION * hmax - MESH_MERGE_TOL_M;
  const double hmax_cfg = hmax;
  for (int rank = 2; rank >= 0; rank--) {
    double lim = rank == 2 ? MESH_MERGE_TOL_M : hmin;
    for (size_t i = 0; i < np; i++) {
      if (pt[i].rank != rank) continue;
      int near = 0; /* a kept point closer than lim on either side */
      for (size_t j = i; !near && j-- > 0 && pt[i].x - pt[j].x < lim;)
        near = pt[j].keep;
      for (size_t j = i + 1; !near && j < np && pt[j].x - pt[i].x < lim; j++)
        near = pt[j].keep;
      pt[i].keep = !near;
    }
  }
  size_t nu = 0;
  for (size_t i = 0; i < np; i++)
    if (pt[i].keep) pt[nu++] = pt[i];
  /* sensor spacing bound */
  if (s->n_sensors > 1) {
    double *xs = sw_calloc(ctx, s->n_sensors, sizeof *xs);
    if (!xs) {
      free(pt);
      return SW_ENOMEM;
    }
    for (size_t j = 0; j < s->n_sensors; j++)
      xs[j] = s->sensors[j]->x_m;
    sw_sort_doubles(xs, s->n_sensors);
    for (size_t j = 1; j < s->n_sensors; j++) {
      double d = xs[j] - xs[j - 1];
      /* sensors closer than two shortest elements share nodes (see MESH_MIN_FRACTION):
       * refining to d/2 there would only make millions of tiny elements */
      if (d / 2 >= MESH_MIN_FRACTION * hmax_cfg && d / 2 < hmax) hmax = d / 2;
    }
    free(xs);
  }
  size_t ne = 0;
  for (size_t i = 1; i < nu; i++)
    ne += (size_t)ceil((pt[i].x - pt[i - 1].x) / hmax - 1e-9);
  s->n_nodes = ne + 1;
  s->n_elem = ne;
  s->x_node = sw_calloc(ctx, s->n_nodes, sizeof *s->x_node);
  if (!s->x_node) {
    free(pt);
    return SW_ENOMEM;
  }
  size_t k = 0;
  s->x_node[k++] = pt[0].x;
  for (size_t i = 1; i < nu; i++) {
    double a = pt[i - 1].x, b = pt[i].x;
    size_t n = (size_t)ceil((b - a) / hmax - 1e-9);
    for (size_t q = 1; q <= n; q++)
      s->x_node[k++] = q == n ? b : a + (b - a) * (double)q / (double)n;
  }
  free(pt);
  return SW_OK;
}

/* The rotational springs of frozen bearings and track: k on the rotation DOF of
 * both bearing nodes (their deflection DOF is removed already). */
static void add_end_restraint(sw_span_model_t *s) {
  double k = s->end_restraint_Nm_rad;
  if (!(k > 0)) return;
  for (size_t i = 0; i < s->n_nodes; i++) {
    if (s->dof[2 * i] >= 0) continue; /* not a bearing */
    size_t d = (size_t)s->dof[2 * i + 1];
    s->K[d * s->n_dof + d] += k;
  }
}

static sw_status_t factor_and_solve(sw_ctx_t *ctx, sw_span_model_t *s, unsigned want_modes);

/* Assembles K and M, applies the bearings, factors K and solves the eigenproblem. */
static sw_status_t assemble_and_solve(sw_ctx_t *ctx, sw_span_model_t *s, const sw_cfg_section_t *sec,
                                      const zone_t *z, size_t nz, unsigned want_modes) {
  s->EI_elem = sw_calloc(ctx, s->n_elem, sizeof(double));
  s->z_na_elem = sw_calloc(ctx, s->n_elem, sizeof(double));
  s->dof = sw_calloc(ctx, 2 * s->n_nodes, sizeof(int));
  if (!s->EI_elem || !s->z_na_elem || !s->dof) return SW_ENOMEM;
  for (size_t e = 0; e < s->n_elem; e++) {
    double a = s->x_node[e], b = s->x_node[e + 1], h = b - a;
    double factor = 1.0;
    for (size_t k = 0; k < nz; k++) {
      double ov = fmin(b, z[k].b) - fmax(a, z[k].a);
      if (ov > 0) factor *= 1.0 - z[k].alpha * ov / h; /* partial overlap weighted by length */
    }
    sw_section_props_t p;
    sw_section_compute(sec, factor, s->stiffness_factor, &p);
    s->EI_elem[e] = p.EI_Nm2 * s->E_factor; /* every plate's E alike: z_na stays */
    s->z_na_elem[e] = p.z_na_m;
  }
  size_t n = 0;
  for (size_t i = 0; i < s->n_nodes; i++) {
    int bearing = fabs(s->x_node[i]) < MESH_MERGE_TOL_M || fabs(s->x_node[i] - s->span_m) < MESH_MERGE_TOL_M;
    s->dof[2 * i] = bearing ? -1 : (int)n++;
    s->dof[2 * i + 1] = (int)n++;
  }
  s->n_dof = n;
  s->K = sw_calloc(ctx, n * n, sizeof(double));
  s->M = sw_calloc(ctx, n * n, sizeof(double));
  if (!s->K || !s->M) return SW_ENOMEM;
  for (size_t e = 0; e < s->n_elem; e++) {
    double h = s->x_node[e + 1] - s->x_node[e], EI = s->EI_elem[e], mu = s->mass_kg_m;
    double c = EI / (h * h * h), m = mu * h / 420.0;
    const double ke[4][4] = {{12 * c, 6 * h * c, -12 * c, 6 * h * c},
                             {6 * h * c, 4 * h * h * c, -6 * h * c, 2 * h * h * c},
                             {-12 * c, -6 * h * c, 12 * c, -6 * h * c},
                             {6 * h * c, 2 * h * h * c, -6 * h * c, 4 * h * h * c}};
    const double me[4][4] = {{156 * m, 22 * h * m, 54 * m, -13 * h * m},
                             {22 * h * m, 4 * h * h * m, 13 * h * m, -3 * h * h * m},
                             {54 * m, 13 * h * m, 156 * m, -22 * h * m},
                             {-13 * h * m, -3 * h * h * m, -22 * h * m, 4 * h * h * m}};
    int d[4];
    elem_dofs(s, e, d);
    for (int i = 0; i < 4; i++) {
      if (d[i] < 0) continue;
      for (int j = 0; j < 4; j++) {
        if (d[j] < 0) continue;
        s->K[(size_t)d[j] * n + (size_t)d[i]] += ke[i][j];
        s->M[(size_t)d[j] * n + (size_t)d[i]] += me[i][j];
      }
    }
  }
  add_end_restraint(s);
  return factor_and_solve(ctx, s, want_modes);
}

/* The band of K and M: the most DOFs apart that either couples (3 for Hermite beam
 * elements with the DOFs numbered node by node). */
static size_t band_width(const sw_span_model_t *s) {
  size_t n = s->n_dof, kd = 0;
  for (size_t j = 0; j < n; j++)
    for (size_t i = j + kd + 1; i < n; i++)
      if (s->K[j * n + i] != 0 || s->M[j * n + i] != 0) kd = i - j;
  return kd;
}

/* A's lower band (kd) in LAPACK's band storage: ab[(i − j) + j (kd + 1)] = A_ij. */
static void to_band(const double *A, size_t n, size_t kd, double *ab) {
  for (size_t j = 0; j < n; j++)
    for (size_t i = j; i < n && i <= j + kd; i++)
      ab[(i - j) + j * (kd + 1)] = A[j * n + i];
}

/* K's Cholesky factor in band storage (K_chol, for the static solutions: LAPACK's
 * dpbtrf) and the lowest want_modes modes of K φ = ω² M φ, M-orthonormal, by
 * LAPACK's banded generalised solver for selected eigenpairs (dsbgvx): K and M are
 * banded, and the few lowest modes of a band are found in a small fraction of the
 * dense solver's time (which computed all n; the calibration builds hundreds of
 * models). Solved as M z = μ K z for the largest μ = 1/ω²: the solver's error is
 * relative to the largest eigenvalue, which in K φ = ω² M φ is the mesh's highest
 * mode (some 10¹¹ times the first on a gauge-refined mesh: the first frequency was
 * 6e-6 off) and here is the first mode itself. zᵀ K z = 1, so φ = z ω. */
static sw_status_t factor_and_solve(sw_ctx_t *ctx, sw_span_model_t *s, unsigned want_modes) {
  size_t n = s->n_dof, kd = band_width(s), ld = kd + 1;
  s->kd = kd;
  s->K_chol = sw_calloc(ctx, ld * n, sizeof(double));
  double *ab = sw_calloc(ctx, ld * n, sizeof(double)), *bb = sw_calloc(ctx, ld * n, sizeof(double));
  double *w = sw_calloc(ctx, n, sizeof(double)), *q = sw_calloc(ctx, n * n, sizeof(double));
  size_t nm = want_modes < n ? want_modes : n;
  double *z = sw_calloc(ctx, n * (nm ? nm : 1), sizeof(double));
  lapack_int *ifail = sw_calloc(ctx, n, sizeof *ifail);
  sw_status_t st = s->K_chol && ab && bb && w && q && z && ifail ? SW_OK : SW_ENOMEM;
  if (st == SW_OK) {
    to_band(s->K, n, kd, s->K_chol);
    lapack_int info =
        LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'L', (lapack_int)n, (lapack_int)kd, s->K_chol, (lapack_int)ld);
    if (info != 0)
      st = sw_fail(ctx, SW_ENUMERIC, "span %u: stiffness matrix not positive definite (dpbtrf info %d)",
                   s->number, (int)info);
  }
  lapack_int m = 0;
  if (st == SW_OK && nm > 0) {
    to_band(s->M, n, kd, ab);
    to_band(s->K, n, kd, bb);
    lapack_int info = LAPACKE_dsbgvx(LAPACK_COL_MAJOR, 'V', 'I', 'L', (lapack_int)n, (lapack_int)kd,
                                     (lapack_int)kd, ab, (lapack_int)ld, bb, (lapack_int)ld, q, (lapack_int)n,
                                     0.0, 0.0, (lapack_int)(n - nm + 1), (lapack_int)n,
                                     2 * LAPACKE_dlamch('S'), &m, w, z, (lapack_int)n, ifail);
    for (size_t r = 0; info == 0 && (size_t)m == nm && r < nm; r++)
      if (!(w[r] > 0)) info = -100; /* K and M positive definite: every μ > 0 */
    if (info != 0 || (size_t)m != nm)
      st = sw_fail(ctx, SW_ENUMERIC, "span %u: eigensolution failed (dsbgvx info %d)", s->number, (int)info);
  }
  if (st == SW_OK) {
    s->n_modes = nm;
    s->omega_rad_s = sw_calloc(ctx, nm ? nm : 1, sizeof(double));
    s->freq_hz = sw_calloc(ctx, nm ? nm : 1, sizeof(double));
    s->phi = sw_calloc(ctx, n * (nm ? nm : 1), sizeof(double));
    if (!s->omega_rad_s || !s->freq_hz || !s->phi) st = SW_ENOMEM;
  }
  for (size_t r = 0; st == SW_OK && r < nm; r++) {
    /* ascending μ: the first mode last */
    s->omega_rad_s[r] = 1.0 / sqrt(w[nm - 1 - r]);
    s->freq_hz[r] = s->omega_rad_s[r] / (2 * SW_PI);
    double *col = z + (nm - 1 - r) * n;
    /* deterministic sign: the largest deflection DOF points down (positive) */
    double big = 0;
    for (size_t i = 0; i < s->n_nodes; i++) {
      int d = s->dof[2 * i];
      if (d >= 0 && fabs(col[d]) > fabs(big)) big = col[d];
    }
    double sg = (big < 0 ? -1.0 : 1.0) * s->omega_rad_s[r];
    for (size_t i = 0; i < n; i++)
      s->phi[r * n + i] = sg * col[i];
  }
  free(ab);
  free(bb);
  free(w);
  free(q);
  free(z);
  free(ifail);
  return st;
}

/* Strain operator: the mean strain over the gauge [x - g/2, x + g/2] is
 * (1/g) ∫ -w''(x) (z_na(x) - z_fibre) dx, evaluated exactly element by element as
 * -(z_na,e - z_fibre)(θ(b) - θ(a))/g over each element's share of the gauge. */
static sw_status_t build_sensor_ops(sw_ctx_t *ctx, sw_span_model_t *s) {
  size_t n = s->n_dof, ns = s->n_sensors, nm = s->n_modes;
  s->strain_op = sw_calloc(ctx, ns * n, sizeof(double));
  s->mode_strain = sw_calloc(ctx, ns * nm, sizeof(double));
  s->mode_disp = sw_calloc(ctx, ns * nm, sizeof(double));
  if (!s->strain_op || !s->mode_strain || !s->mode_disp) return SW_ENOMEM;
  for (size_t j = 0; j < ns; j++) {
    const sw_sensor_model_t *sen = s->sensors[j];
    double a = sen->x_m - sen->gauge_m / 2, b = sen->x_m + sen->gauge_m / 2;
    double *row = s->strain_op + j * n;
    for (size_t e = 0; e < s->n_elem; e++) {
      double p0 = fmax(a, s->x_node[e]), p1 = fmin(b, s->x_node[e + 1]);
      if (p1 - p0 <= 0) continue;
      double h = s->x_node[e + 1] - s->x_node[e];
      /* slope shape functions at both ends of the element's share of the gauge */
      double dd0[4], dd1[4];
      hermite(h, (p0 - s->x_node[e]) / h, NULL, dd0, NULL);
      hermite(h, (p1 - s->x_node[e]) / h, NULL, dd1, NULL);
      double y = s->z_na_elem[e] - sen->fibre_z_m;
      int d[4];
      elem_dofs(s, e, d);
      for (int k = 0; k < 4; k++)
        if (d[k] >= 0) row[d[k]] += -y * (dd1[k] - dd0[k]) / sen->gauge_m;
    }
    for (size_t r = 0; r < nm; r++) {
      s->mode_strain[j * nm + r] = sw_span_sensor_strain(s, j, s->phi + r * n);
      s->mode_disp[j * nm + r] = sw_span_deflection(s, s->phi + r * n, sen->x_m);
    }
  }
  return SW_OK;
}

sw_status_t sw_bridge_model_create(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *extra,
                                   size_t n_extra, sw_bridge_model_t **out) {
  return sw_bridge_model_create_span(ctx, cfg, extra, n_extra, 0, out);
}

sw_status_t sw_bridge_model_create_span(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *extra,
                                        size_t n_extra, unsigned only_span, sw_bridge_model_t **out) {
  return sw_bridge_model_create_at(ctx, cfg, extra, n_extra, only_span, NULL, out);
}

sw_status_t sw_bridge_model_create_at(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_cfg_damage_t *extra,
                                      size_t n_extra, unsigned only_span, const sw_model_conditions_t *cond,
                                      sw_bridge_model_t **out) {
  *out = NULL;
  const sw_model_conditions_t as_configured = {1.0, 0.0};
  if (!cond) cond = &as_configured;
  if (!(cond->E_factor > 0) || !isfinite(cond->E_factor) || !(cond->end_restraint >= 0) ||
      !isfinite(cond->end_restraint))
    return sw_fail(ctx, SW_EUSAGE,
                   "model conditions: E factor %g, end restraint %g; expected a factor > 0 and a "
                   "restraint >= 0",
                   cond->E_factor, cond->end_restraint);
  sw_bridge_model_t *m = sw_calloc(ctx, 1, sizeof *m);
  if (!m) return SW_ENOMEM;
  m->cfg = cfg;
  m->name = cfg->bridge.name;
  m->n_spans = cfg->bridge.spans_count;
  m->spans = sw_calloc(ctx, m->n_spans, sizeof *m->spans);
  /* the model's sensors are the strain gauges; the other kinds are no part of it */
  for (unsigned j = 0; j < cfg->sensors_count; j++)
    m->n_sensors += cfg->sensors[j].kind == SW_CFG_KIND_STRAIN;
  m->sensors = sw_calloc(ctx, m->n_sensors, sizeof *m->sensors);
  size_t nz_all = cfg->damage_count + n_extra;
  zone_t *zones = sw_calloc(ctx, nz_all, sizeof *zones);
  sw_status_t st = (m->spans && m->sensors && zones) ? SW_OK : SW_ENOMEM;

  double girder_start = 0;
  for (size_t i = 0; st == SW_OK && i < m->n_spans; i++) {
    const sw_cfg_span_t *cs = &cfg->bridge.spans[i];
    sw_span_model_t *s = &m->spans[i];
    s->number = (unsigned)(i + 1);
    s->span_m = cs->span_m;
    s->length_m = cs->length_m;
    s->overhang_start_m = s->overhang_end_m = (cs->length_m - cs->span_m) / 2;
    s->line_start_m = girder_start + s->overhang_start_m;
    s->fixed_at_start = cs->bearings.start == SW_BEARING_FIXED;
    s->mass_kg_m = sw_config_span_mass(cfg, (unsigned)i);
    s->damping_ratio = sw_config_span_damping(cfg, (unsigned)i);
    s->stiffness_factor = sw_config_span_stiffness_factor(cfg, (unsigned)i);
    sw_section_compute(&cfg->bridge.section, 1.0, s->stiffness_factor, &s->healthy);
    s->E_factor = cond->E_factor;
    s->healthy.EI_Nm2 *= cond->E_factor;
    s->healthy.EA_N *= cond->E_factor;
    s->end_restraint_Nm_rad = cond->end_restraint * s->healthy.EI_Nm2 / s->span_m;
    girder_start += cs->length_m + cfg->bridge.joint_gap_m;
  }
  m->line_length_m = girder_start - cfg->bridge.joint_gap_m;

  for (size_t i = 0, j = 0; st == SW_OK && i < cfg->sensors_count; i++) {
    const sw_cfg_sensor_t *c = &cfg->sensors[i];
    if (c->kind != SW_CFG_KIND_STRAIN) continue;
    sw_sensor_model_t *sm = &m->sensors[j];
    sm->id = c->id;
    sm->span = c->span;
    sm->x_fixed_m = c->x_m;
    sm->x_m = sw_span_local_x(&m->spans[c->span - 1], c->x_m);
    sm->gauge_m = c->gauge_m;
    sm->fibre_z_m = c->fibre_z_m;
    sm->index = j++;
    m->spans[c->span - 1].n_sensors++;
  }
  for (size_t i = 0; st == SW_OK && i < m->n_spans; i++) {
    sw_span_model_t *s = &m->spans[i];
    s->sensors = sw_calloc(ctx, s->n_sensors, sizeof *s->sensors);
    if (!s->sensors) {
      st = SW_ENOMEM;
      break;
    }
    size_t k = 0;
    for (size_t j = 0; j < m->n_sensors; j++)
      if (m->sensors[j].span == s->number) s->sensors[k++] = &m->sensors[j];
    size_t nz = 0;
    for (size_t d = 0; d < nz_all; d++) {
      const sw_cfg_damage_t *dz = d < cfg->damage_count ? &cfg->damage[d] : &extra[d - cfg->damage_count];
      if (dz->span != s->number) continue;
      double c = sw_span_local_x(s, dz->x_m);
      zones[nz++] = (zone_t){c - dz->length_m / 2, c + dz->length_m / 2, dz->alpha};
    }
    if (only_span && s->number != only_span) continue;
    st = build_mesh(ctx, s, cfg->mesh.max_element_m, zones, nz);
    if (st == SW_OK) st = assemble_and_solve(ctx, s, &cfg->bridge.section, zones, nz, cfg->mesh.modes);
    if (st == SW_OK) st = build_sensor_ops(ctx, s);
  }
  free(zones);
  if (st != SW_OK) {
    sw_bridge_model_destroy(m);
    return st;
  }
  *out = m;
  return SW_OK;
}

/* A copy of n elements of size sz of src (NULL for none); *ok cleared when out of
 * memory. */
static void *dup_array(sw_ctx_t *ctx, const void *src, size_t n, size_t sz, int *ok) {
  if (!src || n == 0) return NULL;
  void *d = sw_calloc(ctx, n, sz);
  if (!d) {
    *ok = 0;
    return NULL;
  }
  memcpy(d, src, n * sz);
  return d;
}

/* Span r's arrays copied into s (whose scalars are r's already); its sensor list
 * pointing into sensors, the copy's own. */
static int span_copy_arrays(sw_ctx_t *ctx, const sw_span_model_t *r, const sw_sensor_model_t *ref_sensors,
                            const sw_sensor_model_t *sensors, sw_span_model_t *s) {
  int ok = 1;
  size_t nd = r->n_dof, nm = r->n_modes, ns = r->n_sensors;
  s->x_node = dup_array(ctx, r->x_node, r->n_nodes, sizeof(double), &ok);
  s->EI_elem = dup_array(ctx, r->EI_elem, r->n_elem, sizeof(double), &ok);
  s->z_na_elem = dup_array(ctx, r->z_na_elem, r->n_elem, sizeof(double), &ok);
  s->dof = dup_array(ctx, r->dof, 2 * r->n_nodes, sizeof(int), &ok);
  s->K = dup_array(ctx, r->K, nd * nd, sizeof(double), &ok);
  s->M = dup_array(ctx, r->M, nd * nd, sizeof(double), &ok);
  s->K_chol = dup_array(ctx, r->K_chol, (r->kd + 1) * nd, sizeof(double), &ok);
  s->omega_rad_s = dup_array(ctx, r->omega_rad_s, nm, sizeof(double), &ok);
  s->freq_hz = dup_array(ctx, r->freq_hz, nm, sizeof(double), &ok);
  s->phi = dup_array(ctx, r->phi, nd * nm, sizeof(double), &ok);
  s->strain_op = dup_array(ctx, r->strain_op, ns * nd, sizeof(double), &ok);
  s->mode_strain = dup_array(ctx, r->mode_strain, ns * nm, sizeof(double), &ok);
  s->mode_disp = dup_array(ctx, r->mode_disp, ns * nm, sizeof(double), &ok);
  s->sensors = sw_calloc(ctx, ns ? ns : 1, sizeof *s->sensors);
  if (!s->sensors) return 0;
  for (size_t j = 0; j < ns; j++)
    s->sensors[j] = sensors + (r->sensors[j] - ref_sensors);
  return ok;
}

/* Span s (a copy at E_factor 1) at modulus factor f: K = f K₀ makes ω = √f ω₀ with
 * the same M-orthonormal modes and the Cholesky factor √f L₀. */
static void span_scale(sw_span_model_t *s, double f) {
  double rf = sqrt(f);
  size_t nd2 = s->n_dof * s->n_dof, nb = (s->kd + 1) * s->n_dof;
  for (size_t e = 0; e < s->n_elem; e++)
    s->EI_elem[e] *= f;
  for (size_t i = 0; s->K && i < nd2; i++)
    s->K[i] *= f;
  for (size_t i = 0; s->K_chol && i < nb; i++)
    s->K_chol[i] *= rf;
  for (size_t r = 0; r < s->n_modes; r++) {
    s->omega_rad_s[r] *= rf;
    s->freq_hz[r] *= rf;
  }
  s->E_factor = f;
  s->healthy.EI_Nm2 *= f;
  s->healthy.EA_N *= f;
}

sw_status_t sw_bridge_model_scaled(sw_ctx_t *ctx, const sw_bridge_model_t *ref, double E_factor,
                                   sw_bridge_model_t **out) {
  *out = NULL;
  if (!(E_factor > 0) || !isfinite(E_factor))
    return sw_fail(ctx, SW_EUSAGE, "model scaling: E factor %g, expected a factor > 0", E_factor);
  for (size_t i = 0; i < ref->n_spans; i++)
    if (ref->spans[i].E_factor != 1.0 || ref->spans[i].end_restraint_Nm_rad != 0.0)
      return sw_fail(ctx, SW_EUSAGE, "model scaling: span %zu was built at other conditions, expected none",
                     i + 1);
  sw_bridge_model_t *m = sw_calloc(ctx, 1, sizeof *m);
  if (!m) return SW_ENOMEM;
  *m = *ref;
  m->spans = sw_calloc(ctx, ref->n_spans ? ref->n_spans : 1, sizeof *m->spans);
  m->sensors = sw_calloc(ctx, ref->n_sensors ? ref->n_sensors : 1, sizeof *m->sensors);
  if (!m->spans || !m->sensors) {
    free(m->spans);
    free(m->sensors);
    free(m);
    return SW_ENOMEM;
  }
  memcpy(m->sensors, ref->sensors, ref->n_sensors * sizeof *m->sensors);
  int ok = 1;
  for (size_t i = 0; i < ref->n_spans; i++) {
    m->spans[i] = ref->spans[i];
    /* no array of ref's may be left in the copy should one allocation fail */
    sw_span_model_t *s = &m->spans[i];
    s->x_node = s->EI_elem = s->z_na_elem = s->K = s->M = s->K_chol = NULL;
    s->omega_rad_s = s->freq_hz = s->phi = s->strain_op = s->mode_strain = s->mode_disp = NULL;
    s->dof = NULL;
    s->sensors = NULL;
  }
  for (size_t i = 0; ok && i < ref->n_spans; i++) {
    ok = span_copy_arrays(ctx, &ref->spans[i], ref->sensors, m->sensors, &m->spans[i]);
    if (ok) span_scale(&m->spans[i], E_factor);
  }
  if (!ok) {
    sw_bridge_model_destroy(m);
    return SW_ENOMEM;
  }
  *out = m;
  return SW_OK;
}
