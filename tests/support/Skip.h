#pragma once

#include <string>

// Skipping a test case that cannot run on this machine (no audio server, a permission the
// user overrides, a tool or data that is not installed). Catch2 2.13 has no SKIP(), so the
// test main (tests/support/TestMain.cpp) turns a skip into exit code kSkipExitCode, which
// CTest reports as "Skipped" (SKIP_RETURN_CODE, set by twh_add_test in tests/CMakeLists.txt).

namespace twh::test {

/// The exit code of a test executable that ran no failing case and skipped at least one.
inline constexpr int kSkipExitCode = 77;

/// Records that the running test case is skipped, and why (printed on stderr).
void markSkipped(const std::string& reason);

/// How many test cases of this process called markSkipped.
int skippedCount();

} // namespace twh::test

/// Skips the rest of the test case: what it checked so far stands; the case ends here and the
/// process exits with kSkipExitCode unless another case failed. Only in a TEST_CASE's body.
#define TWH_SKIP(reason)                                                                           \
  do {                                                                                             \
    ::twh::test::markSkipped(reason);                                                              \
    return;                                                                                        \
  } while (false)
