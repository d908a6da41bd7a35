/* The static site of an output folder (issue 22): the line's index.html, a page per
 * bridge, span and span-period (site_pages.c), read from the folders the reports
 * wrote. Pages carry no time of writing, so a page whose data did not change has the
 * same bytes, and it is then left alone (compared before it is replaced). */
#define _GNU_SOURCE /* syncfs */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "report-private.h"

#define SITE_PATH_MAX 4096
/* an assessment.json larger than this is not one */
#define SITE_JSON_MAX ((size_t)64 << 20)
/* A line of more spans: its index lists the bridges, and of the spans those not in
 * good condition; every span is a row of its bridge's grid (pages under 100 kB). */
#define SITE_FLAT_SPANS 200
/* A bridge's grid of more cells links each span's latest period only. */
#define SITE_LINKED_CELLS 1200

/* ------------------------------------------------------------------ text buffer -- */

void rp_put(rp_buf_t *b, const char *s, size_t n) {
  if (b->oom) return;
  if (b->n + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 16384;
    while (cap < b->n + n + 1)
      cap *= 2;
    char *np = realloc(b->p, cap);
    if (!np) {
      b->oom = true;
      return;
    }
    b->p = np, b->cap = cap;
  }
  memcpy(b->p + b->n, s, n);
  b->n += n;
  b->p[b->n] = '\0';
}

void rp_puts(rp_buf_t *b, const char *s) { rp_put(b, s, strlen(s)); }

void rp_printf(rp_buf_t *b, const char *fmt, ...) {
  char small[512];
  va_list ap;
  va_start(ap, fmt);
  int m = vsnprintf(small, sizeof small, fmt, ap);
  va_end(ap);
  if (m < 0) return;
  if ((size_t)m < sizeof small) {
    rp_put(b, small, (size_t)m);
    return;
  }
  char *big = malloc((size_t)m + 1);
  if (!big) {
    b->oom = true;
    return;
  }
  va_start(ap, fmt);
  vsnprintf(big, (size_t)m + 1, fmt, ap);
  va_end(ap);
  rp_put(b, big, (size_t)m);
  free(big);
}

void rp_esc(rp_buf_t *b, const char *s) {
  const char *run = s;
  for (; *s; s++) {
    const char *e = *s == '&'    ? "&amp;"
                    : *s == '<'  ? "&lt;"
                    : *s == '>'  ? "&gt;"
                    : *s == '"'  ? "&quot;"
                    : *s == '\'' ? "&#39;"
                                 : NULL;
    if (!e) continue;
    rp_put(b, run, (size_t)(s - run));
    rp_puts(b, e);
    run = s + 1;
  }
  rp_put(b, run, (size_t)(s - run));
}

void rp_url(rp_buf_t *b, const char *s) {
  static const char hex[] = "0123456789ABCDEF";
  for (const unsigned char *u = (const unsigned char *)s; *u; u++) {
    bool plain = (*u >= 'A' && *u <= 'Z') || (*u >= 'a' && *u <= 'z') || (*u >= '0' && *u <= '9') ||
                 *u == '-' || *u == '.' || *u == '_' || *u == '~';
    if (plain) {
      rp_put(b, (const char *)u, 1);
    } else {
      char e[3] = {'%', hex[*u >> 4], hex[*u & 15]};
      rp_put(b, e, 3);
    }
  }
}

void rp_buf_free(rp_buf_t *b) {
  free(b->p);
  memset(b, 0, sizeof *b);
}

void rp_pathf(char *buf, size_t n, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, n, fmt, ap);
  va_end(ap);
}

/* ------------------------------------------------------------------------ words -- */

/* The site's own words in English, each marked for the catalogue in the context "site"
 * (rp_words_init looks them up in the site's language). */
static const rp_words_t words_en = {
    .line = SW_NC_("site", "Line"),
    .overview = SW_NC_("site", "Overview of the bridges"),
    .bridge = SW_NC_("site", "Bridge"),
    .span = SW_NC_("site", "Span"),
    .period = SW_NC_("site", "Period"),
    .periods = SW_NC_("site", "Periods"),
    .latest = SW_NC_("site", "Latest period"),
    .condition = SW_NC_("site", "Condition"),
    .reason = SW_NC_("site", "Reason"),
    .f1 = "f₁ (Hz)",
    .f1_ref = SW_NC_("site", "f₁ at the reference temperature (Hz)"),
    .d_max = "d_max (mm)",
    .findings = SW_NC_("site", "Findings (α, %)"),
    .life = SW_NC_("site", "Fatigue life (years)"),
    .none = SW_NC_("site", "none"),
    .filter = SW_NC_("site", "Filter"),
    .filter_hint = SW_NC_("site", "bridge, span, condition, sensor …"),
    .report_pdf = "report.pdf",
    .assessment_json = "assessment.json",
    .figures = SW_NC_("site", "Figures"),
    .trends = SW_NC_("site", "Trends over the periods"),
    .overview_pdf = SW_NC_("site", "The overview as PDF"),
    .numbers = SW_NC_("site", "Numbers"),
    .code_checks = SW_NC_("site", "Code checks"),
    .located = SW_NC_("site", "Located degradation"),
    .fatigue = SW_NC_("site", "Fatigue"),
    .loads = SW_NC_("site", "Loads"),
    .not_assessed = SW_NC_("site", "not assessed yet"),
    .summary_fmt = SW_NC_("site", "%zu span(s): %zu on watch or alert."),
    .span_fmt = SW_NC_("site", "span %u"),
    .trends_alt_fmt = SW_NC_("site", "Trends of span %u over %zu period(s): f₁, d_max and the degree α at "
                                     "the located sensors against the code limits"),
    .figure_fmt = SW_NC_("site", "Figure %u: %s"),
    .sort_hint = SW_NC_("site", "Select a column's head to sort by it."),
    .baseline = SW_NC_("site", "Baseline"),
    .f1_baseline = SW_NC_("site", "f₁ of the baseline (Hz)"),
    .f1_change = SW_NC_("site", "Change of f₁ (%), z"),
    .damping = SW_NC_("site", "Damping ratio"),
    .passages = SW_NC_("site", "Passages in the period"),
    .passages_used = SW_NC_("site", "Passages used"),
    .value_col = SW_NC_("site", "Value"),
    .shown_fmt = SW_NC_("site", "%u of %u rows shown"),
    .no_trends = SW_NC_("site", "No trends figure: fewer than two periods, or none drawable."),
    .bridges = SW_NC_("site", "Bridges"),
    .spans_col = SW_NC_("site", "Spans"),
    .watch_alert = SW_NC_("site", "Spans on watch or alert, or not assessed"),
    .good_listed_fmt = SW_NC_("site", "The %zu span(s) in good condition are on their bridges' pages."),
    .schematic = SW_NC_("site", "The line: a row a bridge, a square a span in span order, coloured by its "
                                "latest condition (green good, orange watch, red alert, grey not assessed)."),
    .schematic_alt_fmt = SW_NC_("site", "Schematic of the line: %zu bridge(s), %zu span(s), %zu in good "
                                        "condition, %zu on watch or alert or not assessed"),
    .gauges = SW_NC_("site", "Gauges needing attention"),
    .gauges_fmt = SW_NC_("site", " %zu gauge(s) need attention."),
    .cls_gauge_fault = SW_NC_("site", "possible gauge fault"),
    .cls_undecided = SW_NC_("site", "undecided"),
    .fig = {"", SW_NC_("site", "strain history"), SW_NC_("site", "amplitude spectrum"),
            SW_NC_("site", "deflection along the span"), SW_NC_("site", "strain envelope"),
            SW_NC_("site", "degradation map"), SW_NC_("site", "strain mode shapes"),
            SW_NC_("site", "calibration curve"), SW_NC_("site", "trends"), SW_NC_("site", "3-D girder"),
            SW_NC_("site", "f₁ against temperature"), SW_NC_("site", "fatigue"),
            SW_NC_("site", "train masses")},
};

