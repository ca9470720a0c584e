#pragma once
// Programmer-error checks. An expected failure (a bad file, a missing joint in user data)
// is reported through core::Report instead; SKIN_ASSERT is for broken invariants only, and
// it stays on in release builds because every use is off the hot paths.

#include <cstdio>
#include <cstdlib>

#define SKIN_ASSERT(cond, message)                                                                \
    do {                                                                                          \
        if (!(cond)) {                                                                            \
            std::fprintf(stderr, "%s:%d: assertion '%s' failed: %s\n", __FILE__, __LINE__, #cond, \
                         message);                                                                \
            std::abort();                                                                         \
        }                                                                                         \
    } while (false)
