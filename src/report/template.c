/* Report templates: the line-oriented layout description of templates/README.md,
 * parsed into a list of directives, and the expansion of its {placeholders} from a
 * span assessment. Every error names the template file and line. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pango/pango.h>

#include "sw_report.h"

/* largest template accepted (a typo'd path to a big file, not a template) */
#define TEMPLATE_MAX_BYTES (1u << 20)
/* longest placeholder name */
#define KEY_MAX 64

static const char *const label_names[SW_LABEL_COUNT] = {
#define LABEL_NAME(name, dflt) #name,
    SW_TEMPLATE_LABELS(LABEL_NAME)
#undef LABEL_NAME
};
static const char *const label_defaults[SW_LABEL_COUNT] = {
#define LABEL_DEFAULT(name, dflt) dflt,
    SW_TEMPLATE_LABELS(LABEL_DEFAULT)
#undef LABEL_DEFAULT
};
static const char *const meta_names[SW_TEMPLATE_META_COUNT] = {"title", "subject", "keywords", "author"};

/* The placeholders a template may use: the stable keys of a span assessment (README,
 * "Assessment") and what the report adds. Checked when the template is read, so a
 * template that works for one span works for all. */
static const char *const known_keys[] = {"span",
                                         "baseline",
                                         "calibrated",
                                         "model_update.stiffness_factor",
                                         "model_update.mass_kg_m",
                                         "model_update.f1_model_hz",
                                         "passages",
                                         "passages_used",
                                         "passages_unmatched",
                                         "passages_rejected",
                                         "passages_left_out",
                                         "f1_hz",
                                         "f1_baseline_hz",
                                         "f1_change_pct",
                                         "f1_z",
                                         "f1_significant",
                                         "f1_normalised_hz",
                                         "f1_baseline_normalised_hz",
                                         "f1_change_measured_pct",
                                         "f1_z_measured",
                                         "temperature_extrapolated",
                                         "temperature.normalised",
                                         "temperature.reference_c",
                                         "temperature.period_c.min",
                                         "temperature.period_c.median",
                                         "temperature.period_c.max",
                                         "temperature.baseline_c.min",
                                         "temperature.baseline_c.max",
                                         "damping_ratio",
                                         "d_max_mm",
                                         "located",
                                         "strain_mode.passages",
                                         "strain_mode.baseline_passages",
                                         "strain_mode.reference",
                                         "strain_mode.z_family",
                                         "strain_mode.beta_max_halfwidth_pct",
                                         "fault_separation_z",
                                         "fatigue_governing",
                                         "fatigue_life",
                                         "fatigue_damage_total",
                                         "fatigue_damage_period",
                                         "fatigue_equivalent_range_MPa",
                                         "fatigue_basis",
                                         "fatigue_level",
                                         "loads.passages",
                                         "loads.weighed",
                                         "loads.trusted",
                                         "loads.trusted_u_pct",
                                         "loads.heavy_bogie_pct",
                                         "loads.imbalance_pct",
                                         "loads.axle_limit_kN",
                                         "loads.vehicle_limit_t",
                                         "loads.axles_over_limit",
                                         "loads.vehicles_over_limit",
                                         "loads.heavy_bogies.count",
                                         "loads.heavy_bogies.passages",
                                         "loads_types",
                                         "loads_heaviest_vehicle_t",
                                         "loads_heaviest_axle_kN",
                                         "loads_imbalance",
                                         "health.n_attention",
                                         "health_attention",
                                         "health.load_basis",
                                         "health.rules.min_usable_pct",
                                         "health.rules.noise_factor",
                                         "health.rules.noise_floor_ue",
                                         "health.rules.offset_drift_ue_month",
                                         "health.rules.sensitivity_pct",
                                         "health.rules.min_passages",
                                         "condition",
                                         "condition_reasons",
                                         "bridge",
                                         "period",
                                         "program_version",
                                         "generated"};