/* The site's words in tr's language (English without a catalogue). */
void rp_words_init(rp_words_t *w, const sw_tr_t *tr) {
  rp_words_view_t v = {.w = words_en};
  for (size_t i = 0; i < RP_WORDS_N; i++)
    if (v.s[i] && v.s[i][0]) v.s[i] = sw_trc(tr, "site", v.s[i]); /* one not in the catalogue stays */
  *w = v.w;
}

const char *rp_condition_class(bool has, sw_condition_t c) {
  if (!has) return "c-none";
  return c == SW_CONDITION_ALERT ? "c-alert" : c == SW_CONDITION_WATCH ? "c-watch" : "c-good";
}

int rp_condition_rank(bool has, sw_condition_t c) {
  if (!has) return -1;
  return c == SW_CONDITION_ALERT ? 2 : c == SW_CONDITION_WATCH ? 1 : 0;
}

const char *rp_condition_word(const sw_template_t *t, bool has, sw_condition_t c) {
  if (!has) return "—";
  return t->label[c == SW_CONDITION_ALERT   ? SW_LABEL_alert
                  : c == SW_CONDITION_WATCH ? SW_LABEL_watch
                                            : SW_LABEL_good];
}

/* ------------------------------------------------------------------ page frame -- */

void rp_page_begin(rp_buf_t *b, const char *lang, const char *title, const char *root,
                   const char *const *crumbs, size_t n_crumbs) {
  rp_puts(b, "<!DOCTYPE html>\n<html lang=\"");
  rp_esc(b, lang);
  rp_puts(b, "\">\n<head>\n<meta charset=\"utf-8\">\n"
             "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
             "<meta name=\"generator\" content=\"strainwatch\">\n<title>");
  rp_esc(b, title);
  rp_printf(b, "</title>\n<link rel=\"stylesheet\" href=\"%ssite.css\">\n</head>\n<body>\n", root);
  if (n_crumbs) {
    rp_puts(b, "<nav aria-label=\"breadcrumb\"><ol class=\"crumbs\">");
    for (size_t i = 0; i + 1 < 2 * n_crumbs; i += 2) {
      if (crumbs[i]) {
        rp_puts(b, "<li><a href=\"");
        rp_puts(b, crumbs[i]); /* built from encoded segments */
        rp_puts(b, "\">");
        rp_esc(b, crumbs[i + 1]);
        rp_puts(b, "</a></li>");
      } else {
        rp_puts(b, "<li>");
        rp_esc(b, crumbs[i + 1]);
        rp_puts(b, "</li>");
      }
    }
    rp_puts(b, "</ol></nav>\n");
  }
  rp_puts(b, "<main>\n<h1>");
  rp_esc(b, title);
  rp_puts(b, "</h1>\n");
}

void rp_page_end(rp_buf_t *b, const char *script) {
  rp_puts(b, "</main>\n<footer><p>strainwatch</p></footer>\n");
  if (script) {
    rp_puts(b, "<script>\n");
    rp_puts(b, script);
    rp_puts(b, "</script>\n");
  }
  rp_puts(b, "</body>\n</html>\n");
}

void rp_num(rp_buf_t *b, double v, int decimals) {
  if (!isfinite(v)) {
    rp_puts(b, "—");
    return;
  }
  if (v < 0 && round(v * pow(10, decimals)) != 0) {
    rp_printf(b, "−%.*f", decimals, -v); /* the minus sign, as the PDFs print it */
    return;
  }
  rp_printf(b, "%.*f", decimals, fabs(v) < 0.5 * pow(10, -decimals) ? 0.0 : v);
}

void rp_findings(rp_buf_t *b, const sw_stored_assessment_t *s, const rp_words_t *w) {
  if (!s->n_findings) {
    rp_esc(b, w->none);
    return;
  }
  for (size_t k = 0; k < s->n_findings; k++) {
    const sw_stored_finding_t *d = &s->finding[k];
    if (k) rp_puts(b, ", ");
    rp_esc(b, d->has_sensor ? d->sensor : "?");
    if (isfinite(d->alpha_pct)) rp_printf(b, " %.0f", d->alpha_pct);
    if (isfinite(d->alpha_lo_pct) && isfinite(d->alpha_hi_pct))
      rp_printf(b, " (%.0f–%.0f)", d->alpha_lo_pct, d->alpha_hi_pct);
    if (d->has_class && d->cls != SW_FINDING_DEGRADATION) {
      rp_puts(b, " <em>");
      rp_esc(b, d->cls == SW_FINDING_GAUGE_FAULT ? w->cls_gauge_fault : w->cls_undecided);
      rp_puts(b, "</em>");
    }
  }
}

void rp_gauges(rp_buf_t *b, const sw_stored_assessment_t *s, const rp_words_t *w) {
  if (!s->has_health) {
    rp_puts(b, "—");
    return;
  }
  if (!s->n_attention) {
    rp_esc(b, w->none);
    return;
  }
  size_t m = 0;
  for (size_t k = 0; k < s->n_sensors; k++) {
    if (!s->sensor[k].attention) continue;
    if (m++) rp_puts(b, ", ");
    rp_esc(b, s->sensor[k].id);
  }
}

void rp_life(rp_buf_t *b, const sw_stored_assessment_t *s) {
  if (s->fatigue_governing >= s->n_fatigue ||
      !isfinite(s->fatigue[s->fatigue_governing].remaining_life_years)) {
    rp_puts(b, "—");
    return;
  }
  const sw_stored_fatigue_t *f = &s->fatigue[s->fatigue_governing];
  double y = f->remaining_life_years;
  if (f->life_capped)
    rp_printf(b, "&gt; %.0f", y);
  else
    rp_printf(b, y < 10 ? "%.1f" : "%.0f", y);
}

/* ------------------------------------------------------------------------ site -- */

