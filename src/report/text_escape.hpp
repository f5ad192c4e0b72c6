#pragma once

#include <string>
#include <string_view>

namespace vaup::report {

// How text from the data reaches a rendered document. The report's context holds plain UTF-8
// (agent titles, file names, numbers, "γ", "✓"); each output format escapes it on insertion, so
// no value can break the markup it lands in.

// LaTeX: the ten special characters become their text commands, the symbols the report uses
// (Greek letters, ℛ, ✓, ✗, ±, ≠, ≤, ≥, →, ·, ×, −, …, ∅, √, ≈) become math or text commands that
// pdflatex knows, "--" and quotes stay literal. Latin-1 letters pass through (utf8 inputenc,
// T1 fonts); any other code point throws base::UntypesetText naming it (never a silent "?"):
// config text holding one is refused at the door (base/text_check.hpp).
//
// A formula is marked in the plain text by ⟦ and ⟧ ("⟦λ/|ℛ| · Σ_i |Q_i(s,a) − b_i|⟧"): LaTeX sets
// it as mathematics (subscripts, \sum, upright names), Markdown shows it in Unicode (Qᵢ) without
// the marks.
std::string latex_escape(std::string_view text);

// latex_escape, and every cross-reference the text names ("Table A.32", "Tables A.1–A.15",
// "Figures 5.1 and 5.3", "section 5.2") becomes \xref{tab:A.32}{Table A.32}: the
// report's preamble links it when the document defines that label and prints the text alone
// when it does not (a thesis section the report does not rebuild), so no reference dangles.
std::string latex_escape_linked(std::string_view text);

// Markdown (GitHub flavour): a value cannot make markup of its own. `|` is escaped so it cannot
// split a table cell (GitHub honours the escape inside code spans too), a `<` that would open
// raw HTML or an autolink (before a letter, `/`, `!` or `?`: <script>, <http://...>), a `(` or
// `[` right after `]` so brackets make no link or image ([x](javascript:...), ![x](http://...),
// [x][ref]), and a line break becomes a space so it starts no heading, list or table row. Text
// that opens nothing stays as it is ("p < 0.05", "[0.25, 0.58]"): values also land in code
// spans, where an escape shows literally.
std::string markdown_escape(std::string_view text);

}  // namespace vaup::report