/* only in header and footer */
static const char *const page_keys[] = {"page", "pages"};

static const char *const figure_names[] = {
    "strain-history", "spectrum",    "deflection",      "strain-envelope", "degradation",
    "strain-modes",   "calibration", "trends",          "girder",          "temperature",
    "fatigue",        "loads",       "influence-lines", "health"};
static const char *const table_names[] = {"code_checks", "findings", "passages", "temperature",
                                          "fatigue",     "loads",    "health",   "fault_evidence"};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static bool in_list(const char *s, size_t n, const char *const *list, size_t count) {
  for (size_t i = 0; i < count; i++)
    if (strlen(list[i]) == n && strncmp(list[i], s, n) == 0) return true;
  return false;
}

bool sw_template_figure_known(const char *name) {
  return in_list(name, strlen(name), figure_names, COUNT(figure_names));
}

void sw_template_destroy(sw_template_t *t) {
  if (!t) return;
  free(t->path);
  free(t->font);
  free(t->lang);
  free(t->header);
  free(t->footer);
  for (size_t i = 0; i < SW_TEMPLATE_META_COUNT; i++)
    free(t->meta[i]);
  for (size_t i = 0; i < SW_LABEL_COUNT; i++)
    free(t->label[i]);
  for (size_t i = 0; i < t->n_items; i++) {
    free(t->item[i].text);
    free(t->item[i].name);
  }
  free(t->item);
  free(t);
}

/* Splits a placeholder body "key" or "key:N" into the key's length and decimals (-1:
 * none). False when malformed. */
static bool placeholder_split(const char *s, size_t n, size_t *key_n, int *decimals) {
  const char *colon = memchr(s, ':', n);
  *key_n = colon ? (size_t)(colon - s) : n;
  *decimals = -1;
  if (*key_n == 0 || *key_n >= KEY_MAX) return false;
  for (size_t i = 0; i < *key_n; i++)
    if (!(g_ascii_isalnum(s[i]) || s[i] == '_' || s[i] == '.')) return false;
  if (colon) {
    size_t dn = n - *key_n - 1;
    if (dn != 1 || !g_ascii_isdigit(colon[1])) return false;
    *decimals = colon[1] - '0';
  }
  return true;
}

/* Checks every {placeholder} of text: known (page keys too when paged), well formed,
 * braces balanced ({{ and }} are literal braces). */
static sw_status_t check_placeholders(sw_ctx_t *ctx, const char *file, size_t line, const char *text,
                                      bool paged) {
  for (const char *p = text; *p; p++) {
    if ((p[0] == '{' && p[1] == '{') || (p[0] == '}' && p[1] == '}')) {
      p++;
      continue;
    }
    if (*p == '}')
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: a '}' without its '{' (write }} for a brace)", file, line);
    if (*p != '{') continue;
    const char *end = strchr(p + 1, '}');
    if (!end)
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: placeholder '%.20s' is not closed by '}'", file, line, p);
    size_t n = (size_t)(end - p - 1), kn;
    int dec;
    if (!placeholder_split(p + 1, n, &kn, &dec))
      return sw_fail(ctx, SW_ECONFIG,
                     "%s:%zu: placeholder {%.*s}: expected {key} or {key:N} (N decimals, 0-9)", file, line,
                     (int)n, p + 1);
    if (!in_list(p + 1, kn, known_keys, COUNT(known_keys)) &&
        !(paged && in_list(p + 1, kn, page_keys, COUNT(page_keys))))
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: unknown placeholder {%.*s}%s", file, line, (int)kn, p + 1,
                     in_list(p + 1, kn, page_keys, COUNT(page_keys))
                         ? sw_msg(" (page and pages: in header and footer only)")
                         : sw_msg(" (see templates/README.md)"));
    p = end;
  }
  return SW_OK;
}

