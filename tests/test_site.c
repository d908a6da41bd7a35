/* The static site's shape on a long line and its caches (issue 22): a synthetic output
 * folder of assessments (no reports run), the site written, changed and written again.
 * - a line of more than 200 spans: the index shows its schematic (line.svg, a square a
 *   span coloured by condition), lists its bridges and only the spans not in good
 *   condition, with the count of the others; every page under 100 kB;
 * - a bridge grid of more than 1200 cells: each span's latest period a link, the
 *   others text (reached through the span's page);
 * - a second writing with nothing changed writes nothing; one period changed writes
 *   its page, its span's, its bridge's and the line's; a deleted page comes back. */
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_report.h"

static int write_assessment(sw_ctx_t *ctx, const char *root, const char *bridge, unsigned span, unsigned k,
                            const char *cond, const char *why) {
  char dir[1024], path[1100];
  snprintf(dir, sizeof dir, "%s/%s/span-%u/%u-%02u", root, bridge, span, 2024 + k / 12, k % 12 + 1);
  if (sw_mkdir_p(ctx, dir) != SW_OK) return -1;
  json_t *a = json_pack("{s:i, s:i, s:s, s:s, s:s, s:f, s:f}", "schema", SW_ASSESSMENT_SCHEMA, "span",
                        (int)span, "baseline", "2024-01", "condition", cond, "condition_reasons", why,
                        "f1_hz", 8.0 - 0.01 * k, "d_max_mm", 0.4);
  snprintf(path, sizeof path, "%s/assessment.json", dir);
  int bad = !a || json_dump_file(a, path, JSON_INDENT(2));
  json_decref(a);
  return bad ? -1 : 0;
}

static char *slurp(const char *path) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char *text = NULL;
  size_t n = 0;
  return sw_file_read_all(&ctx, path, (size_t)64 << 20, &text, &n) == SW_OK ? text : NULL;
}

static size_t count(const char *hay, const char *needle) {
  size_t n = 0;
  for (const char *p = hay ? strstr(hay, needle) : NULL; p; p = strstr(p + 1, needle))
    n++;
  return n;
}

