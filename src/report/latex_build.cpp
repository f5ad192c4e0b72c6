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
#include "base/shell_quote.hpp"

namespace vaup::report {

namespace {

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
  // A template is the user's (--templates): TeX runs no shell command (-no-shell-escape, not
  // even TeX Live's restricted list) and reads and writes only below the build's directories
  // (openin_any=p, openout_any=p: no absolute path, no "..", no dot file), so no template can
  // print /etc/hostname into the PDF or write outside OUT.
  const std::string command = fmt::format(
      "cd {} && SOURCE_DATE_EPOCH={} FORCE_SOURCE_DATE=1 TZ=UTC openin_any=p openout_any=p "
      "latexmk -pdf -no-shell-escape -interaction=nonstopmode "
      "-halt-on-error -file-line-error -outdir={} {} >{} 2>&1",
      base::shell_quote(dir.string()), epoch, base::shell_quote(build.string()),
      base::shell_quote(tex.filename().string()), base::shell_quote(log.string()));
  const bool failed = std::system(command.c_str()) != 0;
  // TeX only warns where openin_any/openout_any refused a file (and builds the PDF without it,
  // or stops at the file it could not read): such a template fails here, naming the file.
  {
    std::ifstream in_log(log);
    for (std::string line; std::getline(in_log, line);)
      for (std::string_view refused : {"Not reading from ", "Not writing to "})
        if (const auto at = line.find(refused); at != std::string::npos)
          throw LatexError(fmt::format(
              "latexmk on {}: a template {} {}, outside the report's folder, which TeX is not "
              "let do; see {}",
              tex.string(), refused.starts_with("Not reading") ? "reads" : "writes",
              line.substr(at + refused.size(),
                          line.find(' ', at + refused.size()) - (at + refused.size())),
              log.string()));
  }
  if (failed)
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