/* Checks that text (placeholders left in) is valid Pango markup. */
static sw_status_t check_markup(sw_ctx_t *ctx, const char *file, size_t line, const char *text) {
  GError *err = NULL;
  if (pango_parse_markup(text, -1, 0, NULL, NULL, NULL, &err)) return SW_OK;
  sw_status_t st = sw_fail(ctx, SW_ECONFIG, "%s:%zu: bad markup: %s (write &amp; for &, &lt; for <)", file,
                           line, err ? err->message : "?");
  g_clear_error(&err);
  return st;
}

/* The next whitespace-separated word of *s (advanced past it) as [w, w+n). */
static bool next_word(const char **s, const char **w, size_t *n) {
  const char *p = *s;
  while (*p == ' ' || *p == '\t')
    p++;
  if (!*p) return false;
  *w = p;
  while (*p && *p != ' ' && *p != '\t')
    p++;
  *n = (size_t)(p - *w);
  *s = p;
  return true;
}

static const char *skip_space(const char *p) {
  while (*p == ' ' || *p == '\t')
    p++;
  return p;
}

static bool word_is(const char *w, size_t n, const char *s) {
  return strlen(s) == n && strncmp(w, s, n) == 0;
}

/* Parses "height=F" with F in (lo, hi]; false if w is not a height option. */
static sw_status_t height_option(sw_ctx_t *ctx, const char *file, size_t line, const char *w, size_t n,
                                 double lo, double hi, double *h, bool *was) {
  *was = n > 7 && strncmp(w, "height=", 7) == 0;
  if (!*was) return SW_OK;
  char buf[32];
  snprintf(buf, sizeof buf, "%.*s", (int)(n - 7 < 31 ? n - 7 : 31), w + 7);
  char *end;
  errno = 0;
  double v = strtod(buf, &end);
  if (errno || *end || !(v > lo && v <= hi))
    return sw_fail(ctx, SW_ECONFIG, "%s:%zu: height=%s: expected a number above %g and at most %g", file,
                   line, buf, lo, hi);
  *h = v;
  return SW_OK;
}

/* A malloc'd copy of a GLib string, which is freed (the template's strings are all
 * freed with free). */
static char *from_glib(char *g) {
  char *c = g ? strdup(g) : NULL;
  g_free(g);
  return c;
}

static sw_status_t set_string(sw_ctx_t *ctx, char **dst, const char *s) {
  char *c = sw_strdup(ctx, s);
  if (!c) return SW_ENOMEM;
  free(*dst);
  *dst = c;
  return SW_OK;
}

static sw_status_t add_item(sw_ctx_t *ctx, sw_template_t *t, size_t *cap, sw_template_item_t it) {
  if (t->n_items == *cap) {
    size_t nc = *cap ? 2 * *cap : 32;
    sw_template_item_t *ni = sw_realloc(ctx, t->item, nc, sizeof *ni);
    if (!ni) {
      free(it.text);
      free(it.name);
      return SW_ENOMEM;
    }
    t->item = ni;
    *cap = nc;
  }
  t->item[t->n_items++] = it;
  return SW_OK;
}

/* The next word of *p looked up in names (n of them): its index, or n when there
 * is no word or it is none of them; the word into *w, *wn ("" when none). */
static size_t name_index(const char **p, const char *const *names, size_t n, const char **w, size_t *wn) {
  if (!next_word(p, w, wn)) {
    *w = "", *wn = 0;
    return n;
  }
  size_t m = 0;
  while (m < n && !word_is(*w, *wn, names[m]))
    m++;
  return m;
}

/* The "if=KEY" of "text if=KEY TEXT" (a paragraph laid out only when the assessment
 * has a value for KEY) at *p: *key a copy of KEY and *p past it, or *key NULL and *p
 * unchanged when the text has none. SW_ECONFIG for an unknown KEY. */
