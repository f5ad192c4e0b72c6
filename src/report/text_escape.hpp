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
std::string latex_escape(std::string_view text);

// Markdown (GitHub flavour): `|` is escaped so a value cannot split a table cell (GitHub honours
// the escape inside code spans too). Everything else is kept: values also land in code spans,
// where any other escape would show literally.
std::string markdown_escape(std::string_view text);

}  // namespace vaup::report
