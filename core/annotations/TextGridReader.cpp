#include "core/annotations/TextFile.h"
#include "core/annotations/TextGridFormat.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

namespace twh {

namespace {

/// The text as UTF-8: UTF-16 with a byte-order mark converted, a UTF-8 mark dropped, text
/// that is not UTF-8 read as Latin-1 (Praat's other encodings).
std::string toUtf8(std::string_view bytes) {
  auto append = [](std::string& out, std::uint32_t code) {
    if (code < 0x80) {
      out += char(code);
    } else if (code < 0x800) {
      out += char(0xC0 | (code >> 6));
      out += char(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += char(0xE0 | (code >> 12));
      out += char(0x80 | ((code >> 6) & 0x3F));
      out += char(0x80 | (code & 0x3F));
    } else {
      out += char(0xF0 | (code >> 18));
      out += char(0x80 | ((code >> 12) & 0x3F));
      out += char(0x80 | ((code >> 6) & 0x3F));
      out += char(0x80 | (code & 0x3F));
    }
  };
  if (bytes.size() >= 2 && (bytes.substr(0, 2) == "\xFF\xFE" || bytes.substr(0, 2) == "\xFE\xFF")) {
    const bool little = bytes[0] == '\xFF';
    std::string out;
    auto unit = [&](std::size_t i) {
      const auto a = std::uint8_t(bytes[i]), b = std::uint8_t(bytes[i + 1]);
      return little ? std::uint32_t(a | (b << 8)) : std::uint32_t((a << 8) | b);
    };
    for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
      std::uint32_t code = unit(i);
      if (code >= 0xD800 && code < 0xDC00 && i + 3 < bytes.size()) {
        const std::uint32_t low = unit(i + 2);
        if (low >= 0xDC00 && low < 0xE000) {
          code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          i += 2;
        }
      }
      if (code >= 0xD800 && code < 0xE000) code = 0xFFFD;
      append(out, code);
    }
    return out;
  }
  if (bytes.starts_with("\xEF\xBB\xBF")) bytes.remove_prefix(3);
  if (isValidUtf8(bytes)) return std::string(bytes);
  std::string out;
  for (unsigned char c : bytes)
    append(out, c);
  return out;
}

/// One value of Praat's text serialisation: a number, a quoted string or a <flag>.
struct Token {
  enum Kind { Number, String, Flag, End } kind = End;
  std::string text;
  std::size_t line = 0;
};

/// Praat's free-form reading: labels ("xmin =", "intervals: size ="), index brackets and
/// '!' comments are skipped, so the long and the short format read alike.
class Tokenizer {
public:
  explicit Tokenizer(std::string_view text) : text_(text) {}

  Result<Token> next() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\n') {
        ++line_;
        ++at_;
      } else if (c == '!') {
        while (at_ < text_.size() && text_[at_] != '\n')
          ++at_;
      } else if (c == '[') {
        while (at_ < text_.size() && text_[at_] != ']' && text_[at_] != '\n')
          ++at_;
        ++at_;
      } else if (c == '"') {
        return quotedString();
      } else if (c == '<') {
        const auto close = text_.find('>', at_);
        if (close == std::string_view::npos ||
            text_.substr(at_, close - at_).find('\n') != std::string_view::npos)
          return Error{"", line_, "unterminated <flag>"};
        Token token{Token::Flag, std::string(text_.substr(at_ + 1, close - at_ - 1)), line_};
        at_ = close + 1;
        return token;
      } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
        const std::size_t start = at_;
        while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_])))
          ++at_;
        return Token{Token::Number, std::string(text_.substr(start, at_ - start)), line_};
      } else if (std::isalpha(static_cast<unsigned char>(c))) {
        while (at_ < text_.size() &&
               (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_'))
          ++at_;
      } else {
        ++at_;
      }
    }
    return Token{Token::End, {}, line_};
  }

  std::size_t remaining() const { return text_.size() - std::min(at_, text_.size()); }

