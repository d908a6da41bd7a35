/* Files written atomically: a temporary name in the same folder, renamed into place. */
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sw_core.h"

sw_status_t sw_file_tmp_open(sw_ctx_t *ctx, const char *path, sw_file_tmp_t *t) {
  memset(t, 0, sizeof *t);
  if (!path || !*path) return sw_fail(ctx, SW_ECANTCREAT, "empty output path");
  if (strlen(path) + 32 >= sizeof t->path)
    return sw_fail(ctx, SW_ECANTCREAT, "%.64s...: path too long", path);
  snprintf(t->path, sizeof t->path, "%s", path);
  /* a dot file in the same folder: rename is atomic there and folder scans skip it */
  const char *slash = strrchr(path, '/');
  size_t dir = slash ? (size_t)(slash - path) + 1 : 0;
  snprintf(t->tmp, sizeof t->tmp, "%.*s.%s.tmp%ld", (int)dir, path, path + dir, (long)getpid());
  t->f = fopen(t->tmp, "wb");
  if (!t->f) {
    int e = errno;
    t->tmp[0] = '\0';
    return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create: %s", path, strerror(e));
  }
  return SW_OK;
}

sw_status_t sw_file_tmp_commit(sw_ctx_t *ctx, sw_file_tmp_t *t) {
  if (!t->f) return sw_fail(ctx, SW_EIO, "%s: not open", t->path);
  int bad = ferror(t->f);
  int e = bad ? EIO : 0;
  if (fflush(t->f) != 0) bad = 1, e = errno;
  if (!bad && fsync(fileno(t->f)) != 0 && errno != EINVAL) bad = 1, e = errno;
  if (fclose(t->f) != 0 && !bad) bad = 1, e = errno;
  t->f = NULL;
  if (bad) {
    remove(t->tmp);
    t->tmp[0] = '\0';
    return sw_fail(ctx, SW_EIO, "%s: write failed: %s", t->path, strerror(e));
  }
  if (rename(t->tmp, t->path) != 0) {
    e = errno;
    remove(t->tmp);
    t->tmp[0] = '\0';
    return sw_fail(ctx, SW_EIO, "%s: cannot rename into place: %s", t->path, strerror(e));
  }
  t->tmp[0] = '\0';
  return SW_OK;
}

void sw_file_tmp_abort(sw_file_tmp_t *t) {
  if (t->f) fclose(t->f);
  t->f = NULL;
  if (t->tmp[0]) remove(t->tmp);
  t->tmp[0] = '\0';
}

sw_status_t sw_mkdir_p(sw_ctx_t *ctx, const char *path) {
  char buf[4096];
  if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
    return sw_fail(ctx, SW_ECANTCREAT, "%.80s...: path too long", path);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
      return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create the folder: %s", buf, strerror(errno));
    *p = '/';
  }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST)
    return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create the folder: %s", buf, strerror(errno));
  struct stat sb;
  if (stat(buf, &sb) != 0 || !S_ISDIR(sb.st_mode))
    return sw_fail(ctx, SW_ECANTCREAT, "%s: exists and is not a folder", buf);
  return SW_OK;
}
