/* Fatigue of steel details: the S-N curve of a detail with its partial factors,
 * Miner's linear damage sum, the damage-equivalent range and the remaining life at
 * the measured traffic (issue 20; the curves: assets/codes/fatigue-sn.yaml). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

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

/* The damage of one cycle of range r (0 below the cut-off). */
static double cycle_damage(const sw_cfg_sn_curve_t *c, double r) {
  double N = sw_sn_cycles(c, r);
  return isfinite(N) ? 1 / N : 0;
}

double sw_fatigue_damage(const sw_cfg_sn_curve_t *c, const sw_fatigue_counts_t *h) {
  double D = 0;
  for (size_t b = 0; b < SW_FATIGUE_BINS; b++) {
    double n = h->count[b], s = h->range_sum_MPa[b];
    if (!(n > 0)) continue;
    if (b + 1 == SW_FATIGUE_BINS) { /* open above: at its mean range */
      D += n * cycle_damage(c, s / n);
      continue;
    }
    /* linear in the bin between its edges' damages: Σ over its cycles of
     * g(lo) + (r - lo) (g(hi) - g(lo)) / (hi - lo), which needs only the count and the
     * sum of the ranges, so sums of histograms give sums of damages exactly */
    double lo = sw_fatigue_bin_low(b), hi = sw_fatigue_bin_low(b + 1);
    double glo = cycle_damage(c, lo), ghi = cycle_damage(c, hi);
    D += n * glo + (s - n * lo) * (ghi - glo) / (hi - lo);
  }
  return D;
}

const sw_cfg_sn_curve_t *sw_sn_curve_find(const sw_sn_table_t *table, const sw_cfg_fatigue_t *fc,
                                          const char *id) {
  for (unsigned k = 0; fc && k < fc->curves_count; k++)
    if (strcmp(fc->curves[k].id, id) == 0) return &fc->curves[k];
  for (unsigned k = 0; table && k < table->curves_count; k++)
    if (strcmp(table->curves[k].id, id) == 0) return &table->curves[k];
  return NULL;
}

/* The damage of a year at the period's traffic: the period's scaled to a year, or
 * with a configured daily traffic the mean damage of a counted passage times it. */
static double damage_per_year(const sw_cfg_fatigue_t *fc, const sw_fatigue_detail_result_t *r,
                              double period_s) {
  if (fc->trains_per_day > 0)
    return r->counted ? r->damage_period / (double)r->counted * fc->trains_per_day * 365.25 : NAN;
  return period_s > 0 && r->counted ? r->damage_period * 365.25 * 86400 / period_s : NAN;
}

void sw_fatigue_assess_detail(const sw_cfg_fatigue_t *fc, const sw_cfg_fatigue_detail_t *d,
                              const sw_cfg_sn_curve_t *curve, const sw_fatigue_sum_t *period,
                              const sw_fatigue_sum_t *total, double period_s, sw_fatigue_detail_result_t *r) {
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", d->name);
  snprintf(r->curve, sizeof r->curve, "%s", curve->id);
  snprintf(r->curve_name, sizeof r->curve_name, "%s", curve->name ? curve->name : "");
  snprintf(r->curve_source, sizeof r->curve_source, "%s",
           curve->source ? curve->source : SW_N_("the configuration"));
  r->sn = *curve;
  r->sn.id = r->sn.name = r->sn.source = NULL;
  if (d->gamma_M > 0) r->sn.gamma_M = d->gamma_M;
  if (d->gamma_F > 0) r->sn.gamma_F = d->gamma_F;
  if (!(r->sn.gamma_M > 0)) r->sn.gamma_M = 1;
  if (!(r->sn.gamma_F > 0)) r->sn.gamma_F = 1;
  r->E_Pa = d->E_Pa;
  r->passages = period->passages;
  r->counted = period->counted;
  r->passages_total = total->counted;
  r->cycles = period->counts.cycles;
  r->max_range_MPa = period->counts.max_range_MPa;
  r->histogram = period->counts;
  r->damage_period = sw_fatigue_damage(&r->sn, &period->counts);
  r->damage_total = fc->damage_before + sw_fatigue_damage(&r->sn, &total->counts);
  r->damage_per_year = damage_per_year(fc, r, period_s);
  r->equivalent_range_MPa = sw_sn_equivalent_range(&r->sn, r->damage_period, SW_FATIGUE_N_EQ);
  r->remaining_life_years =
      isnan(r->damage_per_year)
          ? NAN
          : sw_fatigue_remaining_years(r->damage_total, r->damage_per_year, fc->traffic_growth,
                                       fc->life_cap_years, &r->life_capped);
}