private:
  Result<Token> quotedString() {
    const std::size_t startLine = line_;
    std::string value;
    for (++at_; at_ < text_.size(); ++at_) {
      const char c = text_[at_];
      if (c == '\n') ++line_;
      if (c != '"') {
        value += c;
        continue;
      }
      if (at_ + 1 < text_.size() && text_[at_ + 1] == '"') {
        value += '"';
        ++at_;
        continue;
      }
      ++at_;
      return Token{Token::String, std::move(value), startLine};
    }
    return Error{"", startLine, "a string opened here is never closed"};
  }

  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

class TextGridParser {
public:
  TextGridParser(std::string text, std::string file)
      : text_(std::move(text)), tokens_(text_), file_(std::move(file)) {}

  Result<AnnotationImport> run();

private:
  Error fail(std::size_t line, const std::string& message) const {
    return Error{file_, line, message};
  }

  Result<Token> expect(Token::Kind kind, const std::string& what) {
    auto token = tokens_.next();
    if (!token) return fail(token.error().line, token.error().message);
    if (token->kind == kind) return token;
    static const char* kKinds[] = {"a number", "a string", "a <flag>", "the end of the file"};
    std::string found = kKinds[token->kind];
    if (token->kind != Token::End) found += " '" + token->text + "'";
    return fail(token->line,
                "expected " + std::string(kKinds[kind]) + " for " + what + ", found " + found);
  }

  Result<double> number(const std::string& what) {
    auto token = expect(Token::Number, what);
    if (!token) return token.error();
    double value = 0;
    const auto& text = token->text;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
      return fail(token->line, "expected a number for " + what + ", found '" + text + "'");
    line_ = token->line;
    lastNumber_ = text;
    return value;
  }

  Result<std::int64_t> count(const std::string& what, std::size_t limit, std::size_t tokensEach) {
    auto value = number(what);
    if (!value) return value.error();
    if (*value < 0 || *value != std::floor(*value))
      return fail(line_, "expected a whole count for " + what + ", found " + lastNumber_);
    if (*value > double(limit))
      return fail(line_, what + " is " + lastNumber_ + ", more than the limit of " +
                             std::to_string(limit));
    // Each item needs at least `tokensEach` values of two bytes; refuse counts the file cannot
    // hold.
    if (*value * double(tokensEach) * 2 > double(tokens_.remaining()))
      return fail(line_, what + " claims " + lastNumber_ + ", but the rest of the file (" +
                             std::to_string(tokens_.remaining()) + " bytes) cannot hold that many");
    return std::int64_t(*value);
  }

  Result<std::int64_t> milliseconds(const std::string& what) {
    auto value = number(what);
    if (!value) return value.error();
    const double ms = std::round(*value * 1000.0);
    if (ms < 0 || ms > double(kMaxTimeMs))
      return fail(line_, "expected a time from 0 to " + std::to_string(kMaxTimeMs / 1000) +
                             " s for " + what + ", found " + lastNumber_);
    return std::int64_t(ms);
  }

  std::string text_;
  Tokenizer tokens_;
  std::string file_;
  std::size_t line_ = 0;   ///< of the last number read
  std::string lastNumber_; ///< its text, for messages
};