typedef struct site_bridge {
  char name[256];
  rp_span_t *span;
  size_t n;
} site_bridge_t;

struct rp_site {
  const char *dir, *title;
  const sw_template_t *t;
  const rp_words_t *w;
  rp_words_t words; /* w points here */
  const sw_tr_t *tr;
  FILE *out;
  uint64_t key; /* of the words, the line's name and the program: the span caches' */
  sw_site_stats_t st;
};

const sw_template_t *rp_site_template(const rp_site_t *s) { return s->t; }
const rp_words_t *rp_site_words(const rp_site_t *s) { return s->w; }
const sw_tr_t *rp_site_tr(const rp_site_t *s) { return s->tr; }
const char *rp_site_dir(const rp_site_t *s) { return s->dir; }
const char *rp_site_title(const rp_site_t *s) { return s->title; }
void rp_site_kept(rp_site_t *s) { s->st.pages++; }

sw_status_t rp_site_put(sw_ctx_t *ctx, rp_site_t *s, const char *path, const rp_buf_t *b) {
  if (b->oom) return sw_fail(ctx, SW_ENOMEM, "%s: out of memory", path);
  s->st.pages++;
  if (b->n > s->st.largest_bytes && strcmp(path + strlen(path) - 4, ".svg") != 0) s->st.largest_bytes = b->n;
  /* the same bytes there already: nothing to do */
  FILE *f = fopen(path, "rb");
  if (f) {
    bool same = true;
    char chunk[65536];
    size_t off = 0, got;
    while (same && (got = fread(chunk, 1, sizeof chunk, f)) > 0) {
      same = off + got <= b->n && memcmp(chunk, b->p + off, got) == 0;
      off += got;
    }
    same = same && !ferror(f) && off == b->n;
    fclose(f);
    if (same) return SW_OK;
  }
  sw_file_tmp_t t;
  sw_status_t st = sw_file_tmp_open(ctx, path, &t);
  if (st) return st;
  t.no_sync = true; /* sw_report_site_write syncs the file system once at its end */
  if (!sw_file_tmp_write(&t, b->p ? b->p : "", b->n)) {
    sw_status_t rs = sw_fail(ctx, SW_EIO, "%s: cannot write: %s", path, strerror(t.err));
    sw_file_tmp_abort(&t);
    return rs;
  }
  st = sw_file_tmp_commit(ctx, &t);
  sw_file_tmp_abort(&t);
  if (st == SW_OK) {
    s->st.written++;
    if (s->out) fprintf(s->out, "%s\n", path);
  }
  return st;
}

/* buf = a/b (cut at n; the folder's length was checked on entry). */
static void pjoin(char *buf, size_t n, const char *a, const char *b) { rp_pathf(buf, n, "%s/%s", a, b); }

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* The entries of folder path (no dot files, none of a report's ".tmp-"/".old-"
 * folders), sorted; folders only or files only. */
static sw_status_t list_dir(sw_ctx_t *ctx, const char *path, bool dirs, char ***names, size_t *n) {
  *names = NULL, *n = 0;
  DIR *d = opendir(path);
  if (!d) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot read the folder: %s", path, strerror(errno));
  size_t cap = 0;
  sw_status_t st = SW_OK;
  struct dirent *e;
  char p[SITE_PATH_MAX + 300];
  while (st == SW_OK && (e = readdir(d))) {
    if (e->d_name[0] == '.' || strstr(e->d_name, ".tmp-") || strstr(e->d_name, ".old-")) continue;
    pjoin(p, sizeof p, path, e->d_name);
    struct stat sb;
    if (stat(p, &sb) != 0 || (dirs ? !S_ISDIR(sb.st_mode) : !S_ISREG(sb.st_mode))) continue;
    if (*n == cap) {
      cap = cap ? 2 * cap : 32;
      char **nn = sw_realloc(ctx, *names, cap, sizeof *nn);
      if (!nn) {
        st = SW_ENOMEM;
        break;
      }
      *names = nn;
    }
    if (!((*names)[*n] = strdup(e->d_name)))
      st = sw_fail(ctx, SW_ENOMEM, "out of memory");
    else
      (*n)++;
  }
  closedir(d);
  if (*n) qsort(*names, *n, sizeof **names, cmp_str);
  return st;
}

static void free_names(char **names, size_t n) {
  for (size_t i = 0; i < n; i++)
    free(names[i]);
  free(names);
}

static void period_free(rp_period_t *p) {
  free(p->text);
  json_decref(p->json);
  sw_stored_assessment_free(&p->sa);
  free_names(p->files, p->n_files);
  memset(p, 0, sizeof *p);
}

/* Reads period folder DIR/<bridge>/span-N/<name>: its assessment and its files. */
static sw_status_t period_read(sw_ctx_t *ctx, const char *pdir, const char *bridge, unsigned span,
                               const char *name, rp_period_t *p) {
  memset(p, 0, sizeof *p);
  snprintf(p->name, sizeof p->name, "%s", name);
  char path[SITE_PATH_MAX + 300], what[600];
  pjoin(path, sizeof path, pdir, "assessment.json");
  size_t len = 0;
  sw_status_t st = sw_file_read_all(ctx, path, SITE_JSON_MAX, &p->text, &len);
  snprintf(what, sizeof what, sw_msg("bridge %s, span %u, %s"), bridge, span, name);
  if (st == SW_OK && !(p->json = json_loads(p->text, 0, NULL)))
    st = sw_fail(ctx, SW_EDATA, "%s: not readable", path);
  if (st == SW_OK) st = sw_assessment_from_json_value(ctx, p->json, what, &p->sa);
  if (st == SW_OK) st = list_dir(ctx, pdir, false, &p->files, &p->n_files);
  /* the page itself is not one of the folder's files */
  for (size_t i = 0; st == SW_OK && i < p->n_files; i++)
    if (strcmp(p->files[i], "index.html") == 0) {
      free(p->files[i]);
      memmove(&p->files[i], &p->files[i + 1], (p->n_files - i - 1) * sizeof *p->files);
      p->n_files--;
      break;
    }
  return st;
}

static void bridge_free(site_bridge_t *b) {
  for (size_t i = 0; i < b->n; i++)
    rp_span_free(&b->span[i]);
  free(b->span);
}

static void line_row(rp_buf_t *b, const rp_site_t *s, const char *bridge, unsigned span, const char *latest,
                     const sw_stored_assessment_t *a);

/* Keeps what the bridge's grid and the line's table need of a span's periods p[0..n):
 * their names and conditions, the line's row of the latest. */