static sw_status_t text_condition(sw_ctx_t *ctx, const char *file, size_t line, const char **p, char **key) {
  *key = NULL;
  const char *q = *p, *w;
  size_t n;
  if (!next_word(&q, &w, &n) || n <= 3 || strncmp(w, "if=", 3) != 0) return SW_OK;
  if (!in_list(w + 3, n - 3, known_keys, COUNT(known_keys)))
    return sw_fail(ctx, SW_ECONFIG, "%s:%zu: text %.*s: unknown placeholder %.*s (see templates/README.md)",
                   file, line, (int)n, w, (int)(n - 3), w + 3);
  *key = from_glib(g_strndup(w + 3, n - 3));
  if (!*key) return sw_fail(ctx, SW_ENOMEM, "%s:%zu: out of memory", file, line);
  *p = q;
  return SW_OK;
}

/* The NAME of "table NAME" at p, which nothing may follow: a copy into *name. */
static sw_status_t table_name(sw_ctx_t *ctx, const char *file, size_t line, const char *p, char **name) {
  const char *nw;
  size_t nn;
  *name = NULL;
  if (!next_word(&p, &nw, &nn))
    return sw_fail(ctx, SW_ECONFIG,
                   "%s:%zu: table: expected code_checks, findings, passages, temperature or fatigue", file,
                   line);
  if (!in_list(nw, nn, table_names, COUNT(table_names)))
    return sw_fail(ctx, SW_ECONFIG,
                   "%s:%zu: unknown table '%.*s' (code_checks, findings, passages, temperature or fatigue)",
                   file, line, (int)nn, nw);
  if (*skip_space(p))
    return sw_fail(ctx, SW_ECONFIG, "%s:%zu: table: unexpected '%s'", file, line, skip_space(p));
  *name = from_glib(g_strndup(nw, nn));
  return *name ? SW_OK : sw_fail(ctx, SW_ENOMEM, "%s:%zu: out of memory", file, line);
}

