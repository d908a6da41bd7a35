/* Translations (issue 23): the catalogues that msgfmt compiles from po/<lang>.po,
 * read for one language into a handle, so the report and its figures take the
 * language of --lang while the program's messages on stderr follow LANGUAGE and
 * LC_MESSAGES through libintl (sw_msg). The handle is read-only once open: threads
 * drawing reports share it without locks, and nothing process-wide (setlocale,
 * LANGUAGE, textdomain) is changed for it. Format: GNU gettext's .mo file (the
 * gettext manual, "The Format of GNU MO Files"). */
#include <errno.h>
#include <libintl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sw_core.h"

#ifndef SW_LOCALEDIR
#define SW_LOCALEDIR "/usr/share/locale"
#endif
/* the installed catalogues relative to the installed program (bin/ -> share/locale),
 * so a package installed under another prefix than the configured one finds its own */
#ifndef SW_LOCALEDIR_FROM_BIN
#define SW_LOCALEDIR_FROM_BIN "../share/locale"
#endif

/* a catalogue larger than this is not a strainwatch one */
#define TR_MO_MAX (64u << 20)

typedef struct tr_entry {
  const char *id, *str; /* NUL-terminated inside the file's bytes */
  uint32_t id_len, str_len;
} tr_entry_t;

struct sw_tr {
  char lang[32]; /* as given, e.g. "zh-CN" */
  unsigned char *mo;
  size_t mo_len;
  tr_entry_t *e; /* sorted by id (strcmp) */
  size_t n;
  unsigned nplurals; /* from the header's Plural-Forms: 1, else n != 1 */
};

const char *sw_msg(const char *msgid) { return dgettext(SW_TEXTDOMAIN, msgid); }

static bool is_dir(const char *p) {
  struct stat sb;
  return stat(p, &sb) == 0 && S_ISDIR(sb.st_mode);
}

void sw_locale_dir(char *buf, size_t n) {
  const char *env = getenv("STRAINWATCH_LOCALEDIR");
  if (env && *env) {
    snprintf(buf, n, "%s", env);
    return;
  }
  /* the build tree: the catalogues beside the executable (build/locale) */
  char exe[4096];
  ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 64);
  if (len > 0) {
    exe[len] = '\0';
    char *slash = strrchr(exe, '/');
    if (slash) {
      const char *rel[2] = {"locale", SW_LOCALEDIR_FROM_BIN};
      for (int i = 0; i < 2; i++) {
        snprintf(slash, sizeof exe - (size_t)(slash - exe), "/%s", rel[i]);
        if (is_dir(exe)) {
          snprintf(buf, n, "%s", exe);
          return;
        }
      }
    }
  }
  snprintf(buf, n, "%s", SW_LOCALEDIR);
}

static uint32_t rd32(const unsigned char *p, bool swap) {
  uint32_t v;
  memcpy(&v, p, 4);
  return swap ? __builtin_bswap32(v) : v;
}

static int entry_cmp(const void *a, const void *b) {
  return strcmp(((const tr_entry_t *)a)->id, ((const tr_entry_t *)b)->id);
}

/* a string table entry k of the table at off: length and offset, checked to lie in
 * the file with its NUL */
static bool mo_string(const sw_tr_t *t, uint32_t off, uint32_t k, bool swap, const char **s, uint32_t *len) {
  size_t at = (size_t)off + 8u * (size_t)k;
  if (at + 8 > t->mo_len) return false;
  uint32_t l = rd32(t->mo + at, swap), o = rd32(t->mo + at + 4, swap);
  if ((size_t)o + l >= t->mo_len || t->mo[(size_t)o + l] != '\0') return false;
  *s = (const char *)t->mo + o, *len = l;
  return true;
}

static sw_status_t mo_parse(sw_ctx_t *ctx, sw_tr_t *t, const char *path) {
  if (t->mo_len < 28) return sw_fail(ctx, SW_EDATA, "%s: not a gettext catalogue (too short)", path);
  uint32_t magic;
  memcpy(&magic, t->mo, 4);
  bool swap = magic == 0xde120495u;
  if (!swap && magic != 0x950412deu) return sw_fail(ctx, SW_EDATA, "%s: not a gettext catalogue", path);
  uint32_t n = rd32(t->mo + 8, swap), oo = rd32(t->mo + 12, swap), ot = rd32(t->mo + 16, swap);
  if (n > t->mo_len / 16) return sw_fail(ctx, SW_EDATA, "%s: %u messages do not fit the file", path, n);
  t->e = sw_calloc(ctx, n ? n : 1, sizeof *t->e);
  if (!t->e) return SW_ENOMEM;
  for (uint32_t k = 0; k < n; k++) {
    tr_entry_t *e = &t->e[t->n];
    if (!mo_string(t, oo, k, swap, &e->id, &e->id_len) || !mo_string(t, ot, k, swap, &e->str, &e->str_len))
      return sw_fail(ctx, SW_EDATA, "%s: message %u lies outside the file", path, k);
    if (e->id_len == 0) { /* the header */
      const char *pf = strstr(e->str, "nplurals=");
      t->nplurals = pf && pf[9] == '1' && (pf[10] < '0' || pf[10] > '9') ? 1 : 2;
      continue;
    }
    t->n++;
  }
  qsort(t->e, t->n, sizeof *t->e, entry_cmp);
  return SW_OK;
}

