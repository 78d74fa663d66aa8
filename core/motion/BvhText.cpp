#include "core/motion/BvhText.h"

#include <cctype>

namespace twh::bvh {

namespace {

/// Length of the valid UTF-8 sequence at s[i], or 0.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c < 0x80         ? 1
                        : (c >> 5) == 6  ? 2
                        : (c >> 4) == 14 ? 3
                        : (c >> 3) == 30 ? 4
                                         : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return 0;
  return n;
}

} // namespace

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string quoted(std::string_view token) {
  if (token.empty()) return "the end of the file";
  std::string shown;
  std::size_t i = 0;
  for (; i < token.size() && shown.size() < 40;) {
    const std::size_t n = utf8Length(token, i);
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7f))) {
      shown += '?';
      ++i;
    } else {
      shown.append(token.substr(i, n));
      i += n;
    }
  }
  return "'" + shown + (i < token.size() ? "...'" : "'");
}

std::string_view tokenAt(const char* p, const char* end) {
  const char* stop = p;
  while (stop < end && !isBlank(*stop) && *stop != '\n')
    ++stop;
  return {p, std::size_t(stop - p)};
}

} // namespace twh::bvh