void sw_fatigue_govern(const sw_cfg_fatigue_t *fc, sw_fatigue_assessment_t *fa, double period_s) {
  fa->governing = SIZE_MAX;
  fa->traffic_growth = fc->traffic_growth;
  fa->life_cap_years = fc->life_cap_years;
  fa->basis_trains_per_day = fc->trains_per_day;
  fa->basis_days = period_s / 86400;
  sw_fatigue_basis(fa, NULL, fa->basis, sizeof fa->basis);
  for (size_t k = 0; k < fa->n; k++) {
    const sw_fatigue_detail_result_t *r = &fa->detail[k];
    if (!r->counted) continue;
    if (fa->governing == SIZE_MAX) {
      fa->governing = k;
    } else {
      const sw_fatigue_detail_result_t *g = &fa->detail[fa->governing];
      double lr = isnan(r->remaining_life_years) ? INFINITY : r->remaining_life_years,
             lg = isnan(g->remaining_life_years) ? INFINITY : g->remaining_life_years;
      if (lr < lg || (lr == lg && r->damage_total > g->damage_total)) fa->governing = k;
    }
    bool dmg = r->damage_total >= fc->damage_watch, life = r->remaining_life_years < fc->life_watch_years;
    if (!dmg && !life) continue;
    fa->watch = true;
  }
  fa->damage_watch = fc->damage_watch, fa->life_watch_years = fc->life_watch_years;
  sw_fatigue_reasons(fa, NULL, fa->why, sizeof fa->why);
}

void sw_fatigue_basis(const sw_fatigue_assessment_t *fa, const sw_tr_t *tr, char *buf, size_t n) {
  if (fa->basis_trains_per_day > 0)
    snprintf(buf, n,
             sw_tr(tr, "%g trains a day (fatigue.trains_per_day), the mean damage of a counted passage"),
             fa->basis_trains_per_day);
  else
    snprintf(buf, n, sw_tr(tr, "the period's counted passages as all of its traffic (%.4g days)"),
             fa->basis_days);
}

void sw_fatigue_reasons(const sw_fatigue_assessment_t *fa, const sw_tr_t *tr, char *why, size_t n) {
  size_t len = 0;
  if (n) why[0] = '\0';
  for (size_t k = 0; k < fa->n; k++) {
    const sw_fatigue_detail_result_t *r = &fa->detail[k];
    if (!r->counted) continue;
    bool dmg = r->damage_total >= fa->damage_watch, life = r->remaining_life_years < fa->life_watch_years;
    if (!dmg && !life) continue;
    if (len + 240 >= n) break;
    if (len) len += (size_t)snprintf(why + len, n - len, "; ");
    if (dmg)
      len += (size_t)snprintf(why + len, n - len,
                              sw_tr(tr, "fatigue of %s: cumulative damage %.3g reaches the watch level %.3g"),
                              r->name, r->damage_total, fa->damage_watch);
    else
      len += (size_t)snprintf(
          why + len, n - len,
          sw_tr(tr, "fatigue of %s: remaining life %.3g years is below the watch level %.3g years"), r->name,
          r->remaining_life_years, fa->life_watch_years);
  }
}
