#include "dataset/provenance.hpp"

#include "dataset/codebook_columns.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"

namespace vaup::dataset {

template <>
struct Record<ConfigRef> {
  using T = ConfigRef;
  static constexpr auto fields =
      std::tuple{key("file", &T::file), key("name", &T::name),
                 key("hash", &T::hash), key("profile", &T::profile).read_by(&read_profile),
                 key("seed", &T::seed), key("overrides", &T::overrides).non_empty()};
};
VAUP_JSON_RECORD(Json, ConfigRef)

template <>
struct Record<Provenance> {
  using T = Provenance;
  static constexpr auto fields = std::tuple{
      format_key(),
      key("configs", &T::configs)
          .key_doc(
              "per suite config: `file` (as given), `name`, `hash` (FNV-1a of its bytes, 16 hex "
              "digits), `profile`, `seed`, and `overrides` (the `--set KEY=VALUE` applied on "
              "top, value as JSON; present only when there were any)"),
      key("engine", &T::engine)
          .key_doc("the engine version every unit key names (`vaup-engine-1`)"),
      key("code_fingerprint", &T::code_fingerprint)
          .key_doc("of the code that computed or last re-checked every unit"),
      key("git_commit", &T::git_commit)
          .key_doc("the commit (12 hex digits, embedded at build time) of the build that wrote "
                   "this dataset in a run that computed or re-checked units; a cached rerun keeps "
                   "the previous value. Each unit file names its own build (`build`); units "
                   "computed earlier may come from older builds. `unknown` for a build outside a "
                   "git work tree"),
      key("git_dirty", &T::git_dirty)
          .optional()
          .key_doc("that build's tracked files outside `report/` differed from its commit"),
      key("vaup_version", &T::vaup_version)
          .optional()
          .key_doc("that build's version (`vaup --version`)"),
      key("units", &T::units).key_doc("units of the suites found in the store"),
      key("trials", &T::trials).key_doc("their trials"),
      key("compute_seconds", &T::compute_seconds).key_doc("their compute time, summed"),
      key("last_finished", &T::last_finished)
          .key_doc("when the last one finished, ISO 8601 UTC; empty when none ran"),
      // Only a partial dataset has them, so a whole
      // one's bytes are as they always were.
      key("sections", &T::sections)
          .non_empty()
          .key_doc("present only in a partial dataset (a `vaup run --section` whose section is "
                   "complete while others are still to run): the section ids it holds, whose "
                   "units and trials the counts above are"),
      key("only", &T::only)
          .non_empty()
          .key_doc("present only in a partial dataset of one kind of work (a `vaup run --only` "
                   "whose units are complete while others are still to run): `counts` "
                   "(counts.json's rows; performance.json and ablation.json empty), "
                   "`performance` (the performance rows and their units) or `ablation` (the "
                   "tables; no units)")};
};
VAUP_JSON_RECORD(Json, Provenance)

std::vector<KeyDoc> provenance_key_docs() {
  return key_docs<Provenance>();
}

std::string provenance_json(const Provenance& p) {
  return dump(Json(p));
}

}  // namespace vaup::dataset