static sw_status_t span_summary(sw_ctx_t *ctx, const rp_site_t *s, const char *bridge, rp_span_t *sp,
                                unsigned span, const rp_period_t *p, size_t n) {
  memset(sp, 0, sizeof *sp);
  sp->span = span;
  sp->period = sw_calloc(ctx, n, sizeof *sp->period);
  sp->rank = sw_calloc(ctx, n, sizeof *sp->rank);
  if (!sp->period || !sp->rank) return SW_ENOMEM;
  sp->n_periods = n;
  for (size_t i = 0; i < n; i++) {
    memcpy(sp->period[i], p[i].name, sizeof sp->period[i]);
    sp->rank[i] = rp_condition_rank(p[i].sa.has_condition, p[i].sa.condition);
  }
  sp->n_attention = p[n - 1].sa.n_attention;
  rp_buf_t row = {0};
  line_row(&row, s, bridge, span, p[n - 1].name, &p[n - 1].sa);
  if (row.oom) {
    rp_buf_free(&row);
    return sw_fail(ctx, SW_ENOMEM, "out of memory");
  }
  sp->row = row.p; /* owned now */
  return SW_OK;
}

/* The key of span `span` of bridge's cache: the site's with the span named. */
static uint64_t span_key(const rp_site_t *s, const char *bridge, unsigned span) {
  return rp_fnv(rp_fnv(s->key, bridge, strlen(bridge) + 1), &span, sizeof span);
}

/* One span folder: from its cache when its period folders are as the cache has them,
 * else its periods read one at a time into pages, then its page and a new cache. */
static sw_status_t site_span(sw_ctx_t *ctx, rp_site_t *s, const char *bridge, unsigned span, const char *sdir,
                             rp_span_t *sum, bool *found) {
  *found = false;
  char **names = NULL;
  size_t n = 0, pages = 0;
  sw_status_t st = list_dir(ctx, sdir, true, &names, &n);
  rp_buf_t sig = {0};
  uint64_t key = span_key(s, bridge, span);
  bool cacheable = st == SW_OK && rp_span_sig(&sig, sdir, names, n);
  memset(sum, 0, sizeof *sum);
  sum->span = span;
  if (cacheable && rp_span_cache_load(sdir, key, &sig, sum, &pages)) {
    s->st.pages += pages;
    s->st.periods += sum->n_periods;
    *found = true;
    rp_buf_free(&sig);
    free_names(names, n);
    return SW_OK;
  }
  size_t pages0 = s->st.pages;
  bool left_out = false;
  rp_period_t *p = st == SW_OK && n ? sw_calloc(ctx, n, sizeof *p) : NULL;
  if (st == SW_OK && n && !p) st = SW_ENOMEM;
  size_t np = 0;
  char pdir[SITE_PATH_MAX + 300], probe[SITE_PATH_MAX + 320];
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    pjoin(pdir, sizeof pdir, sdir, names[i]);
    pjoin(probe, sizeof probe, pdir, "assessment.json");
    if (strlen(names[i]) >= sizeof p->name || access(probe, R_OK) != 0) continue;
    st = period_read(ctx, pdir, bridge, span, names[i], &p[np]);
    if (st == SW_EDATA || st == SW_ENOINPUT) {
      /* an assessment the site cannot read (damaged, a newer strainwatch's) leaves its
       * period out of the site, not the report that called */
      sw_log(ctx, SW_LOG_WARN, "site: %s left out: %s", pdir, ctx->msg);
      left_out = true; /* no cache: the warning again next time */
      pjoin(probe, sizeof probe, pdir, "index.html");
      remove(probe); /* an earlier page of it would show what is no longer there */
      period_free(&p[np]);
      st = SW_OK;
      continue;
    }
    if (st == SW_OK) st = rp_period_page(ctx, s, bridge, span, &p[np]);
    np++;
    s->st.periods++;
  }
  if (st == SW_OK && np) st = rp_span_page(ctx, s, bridge, span, p, np);
  if (st == SW_OK && np) st = span_summary(ctx, s, bridge, sum, span, p, np), *found = true;
  /* the signature after the pages are written: they change their folders' times */
  if (st == SW_OK && np && cacheable && !left_out && rp_span_sig(&sig, sdir, names, n))
    st = rp_span_cache_store(ctx, sdir, key, &sig, sum, s->st.pages - pages0);
  for (size_t i = 0; p && i < np; i++)
    period_free(&p[i]);
  free(p);
  rp_buf_free(&sig);
  free_names(names, n);
  return st;
}

static int cmp_span(const void *a, const void *b) {
  const rp_span_t *x = a, *y = b;
  return x->span < y->span ? -1 : x->span > y->span;
}

/* A bridge folder: its spans (span-N folders with reports), in span order. */
static sw_status_t site_bridge(sw_ctx_t *ctx, rp_site_t *s, const char *name, site_bridge_t *b) {
  memset(b, 0, sizeof *b);
  snprintf(b->name, sizeof b->name, "%s", name);
  char bdir[SITE_PATH_MAX + 300], sdir[SITE_PATH_MAX + 600];
  pjoin(bdir, sizeof bdir, s->dir, name);
  char **names = NULL;
  size_t n = 0;
  sw_status_t st = list_dir(ctx, bdir, true, &names, &n);
  if (st == SW_OK && n && !(b->span = sw_calloc(ctx, n, sizeof *b->span))) st = SW_ENOMEM;
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    char *end;
    if (strncmp(names[i], "span-", 5) != 0) continue;
    unsigned long k = strtoul(names[i] + 5, &end, 10);
    if (*end || k == 0 || k > 100000 || names[i][5] == '0') continue;
    pjoin(sdir, sizeof sdir, bdir, names[i]);
    bool found;
    st = site_span(ctx, s, name, (unsigned)k, sdir, &b->span[b->n], &found);
    if (st == SW_OK && found) b->n++;
  }
  free_names(names, n);
  if (b->n) qsort(b->span, b->n, sizeof *b->span, cmp_span);
  return st;
}

/* The periods of every span of bridge b, merged in order (the grid's columns). */
static sw_status_t bridge_periods(sw_ctx_t *ctx, const site_bridge_t *b, char ***cols, size_t *n) {
  size_t total = 0;
  for (size_t i = 0; i < b->n; i++)
    total += b->span[i].n_periods;
  *n = 0;
  *cols = sw_calloc(ctx, total ? total : 1, sizeof **cols);
  if (!*cols) return SW_ENOMEM;
  for (size_t i = 0; i < b->n; i++)
    for (size_t k = 0; k < b->span[i].n_periods; k++)
      (*cols)[(*n)++] = b->span[i].period[k];
  qsort(*cols, *n, sizeof **cols, cmp_str);
  size_t u = 0;
  for (size_t i = 0; i < *n; i++)
    if (!u || strcmp((*cols)[u - 1], (*cols)[i]) != 0) (*cols)[u++] = (*cols)[i];
  *n = u;
  return SW_OK;
}

static const char *rank_class(int r) {
  return r == 2 ? "c-alert" : r == 1 ? "c-watch" : r == 0 ? "c-good" : "c-none";
}

