#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vaup::base {

// One argument as POSIX sh reads it back byte for byte: bare when it holds only characters no
// shell treats specially (letters, digits and @%+=:,./-_), else in single quotes, each quote
// inside written '\''. Nothing inside single quotes is expanded ($(...), `...`, $x, globs).
std::string shell_quote(std::string_view arg);

// A command line of such arguments, joined by single spaces.
std::string shell_command(const std::vector<std::string>& args);

}  // namespace vaup::base
