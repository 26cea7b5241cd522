/* A testing aid (LD_PRELOAD): a full disk without mounting one. Writes to regular files below
 * the folder FREECOOL_FAIL_WRITES_UNDER fail with ENOSPC once FREECOOL_FAIL_WRITES_AFTER_BYTES
 * bytes have been written to such files (write, pwrite, pwrite64, writev). If
 * FREECOOL_FAIL_WRITES_MATCHING is set, only files whose path contains it count and fail (a
 * disk too full for a checkpoint but not for the samples). Other files (MPI's shared memory,
 * the terminal) are untouched. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long long written_so_far = 0;

/* The bytes of this write that may still go through (count, or fewer; -1: fail now). */
static long long allowed(int fd, size_t count) {
  const char* limit_text = getenv("FREECOOL_FAIL_WRITES_AFTER_BYTES");
  const char* under = getenv("FREECOOL_FAIL_WRITES_UNDER");
  if (!limit_text || !under) return (long long)count;
  struct stat status;
  if (fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) return (long long)count;
  char link[64], target[PATH_MAX];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t length = readlink(link, target, sizeof target - 1);
  if (length <= 0) return (long long)count;
  target[length] = '\0';
  if (strncmp(target, under, strlen(under)) != 0) return (long long)count;
  const char* matching = getenv("FREECOOL_FAIL_WRITES_MATCHING");
  if (matching && !strstr(target, matching)) return (long long)count;
  const long long room = atoll(limit_text) - written_so_far;
  if (room <= 0) return -1;
  return (long long)count < room ? (long long)count : room;
}

static ssize_t account(ssize_t result) {
  if (result > 0) written_so_far += result;
  return result;
}

ssize_t write(int fd, const void* buffer, size_t count) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  const long long n = allowed(fd, count);
  if (n < 0) { errno = ENOSPC; return -1; }
  return account(real(fd, buffer, (size_t)n));
}

ssize_t pwrite(int fd, const void* buffer, size_t count, off_t offset) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  const long long n = allowed(fd, count);
  if (n < 0) { errno = ENOSPC; return -1; }
  return account(real(fd, buffer, (size_t)n, offset));
}

ssize_t pwrite64(int fd, const void* buffer, size_t count, off_t offset) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite64");
  const long long n = allowed(fd, count);
  if (n < 0) { errno = ENOSPC; return -1; }
  return account(real(fd, buffer, (size_t)n, offset));
}

ssize_t writev(int fd, const struct iovec* parts, int count) {
  static ssize_t (*real)(int, const struct iovec*, int);
  if (!real) real = (ssize_t(*)(int, const struct iovec*, int))dlsym(RTLD_NEXT, "writev");
  size_t total = 0;
  for (int i = 0; i < count; ++i) total += parts[i].iov_len;
  const long long n = allowed(fd, total);
  if (n < 0) { errno = ENOSPC; return -1; }
  if ((size_t)n < total) { errno = ENOSPC; return -1; }
  return account(real(fd, parts, count));
}
