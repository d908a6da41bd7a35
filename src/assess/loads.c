/* A period's load statistics (issue 21): the weighed passages' train masses per train
 * type and their histogram, the heaviest axles and vehicles against the configured
 * limits, the heavy-bogie flags, and the axle-load imbalance within the bogies the data
 * separated — or that it cannot be seen. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"

/* The group of a passage: its train, SW_LOADS_UNIDENTIFIED when none was found. */
static const char *group_of(const sw_passage_features_t *f) {
  return f->train[0] ? f->train : SW_LOADS_UNIDENTIFIED;
}

static bool weighed(const sw_passage_features_t *f) {
  return isfinite(f->train_mass_kg) && f->train_mass_kg > 0;
}

/* The weighing is trusted when the mass's standard uncertainty is at most trusted_u_pct
 * of it (README, "Weighing"). */
static bool trusted(const sw_passage_features_t *f, const sw_cfg_weighing_t *w) {
  return weighed(f) && isfinite(f->train_mass_u_kg) &&
         f->train_mass_u_kg <= w->trusted_u_pct / 100 * f->train_mass_kg;
}

/* The index of group g among the types, n_types when it was left out. */
static size_t type_index(const sw_load_stats_t *s, const char *g) {
  size_t k = 0;
  while (k < s->n_types && strcmp(s->type[k].train, g) != 0)
    k++;
  return k;
}

static int type_cmp(const void *a, const void *b) {
  return strcmp(((const sw_load_type_t *)a)->train, ((const sw_load_type_t *)b)->train);
}

/* The types (sorted by id) with their counts and their train masses' range. */
static void count_types(const sw_passage_features_t *const *p, size_t n, const sw_cfg_weighing_t *w,
                        sw_load_stats_t *s) {
  for (size_t i = 0; i < n; i++) {
    const char *g = group_of(p[i]);
    size_t k = type_index(s, g);
    if (k == s->n_types) {
      if (k == SW_LOADS_MAX_TYPES) {
        s->types_left_out++;
        continue;
      }
      sw_load_type_t *t = &s->type[s->n_types++];
      snprintf(t->train, sizeof t->train, "%s", g);
      t->min_t = INFINITY, t->max_t = -INFINITY;
    }
    sw_load_type_t *t = &s->type[k];
    t->passages++;
    if (!weighed(p[i])) continue;
    double m = p[i]->train_mass_kg / 1000.0;
    t->weighed++;
    t->trusted += trusted(p[i], w);
    t->min_t = fmin(t->min_t, m), t->max_t = fmax(t->max_t, m);
  }
  qsort(s->type, s->n_types, sizeof s->type[0], type_cmp);
}

/* Each type's mean and sample standard deviation (two passes: the mean first). */
static void type_moments(const sw_passage_features_t *const *p, size_t n, sw_load_stats_t *s) {
  double sum[SW_LOADS_MAX_TYPES] = {0}, ss[SW_LOADS_MAX_TYPES] = {0};
  for (int pass = 0; pass < 2; pass++) {
    for (size_t i = 0; i < n; i++) {
      size_t k = type_index(s, group_of(p[i]));
      if (k == s->n_types || !weighed(p[i])) continue;
      double m = p[i]->train_mass_kg / 1000.0;
      if (pass == 0)
        sum[k] += m;
      else
        ss[k] += (m - s->type[k].mean_t) * (m - s->type[k].mean_t);
    }
    for (size_t k = 0; k < s->n_types; k++) {
      sw_load_type_t *t = &s->type[k];
      double nw = (double)t->weighed;
      if (pass == 0) {
        t->mean_t = t->weighed ? sum[k] / nw : NAN;
        if (!t->weighed) t->min_t = t->max_t = NAN;
      } else {
        t->sd_t = t->weighed > 1 ? sqrt(ss[k] / (nw - 1)) : NAN;
      }
    }
  }
}

/* The histogram's bins: the narrowest width of 1, 2 or 5 times a power of ten (t) that
 * covers [lo, hi] in at most SW_LOADS_MAX_BINS bins, starting at a multiple of it. */
static void choose_bins(double lo, double hi, sw_load_stats_t *s) {
  double range = hi - lo;
  if (!(range > 1e-9)) {
    s->bin_width_t = 1, s->bin_lo_t = floor(lo), s->n_bins = 1;
    return;
  }
  static const double mult[] = {1, 2, 5};
  double e = floor(log10(range / SW_LOADS_MAX_BINS)) - 1;
  for (int step = 0; step < 12; step++) {
    double wd = mult[step % 3] * pow(10, e + (double)(step / 3));
    double b0 = floor(lo / wd), b1 = ceil(hi / wd);
    size_t nb = (size_t)fmax(1, b1 - b0);
    if (nb <= SW_LOADS_MAX_BINS) {
      s->bin_width_t = wd, s->bin_lo_t = b0 * wd, s->n_bins = nb;
      return;
    }
  }
}