/* One logical line (continuations joined) of the template. */
static sw_status_t parse_line(sw_ctx_t *ctx, sw_template_t *t, size_t *cap, const char *file, size_t line,
                              const char *s) {
  const char *p = s, *w;
  size_t n;
  if (!next_word(&p, &w, &n) || *w == '#') return SW_OK;
  const char *rest = skip_space(p);
  sw_template_item_t it = {.line = line};
  sw_status_t st = SW_OK;
  if (word_is(w, n, "heading")) {
    const char *lw;
    size_t ln;
    if (!next_word(&p, &lw, &ln) || ln != 1 || lw[0] < '1' || lw[0] > '3')
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: heading: expected 'heading LEVEL TEXT', LEVEL 1, 2 or 3", file,
                     line);
    it.op = SW_TEMPLATE_HEADING;
    it.level = lw[0] - '0';
    rest = skip_space(p);
    if (!*rest) return sw_fail(ctx, SW_ECONFIG, "%s:%zu: heading: no text", file, line);
  } else if (word_is(w, n, "text")) {
    it.op = SW_TEMPLATE_TEXT;
    st = text_condition(ctx, file, line, &p, &it.name);
    if (st) return st;
    rest = skip_space(p);
    if (it.name && !*rest) {
      st = sw_fail(ctx, SW_ECONFIG, "%s:%zu: text if=%s: no text", file, line, it.name);
      free(it.name);
      return st;
    }
  } else if (word_is(w, n, "condition")) {
    it.op = SW_TEMPLATE_CONDITION;
    if (*rest)
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: condition takes nothing after it ('%s')", file, line, rest);
  } else if (word_is(w, n, "pagebreak")) {
    it.op = SW_TEMPLATE_PAGEBREAK;
    if (*rest)
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: pagebreak takes nothing after it ('%s')", file, line, rest);
  } else if (word_is(w, n, "space")) {
    it.op = SW_TEMPLATE_SPACE;
    char *end;
    errno = 0;
    it.height = strtod(rest, &end);
    if (errno || end == rest || *skip_space(end) || !(it.height > 0 && it.height <= 400))
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: space '%s': expected points, above 0 and at most 400", file,
                     line, rest);
    rest = "";
  } else if (word_is(w, n, "table")) {
    st = table_name(ctx, file, line, p, &it.name);
    if (st) return st;
    it.op = SW_TEMPLATE_TABLE;
    rest = "";
  } else if (word_is(w, n, "figure") || word_is(w, n, "logo")) {
    bool fig = word_is(w, n, "figure");
    const char *nw;
    size_t nn;
    if (!next_word(&p, &nw, &nn))
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: %s: expected a %s", file, line, fig ? "figure" : "logo",
                     fig ? sw_msg("figure name") : sw_msg("PNG file"));
    if (fig && !in_list(nw, nn, figure_names, COUNT(figure_names)))
      return sw_fail(ctx, SW_ECONFIG,
                     "%s:%zu: unknown figure '%.*s' (strain-history, spectrum, deflection, strain-envelope, "
                     "degradation, strain-modes, calibration, trends, girder, temperature, fatigue)",
                     file, line, (int)nn, nw);
    it.op = fig ? SW_TEMPLATE_FIGURE : SW_TEMPLATE_LOGO;
    it.height = fig ? 0.4 : 15;
    const char *save = p, *ow;
    size_t on;
    if (next_word(&p, &ow, &on)) {
      bool was;
      st = fig ? height_option(ctx, file, line, ow, on, 0.05, 1.0, &it.height, &was)
               : height_option(ctx, file, line, ow, on, 1, 100, &it.height, &was);
      if (st) return st;
      if (!was) p = save;
    }
    rest = skip_space(p);
    if (!fig && *rest) return sw_fail(ctx, SW_ECONFIG, "%s:%zu: logo: unexpected '%s'", file, line, rest);
    if (fig) {
      it.name = from_glib(g_strndup(nw, nn));
    } else {
      /* a relative logo path is the template's neighbour */
      char *dir = g_path_get_dirname(file);
      char *nm = g_strndup(nw, nn);
      it.name = from_glib(g_path_is_absolute(nm) ? g_strdup(nm) : g_build_filename(dir, nm, NULL));
      g_free(nm);
      g_free(dir);
    }
  } else if (word_is(w, n, "font") || word_is(w, n, "lang")) {
    if (!*rest) return sw_fail(ctx, SW_ECONFIG, "%s:%zu: %.*s: no value", file, line, (int)n, w);
    return set_string(ctx, word_is(w, n, "font") ? &t->font : &t->lang, rest);
  } else if (word_is(w, n, "header") || word_is(w, n, "footer")) {
    bool h = word_is(w, n, "header");
    st = check_placeholders(ctx, file, line, rest, true);
    /* markup on each side of " | ", which the layout sets apart */
    const char *bar = strstr(rest, " | ");
    if (st == SW_OK) {
      char *left = g_strndup(rest, bar ? (gsize)(bar - rest) : strlen(rest));
      st = check_markup(ctx, file, line, left);
      g_free(left);
    }
    if (st == SW_OK && bar) st = check_markup(ctx, file, line, bar + 3);
    if (st == SW_OK) st = set_string(ctx, h ? &t->header : &t->footer, rest);
    if (st == SW_OK) *(h ? &t->header_line : &t->footer_line) = line;
    return st;
  } else if (word_is(w, n, "meta")) {
    const char *kw;
    size_t kn, m = name_index(&p, meta_names, SW_TEMPLATE_META_COUNT, &kw, &kn);
    if (m == SW_TEMPLATE_META_COUNT)
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: meta '%.*s': expected title, subject, keywords or author",
                     file, line, (int)kn, kw);
    rest = skip_space(p);
    st = check_placeholders(ctx, file, line, rest, false);
    if (st == SW_OK) st = set_string(ctx, &t->meta[m], rest);
    if (st == SW_OK) t->meta_line[m] = line;
    return st;
  } else if (word_is(w, n, "label")) {
    const char *kw;
    size_t kn, m = name_index(&p, label_names, SW_LABEL_COUNT, &kw, &kn);
    if (m == SW_LABEL_COUNT)
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu: unknown label '%.*s' (see templates/README.md)", file, line,
                     (int)kn, kw);
    rest = skip_space(p);
    if (!*rest) return sw_fail(ctx, SW_ECONFIG, "%s:%zu: label %s: no text", file, line, label_names[m]);
    t->label_given[m] = true;
    return set_string(ctx, &t->label[m], rest);
  } else {
    return sw_fail(
        ctx, SW_ECONFIG,
        "%s:%zu: unknown directive '%.*s' (heading, text, condition, table, figure, logo, pagebreak, "
        "space, font, lang, header, footer, meta, label)",
        file, line, (int)(n > 40 ? 40 : n), w);
  }
  if ((it.op == SW_TEMPLATE_TABLE || it.op == SW_TEMPLATE_FIGURE || it.op == SW_TEMPLATE_LOGO) && !it.name)
    return sw_fail(ctx, SW_ENOMEM, "%s:%zu: out of memory", file, line);
  if (*rest) {
    st = check_placeholders(ctx, file, line, rest, false);
    if (st == SW_OK) st = check_markup(ctx, file, line, rest);
    if (st) {
      free(it.name);
      return st;
    }
    it.text = sw_strdup(ctx, rest);
    if (!it.text) {
      free(it.name);
      return SW_ENOMEM;
    }
  }
  return add_item(ctx, t, cap, it);
}

