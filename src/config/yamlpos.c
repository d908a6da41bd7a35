/* Index of YAML node positions by field path, built with libyaml's event parser, so
 * that checks made after loading can point at FILE:LINE:COLUMN. It is also the guard
 * against hostile input: aliases are refused (they can expand exponentially) and the
 * nesting depth, list length and node count are bounded. */
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "config-private.h"

typedef struct frame {
  int is_map;
  int expect_key;  /* mappings: next scalar is a key */
  size_t seq_next; /* sequences: 1-based index of the next entry */
  size_t path_len; /* length of the path up to and including this node */
} frame_t;

static int entry_cmp(const void *a, const void *b) {
  return strcmp(((const sw_yaml_entry_t *)a)->path, ((const sw_yaml_entry_t *)b)->path);
}

static sw_status_t add_entry(sw_ctx_t *ctx, sw_yaml_index_t *idx, const char *path, sw_yaml_mark_t key,
                             sw_yaml_mark_t value, const char *text) {
  if (idx->count == idx->cap) {
    size_t cap = idx->cap ? 2 * idx->cap : 256;
    sw_yaml_entry_t *e = sw_realloc(ctx, idx->entries, cap, sizeof *e);
    if (!e) return SW_ENOMEM;
    idx->entries = e;
    idx->cap = cap;
  }
  char *p = sw_strdup(ctx, path);
  if (!p) return SW_ENOMEM;
  char *t = NULL;
  if (text && !(t = sw_strdup(ctx, text))) {
    free(p);
    return SW_ENOMEM;
  }
  idx->entries[idx->count++] = (sw_yaml_entry_t){p, value, key, t};
  return SW_OK;
}

static sw_yaml_mark_t to_mark(yaml_mark_t m) { return (sw_yaml_mark_t){m.line + 1, m.column + 1}; }

/* Appends ".key" or "[n]" to the path buffer; fails on absurd length. */
static int path_push(char *path, size_t cap, size_t *len, const char *key, size_t n) {
  int w;
  if (key)
    w = snprintf(path + *len, cap - *len, "%s%s", *len ? "." : "", key);
  else
    w = snprintf(path + *len, cap - *len, "[%zu]", n);
  if (w < 0 || (size_t)w >= cap - *len) return -1;
  *len += (size_t)w;
  return 0;
}

