/* The site's cache of a span (issue 22): what the bridge's grid and the line's table
 * need of a span whose period folders are as they were when its pages were written,
 * kept in a dot file of the span's folder (OUT/<bridge>/span-N/.site-cache), so a
 * nightly run over a line reads one small file for each span it did not report
 * instead of every assessment of every span. The cache holds the signature it was
 * written under; any change to a period folder (a report written again, a file added
 * or removed, a page deleted) or to the words, the line's name or the program's
 * version (the key) makes the span be read and its pages made again. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "report-private.h"

#define CACHE_NAME ".site-cache"
#define CACHE_MAGIC "strainwatch-site-cache 3"
#define CACHE_MAX ((size_t)16 << 20)

uint64_t rp_fnv(uint64_t h, const void *data, size_t n) {
  const unsigned char *c = data;
  for (size_t i = 0; i < n; i++)
    h = (h ^ c[i]) * 1099511628211ull;
  return h;
}

void rp_span_free(rp_span_t *sp) {
  free(sp->period);
  free(sp->rank);
  free(sp->row);
  memset(sp, 0, sizeof *sp);
}

static void stat_sig(rp_buf_t *b, const struct stat *sb) {
  rp_printf(b, " %ju %jd %jd.%09ld %jd.%09ld", (uintmax_t)sb->st_ino, (intmax_t)sb->st_size,
            (intmax_t)sb->st_mtim.tv_sec, (long)sb->st_mtim.tv_nsec, (intmax_t)sb->st_ctim.tv_sec,
            (long)sb->st_ctim.tv_nsec);
}

bool rp_span_sig(rp_buf_t *sig, const char *sdir, char *const *names, size_t n) {
  sig->n = 0;
  char pdir[4400], p[4500];
  struct stat d, j, pg;
  for (size_t i = 0; i < n; i++) {
    if (strchr(names[i], '\n')) return false;
    if (strlen(names[i]) >= 64) continue; /* not a period the site shows */
    rp_pathf(pdir, sizeof pdir, "%s/%s", sdir, names[i]);
    rp_pathf(p, sizeof p, "%s/assessment.json", pdir);
    if (stat(p, &j) != 0 || !S_ISREG(j.st_mode) || stat(pdir, &d) != 0) continue;
    rp_pathf(p, sizeof p, "%s/index.html", pdir);
    bool page = stat(p, &pg) == 0 && S_ISREG(pg.st_mode);
    rp_puts(sig, names[i]);
    stat_sig(sig, &d);
    stat_sig(sig, &j);
    rp_printf(sig, " %d\n", page);
  }
  rp_pathf(p, sizeof p, "%s/index.html", sdir);
  rp_printf(sig, "span page %d\n", stat(p, &pg) == 0 && S_ISREG(pg.st_mode));
  return !sig->oom;
}

/* The next line of text[*at..len) (without its line break); NULL at the end. */
static const char *next_line(const char *text, size_t len, size_t *at, size_t *n) {
  if (*at >= len) return NULL;
  const char *s = text + *at, *nl = memchr(s, '\n', len - *at);
  if (!nl) return NULL;
  *n = (size_t)(nl - s);
  *at += *n + 1;
  return s;
}

/* A block "WORD BYTES\n" then BYTES bytes and a line break; its start in *p. */
static bool next_block(const char *text, size_t len, size_t *at, const char *word, const char **p,
                       size_t *n) {
  size_t ln;
  const char *l = next_line(text, len, at, &ln);
  size_t w = strlen(word);
  if (!l || ln <= w + 1 || memcmp(l, word, w) != 0 || l[w] != ' ') return false;
  char *end;
  unsigned long long k = strtoull(l + w + 1, &end, 10);
  if (end != l + ln || k > len - *at || len - *at - k < 1 || text[*at + k] != '\n') return false;
  *p = text + *at, *n = (size_t)k;
  *at += (size_t)k + 1;
  return true;
}