/* "zh-CN" -> "zh_CN"; the language alone ("zh") in lang_only */
static void posix_name(const char *lang, char *full, size_t nf, char *lang_only, size_t nl) {
  snprintf(full, nf, "%s", lang);
  for (char *p = full; *p; p++)
    if (*p == '-') *p = '_';
  snprintf(lang_only, nl, "%s", full);
  char *u = strchr(lang_only, '_');
  if (u) *u = '\0';
}

static bool tag_ok(const char *lang) {
  size_t n = strlen(lang);
  if (n == 0 || n >= 32) return false;
  for (const char *p = lang; *p; p++)
    if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '-' ||
          *p == '_' || *p == '@'))
      return false;
  return true;
}

sw_status_t sw_tr_open(sw_ctx_t *ctx, const char *localedir, const char *lang, sw_tr_t **out) {
  *out = NULL;
  if (!lang || strcmp(lang, "en") == 0) return SW_OK;
  if (!tag_ok(lang))
    return sw_fail(ctx, SW_EUSAGE, "--lang %s: expected a language tag such as en or zh-CN", lang);
  char dir[4096], full[32], only[32], path[4200];
  if (localedir)
    snprintf(dir, sizeof dir, "%s", localedir);
  else
    sw_locale_dir(dir, sizeof dir);
  posix_name(lang, full, sizeof full, only, sizeof only);
  FILE *f = NULL;
  const char *names[2] = {full, only};
  for (int i = 0; i < 2 && !f; i++) {
    snprintf(path, sizeof path, "%s/%s/LC_MESSAGES/%s.mo", dir, names[i], SW_TEXTDOMAIN);
    f = fopen(path, "rb");
  }
  if (!f)
    return sw_fail(ctx, SW_EUSAGE,
                   "--lang %s: no catalogue %s/%s/LC_MESSAGES/%s.mo (en, or a language of po/; README, "
                   "Translating)",
                   lang, dir, full, SW_TEXTDOMAIN);
  sw_tr_t *t = sw_calloc(ctx, 1, sizeof *t);
  sw_status_t st = t ? SW_OK : SW_ENOMEM;
  if (st == SW_OK) {
    snprintf(t->lang, sizeof t->lang, "%s", lang);
    t->nplurals = 2;
    long len = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
    if (len < 0 || (unsigned long)len > TR_MO_MAX || fseek(f, 0, SEEK_SET) != 0)
      st = sw_fail(ctx, SW_EDATA, "%s: cannot be read or too large", path);
    if (st == SW_OK && !(t->mo = sw_calloc(ctx, (size_t)len + 1, 1))) st = SW_ENOMEM;
    if (st == SW_OK && fread(t->mo, 1, (size_t)len, f) != (size_t)len)
      st = sw_fail(ctx, SW_EIO, "%s: %s", path, strerror(errno));
    if (st == SW_OK) t->mo_len = (size_t)len, st = mo_parse(ctx, t, path);
  }
  fclose(f);
  if (st != SW_OK) {
    sw_tr_close(t);
    return st;
  }
  *out = t;
  return SW_OK;
}

void sw_tr_close(sw_tr_t *tr) {
  if (!tr) return;
  free(tr->e);
  free(tr->mo);
  free(tr);
}

const char *sw_tr_lang(const sw_tr_t *tr) { return tr ? tr->lang : "en"; }

static const tr_entry_t *lookup(const sw_tr_t *tr, const char *key) {
  if (!tr || !key || !*key) return NULL;
  tr_entry_t k = {.id = key};
  const tr_entry_t *e = bsearch(&k, tr->e, tr->n, sizeof *tr->e, entry_cmp);
  return e && e->str_len ? e : NULL;
}

const char *sw_tr(const sw_tr_t *tr, const char *msgid) {
  const tr_entry_t *e = lookup(tr, msgid);
  return e ? e->str : msgid;
}

const char *sw_trc(const sw_tr_t *tr, const char *context, const char *msgid) {
  if (!tr) return msgid;
  char key[1024];
  if (snprintf(key, sizeof key, "%s\004%s", context, msgid) >= (int)sizeof key) return msgid;
  const tr_entry_t *e = lookup(tr, key);
  return e ? e->str : msgid;
}

const char *sw_trn(const sw_tr_t *tr, const char *singular, const char *plural, unsigned long n) {
  unsigned idx = tr && tr->nplurals == 1 ? 0 : n == 1 ? 0 : 1;
  const tr_entry_t *e = lookup(tr, singular);
  if (!e) return idx == 0 ? singular : plural;
  /* the translations, NUL-separated, one per plural form */
  const char *s = e->str, *end = e->str + e->str_len;
  for (unsigned i = 0; i < idx; i++) {
    const char *z = memchr(s, '\0', (size_t)(end - s));
    if (!z || z + 1 >= end) return s;
    s = z + 1;
  }
  return s;
}
