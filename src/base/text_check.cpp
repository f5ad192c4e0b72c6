#include "base/text_check.hpp"

#include <fmt/format.h>
#include <algorithm>

namespace vaup::base {

std::pair<std::uint32_t, std::size_t> decode_utf8(std::string_view text, std::size_t i) {
  const auto b = static_cast<unsigned char>(text[i]);
  auto cont = [&](std::size_t k) {
    return i + k < text.size() && (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
  };
  auto bits = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(text[i + k]) & 0x3F);
  };
  if (b < 0x80) return {b, 1};
  if ((b & 0xE0) == 0xC0 && cont(1)) return {(b & 0x1Fu) << 6 | bits(1), 2};
  if ((b & 0xF0) == 0xE0 && cont(1) && cont(2))
    return {(b & 0x0Fu) << 12 | bits(1) << 6 | bits(2), 3};
  if ((b & 0xF8) == 0xF0 && cont(1) && cont(2) && cont(3))
    return {(b & 0x07u) << 18 | bits(1) << 12 | bits(2) << 6 | bits(3), 4};
  return {0xFFFD, 1};
}

bool latin1_letter(std::uint32_t code) {
  return code >= 0xC0 && code <= 0xFF && code != 0xD7 && code != 0xF7;
}

bool latex_typesets(std::uint32_t code) {
  if (code >= 0x20 && code < 0x7F) return true;
  if (latin1_letter(code) || code == 0x27E6 || code == 0x27E7) return true;
  return std::any_of(kLatexSymbols.begin(), kLatexSymbols.end(),
                     [code](const LatexSymbol& s) { return s.code == code; });
}

std::string describe_character(std::string_view raw, std::uint32_t code) {
  static constexpr std::array<std::string_view, 32> kNames{
      "NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL", "BS",  "TAB", "LF",
      "VT",  "FF",  "CR",  "SO",  "SI",  "DLE", "DC1", "DC2", "DC3", "DC4", "NAK",
      "SYN", "ETB", "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
  if (code < 0x20) return fmt::format("the control character U+{:04X} ({})", code, kNames[code]);
  if (code == 0x7F) return "the control character U+007F (DEL)";
  if (code == 0xFFFD && raw.size() == 1)
    return fmt::format("the byte 0x{:02X}, which is not UTF-8",
                       static_cast<unsigned char>(raw.front()));
  return fmt::format("'{}' (U+{:04X})", raw, code);
}

std::optional<std::string> refused_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decode_utf8(text, i);
    const auto raw = text.substr(i, length);
    if (code < 0x20 || code == 0x7F || (code == 0xFFFD && length == 1))
      return fmt::format("{} at byte {}", describe_character(raw, code), i);
    if (!latex_typesets(code))
      return fmt::format("{} at byte {}, which the PDF cannot typeset (it has no glyph for it)",
                         describe_character(raw, code), i);
    i += length;
  }
  return std::nullopt;
}

}  // namespace vaup::base
