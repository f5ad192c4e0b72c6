#include "report/latex_build.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "base/atomic_file.hpp"

namespace vaup::report {

namespace {

// Single-quoted for sh: a quote inside becomes '\''.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool on_path(const char* tool) {
  return std::system(fmt::format("command -v {} >/dev/null 2>&1", tool).c_str()) == 0;
}

}  // namespace

bool latex_available() {
  return on_path("latexmk") && on_path("pdflatex");
}

long source_date_epoch(const std::string& iso_utc) {
  std::tm tm{};
  std::istringstream in(iso_utc);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return 0;
  return static_cast<long>(timegm(&tm));
}

void build_pdf(const std::filesystem::path& tex, const std::filesystem::path& build_dir,
               const std::filesystem::path& pdf, long epoch) {
  if (!latex_available())
    throw LatexError(
        "--format pdf needs latexmk and pdflatex (Debian: latexmk texlive-latex-base "
        "texlive-latex-recommended texlive-fonts-recommended texlive-latex-extra; `make report` "
        "installs them)");
  const auto dir = std::filesystem::absolute(tex).parent_path();
  const auto build = std::filesystem::absolute(build_dir);
  std::filesystem::create_directories(build);
  const auto log = build / "latexmk.log";
  const std::string stem = tex.stem().string();
  // TZ=UTC and a fixed epoch: the dates pdflatex writes are the provenance's, not today's.
  const std::string command = fmt::format(
      "cd {} && SOURCE_DATE_EPOCH={} FORCE_SOURCE_DATE=1 TZ=UTC latexmk -pdf "
      "-interaction=nonstopmode "
      "-halt-on-error -file-line-error -outdir={} {} >{} 2>&1",
      quoted(dir.string()), epoch, quoted(build.string()), quoted(tex.filename().string()),
      quoted(log.string()));
  if (std::system(command.c_str()) != 0)
    throw LatexError(fmt::format("latexmk failed on {}; see {} and {}", tex.string(), log.string(),
                                 (build / (stem + ".log")).string()));
  const auto built = build / (stem + ".pdf");
  std::ifstream in(built, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in)
    throw LatexError(fmt::format("cannot read {}: {}", built.string(), std::strerror(errno)));
  try {
    base::write_file_atomically(pdf, bytes.str());
  } catch (const std::runtime_error& e) {
    throw LatexError(e.what());
  }
}

}  // namespace vaup::report
