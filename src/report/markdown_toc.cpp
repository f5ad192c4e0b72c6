#include "report/markdown_toc.hpp"

#include <cstdint>
#include <map>
#include <sstream>
#include <vector>

namespace vaup::report {

namespace {

constexpr std::string_view kMarker = "<!-- contents -->";

// Appends the UTF-8 sequence of a code point.
void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Letters GitHub keeps and how they lower-case: Latin-1 and Latin Extended-A letters, Greek.
bool kept_letter(std::uint32_t cp, std::uint32_t& lower) {
  lower = cp;
  if (cp >= 0xC0 && cp <= 0x24F && cp != 0xD7 && cp != 0xF7) {
    if (cp >= 0xC0 && cp <= 0xDE) lower = cp + 0x20;
    return true;
  }
  if (cp >= 0x391 && cp <= 0x3C9) {
    if (cp <= 0x3A9) lower = cp + 0x20;
    return true;
  }
  return false;
}

}  // namespace

std::string github_anchor(std::string_view heading) {
  std::string out;
  for (std::size_t i = 0; i < heading.size();) {
    const auto c = static_cast<unsigned char>(heading[i]);
    std::uint32_t cp = c;
    std::size_t len = 1;
    if (c >= 0xF0 && i + 3 < heading.size()) {
      cp = ((c & 0x07u) << 18) | ((heading[i + 1] & 0x3Fu) << 12) |
           ((heading[i + 2] & 0x3Fu) << 6) | (heading[i + 3] & 0x3Fu);
      len = 4;
    } else if (c >= 0xE0 && i + 2 < heading.size()) {
      cp = ((c & 0x0Fu) << 12) | ((heading[i + 1] & 0x3Fu) << 6) | (heading[i + 2] & 0x3Fu);
      len = 3;
    } else if (c >= 0xC0 && i + 1 < heading.size()) {
      cp = ((c & 0x1Fu) << 6) | (heading[i + 1] & 0x3Fu);
      len = 2;
    }
    i += len;
    if (cp < 0x80) {
      const char a = static_cast<char>(cp);
      if (a >= 'A' && a <= 'Z')
        out += static_cast<char>(a - 'A' + 'a');
      else if ((a >= 'a' && a <= 'z') || (a >= '0' && a <= '9') || a == '-' || a == '_')
        out += a;
      else if (a == ' ')
        out += '-';
      // `code` and *emphasis* marks are markup, not text; other punctuation is removed.
      continue;
    }
    std::uint32_t lower = 0;
    if (kept_letter(cp, lower)) append_utf8(out, lower);
  }
  return out;
}

std::string insert_markdown_toc(const std::string& document) {
  const auto marker = document.find(std::string(kMarker) + "\n");
  if (marker == std::string::npos) return document;
  std::istringstream in(document.substr(marker + kMarker.size() + 1));
  std::map<std::string, int> seen;
  std::string list;
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced || line.rfind("#", 0) != 0) continue;
    const auto level = line.find_first_not_of('#');
    if (level == std::string::npos || line[level] != ' ') continue;
    const std::string text = line.substr(level + 1);
    std::string anchor = github_anchor(text);
    // GitHub numbers a repeated anchor: the second "no-op" is "no-op-1".
    const int n = seen[anchor]++;
    if (n > 0) {
      anchor += '-';
      anchor += std::to_string(n);
    }
    if (level != 2 && level != 3) continue;
    list += std::string(level == 3 ? "  " : "") + "- [" + text + "](#" + anchor + ")\n";
  }
  // The headings before the marker take their anchors first; none is repeated after it here.
  return document.substr(0, marker) + "## Contents\n\n" + list + "\n" +
         document.substr(marker + kMarker.size() + 1);
}

}  // namespace vaup::report
