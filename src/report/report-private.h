/* Shared by the report module's files, not part of its API (sw_report.h): the text
 * buffer and words of the static site (site.c, site_pages.c). */
#ifndef SW_REPORT_PRIVATE_H
#define SW_REPORT_PRIVATE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <jansson.h>

#include "sw_report.h"

/* A text growing in memory; a failed allocation is kept (oom) and reported once. */
typedef struct rp_buf {
  char *p;
  size_t n, cap;
  bool oom;
} rp_buf_t;

void rp_put(rp_buf_t *b, const char *s, size_t n);
void rp_puts(rp_buf_t *b, const char *s);
void rp_printf(rp_buf_t *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* s escaped for HTML text and attribute values (& < > " '). */
void rp_esc(rp_buf_t *b, const char *s);
/* s as one percent-encoded URL path segment (all but A-Z a-z 0-9 - . _ ~), for hrefs. */
void rp_url(rp_buf_t *b, const char *s);
void rp_buf_free(rp_buf_t *b);
/* A path into buf (cut at n: the site's folder is checked to leave room). */
void rp_pathf(char *buf, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* The fixed words of the site in the template's language (en, zh-CN), beside the
 * template's own labels (condition words, table heads). */
typedef struct rp_words {
  const char *line, *overview, *bridge, *span, *period, *periods, *latest, *condition, *reason, *f1, *f1_ref,
      *d_max, *findings, *life, *none, *filter, *filter_hint, *report_pdf, *assessment_json, *figures,
      *trends, *overview_pdf, *numbers, *code_checks, *located, *fatigue, *loads, *not_assessed, *summary_fmt,
      *span_fmt, *trends_alt_fmt, *figure_fmt, *sort_hint, *baseline, *f1_baseline, *f1_change, *damping,
      *passages, *passages_used, *value_col, *shown_fmt, *no_trends, *bridges, *spans_col, *watch_alert,
      *good_listed_fmt, *gauges, *gauges_fmt, *schematic, *schematic_alt_fmt, *cls_gauge_fault,
      *cls_undecided;
  const char *fig[13]; /* the titles of figures 1 to 12 (index 0 unused) */
} rp_words_t;
/* The words as one array of strings (translated, hashed in a loop). */
#define RP_WORDS_N (sizeof(rp_words_t) / sizeof(const char *))
_Static_assert(sizeof(rp_words_t) % sizeof(const char *) == 0, "rp_words_t holds strings only");
typedef union rp_words_view {
  rp_words_t w;
  const char *s[RP_WORDS_N];
} rp_words_view_t;

/* The site's words in tr's language (NULL: English). */
void rp_words_init(rp_words_t *w, const sw_tr_t *tr);

/* The condition as a CSS class and sort key (alert 2, watch 1, good 0, unknown -1). */
const char *rp_condition_class(bool has, sw_condition_t c);
int rp_condition_rank(bool has, sw_condition_t c);
/* The template's word for it ("—" when unknown). */
const char *rp_condition_word(const sw_template_t *t, bool has, sw_condition_t c);

/* A page's head: doctype, html with lang, title (escaped), the stylesheet at
 * root/site.css (root: "" or "../" ...), and the navigation trail of crumbs[0..n):
 * pairs of href (NULL for the current page) and text. */
void rp_page_begin(rp_buf_t *b, const char *lang, const char *title, const char *root,
                   const char *const *crumbs, size_t n_crumbs);
void rp_page_end(rp_buf_t *b, const char *script);

/* A number with decimals, or "—" when not finite. */
void rp_num(rp_buf_t *b, double v, int decimals);
/* The findings of a stored assessment as "S05 15 (14–17) possible gauge fault, S17 30"
 * (the class where it is not a degradation; none: the word). */
void rp_findings(rp_buf_t *b, const sw_stored_assessment_t *s, const rp_words_t *w);
/* The governing fatigue detail's remaining life ("> 1000", "—"). */
void rp_life(rp_buf_t *b, const sw_stored_assessment_t *s);
/* The gauges needing attention of a stored assessment as "S05, S09" (none: the word;
 * "—" in one stored before the gauges' health, issue 24). */
void rp_gauges(rp_buf_t *b, const sw_stored_assessment_t *s, const rp_words_t *w);

/* One period of a span, read from its folder. */
typedef struct rp_period {
  char name[64];
  char *text; /* assessment.json */
  json_t *json;
  sw_stored_assessment_t sa;
  char **files; /* the folder's files, sorted (index.html left out) */
  size_t n_files;
} rp_period_t;

typedef struct rp_site rp_site_t;

/* Writes the page of period p of span `span` of bridge (OUT/<bridge>/span-N/<p>/index.html). */
sw_status_t rp_period_page(sw_ctx_t *ctx, rp_site_t *s, const char *bridge, unsigned span,
                           const rp_period_t *p);
/* Writes the page of a span and its trends figure (OUT/<bridge>/span-N/index.html,
 * trends.svg) from its periods, oldest first. */
sw_status_t rp_span_page(sw_ctx_t *ctx, rp_site_t *s, const char *bridge, unsigned span, const rp_period_t *p,
                         size_t n);

/* Writes b's text to path unless the file there holds exactly that text already
 * (atomically; counted in the site's statistics, printed to its stream). Frees nothing. */
sw_status_t rp_site_put(sw_ctx_t *ctx, rp_site_t *s, const char *path, const rp_buf_t *b);
/* The site's template and words. */
const sw_template_t *rp_site_template(const rp_site_t *s);
const rp_words_t *rp_site_words(const rp_site_t *s);
/* The site's catalogue (NULL: English). */
const sw_tr_t *rp_site_tr(const rp_site_t *s);
const char *rp_site_dir(const rp_site_t *s);
/* The line's name, the first crumb of every page. */
const char *rp_site_title(const rp_site_t *s);
/* Counts a file of the site left as it was without comparing (its key matched). */
void rp_site_kept(rp_site_t *s);

/* FNV-1a, 64 bits, over n bytes continuing from h (start: RP_FNV_START). */
#define RP_FNV_START 14695981039346656037ull
uint64_t rp_fnv(uint64_t h, const void *data, size_t n);

/* What the bridge's grid and the line's table need of a span. */
typedef struct rp_span {
  unsigned span;
  size_t n_periods;
  char (*period)[64]; /* oldest first; the last is the latest */
  int *rank;          /* condition rank per period (rp_condition_rank) */
  char *row;          /* the span's row of the line's table (HTML) */
  size_t n_attention; /* gauges needing attention in the latest period */
} rp_span_t;
void rp_span_free(rp_span_t *sp);

/* ---- the span cache (site_cache.c) ---- */
/* The signature of span folder sdir's period folders names[0..n) (those holding an
 * assessment.json): each folder's and its assessment's inode, size and times, whether
 * its page is there, and whether the span's page is. False if a name cannot be kept
 * in the cache (a line break in it). */
bool rp_span_sig(rp_buf_t *sig, const char *sdir, char *const *names, size_t n);
/* Fills sp from sdir's cache when the cache was written under key with signature sig;
 * *pages: the span's files of the site. False when there is none or it differs. */
bool rp_span_cache_load(const char *sdir, uint64_t key, const rp_buf_t *sig, rp_span_t *sp, size_t *pages);
/* Writes sdir's cache: sp's periods, ranks and row under key and sig. */
sw_status_t rp_span_cache_store(sw_ctx_t *ctx, const char *sdir, uint64_t key, const rp_buf_t *sig,
                                const rp_span_t *sp, size_t pages);

#endif
