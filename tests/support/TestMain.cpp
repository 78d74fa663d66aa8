// Catch2's main for every test executable, mapping skipped cases to kSkipExitCode.
#define CATCH_CONFIG_RUNNER
#include "tests/support/Skip.h"

#include <catch2/catch.hpp>
#include <cstdio>

namespace {
int skipped = 0;
}

namespace twh::test {

void markSkipped(const std::string& reason) {
  ++skipped;
  const auto& name = Catch::getResultCapture().getCurrentTestName();
  std::fprintf(stderr, "SKIPPED: %s: %s\n", name.c_str(), reason.c_str());
  SUCCEED("skipped: " << reason);
}

int skippedCount() {
  return skipped;
}

} // namespace twh::test

int main(int argc, char* argv[]) {
  const int failed = Catch::Session().run(argc, argv);
  // Catch2 exits with the number of failed assertions: never let a failure read as a skip.
  if (failed != 0) return failed == twh::test::kSkipExitCode ? failed + 1 : failed;
  return skipped > 0 ? twh::test::kSkipExitCode : 0;
}