Result<AnnotationImport> TextGridParser::run() {
  if (text_.starts_with("ooBinaryFile"))
    return fail(1, "a binary Praat file; save the TextGrid from Praat as a text file");
  auto fileType = expect(Token::String, "the file type");
  if (!fileType) return fileType.error();
  if (fileType->text != "ooTextFile" && fileType->text != "ooTextFile short")
    return fail(fileType->line,
                "expected the file type \"ooTextFile\", found \"" + fileType->text + "\"");
  auto objectClass = expect(Token::String, "the object class");
  if (!objectClass) return objectClass.error();
  if (objectClass->text != "TextGrid")
    return fail(objectClass->line,
                "expected the object class \"TextGrid\", found \"" + objectClass->text + "\"");
  for (const char* what : {"the grid's xmin", "the grid's xmax"})
    if (auto value = milliseconds(what); !value) return value.error();
  auto exists = expect(Token::Flag, "tiers?");
  if (!exists) return exists.error();
  AnnotationImport result;
  if (exists->text == "absent") return result;
  if (exists->text != "exists")
    return fail(exists->line,
                "expected <exists> or <absent> for tiers?, found <" + exists->text + ">");
  auto tierCount = count("the number of tiers", kMaxTiers, 5);
  if (!tierCount) return tierCount.error();

  for (std::int64_t t = 0; t < *tierCount; ++t) {
    const std::string which = "tier " + std::to_string(t + 1);
    auto kind = expect(Token::String, "the class of " + which);
    if (!kind) return kind.error();
    auto name = expect(Token::String, "the name of " + which);
    if (!name) return name.error();
    const std::size_t tierLine = name->line;
    for (const char* bound : {" xmin", " xmax"})
      if (auto value = milliseconds(which + bound); !value) return value.error();
    const bool intervals = kind->text == "IntervalTier";
    if (!intervals && kind->text != "TextTier")
      return fail(kind->line, "expected the class \"IntervalTier\" or \"TextTier\" for " + which +
                                  ", found \"" + kind->text + "\"");
    auto items =
        count("the number of " + std::string(intervals ? "intervals" : "points") + " of " + which,
              kMaxIntervalsPerTier, intervals ? 3 : 2);
    if (!items) return items.error();
    Tier tier{name->text, {}, std::nullopt, {}};
    std::size_t vanished = 0;
    for (std::int64_t i = 0; i < *items; ++i) {
      const std::string item =
          (intervals ? "interval " : "point ") + std::to_string(i + 1) + " of " + which;
      auto start = milliseconds("the xmin of " + item);
      if (!start) return start.error();
      if (intervals) {
        auto end = milliseconds("the xmax of " + item);
        if (!end) return end.error();
        auto text = expect(Token::String, "the text of " + item);
        if (!text) return text.error();
        if (text->text.empty()) continue;
        if (*end <= *start) {
          ++vanished;
          continue;
        }
        if (!tier.intervals.empty() && *start < tier.intervals.back().endMs)
          return fail(text->line, item + " starts at " + std::to_string(*start) +
                                      " ms, before the previous one ends (" +
                                      std::to_string(tier.intervals.back().endMs) + " ms)");
        tier.intervals.push_back(Interval{*start, *end, std::move(text->text), {}});
      } else if (auto mark = expect(Token::String, "the mark of " + item); !mark) {
        return mark.error();
      }
    }
    if (!intervals) {
      result.skipped.push_back("tier '" + tier.name + "': a point tier (TextTier) with " +
                               std::to_string(*items) + " points");
      continue;
    }
    if (vanished)
      result.skipped.push_back("tier '" + tier.name + "': " + std::to_string(vanished) +
                               " labelled intervals shorter than half a millisecond");
    const std::string original = tier.name;
    for (int n = 2; result.document.findTier(tier.name); ++n)
      tier.name = original + " " + std::to_string(n);
    if (tier.name != original)
      result.adjusted.push_back("tier '" + original + "' renamed '" + tier.name +
                                "' (name used twice)");
    if (auto added = result.document.addTier(std::move(tier)); !added)
      return fail(tierLine, added.error().message);
  }
  return result;
}

} // namespace

Result<AnnotationImport> parseTextGrid(std::string_view text, const std::string& file) {
  return TextGridParser(toUtf8(text), file).run();
}

Result<AnnotationImport> readTextGrid(const std::filesystem::path& file) {
  auto text = readTextFile(file);
  if (!text) return text.error();
  return parseTextGrid(*text, file.string());
}

} // namespace twh
