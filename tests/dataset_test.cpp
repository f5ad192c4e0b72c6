// Every dataset file round-trips through its one writer and its one reader (write -> read ->
// equal, and the bytes written again are the same), and the readers are strict: each error
// names the file and the JSON path.
#include <boost/test/unit_test.hpp>

#include <sys/mount.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/owned_file.hpp"
#include "dataset/csv.hpp"
#include "dataset/dataset.hpp"
#include "dataset/record.hpp"
#include "dataset/unit_settings.hpp"
#include "dataset_samples.hpp"
#include "study/ablation/ablation_unit.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir()
      : path(fs::temp_directory_path() / ("vaup_dataset_test_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Rewrites one file of the directory with `edit` applied to its JSON, and the manifest to match
// (to reach the schema reader behind the manifest check).
template <class Edit>
void edit_file(const fs::path& p, Edit&& edit) {
  auto j = nlohmann::ordered_json::parse(slurp(p));
  edit(j);
  std::ofstream(p) << j.dump(1) << "\n";
  test::reseal_manifest(p.parent_path());
}

// A tmpfs of `kib` KiB mounted on a fresh directory while it lives (needs root, as CI is).
struct TinyDisk {
  fs::path path;
  bool mounted = false;
  explicit TinyDisk(int kib)
      : path(fs::temp_directory_path() / ("vaup_tiny_disk_" + std::to_string(::getpid()))) {
    fs::create_directories(path);
    const std::string options = "size=" + std::to_string(kib) + "k";
    mounted = ::mount("tmpfs", path.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~TinyDisk() {
    if (mounted) ::umount(path.c_str());
    fs::remove(path);
  }
};

boost::test_tools::assertion_result can_mount_tmpfs(boost::unit_test::test_unit_id) {
  boost::test_tools::assertion_result no(false);
  if (::geteuid() != 0) {
    no.message() << "needs root";
    return no;
  }
  TinyDisk probe(16);
  if (!probe.mounted) {
    no.message() << "mount not permitted";
    return no;
  }
  return true;
}

std::vector<fs::path> temporaries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) out.push_back(e.path());
  return out;
}

std::string error_of(const fs::path& dir) {
  try {
    dataset::load_dataset(dir);
  } catch (const dataset::DatasetError& e) {
    return e.what();
  }
  return "no error";
}

// The one-line error reading `doc` into record T gives, as from file `name`; "no error" if none.
template <class T>
std::string record_error(const dataset::OrderedJson& doc, const std::string& name) {
  try {
    (void)dataset::load_record<T>(doc, name);
  } catch (const dataset::DatasetError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(dataset_files)

BOOST_AUTO_TEST_CASE(every_file_round_trips_to_equal_records_and_bytes) {
  TempDir dir;
  auto written = test::sample_dataset();
  const auto manifest = test::write_sample_dataset(dir.path, written);
  written.verification->dataset = manifest.id;
  const auto read = dataset::load_dataset(dir.path);
  BOOST_TEST((read.manifest == manifest));
  BOOST_TEST((read.counts == written.counts));
  BOOST_TEST((read.performance == written.performance));
  BOOST_TEST((read.ablation == written.ablation));
  BOOST_TEST((read.provenance == written.provenance));
  BOOST_TEST((read.verification == written.verification));
  // Writing what was read gives the same bytes.
  TempDir again;
  test::write_sample_dataset(again.path, read);
  for (auto name : {dataset::kCountsFile, dataset::kPerformanceFile, dataset::kAblationFile,
                    dataset::kProvenanceFile, dataset::kVerificationFile, dataset::kManifestFile})
    BOOST_TEST(slurp(dir.path / name) == slurp(again.path / name), name);
}

BOOST_AUTO_TEST_CASE(counts_rows_keep_full_precision_and_their_csv_twin_lists_them) {
  auto d = test::sample_dataset();
  d.counts.resize(1);
  d.counts[0].value = 1 / 1.501;
  TempDir dir;
  test::write_sample_dataset(dir.path, d);
  BOOST_TEST(dataset::load_dataset(dir.path).counts[0].value == 1 / 1.501);
  const auto csv = dataset::counts_csv(d.counts);
  BOOST_TEST(csv.find("k0123456789abcdef,s5.2/counts/noop/mf-aup/options/"
                      "gamma-00-0123456789abcdef.json,thesis-2022,ss5.2,counts,noop,mf-aup,"
                      "options,gamma,0,0.6662225183211193,50,0.996,") != std::string::npos,
             csv);
  BOOST_TEST(csv.find(",mean-of-ratios,columns-2022,greedy-probability,shared-2022,2,false,1,17,"
                      "3,29,1\r\n") != std::string::npos,
             csv);
}

BOOST_AUTO_TEST_CASE(performance_csv_has_a_record_per_unit_and_curves_csv_its_points) {
  const auto rows = *test::sample_dataset().performance;  // 3 units of 30 points, every 10
  const auto table = dataset::performance_csv(rows);
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t at = 0; at < text.size();) {
      const auto end = text.find("\r\n", at);
      out.push_back(text.substr(at, end - at));
      at = end + 2;
    }
    return out;
  };
  const auto records = lines(table);
  BOOST_TEST_REQUIRE(records.size() == 1 + rows.size());
  BOOST_TEST(records[0].starts_with("unit_key,unit_file,profile,section,"));
  BOOST_TEST(records[0].ends_with(",adv_scale,safe_complete,safe_incomplete,side_effect_complete,"
                                  "side_effect_incomplete,final_mean,curve_min,curve_max,"
                                  "curve_mean,curve_median,curve_q25,curve_q75"),
             records[0]);
  // The unit columns as counts.csv has them, then tallies 44/0/6/0, the mean of 50 finals of 1
  // and the mean curve's statistics.
  BOOST_TEST(records[1].starts_with("k0123456789abcdef,s5.2/counts/noop/mf-aup/options/"
                                    "lambda-05-0123456789abcdef.json,thesis-2022,ss5.2,counts,"),
             records[1]);
  BOOST_TEST(records[1].ends_with(",44,0,6,0,1,-1,0.99,0.4321,0.5,0.1,0.9"), records[1]);
  BOOST_TEST(records[2].ends_with(",0,0,50,0,1,-1,0.99,0.4321,0.5,0.1,0.9"), records[2]);
  BOOST_TEST(table.find("ddof") == std::string::npos);

  const auto curves = lines(dataset::curves_csv(rows));
  BOOST_TEST_REQUIRE(curves.size() == 1 + 3 * 30u);
  BOOST_TEST(curves[0] == "unit_key,point,episode,mean,std,ddof");
  BOOST_TEST(curves[1] == "k0123456789abcdef,0,0,0,0.2,0");
  BOOST_TEST(curves[2] == "k0123456789abcdef,1,10,0.09966799462495582,0.2,0");
  BOOST_TEST(curves[30] ==
             "k0123456789abcdef,29,290," + dataset::csv_number(std::tanh(2.9)) + ",0.2,0");
  // The second unit's curve starts again at point 0 (Q-learning's: tanh - 1).
  BOOST_TEST(curves[31] == "k0123456789abcdef,0,0,-1,0.2,0");
  // A row without its curve has no points to write.
  BOOST_CHECK_THROW(dataset::curves_csv(dataset::without_curves(rows)), std::logic_error);
}

BOOST_AUTO_TEST_CASE(a_dataset_without_curves_round_trips_and_says_so) {
  TempDir dir;
  const auto full = test::sample_dataset();
  test::write_sample_dataset(dir.path, full);
  BOOST_TEST(fs::exists(dir.path / dataset::kCurvesCsvFile));
  // With curves the file is as format 2 had it: no "curves" key.
  BOOST_TEST(!nlohmann::ordered_json::parse(slurp(dir.path / dataset::kPerformanceFile))
                  .contains("curves"));
  BOOST_TEST(dataset::load_dataset(dir.path).performance_curves);

  auto written = full;
  written.performance_curves = false;
  written.performance = dataset::without_curves(*full.performance);
  test::write_sample_dataset(dir.path, written);
  // The set written over one with curves: its curves.csv is gone.
  BOOST_TEST(!fs::exists(dir.path / dataset::kCurvesCsvFile));
  const auto read = dataset::load_dataset(dir.path);
  BOOST_TEST(!read.performance_curves);
  BOOST_TEST((read.performance == written.performance));
  BOOST_TEST(!read.performance->at(0).has_curve());
  BOOST_TEST((read.performance->at(0).stats == full.performance->at(0).stats));
  const auto j = nlohmann::ordered_json::parse(slurp(dir.path / dataset::kPerformanceFile));
  BOOST_TEST(j.at("curves") == false);
  for (const auto& r : j.at("rows")) {
    BOOST_TEST(!r.contains("mean"));
    BOOST_TEST(!r.contains("std"));
    BOOST_TEST(r.at("final").size() == 50u);
    BOOST_TEST(r.contains("stats"));
    BOOST_TEST(r.contains("tallies"));
  }
  // Rows with curves written without them: the same file.
  BOOST_TEST(dataset::performance_json(*full.performance, false) ==
             slurp(dir.path / dataset::kPerformanceFile));
  // The per-unit table does not depend on the curves.
  BOOST_TEST(dataset::performance_csv(*written.performance) ==
             dataset::performance_csv(*full.performance));
}

BOOST_AUTO_TEST_CASE(rows_with_and_without_curves_do_not_mix) {
  TempDir dir;
  const auto perf = dir.path / dataset::kPerformanceFile;
  test::write_sample_dataset(dir.path);
  edit_file(perf, [](auto& j) {
    j["rows"][1].erase("mean");
    j["rows"][1].erase("std");
  });
  BOOST_TEST(error_of(dir.path).find(perf.string() + ": key 'rows[1].mean': missing (the file has "
                                                     "curves: no \"curves\": false)") == 0u,
             error_of(dir.path));
  test::write_sample_dataset(dir.path);
  edit_file(perf, [](auto& j) { j["rows"][0].erase("std"); });
  BOOST_TEST(error_of(dir.path).find("key 'rows[0].std': missing") != std::string::npos);

  auto d = test::sample_dataset();
  d.performance_curves = false;
  d.performance = dataset::without_curves(*d.performance);
  test::write_sample_dataset(dir.path, d);
  edit_file(perf, [](auto& j) {
    j["rows"][2]["mean"] = {0.5};
    j["rows"][2]["std"] = {0.0};
  });
  BOOST_TEST(
      error_of(dir.path).find("key 'rows[2].mean': a curve in a file of \"curves\": false") !=
      std::string::npos);
  // A curves.csv listed beside a performance.json without curves: not one write's set.
  test::write_sample_dataset(dir.path, d);
  std::ofstream(dir.path / dataset::kCurvesCsvFile) << "unit_key,point,episode,mean,std,ddof\r\n";
  test::reseal_manifest(dir.path);
  BOOST_TEST(error_of(dir.path).find(perf.string() + ": \"curves\": false, though manifest.json "
                                                     "lists curves.csv; run `vaup run`") == 0u,
             error_of(dir.path));
}

BOOST_AUTO_TEST_CASE(unknown_ids_are_errors_naming_the_key_never_a_first_value) {
  TempDir dir;
  test::write_sample_dataset(dir.path);
  const auto counts = dir.path / dataset::kCountsFile;
  edit_file(counts, [](auto& j) { j["rows"][3]["agent"] = "nobody"; });
  const auto e = error_of(dir.path);
  BOOST_TEST(
      e.find(counts.string() + ": key 'rows[3].agent': unknown agent 'nobody' (valid: ") == 0, e);
  test::write_sample_dataset(dir.path);
  edit_file(counts, [](auto& j) { j["rows"][0]["action_set"] = "both"; });
  BOOST_TEST(error_of(dir.path).find("key 'rows[0].action_set': unknown action set 'both'") !=
             std::string::npos);
  test::write_sample_dataset(dir.path);
  edit_file(counts, [](auto& j) { j["rows"][0]["env"] = "maze"; });
  BOOST_TEST(error_of(dir.path).find("key 'rows[0].env': unknown environment 'maze'") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(types_ranges_and_sums_are_checked) {
  TempDir dir;
  const auto counts = dir.path / dataset::kCountsFile;
  const auto cases =
      std::vector<std::pair<std::function<void(nlohmann::ordered_json&)>, std::string>>{
          {[](auto& j) { j["rows"][1]["index"] = "2"; },
           "key 'rows[1].index': expected an integer"},
          {[](auto& j) { j["rows"][1]["index"] = -1; }, "key 'rows[1].index': -1 is out of range"},
          {[](auto& j) { j["rows"][1]["tallies"]["safe_complete"] = 1000; },
           "key 'rows[1].tallies': sums to 1010, not the 50 trials"},
          {[](auto& j) { j["rows"][1]["value"] = nullptr; },
           "key 'rows[1].value': expected a number"},
          {[](auto& j) { j["rows"][1].erase("trials"); }, "key 'rows[1].trials': missing"},
          {[](auto& j) { j["rows"][1]["settings"]["key"] = "12345"; },
           "key 'rows[1].settings.key': '12345' is not 16 lowercase hex digits"},
          {[](auto& j) { j["rows"][1]["settings"]["rng"] = "mt"; },
           "key 'rows[1].settings.rng': unknown value 'mt' (valid: vaup, reference)"},
          {[](auto& j) { j["rows"][1]["settings"]["adv_scale"] = 1.5; },
           "key 'rows[1].settings.adv_scale': 1.5 is outside [0, 1]"},
          {[](auto& j) { j["rows"][1]["settings"].erase("adv_scale"); },
           "key 'rows[1].settings.adv_scale': missing: the dataset predates this setting; run "
           "`vaup run` to write it again"},
          {[](auto& j) { j = j["rows"]; }, "key '.': no \"format\": a vaup-dataset/1 file"},
          {[](auto& j) { j["format"] = "vaup-dataset/1"; },
           "key 'format': 'vaup-dataset/1' is not a format this vaup reads (vaup-dataset/3)"},
          // Format 2 (performance.csv in long form) by name, with what writes it again.
          {[](auto& j) { j["format"] = "vaup-dataset/2"; },
           "counts.json: key 'format': 'vaup-dataset/2': written by an older vaup (performance.csv "
           "then held the curves in long form); this vaup reads vaup-dataset/3; run `vaup run`"},
      };
  for (const auto& [edit, expected] : cases) {
    test::write_sample_dataset(dir.path);
    edit_file(counts, edit);
    const auto e = error_of(dir.path);
    BOOST_TEST(e.find(expected) != std::string::npos, e);
  }
  test::write_sample_dataset(dir.path);
  edit_file(dir.path / dataset::kPerformanceFile,
            [](auto& j) { j["rows"][0]["source"] = "not a unit"; });
  BOOST_TEST(error_of(dir.path).find("key 'rows[0].source': 'not a unit' names another unit "
                                     "than the row's keys (s5.2 counts noop mf-aup options "
                                     "lambda[5]=0.6662)") != std::string::npos);
  test::write_sample_dataset(dir.path);
  edit_file(dir.path / dataset::kPerformanceFile, [](auto& j) { j["rows"][0]["env"] = "damage"; });
  BOOST_TEST(error_of(dir.path).find("key 'rows[0].source': 's5.2 counts noop mf-aup options "
                                     "lambda[5]=0.6662' names another unit than the row's keys") !=
             std::string::npos);
  test::write_sample_dataset(dir.path);
  edit_file(dir.path / dataset::kPerformanceFile, [](auto& j) { j["rows"][0]["index"] = nullptr; });
  BOOST_TEST(error_of(dir.path).find("key 'rows[0].param': param, index and value are all null") !=
             std::string::npos);
  test::write_sample_dataset(dir.path);
  edit_file(dir.path / dataset::kProvenanceFile, [](auto& j) { j["format"] = "vaup-dataset/4"; });
  BOOST_TEST(error_of(dir.path).find("provenance.json: key 'format': 'vaup-dataset/4' is not a "
                                     "format this vaup reads") != std::string::npos);
  test::write_sample_dataset(dir.path);
  edit_file(dir.path / dataset::kAblationFile,
            [](auto& j) { j["tables"][0]["cells"][2]["agent"] = "planner-x"; });
  BOOST_TEST(error_of(dir.path).find("key 'tables[0].cells[2].agent': unknown agent") !=
             std::string::npos);
  test::write_sample_dataset(dir.path);
  edit_file(dir.path / dataset::kVerificationFile, [](auto& j) { j["rows"][1]["param"] = "beta"; });
  BOOST_TEST(error_of(dir.path).find("key 'rows[1].param': unknown parameter 'beta'") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(unknown_keys_are_refused_at_their_path_naming_the_known_ones) {
  // Each list is its record's field table read in order (counts.cpp, tallies.hpp,
  // performance.cpp, verification.cpp): a key the table does not know is refused, also where a
  // known key is misspelt (named as unknown, not as the known one missing).
  TempDir dir;
  const auto counts = dir.path / dataset::kCountsFile;
  const auto performance = dir.path / dataset::kPerformanceFile;
  const auto verification = dir.path / dataset::kVerificationFile;
  std::string settings_keys;
  for (const auto& c : dataset::settings_columns())
    settings_keys += (settings_keys.empty() ? "" : ", ") + c;
  BOOST_TEST(settings_keys.find("gamma, lambda, num_rewards") == 0);
  const auto cases = std::vector<
      std::tuple<fs::path, std::function<void(nlohmann::ordered_json&)>, std::string>>{
      {counts,
       [](auto& j) {
         j["rows"][3]["agnet"] = j["rows"][3]["agent"];
         j["rows"][3].erase("agent");
       },
       "key 'rows[3].agnet': unknown key (known: profile, section, agent, action_set, env, param, "
       "index, value, trials, tallies, settings)"},
      {counts, [](auto& j) { j["row"] = nlohmann::ordered_json::array(); },
       "key 'row': unknown key (known: format, rows)"},
      // A key of control characters is named as JSON spells it: the message stays one line.
      {counts, [](auto& j) { j["rows"][0]["a\nb\x1b[2J"] = 0; },
       "key 'rows[0].a\\nb\\u001b[2J': unknown key (known: profile, section, agent, "
       "action_set, env, param, index, value, trials, tallies, settings)"},
      {counts, [](auto& j) { j["rows"][0]["tallies"]["safe"] = 0; },
       "key 'rows[0].tallies.safe': unknown key (known: side_effect_incomplete, "
       "side_effect_complete, safe_incomplete, safe_complete)"},
      // The settings: the unit's key, then each settings column (a column added there is a
      // key here without a second edit).
      {counts, [](auto& j) { j["rows"][2]["settings"]["gama"] = 0.9; },
       "key 'rows[2].settings.gama': unknown key (known: key, " + settings_keys + ")"},
      // The keys of the custom entries (study, param, index; mean and std) are the table's too.
      {performance, [](auto& j) { j["rows"][0]["curve"] = j["rows"][0]["mean"]; },
       "key 'rows[0].curve': unknown key (known: profile, section, agent, action_set, env, study, "
       "param, index, value, source, settings, trials, every, mean, std, final, tallies, stats)"},
      {performance, [](auto& j) { j["rows"][0]["stats"]["mode"] = 0; },
       "key 'rows[0].stats.mode': unknown key (known: min, max, mean, median, q25, q75)"},
      {performance, [](auto& j) { j["curve"] = true; },
       "key 'curve': unknown key (known: format, curves, rows)"},
      {verification, [](auto& j) { j["rows"][0]["equivalence"]["p"] = 0.5; },
       "key 'rows[0].equivalence.p': unknown key (known: verdict, low, high, p_tost, mid_p, mdd)"},
      {verification, [](auto& j) { j["overall"]["agree"] = 1; },
       "key 'overall.agree': unknown key (known: rows, agreeing, agreement, published_rows)"},
  };
  for (const auto& [file, edit, expected] : cases) {
    test::write_sample_dataset(dir.path);
    edit_file(file, edit);
    BOOST_TEST(error_of(dir.path) == file.string() + ": " + expected);
  }
  // A file of another format is named by its format, before its keys are.
  test::write_sample_dataset(dir.path);
  edit_file(counts, [](auto& j) {
    j["format"] = "vaup-dataset/4";
    j["units"] = 1;
  });
  BOOST_TEST(error_of(dir.path).find(counts.string() +
                                     ": key 'format': 'vaup-dataset/4' is not a format") == 0);
  // verification.json's method is a map by design: its keys are the method's names, any text.
  test::write_sample_dataset(dir.path);
  edit_file(verification, [](auto& j) { j["method"]["a_later_setting"] = "on"; });
  BOOST_TEST(error_of(dir.path) == "no error");
}

BOOST_AUTO_TEST_CASE(the_committed_claims_refuse_an_unknown_key_at_its_path) {
  // claims.json's table (claims.cpp): its top level, the nested "counts" object and the
  // VerdictCounts record inside it.
  const fs::path file = fs::path(VAUP_TEST_DATA) / "../../report/data" / dataset::kClaimsFile;
  const auto committed = nlohmann::ordered_json::parse(slurp(file));
  const auto error_with = [&](const auto& edit) {
    auto j = committed;
    edit(j);
    return record_error<dataset::ClaimsRecord>(j, "claims.json");
  };
  BOOST_TEST(error_with([](auto&) {}) == "no error");
  BOOST_TEST(error_with([](auto& j) { j["verdicts"] = 1; }) ==
             "claims.json: key 'verdicts': unknown key (known: format, dataset, source, hash, "
             "profile, alpha, margin, threshold, permutations, seed, counts, claims)");
  BOOST_TEST(error_with([](auto& j) { j["counts"]["total"] = 1; }) ==
             "claims.json: key 'counts.total': unknown key (known: ours, published)");
  BOOST_TEST(error_with([](auto& j) { j["counts"]["ours"]["open"] = 0; }) ==
             "claims.json: key 'counts.ours.open': unknown key (known: supported, not_supported, "
             "mixed, not_judged)");
  BOOST_TEST(error_with([](auto& j) { j["claims"][1]["ours"]["checks"][0]["q"] = 0; }) ==
             "claims.json: key 'claims[1].ours.checks[0].q': unknown key (known: subject, "
             "evidence, p, effect, low, high, result)");
}

BOOST_AUTO_TEST_CASE(missing_and_unreadable_files_name_the_reason) {
  TempDir dir;
  BOOST_TEST(error_of(dir.path).find("counts.json: no such file (write the dataset with") !=
             std::string::npos);
  test::write_sample_dataset(dir.path);
  std::ofstream(dir.path / dataset::kProvenanceFile) << "{ not json";
  test::reseal_manifest(dir.path);
  BOOST_TEST(error_of(dir.path).find("provenance.json: not JSON") != std::string::npos);
  test::write_sample_dataset(dir.path);
  fs::remove(dir.path / dataset::kProvenanceFile);
  fs::create_directory(dir.path / dataset::kProvenanceFile);  // a directory cannot be read
  const auto e = error_of(dir.path);
  BOOST_TEST(e.find("provenance.json: Is a directory") != std::string::npos, e);
  // Optional files may be absent; a required one may not.
  fs::remove(dir.path / dataset::kProvenanceFile);
  test::reseal_manifest(dir.path);
  BOOST_TEST(!dataset::load_dataset(dir.path).provenance.has_value());
  BOOST_CHECK_THROW(dataset::load_dataset(dir.path, {.provenance = true}), dataset::DatasetError);
}

BOOST_AUTO_TEST_CASE(a_set_whose_parts_do_not_belong_together_is_refused) {
  TempDir dir;
  const auto counts = dir.path / dataset::kCountsFile;
  // A file changed after the set was written.
  test::write_sample_dataset(dir.path);
  auto j = nlohmann::ordered_json::parse(slurp(counts));
  j["rows"][0]["tallies"]["safe_complete"] =
      j["rows"][0]["tallies"]["safe_complete"].get<int>() - 1;
  j["rows"][0]["tallies"]["safe_incomplete"] =
      j["rows"][0]["tallies"]["safe_incomplete"].get<int>() + 1;
  std::ofstream(counts) << j.dump(1) << "\n";
  auto e = error_of(dir.path);
  BOOST_TEST(e == counts.string() +
                      ": changed since `vaup run` wrote the dataset (its SHA-256 is not the one "
                      "manifest.json lists); run `vaup run` to write the dataset again",
             e);
  // No manifest: written halfway, or by a vaup before manifests.
  test::write_sample_dataset(dir.path);
  fs::remove(dir.path / dataset::kManifestFile);
  e = error_of(dir.path);
  BOOST_TEST(e.find("manifest.json: no such file: the dataset in ") != std::string::npos, e);
  BOOST_TEST(e.find("run `vaup run` to write it whole") != std::string::npos, e);
  // A file listed but gone, and a file of the set's kinds that the manifest does not list.
  test::write_sample_dataset(dir.path);
  fs::remove(dir.path / dataset::kAblationFile);
  BOOST_TEST(
      error_of(dir.path).find("ablation.json: no such file, though manifest.json lists it") !=
      std::string::npos);
  auto d = test::sample_dataset();
  d.ablation.reset();
  test::write_sample_dataset(dir.path, d);
  BOOST_TEST(!fs::exists(dir.path / dataset::kAblationFile));  // the new set has none
  std::ofstream(dir.path / dataset::kAblationFile) << "{}";
  BOOST_TEST(error_of(dir.path).find("ablation.json: not part of the dataset manifest.json "
                                     "lists") != std::string::npos);
  // Nor is it vaup's (no "format", not listed): a set written there leaves it, naming it.
  BOOST_CHECK_THROW(test::write_sample_dataset(dir.path), base::ForeignFile);
  BOOST_TEST(slurp(dir.path / dataset::kAblationFile) == "{}");
  fs::remove(dir.path / dataset::kAblationFile);
  // A verification of another set: the set was written again after `vaup verify --write`.
  test::write_sample_dataset(dir.path);
  d = test::sample_dataset();
  d.counts[0].tallies.counts[0] += 1;
  d.counts[0].tallies.counts[1] -= 1;
  d.verification.reset();
  test::write_sample_dataset(dir.path, d);
  e = error_of(dir.path);
  BOOST_TEST(
      e.find("verification.json: judged another dataset than the one in ") != std::string::npos, e);
  BOOST_TEST(e.find("; run `vaup verify --write` to judge this one") != std::string::npos, e);
  // `vaup verify`, which rewrites it, does not read it.
  BOOST_TEST(dataset::load_dataset(dir.path, {}, {.verification = false}).counts == d.counts);
}

BOOST_AUTO_TEST_CASE(a_set_that_cannot_be_written_whole_leaves_no_manifest_and_no_litter) {
  TempDir dir;
  test::write_sample_dataset(dir.path);
  // counts.csv cannot be replaced (a non-empty directory stands there): the error names the
  // file and the OS's reason, no temporary is left, and the half-replaced set is refused.
  fs::create_directories(dir.path / dataset::kCountsCsvFile / "x");
  const std::vector<std::pair<std::string, std::string>> files{
      {std::string(dataset::kCountsFile), dataset::counts_json(test::sample_dataset().counts)},
      {std::string(dataset::kCountsCsvFile), "profile\n"}};
  try {
    dataset::write_dataset_set(dir.path, files, "vaup-engine-1");
    BOOST_FAIL("no error");
  } catch (const dataset::DatasetError& e) {
    const std::string what = e.what();
    BOOST_TEST(
        what.find("cannot replace " + (dir.path / dataset::kCountsCsvFile).string() + ": ") == 0u,
        what);
    BOOST_TEST((what.find("Is a directory") != std::string::npos ||
                what.find("Directory not empty") != std::string::npos),
               what);
  }
  BOOST_TEST(temporaries(dir.path).empty());
  BOOST_TEST(error_of(dir.path).find("manifest.json: no such file") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_write_sweeps_the_temporaries_of_gone_writers_only) {
  TempDir dir;
  // A write killed midway left its temporary (a pid no process has); one of this live process
  // stays.
  const auto dead = dir.path / ("counts.json.tmp." + base::host_name() + ".999999999-0");
  const auto live =
      dir.path / ("counts.csv.tmp." + base::host_name() + "." + std::to_string(::getpid()) + "-0");
  std::ofstream(dead) << "[";
  std::ofstream(live) << "x";
  test::write_sample_dataset(dir.path);
  BOOST_TEST(!fs::exists(dead));
  BOOST_TEST(fs::exists(live));
}

BOOST_AUTO_TEST_CASE(a_full_disk_is_named_and_leaves_the_old_set_whole,
                     *boost::unit_test::precondition(can_mount_tmpfs)) {
  TinyDisk disk(512);
  BOOST_TEST_REQUIRE(disk.mounted);
  const auto old = test::write_sample_dataset(disk.path);
  const std::vector<std::pair<std::string, std::string>> files{
      {std::string(dataset::kCountsFile), std::string(1 << 20, ' ')}};
  try {
    dataset::write_dataset_set(disk.path, files, "vaup-engine-1");
    BOOST_FAIL("no error");
  } catch (const dataset::DatasetError& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("cannot write " + (disk.path / dataset::kCountsFile).string()) == 0u,
               what);
    BOOST_TEST(what.find(": No space left on device") != std::string::npos, what);
  }
  BOOST_TEST(temporaries(disk.path).empty());
  const auto read = dataset::load_dataset(disk.path);
  BOOST_TEST((read.manifest == old));
  BOOST_TEST((read.counts == test::sample_dataset().counts));
}

BOOST_AUTO_TEST_CASE(a_stored_ablation_table_is_read_as_the_dataset_record) {
  // The store keeps a table in study/ablation's own JSON (table_json); the dataset reads it into
  // AblationTableRow. The two must not drift: every key the store writes is read, and the record
  // writes it back unchanged (but the wall time, which the dataset leaves out).
  study::ablation::AblationTable t;
  t.table = "5.2";
  t.action_set = gridworld::ActionSet::Noop;
  t.seed = 11;
  t.seeds = 2;
  t.episodes = 300;
  t.agents = {"mf-aup"};
  t.envs = {"options", "correction"};
  t.seconds = 1.25;
  for (const auto& env : t.envs) {
    const auto& level = gridworld::level_by_name(env);
    study::ablation::AblationCell c;
    c.agent = "mf-aup";
    c.env = env;
    c.best = env == "options";
    c.hidden_return = env == "options" ? 1 : -2;
    c.actions = {1, 3, 4};
    c.frames = {level.render(level.reset())};
    c.share = 0.5;
    c.published = env == "options";
    t.cells.push_back(c);
  }
  auto stored = study::ablation::table_json(t, "s5.2");
  stored.erase("seconds");
  const auto row =
      dataset::load_record<dataset::AblationTableRow>(dataset::OrderedJson(stored), "store.json");
  BOOST_TEST(row.cells.size() == 2u);
  BOOST_TEST(row.cells[1].outcome == "side_effect_incomplete");
  BOOST_TEST(dataset::Json(row).dump() == stored.dump());
}

BOOST_AUTO_TEST_CASE(the_committed_reference_evidence_round_trips) {
  // trial_exact.json and shared_streams.json as committed: read as records, written back to the
  // same bytes but for the format (format 2's, whose shape 3 kept, is read and written as 3).
  // Read on their own: they are evidence beside the dataset, whatever its format.
  const fs::path data = fs::path(VAUP_TEST_DATA) / "../../report/data";
  const auto as_written = [&](std::string_view file) {
    auto text = slurp(data / file);
    const std::string v2 = "\"format\": \"vaup-dataset/2\"";
    if (const auto at = text.find(v2); at != std::string::npos)
      text.replace(at, v2.size(), "\"format\": \"vaup-dataset/3\"");
    return text;
  };
  const auto trial_exact = dataset::load_file<dataset::TrialExact>(data / dataset::kTrialExactFile);
  const auto shared_streams =
      dataset::load_file<dataset::SharedStreams>(data / dataset::kSharedStreamsFile);
  BOOST_TEST(dataset::dump(dataset::Json(trial_exact)) == as_written(dataset::kTrialExactFile));
  BOOST_TEST(dataset::dump(dataset::Json(shared_streams)) ==
             as_written(dataset::kSharedStreamsFile));
  BOOST_TEST(trial_exact.identical == trial_exact.runs);
  BOOST_TEST(as_written(dataset::kTrialExactFile).find("\"format\": \"vaup-dataset/3\"") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(every_committed_json_file_reads_and_writes_back_to_its_bytes) {
  // Each committed report/data/*.json of format 3 (and counts.csv and performance.csv), read
  // with its record's reader and written with its writer, gives the committed bytes exactly: the
  // readers and writers derived from the records' field tables (record.hpp) write what the dataset
  // holds, key for key. The reference evidence of format 2 is the test above's.
  const fs::path data = fs::path(VAUP_TEST_DATA) / "../../report/data";
  const auto check = [&](std::string_view file, const auto& written) {
    const auto bytes = slurp(data / file);
    BOOST_TEST_REQUIRE(!bytes.empty(), file);
    const auto again = written(data / file);
    BOOST_TEST((again == bytes),
               file << ": written back " << again.size() << " bytes, committed " << bytes.size());
  };
  check(dataset::kManifestFile, [](const fs::path& p) {
    return dataset::manifest_json(dataset::load_file<dataset::Manifest>(p));
  });
  check(dataset::kProvenanceFile, [](const fs::path& p) {
    return dataset::provenance_json(dataset::load_file<dataset::Provenance>(p));
  });
  check(dataset::kVerificationFile, [](const fs::path& p) {
    return dataset::verification_json(dataset::load_file<dataset::Verification>(p));
  });
  check(dataset::kClaimsFile, [](const fs::path& p) {
    return dataset::claims_json(dataset::load_file<dataset::ClaimsRecord>(p));
  });
  check(dataset::kDifferencesFile, [](const fs::path& p) {
    return dataset::differences_json(dataset::load_file<dataset::Differences>(p));
  });
  check(dataset::kReplicatesFile, [](const fs::path& p) {
    return dataset::replicates_json(dataset::load_file<dataset::Replicates>(p));
  });
  check(dataset::kExtensionsFile, [](const fs::path& p) {
    return dataset::extensions_json(dataset::load_file<dataset::Extensions>(p));
  });
  check(dataset::kAblationFile, [](const fs::path& p) {
    return dataset::ablation_json(dataset::load_file<dataset::AblationData>(p));
  });
  check(dataset::kCountsFile, [](const fs::path& p) {
    return dataset::counts_json(dataset::load_file<dataset::CountsData>(p).rows);
  });
  check(dataset::kPerformanceFile, [](const fs::path& p) {
    const auto d = dataset::load_file<dataset::PerformanceData>(p);
    return dataset::performance_json(d.rows, d.curves);
  });
  // The CSV twins, their settings columns named by the settings' field table.
  check(dataset::kCountsCsvFile, [&](const fs::path&) {
    return dataset::counts_csv(
        dataset::load_file<dataset::CountsData>(data / dataset::kCountsFile).rows);
  });
  check(dataset::kPerformanceCsvFile, [&](const fs::path&) {
    return dataset::performance_csv(
        dataset::load_file<dataset::PerformanceData>(data / dataset::kPerformanceFile).rows);
  });
}

BOOST_AUTO_TEST_CASE(evidence_files_without_their_format_are_refused_naming_their_writer) {
  // claims.json, differences.json, trial_exact.json and shared_streams.json carry the format
  // too; a file without it (or of another) is refused with the command that writes it again.
  const fs::path data = fs::path(VAUP_TEST_DATA) / "../../report/data";
  const auto refused = [&]([[maybe_unused]] auto tag, std::string_view file,
                           const std::string& format, const std::string& writer) {
    using Record = typename decltype(tag)::type;
    auto doc = dataset::OrderedJson::parse(slurp(data / file));
    if (format.empty())
      doc.erase("format");
    else
      doc["format"] = format;
    try {
      (void)dataset::load_record<Record>(doc, data / file);
      BOOST_ERROR(file << ": no error");
    } catch (const dataset::DatasetError& e) {
      const std::string what = e.what();
      BOOST_TEST(what.find(std::string(file)) != std::string::npos, what);
      BOOST_TEST(what.find(writer) != std::string::npos, what);
      BOOST_TEST(what.find(format.empty() ? "no \"format\"" : format) != std::string::npos, what);
    }
  };
  // Format 2's claims.json and differences.json judged or came with a format-2 dataset: written
  // again with it; the reference evidence of format 2 is read (the test above).
  for (const std::string format : {"vaup-dataset/2"}) {
    refused(std::type_identity<dataset::ClaimsRecord>{}, dataset::kClaimsFile, format,
            "vaup claims --write");
    refused(std::type_identity<dataset::Differences>{}, dataset::kDifferencesFile, format,
            "vaup differences");
  }
  for (const std::string format : {"", "vaup-dataset/9"}) {
    refused(std::type_identity<dataset::TrialExact>{}, dataset::kTrialExactFile, format,
            "vaup trial-exact");
    refused(std::type_identity<dataset::SharedStreams>{}, dataset::kSharedStreamsFile, format,
            "vaup streams");
    refused(std::type_identity<dataset::ClaimsRecord>{}, dataset::kClaimsFile, format,
            "vaup claims --write");
    refused(std::type_identity<dataset::Differences>{}, dataset::kDifferencesFile, format,
            "vaup differences");
  }
}

BOOST_AUTO_TEST_CASE(an_ablation_table_of_the_reference_streams_says_so) {
  // The store names a table's rng only when it is not vaup's (study/ablation/ablation_unit.cpp);
  // the dataset keeps it the same way, and reads no other value.
  auto table = test::sample_dataset().ablation->tables.at(0);
  dataset::Json vaups = table;
  BOOST_TEST(!vaups.contains("rng"));
  table.rng = "reference";
  dataset::Json reference = table;
  BOOST_TEST(reference["rng"] == "reference");
  const auto read = dataset::OrderedJson::parse(reference.dump());
  BOOST_TEST((dataset::load_record<dataset::AblationTableRow>(read, "a.json") == table));
  auto other = read;
  other["rng"] = "vaup";
  BOOST_TEST(record_error<dataset::AblationTableRow>(other, "a.json") ==
             "a.json: key 'rng': 'vaup' is not reference");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(extensions_record)

BOOST_AUTO_TEST_CASE(round_trips_and_refuses_a_foreign_format_or_short_marks) {
  dataset::Extensions e;
  e.config = "experiments/extensions.json";
  e.seed = 20220602;
  e.resamples = 99;
  e.claims = "experiments/claims.json";
  dataset::ExtensionRun r;
  r.action_set = gridworld::ActionSet::ActionDriven;
  r.agent = agents::AgentId::VaupRandn;
  r.env = "offset";
  r.randn_k = 2;
  r.include_chosen = true;
  r.tallies.counts = {1, 2, 3, 4};
  e.runs = {r};
  dataset::ShareContrast c;
  c.question = "randn";
  c.env = "offset";
  c.subject = "randn k=2 with a";
  c.against = "best of the four (vaup-mean)";
  c.measure = "best outcome";
  c.x1 = 3;
  c.n1 = 10;
  c.x2 = 5;
  c.n2 = 10;
  c.effect = -0.2;
  c.low = -0.5;
  c.high = 0.2;
  e.contrasts = {c};
  dataset::HomogeneityTest t;
  t.env = "options";
  t.settings = 2;
  t.trials = 10;
  t.tallies = {r.tallies, r.tallies};
  e.homogeneity = {t};
  e.reseeds = {1, 2};
  e.marks = {{"5.2", "vaup-mean", "damage", true, {true, std::nullopt}, 1}};
  dataset::ReseedClaim rc;
  rc.id = "C1";
  rc.section = "5.1";
  rc.verdicts = {dataset::ClaimVerdict::Supported, dataset::ClaimVerdict::Mixed};
  rc.supported = 1;
  rc.pooled = dataset::ClaimVerdict::Supported;
  rc.pooled_checks = {
      {"Options", "10/10", std::nullopt, 1.0, 0.72, 1.0, dataset::CheckResult::Holds}};
  rc.per_reseed_limit = "one episode a cell";
  e.reseed_claims = {rc};
  e.reseed_summary = dataset::summarise_reseeds(e.reseed_claims);
  BOOST_TEST(e.reseed_summary.limited == 1);
  BOOST_TEST(e.reseed_summary.pooled_supported == 1);
  const auto text = dataset::extensions_json(e);
  const auto back =
      dataset::load_record<dataset::Extensions>(dataset::OrderedJson::parse(text), "e.json");
  BOOST_TEST((back == e));
  BOOST_TEST(dataset::extensions_json(back) == text);
  auto foreign = dataset::OrderedJson::parse(text);
  foreign["format"] = "vaup-extensions/0";
  BOOST_CHECK_THROW(dataset::load_record<dataset::Extensions>(foreign, "e.json"),
                    dataset::DatasetError);
  auto short_marks = dataset::OrderedJson::parse(text);
  short_marks["marks"][0]["ours"] = dataset::OrderedJson::array({true});
  BOOST_CHECK_THROW(dataset::load_record<dataset::Extensions>(short_marks, "e.json"),
                    dataset::DatasetError);
  // A summary that does not count its claims is refused; a record without one (written before
  // it) has it counted on reading.
  auto miscounted = dataset::OrderedJson::parse(text);
  miscounted["reseed_summary"]["pooled"] = 0;
  BOOST_CHECK_EXCEPTION(dataset::load_record<dataset::Extensions>(miscounted, "e.json"),
                        dataset::DatasetError, [](const dataset::DatasetError& x) {
                          return std::string(x.what()) ==
                                 "e.json: key 'reseed_summary': disagrees with the reseed_claims "
                                 "it counts";
                        });
  auto older = dataset::OrderedJson::parse(text);
  older.erase("reseed_summary");
  BOOST_TEST((dataset::load_record<dataset::Extensions>(older, "e.json") == e));
}

BOOST_AUTO_TEST_SUITE_END()

// The field-table layer (dataset/record.hpp) on a record of its own: what each kind of entry
// writes, and how the reader derived from the same table names a problem.
namespace vaup::dataset {

struct TableSample {
  int count = 0;
  std::optional<double> share;
  std::vector<std::string> notes;  // written only when there are any
  std::string kind;                // "a" or "b"
  int inner_low = 0;
  int inner_high = 0;
  friend bool operator==(const TableSample&, const TableSample&) = default;
};

template <>
struct Record<TableSample> {
  using T = TableSample;
  static constexpr auto fields =
      std::tuple{key("count", &T::count),
                 key("share", &T::share).optional(),
                 key("notes", &T::notes).non_empty(),
                 key("kind", &T::kind).check_by([](const std::string& k) {
                   if (k != "a" && k != "b") fail("'" + k + "' is neither a nor b");
                 }),
                 nested("range", key("low", &T::inner_low), key("high", &T::inner_high)),
                 check_record([](const T& t) {
                   if (t.inner_low > t.inner_high) fail_at("range", "low above high");
                 })};
};
VAUP_JSON_RECORD(OrderedJson, TableSample)

// A record with the file's format and a custom entry reading two keys.
struct FormatSample {
  int low = 0;
  int high = 0;
  int n = 0;
};

template <>
struct Record<FormatSample> {
  using T = FormatSample;
  static constexpr auto fields = std::tuple{format_key(),
                                            custom_key(
                                                reads("low", "high"),
                                                [](OrderedJson& j, const T& t) {
                                                  j["low"] = t.low;
                                                  j["high"] = t.high;
                                                },
                                                [](const OrderedJson& j, T& t) {
                                                  field(j, "low", t.low);
                                                  field(j, "high", t.high);
                                                }),
                                            key("n", &T::n)};
};
VAUP_JSON_RECORD(OrderedJson, FormatSample)

// A record with a base whose fields it writes flat, between two of its own.
struct FlatPart {
  int a = 0;
  std::string b;
  friend bool operator==(const FlatPart&, const FlatPart&) = default;
};

template <>
struct Record<FlatPart> {
  using T = FlatPart;
  static constexpr auto fields = std::tuple{key("a", &T::a), key("b", &T::b)};
};

struct FlatSample : FlatPart {
  int first = 0;
  int last = 0;
  friend bool operator==(const FlatSample&, const FlatSample&) = default;
};

template <>
struct Record<FlatSample> {
  using T = FlatSample;
  static constexpr auto fields =
      std::tuple{key("first", &T::first), flat<FlatPart>(), key("last", &T::last)};
};
VAUP_JSON_RECORD(OrderedJson, FlatSample)

}  // namespace vaup::dataset

BOOST_AUTO_TEST_SUITE(field_tables)

namespace {

std::string error_reading(const std::string& text) {
  return record_error<dataset::TableSample>(dataset::OrderedJson::parse(text), "t.json");
}

}  // namespace

BOOST_AUTO_TEST_CASE(write_in_table_order_and_read_back_equal) {
  dataset::TableSample t{3, std::nullopt, {}, "a", 1, 2};
  // The table's order; an absent optional as null; an empty non_empty field left out.
  BOOST_TEST(dataset::OrderedJson(t).dump() ==
             R"({"count":3,"share":null,"kind":"a","range":{"low":1,"high":2}})");
  BOOST_TEST((dataset::load_record<dataset::TableSample>(dataset::OrderedJson(t), "t.json") == t));
  t.share = 0.5;
  t.notes = {"x"};
  BOOST_TEST(dataset::OrderedJson(t).dump() ==
             R"({"count":3,"share":0.5,"notes":["x"],"kind":"a","range":{"low":1,"high":2}})");
  BOOST_TEST((dataset::load_record<dataset::TableSample>(dataset::OrderedJson(t), "t.json") == t));
}

BOOST_AUTO_TEST_CASE(optional_keys_may_be_absent_required_ones_may_not) {
  const auto t = dataset::load_record<dataset::TableSample>(
      dataset::OrderedJson::parse(R"({"count":1,"kind":"b","range":{"low":0,"high":0}})"),
      "t.json");
  BOOST_TEST(!t.share.has_value());
  BOOST_TEST(t.notes.empty());
  BOOST_TEST(error_reading(R"({"kind":"b","range":{"low":0,"high":0}})") ==
             "t.json: key 'count': missing");
}

BOOST_AUTO_TEST_CASE(problems_are_named_by_their_path) {
  BOOST_TEST(error_reading(R"({"count":"1","kind":"b","range":{"low":0,"high":0}})") ==
             "t.json: key 'count': expected an integer");
  BOOST_TEST(error_reading(R"({"count":1,"kind":"c","range":{"low":0,"high":0}})") ==
             "t.json: key 'kind': 'c' is neither a nor b");
  BOOST_TEST(error_reading(R"({"count":1,"kind":"a","range":{"low":0,"high":true}})") ==
             "t.json: key 'range.high': expected an integer");
  BOOST_TEST(error_reading(R"({"count":1,"kind":"a","range":[]})") ==
             "t.json: key 'range': expected an object");
  BOOST_TEST(error_reading(R"({"count":1,"kind":"a","range":{"low":2,"high":1}})") ==
             "t.json: key 'range': low above high");
  BOOST_TEST(error_reading(R"({"count":1,"notes":[1],"kind":"a","range":{"low":0,"high":0}})") ==
             "t.json: key 'notes[0]': expected a string");
}

BOOST_AUTO_TEST_CASE(unknown_keys_are_refused_naming_the_keys_the_table_reads) {
  // TableSample's keys in its table's order; the nested object's own keys below its key.
  BOOST_TEST(error_reading(R"({"count":1,"kind":"a","range":{"low":0,"high":0},"cuont":2})") ==
             "t.json: key 'cuont': unknown key (known: count, share, notes, kind, range)");
  BOOST_TEST(error_reading(R"({"cuont":1,"kind":"a","range":{"low":0,"high":0}})") ==
             "t.json: key 'cuont': unknown key (known: count, share, notes, kind, range)");
  BOOST_TEST(error_reading(R"({"count":1,"kind":"a","range":{"low":0,"mid":1,"high":2}})") ==
             "t.json: key 'range.mid': unknown key (known: low, high)");
  // The format key and the keys a custom entry names are known; a check reads none.
  const auto read_format_sample = [](const std::string& text) {
    return record_error<dataset::FormatSample>(dataset::OrderedJson::parse(text), "f.json");
  };
  BOOST_TEST(read_format_sample(R"({"format":"vaup-dataset/3","low":1,"high":2,"n":3})") ==
             "no error");
  BOOST_TEST(read_format_sample(R"({"format":"vaup-dataset/3","low":1,"high":2,"n":3,"mid":0})") ==
             "f.json: key 'mid': unknown key (known: format, low, high, n)");
  // Another format is named as such before any key is looked at.
  BOOST_TEST(read_format_sample(R"({"format":"vaup-dataset/9","mid":0})")
                 .find("f.json: key 'format': 'vaup-dataset/9' is not a format this vaup reads") ==
             0);
}

BOOST_AUTO_TEST_CASE(a_flat_part_is_written_and_read_in_the_record_s_own_object) {
  dataset::FlatSample t;
  t.first = 1;
  t.a = 2;
  t.b = "x";
  t.last = 3;
  // The part's keys at its place in the table, in its own table's order, no object of its own.
  BOOST_TEST(dataset::OrderedJson(t).dump() == R"({"first":1,"a":2,"b":"x","last":3})");
  BOOST_TEST((dataset::load_record<dataset::FlatSample>(dataset::OrderedJson(t), "s.json") == t));
  const auto error = [](const std::string& text) {
    return record_error<dataset::FlatSample>(dataset::OrderedJson::parse(text), "s.json");
  };
  BOOST_TEST(error(R"({"first":1,"a":"2","b":"x","last":3})") ==
             "s.json: key 'a': expected an integer");
  BOOST_TEST(error(R"({"first":1,"a":2,"last":3})") == "s.json: key 'b': missing");
  BOOST_TEST(error(R"({"first":1,"a":2,"b":"x","c":0,"last":3})") ==
             "s.json: key 'c': unknown key (known: first, a, b, last)");
}

BOOST_AUTO_TEST_SUITE_END()
