// `vaup replicates` and the other records' --write (claims, differences, extensions) as a user runs
// them on a small dataset: the record written and rewritten, a file of the user's at its name
// refused with exit 2 and left as it was.
#include <fmt/core.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "dataset_samples.hpp"

namespace fs = std::filesystem;
using vaup::test::run_vaup;

namespace {

std::string replicates_file_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(replicates_cli)

BOOST_AUTO_TEST_CASE(writes_its_record_and_refuses_a_file_of_the_users) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_replicates_cli_{}", ::getpid());
  fs::remove_all(dir);
  vaup::test::write_sample_dataset(dir, vaup::test::sample_dataset());
  const auto data = dir.string();
  const auto first = run_vaup(fmt::format("replicates --data {} --write", data));
  BOOST_TEST(first.status == 0);
  BOOST_TEST(first.out.find("wrote " + data + "/replicates.json") != std::string::npos);
  BOOST_TEST(replicates_file_text(dir / "replicates.json").find("\"format\": \"vaup-dataset/3\"") !=
             std::string::npos);
  // Its own file it replaces.
  BOOST_TEST(run_vaup(fmt::format("replicates --data {} --write", data)).status == 0);
  // Every command that writes a record beside the dataset; each refuses before it measures.
  for (const std::string command : {"replicates", "claims", "differences", "extensions"}) {
    const auto mine = dir / (command + ".json");
    std::ofstream(mine) << "my notes\n";
    const auto r = run_vaup(fmt::format("{} --data {} --write", command, data));
    BOOST_TEST(r.status == 2);
    BOOST_TEST(r.err == "vaup: error: " + mine.string() + ": a file not written by vaup " +
                            command +
                            "; vaup replaces only files it wrote: move it away or choose another "
                            "directory\n");
    BOOST_TEST(replicates_file_text(mine) == "my notes\n");
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
