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
// T1 fonts); any other code point becomes "?" so a stray symbol never fails the build.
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

// Markdown (GitHub flavour): `|` is escaped so a value cannot split a table cell (GitHub honours
// the escape inside code spans too). Everything else is kept: values also land in code spans,
// where any other escape would show literally.
std::string markdown_escape(std::string_view text);

}  // namespace vaup::report
