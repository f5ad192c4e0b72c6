#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vaup::cli {

// The candidate nearest to a mistyped word, as git suggests commands: the fewest single-letter
// edits (insert, delete, replace, swap two neighbours), at most one per three letters and at
// least one; or the one candidate the word begins. Nothing when none is near.
std::optional<std::string> nearest(const std::string& word,
                                   const std::vector<std::string>& candidates);

}  // namespace vaup::cli
