#include "render/HeadlessDisplay.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

using twh::render::HeadlessDisplay;

namespace {

/// Sets or unsets DISPLAY for one test and puts the old value back.
struct DisplayVariable {
  std::optional<std::string> saved;
  explicit DisplayVariable(const char* value) {
    if (const char* old = std::getenv("DISPLAY")) saved = old;
    value ? ::setenv("DISPLAY", value, 1) : ::unsetenv("DISPLAY");
  }
  ~DisplayVariable() { saved ? ::setenv("DISPLAY", saved->c_str(), 1) : ::unsetenv("DISPLAY"); }
};

} // namespace

TEST_CASE("with DISPLAY set no server is started") {
  DisplayVariable display(":4242");
  auto headless = HeadlessDisplay::ensure();
  REQUIRE(headless.ok());
  CHECK_FALSE(headless.value()->startedServer());
  CHECK(std::string(std::getenv("DISPLAY")) == ":4242");
}

TEST_CASE("without DISPLAY an Xvfb is started and stopped") {
  DisplayVariable display(nullptr);
  int number = -1;
  {
    auto headless = HeadlessDisplay::ensure();
    REQUIRE(headless.ok());
    REQUIRE(headless.value()->startedServer());
    number = headless.value()->displayNumber();
    CHECK(std::string(std::getenv("DISPLAY")).substr(1) == std::to_string(number));
    CHECK(std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(number)));
  }
  CHECK(std::getenv("DISPLAY") == nullptr);
  CHECK_FALSE(std::filesystem::exists("/tmp/.X" + std::to_string(number) + "-lock"));
}

TEST_CASE("without Xvfb on the PATH the error says what to install") {
  DisplayVariable display(nullptr);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  auto headless = HeadlessDisplay::ensure();
  ::setenv("PATH", path.c_str(), 1);
  REQUIRE_FALSE(headless.ok());
  CHECK(headless.error().message.find("xvfb") != std::string::npos);
}
