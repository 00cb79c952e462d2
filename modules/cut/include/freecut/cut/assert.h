#pragma once
// Tier one of freecut's errors: programmer errors (broken preconditions).
// On when FREECUT_ENABLE_ASSERTS is defined (the default build and tests);
// bad *input* never reaches an assert, it gets a status instead.

#include <cstdio>
#include <cstdlib>

#if defined(FREECUT_ENABLE_ASSERTS)
#define FREECUT_ASSERT(condition, message)                                                  \
    do {                                                                                    \
        if (!(condition)) {                                                                 \
            std::fprintf(stderr, "%s:%d: freecut assertion failed: %s (%s)\n", __FILE__,    \
                         __LINE__, #condition, message);                                    \
            std::abort();                                                                   \
        }                                                                                   \
    } while (false)
#else
#define FREECUT_ASSERT(condition, message) ((void)0)
#endif