sw_status_t sw_template_parse(sw_ctx_t *ctx, const char *text, size_t len, const char *name,
                              sw_template_t **out) {
  *out = NULL;
  if (!g_utf8_validate(text, (gssize)len, NULL)) return sw_fail(ctx, SW_ECONFIG, "%s: not UTF-8 text", name);
  if (memchr(text, '\0', len)) return sw_fail(ctx, SW_ECONFIG, "%s: a NUL byte: not a template", name);
  sw_template_t *t = sw_calloc(ctx, 1, sizeof *t);
  if (!t) return SW_ENOMEM;
  sw_status_t st = set_string(ctx, &t->path, name);
  if (st == SW_OK) st = set_string(ctx, &t->font, "DejaVu Sans");
  if (st == SW_OK) st = set_string(ctx, &t->lang, "en");
  if (st == SW_OK) st = set_string(ctx, &t->footer, "{bridge} · span {span} · {period} | {page} / {pages}");
  for (size_t i = 0; st == SW_OK && i < SW_LABEL_COUNT; i++)
    st = set_string(ctx, &t->label[i], label_defaults[i]);
  size_t cap = 0, line = 0;
  GString *logical = g_string_new(NULL);
  size_t first = 0;    /* line where the logical line began */
  bool joined = false; /* the previous line ended in a backslash */
  const char *p = text, *end = text + len;
  while (st == SW_OK && p < end) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    size_t n = nl ? (size_t)(nl - p) : (size_t)(end - p);
    line++;
    if (n && p[n - 1] == '\r') n--;
    bool continuing = logical->len > 0 || joined;
    if (!continuing) first = line;
    /* a continued line's indentation is not text */
    const char *q = p;
    if (continuing)
      while (q < p + n && (*q == ' ' || *q == '\t'))
        q++;
    n -= (size_t)(q - p);
    /* a line ending in a backslash continues on the next (long paragraphs): " \" joins
     * with one space, "word\" with none (Chinese text has no spaces) */
    bool cont = n && q[n - 1] == '\\';
    size_t keep = cont ? n - 1 : n;
    bool spaced = cont && keep && (q[keep - 1] == ' ' || q[keep - 1] == '\t');
    while (spaced && keep && (q[keep - 1] == ' ' || q[keep - 1] == '\t'))
      keep--;
    g_string_append_len(logical, q, (gssize)keep);
    joined = cont;
    if (cont) {
      if (spaced) g_string_append_c(logical, ' ');
    } else {
      for (char *c = logical->str; *c; c++)
        if (*c == '\t') *c = ' ';
      st = parse_line(ctx, t, &cap, name, first, logical->str);
      g_string_truncate(logical, 0);
    }
    p = nl ? nl + 1 : end;
  }
  if (st == SW_OK && logical->len) st = parse_line(ctx, t, &cap, name, first, logical->str);
  g_string_free(logical, TRUE);
  if (st == SW_OK && t->n_items == 0)
    st = sw_fail(ctx, SW_ECONFIG, "%s: the template lays out nothing", name);
  if (st != SW_OK) {
    sw_template_destroy(t);
    return st;
  }
  *out = t;
  return SW_OK;
}

