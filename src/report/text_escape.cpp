#include "report/text_escape.hpp"

#include "base/text_check.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <regex>
#include <string>
#include <utility>

namespace vaup::report {

namespace {

// The marks a value puts round a formula (U+27E6, U+27E7).
constexpr std::uint32_t kFormulaOpen = 0x27E6;
constexpr std::uint32_t kFormulaClose = 0x27E7;

// A formula's body in math mode: subscripts and bars stay markup, a run of letters is an upright
// name (mean_i), Σ is the sum operator and the other symbols their math commands.
std::string latex_math(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = base::decode_utf8(text, i);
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
    const auto symbol = std::find_if(base::kLatexSymbols.begin(), base::kLatexSymbols.end(),
                                     [c = code](const auto& s) { return s.code == c; });
    if (symbol == base::kLatexSymbols.end())
      throw base::UntypesetText(base::describe_character(raw, code));
    const std::string_view latex = symbol->latex;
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

// The LaTeX of an ASCII character T1 does not print as itself; empty for the rest. A dash before
// a dash is kept from forming a ligature.
std::string_view ascii_escape(std::uint32_t code, bool dash_follows) {
  switch (code) {
    case '\\':
      return "\\textbackslash{}";
    case '{':
      return "\\{";
    case '}':
      return "\\}";
    case '$':
      return "\\$";
    case '&':
      return "\\&";
    case '#':
      return "\\#";
    case '%':
      return "\\%";
    case '_':
      return "\\_";
    case '^':
      return "\\^{}";
    case '~':
      return "\\~{}";
    // Literal in T1 only with help: |, <, > and the dash ligatures.
    case '|':
      return "\\textbar{}";
    case '<':
      return "\\textless{}";
    case '>':
      return "\\textgreater{}";
    case '-':
      return dash_follows ? "-{}" : "-";
    default:
      return {};
  }
}

// A character beyond ASCII: its symbol's LaTeX, or itself when T1 has the letter.
void append_non_ascii(std::string& out, std::string_view raw, std::uint32_t code) {
  for (const auto& s : base::kLatexSymbols)
    if (s.code == code) {
      out += s.latex;
      return;
    }
  if (!base::latin1_letter(code)) throw base::UntypesetText(base::describe_character(raw, code));
  out += raw;
}

}  // namespace

std::string latex_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = base::decode_utf8(text, i);
    const std::string_view raw = text.substr(i, length);
    i += length;
    if (code == kFormulaOpen) {
      // Up to the closing mark (or the end): one formula, typeset as mathematics.
      std::size_t end = i;
      while (end < text.size() && base::decode_utf8(text, end).first != kFormulaClose)
        end += base::decode_utf8(text, end).second;
      out += "$";
      out += latex_math(text.substr(i, end - i));
      out += "$";
      i = end < text.size() ? end + base::decode_utf8(text, end).second : end;
      continue;
    }
    if (const auto escaped = ascii_escape(code, i < text.size() && text[i] == '-');
        !escaped.empty())
      out += escaped;
    else if (code < 0x80)
      out += raw;
    else
      append_non_ascii(out, raw, code);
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
    const auto [code, length] = base::decode_utf8(text, i);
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
    // A line break would let a value start a heading, a list or a table row of its own.
    if (code == '\n' || code == '\r') {
      out += ' ';
      continue;
    }
    // `|` would split a table cell, `<` before a letter, `/`, `!` or `?` open raw HTML
    // (<script>, </x>, <!-- -->) or an autolink (<http://...>), and a `(` or `[` right after
    // `]` make a link or an image of what the brackets hold (![x](http://...),
    // [x](javascript:...), [x][ref]). Text that opens nothing ("p < 0.05", "[0.25, 0.58]")
    // stays as it is.
    const bool after_bracket = !out.empty() && out.back() == ']';
    const auto next = i < text.size() ? static_cast<unsigned char>(text[i]) : '\0';
    const bool opens_html =
        code == '<' && (std::isalpha(next) || next == '/' || next == '!' || next == '?');
    if (code == '|' || opens_html || (after_bracket && (code == '(' || code == '['))) out += '\\';
    out += raw;
  }
  return out;
}

}  // namespace vaup::report
