#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

// Lexical pieces shared by the BVH hierarchy and motion parsers (internal to core/motion).

namespace twh::bvh {

/// Space, tab, carriage return, vertical tab or form feed (not the newline, which counts lines).
inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// ASCII case-insensitive equality: BVH keywords are accepted in any case.
bool equalsIgnoringCase(std::string_view a, std::string_view b);

/// A token as shown in messages: at most 40 bytes, control bytes and invalid UTF-8 as '?'.
std::string quoted(std::string_view token);

/// Clinger's fast path for plain decimals ("-12.345678"): with at most 15 digits and 22
/// decimals the mantissa and the power of ten are exact doubles, so one IEEE division is
/// correctly rounded and gives the same double as from_chars, at a fraction of the cost.
/// Returns nullptr for anything else (exponents, nan, more digits), which takes the slow path.
inline const char* parsePlainDecimal(const char* p, const char* end, double& value) {
  static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p < end && *p == '-';
  if (p < end && (*p == '-' || *p == '+')) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, decimals = 0;
  for (; p < end && unsigned(*p - '0') < 10; ++p, ++digits)
    mantissa = mantissa * 10 + unsigned(*p - '0');
  if (p < end && *p == '.')
    for (++p; p < end && unsigned(*p - '0') < 10; ++p, ++digits, ++decimals)
      mantissa = mantissa * 10 + unsigned(*p - '0');
  if (digits == 0 || digits > 15 || decimals > 22) return nullptr;
  if (p < end && (*p == 'e' || *p == 'E')) return nullptr;
  value = double(mantissa) / kPowersOfTen[decimals];
  if (negative) value = -value;
  return p;
}

/// Parses one number at p (an optional '+' allowed) that must end at white space or the
/// line's end; returns the end or nullptr. Out-of-range values become HUGE_VAL, so that the
/// caller refuses them as not finite. Inline: the motion row loop is its hot caller.
inline const char* parseNumber(const char* p, const char* end, double& value) {
  const char* stop = parsePlainDecimal(p, end, value);
  if (!stop) {
    if (p < end && *p == '+') ++p;
    auto [ptr, ec] = std::from_chars(p, end, value);
    if (ec == std::errc::result_out_of_range)
      value = HUGE_VAL; // refused as not finite
    else if (ec != std::errc())
      return nullptr;
    stop = ptr;
  }
  if (stop < end && !isBlank(*stop) && *stop != '\n') return nullptr;
  return stop;
}

/// True when [p, end) holds only blanks (called once a motion row: inline).
inline bool blankLine(const char* p, const char* end) {
  for (; p < end; ++p)
    if (!isBlank(*p)) return false;
  return true;
}

/// The token starting at p: up to the next blank or newline.
std::string_view tokenAt(const char* p, const char* end);

} // namespace twh::bvh
