#pragma once

#include <set>
#include <string>

namespace vaup::report {

// Links between the article and its companion in Markdown, as LaTeX's \xref makes them in the
// PDF: each caption line ("*Table A.32: ...", "*Figure 5.3: ...") carries an anchor
// (table-A.32, figure-5.3), and a reference the text names ("Table A.32", "Figures 5.1") whose
// item only the other document shows becomes a relative link to it (companion.md#table-A.32).

// The anchors of a document's caption lines (outside fenced code).
std::set<std::string> markdown_caption_anchors(const std::string& document);

// The document with `<a id="table-A.32"></a>` at the head of each caption line.
std::string anchor_markdown_captions(const std::string& document);

// Each "Table X"/"Figure X" of the text (not in a heading, a caption, code, a link or an image)
// whose anchor is not in `own` but in `other` becomes "Table [X](other_file#table-X)".
std::string link_markdown_references(const std::string& document, const std::set<std::string>& own,
                                     const std::set<std::string>& other,
                                     const std::string& other_file);

}  // namespace vaup::report
