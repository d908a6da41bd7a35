/* Fatigue of steel details: the S-N curve of a detail with its partial factors,
 * Miner's linear damage sum, the damage-equivalent range and the remaining life at
 * the measured traffic (issue 20; the curves: assets/codes/fatigue-sn.yaml). */
#include <math.h>

#include "sw_assess.h"

/* The curve's knee and cut-off as design resistance ranges (MPa, γM applied):
 * Δσ_R at N_ref, the knee's at N_knee, the cut-off's at N_cutoff. */
typedef struct points {
  double r_ref, r_knee, r_cut;
} points_t;

static points_t points(const sw_cfg_sn_curve_t *c) {
  points_t p;
  double gm = c->gamma_M > 0 ? c->gamma_M : 1;
  p.r_ref = c->delta_sigma_ref_MPa / gm;
  p.r_knee = c->N_knee > 0 ? p.r_ref * pow(c->N_ref / c->N_knee, 1.0 / c->m1) : 0;
  double m_last = c->N_knee > 0 ? c->m2 : c->m1, r_last = c->N_knee > 0 ? p.r_knee : p.r_ref,
         n_last = c->N_knee > 0 ? c->N_knee : c->N_ref;
  p.r_cut = c->N_cutoff > 0 ? r_last * pow(n_last / c->N_cutoff, 1.0 / m_last) : 0;
  return p;
}

double sw_sn_cycles(const sw_cfg_sn_curve_t *c, double range_MPa) {
  double gf = c->gamma_F > 0 ? c->gamma_F : 1, r = gf * fabs(range_MPa);
  if (!(r > 0)) return INFINITY;
  points_t p = points(c);
  if (c->N_cutoff > 0 && r < p.r_cut) return INFINITY;
  if (c->N_knee > 0 && r < p.r_knee) return c->N_knee * pow(p.r_knee / r, c->m2);
  return c->N_ref * pow(p.r_ref / r, c->m1);
}

double sw_sn_range(const sw_cfg_sn_curve_t *c, double N) {
  double gf = c->gamma_F > 0 ? c->gamma_F : 1;
  if (!(N > 0)) return INFINITY;
  points_t p = points(c);
  double r = c->N_knee > 0 && N > c->N_knee ? p.r_knee * pow(c->N_knee / N, 1.0 / c->m2)
                                            : p.r_ref * pow(c->N_ref / N, 1.0 / c->m1);
  return r / gf;
}

double sw_miner(const sw_cfg_sn_curve_t *c, const double *range_MPa, const double *count, size_t n) {
  double D = 0;
  for (size_t i = 0; i < n; i++) {
    double N = sw_sn_cycles(c, range_MPa[i]);
    if (isfinite(N)) D += count[i] / N;
  }
  return D;
}

double sw_sn_equivalent_range(const sw_cfg_sn_curve_t *c, double D, double N_eq) {
  if (!(D > 0) || !(N_eq > 0)) return 0;
  return sw_sn_range(c, N_eq / D);
}

double sw_fatigue_remaining_years(double damage_so_far, double damage_per_year, double g, double cap_years,
                                  bool *capped) {
  *capped = false;
  double left = 1 - damage_so_far;
  if (!(left > 0)) return 0;
  double years;
  if (!(damage_per_year > 0))
    years = INFINITY;
  else if (fabs(g) < 1e-12)
    years = left / damage_per_year;
  else
    years = log1p(left * log1p(g) / damage_per_year) / log1p(g);
  if (!(years <= cap_years)) { /* also NaN: shrinking traffic that never gets there */
    *capped = true;
    return cap_years;
  }
  return years;
}