static void fill_histogram(const sw_passage_features_t *const *p, size_t n, sw_load_stats_t *s) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < s->n_types; k++)
    if (s->type[k].weighed) lo = fmin(lo, s->type[k].min_t), hi = fmax(hi, s->type[k].max_t);
  if (!isfinite(lo)) return;
  choose_bins(lo, hi, s);
  for (size_t i = 0; i < n; i++) {
    if (!weighed(p[i])) continue;
    size_t k = type_index(s, group_of(p[i]));
    if (k == s->n_types) continue;
    double b = floor((p[i]->train_mass_kg / 1000.0 - s->bin_lo_t) / s->bin_width_t);
    size_t bi = b < 0 ? 0 : b >= (double)s->n_bins ? s->n_bins - 1 : (size_t)b;
    s->type[k].hist[bi]++;
  }
}

static void where(const sw_passage_features_t *f, char *passage, char *start, char *train) {
  snprintf(passage, SW_ID_MAX, "%s", f->passage);
  snprintf(start, 32, "%s", f->start_utc);
  snprintf(train, SW_ID_MAX, "%s", group_of(f));
}

/* Makes room for value v in a list of *n entries of size bytes kept heaviest first
 * (keys: the list's values; ties: the earlier stays first), at most SW_LOADS_TOP:
 * the entry's slot, its successors moved down and the last dropped when full;
 * SIZE_MAX when v is not among the ten. */
static size_t top_make_room(void *list, size_t *n, size_t size, const double *keys, double v) {
  size_t i = *n;
  while (i > 0 && keys[i - 1] < v)
    i--;
  if (i >= SW_LOADS_TOP) return SIZE_MAX;
  size_t keep = *n < SW_LOADS_TOP ? *n : SW_LOADS_TOP - 1;
  char *base = list;
  memmove(base + (i + 1) * size, base + i * size, (keep - i) * size);
  if (*n < SW_LOADS_TOP) (*n)++;
  return i;
}

static void heaviest_axles(const sw_passage_features_t *f, const sw_cfg_weighing_t *w, sw_load_stats_t *s) {
  for (unsigned a = 0; a < f->n_axles && a < SW_MAX_AXLES; a++) {
    double kN = f->axle_load_N[a] / 1000.0;
    if (!isfinite(kN)) continue;
    s->axles++;
    bool over = w->axle_limit_kN > 0 && kN > w->axle_limit_kN;
    s->axles_over_limit += over;
    double keys[SW_LOADS_TOP];
    for (size_t i = 0; i < s->n_heaviest_axles; i++)
      keys[i] = s->heaviest_axle[i].load_kN;
    size_t i = top_make_room(s->heaviest_axle, &s->n_heaviest_axles, sizeof s->heaviest_axle[0], keys, kN);
    if (i == SIZE_MAX) continue;
    sw_load_axle_t *e = &s->heaviest_axle[i];
    where(f, e->passage, e->start_utc, e->train);
    e->axle = a + 1, e->vehicle = (unsigned)f->axle_vehicle[a] + 1;
    e->load_kN = kN, e->load_u_kN = f->axle_load_u_N[a] / 1000.0, e->over_limit = over;
  }
}

static void heaviest_vehicles(const sw_passage_features_t *f, const sw_cfg_weighing_t *w,
                              sw_load_stats_t *s) {
  for (unsigned v = 0; v < f->n_vehicles && v < SW_MAX_VEHICLES; v++) {
    double t = sw_features_vehicle_mass_kg(f, v) / 1000.0;
    if (!isfinite(t)) continue;
    s->vehicles++;
    bool over = w->vehicle_limit_t > 0 && t > w->vehicle_limit_t;
    s->vehicles_over_limit += over;
    double keys[SW_LOADS_TOP];
    for (size_t i = 0; i < s->n_heaviest_vehicles; i++)
      keys[i] = s->heaviest_vehicle[i].mass_t;
    size_t i =
        top_make_room(s->heaviest_vehicle, &s->n_heaviest_vehicles, sizeof s->heaviest_vehicle[0], keys, t);
    if (i == SIZE_MAX) continue;
    sw_load_vehicle_t *e = &s->heaviest_vehicle[i];
    where(f, e->passage, e->start_utc, e->train);
    e->vehicle = v + 1, e->mass_t = t, e->mass_u_t = f->vehicle_mass_u_kg[v] / 1000.0, e->over_limit = over;
  }
}

static void heavy_bogies(const sw_passage_features_t *f, const sw_cfg_weighing_t *w, sw_load_stats_t *s) {
  sw_weigh_flag_t wf[SW_MAX_AXLES];
  size_t nf = sw_weigh_flags(f, w->heavy_bogie_pct / 100, wf, SW_MAX_AXLES);
  s->passages_flagged += nf > 0;
  for (size_t k = 0; k < nf && k < SW_MAX_AXLES; k++) {
    if (s->heavy_bogies < SW_LOADS_MAX_LISTED) {
      sw_load_flag_t *e = &s->heavy_bogie[s->heavy_bogies];
      where(f, e->passage, e->start_utc, e->train);
      e->vehicle = wf[k].vehicle + 1, e->bogie = wf[k].bogie_in_vehicle + 1, e->axle = 0;
      e->excess_pct = 100 * wf[k].excess, e->z = wf[k].z;
    }
    s->heavy_bogies++;
  }
}

