/* Condition rules: each rule raises the condition it should, and only that, with
 * its reason in words. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"

int main(void) {
  sw_condition_rules_t r;
  sw_condition_rules_default(&r);
  CHECK_ABS(r.alert_alpha_pct, 25, 0);
  CHECK_ABS(r.watch_alpha_pct, 10, 0);
  CHECK(r.watch_on_f1_drop);
  CHECK_STR(sw_condition_name(SW_CONDITION_GOOD), "good");
  CHECK_STR(sw_condition_name(SW_CONDITION_WATCH), "watch");
  CHECK_STR(sw_condition_name(SW_CONDITION_ALERT), "alert");

  sw_code_check_t ok = {
      .name = "f1 lower limit", .evaluated = true, .pass = true, .value = 8.1, .limit = 4.7};
  sw_code_check_t bad = {
      .name = "deflection L/1600", .evaluated = true, .pass = false, .value = 0.03, .limit = 0.02};
  sw_code_check_t info = bad, unev = bad;
  info.informative = true;
  unev.evaluated = false;
  sw_frequency_summary_t fq = {.significant = false, .change = -0.001};
  char why[256];

  /* nothing wrong */
  double none[] = {NAN};
  CHECK(sw_condition_decide(&r, &ok, 1, none, 1, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_GOOD);
  CHECK_STR(why, "");
  /* an informative or unevaluated failing row does not count */
  sw_code_check_t soft[] = {ok, info, unev};
  CHECK(sw_condition_decide(&r, soft, 3, NULL, 0, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_GOOD);
  /* a failing code check raises an alert, named */
  sw_code_check_t hard[] = {ok, bad};
  CHECK(sw_condition_decide(&r, hard, 2, NULL, 0, 0, NULL, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK(strstr(why, "deflection L/1600 fails") != NULL);
  /* degrees: below 10 good, 10 watch, 25 alert; the largest counts */
  double a1[] = {9.9, NAN, 3};
  CHECK(sw_condition_decide(&r, NULL, 0, a1, 3, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_GOOD);
  double a2[] = {4, 10};
  CHECK(sw_condition_decide(&r, NULL, 0, a2, 2, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_WATCH);
  CHECK(strstr(why, "10.0 % reaches the watch level") != NULL);
  double a3[] = {12, 25, 7};
  CHECK(sw_condition_decide(&r, NULL, 0, a3, 3, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK(strstr(why, "25.0 % reaches the alert level") != NULL);
  /* a significant drop of f1 is watched; a significant rise is not */
  fq.significant = true;
  fq.change = -0.012;
  fq.z = -4.3;
  CHECK(sw_condition_decide(&r, &ok, 1, NULL, 0, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_WATCH);
  CHECK(strstr(why, "dropped 1.20 %") != NULL);
  r.watch_on_f1_drop = false;
  CHECK(sw_condition_decide(&r, &ok, 1, NULL, 0, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_GOOD);
  r.watch_on_f1_drop = true;
  fq.change = 0.012;
  CHECK(sw_condition_decide(&r, &ok, 1, NULL, 0, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_GOOD);
  /* f1 at the reference temperature (issue 17): a drop of 5 %, extrapolated far
   * beyond the baseline's temperatures, is still a watch and says so */
  fq.change = -0.05;
  fq.z = -12;
  fq.normalised = fq.extrapolated = true;
  fq.reference_c = 15;
  CHECK(sw_condition_decide(&r, &ok, 1, NULL, 0, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_WATCH);
  CHECK(strstr(why, "first frequency at 15 degC dropped 5.00 %") != NULL);
  CHECK(strstr(why, "extrapolated beyond the baseline") != NULL);
  fq.normalised = fq.extrapolated = false;
  fq.z = -4.3;
  /* a watch never lowers an alert, and all reasons are kept */
  fq.change = -0.012;
  CHECK(sw_condition_decide(&r, hard, 2, a2, 2, 0, &fq, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK(strstr(why, "fails") && strstr(why, "watch level") && strstr(why, "dropped"));
  /* configurable levels */
  r.alert_alpha_pct = 8;
  CHECK(sw_condition_decide(&r, NULL, 0, a2, 2, 0, NULL, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  /* a short buffer is cut, not overrun */
  char tiny[12];
  memset(tiny, 'x', sizeof tiny);
  CHECK(sw_condition_decide(&r, hard, 2, a2, 2, 0, &fq, NULL, tiny, sizeof tiny) == SW_CONDITION_ALERT);
  CHECK(memchr(tiny, '\0', sizeof tiny) != NULL);
  return check_summary();
}
