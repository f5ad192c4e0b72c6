#include "report/text_escape.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <regex>
#include <string>
#include <utility>

namespace vaup::report {

namespace {

// The marks a value puts round a formula (U+27E6, U+27E7).
constexpr std::uint32_t kFormulaOpen = 0x27E6;
constexpr std::uint32_t kFormulaClose = 0x27E7;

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

// A formula's body in math mode: subscripts and bars stay markup, a run of letters is an upright
// name (mean_i), Σ is the sum operator and the other symbols their math commands.
std::string latex_math(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decode(text, i);
    const std::string_view raw = text.substr(i, length);
    i += length;
    const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    if (code < 0x80 && letter(static_cast<char>(code))) {
      std::size_t end = i;
      while (end < text.size() && letter(text[end])) ++end;
      if (end > i) {
        out += "\\mathrm{";
        out += std::string(text.substr(i - 1, end - i + 1));
        out += "}";
        i = end;
      } else {
        out += raw;
      }
      continue;
    }
    if (code == 0x03A3) {
      out += "\\sum";
      continue;
    }
    if (code == '{' || code == '}' || code == '$' || code == '&' || code == '#' || code == '%') {
      out += "\\";
      out += std::string(raw);
      continue;
    }
    if (code == '\\') {
      out += "\\backslash ";
      continue;
    }
    if (code < 0x80) {
      out += raw;
      continue;
    }
    const auto symbol = std::find_if(kSymbols.begin(), kSymbols.end(),
                                     [c = code](const auto& s) { return s.code == c; });
    std::string_view latex = symbol == kSymbols.end() ? "?" : std::string_view(symbol->latex);
    if (latex.size() > 2 && latex.front() == '$' && latex.back() == '$') {
      out += latex.substr(1, latex.size() - 2);
      out += ' ';
    } else {
      out += "\\mbox{";
      out += latex;
      out += '}';
    }
  }
  return out;
}

}  // namespace

std::string latex_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decode(text, i);
    const std::string_view raw = text.substr(i, length);
    i += length;
    if (code == kFormulaOpen) {
      // Up to the closing mark (or the end): one formula, typeset as mathematics.
      std::size_t end = i;
      while (end < text.size() && decode(text, end).first != kFormulaClose)
        end += decode(text, end).second;
      out += "$";
      out += latex_math(text.substr(i, end - i));
      out += "$";
      i = end < text.size() ? end + decode(text, end).second : end;
      continue;
    }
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

std::string latex_escape_linked(std::string_view text) {
  // A numbered item: A.32, 5.1, 5.2a, 4.1.
  static const std::string kId = R"((?:[A-C]\.)?[0-9]+(?:\.[0-9]+)*[a-e]?\b)";
  static const std::regex kRef("(\\bTables?|\\bFigures?|\\bSections?|\\bsection)( ?)(" + kId +
                               ")((?:\\s*(?:-|–|,|and)\\s*" + kId + ")*)");
  static const std::regex kMore("(\\s*(?:-|–|,|and)\\s*)(" + kId + ")");
  const std::string s(text);
  std::string out;
  std::size_t done = 0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), kRef); it != std::sregex_iterator();
       ++it) {
    const auto& m = *it;
    const std::string word = m[1].str();
    const std::string kind = word.rfind("Table", 0) == 0    ? "tab:"
                             : word.rfind("Figure", 0) == 0 ? "fig:"
                                                            : "sec:";
    out += latex_escape(std::string_view(s).substr(done, m.position(0) - done));
    out += "\\xref{";
    out += kind;
    out += m[3].str();
    out += "}{";
    out += latex_escape(word + m[2].str() + m[3].str());
    out += '}';
    const std::string more = m[4].str();
    std::size_t tail = 0;
    for (auto jt = std::sregex_iterator(more.begin(), more.end(), kMore);
         jt != std::sregex_iterator(); ++jt) {
      out += latex_escape((*jt)[1].str());
      out += "\\xref{";
      out += kind;
      out += (*jt)[2].str();
      out += "}{";
      out += latex_escape((*jt)[2].str());
      out += "}";
      tail = (*jt).position(0) + (*jt).length(0);
    }
    out += latex_escape(std::string_view(more).substr(tail));
    done = m.position(0) + m.length(0);
  }
  out += latex_escape(std::string_view(s).substr(done));
  return out;
}

std::string markdown_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool formula = false;
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = decode(text, i);
    const std::string_view raw = text.substr(i, length);
    i += length;
    if (code == kFormulaOpen || code == kFormulaClose) {
      formula = code == kFormulaOpen;
      continue;
    }
    // In a formula the subscript i is the Unicode subscript: Q_i reads Qᵢ.
    if (formula && code == '_' && i < text.size() && text[i] == 'i') {
      out += "ᵢ";
      ++i;
      continue;
    }
    if (code == '|') out += '\\';
    out += raw;
  }
  return out;
}

}  // namespace vaup::report