/* The axles of passage f's bogies carrying more than imbalance_pct over the mean of
 * their bogie's other axles, by more than three standard uncertainties (the
 * heavy-bogie flag's rule, an axle in place of a bogie). A joined pair's loads are
 * equal by the regularisation, so only separated ones can be flagged. */
static void imbalance(const sw_passage_features_t *f, const sw_cfg_weighing_t *w, sw_load_stats_t *s) {
  unsigned na = f->n_axles < SW_MAX_AXLES ? f->n_axles : SW_MAX_AXLES, pairs = 0;
  for (unsigned a = 1; a < na; a++)
    pairs += f->axle_bogie[a] == f->axle_bogie[a - 1];
  s->axle_pairs += pairs;
  s->axle_pairs_joined += f->weigh_bogies_joined < pairs ? f->weigh_bogies_joined : pairs;
  if (f->weigh_bogies_joined >= pairs) return;
  for (unsigned b0 = 0, b1; b0 < na; b0 = b1) {
    b1 = b0 + 1;
    while (b1 < na && f->axle_bogie[b1] == f->axle_bogie[b0])
      b1++;
    unsigned first_of_vehicle = b0;
    while (first_of_vehicle > 0 && f->axle_vehicle[first_of_vehicle - 1] == f->axle_vehicle[b0])
      first_of_vehicle--;
    unsigned bogie_in_vehicle = (unsigned)(f->axle_bogie[b0] - f->axle_bogie[first_of_vehicle]);
    for (unsigned a = b0; b1 - b0 > 1 && a < b1; a++) {
      double others = 0, others_var = 0;
      for (unsigned c = b0; c < b1; c++)
        if (c != a) others += f->axle_load_N[c], others_var += f->axle_load_u_N[c] * f->axle_load_u_N[c];
      double k = (double)(b1 - b0 - 1), mean = others / k;
      if (!(mean > 0) || !isfinite(f->axle_load_N[a])) continue;
      double excess = f->axle_load_N[a] / mean - 1;
      double u = sqrt(f->axle_load_u_N[a] * f->axle_load_u_N[a] + others_var / (k * k)) / mean;
      double z = u > 0 ? excess / u : INFINITY;
      if (!(excess > w->imbalance_pct / 100) || !(z > 3)) continue;
      if (s->imbalanced < SW_LOADS_MAX_LISTED) {
        sw_load_flag_t *e = &s->imbalance[s->imbalanced];
        where(f, e->passage, e->start_utc, e->train);
        e->vehicle = (unsigned)f->axle_vehicle[a] + 1, e->bogie = bogie_in_vehicle + 1, e->axle = a + 1;
        e->excess_pct = 100 * excess, e->z = z;
      }
      s->imbalanced++;
    }
  }
}

static void imbalance_statement(sw_load_stats_t *s) {
  char *b = s->imbalance_statement;
  size_t n = sizeof s->imbalance_statement;
  s->imbalance_observable = s->axle_pairs > s->axle_pairs_joined;
  if (!s->axle_pairs)
    snprintf(b, n, "not observable: no weighed bogie has two axles");
  else if (!s->imbalance_observable)
    snprintf(b, n, "not observable: the data separated no bogie's axles");
  else if (!s->imbalanced)
    snprintf(b, n, "no axle over %.0f %% of its bogie's others (%zu of %zu axle pairs separated)",
             s->imbalance_pct, s->axle_pairs - s->axle_pairs_joined, s->axle_pairs);
  else
    snprintf(b, n, "%zu axle%s over %.0f %% of its bogie's others (%zu of %zu axle pairs separated)",
             s->imbalanced, s->imbalanced == 1 ? "" : "s", s->imbalance_pct,
             s->axle_pairs - s->axle_pairs_joined, s->axle_pairs);
}

void sw_load_stats(const sw_passage_features_t *const *p, size_t n, const sw_cfg_weighing_t *w,
                   sw_load_stats_t *out) {
  memset(out, 0, sizeof *out);
  out->heavy_bogie_pct = w->heavy_bogie_pct, out->imbalance_pct = w->imbalance_pct;
  out->axle_limit_kN = w->axle_limit_kN, out->vehicle_limit_t = w->vehicle_limit_t;
  out->trusted_u_pct = w->trusted_u_pct;
  out->passages = n;
  count_types(p, n, w, out);
  type_moments(p, n, out);
  fill_histogram(p, n, out);
  for (size_t i = 0; i < n; i++) {
    if (!weighed(p[i])) continue;
    out->weighed++;
    out->trusted += trusted(p[i], w);
    heaviest_axles(p[i], w, out);
    heaviest_vehicles(p[i], w, out);
    heavy_bogies(p[i], w, out);
    imbalance(p[i], w, out);
  }
  imbalance_statement(out);
}
