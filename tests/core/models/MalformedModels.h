#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

// The malformed model corpus (tests/data/malformed/model): each .twhm beside a .expected file
// holding the error text after the file's name.

namespace twh::test {

/// Calls check(file, expected full error text) for every corpus file; returns how many.
template <class Check> int forEachMalformedModel(Check check) {
  const std::filesystem::path dir = std::filesystem::path(TWH_TEST_DATA) / "malformed" / "model";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".twhm") continue;
    INFO(entry.path().filename().string());
    std::ifstream in(std::filesystem::path(entry.path()).replace_extension(".expected"));
    std::string expected;
    REQUIRE(std::getline(in, expected));
    check(entry.path(), entry.path().string() + expected);
    ++checked;
  }
  return checked;
}

} // namespace twh::test
