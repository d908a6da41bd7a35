/* The static site's pages of a span and of a span-period (site.c writes the line's
 * and the bridges'): the numbers and tables of the assessment, the figures the report
 * drew, and the span's trends over its periods drawn as SVG by sw_fig_trends. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report-private.h"

#define PAGE_PATH_MAX 4800
/* the trends figure's size on the page: the report's figure size (points) */
#define TRENDS_W_PT (595.0 * 0.9)
#define TRENDS_H_PT (595.0 * 0.9 * 0.625)

static double jnum(const json_t *o, const char *k) {
  const json_t *v = json_object_get(o, k);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

static const char *jstr(const json_t *o, const char *k) {
  const char *s = json_string_value(json_object_get(o, k));
  return s ? s : "—";
}

static bool has_file(const rp_period_t *p, const char *name) {
  for (size_t i = 0; i < p->n_files; i++)
    if (strcmp(p->files[i], name) == 0) return true;
  return false;
}

/* A figure file's number and title word: "fig-7-calibration-S05.png" -> 7,
 * "calibration curve S05". 0 for a file that is no figure PNG. */
static unsigned figure_of(const char *file, const rp_words_t *w, char *title, size_t n) {
  size_t len = strlen(file);
  if (strncmp(file, "fig-", 4) != 0 || len < 9 || strcmp(file + len - 4, ".png") != 0) return 0;
  char *end;
  unsigned long k = strtoul(file + 4, &end, 10);
  if (end == file + 4 || *end != '-' || k == 0 || k > 99) return 0;
  const char *rest = end + 1;
  size_t rn = len - 4 - (size_t)(rest - file);
  if (k == 7 && rn > 12 && strncmp(rest, "calibration-", 12) == 0)
    snprintf(title, n, "%s %.*s", w->fig[7], (int)(rn - 12), rest + 12);
  else if (k < sizeof w->fig / sizeof *w->fig)
    snprintf(title, n, "%s", w->fig[k]);
  else { /* a figure this page has no word for: its file name's */
    snprintf(title, n, "%.*s", (int)rn, rest);
    for (char *c = title; *c; c++)
      if (*c == '-') *c = ' ';
  }
  return (unsigned)k;
}

typedef struct fig_ref {
  unsigned k;
  const char *file;
} fig_ref_t;

static int cmp_fig(const void *a, const void *b) {
  const fig_ref_t *x = a, *y = b;
  if (x->k != y->k) return x->k < y->k ? -1 : 1;
  return strcmp(x->file, y->file);
}

/* The figure PNGs of a period in figure order (caller frees). */
static fig_ref_t *figures(const rp_period_t *p, const rp_words_t *w, size_t *n) {
  fig_ref_t *f = calloc(p->n_files ? p->n_files : 1, sizeof *f);
  *n = 0;
  if (!f) return NULL;
  char title[256];
  for (size_t i = 0; i < p->n_files; i++) {
    unsigned k = figure_of(p->files[i], w, title, sizeof title);
    if (k) f[(*n)++] = (fig_ref_t){k, p->files[i]};
  }
  qsort(f, *n, sizeof *f, cmp_fig);
  return f;
}

static void th_row(rp_buf_t *b, const char *const *heads, size_t n) {
  rp_puts(b, "<thead><tr>");
  for (size_t k = 0; k < n; k++) {
    rp_puts(b, "<th scope=\"col\">");
    rp_esc(b, heads[k]);
    rp_puts(b, "</th>");
  }
  rp_puts(b, "</tr></thead>\n<tbody>\n");
}

static void h2(rp_buf_t *b, const char *text) {
  rp_puts(b, "<h2>");
  rp_esc(b, text);
  rp_puts(b, "</h2>\n");
}

/* A number cell with %.4g, "—" when missing. */
static void td_g(rp_buf_t *b, double v) {
  rp_puts(b, "<td class=\"n\">");
  if (isfinite(v))
    rp_printf(b, "%.4g", v);
  else
    rp_puts(b, "—");
  rp_puts(b, "</td>");
}

static void td_text(rp_buf_t *b, const char *s) {
  rp_puts(b, "<td>");
  rp_esc(b, s);
  rp_puts(b, "</td>");
}

static void num_row(rp_buf_t *b, const char *what, double v, int decimals) {
  rp_puts(b, "<tr><th scope=\"row\">");
  rp_esc(b, what);
  rp_puts(b, "</th><td class=\"n\">");
  rp_num(b, v, decimals);
  rp_puts(b, "</td></tr>\n");
}

/* The period's numbers: passages, f1 and its change, d_max, damping. */
static void numbers_table(rp_buf_t *b, const rp_period_t *p, const rp_words_t *w, const sw_template_t *t) {
  const json_t *j = p->json;
  h2(b, w->numbers);
  rp_puts(b, "<table>\n<tbody>\n<tr><th scope=\"row\">");
  rp_esc(b, w->baseline);
  rp_puts(b, "</th><td>");
  rp_esc(b, p->sa.baseline);
  rp_puts(b, "</td></tr>\n");
  num_row(b, w->passages, jnum(j, "passages"), 0);
  num_row(b, w->passages_used, jnum(j, "passages_used"), 0);
  num_row(b, w->f1, p->sa.f1_hz, 3);
  num_row(b, w->f1_baseline, jnum(j, "f1_baseline_hz"), 3);
  rp_puts(b, "<tr><th scope=\"row\">");
  rp_esc(b, w->f1_change);
  rp_puts(b, "</th><td class=\"n\">");
  rp_num(b, jnum(j, "f1_change_pct"), 2);
  rp_puts(b, ", ");
  rp_num(b, jnum(j, "f1_z"), 1);
  rp_puts(b, "</td></tr>\n");
  if (isfinite(p->sa.f1_normalised_hz)) num_row(b, w->f1_ref, p->sa.f1_normalised_hz, 3);
  if (isfinite(p->sa.temperature_c)) num_row(b, t->label[SW_LABEL_tp_median], p->sa.temperature_c, 1);
  num_row(b, w->d_max, p->sa.d_max_mm, 3);
  num_row(b, w->damping, jnum(j, "damping_ratio"), 4);
  rp_puts(b, "<tr><th scope=\"row\">");
  rp_esc(b, w->life);
  rp_puts(b, "</th><td class=\"n\">");
  rp_life(b, &p->sa);
  rp_puts(b, "</td></tr>\n</tbody>\n</table>\n");
}

static void checks_table(rp_buf_t *b, const json_t *j, const rp_words_t *w, const sw_template_t *t) {
  const json_t *cc = json_object_get(j, "code_checks");
  if (!json_array_size(cc)) return;
  h2(b, w->code_checks);
  const char *const *L = (const char *const *)t->label;
  const char *heads[] = {L[SW_LABEL_cc_code],  L[SW_LABEL_cc_check], L[SW_LABEL_cc_quantity],
                         L[SW_LABEL_cc_value], L[SW_LABEL_cc_limit], L[SW_LABEL_cc_margin],
                         L[SW_LABEL_cc_result]};
  rp_puts(b, "<div class=\"scroll\"><table>\n");
  th_row(b, heads, sizeof heads / sizeof *heads);
  size_t i;
  const json_t *c;
  json_array_foreach(cc, i, c) {
    const char *q = jstr(c, "quantity");
    bool ev = json_is_true(json_object_get(c, "evaluated")),
         inf = json_is_true(json_object_get(c, "informative"));
    const char *res = !ev                                        ? L[SW_LABEL_not_evaluated]
                      : inf                                      ? L[SW_LABEL_informative]
                      : json_is_true(json_object_get(c, "pass")) ? L[SW_LABEL_pass]
                                                                 : L[SW_LABEL_fail];
    rp_puts(b, "<tr>");
    td_text(b, jstr(c, "code"));
    td_text(b, jstr(c, "name"));
    /* deflections in mm, as the report prints them (the JSON holds metres) */
    bool defl = strcmp(q, "deflection") == 0;
    double k = defl ? 1e3 : 1;
    rp_puts(b, "<td>");
    rp_esc(b, strcmp(q, "frequency") == 0 ? L[SW_LABEL_frequency] : defl ? L[SW_LABEL_deflection] : q);
    rp_puts(b, strcmp(q, "frequency") == 0 ? " (Hz)" : defl ? " (mm)" : "");
    rp_puts(b, "</td>");
    td_g(b, k * jnum(c, "value"));
    td_g(b, k * jnum(c, "limit"));
    td_g(b, jnum(c, "margin"));
    td_text(b, res);
    rp_puts(b, "</tr>\n");
  }
  rp_puts(b, "</tbody>\n</table></div>\n");
}

static void findings_table(rp_buf_t *b, const json_t *j, const rp_words_t *w, const sw_template_t *t) {
  h2(b, w->located);
  const json_t *dm = json_object_get(j, "damage");
  const char *const *L = (const char *const *)t->label;
  if (!json_array_size(dm)) {
    rp_puts(b, "<p>");
    rp_esc(b,
           json_is_false(json_object_get(j, "located")) ? L[SW_LABEL_not_located] : L[SW_LABEL_no_findings]);
    rp_puts(b, "</p>\n");
    return;
  }
  const char *heads[] = {L[SW_LABEL_fd_sensor], L[SW_LABEL_fd_x],     L[SW_LABEL_fd_delta], L[SW_LABEL_fd_z],
                         L[SW_LABEL_fd_beta],   L[SW_LABEL_fd_alpha], L[SW_LABEL_fd_basis]};
  rp_puts(b, "<div class=\"scroll\"><table>\n");
  th_row(b, heads, sizeof heads / sizeof *heads);
  size_t i;
  const json_t *d;
  json_array_foreach(dm, i, d) {
    rp_puts(b, "<tr>");
    td_text(b, jstr(d, "sensor"));
    td_g(b, jnum(d, "x_m"));
    td_g(b, jnum(d, "delta_strain_ue"));
    td_g(b, jnum(d, "z_score"));
    td_g(b, jnum(d, "beta_pct"));
    rp_puts(b, "<td class=\"n\">");
    rp_num(b, jnum(d, "alpha_pct"), 1);
    const json_t *ci = json_object_get(d, "alpha_ci_pct");
    if (json_array_size(ci) == 2) {
      rp_puts(b, " (");
      rp_num(b, json_number_value(json_array_get(ci, 0)), 1);
      rp_puts(b, " … ");
      rp_num(b, json_number_value(json_array_get(ci, 1)), 1);
      rp_puts(b, ")");
    }
    rp_puts(b, "</td>");
    td_text(b, jstr(d, "alpha_basis"));
    rp_puts(b, "</tr>\n");
  }
  rp_puts(b, "</tbody>\n</table></div>\n");
}

static void fatigue_table(rp_buf_t *b, const json_t *j, const rp_words_t *w, const sw_template_t *t) {
  const json_t *ds = json_object_get(json_object_get(j, "fatigue"), "details");
  if (!json_array_size(ds)) return;
  h2(b, w->fatigue);
  const char *const *L = (const char *const *)t->label;
  const char *heads[] = {L[SW_LABEL_ft_detail],        L[SW_LABEL_ft_curve],        L[SW_LABEL_ft_equivalent],
                         L[SW_LABEL_ft_damage_period], L[SW_LABEL_ft_damage_total], L[SW_LABEL_ft_life]};
  rp_puts(b, "<div class=\"scroll\"><table>\n");
  th_row(b, heads, sizeof heads / sizeof *heads);
  size_t i;
  const json_t *d;
  json_array_foreach(ds, i, d) {
    rp_puts(b, "<tr>");
    td_text(b, jstr(d, "name"));
    td_text(b, jstr(d, "curve"));
    td_g(b, jnum(d, "equivalent_range_MPa"));
    td_g(b, jnum(d, "damage_period"));
    td_g(b, jnum(d, "damage_total"));
    double y = jnum(d, "remaining_life_years");
    rp_puts(b, "<td class=\"n\">");
    if (json_is_true(json_object_get(d, "remaining_life_capped"))) rp_puts(b, "&gt; ");
    rp_num(b, y, y < 10 ? 1 : 0);
    rp_puts(b, "</td></tr>\n");
  }
  rp_puts(b, "</tbody>\n</table></div>\n");
}

static void loads_table(rp_buf_t *b, const json_t *j, const rp_words_t *w, const sw_template_t *t) {
  const json_t *ty = json_object_get(json_object_get(j, "loads"), "types");
  if (!json_array_size(ty)) return;
  h2(b, w->loads);
  const char *const *L = (const char *const *)t->label;
  const char *heads[] = {L[SW_LABEL_ld_train], L[SW_LABEL_ld_passages], L[SW_LABEL_ld_weighed],
                         L[SW_LABEL_ld_mean], L[SW_LABEL_ld_range]};
  rp_puts(b, "<div class=\"scroll\"><table>\n");
  th_row(b, heads, sizeof heads / sizeof *heads);
  size_t i;
  const json_t *d;
  json_array_foreach(ty, i, d) {
    rp_puts(b, "<tr>");
    td_text(b, jstr(d, "train"));
    td_g(b, jnum(d, "passages"));
    rp_puts(b, "<td class=\"n\">");
    rp_num(b, jnum(d, "weighed"), 0);
    rp_puts(b, " (");
    rp_num(b, jnum(d, "trusted"), 0);
    rp_puts(b, ")</td><td class=\"n\">");
    rp_num(b, jnum(d, "mean_mass_t"), 1);
    rp_puts(b, " ± ");
    rp_num(b, jnum(d, "sd_mass_t"), 1);
    rp_puts(b, "</td><td class=\"n\">");
    rp_num(b, jnum(d, "min_mass_t"), 1);
    rp_puts(b, " … ");
    rp_num(b, jnum(d, "max_mass_t"), 1);
    rp_puts(b, "</td></tr>\n");
  }
  rp_puts(b, "</tbody>\n</table></div>\n");
}

/* The condition: a traffic light, the word, the reasons. */
static void condition_block(rp_buf_t *b, const sw_stored_assessment_t *a, const sw_template_t *t) {
  rp_printf(b, "<p class=\"light %s\"><span class=\"dot\" aria-hidden=\"true\">●</span><span class=\"w\">",
            rp_condition_class(a->has_condition, a->condition));
  rp_esc(b, t->label[SW_LABEL_condition]);
  rp_puts(b, ": ");
  rp_esc(b, rp_condition_word(t, a->has_condition, a->condition));
  rp_puts(b, "</span></p>\n");
  if (a->has_reasons && *a->reasons) {
    rp_puts(b, "<p>");
    rp_esc(b, a->reasons);
    rp_puts(b, "</p>\n");
  }
}

static void figures_block(rp_buf_t *b, const rp_period_t *p, const rp_words_t *w) {
  size_t nf = 0;
  fig_ref_t *f = figures(p, w, &nf);
  if (!f) {
    b->oom = true;
    return;
  }
  if (nf) h2(b, w->figures);
  char title[256], cap[400], pdf[300];
  for (size_t i = 0; i < nf; i++) {
    figure_of(f[i].file, w, title, sizeof title);
    snprintf(cap, sizeof cap, w->figure_fmt, f[i].k, title);
    snprintf(pdf, sizeof pdf, "%.*s.pdf", (int)(strlen(f[i].file) - 4), f[i].file);
    const char *target = has_file(p, pdf) ? pdf : f[i].file;
    rp_puts(b, "<figure><a href=\"");
    rp_url(b, target);
    rp_puts(b, "\"><img src=\"");
    rp_url(b, f[i].file);
    rp_puts(b, "\" alt=\"");
    rp_esc(b, cap);
    rp_puts(b, "\"></a><figcaption>");
    rp_esc(b, cap);
    rp_puts(b, "</figcaption></figure>\n");
  }
  free(f);
}

sw_status_t rp_period_page(sw_ctx_t *ctx, rp_site_t *s, const char *bridge, unsigned span,
                           const rp_period_t *p) {
  const rp_words_t *w = rp_site_words(s);
  const sw_template_t *t = rp_site_template(s);
  char spanw[64], title[600];
  snprintf(spanw, sizeof spanw, w->span_fmt, span);
  snprintf(title, sizeof title, "%s, %s, %s", bridge, spanw, p->name);
  const char *crumbs[] = {"../../../index.html",
                          rp_site_title(s),
                          "../../index.html",
                          bridge,
                          "../index.html",
                          spanw,
                          NULL,
                          p->name};
  rp_buf_t b = {0};
  rp_page_begin(&b, t->lang, title, "../../../", crumbs, 4);
  condition_block(&b, &p->sa, t);
  rp_puts(&b, "<ul class=\"files\">");
  if (has_file(p, "report.pdf")) {
    rp_puts(&b, "<li><a href=\"report.pdf\">");
    rp_esc(&b, w->report_pdf);
    rp_puts(&b, "</a></li>");
  }
  rp_puts(&b, "<li><a href=\"assessment.json\">");
  rp_esc(&b, w->assessment_json);
  rp_puts(&b, "</a></li></ul>\n");
  numbers_table(&b, p, w, t);
  checks_table(&b, p->json, w, t);
  findings_table(&b, p->json, w, t);
  fatigue_table(&b, p->json, w, t);
  loads_table(&b, p->json, w, t);
  figures_block(&b, p, w);
  rp_page_end(&b, NULL);
  char path[PAGE_PATH_MAX];
  rp_pathf(path, sizeof path, "%s/%s/span-%u/%s/index.html", rp_site_dir(s), bridge, span, p->name);
  sw_status_t st = rp_site_put(ctx, s, path, &b);
  rp_buf_free(&b);
  return st;
}

/* span-N/trends.svg: sw_fig_trends over the periods of the latest's baseline, as the
 * reports draw figure 8. Its inputs' hash is kept in the file, and an SVG with the
 * same hash is not drawn again. *drawn: the file is there. */
static sw_status_t trends_svg(sw_ctx_t *ctx, rp_site_t *s, const char *sdir, unsigned span,
                              const rp_period_t *p, size_t n, bool *drawn) {
  *drawn = false;
  const rp_period_t *last = &p[n - 1];
  const char **per = calloc(n, sizeof *per), **txt = calloc(n, sizeof *txt);
  if (!per || !txt) {
    free(per), free(txt);
    return sw_fail(ctx, SW_ENOMEM, "out of memory");
  }
  size_t m = 0;
  char title[256];
  const sw_tr_t *tr = rp_site_tr(s);
  snprintf(title, sizeof title, sw_tr(tr, "Span %u across monitoring periods (baseline %s)"), span,
           last->sa.baseline);
  const json_t *tj = json_object_get(last->json, "temperature");
  double ref_c = json_is_true(json_object_get(tj, "normalised")) ? jnum(tj, "reference_c") : NAN;
  uint64_t h = rp_fnv(RP_FNV_START, sw_version(), strlen(sw_version()));
  h = rp_fnv(h, title, strlen(title));
  h = rp_fnv(h, &ref_c, sizeof ref_c);
  for (size_t i = 0; i < n; i++)
    if (strcmp(p[i].sa.baseline, last->sa.baseline) == 0) {
      per[m] = p[i].name, txt[m++] = p[i].text;
      h = rp_fnv(rp_fnv(h, p[i].name, strlen(p[i].name) + 1), p[i].text, strlen(p[i].text) + 1);
    }
  char path[PAGE_PATH_MAX], key[64];
  rp_pathf(path, sizeof path, "%s/trends.svg", sdir);
  snprintf(key, sizeof key, "<!-- strainwatch %016llx -->\n", (unsigned long long)h);
  char *old = NULL;
  size_t old_len = 0;
  sw_ctx_t fc;
  sw_ctx_init(&fc);
  if (sw_file_read_all(&fc, path, (size_t)64 << 20, &old, &old_len) != SW_OK) old = NULL, old_len = 0;
  const char *old_key = old ? strstr(old, "\n<!-- strainwatch ") : NULL;
  size_t kn = strlen(key), old_at = old_key ? (size_t)(old_key - old) + 1 : 0;
  sw_status_t st = SW_OK;
  if (old_key && old_len >= old_at + kn && memcmp(old + old_at, key, kn) == 0) {
    rp_site_kept(s);
    *drawn = true;
  } else {
    sw_chart_t *c = NULL;
    char *svg = NULL;
    size_t len = 0;
    sw_status_t rs = sw_fig_trends_tr(&fc, tr, per, txt, m, title, ref_c, &c);
    if (rs == SW_OK) rs = sw_chart_svg(&fc, c, TRENDS_W_PT, TRENDS_H_PT, &svg, &len);
    sw_chart_destroy(c);
    if (rs == SW_OK) {
      /* the key after the XML declaration; a drawing equal to the file's but for the
       * key leaves the file as it is (the inputs changed, the figure did not) */
      char *nl = memchr(svg, '\n', len);
      size_t at = nl ? (size_t)(nl - svg) + 1 : 0;
      bool same = old_key && old_at == at && memcmp(old, svg, at) == 0 && old_len >= kn &&
                  old_len - kn == len && memcmp(old + old_at + kn, svg + at, len - at) == 0;
      rp_buf_t b = {0};
      rp_put(&b, svg, at);
      rp_puts(&b, key);
      rp_put(&b, svg + at, len - at);
      if (same)
        rp_site_kept(s);
      else
        st = rp_site_put(ctx, s, path, &b);
      rp_buf_free(&b);
      *drawn = st == SW_OK;
    } else if (rs == SW_EDATA) {
      sw_log(ctx, SW_LOG_DEBUG, "span %u: no trends figure for the site: %s", span, fc.msg);
      remove(path);
    } else {
      st = sw_fail(ctx, rs, "span %u: the trends figure: %s", span, fc.msg);
    }
    free(svg);
  }
  free(old);
  free(per);
  free(txt);
  return st;
}

/* One period's row of the span's table. */
static void span_row(rp_buf_t *b, const rp_period_t *p, const rp_words_t *w, const sw_template_t *t) {
  const sw_stored_assessment_t *a = &p->sa;
  rp_buf_t d = {0};
  rp_url(&d, p->name);
  const char *dir = d.p ? d.p : "";
  rp_printf(b, "<tr><th scope=\"row\"><a href=\"%s/index.html\">", dir);
  rp_esc(b, p->name);
  rp_printf(b,
            "</a></th><td><a class=\"light %s\" href=\"%s/index.html\"><span class=\"dot\" "
            "aria-hidden=\"true\">●</span><span class=\"w\">",
            rp_condition_class(a->has_condition, a->condition), dir);
  rp_esc(b, rp_condition_word(t, a->has_condition, a->condition));
  rp_puts(b, "</span></a></td><td class=\"why\">");
  rp_esc(b, a->has_reasons ? a->reasons : "");
  rp_puts(b, "</td><td class=\"n\">");
  rp_num(b, a->f1_hz, 3);
  rp_puts(b, "</td><td class=\"n\">");
  rp_num(b, a->d_max_mm, 3);
  rp_puts(b, "</td><td>");
  rp_findings(b, a, w);
  rp_puts(b, "</td><td class=\"n\">");
  rp_life(b, a);
  rp_puts(b, "</td><td>");
  if (has_file(p, "report.pdf")) rp_printf(b, "<a href=\"%s/report.pdf\">PDF</a> ", dir);
  rp_printf(b, "<a href=\"%s/assessment.json\">JSON</a></td><td>", dir);
  size_t nf = 0;
  fig_ref_t *f = figures(p, w, &nf);
  char title[256], cap[400];
  for (size_t i = 0; f && i < nf; i++) {
    figure_of(f[i].file, w, title, sizeof title);
    snprintf(cap, sizeof cap, w->figure_fmt, f[i].k, title);
    rp_printf(b, "%s<a href=\"%s/", i ? " " : "", dir);
    rp_url(b, f[i].file);
    rp_puts(b, "\" title=\"");
    rp_esc(b, cap);
    rp_printf(b, "\">%u</a>", f[i].k);
  }
  if (!f) b->oom = true;
  free(f);
  rp_puts(b, "</td></tr>\n");
  rp_buf_free(&d);
}

sw_status_t rp_span_page(sw_ctx_t *ctx, rp_site_t *s, const char *bridge, unsigned span, const rp_period_t *p,
                         size_t n) {
  const rp_words_t *w = rp_site_words(s);
  const sw_template_t *t = rp_site_template(s);
  char spanw[64], title[600], sdir[PAGE_PATH_MAX];
  snprintf(spanw, sizeof spanw, w->span_fmt, span);
  snprintf(title, sizeof title, "%s, %s", bridge, spanw);
  rp_pathf(sdir, sizeof sdir, "%s/%s/span-%u", rp_site_dir(s), bridge, span);
  bool drawn = false;
  sw_status_t st = trends_svg(ctx, s, sdir, span, p, n, &drawn);
  if (st) return st;
  const char *crumbs[] = {"../../index.html", rp_site_title(s), "../index.html", bridge, NULL, spanw};
  rp_buf_t b = {0};
  rp_page_begin(&b, t->lang, title, "../../", crumbs, 3);
  condition_block(&b, &p[n - 1].sa, t);
  h2(&b, w->trends);
  if (drawn) {
    char alt[400];
    snprintf(alt, sizeof alt, w->trends_alt_fmt, span, n);
    rp_puts(&b, "<figure><img src=\"trends.svg\" alt=\"");
    rp_esc(&b, alt);
    rp_puts(&b, "\"></figure>\n");
  } else {
    rp_puts(&b, "<p>");
    rp_esc(&b, w->no_trends);
    rp_puts(&b, "</p>\n");
  }
  h2(&b, w->periods);
  const char *heads[] = {w->period,   w->condition, w->reason,   w->f1,     w->d_max,
                         w->findings, w->life,      "PDF, JSON", w->figures};
  rp_puts(&b, "<div class=\"scroll\"><table>\n");
  th_row(&b, heads, sizeof heads / sizeof *heads);
  for (size_t i = n; i-- > 0;) /* the latest first */
    span_row(&b, &p[i], w, t);
  rp_puts(&b, "</tbody>\n</table></div>\n");
  rp_page_end(&b, NULL);
  char path[PAGE_PATH_MAX + 16];
  rp_pathf(path, sizeof path, "%s/index.html", sdir);
  st = rp_site_put(ctx, s, path, &b);
  rp_buf_free(&b);
  return st;
}
