/* What every fuzz harness of tests/fuzz/ shares: the libFuzzer entry point (built with
 * -fsanitize=fuzzer under SW_FUZZ, or linked with replay.c in the ordinary builds) and
 * the check that stops a run when the code under test broke a promise of its header. */
#ifndef SW_FUZZ_H
#define SW_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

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

#endif