static const char *rank_word(const sw_template_t *t, int r) {
  return r < 0 ? "—"
               : rp_condition_word(t, true,
                                   r == 2   ? SW_CONDITION_ALERT
                                   : r == 1 ? SW_CONDITION_WATCH
                                            : SW_CONDITION_GOOD);
}

/* A traffic light linked to href (encoded already): the dot and the word. */
static void light_link(rp_buf_t *b, const char *href, int rank, const sw_template_t *t) {
  rp_printf(b,
            "<a class=\"light %s\" href=\"%s\"><span class=\"dot\" aria-hidden=\"true\">●</span><span "
            "class=\"w\">",
            rank_class(rank), href);
  rp_esc(b, rank_word(t, rank));
  rp_puts(b, "</span></a>");
}

/* A cell of a bridge's grid, lean for large bridges: the link's text is the word,
 * the stylesheet shows a dot in its place. */
static void grid_cell(rp_buf_t *b, const char *href, int rank, const sw_template_t *t) {
  rp_printf(b, "<td class=\"%s\"><a href=\"%s\">", rank_class(rank), href);
  rp_esc(b, rank_word(t, rank));
  rp_puts(b, "</a></td>");
}

/* A grid cell that is not a link (a large bridge's): the word, drawn as a dot (class
 * t-good ...). */
static void grid_text(rp_buf_t *b, int rank, const sw_template_t *t) {
  rp_printf(b, "<td class=\"t%s\">", rank_class(rank) + 1);
  rp_esc(b, rank_word(t, rank));
  rp_puts(b, "</td>");
}

/* OUT/<bridge>/index.html: its spans across the periods, a traffic light each (each a
 * link to its period's page; on a grid of more than SITE_LINKED_CELLS the latest of
 * each span only, the others reached through the span's page, to keep the page small). */
static sw_status_t bridge_page(sw_ctx_t *ctx, rp_site_t *s, const site_bridge_t *br, const char *line_title) {
  char **cols = NULL;
  size_t nc = 0;
  sw_status_t st = bridge_periods(ctx, br, &cols, &nc);
  if (st) return st;
  const rp_words_t *w = s->w;
  rp_buf_t b = {0}, href = {0};
  const char *crumbs[] = {"../index.html", line_title, NULL, br->name};
  rp_page_begin(&b, s->t->lang, br->name, "../", crumbs, 2);
  char path[SITE_PATH_MAX + 600];
  rp_pathf(path, sizeof path, "%s/%s/index.pdf", s->dir, br->name);
  if (access(path, R_OK) == 0) {
    rp_puts(&b, "<p><a href=\"index.pdf\">");
    rp_esc(&b, w->overview_pdf);
    rp_puts(&b, "</a></p>\n");
  }
  bool linked = br->n * nc <= SITE_LINKED_CELLS;
  rp_puts(&b, "<div class=\"scroll\"><table class=\"grid\">\n<thead><tr><th scope=\"col\">");
  rp_esc(&b, w->span);
  rp_puts(&b, "</th>");
  for (size_t k = 0; k < nc; k++) {
    rp_puts(&b, "<th scope=\"col\">");
    rp_esc(&b, cols[k]);
    rp_puts(&b, "</th>");
  }
  rp_puts(&b, "</tr></thead>\n<tbody>\n");
  for (size_t i = 0; i < br->n; i++) {
    const rp_span_t *sp = &br->span[i];
    rp_printf(&b, "<tr><th scope=\"row\"><a href=\"span-%u/index.html\">%u</a></th>", sp->span, sp->span);
    size_t j = 0;
    for (size_t k = 0; k < nc; k++) {
      while (j < sp->n_periods && strcmp(sp->period[j], cols[k]) < 0)
        j++;
      if (j == sp->n_periods || strcmp(sp->period[j], cols[k]) != 0) {
        rp_puts(&b, "<td></td>");
        continue;
      }
      if (!linked && j + 1 < sp->n_periods) {
        grid_text(&b, sp->rank[j], s->t);
        continue;
      }
      href.n = 0;
      rp_printf(&href, "span-%u/", sp->span);
      rp_url(&href, sp->period[j]);
      rp_puts(&href, "/index.html");
      grid_cell(&b, href.p ? href.p : "", sp->rank[j], s->t);
    }
    rp_puts(&b, "</tr>\n");
  }
  rp_puts(&b, "</tbody>\n</table></div>\n");
  rp_page_end(&b, NULL);
  rp_pathf(path, sizeof path, "%s/%s/index.html", s->dir, br->name);
  st = rp_site_put(ctx, s, path, &b);
  rp_buf_free(&b);
  rp_buf_free(&href);
  free(cols);
  return st;
}

/* The line index's script: sort by a column's head, filter the rows by a text. The
 * table is whole without it. */
static const char line_script[] =
    "(function () {\n"
    "  var t = document.getElementById('spans');\n"
    "  if (!t || !t.tBodies.length) return;\n"
    "  var body = t.tBodies[0], rows = Array.prototype.slice.call(body.rows);\n"
    "  var out = document.getElementById('shown'), fmt = out.getAttribute('data-fmt');\n"
    "  function shown() {\n"
    "    var k = 0;\n"
    "    rows.forEach(function (r) { if (!r.hidden) k++; });\n"
    "    out.textContent = fmt.replace('%u', k).replace('%u', rows.length);\n"
    "  }\n"
    "  function key(r, c) {\n"
    "    var td = r.cells[c], v = td.getAttribute('data-v');\n"
    "    if (v !== null && v !== '') return parseFloat(v);\n"
    "    return td.textContent.trim().toLowerCase();\n"
    "  }\n"
    "  var heads = t.tHead.rows[0].cells, dir = {};\n"
    "  Array.prototype.forEach.call(heads, function (th, c) {\n"
    "    var b = document.createElement('button');\n"
    "    b.type = 'button';\n"
    "    b.textContent = th.textContent;\n"
    "    th.textContent = '';\n"
    "    th.appendChild(b);\n"
    "    b.addEventListener('click', function () {\n"
    "      var d = dir[c] = -(dir[c] || -1);\n"
    "      rows.sort(function (x, y) {\n"
    "        var a = key(x, c), e = key(y, c);\n"
    "        if (typeof a !== typeof e) return typeof a === 'number' ? -d : d;\n"
    "        return (a < e ? -1 : a > e ? 1 : 0) * d;\n"
    "      });\n"
    "      rows.forEach(function (r) { body.appendChild(r); });\n"
    "      Array.prototype.forEach.call(heads, function (h) { h.removeAttribute('aria-sort'); });\n"
    "      th.setAttribute('aria-sort', d > 0 ? 'ascending' : 'descending');\n"
    "    });\n"
    "  });\n"
    "  var f = document.getElementById('filter');\n"
    "  f.hidden = false;\n"
    "  var q = f.querySelector('input');\n"
    "  q.addEventListener('input', function () {\n"
    "    var words = q.value.toLowerCase().split(/\\s+/).filter(Boolean);\n"
    "    rows.forEach(function (r) {\n"
    "      var s = r.textContent.toLowerCase();\n"
    "      r.hidden = !words.every(function (w) { return s.indexOf(w) >= 0; });\n"
    "    });\n"
    "    shown();\n"
    "  });\n"
    "  shown();\n"
    "})();\n";

