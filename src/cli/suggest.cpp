#include "cli/suggest.hpp"

#include <algorithm>

namespace vaup::cli {

namespace {

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a span).
std::size_t edits(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string bare(const std::string& s) {
  return s.substr(std::min(s.find_first_not_of('-'), s.size()));
}

}  // namespace

std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& candidates) {
  // Dashes do not count: "--forc" is one letter from "--force", as "forc" is from "force".
  const std::string w = bare(word);
  if (w.empty()) return std::nullopt;
  const std::size_t allowed = std::max<std::size_t>(1, w.size() / 3);
  std::optional<std::string> best;
  std::size_t best_edits = allowed + 1;
  for (const auto& c : candidates) {
    const std::size_t e = edits(w, bare(c));
    if (e < best_edits) {
      best = c;
      best_edits = e;
    }
  }
  if (best) return best;
  std::vector<std::string> starting;
  for (const auto& c : candidates)
    if (w.size() >= 2 && bare(c).starts_with(w)) starting.push_back(c);
  if (starting.size() == 1) return starting.front();
  return std::nullopt;
}

}  // namespace vaup::cli
