/* The word an engineer files for a span: good, watch or alert, and why. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "sw_assess.h"

void sw_condition_rules_default(sw_condition_rules_t *r) {
  r->alert_alpha_pct = 25;
  r->watch_alpha_pct = 10;
  r->watch_on_f1_drop = true;
  r->beta_max_halfwidth_pct = 7.5;
  r->fault_separation_z = 2 * 1.96;
  r->redundant_within_m = 0.1;
  r->load_norm = SW_LOAD_NORM_MEDIAN_RATIO;
  r->trusted_u = SW_TRUSTED_U;
  r->E_per_c = 0;
  r->reference_c = 15;
}

void sw_condition_rules_from_config(const sw_config_t *cfg, sw_condition_rules_t *r) {
  r->alert_alpha_pct = cfg->assessment.alert_alpha_pct;
  r->watch_alpha_pct = cfg->assessment.watch_alpha_pct;
  r->watch_on_f1_drop = cfg->assessment.watch_on_f1_drop;
  r->beta_max_halfwidth_pct = cfg->assessment.beta_max_halfwidth_pct;
  r->fault_separation_z = cfg->assessment.fault_separation_z;
  r->redundant_within_m = cfg->assessment.redundant_within_m;
  r->load_norm = cfg->weighing.normalise;
  r->trusted_u = cfg->weighing.trusted_u_pct / 100;
  r->E_per_c = cfg->environment.E_per_c;
  r->reference_c = cfg->environment.reference_c;
}

const char *sw_condition_name(sw_condition_t c) {
  switch (c) {
  case SW_CONDITION_ALERT: return "alert";
  case SW_CONDITION_WATCH: return "watch";
  case SW_CONDITION_GOOD:
  default: return "good";
  }
}

/* appends "; text" (or text when first) to why, cut at its end; the reasons are
 * formatted in tr's language (the stored assessment's: English, tr NULL; the
 * report's: sw_span_condition_reasons) */