sw_status_t sw_template_load(sw_ctx_t *ctx, const char *path, sw_template_t **out) {
  *out = NULL;
  char *data = NULL;
  size_t len = 0;
  sw_status_t st = sw_file_read_all(ctx, path, TEMPLATE_MAX_BYTES, &data, &len);
  if (st) return st;
  st = sw_template_parse(ctx, data, len, path, out);
  free(data);
  return st;
}

/* *text replaced by its translation in tr when the catalogue has one, checked as the
 * template's own text is (header and footer: {page} allowed, markup on each side of
 * " | "; meta: placeholders only) */
static sw_status_t translate_text(sw_ctx_t *ctx, const sw_template_t *t, const sw_tr_t *tr, size_t line,
                                  char **text, int kind) {
  if (!*text || !**text) return SW_OK;
  const char *s = sw_tr(tr, *text);
  if (s == *text) return SW_OK;
  sw_status_t st = check_placeholders(ctx, t->path, line, s, kind == 1);
  const char *bar = kind == 1 ? strstr(s, " | ") : NULL;
  if (st == SW_OK && kind != 2) {
    char *left = g_strndup(s, bar ? (gsize)(bar - s) : strlen(s));
    st = check_markup(ctx, t->path, line, left);
    g_free(left);
  }
  if (st == SW_OK && bar) st = check_markup(ctx, t->path, line, bar + 3);
  if (st != SW_OK) return sw_fail_prefix(ctx, "the %s catalogue's translation", sw_tr_lang(tr));
  return set_string(ctx, text, s);
}

sw_status_t sw_template_translate(sw_ctx_t *ctx, sw_template_t *t, const sw_tr_t *tr) {
  sw_status_t st = SW_OK;
  for (size_t i = 0; st == SW_OK && tr && i < SW_LABEL_COUNT; i++)
    if (!t->label_given[i]) st = set_string(ctx, &t->label[i], sw_tr(tr, label_defaults[i]));
  if (!tr || !t->text_from_catalogue) return st;
  for (size_t i = 0; st == SW_OK && i < t->n_items; i++)
    st = translate_text(ctx, t, tr, t->item[i].line, &t->item[i].text, 0);
  if (st == SW_OK) st = translate_text(ctx, t, tr, t->header_line, &t->header, 1);
  if (st == SW_OK) st = translate_text(ctx, t, tr, t->footer_line, &t->footer, 1);
  for (size_t m = 0; st == SW_OK && m < SW_TEMPLATE_META_COUNT; m++)
    st = translate_text(ctx, t, tr, t->meta_line[m], &t->meta[m], 2);
  return st;
}

sw_status_t sw_template_builtin(sw_ctx_t *ctx, const char *lang, sw_template_t **out) {
  *out = NULL;
  /* a language without a template of its own: the English one, its words (labels,
   * figures) and its text (headings, paragraphs, captions: sw_template_translate)
   * from the language's catalogue, its text's language lang */
  bool own = strcmp(lang, "zh-CN") == 0;
  const char *name = own ? "templates/zh-CN.tmpl" : "templates/default-en.tmpl";
  const sw_asset_t *a = sw_asset_find(name);
  if (!a) return sw_fail(ctx, SW_ESOFTWARE, "%s: not compiled into the program", name);
  sw_status_t st = sw_template_parse(ctx, (const char *)a->data, a->size, name, out);
  if (st == SW_OK && !own && strcmp(lang, "en") != 0) {
    st = set_string(ctx, &(*out)->lang, lang);
    (*out)->text_from_catalogue = true;
  }
  if (st != SW_OK) {
    sw_template_destroy(*out);
    *out = NULL;
  }
  return st;
}