sw_status_t config_yaml_index_build(sw_ctx_t *ctx, const char *yaml, size_t len, const char *label,
                                    sw_yaml_index_t *idx) {
  memset(idx, 0, sizeof *idx);
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return sw_fail(ctx, SW_ENOMEM, "cannot start YAML parser");
  yaml_parser_set_input_string(&parser, (const unsigned char *)yaml, len);

  enum { PATH_CAP = 1024 };
  char path[PATH_CAP];
  path[0] = '\0';
  size_t plen = 0;
  frame_t stack[SW_YAML_MAX_DEPTH + 1];
  size_t depth = 0; /* frames in use */
  sw_yaml_mark_t key_mark = {0, 0};
  size_t nodes = 0;
  sw_status_t st = SW_OK;
  int done = 0;

  while (!done && st == SW_OK) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&parser, &ev)) {
      st = sw_fail(ctx, SW_ECONFIG, "%s:%zu:%zu: YAML syntax error: %s%s%s", label,
                   parser.problem_mark.line + 1, parser.problem_mark.column + 1,
                   parser.problem ? parser.problem : sw_msg("unreadable"), parser.context ? " " : "",
                   parser.context ? parser.context : "");
      break;
    }
    sw_yaml_mark_t m = to_mark(ev.start_mark);
    frame_t *top = depth ? &stack[depth - 1] : NULL;

    /* A node in value position: build its path from the enclosing frame. */
    int is_node = ev.type == YAML_SCALAR_EVENT || ev.type == YAML_MAPPING_START_EVENT ||
                  ev.type == YAML_SEQUENCE_START_EVENT;
    if (ev.type == YAML_ALIAS_EVENT) {
      /* name the field the alias stands for: a mapping value's path already ends
       * with its key; a sequence entry gets its index */
      if (top && !top->is_map) {
        plen = top->path_len;
        path[plen] = '\0';
        path_push(path, PATH_CAP, &plen, NULL, top->seq_next);
      }
      st = sw_fail(ctx, SW_ECONFIG,
                   "%s:%zu:%zu: %s: YAML alias '*%s': anchors and aliases are not supported, "
                   "write the values out",
                   label, m.line, m.column, path[0] ? path : sw_msg("(top level)"),
                   (const char *)ev.data.alias.anchor);
    } else if (ev.type == YAML_SCALAR_EVENT && memchr(ev.data.scalar.value, '\0', ev.data.scalar.length)) {
      /* a "\0" escape: every C string after it would end early, silently */
      st = sw_fail(ctx, SW_ECONFIG, "%s:%zu:%zu: %s: NUL character (\"\\0\") in a value, expected text",
                   label, m.line, m.column, path[0] ? path : sw_msg("(top level)"));
    } else if (is_node && ++nodes > SW_YAML_MAX_NODES) {
      st = sw_fail(ctx, SW_ECONFIG,
                   "%s:%zu:%zu: %s: more than %u YAML nodes, expected a configuration of fewer", label,
                   m.line, m.column, path[0] ? path : sw_msg("(top level)"), SW_YAML_MAX_NODES);
    } else if (is_node && top && top->is_map && top->expect_key) {
      if (ev.type != YAML_SCALAR_EVENT) {
        st = sw_fail(ctx, SW_ECONFIG, "%s:%zu:%zu: %s: a mapping key must be a plain name", label, m.line,
                     m.column, path[0] ? path : sw_msg("(top level)"));
      } else {
        const char *key = (const char *)ev.data.scalar.value;
        plen = top->path_len;
        path[plen] = '\0';
        if (path_push(path, PATH_CAP, &plen, key, 0) != 0)
          st = sw_fail(ctx, SW_ECONFIG, "%s:%zu:%zu: key path too long", label, m.line, m.column);
        key_mark = m;
        top->expect_key = 0;
      }
    } else if (is_node) {
      /* value: path already holds the key (mapping) or gets "[n]" (sequence) */
      if (top && !top->is_map) {
        plen = top->path_len;
        path[plen] = '\0';
        if (top->seq_next > SW_YAML_MAX_ENTRIES)
          st = sw_fail(ctx, SW_ECONFIG,
                       "%s:%zu:%zu: %s: more than %u entries in one list, expected at most %u", label, m.line,
                       m.column, path[0] ? path : sw_msg("(top level)"), SW_YAML_MAX_ENTRIES,
                       SW_YAML_MAX_ENTRIES);
        else if (path_push(path, PATH_CAP, &plen, NULL, top->seq_next++) != 0)
          st = sw_fail(ctx, SW_ECONFIG, "%s:%zu:%zu: key path too long", label, m.line, m.column);
        key_mark = m;
      } else if (!top) {
        key_mark = m;
      }
      if (st == SW_OK)
        st = add_entry(ctx, idx, path, key_mark, m,
                       ev.type == YAML_SCALAR_EVENT ? (const char *)ev.data.scalar.value : NULL);
      if (top && top->is_map) top->expect_key = 1;
      if (st == SW_OK && ev.type != YAML_SCALAR_EVENT) {
        if (depth >= SW_YAML_MAX_DEPTH) {
          st = sw_fail(ctx, SW_ECONFIG,
                       "%s:%zu:%zu: %s: nesting deeper than %d levels, expected the "
                       "structure of a strainwatch configuration",
                       label, m.line, m.column, path[0] ? path : sw_msg("(top level)"), SW_YAML_MAX_DEPTH);
        } else {
          stack[depth++] = (frame_t){ev.type == YAML_MAPPING_START_EVENT, 1, 1, plen};
        }
      }
    } else if (ev.type == YAML_MAPPING_END_EVENT || ev.type == YAML_SEQUENCE_END_EVENT) {
      if (depth) depth--;
      plen = depth ? stack[depth - 1].path_len : 0;
      path[plen] = '\0';
    } else if (ev.type == YAML_STREAM_END_EVENT) {
      done = 1;
    }
    yaml_event_delete(&ev);
  }
  yaml_parser_delete(&parser);
  if (st != SW_OK) {
    config_yaml_index_free(idx);
    return st;
  }
  if (idx->count)
    qsort(idx->entries, idx->count, sizeof *idx->entries, entry_cmp); /* empty: entries is NULL */
  return SW_OK;
}

void config_yaml_index_free(sw_yaml_index_t *idx) {
  if (!idx) return;
  for (size_t i = 0; i < idx->count; i++) {
    free(idx->entries[i].path);
    free(idx->entries[i].text);
  }
  free(idx->entries);
  memset(idx, 0, sizeof *idx);
}

const sw_yaml_entry_t *config_yaml_index_find(const sw_yaml_index_t *idx, const char *path) {
  sw_yaml_entry_t key = {.path = (char *)path};
  if (!idx->count) return NULL;
  return bsearch(&key, idx->entries, idx->count, sizeof key, entry_cmp);
}
