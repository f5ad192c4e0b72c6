#pragma once

#include <string>
#include <string_view>

namespace vaup::report {

// The Markdown report's table of contents, built from its own headings so that it cannot drift
// from them.

// The anchor GitHub gives a heading: its text (inline code and emphasis marks dropped)
// lower-cased, every character that is not a letter, digit, space, hyphen or underscore removed,
// spaces made hyphens. Letters beyond ASCII are kept for Latin-1, Latin Extended and Greek; any
// other non-ASCII character (dashes, ✓, ℛ) is removed, as GitHub removes symbols. The suffix
// -1, -2, ... GitHub adds to a repeated anchor is the caller's (insert_markdown_toc's).
std::string github_anchor(std::string_view heading);

// Replaces the line "<!-- contents -->" with a nested list linking every level-2 and level-3
// heading that follows it (headings in fenced code blocks are not headings). A document without
// that line is returned as it is.
std::string insert_markdown_toc(const std::string& document);

}  // namespace vaup::report
