#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

// Text that leaves vaup for a document: which characters the PDF typesets (pdflatex with T1
// fonts and utf8 inputenc: ASCII, the Latin-1 letters, the symbols below), and the check that
// config-given text holds no control character and nothing the PDF would lose. The LaTeX
// escaping (report/text_escape.hpp) and the config reader (study/config/suite_config.cpp) share it,
// so what a config may say is what the report can print.
namespace vaup::base {

// A character the PDF cannot typeset; what() names it ("'☃' (U+2603)").
class UntypesetText : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Decodes one UTF-8 sequence at text[i]; malformed bytes decode as themselves (one byte).
std::pair<std::uint32_t, std::size_t> decode_utf8(std::string_view text, std::size_t i);

struct LatexSymbol {
  std::uint32_t code;
  std::string_view latex;
};

// The symbols the report's text uses, as LaTeX sets them; braces end each command so letters
// may follow.
inline constexpr std::array<LatexSymbol, 29> kLatexSymbols{{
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

// À ... ÿ but × and ÷ (those two are symbols above or none).
bool latin1_letter(std::uint32_t code);

// Whether latex_escape typesets the character: printable ASCII, a Latin-1 letter, a symbol above
// (or the formula marks ⟦ ⟧).
bool latex_typesets(std::uint32_t code);

// "'☃' (U+2603)", "the control character U+0000 (NUL)".
std::string describe_character(std::string_view raw, std::uint32_t code);

// The first character of `text` that config-given text may not hold, described with its byte
// offset: a C0 control character or DEL (tab, newline and the rest included), malformed
// UTF-8, or a character the PDF cannot typeset; nullopt when there is none.
std::optional<std::string> refused_character(std::string_view text);

}  // namespace vaup::base
