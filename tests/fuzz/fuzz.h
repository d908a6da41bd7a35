/* What every fuzz harness of tests/fuzz/ shares: the libFuzzer entry point (built with
 * -fsanitize=fuzzer under SW_FUZZ, or linked with replay.c in the ordinary builds) and
 * the check that stops a run when the code under test broke a promise of its header. */
#ifndef SW_FUZZ_H
#define SW_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* Optional one-time set-up; replay.c calls it too when the harness defines it. */
int LLVMFuzzerInitialize(int *argc, char ***argv);

/* A broken contract is a finding like a crash: say which and abort, so that libFuzzer
 * saves the input and the replay test fails. */
#define FUZZ_ASSERT(cond, ...)                                                                               \
  do {                                                                                                       \
    if (!(cond)) {                                                                                           \
      fprintf(stderr, "%s:%d: contract broken: %s: ", __FILE__, __LINE__, #cond);                            \
      fprintf(stderr, __VA_ARGS__);                                                                          \
      fputc('\n', stderr);                                                                                   \
      abort();                                                                                               \
    }                                                                                                        \
  } while (0)

/* With SW_FUZZ_VERBOSE set, harnesses print what the code under test answered (why an
 * input was refused), to see what a corpus reaches. */
static inline int fuzz_verbose(void) {
  static int v = -1;
  if (v < 0) v = getenv("SW_FUZZ_VERBOSE") != NULL;
  return v;
}

/* For harnesses whose reader takes a path: the input is written to a file in a
 * private temporary folder (made once by fuzz_input_init, removed at exit), and read
 * from there, as ingest would read it. */
static inline char *fuzz_input_path(void) {
  static char path[512];
  return path;
}

static inline void fuzz_input_remove(void) {
  char *path = fuzz_input_path();
  unlink(path);
  char *slash = strrchr(path, '/');
  if (slash) {
    *slash = '\0';
    rmdir(path);
  }
}

/* The folder $TMPDIR/sw-fuzz-TAG-XXXXXX (or under /tmp) and the input's name in it. */
static inline void fuzz_input_init(const char *tag, const char *name) {
  const char *tmp = getenv("TMPDIR");
  char dir[400];
  snprintf(dir, sizeof dir, "%s/sw-fuzz-%s-XXXXXX", tmp && tmp[0] ? tmp : "/tmp", tag);
  if (!mkdtemp(dir)) {
    fprintf(stderr, "fuzz_%s: mkdtemp: ", tag);
    perror(NULL);
    exit(1);
  }
  snprintf(fuzz_input_path(), 512, "%s/%s", dir, name);
  atexit(fuzz_input_remove);
}

/* The input's bytes into the file (exits if they cannot be written). */
static inline void fuzz_input_write(const char *tag, const uint8_t *data, size_t size) {
  FILE *f = fopen(fuzz_input_path(), "wb");
  if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0) {
    fprintf(stderr, "fuzz_%s: writing the input file: ", tag);
    perror(NULL);
    exit(1);
  }
}

#endif
