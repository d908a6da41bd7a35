/* Fuzz harness of the YAML configuration loader (sw_config_load_string): libyaml and
 * libcyaml, the position index, the number check and the whole validation. A
 * configuration that loads is written back with sw_config_write, which must give YAML
 * that loads again to a configuration written out the same ("config show" promises
 * that what it prints reads back to the same values). */
#define _POSIX_C_SOURCE 200809L /* open_memstream */

#include <string.h>

#include "fuzz.h"
#include "sw_config.h"

#define LABEL "fuzz.yaml"

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  return 0;
}

/* What sw_config_write prints (caller frees), NULL when out of memory. */
static char *written(const sw_config_t *cfg, size_t *len) {
  char *buf = NULL;
  FILE *f = open_memstream(&buf, len);
  if (!f) return NULL;
  sw_config_write(cfg, f);
  fclose(f);
  return buf;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  sw_config_t *cfg = NULL;
  sw_status_t st = sw_config_load_string(&ctx, (const char *)data, size, LABEL, &cfg);
  if (fuzz_verbose()) fprintf(stderr, "fuzz_yaml: %s\n", st == SW_OK ? "a configuration" : ctx.msg);
  if (st != SW_OK) {
    FUZZ_ASSERT(cfg == NULL, "a configuration with status %d", (int)st);
    FUZZ_ASSERT(st == SW_ECONFIG || st == SW_ENOMEM, "status %d (%s)", (int)st, ctx.msg);
    FUZZ_ASSERT(strncmp(ctx.msg, LABEL, strlen(LABEL)) == 0, "message does not name the file: %s", ctx.msg);
    return 0;
  }
  size_t len1 = 0, len2 = 0;
  char *text1 = written(cfg, &len1);
  sw_config_destroy(cfg);
  if (!text1) return 0;
  sw_config_t *back = NULL;
  st = sw_config_load_string(&ctx, text1, len1, LABEL, &back);
  FUZZ_ASSERT(st == SW_OK, "what config show wrote does not load again: %s\n--- written:\n%s", ctx.msg,
              text1);
  char *text2 = written(back, &len2);
  sw_config_destroy(back);
  if (text2)
    FUZZ_ASSERT(len1 == len2 && memcmp(text1, text2, len1) == 0,
                "written, loaded and written again differs\n--- first:\n%s\n--- second:\n%s", text1, text2);
  free(text1);
  free(text2);
  return 0;
}