/* vars[key] with dots descending into objects; NULL if absent. */
static const json_t *lookup(const json_t *vars, const char *key, size_t n) {
  char buf[KEY_MAX];
  snprintf(buf, sizeof buf, "%.*s", (int)n, key);
  const json_t *v = vars;
  for (char *save = NULL, *part = strtok_r(buf, ".", &save); part && v; part = strtok_r(NULL, ".", &save))
    v = json_is_object(v) ? json_object_get(v, part) : NULL;
  return v;
}

/* A number in at most 4 significant digits without trailing zeros (no exponent for
 * the magnitudes of an assessment). */
static void format_number(double v, int decimals, char *buf, size_t n) {
  if (decimals >= 0) {
    snprintf(buf, n, "%.*f", decimals, v);
  } else {
    double a = fabs(v);
    int d = a == 0 ? 0 : a >= 1000 ? 0 : a >= 100 ? 1 : a >= 10 ? 2 : a >= 1 ? 3 : 4;
    snprintf(buf, n, "%.*f", d, v);
    if (strchr(buf, '.')) {
      size_t l = strlen(buf);
      while (l && buf[l - 1] == '0')
        buf[--l] = '\0';
      if (l && buf[l - 1] == '.') buf[--l] = '\0';
    }
  }
  /* "-0.00" is zero */
  if (buf[0] == '-' && strspn(buf + 1, "0.") == strlen(buf + 1)) memmove(buf, buf + 1, strlen(buf));
}

bool sw_template_has_value(const json_t *vars, const char *key) {
  const json_t *v = lookup(vars, key, strlen(key));
  return v && !json_is_null(v);
}

char *sw_template_expand(sw_ctx_t *ctx, const sw_template_t *t, const char *text, size_t line,
                         const json_t *vars, bool markup) {
  GString *s = g_string_new(NULL);
  for (const char *p = text; *p; p++) {
    if ((p[0] == '{' && p[1] == '{') || (p[0] == '}' && p[1] == '}')) {
      g_string_append_c(s, *p++);
      continue;
    }
    if (*p != '{') {
      g_string_append_c(s, *p);
      continue;
    }
    const char *end = strchr(p + 1, '}');
    size_t kn = 0;
    int dec = -1;
    if (!end || !placeholder_split(p + 1, (size_t)(end - p - 1), &kn, &dec)) {
      sw_fail(ctx, SW_ECONFIG, "%s:%zu: malformed placeholder '%.20s'", t->path, line, p);
      g_string_free(s, TRUE);
      return NULL;
    }
    const json_t *v = lookup(vars, p + 1, kn);
    char num[64];
    const char *val = "—";
    if (json_is_string(v)) {
      val = json_string_value(v);
    } else if (json_is_integer(v)) {
      if (dec >= 0)
        format_number((double)json_integer_value(v), dec, num, sizeof num);
      else
        snprintf(num, sizeof num, "%lld", (long long)json_integer_value(v));
      val = num;
    } else if (json_is_real(v)) {
      format_number(json_real_value(v), dec, num, sizeof num);
      val = num;
    } else if (json_is_boolean(v)) {
      val = t->label[json_is_true(v) ? SW_LABEL_yes : SW_LABEL_no];
    }
    if (markup) {
      char *e = g_markup_escape_text(val, -1);
      g_string_append(s, e);
      g_free(e);
    } else {
      g_string_append(s, val);
    }
    p = end;
  }
  char *r = sw_strdup(ctx, s->str);
  g_string_free(s, TRUE);
  return r;
}
