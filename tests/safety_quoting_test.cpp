// Quoting by destination, each in its one function: the shell (base::shell_quote, read back by
// a real sh), Markdown (report::markdown_escape), LaTeX (report::latex_escape: what the PDF
// cannot typeset is refused, never a "?"), and the check config text passes at the door
// (base::refused_character).
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "base/shell_quote.hpp"
#include "base/text_check.hpp"
#include "report/text_escape.hpp"

namespace {

// The words sh reads from `command_line`, each printed with a NUL after it.
std::vector<std::string> sh_words(const std::string& command_line) {
  const std::string script = "printf '%s\\0' " + command_line;
  const std::string command = "sh -c " + vaup::base::shell_quote(script);
  FILE* p = popen(command.c_str(), "r");
  BOOST_REQUIRE(p != nullptr);
  std::string out;
  for (int c; (c = std::fgetc(p)) != EOF;) out += static_cast<char>(c);
  BOOST_TEST(pclose(p) == 0);
  std::vector<std::string> words;
  std::string word;
  for (char c : out) {
    if (c == '\0') {
      words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return words;
}

const std::vector<std::string> kHostile{
    "plain",
    "",
    "a'b",
    "'",
    "''",
    "a'$(touch /tmp/vaup-pwned)'b",
    "$(touch /tmp/vaup-pwned)",
    "`touch /tmp/vaup-pwned`",
    "$HOME ${HOME} $1 $@ $*",
    "\"double\" \\back\\slash\\",
    "; rm -rf / # & | > < * ? [a] ~ !",
    "name=a'$(id)'b",
    "=leading-equals",
    "-dash",
    "tab\there",
    "new\nline",
    "caf\xc3\xa9 \xe2\x98\x83",
    "trailing '",
};

}  // namespace

BOOST_AUTO_TEST_SUITE(safety_quoting)

BOOST_AUTO_TEST_CASE(shell_quote_reads_back_byte_for_byte_through_sh) {
  std::remove("/tmp/vaup-pwned");
  for (const auto& s : kHostile) {
    BOOST_TEST_CONTEXT(s) {
      const auto words = sh_words(vaup::base::shell_quote(s));
      BOOST_TEST_REQUIRE(words.size() == 1u);
      BOOST_TEST(words[0] == s);
    }
  }
  // A whole command line: every word back as it was, none run.
  const auto words = sh_words(vaup::base::shell_command(kHostile));
  BOOST_TEST(words == kHostile, boost::test_tools::per_element());
  BOOST_TEST(std::fopen("/tmp/vaup-pwned", "r") == nullptr);
}

BOOST_AUTO_TEST_CASE(shell_quote_leaves_plain_words_bare) {
  BOOST_TEST(vaup::base::shell_quote("experiments/thesis.json") == "experiments/thesis.json");
  BOOST_TEST(vaup::base::shell_quote("--min-agreement") == "--min-agreement");
  BOOST_TEST(vaup::base::shell_quote("a b") == "'a b'");
  BOOST_TEST(vaup::base::shell_quote("a'b") == "'a'\\''b'");
  BOOST_TEST(vaup::base::shell_quote("") == "''");
}

BOOST_AUTO_TEST_CASE(markdown_escape_makes_no_markup) {
  using vaup::report::markdown_escape;
  BOOST_TEST(markdown_escape("<script>alert(1)</script>") == "\\<script>alert(1)\\</script>");
  BOOST_TEST(markdown_escape("![x](http://e/x.png)") == "![x]\\(http://e/x.png)");
  BOOST_TEST(markdown_escape("[y](javascript:alert(1))") == "[y]\\(javascript:alert(1))");
  BOOST_TEST(markdown_escape("[y][ref]") == "[y]\\[ref]");
  // Brackets that make no link stay as they are: the report's intervals.
  BOOST_TEST(markdown_escape("**[0.25, 0.58] ✗**") == "**[0.25, 0.58] ✗**");
  BOOST_TEST(markdown_escape("p < 0.05, λ <= 1") == "p < 0.05, λ <= 1");
  BOOST_TEST(markdown_escape("<!-- x --> <?php <http://e>") == "\\<!-- x --> \\<?php \\<http://e>");
  BOOST_TEST(markdown_escape("a | b") == "a \\| b");
  BOOST_TEST(markdown_escape("x\n## Injected") == "x ## Injected");
  BOOST_TEST(markdown_escape("x\r\n# y") == "x  # y");
  // What the report's values hold stays as it was.
  BOOST_TEST(markdown_escape("vAUP (mean) γ = 0.996, λ ≥ 0.5") == "vAUP (mean) γ = 0.996, λ ≥ 0.5");
}

BOOST_AUTO_TEST_CASE(latex_refuses_what_it_cannot_typeset) {
  using vaup::report::latex_escape;
  BOOST_TEST(latex_escape("caf\xc3\xa9") == "caf\xc3\xa9");
  BOOST_TEST(latex_escape("γ") == "$\\gamma$");
  for (const std::string s : {"\xe2\x98\x83", "\xe6\xbc\xa2\xe5\xad\x97"}) {
    BOOST_TEST_CONTEXT(s) {
      try {
        (void)latex_escape(s);
        BOOST_FAIL("no error for " + s);
      } catch (const vaup::base::UntypesetText& e) {
        BOOST_TEST(std::string(e.what()).find("(U+") != std::string::npos, e.what());
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(config_text_is_checked_at_the_door) {
  using vaup::base::refused_character;
  BOOST_TEST(!refused_character("tiny — γ ≤ 1, café"));
  BOOST_TEST(refused_character(std::string("a\0b", 3)).value() ==
             "the control character U+0000 (NUL) at byte 1");
  BOOST_TEST(refused_character("a\tb").value() == "the control character U+0009 (TAB) at byte 1");
  BOOST_TEST(refused_character("\x7f").value() == "the control character U+007F (DEL) at byte 0");
  BOOST_TEST(
      refused_character("ok \xe2\x98\x83").value().find("'\xe2\x98\x83' (U+2603) at byte 3") == 0u);
  BOOST_TEST(refused_character("\xff").value() == "the byte 0xFF, which is not UTF-8 at byte 0");
}

BOOST_AUTO_TEST_SUITE_END()
