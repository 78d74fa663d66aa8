#include "core/annotations/TextFile.h"

#include "core/io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace twh {

Result<std::string> readTextFile(const std::filesystem::path& file, std::size_t maxBytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status))
    return Error{file.string(), 0, "cannot open: no such file"};
  if (!std::filesystem::is_regular_file(status))
    return Error{file.string(), 0, "not a regular file"};
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return Error{file.string(), 0, "cannot read its size: " + ec.message()};
  if (size > maxBytes)
    return Error{file.string(), 0,
                 "file of " + std::to_string(size) + " bytes is larger than the limit of " +
                     std::to_string(maxBytes) + " bytes"};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string(), 0, std::string("cannot open: ") + std::strerror(errno)};
  std::string text(size, '\0');
  in.read(text.data(), std::streamsize(size));
  if (std::size_t(in.gcount()) != size) return Error{file.string(), 0, "read error"};
  return text;
}

Result<Done> writeTextFileAtomically(const std::filesystem::path& file, const std::string& text) {
  auto out = AtomicFile::create(file);
  if (!out) return out.error();
  out->write(text);
  return out->commit();
}

std::string fixedSeconds(std::int64_t ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%lld.%03lld", static_cast<long long>(ms / 1000),
                static_cast<long long>(ms % 1000));
  return text;
}

std::string doubleQuoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    out += c;
    if (c == '"') out += '"';
  }
  return out + "\"";
}

} // namespace twh