/* One row of the line's table: span `span` of bridge, its latest period's assessment a. */
static void line_row(rp_buf_t *b, const rp_site_t *s, const char *bridge, unsigned span, const char *latest,
                     const sw_stored_assessment_t *a) {
  const rp_words_t *w = s->w;
  rp_buf_t href = {0};
  rp_url(&href, bridge);
  rp_puts(&href, "/");
  rp_printf(b, "<tr><td><a href=\"%sindex.html\">", href.p);
  rp_esc(b, bridge);
  rp_printf(b, "</a></td><td data-v=\"%u\"><a href=\"%sspan-%u/index.html\">%u</a></td>", span, href.p, span,
            span);
  int r = rp_condition_rank(a->has_condition, a->condition);
  rp_printf(b, "<td data-v=\"%d\">", r);
  rp_printf(&href, "span-%u/", span);
  rp_url(&href, latest);
  rp_puts(&href, "/index.html");
  light_link(b, href.p, r, s->t);
  rp_puts(b, "</td><td class=\"why\">");
  rp_esc(b, a->has_reasons ? a->reasons : "");
  double v[3] = {a->f1_hz, a->f1_normalised_hz, a->d_max_mm};
  for (int k = 0; k < 3; k++) {
    rp_puts(b, "</td><td class=\"n\" data-v=\"");
    if (isfinite(v[k])) rp_printf(b, "%.6g", v[k]);
    rp_puts(b, "\">");
    rp_num(b, v[k], 3);
  }
  rp_puts(b, "</td><td>");
  rp_findings(b, a, w);
  rp_printf(b, "</td><td data-v=\"%zu\">", a->n_attention);
  rp_gauges(b, a, w);
  bool g =
      a->fatigue_governing < a->n_fatigue && isfinite(a->fatigue[a->fatigue_governing].remaining_life_years);
  rp_puts(b, "</td><td class=\"n\" data-v=\"");
  if (g) rp_printf(b, "%.6g", a->fatigue[a->fatigue_governing].remaining_life_years);
  rp_puts(b, "\">");
  rp_life(b, a);
  rp_printf(b, "</td><td><a href=\"%s\">", href.p);
  rp_esc(b, latest);
  rp_puts(b, "</a></td></tr>\n");
  if (href.oom) b->oom = true;
  rp_buf_free(&href);
}

/* OUT/index.html: a row per span of every bridge, its latest condition. */
/* Whether the site found span `span` of bridge `name`. */
static bool site_has(const site_bridge_t *br, size_t n, const char *name, unsigned span, bool *bridge) {
  *bridge = false;
  for (size_t i = 0; i < n; i++) {
    if (strcmp(br[i].name, name) != 0) continue;
    *bridge = true;
    for (size_t k = 0; k < br[i].n; k++)
      if (br[i].span[k].span == span) return true;
  }
  return false;
}

/* A row of a span the line has that no report folder holds yet. */
static void line_row_empty(rp_buf_t *b, const rp_site_t *s, const char *bridge, bool linked, unsigned span) {
  rp_puts(b, "<tr><td>");
  if (linked) {
    rp_puts(b, "<a href=\"");
    rp_url(b, bridge);
    rp_puts(b, "/index.html\">");
  }
  rp_esc(b, bridge);
  rp_printf(b,
            "%s</td><td data-v=\"%u\">%u</td><td data-v=\"-1\"><span class=\"light c-none\"><span "
            "class=\"dot\" aria-hidden=\"true\">●</span><span class=\"w\">",
            linked ? "</a>" : "", span, span);
  rp_esc(b, s->w->not_assessed);
  rp_puts(b, "</span></span></td><td></td><td class=\"n\" data-v=\"\">—</td><td class=\"n\" "
             "data-v=\"\">—</td><td class=\"n\" data-v=\"\">—</td><td>—</td><td>—</td><td class=\"n\" "
             "data-v=\"\">—</td><td>—</td></tr>\n");
}

/* A long line's schematic, OUT/line.svg: a row of squares a bridge, a square a span
 * in span order, coloured by its latest condition (one path a condition, so the file
 * grows by some 15 bytes a span), the bridges named on the left. */
static sw_status_t line_svg(sw_ctx_t *ctx, rp_site_t *s, const site_bridge_t *br, size_t n) {
  static const char *const fill[4] = {"#999999", "#009e73", "#e69f00", "#d55e00"}; /* none, good ... */
  enum { LABEL = 150, STEP = 8, SQ = 6, ROW = 14 };
  size_t widest = 1;
  for (size_t i = 0; i < n; i++)
    if (br[i].n > widest) widest = br[i].n;
  size_t w = LABEL + widest * STEP + 4, h = n * ROW + 4;
  rp_buf_t b = {0};
  rp_printf(&b,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
            "width=\"%zu\" height=\"%zu\" viewBox=\"0 0 %zu %zu\">\n<title>",
            w, h, w, h);
  rp_esc(&b, s->title);
  rp_puts(&b, "</title>\n<g font-family=\"DejaVu Sans, Noto Sans CJK SC, sans-serif\" font-size=\"11\">\n");
  for (size_t i = 0; i < n; i++) {
    rp_printf(&b, "<text x=\"0\" y=\"%zu\">", i * ROW + 10);
    rp_esc(&b, br[i].name);
    rp_puts(&b, "</text>\n");
  }
  rp_puts(&b, "</g>\n");
  for (int r = -1; r <= 2; r++) {
    bool any = false;
    for (size_t i = 0; i < n; i++)
      for (size_t k = 0; k < br[i].n; k++) {
        const rp_span_t *sp = &br[i].span[k];
        if (sp->rank[sp->n_periods - 1] != r) continue;
        if (!any) rp_printf(&b, "<path fill=\"%s\" d=\"", fill[r + 1]), any = true;
        rp_printf(&b, "M%zu %zuh%dv%dh-%dz", LABEL + k * STEP, i * ROW + 3, SQ, SQ, SQ);
      }
    if (any) rp_puts(&b, "\"/>\n");
  }
  rp_puts(&b, "</svg>\n");
  char path[SITE_PATH_MAX + 300];
  rp_pathf(path, sizeof path, "%s/line.svg", s->dir);
  sw_status_t st = rp_site_put(ctx, s, path, &b);
  rp_buf_free(&b);
  return st;
}

/* A long line's table of its bridges: spans, how many in each condition, the latest
 * period. */
