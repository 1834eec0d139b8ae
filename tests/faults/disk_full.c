// A full disk for one process, for the tests (LD_PRELOAD): writes to files whose path contains
// $NLGRAN_FULL_PATH fail with ENOSPC once $NLGRAN_FULL_AFTER bytes (default 0) have been written
// to that file; closing such a file after a failed write fails too, as on a real full disk.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

#define MAX_FD 4096
static long long written[MAX_FD];
static char tracked[MAX_FD], failed[MAX_FD];

static int matches(const char* path) {
  const char* pattern = getenv("NLGRAN_FULL_PATH");
  return path && pattern && *pattern && strstr(path, pattern) != NULL;
}
static long long limit(void) {
  const char* s = getenv("NLGRAN_FULL_AFTER");
  return s ? atoll(s) : 0;
}
static void track(int fd, const char* path) {
  if (fd >= 0 && fd < MAX_FD) {
    tracked[fd] = (char)matches(path);
    written[fd] = 0;
    failed[fd] = 0;
  }
}
// 1: the write of n bytes to fd must fail
static int refuse(int fd, size_t n) {
  if (fd < 0 || fd >= MAX_FD || !tracked[fd]) return 0;
  if (written[fd] + (long long)n > limit()) {
    failed[fd] = 1;
    errno = ENOSPC;
    return 1;
  }
  written[fd] += (long long)n;
  return 0;
}

#define REAL(name)                 \
  static __typeof__(&name) real_##name; \
  if (!real_##name) *(void**)(&real_##name) = dlsym(RTLD_NEXT, #name)

int open(const char* path, int flags, ...) {
  REAL(open);
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list ap;
    va_start(ap, flags);
    mode = (mode_t)va_arg(ap, int);
    va_end(ap);
  }
  int fd = real_open(path, flags, mode);
  track(fd, path);
  return fd;
}
int open64(const char* path, int flags, ...) {
  REAL(open64);
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list ap;
    va_start(ap, flags);
    mode = (mode_t)va_arg(ap, int);
    va_end(ap);
  }
  int fd = real_open64(path, flags, mode);
  track(fd, path);
  return fd;
}
int openat(int dir, const char* path, int flags, ...) {
  REAL(openat);
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list ap;
    va_start(ap, flags);
    mode = (mode_t)va_arg(ap, int);
    va_end(ap);
  }
  int fd = real_openat(dir, path, flags, mode);
  track(fd, path);
  return fd;
}
ssize_t write(int fd, const void* buf, size_t n) {
  REAL(write);
  if (refuse(fd, n)) return -1;
  return real_write(fd, buf, n);
}
ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  REAL(pwrite);
  if (refuse(fd, n)) return -1;
  return real_pwrite(fd, buf, n, off);
}
ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  REAL(pwrite64);
  if (refuse(fd, n)) return -1;
  return real_pwrite64(fd, buf, n, off);
}
ssize_t writev(int fd, const struct iovec* iov, int count) {
  REAL(writev);
  size_t n = 0;
  for (int i = 0; i < count; ++i) n += iov[i].iov_len;
  if (refuse(fd, n)) return -1;
  return real_writev(fd, iov, count);
}
int close(int fd) {
  REAL(close);
  const int bad = fd >= 0 && fd < MAX_FD && tracked[fd] && failed[fd];
  if (fd >= 0 && fd < MAX_FD) tracked[fd] = 0, failed[fd] = 0;
  const int rc = real_close(fd);
  if (bad) {
    errno = ENOSPC;
    return -1;
  }
  return rc;
}
