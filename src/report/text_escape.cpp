#include "report/text_escape.hpp"

#include <array>
#include <cstdint>
#include <utility>

namespace vaup::report {

namespace {

// Decodes one UTF-8 sequence at text[i]; malformed bytes decode as themselves (one byte).
std::pair<std::uint32_t, std::size_t> decode(std::string_view text, std::size_t i) {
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

struct Symbol {
  std::uint32_t code;
  std::string_view latex;
};

// The symbols the report's text uses; braces end each command so letters may follow.
constexpr std::array<Symbol, 29> kSymbols{{
    {0x03B1, "$\\alpha$"},
    {0x03B3, "$\\gamma$"},
    {0x03B5, "$\\varepsilon$"},
    {0x03BB, "$\\lambda$"},
    {0x03C0, "$\\pi$"},
    {0x0394, "$\\Delta$"},
    {0x2713, "$\\checkmark$"},
    {0x2717, "$\\times$"},
    {0x00B1, "$\\pm$"},
    {0x2260, "$\\neq$"},
    {0x2264, "$\\leq$"},
    {0x2265, "$\\geq$"},
    {0x2192, "$\\rightarrow$"},
    {0x00B7, "$\\cdot$"},
    {0x00D7, "$\\times$"},
    {0x2212, "$-$"},
    {0x2013, "--"},
    {0x2014, "---"},
    {0x2026, "\\dots{}"},
    {0x2205, "$\\varnothing$"},
    {0x221A, "$\\surd$"},
    {0x2248, "$\\approx$"},
    {0x2208, "$\\in$"},
    {0x2209, "$\\notin$"},
    {0x00A0, "~"},
    {0x211B, "$\\mathcal{R}$"},
    {0x03A3, "$\\Sigma$"},
    {0x2032, "$'$"},
    {0x00AC, "$\\neg$"},
}};

}  // namespace

std::string latex_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decode(text, i);
    const std::string_view raw = text.substr(i, length);
    i += length;
    switch (code) {
      case '\\':
        out += "\\textbackslash{}";
        continue;
      case '{':
        out += "\\{";
        continue;
      case '}':
        out += "\\}";
        continue;
      case '$':
        out += "\\$";
        continue;
      case '&':
        out += "\\&";
        continue;
      case '#':
        out += "\\#";
        continue;
      case '%':
        out += "\\%";
        continue;
      case '_':
        out += "\\_";
        continue;
      case '^':
        out += "\\^{}";
        continue;
      case '~':
        out += "\\~{}";
        continue;
      // Literal in T1 only with help: |, <, > and the dash ligatures.
      case '|':
        out += "\\textbar{}";
        continue;
      case '<':
        out += "\\textless{}";
        continue;
      case '>':
        out += "\\textgreater{}";
        continue;
      case '-':
        out += i < text.size() && text[i] == '-' ? "-{}" : "-";
        continue;
      default:
        break;
    }
    if (code < 0x80) {
      out += raw;
      continue;
    }
    bool known = false;
    for (const auto& s : kSymbols)
      if (s.code == code) {
        out += s.latex;
        known = true;
        break;
      }
    if (!known) out += code >= 0xC0 && code <= 0xFF && code != 0xD7 && code != 0xF7 ? raw : "?";
  }
  return out;
}

std::string markdown_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace vaup::report
