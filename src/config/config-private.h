/* Private to the config module: the index of YAML positions by field path. */
#ifndef SW_CONFIG_PRIVATE_H
#define SW_CONFIG_PRIVATE_H

#include <cyaml/cyaml.h>
#include <stddef.h>

#include "sw_config.h"

/* Where a node stands in the YAML text, 1-based. */
typedef struct sw_yaml_mark {
  size_t line, column;
} sw_yaml_mark_t;

typedef struct sw_yaml_entry {
  char *path; /* "bridge.spans[2].length_m": keys by name, sequence entries 1-based */
  sw_yaml_mark_t value;
  sw_yaml_mark_t key; /* of the key for mapping members; equals value otherwise */
  char *text;         /* a scalar's text as written; NULL for mappings and sequences */
} sw_yaml_entry_t;

typedef struct sw_yaml_index {
  sw_yaml_entry_t *entries; /* sorted by path */
  size_t count, cap;
} sw_yaml_index_t;

/* Limits that keep a hostile file from exhausting the loader. */
#define SW_YAML_MAX_DEPTH 32
#define SW_YAML_MAX_NODES 1000000u
/* Entries of one list: the largest sequence any schema takes (MAX_SENSORS), so a
 * list of a million sensors stops at its 10 001st entry, before the node index and
 * libcyaml grow with it. */
#define SW_YAML_MAX_ENTRIES 10000u

/* Builds the index of every node's position. Fails with SW_ECONFIG and a located
 * message on a syntax error, an alias, a nesting deeper than SW_YAML_MAX_DEPTH, a list
 * longer than SW_YAML_MAX_ENTRIES or more than SW_YAML_MAX_NODES nodes. */
sw_status_t config_yaml_index_build(sw_ctx_t *ctx, const char *yaml, size_t len, const char *label,
                                    sw_yaml_index_t *idx);
void config_yaml_index_free(sw_yaml_index_t *idx);
/* The entry for a path, or NULL. */
const sw_yaml_entry_t *config_yaml_index_find(const sw_yaml_index_t *idx, const char *path);

/* Checks that every scalar the schema under root reads as a number is all number:
 * libcyaml 1.3 takes "31.5 m" as 31.5 and "2.5" as the whole number 2 without a word.
 * Fails with SW_ECONFIG at the scalar's position. */
sw_status_t config_check_numbers(sw_ctx_t *ctx, const cyaml_schema_value_t *root, const char *label,
                                 const sw_yaml_index_t *idx);

/* Fills documented defaults for what the file left out and checks every value;
 * failures are SW_ECONFIG with "LABEL:LINE:COLUMN: path: message". */
sw_status_t config_validate(sw_ctx_t *ctx, sw_config_t *cfg, const sw_yaml_index_t *idx);

/* Checks a line file's names and inbox subfolders. */
sw_status_t config_line_validate(sw_ctx_t *ctx, const sw_cfg_line_t *line, const sw_yaml_index_t *idx,
                                 const char *label);

/* Checks the train library (same rules as a configuration's custom trains). */
sw_status_t config_train_library_validate(sw_ctx_t *ctx, sw_train_library_t *lib, const sw_yaml_index_t *idx,
                                          const char *label);

/* The configuration's schema, the top mapping's fields (config.c): what the loader
 * reads, and what "config show" (write.c) writes, in this order. */
extern const cyaml_schema_field_t *const config_top_fields;

/* Enum tables shared by the schema and the writer. */
extern const cyaml_strval_t config_bearing_sv[2];
extern const cyaml_strval_t config_role_sv[4];
extern const cyaml_strval_t config_track_sv[1];
extern const cyaml_strval_t config_contact_sv[2];
extern const cyaml_strval_t config_spectrum_sv[4];
extern const cyaml_strval_t config_period_sv[3];
extern const cyaml_strval_t config_load_norm_sv[2];
extern const cyaml_strval_t config_notify_on_sv[2];
#define SW_NSV(a) (sizeof(a) / sizeof((a)[0]))
/* The name of an enum value in its table. */
const char *config_enum_name(const cyaml_strval_t *sv, size_t n, int value);

#endif
