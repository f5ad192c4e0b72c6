#include "dataset/provenance.hpp"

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
      format_key(), key("configs", &T::configs), key("engine", &T::engine),
      key("code_fingerprint", &T::code_fingerprint), key("git_commit", &T::git_commit),
      key("git_dirty", &T::git_dirty).optional(), key("vaup_version", &T::vaup_version).optional(),
      key("units", &T::units), key("trials", &T::trials),
      key("compute_seconds", &T::compute_seconds), key("last_finished", &T::last_finished),
      // Only a partial dataset has them, so a whole
      // one's bytes are as they always were.
      key("sections", &T::sections).non_empty(), key("only", &T::only).non_empty()};
};
VAUP_JSON_RECORD(Json, Provenance)

std::string provenance_json(const Provenance& p) {
  return dump(Json(p));
}

}  // namespace vaup::dataset
