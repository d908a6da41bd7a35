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
  r->load_norm = SW_LOAD_NORM_MEDIAN_RATIO;
  r->trusted_u = SW_TRUSTED_U;
}

void sw_condition_rules_from_config(const sw_config_t *cfg, sw_condition_rules_t *r) {
  r->alert_alpha_pct = cfg->assessment.alert_alpha_pct;
  r->watch_alpha_pct = cfg->assessment.watch_alpha_pct;
  r->watch_on_f1_drop = cfg->assessment.watch_on_f1_drop;
  r->beta_max_halfwidth_pct = cfg->assessment.beta_max_halfwidth_pct;
  r->load_norm = cfg->weighing.normalise;
  r->trusted_u = cfg->weighing.trusted_u_pct / 100;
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
