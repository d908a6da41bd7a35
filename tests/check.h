/* Minimal typed checks for strainwatch's test programs: each failed check prints
 * file, line, the expression and both values; the program ends with the line
 * "N passed, N failed" and exits non-zero if any failed or none ran. */
#ifndef SW_CHECK_H
#define SW_CHECK_H

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static int check_passed_, check_failed_;

#define CHECK(expr)                                                                                          \
  do {                                                                                                       \
    if (expr) {                                                                                              \
      check_passed_++;                                                                                       \
    } else {                                                                                                 \
      check_failed_++;                                                                                       \
      fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #expr);                               \
    }                                                                                                        \
  } while (0)

/* |got - want| <= relerr * |want| */
#define CHECK_REL(got, want, relerr)                                                                         \
  do {                                                                                                       \
    double g_ = (got), w_ = (want), r_ = (relerr);                                                           \
    if (isfinite(g_) && fabs(g_ - w_) <= r_ * fabs(w_)) {                                                    \
      check_passed_++;                                                                                       \
    } else {                                                                                                 \
      check_failed_++;                                                                                       \
      fprintf(stderr, "%s:%d: CHECK_REL(%s, %s, %g) failed: got %.17g, want %.17g (rel %.3g)\n", __FILE__,   \
              __LINE__, #got, #want, r_, g_, w_, fabs(g_ - w_) / fabs(w_));                                  \
    }                                                                                                        \
  } while (0)

/* |got - want| <= abserr */
#define CHECK_ABS(got, want, abserr)                                                                         \
  do {                                                                                                       \
    double g_ = (got), w_ = (want), a_ = (abserr);                                                           \
    if (isfinite(g_) && fabs(g_ - w_) <= a_) {                                                               \
      check_passed_++;                                                                                       \
    } else {                                                                                                 \
      check_failed_++;                                                                                       \
      fprintf(stderr, "%s:%d: CHECK_ABS(%s, %s, %g) failed: got %.17g, want %.17g (diff %.3g)\n", __FILE__,  \
              __LINE__, #got, #want, a_, g_, w_, fabs(g_ - w_));                                             \
    }                                                                                                        \
  } while (0)

#define CHECK_STR(got, want)                                                                                 \
  do {                                                                                                       \
    const char *g_ = (got), *w_ = (want);                                                                    \
    if (g_ && w_ && strcmp(g_, w_) == 0) {                                                                   \
      check_passed_++;                                                                                       \
    } else {                                                                                                 \
      check_failed_++;                                                                                       \
      fprintf(stderr, "%s:%d: CHECK_STR(%s, %s) failed: got \"%s\", want \"%s\"\n", __FILE__, __LINE__,      \
              #got, #want, g_ ? g_ : "(null)", w_ ? w_ : "(null)");                                          \
    }                                                                                                        \
  } while (0)

/* Substring check for messages. */
#define CHECK_CONTAINS(hay, needle)                                                                          \
  do {                                                                                                       \
    const char *h_ = (hay), *n_ = (needle);                                                                  \
    if (h_ && n_ && strstr(h_, n_)) {                                                                        \
      check_passed_++;                                                                                       \
    } else {                                                                                                 \
      check_failed_++;                                                                                       \
      fprintf(stderr, "%s:%d: CHECK_CONTAINS(%s, \"%s\") failed: in \"%s\"\n", __FILE__, __LINE__, #hay,     \
              n_ ? n_ : "(null)", h_ ? h_ : "(null)");                                                       \
    }                                                                                                        \
  } while (0)

/* A set-up step that must succeed: expr is a call returning a status (0 is success).
 * Otherwise a failed check naming the call and printing msg (the context's message, read
 * after the call), and the value is 0 so the caller can stop before using what the
 * call did not make: if (!CHECK_SETUP(sw_x_create(&ctx, ..., &x), ctx.msg)) goto done; */
#define CHECK_SETUP(expr, msg) check_setup_((expr) == 0, #expr, (msg), __FILE__, __LINE__)
static inline int check_setup_(int ok, const char *what, const char *msg, const char *file, int line) {
  if (ok) {
    check_passed_++;
    return 1;
  }
  check_failed_++;
  fprintf(stderr, "%s:%d: set-up %s failed: %s\n", file, line, what, msg ? msg : "(no message)");
  return 0;
}

/* The reduced mode of the slow test programs, selected by SW_VALGRIND=1 (set by
 * scripts/valgrind.sh, where memcheck runs them 50-150 times slower): the same code
 * paths and checks on a smaller problem (fewer passages, sensors, degrees or
 * samples). Each test says what it reduces; the normal run is the full problem. */
static inline int check_reduced(void) {
  const char *v = getenv("SW_VALGRIND");
  return v && v[0] == '1' && v[1] == 0;
}

/* The flat folder of a test's files removed when every check passed, else kept and
 * named for a look. */
static inline void check_remove_dir(const char *dir) {
  if (check_failed_) {
    fprintf(stderr, "files kept in %s\n", dir);
    return;
  }
  DIR *d = opendir(dir);
  char p[4200];
  for (struct dirent *e; d && (e = readdir(d));)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
      snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
      remove(p);
    }
  if (d) closedir(d);
  rmdir(dir);
}

/* In the reduced mode (memcheck, above): waits up to a minute until the program's own
 * thread is the only one left. Pango 1.50 sorts each font pattern's fallbacks in a
 * detached thread that holds a reference to the font map, and memcheck runs one thread
 * at a time, not fairly: a sorting thread can starve behind the main thread and still
 * be running when the program ends, and memcheck then finds that font map's caches
 * unreachable (test_template failed so in CI once, and here once in some 56 runs).
 * Sleeping lets it finish. The programs memcheck runs start no thread of their own
 * that outlives its work, and the reference BLAS starts none. */
static inline void check_threads_end(void) {
  if (!check_reduced()) return;
  for (int tries = 0; tries < 600; tries++) {
    DIR *d = opendir("/proc/self/task");
    if (!d) return;
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
      if (e->d_name[0] != '.') n++;
    closedir(d);
    if (n <= 1) return;
    nanosleep(&(struct timespec){0, 100000000}, NULL);
  }
}

/* Ends a test program: prints the counts and returns its exit status, non-zero when a
 * check failed or when no check ran at all (a program that tested nothing has not
 * passed). Under memcheck, threads of the libraries still running are waited for first. */
static inline int check_summary(void) {
  check_threads_end();
  printf("%d passed, %d failed\n", check_passed_, check_failed_);
  if (check_passed_ + check_failed_ == 0) {
    fprintf(stderr, "no check ran\n");
    return 1;
  }
  return check_failed_ ? 1 : 0;
}

#endif
