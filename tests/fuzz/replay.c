/* Replays inputs through a fuzz harness without libFuzzer: every file named on the
 * command line, or found (in name order, not recursing) in a folder named there, is
 * fed once to LLVMFuzzerTestOneInput. Built with the ordinary compiler into every
 * build, so ctest runs the seed corpus and each saved crasher as regression tests --
 * under ASan and UBSan in the sanitizer build. A harness that finds a broken contract
 * aborts; the run ends with "N passed, N failed". */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz.h"

static int passed, failed;

static void replay_file(const char *path) {
  FILE *f = fopen(path, "rb");
  struct stat sb;
  if (!f || fstat(fileno(f), &sb) != 0) {
    fprintf(stderr, "replay: %s: cannot open\n", path);
    if (f) fclose(f);
    failed++;
    return;
  }
  size_t n = (size_t)sb.st_size;
  /* a buffer of exactly the input's size, as libFuzzer gives it: reading past the
   * end is caught by ASan */
  uint8_t *buf = malloc(n ? n : 1);
  if (!buf || fread(buf, 1, n, f) != n) {
    fprintf(stderr, "replay: %s: cannot read\n", path);
    free(buf);
    fclose(f);
    failed++;
    return;
  }
  fclose(f);
  fprintf(stderr, "replay: %s (%zu bytes)\n", path, n);
  LLVMFuzzerTestOneInput(buf, n);
  free(buf);
  passed++;
}

static int cmp_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static void replay_dir(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) {
    fprintf(stderr, "replay: %s: cannot open the folder\n", dir);
    failed++;
    return;
  }
  char **names = NULL;
  size_t n = 0, cap = 0;
  for (struct dirent *e; (e = readdir(d));) {
    if (e->d_name[0] == '.') continue; /* ".", "..", hidden files */
    if (n == cap) {
      cap = cap ? 2 * cap : 64;
      char **p = realloc(names, cap * sizeof *p);
      if (!p) abort();
      names = p;
    }
    if (!(names[n++] = strdup(e->d_name))) abort();
  }
  closedir(d);
  qsort(names, n, sizeof *names, cmp_name);
  for (size_t i = 0; i < n; i++) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    struct stat sb;
    if (stat(path, &sb) == 0 && S_ISREG(sb.st_mode)) replay_file(path);
    free(names[i]);
  }
  free(names);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s FILE|FOLDER...\n", argv[0]);
    return 64;
  }
  LLVMFuzzerInitialize(&argc, &argv);
  for (int i = 1; i < argc; i++) {
    struct stat sb;
    if (stat(argv[i], &sb) == 0 && S_ISDIR(sb.st_mode))
      replay_dir(argv[i]);
    else
      replay_file(argv[i]);
  }
  if (passed + failed == 0) {
    fprintf(stderr, "replay: no input found, expected a corpus\n");
    failed++;
  }
  printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