static void bridges_table(rp_buf_t *b, const rp_site_t *s, const site_bridge_t *br, size_t n) {
  const rp_words_t *w = s->w;
  const sw_template_t *t = s->t;
  rp_puts(b, "<h2>");
  rp_esc(b, w->bridges);
  rp_puts(b, "</h2>\n<div class=\"scroll\"><table>\n<thead><tr>");
  const char *heads[] = {w->bridge,       w->spans_col,    rank_word(t, 0),
                         rank_word(t, 1), rank_word(t, 2), w->latest};
  for (size_t k = 0; k < sizeof heads / sizeof *heads; k++) {
    rp_puts(b, "<th scope=\"col\">");
    rp_esc(b, heads[k]);
    rp_puts(b, "</th>");
  }
  rp_puts(b, "</tr></thead>\n<tbody>\n");
  for (size_t i = 0; i < n; i++) {
    size_t count[3] = {0, 0, 0};
    const char *latest = "";
    for (size_t k = 0; k < br[i].n; k++) {
      const rp_span_t *sp = &br[i].span[k];
      int r = sp->rank[sp->n_periods - 1];
      if (r >= 0) count[r]++;
      if (strcmp(sp->period[sp->n_periods - 1], latest) > 0) latest = sp->period[sp->n_periods - 1];
    }
    rp_puts(b, "<tr><td><a href=\"");
    rp_url(b, br[i].name);
    rp_puts(b, "/index.html\">");
    rp_esc(b, br[i].name);
    rp_printf(b,
              "</a></td><td class=\"n\">%zu</td><td class=\"n\">%zu</td><td class=\"n\">%zu</td><td "
              "class=\"n\">%zu</td><td>",
              br[i].n, count[0], count[1], count[2]);
    rp_esc(b, latest);
    rp_puts(b, "</td></tr>\n");
  }
  rp_puts(b, "</tbody>\n</table></div>\n");
}

static sw_status_t line_page(sw_ctx_t *ctx, rp_site_t *s, const site_bridge_t *br, size_t n,
                             const sw_index_rows_t *expected, const char *title) {
  const rp_words_t *w = s->w;
  rp_buf_t b = {0};
  rp_page_begin(&b, s->t->lang, title, "", NULL, 0);
  size_t spans = 0, bad = 0, gauges = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t k = 0; k < br[i].n; k++) {
      spans++;
      gauges += br[i].span[k].n_attention;
      if (br[i].span[k].rank[br[i].span[k].n_periods - 1] != 0) bad++;
    }
  rp_puts(&b, "<p>");
  rp_printf(&b, w->summary_fmt, spans, bad);
  rp_printf(&b, w->gauges_fmt, gauges);
  char path[SITE_PATH_MAX + 300];
  rp_pathf(path, sizeof path, "%s/index.pdf", s->dir);
  if (access(path, R_OK) == 0) {
    rp_puts(&b, " <a href=\"index.pdf\">");
    rp_esc(&b, w->overview_pdf);
    rp_puts(&b, "</a>");
  }
  rp_puts(&b, "</p>\n");
  bool flat = spans <= SITE_FLAT_SPANS;
  if (!flat) {
    rp_puts(&b, "<figure><img src=\"line.svg\" alt=\"");
    rp_printf(&b, w->schematic_alt_fmt, n, spans, spans - bad, bad);
    rp_puts(&b, "\"><figcaption>");
    rp_esc(&b, w->schematic);
    rp_puts(&b, "</figcaption></figure>\n");
    bridges_table(&b, s, br, n);
  }
  if (!flat) {
    rp_puts(&b, "<h2>");
    rp_esc(&b, w->watch_alert);
    rp_puts(&b, "</h2>\n");
  }
  rp_puts(&b, "<p class=\"hint\" id=\"filter\" hidden><label>");
  rp_esc(&b, w->filter);
  rp_puts(&b, " <input type=\"search\" placeholder=\"");
  rp_esc(&b, w->filter_hint);
  rp_printf(&b, "\"></label> <output id=\"shown\" data-fmt=\"");
  rp_esc(&b, w->shown_fmt);
  rp_puts(&b, "\"></output> ");
  rp_esc(&b, w->sort_hint);
  rp_puts(&b, "</p>\n<div class=\"scroll\"><table id=\"spans\">\n<thead><tr>");
  const char *heads[] = {w->bridge, w->span,     w->condition, w->reason, w->f1,    w->f1_ref,
                         w->d_max,  w->findings, w->gauges,    w->life,   w->latest};
  for (size_t k = 0; k < sizeof heads / sizeof *heads; k++) {
    rp_puts(&b, "<th scope=\"col\">");
    rp_esc(&b, heads[k]);
    rp_puts(&b, "</th>");
  }
  rp_puts(&b, "</tr></thead>\n<tbody>\n");
  for (size_t i = 0; i < n; i++)
    for (size_t k = 0; k < br[i].n; k++)
      if (flat || br[i].span[k].rank[br[i].span[k].n_periods - 1] != 0) rp_puts(&b, br[i].span[k].row);
  /* the line's spans without a report yet, in the line's order */
  for (size_t i = 0; expected && i < expected->n; i++) {
    const sw_index_row_t *r = &expected->row[i];
    bool bridge;
    if (!site_has(br, n, r->bridge, r->span, &bridge)) line_row_empty(&b, s, r->bridge, bridge, r->span);
  }
  rp_puts(&b, "</tbody>\n</table></div>\n");
  if (!flat) {
    rp_puts(&b, "<p>");
    rp_printf(&b, w->good_listed_fmt, spans - bad);
    rp_puts(&b, "</p>\n");
  }
  rp_page_end(&b, line_script);
  sw_status_t st = SW_OK;
  if (!flat) {
    st = line_svg(ctx, s, br, n);
  } else {
    rp_pathf(path, sizeof path, "%s/line.svg", s->dir);
    remove(path); /* a line shortened to a table of every span */
  }
  rp_pathf(path, sizeof path, "%s/index.html", s->dir);
  if (st == SW_OK) st = rp_site_put(ctx, s, path, &b);
  rp_buf_free(&b);
  return st;
}

