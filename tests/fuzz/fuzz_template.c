/* Fuzz harness of the report template parser (sw_template_parse) and of the
 * placeholder expansion the layout does with it. A template that parses has every
 * text, header, footer and PDF meta field expanded from a small fixed span assessment
 * (values with markup characters in them): the expansion must succeed (the parser
 * checked the placeholders), and what the layout hands to Pango as markup -- texts,
 * and each side of the header and footer, which the layout splits at " | " -- must be
 * valid markup (the parser promises to refuse bad markup, so none reaches a page). */
#include <jansson.h>
#include <pango/pango.h>
#include <string.h>

#include "fuzz.h"
#include "sw_report.h"

#define NAME "fuzz.tmpl"

static json_t *vars;

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  json_error_t je;
  vars = json_loads(
      "{\"span\": 2, \"bridge\": \"yang-zhuang\", \"period\": \"2026-12\", \"baseline\": null,"
      " \"calibrated\": true, \"model_update\": {\"stiffness_factor\": 1.0412, \"mass_kg_m\": 35541,"
      " \"f1_model_hz\": 8.1586}, \"passages\": 30, \"passages_used\": 29, \"passages_unmatched\": 1,"
      " \"passages_rejected\": 0, \"f1_hz\": 8.13421, \"f1_baseline_hz\": 8.1586,"
      " \"f1_change_pct\": -0.0001, \"f1_z\": -5.04, \"f1_significant\": false,"
      " \"damping_ratio\": 0.021, \"d_max_mm\": 1e300, \"located\": \"16.3 m & 4.3 m <2>\","
      " \"condition\": \"alert\", \"condition_reasons\": \"alpha > 25 % & \\\"f1\\\" < 'x'\","
      " \"program_version\": \"0.1.0\", \"generated\": \"2026-12-15T03:00:00Z\","
      " \"page\": 3, \"pages\": 7}",
      0, &je);
  if (!vars) {
    fprintf(stderr, "fuzz_template: fixed JSON: %s\n", je.text);
    exit(1);
  }
  return 0;
}

static void check_markup(const char *what, size_t line, const char *s) {
  GError *err = NULL;
  gboolean ok = pango_parse_markup(s, -1, 0, NULL, NULL, NULL, &err);
  FUZZ_ASSERT(ok, "%s of line %zu, expanded, is not markup: %s: \"%s\"", what, line, err ? err->message : "?",
              s);
}

static char *expand(sw_ctx_t *ctx, const sw_template_t *t, const char *text, size_t line, bool markup) {
  char *s = sw_template_expand(ctx, t, text, line, vars, markup);
  FUZZ_ASSERT(s != NULL, "a parsed text does not expand: %s", ctx->msg);
  return s;
}

/* The layout's header_footer: split at the first " | ", each side expanded as markup. */
static void check_header(sw_ctx_t *ctx, const sw_template_t *t, const char *what, const char *text,
                         size_t line) {
  if (!text) return;
  const char *bar = strstr(text, " | ");
  char *left = g_strndup(text, bar ? (gsize)(bar - text) : strlen(text));
  char *s = expand(ctx, t, left, line, true);
  check_markup(what, line, s);
  free(s);
  g_free(left);
  if (bar) {
    s = expand(ctx, t, bar + 3, line, true);
    check_markup(what, line, s);
    free(s);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  sw_template_t *t = NULL;
  sw_status_t st = sw_template_parse(&ctx, (const char *)data, size, NAME, &t);
  if (fuzz_verbose()) fprintf(stderr, "fuzz_template: %s\n", st == SW_OK ? "a template" : ctx.msg);
  if (st != SW_OK) {
    FUZZ_ASSERT(t == NULL, "a template with status %d", (int)st);
    FUZZ_ASSERT(st == SW_ECONFIG || st == SW_ENOMEM, "status %d (%s)", (int)st, ctx.msg);
    FUZZ_ASSERT(strncmp(ctx.msg, NAME, strlen(NAME)) == 0, "message does not name the file: %s", ctx.msg);
    return 0;
  }
  FUZZ_ASSERT(t->n_items > 0, "a template that lays out nothing");
  for (size_t i = 0; i < t->n_items; i++) {
    const sw_template_item_t *it = &t->item[i];
    if (!it->text) continue;
    char *s = expand(&ctx, t, it->text, it->line, true);
    check_markup("text", it->line, s);
    free(s);
  }
  check_header(&ctx, t, "header", t->header, t->header_line);
  check_header(&ctx, t, "footer", t->footer, t->footer_line);
  for (size_t m = 0; m < SW_TEMPLATE_META_COUNT; m++)
    if (t->meta[m]) free(expand(&ctx, t, t->meta[m], t->meta_line[m], false));
  sw_template_destroy(t);
  return 0;
}
