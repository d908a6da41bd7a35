/* Files written atomically: a temporary name in the same folder, renamed into place. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "sw_core.h"

sw_status_t sw_file_tmp_open(sw_ctx_t *ctx, const char *path, sw_file_tmp_t *t) {
  memset(t, 0, sizeof *t);
  if (!path || !*path) return sw_fail(ctx, SW_ECANTCREAT, "empty output path");
  if (strlen(path) + 32 >= sizeof t->path)
    return sw_fail(ctx, SW_ECANTCREAT, "%.64s...: path too long", path);
  snprintf(t->path, sizeof t->path, "%s", path);
  struct stat sb;
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
    return sw_fail(ctx, SW_ECANTCREAT, "%s: is a folder", path);
  if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode)) {
    /* a device or a pipe (/dev/null, /dev/stdout, a FIFO): written in place, never
     * replaced by a renamed file */
    t->f = fopen(path, "wb");
    if (!t->f) return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot open: %s", path, strerror(errno));
    t->direct = true;
    return SW_OK;
  }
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

/* Removes what a writer of the same file killed before its rename left: ".NAME.tmpPID"
 * beside path, of a process that no longer runs (not this one's; a live one's is its
 * own to commit). A run killed at any point leaves nothing behind once the file is
 * written again. */
static void remove_stale_tmps(const char *path) {
  const char *slash = strrchr(path, '/');
  size_t dl = slash ? (size_t)(slash - path) : 0;
  const char *name = slash ? slash + 1 : path;
  char dir[4096], prefix[512], stale[4600];
  if (dl >= sizeof dir || snprintf(prefix, sizeof prefix, ".%s.tmp", name) >= (int)sizeof prefix) return;
  if (!slash)
    snprintf(dir, sizeof dir, ".");
  else if (dl == 0)
    snprintf(dir, sizeof dir, "/");
  else
    snprintf(dir, sizeof dir, "%.*s", (int)dl, path);
  DIR *d = opendir(dir);
  if (!d) return;
  size_t pl = strlen(prefix);
  struct dirent *e;
  while ((e = readdir(d))) {
    if (strncmp(e->d_name, prefix, pl) != 0 || !e->d_name[pl]) continue;
    char *end;
    long pid = strtol(e->d_name + pl, &end, 10);
    if (*end || pid <= 0 || pid == (long)getpid()) continue;
    if (kill((pid_t)pid, 0) == 0 || errno != ESRCH) continue;
    if (snprintf(stale, sizeof stale, "%s/%s", dir, e->d_name) < (int)sizeof stale) unlink(stale);
  }
  closedir(d);
}

sw_status_t sw_file_tmp_commit(sw_ctx_t *ctx, sw_file_tmp_t *t) {
  if (!t->f) return sw_fail(ctx, SW_EIO, "%s: not open", t->path);
  int bad = ferror(t->f) || t->err;
  int e = bad ? (t->err ? t->err : EIO) : 0;
  if (bad && !t->err) {
    /* a write failed earlier and its errno is gone: name the usual cause */
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", t->path);
    char *slash = strrchr(dir, '/');
    if (slash)
      *slash = '\0';
    else
      snprintf(dir, sizeof dir, ".");
    struct statvfs v;
    if (statvfs(dir, &v) == 0 && (unsigned long long)v.f_bavail * v.f_frsize < (1ull << 20)) e = ENOSPC;
  }
  if (fflush(t->f) != 0) bad = 1, e = errno;
  if (!bad && !t->direct && !t->no_sync && fsync(fileno(t->f)) != 0 && errno != EINVAL) bad = 1, e = errno;
  if (fclose(t->f) != 0 && !bad) bad = 1, e = errno;
  t->f = NULL;
  if (t->direct) {
    if (bad) return sw_fail(ctx, SW_EIO, "%s: write failed: %s", t->path, strerror(e));
    return SW_OK;
  }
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
  remove_stale_tmps(t->path);
  return SW_OK;
}

bool sw_file_tmp_write(sw_file_tmp_t *t, const void *data, size_t n) {
  errno = 0;
  if (fwrite(data, 1, n, t->f) == n) return true;
  if (!t->err) t->err = errno ? errno : EIO;
  return false;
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

sw_status_t sw_lock_take(sw_ctx_t *ctx, const char *path, const char *what, sw_lock_t *l) {
  l->fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (l->fd < 0)
    return sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create the lock file: %s", path, strerror(errno));
  if (flock(l->fd, LOCK_EX | LOCK_NB) != 0) {
    int e = errno;
    char buf[32] = "";
    ssize_t n = pread(l->fd, buf, sizeof buf - 1, 0);
    buf[n > 0 ? n : 0] = '\0';
    long pid = strtol(buf, NULL, 10);
    close(l->fd);
    l->fd = -1;
    if (e != EWOULDBLOCK) return sw_fail(ctx, SW_EIO, "%s: cannot lock: %s", path, strerror(e));
    if (pid > 0)
      return sw_fail(ctx, SW_EBUSY,
                     "%s: another strainwatch process (pid %ld) is at work on it; this one stops, "
                     "try again when that one has finished",
                     what, pid);
    return sw_fail(ctx, SW_EBUSY,
                   "%s: another strainwatch process is at work on it; this one stops, try again "
                   "when that one has finished",
                   what);
  }
  char buf[32];
  int n = snprintf(buf, sizeof buf, "%ld\n", (long)getpid());
  if (ftruncate(l->fd, 0) != 0 || pwrite(l->fd, buf, (size_t)n, 0) != n) {
    /* the lock holds without the pid; only the message loses it */
  }
  return SW_OK;
}

void sw_lock_release(sw_lock_t *l) {
  if (l->fd >= 0) close(l->fd); /* closing releases the flock */
  l->fd = -1;
}

void sw_remove_tree(const char *path) {
  struct stat st;
  if (lstat(path, &st) != 0) return;
  if (!S_ISDIR(st.st_mode)) {
    remove(path);
    return;
  }
  DIR *d = opendir(path);
  if (d) {
    struct dirent *e;
    size_t n = strlen(path) + 258;
    char *p = malloc(n);
    while (p && (e = readdir(d)))
      if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
        snprintf(p, n, "%s/%s", path, e->d_name);
        sw_remove_tree(p);
      }
    free(p);
    closedir(d);
  }
  rmdir(path);
}