static void reason(char *why, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void reason(char *why, size_t n, const char *fmt, ...) {
  if (!why || !n) return;
  size_t used = strlen(why);
  if (used + 3 >= n) return;
  if (used) used += (size_t)snprintf(why + used, n - used, "; ");
  va_list ap;
  va_start(ap, fmt);
  if (vsnprintf(why + used, n - used, fmt, ap) >= (int)(n - used)) why[n - 1] = '\0';
  va_end(ap);
}

sw_condition_t sw_condition_decide(const sw_condition_rules_t *r, const sw_code_check_t *checks,
                                   size_t n_checks, const double *alpha_pct, size_t n_alpha,
                                   size_t n_unquantified, const sw_frequency_summary_t *freq,
                                   const sw_tr_t *tr, char *why, size_t why_len) {
  sw_condition_t c = SW_CONDITION_GOOD;
  if (why && why_len) why[0] = '\0';
  for (size_t i = 0; i < n_checks; i++) {
    const sw_code_check_t *k = &checks[i];
    if (!k->evaluated || k->informative || k->pass) continue;
    c = SW_CONDITION_ALERT;
    reason(why, why_len, sw_tr(tr, "%s fails: %g against the limit %g"), sw_tr(tr, k->name), k->value,
           k->limit);
  }
  double amax = NAN;
  for (size_t i = 0; i < n_alpha; i++)
    if (isfinite(alpha_pct[i]) && !(alpha_pct[i] <= amax)) amax = alpha_pct[i];
  if (isfinite(amax) && amax >= r->alert_alpha_pct) {
    c = SW_CONDITION_ALERT;
    reason(why, why_len, sw_tr(tr, "degradation degree %.1f %% reaches the alert level %g %%"), amax,
           r->alert_alpha_pct);
  } else if (isfinite(amax) && amax >= r->watch_alpha_pct) {
    if (c < SW_CONDITION_WATCH) c = SW_CONDITION_WATCH;
    reason(why, why_len, sw_tr(tr, "degradation degree %.1f %% reaches the watch level %g %%"), amax,
           r->watch_alpha_pct);
  }
  if (r->watch_on_f1_drop && freq && freq->significant && freq->change < 0) {
    if (c < SW_CONDITION_WATCH) c = SW_CONDITION_WATCH;
    if (freq->normalised)
      reason(why, why_len, sw_tr(tr, "first frequency at %.0f degC dropped %.2f %% (z %.1f%s)"),
             freq->reference_c, -100 * freq->change, freq->z,
             freq->extrapolated ? sw_tr(tr, ", the temperature correction extrapolated beyond the baseline's")
                                : "");
    else
      reason(why, why_len, sw_tr(tr, "first frequency dropped %.2f %% (z %.1f)"), -100 * freq->change,
             freq->z);
  }
  if (n_unquantified && c < SW_CONDITION_WATCH) {
    if (c < SW_CONDITION_WATCH) c = SW_CONDITION_WATCH;
    reason(why, why_len,
           sw_trn(tr, "degradation located at %zu sensor, degree not calibrated",
                  "degradation located at %zu sensors, degree not calibrated", n_unquantified),
           n_unquantified);
  }
  return c;
}

/* The reason of a possible gauge fault: the gauge to check and the line that spoke
 * most against the degradation. */
static void fault_reason(const sw_damage_finding_t *d, const char *id, const sw_tr_t *tr, char *why,
                         size_t n) {
  const sw_fault_evidence_t *e = &d->evidence;
  const sw_evidence_line_t *f = &e->frequency, *r = &e->redundant;
  if (r->weighed && (!f->weighed || fabs(r->z_predicted) > fabs(f->z_predicted)))
    reason(why, n,
           sw_tr(tr,
                 "check gauge %s: possible gauge fault (its strain change points to a degree of %.1f %%, but "
                 "%s at the same section changed %+.1f %% where that degree gives %+.1f %%)"),
           id, d->alpha_pct, e->redundant_id, r->observed, r->predicted);
  else if (f->weighed)
    reason(why, n,
           sw_tr(tr,
                 "check gauge %s: possible gauge fault (its strain change points to a degree of %.1f %%, "
                 "which lowers the first frequency by %.2f %%; it changed %+.2f %%, z %.1f against that)"),
           id, d->alpha_pct, -f->predicted, f->observed, f->z_predicted);
  else
    reason(why, n, sw_tr(tr, "check gauge %s: possible gauge fault"), id);
}

sw_condition_t sw_condition_of_span(const sw_condition_rules_t *r, const sw_span_assessment_t *a,
                                    const sw_tr_t *tr, char *why, size_t why_len) {
  double alpha[SW_LOCATE_MAX_SENSORS];
  size_t n_alpha = 0, n_unq = 0;
  for (size_t i = 0; i < a->n_findings; i++) {
    const sw_damage_finding_t *d = &a->finding[i];
    if (d->evidence.cls == SW_FINDING_GAUGE_FAULT) continue;
    if (isfinite(d->alpha_pct))
      alpha[n_alpha++] = d->alpha_pct;
    else
      n_unq++;
  }
  sw_condition_t c = sw_condition_decide(r, a->checks, a->n_checks, alpha, n_alpha, n_unq,
                                         a->have_frequency ? &a->freq : NULL, tr, why, why_len);
  for (size_t i = 0; i < a->n_findings; i++) {
    const sw_damage_finding_t *d = &a->finding[i];
    const char *id = a->location.sensor[d->sensor].id;
    if (d->evidence.cls == SW_FINDING_GAUGE_FAULT) {
      if (c < SW_CONDITION_WATCH) c = SW_CONDITION_WATCH;
      fault_reason(d, id, tr, why, why_len);
    } else if (d->evidence.cls == SW_FINDING_UNDECIDED && isfinite(d->alpha_pct) &&
               d->alpha_pct >= r->watch_alpha_pct) {
      /* kept at its degree's grade: nothing the period measured rules the degradation out */
      if (isfinite(d->evidence.alpha_resolvable_pct))
        reason(why, why_len,
               sw_tr(tr,
                     "%s undecided between degradation and a gauge fault: the period's first frequency tells "
                     "them apart there from a degree of %.0f %% on; check gauge %s"),
               id, d->evidence.alpha_resolvable_pct, id);
      else
        reason(why, why_len,
               sw_tr(tr, "%s undecided between degradation and a gauge fault: the period's first frequency "
                         "cannot tell them apart there; check gauge %s"),
               id, id);
    }
  }
  return c;
}
