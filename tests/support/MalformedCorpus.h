#pragma once

#include <filesystem>
#include <functional>
#include <string>

// The malformed corpora, tests/data/malformed/<folder>/: each bad input beside a .expected
// file of the same name whose one line is the error text that follows the input's path.

namespace twh::test {

/// What a reader made of a file: "(accepted)" when it succeeded, else its error's text.
template <class Result> std::string errorText(const Result& result) {
  return result ? std::string("(accepted)") : result.error().text();
}

/// Runs `read` on every file of tests/data/malformed/<folder>/ whose name ends with
/// `extension` and checks (CHECK, one per file) that it returns exactly "<file path><its
/// .expected line>"; such a file without a .expected fails the test. An empty `extension`
/// takes every file that has a .expected beside it. Returns how many files it checked.
int checkMalformedCorpus(const std::string& folder, const std::string& extension,
                         const std::function<std::string(const std::filesystem::path&)>& read);

} // namespace twh::test
