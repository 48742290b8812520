// The invariant check of fuzz targets: a violated invariant prints what and where and aborts,
// which libFuzzer (and the replay runner) report as a crash with the offending input.
#pragma once

#include <cstdio>
#include <cstdlib>

#define HANDPICK_FUZZ_CHECK(condition, what)                                                      \
  do {                                                                                            \
    if (!(condition)) {                                                                           \
      std::fprintf(stderr, "%s:%d: fuzz invariant violated: %s (%s)\n", __FILE__, __LINE__, what, \
                   #condition);                                                                   \
      std::abort();                                                                               \
    }                                                                                             \
  } while (false)
