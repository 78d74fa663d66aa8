#pragma once

#include <filesystem>
#include <string>

namespace twh::test {

/// Every byte of `file`, unchanged; empty when it cannot be opened.
std::string readText(const std::filesystem::path& file);

} // namespace twh::test