static const char site_css[] =
    "body{font-family:\"DejaVu Sans\",\"Noto Sans CJK SC\",sans-serif;margin:0 auto;max-width:72rem;"
    "padding:0 1rem;color:#111;line-height:1.4}\n"
    "h1{font-size:1.5rem;color:#003373}h2{font-size:1.2rem;color:#003373;margin-top:1.6rem}\n"
    ".crumbs{list-style:none;padding:0;margin:1rem 0 0;display:flex;flex-wrap:wrap;gap:.4rem}\n"
    ".crumbs li+li::before{content:\"›\";margin-right:.4rem;color:#666}\n"
    ".scroll{overflow-x:auto}\n"
    "table{border-collapse:collapse;margin:.5rem 0;font-size:.9rem}\n"
    "th,td{border-bottom:1px solid #ccc;padding:.25rem .5rem;text-align:left;vertical-align:top}\n"
    "thead th{background:#e0e8f2;position:sticky;top:0}\n"
    "td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}\n"
    "td.why{max-width:28rem;font-size:.85rem}\n"
    "th button{font:inherit;font-weight:bold;background:none;border:0;padding:0;cursor:pointer;"
    "text-align:left}\n"
    "th[aria-sort=ascending] button::after{content:\" ▲\"}th[aria-sort=descending] button::after{content:\" "
    "▼\"}\n"
    ".light{text-decoration:none;white-space:nowrap;color:#111}\n"
    ".light .dot{font-size:1.3em;line-height:1}.light .w{margin-left:.3em;font-weight:bold}\n"
    ".c-good .dot{color:#009e73}.c-watch .dot{color:#e69f00}.c-alert .dot{color:#d55e00}"
    ".c-none .dot{color:#999}\n"
    ".grid td,.grid th{text-align:center}\n"
    ".grid td a{display:inline-block;width:1.3em;overflow:hidden;white-space:nowrap;text-decoration:none;"
    "color:transparent;font-size:1.3em;line-height:1}\n"
    ".grid td a::before{content:\"●\";display:inline-block;width:1.3em}\n"
    ".grid td.c-good a::before{color:#009e73}.grid td.c-watch a::before{color:#e69f00}"
    ".grid td.c-alert a::before{color:#d55e00}.grid td.c-none a::before{color:#999}\n"
    ".grid td[class^=t-]{color:transparent;font-size:1.3em;line-height:1;overflow:hidden;white-space:nowrap;"
    "max-width:1.3em}\n"
    ".grid td[class^=t-]::before{content:\"●\";display:inline-block;width:1.3em}\n"
    ".grid td.t-good::before{color:#009e73}.grid td.t-watch::before{color:#e69f00}"
    ".grid td.t-alert::before{color:#d55e00}.grid td.t-none::before{color:#999}\n"
    ".vh{position:absolute;width:1px;height:1px;overflow:hidden;clip:rect(0 0 0 0);white-space:nowrap}\n"
    "figure{margin:1rem 0}figure img{max-width:100%;height:auto;border:1px solid #ddd}\n"
    "figcaption{font-size:.9rem;color:#333}\n"
    ".hint{font-size:.9rem;color:#333}input{font:inherit}\n"
    "footer{margin:2rem 0 1rem;font-size:.8rem;color:#666}\n"
    "@media (max-width:40rem){body{padding:0 .5rem}td.why{min-width:12rem}}\n";

/* The pages are renamed into place without an fsync each (rp_site_put): one syncfs of
 * their file system when they are all there. A page lost in a crash before it is
 * rewritten by the next run, as any page that differs from what it should show. */
static sw_status_t sync_site(sw_ctx_t *ctx, const char *dir) {
  int fd = open(dir, O_RDONLY | O_DIRECTORY);
  if (fd < 0 || syncfs(fd) != 0) {
    int e = errno;
    if (fd >= 0) close(fd);
    return sw_fail(ctx, SW_EIO, "%s: cannot sync the site's pages to disk: %s", dir, strerror(e));
  }
  close(fd);
  return SW_OK;
}

/* The key of the spans' caches: what every page depends on beyond the span's folders
 * (the program, the words, the line's name). */
static uint64_t site_key(const rp_site_t *s) {
  static const char magic[] = "strainwatch site 1";
  uint64_t h = rp_fnv(RP_FNV_START, magic, sizeof magic);
  h = rp_fnv(h, sw_version(), strlen(sw_version()) + 1);
  const char *lang = s->t->lang ? s->t->lang : "";
  h = rp_fnv(h, lang, strlen(lang) + 1);
  h = rp_fnv(h, s->title, strlen(s->title) + 1);
  for (size_t i = 0; i < SW_LABEL_COUNT; i++) {
    const char *l = s->t->label[i] ? s->t->label[i] : "";
    h = rp_fnv(h, l, strlen(l) + 1);
  }
  /* the site's own words as translated */
  rp_words_view_t v = {.w = *s->w};
  for (size_t i = 0; i < RP_WORDS_N; i++)
    h = rp_fnv(h, v.s[i] ? v.s[i] : "", v.s[i] ? strlen(v.s[i]) + 1 : 1);
  return h;
}

static int cmp_bridge(const void *a, const void *b) {
  return strcmp(((const site_bridge_t *)a)->name, ((const site_bridge_t *)b)->name);
}

sw_status_t sw_report_site_write(sw_ctx_t *ctx, const char *dir, const char *title, const sw_template_t *t,
                                 const sw_index_rows_t *expected, FILE *out, sw_site_stats_t *stats) {
  rp_site_t s = {.dir = dir, .t = t, .out = out};
  if (strlen(dir) > SITE_PATH_MAX - 600) return sw_fail(ctx, SW_ECANTCREAT, "%.80s...: path too long", dir);
  /* the words in the template's language: its catalogue, English without one */
  sw_tr_t *tr = NULL;
  sw_ctx_t tc;
  sw_ctx_init(&tc);
  if (t->lang && sw_tr_open(&tc, NULL, t->lang, &tr) != SW_OK) tr = NULL;
  s.tr = tr;
  rp_words_init(&s.words, tr);
  s.w = &s.words;
  char **names = NULL;
  size_t n = 0, nb = 0;
  sw_status_t st = list_dir(ctx, dir, true, &names, &n);
  /* the pages' name of the line: the caller's, else the word for an overview */
  s.title = title ? title : s.w->overview;
  s.key = site_key(&s);
  site_bridge_t *br = st == SW_OK ? sw_calloc(ctx, n ? n : 1, sizeof *br) : NULL;
  if (st == SW_OK && !br) st = SW_ENOMEM;
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    if (strlen(names[i]) >= sizeof br->name) continue;
    st = site_bridge(ctx, &s, names[i], &br[nb]);
    if (st == SW_OK && br[nb].n == 0)
      bridge_free(&br[nb]);
    else if (st == SW_OK)
      nb++;
  }
  if (st == SW_OK && nb) qsort(br, nb, sizeof *br, cmp_bridge);
  const char *name = s.title;
  for (size_t i = 0; st == SW_OK && i < nb; i++)
    st = bridge_page(ctx, &s, &br[i], name);
  if (st == SW_OK) st = line_page(ctx, &s, br, nb, expected, name);
  if (st == SW_OK) {
    char path[SITE_PATH_MAX + 300];
    rp_pathf(path, sizeof path, "%s/site.css", dir);
    rp_buf_t css = {0};
    rp_puts(&css, site_css);
    st = rp_site_put(ctx, &s, path, &css);
    rp_buf_free(&css);
  }
  if (st == SW_OK && s.st.written) st = sync_site(ctx, dir);
  for (size_t i = 0; br && i < nb; i++)
    bridge_free(&br[i]);
  free(br);
  free_names(names, n);
  sw_tr_close(tr);
  if (stats) *stats = s.st;
  return st;
}
