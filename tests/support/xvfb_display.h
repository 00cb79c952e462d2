#pragma once
// A display for tests that open GL windows. When DISPLAY is unset (CI, a
// headless machine) the first call starts a private Xvfb with -displayfd, so
// the server itself picks a free display number: parallel test processes
// (ctest -j) never race for one, unlike `xvfb-run -a`. The server is stopped
// when the test process exits. Mesa's llvmpipe renders in it.

#include <gtest/gtest.h>

#include <string>

namespace freecut::test {

struct DisplayStatus {
    bool ok = false;
    std::string display;  ///< e.g. ":99", the value DISPLAY now has
    std::string message;  ///< why there is no display when !ok
};

/// Makes sure DISPLAY names a usable X server (starting Xvfb once per process when needed).
const DisplayStatus& ensureDisplay();

/// CI=true in the environment: missing prerequisites fail instead of skipping.
bool runningInCi();

}  // namespace freecut::test

/// Skips the test (fails under CI=true) with `message` when `condition` holds.
#define FREECUT_SKIP_OR_FAIL_IF(condition, message)                               \
    do {                                                                          \
        if (condition) {                                                          \
            if (::freecut::test::runningInCi()) FAIL() << "CI=true: " << message; \
            GTEST_SKIP() << message;                                              \
        }                                                                         \
    } while (false)

/// A display is required: skip (fail under CI=true) with the reason when there is none.
#define FREECUT_REQUIRE_DISPLAY()                                 \
    FREECUT_SKIP_OR_FAIL_IF(!::freecut::test::ensureDisplay().ok, \
                            "no X display for GL tests: " << ::freecut::test::ensureDisplay().message)
