/* LD_PRELOAD shim for the sanitizer test run (scripts/sanitize.sh): CasADi dlopen()s its
 * plugins and compiled libraries with RTLD_DEEPBIND, which the ASan runtime refuses
 * (github.com/google/sanitizers/issues/611). This dlopen drops the flag and passes the call on
 * (to ASan's interceptor in an instrumented process, to libc's elsewhere). */
#define _GNU_SOURCE
#include <dlfcn.h>

void* dlopen(const char* file, int flags) {
  static void* (*next)(const char*, int);
  if (!next) next = (void* (*)(const char*, int))dlsym(RTLD_NEXT, "dlopen");
  return next(file, flags & ~RTLD_DEEPBIND);
}