static long file_size(const char *path) {
  struct stat sb;
  return stat(path, &sb) == 0 ? (long)sb.st_size : -1;
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char root[] = "/tmp/sw-test-site-XXXXXX";
  if (!mkdtemp(root)) return 1;
  sw_template_t *t = NULL;
  CHECK_SETUP(sw_template_builtin(&ctx, "en", &t), ctx.msg);

  /* viaduct: 201 spans of one period, every 50th on watch; big: 50 spans x 25 periods */
  int bad = 0;
  for (unsigned s = 1; s <= 201 && !bad; s++)
    bad = write_assessment(&ctx, root, "viaduct", s, 0, s % 50 == 0 ? "watch" : "good",
                           s % 50 == 0 ? "a reason" : "");
  for (unsigned s = 1; s <= 50 && !bad; s++)
    for (unsigned k = 0; k < 25 && !bad; k++)
      bad = write_assessment(&ctx, root, "big", s, k, "good", "");
  CHECK_SETUP(bad, ctx.msg);

  sw_site_stats_t st;
  CHECK(sw_report_site_write(&ctx, root, "long line", t, NULL, NULL, &st) == SW_OK);
  CHECK(st.periods == 201 + 50 * 25);
  CHECK(st.written == st.pages);
  CHECK(st.largest_bytes < 100 * 1024);
  char path[1200];
  snprintf(path, sizeof path, "%s/index.html", root);
  char *index = slurp(path);
  CHECK(index != NULL);
  CHECK_CONTAINS(index ? index : "", "<h2>Bridges</h2>");
  /* the bridges' rows: big 50 spans all good, viaduct 201 with 4 on watch */
  CHECK_CONTAINS(index ? index : "", "big</a></td><td class=\"n\">50</td><td class=\"n\">50</td>");
  CHECK_CONTAINS(index ? index : "", "viaduct</a></td><td class=\"n\">201</td><td class=\"n\">197</td><td "
                                     "class=\"n\">4</td><td class=\"n\">0</td>");
  /* of the spans, the 4 on watch only, and the count of the others */
  CHECK(count(index, "<tr><td><a href=\"viaduct/index.html\">viaduct</a></td><td data-v=") == 4);
  CHECK(count(index, "<tr><td><a href=\"big/index.html\">") == 1); /* its row in the bridges' table */
  CHECK_CONTAINS(index ? index : "", "The 247 span(s) in good condition are on their bridges' pages.");
  CHECK_CONTAINS(index ? index : "",
                 "<img src=\"line.svg\" alt=\"Schematic of the line: 2 bridge(s), 251 span(s)");
  free(index);
  CHECK(file_size(path) < 100 * 1024);
  /* the schematic: a square a span, the 4 on watch in the orange path, none on alert */
  snprintf(path, sizeof path, "%s/line.svg", root);
  char *svg = slurp(path);
  CHECK(count(svg, "h6v6h-6z") == 251);
  const char *watch = svg ? strstr(svg, "<path fill=\"#e69f00\"") : NULL;
  CHECK(watch && count(watch, "h6v6h-6z") == 4); /* the last path: no alert */
  CHECK(svg && !strstr(svg, "#d55e00"));
  free(svg);

  /* big's grid: 1250 cells, each span's latest period linked, the other 24 text */
  snprintf(path, sizeof path, "%s/big/index.html", root);
  char *grid = slurp(path);
  CHECK(count(grid, "<td class=\"t-good\">") == 50 * 24);
  CHECK(count(grid, "<td class=\"c-good\"><a href=\"span-") == 50);
  CHECK_CONTAINS(grid ? grid : "", "<td class=\"c-good\"><a href=\"span-7/2026-01/index.html\">");
  free(grid);
  CHECK(file_size(path) < 100 * 1024);
  /* viaduct's grid of 201 cells: every cell a link */
  snprintf(path, sizeof path, "%s/viaduct/index.html", root);
  grid = slurp(path);
  CHECK(count(grid, "<td class=\"t-") == 0);
  CHECK(count(grid, "/2024-01/index.html\">") == 201);
  free(grid);

  /* again, nothing changed: nothing written */
  sw_site_stats_t st2;
  CHECK(sw_report_site_write(&ctx, root, "long line", t, NULL, NULL, &st2) == SW_OK);
  CHECK(st2.written == 0);
  CHECK(st2.pages == st.pages && st2.periods == st.periods);

  /* span 7 of viaduct on alert tonight: its period page, its span's, the bridge's grid
   * and the line's index and schematic written, nothing else; the line lists it */
  CHECK_SETUP(write_assessment(&ctx, root, "viaduct", 7, 0, "alert", "tonight's reason"), ctx.msg);
  CHECK(sw_report_site_write(&ctx, root, "long line", t, NULL, NULL, &st2) == SW_OK);
  CHECK(st2.written == 5);
  snprintf(path, sizeof path, "%s/line.svg", root);
  svg = slurp(path);
  const char *alert = svg ? strstr(svg, "<path fill=\"#d55e00\" d=\"") : NULL;
  CHECK(alert && count(alert, "h6v6h-6z") == 1);
  free(svg);
  snprintf(path, sizeof path, "%s/index.html", root);
  index = slurp(path);
  CHECK(count(index, "<tr><td><a href=\"viaduct/index.html\">viaduct</a></td><td data-v=") == 5);
  CHECK_CONTAINS(index ? index : "", "tonight&#39;s reason");
  free(index);
  snprintf(path, sizeof path, "%s/viaduct/span-7/2024-01/index.html", root);
  char *page = slurp(path);
  CHECK_CONTAINS(page ? page : "", "tonight&#39;s reason");

  /* a page deleted: written again, the same bytes, alone */
  remove(path);
  CHECK(sw_report_site_write(&ctx, root, "long line", t, NULL, NULL, &st2) == SW_OK);
  CHECK(st2.written == 1);
  char *again = slurp(path);
  CHECK(page && again && strcmp(page, again) == 0);
  free(page);
  free(again);

  /* the caches in use: a span's page edited by hand (its folders as they were) is not
   * read again, so not put back; the assessments are not read either */
  snprintf(path, sizeof path, "%s/big/span-3/index.html", root);
  FILE *f = fopen(path, "a");
  if (f) fputs("<!-- edited -->\n", f), fclose(f);
  long edited = file_size(path);
  CHECK(sw_report_site_write(&ctx, root, "long line", t, NULL, NULL, &st2) == SW_OK);
  CHECK(st2.written == 0 && file_size(path) == edited);

  /* another line name: every page's crumbs change, the caches are not used */
  CHECK(sw_report_site_write(&ctx, root, "renamed line", t, NULL, NULL, &st2) == SW_OK);
  /* all but the stylesheet and the 251 spans' trends figures, which do not name the line */
  CHECK(st2.written == st.pages - 1 - 251);
  snprintf(path, sizeof path, "%s/big/span-50/trends.svg", root);
  CHECK(file_size(path) > 0);
  snprintf(path, sizeof path, "%s/viaduct/span-201/trends.svg", root);
  CHECK(file_size(path) > 0);

  sw_template_destroy(t);
  check_remove_dir(root);
  return check_summary();
}
