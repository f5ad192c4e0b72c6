#include "report/markdown_links.hpp"

#include <regex>
#include <sstream>

namespace vaup::report {

namespace {

// A caption line as the templates write it: "*Table A.32: ..." or "*Figure 5.3: ...".
const std::regex& caption_line() {
  static const std::regex kCaption(R"(^\*(Table|Figure) ([A-Z]?\.?[0-9]+(?:\.[0-9]+)*[a-e]?):)");
  return kCaption;
}

std::string anchor_of(const std::string& kind, const std::string& id) {
  return (kind == "Table" ? "table-" : "figure-") + id;
}

template <typename F>
void for_each_line(const std::string& document, F&& f) {
  std::istringstream in(document);
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("```")) fenced = !fenced;
    f(line, fenced);
  }
}

}  // namespace

std::set<std::string> markdown_caption_anchors(const std::string& document) {
  std::set<std::string> anchors;
  for_each_line(document, [&](const std::string& line, bool fenced) {
    std::smatch m;
    if (!fenced && std::regex_search(line, m, caption_line()))
      anchors.insert(anchor_of(m[1].str(), m[2].str()));
  });
  return anchors;
}

std::string anchor_markdown_captions(const std::string& document) {
  std::string out;
  out.reserve(document.size() + document.size() / 50);
  for_each_line(document, [&](const std::string& line, bool fenced) {
    std::smatch m;
    if (!fenced && std::regex_search(line, m, caption_line()))
      out += "<a id=\"" + anchor_of(m[1].str(), m[2].str()) + "\"></a>";
    out += line;
    out += '\n';
  });
  if (!document.ends_with('\n') && !out.empty()) out.pop_back();
  return out;
}

std::string link_markdown_references(const std::string& document, const std::set<std::string>& own,
                                     const std::set<std::string>& other,
                                     const std::string& other_file) {
  // Code spans, links and images are left as they are; a heading too (a link would change its
  // anchor), and a caption line (it names its own item).
  static const std::regex kKept(R"(`[^`]*`|!?\[[^\]]*\]\([^)]*\))");
  static const std::regex kReference(
      R"(\b(Tables?|Figures?) ([A-Z]\.[0-9]+|[0-9]\.[0-9]+[a-e]?)\b)");
  std::string out;
  out.reserve(document.size() + document.size() / 20);
  const auto link = [&](const std::string& text) {
    std::string linked;
    std::size_t done = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kReference);
         it != std::sregex_iterator(); ++it) {
      const auto& m = *it;
      const std::string kind = m[1].str().starts_with("Table") ? "Table" : "Figure";
      const std::string anchor = anchor_of(kind, m[2].str());
      linked += text.substr(done, m.position(2) - done);
      if (!own.count(anchor) && other.count(anchor))
        linked += "[" + m[2].str() + "](" + other_file + "#" + anchor + ")";
      else
        linked += m[2].str();
      done = m.position(2) + m.length(2);
    }
    return linked + text.substr(done);
  };
  for_each_line(document, [&](const std::string& line, bool fenced) {
    if (fenced || line.starts_with("#") || line.starts_with("*Table") ||
        line.starts_with("*Figure") || line.starts_with("```")) {
      out += line + '\n';
      return;
    }
    std::size_t done = 0;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), kKept);
         it != std::sregex_iterator(); ++it) {
      out += link(line.substr(done, it->position(0) - done));
      out += it->str();
      done = it->position(0) + it->length(0);
    }
    out += link(line.substr(done));
    out += '\n';
  });
  if (!document.ends_with('\n') && !out.empty()) out.pop_back();
  return out;
}

}  // namespace vaup::report