static bool parse(const char *text, size_t len, uint64_t key, const rp_buf_t *sig, rp_span_t *sp,
                  size_t *pages) {
  size_t at = 0, ln;
  char head[96];
  snprintf(head, sizeof head, "%s %016" PRIx64, CACHE_MAGIC, key);
  const char *l = next_line(text, len, &at, &ln);
  if (!l || ln != strlen(head) || memcmp(l, head, ln) != 0) return false;
  const char *sg, *row;
  size_t sn, rn;
  if (!next_block(text, len, &at, "sig", &sg, &sn) || sn != sig->n || memcmp(sg, sig->p, sn) != 0)
    return false;
  unsigned long long np, nf, ng;
  char tail;
  if (!(l = next_line(text, len, &at, &ln)) ||
      sscanf(l, "pages %llu periods %llu gauges %llu%c", &nf, &np, &ng, &tail) != 4 || tail != '\n' ||
      np == 0 || np > 100000 || ng > 100000)
    return false;
  sp->period = calloc(np, sizeof *sp->period);
  sp->rank = calloc(np, sizeof *sp->rank);
  if (!sp->period || !sp->rank) return false;
  for (size_t i = 0; i < np; i++) {
    char *end;
    if (!(l = next_line(text, len, &at, &ln)) || ln < 3) return false;
    long r = strtol(l, &end, 10);
    size_t k = (size_t)(end - l) + 1;
    if (end == l || *end != ' ' || k >= ln || ln - k >= sizeof sp->period[i] || r < -1 || r > 2) return false;
    memcpy(sp->period[i], l + k, ln - k);
    sp->rank[i] = (int)r;
  }
  if (!next_block(text, len, &at, "row", &row, &rn) || at != len || !(sp->row = malloc(rn + 1))) return false;
  memcpy(sp->row, row, rn);
  sp->row[rn] = '\0';
  sp->n_periods = np;
  sp->n_attention = (size_t)ng;
  *pages = (size_t)nf;
  return true;
}

bool rp_span_cache_load(const char *sdir, uint64_t key, const rp_buf_t *sig, rp_span_t *sp, size_t *pages) {
  char p[4500];
  rp_pathf(p, sizeof p, "%s/" CACHE_NAME, sdir);
  char *text = NULL;
  size_t len = 0;
  sw_ctx_t quiet; /* a missing or unreadable cache is not an error: the span is read */
  sw_ctx_init(&quiet);
  if (sw_file_read_all(&quiet, p, CACHE_MAX, &text, &len) != SW_OK) return false;
  unsigned span = sp->span;
  bool ok = parse(text, len, key, sig, sp, pages);
  free(text);
  if (!ok) rp_span_free(sp), sp->span = span;
  return ok;
}

sw_status_t rp_span_cache_store(sw_ctx_t *ctx, const char *sdir, uint64_t key, const rp_buf_t *sig,
                                const rp_span_t *sp, size_t pages) {
  rp_buf_t b = {0};
  rp_printf(&b, "%s %016" PRIx64 "\nsig %zu\n", CACHE_MAGIC, key, sig->n);
  rp_put(&b, sig->p, sig->n);
  rp_printf(&b, "\npages %zu periods %zu gauges %zu\n", pages, sp->n_periods, sp->n_attention);
  for (size_t i = 0; i < sp->n_periods; i++)
    rp_printf(&b, "%d %s\n", sp->rank[i], sp->period[i]);
  size_t rn = sp->row ? strlen(sp->row) : 0;
  rp_printf(&b, "row %zu\n", rn);
  rp_put(&b, sp->row, rn);
  rp_puts(&b, "\n");
  char p[4500];
  rp_pathf(p, sizeof p, "%s/" CACHE_NAME, sdir);
  sw_status_t st = b.oom ? sw_fail(ctx, SW_ENOMEM, "%s: out of memory", p) : SW_OK;
  sw_file_tmp_t t;
  if (st == SW_OK) st = sw_file_tmp_open(ctx, p, &t);
  if (st == SW_OK) {
    t.no_sync = true; /* synced with the pages */
    if (!sw_file_tmp_write(&t, b.p, b.n))
      st = sw_fail(ctx, SW_EIO, "%s: cannot write: %s", p, strerror(t.err));
    else
      st = sw_file_tmp_commit(ctx, &t);
    sw_file_tmp_abort(&t);
  }
  rp_buf_free(&b);
  return st;
}
