/* LD_PRELOAD shim for the disk-full test: write() to any descriptor but stdout/stderr fails with
 * ENOSPC once NAUT_SHIM_BYTES bytes have been written in all (a disk that fills up mid-run). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <unistd.h>

static long long written = 0;

ssize_t write(int fd, const void* buf, size_t count) {
  static ssize_t (*real)(int, const void*, size_t) = 0;
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  if (fd > 2) {
    const char* limit = getenv("NAUT_SHIM_BYTES");
    if (limit && written + (long long)count > atoll(limit)) {
      errno = ENOSPC;
      return -1;
    }
    written += (long long)count;
  }
  return real(fd, buf, count);
}
