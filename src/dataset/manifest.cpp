#include "dataset/manifest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>

#include "base/atomic_file.hpp"
#include "base/owned_file.hpp"
#include "base/sha256.hpp"
#include "dataset/codebook.hpp"
#include "dataset/codebook_columns.hpp"
#include "dataset/record.hpp"

namespace vaup::dataset {

namespace {

std::size_t rank_of(std::string_view name) {
  const auto* at = std::find(std::begin(kDatasetFiles), std::end(kDatasetFiles), name);
  return static_cast<std::size_t>(at - std::begin(kDatasetFiles));
}

bool is_dataset_file(std::string_view name) {
  return rank_of(name) < std::size(kDatasetFiles);
}

std::string id_of(const std::vector<ManifestFile>& files) {
  std::string listing;
  for (const auto& f : files) listing += fmt::format("{}  {}\n", f.sha256, f.name);
  return base::sha256_hex(listing);
}

bool is_hex_digest(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

template <>
struct Record<ManifestFile> {
  using T = ManifestFile;
  static constexpr auto fields =
      std::tuple{key("name", &T::name).check_by([](const std::string& name) {
                   if (!is_dataset_file(name))
                     fail(fmt::format("'{}' is not a dataset file", name));
                 }),
                 key("sha256", &T::sha256).check_by([](const std::string& digest) {
                   if (!is_hex_digest(digest)) fail("expected 64 lowercase hex digits");
                 }),
                 key("bytes", &T::bytes)};
};
VAUP_JSON_RECORD(OrderedJson, ManifestFile)

template <>
struct Record<Manifest> {
  using T = Manifest;
  static constexpr auto fields = std::tuple{
      key("format", &T::format)
          .check_by([](const std::string& format) {
            if (format != kManifestFormat)
              fail(fmt::format("'{}' is not {}", format, kManifestFormat));
          })
          .key_doc("`vaup-manifest/1`"),
      key("code_fingerprint", &T::code_fingerprint).key_doc("of the store's units"),
      key("files", &T::files)
          .check_by([](const std::vector<ManifestFile>& files) {
            for (std::size_t i = 1; i < files.size(); ++i)
              if (rank_of(files[i - 1].name) >= rank_of(files[i].name))
                fail(fmt::format("'{}' is listed twice or out of order", files[i].name));
          })
          .key_doc("per file of the set: `name`, `sha256` (64 hex digits), `bytes`"),
      key("id", &T::id)
          .key_doc("the SHA-256 of the file list as `sha256sum` prints it: the dataset's id"),
      check_record([](const Manifest& m) {
        if (m.id != id_of(m.files)) fail_at("id", "is not the SHA-256 of the file list");
      })};
};
VAUP_JSON_RECORD(OrderedJson, Manifest)

std::vector<KeyDoc> manifest_key_docs() {
  return key_docs<Manifest>();
}

Manifest make_manifest(const std::vector<std::pair<std::string, std::string>>& files,
                       std::string code_fingerprint) {
  Manifest m;
  m.format = kManifestFormat;
  m.code_fingerprint = std::move(code_fingerprint);
  for (const auto& [name, bytes] : files) {
    if (!is_dataset_file(name)) throw std::logic_error(name + " is not a dataset file");
    m.files.push_back({name, base::sha256_hex(bytes), bytes.size()});
  }
  std::sort(m.files.begin(), m.files.end(),
            [](const auto& a, const auto& b) { return rank_of(a.name) < rank_of(b.name); });
  m.id = id_of(m.files);
  return m;
}

std::string manifest_json(const Manifest& m) {
  return dump(OrderedJson(m));
}

namespace {

// The codebook's title line, of every format so far ("# The vaup dataset — codebook (format").
constexpr std::string_view kCodebookTitle = "# The vaup dataset \u2014 codebook";
// What a file read for its content may hold at most (the thesis suite's largest is 3.3 MB).
constexpr std::size_t kReadLimit = std::size_t{1} << 30;

bool listed_by_manifest(const std::filesystem::path& path, const std::string& bytes) {
  const auto text = base::read_head(path.parent_path() / kManifestFile, std::size_t{1} << 20);
  if (!text) return false;
  const auto j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object() || !j.contains("files") || !j["files"].is_array()) return false;
  const std::string name = path.filename().string();
  for (const auto& f : j["files"])
    if (f.is_object() && f.value("name", "") == name &&
        f.value("sha256", "") == base::sha256_hex(bytes))
      return true;
  return false;
}

}  // namespace

bool written_by_vaup(const std::filesystem::path& path) {
  const auto bytes = base::read_head(path, kReadLimit);
  if (!bytes) return false;
  const std::string name = path.filename().string();
  if (name == kCodebookFile) return bytes->starts_with(kCodebookTitle);
  if (name.ends_with(".csv") && bytes->starts_with("unit_key,")) return true;
  if (name.ends_with(".json")) {
    const auto j = nlohmann::json::parse(*bytes, nullptr, false);
    if (j.is_object() && j.contains("format") && j["format"].is_string()) {
      const auto format = j["format"].get<std::string>();
      if (format.starts_with("vaup-dataset/") || format.starts_with("vaup-manifest/")) return true;
    }
  }
  return listed_by_manifest(path, *bytes);
}

void check_dataset_dir(const std::filesystem::path& dir, bool files_and_links_only) {
  std::vector<std::string> names{std::string(kManifestFile), std::string(kCodebookFile)};
  for (auto n : kDatasetFiles) names.emplace_back(n);
  for (const auto& n : names) {
    const auto kind = base::entry_kind(dir / n);
    if (files_and_links_only && kind != base::EntryKind::Regular && kind != base::EntryKind::Link)
      continue;
    base::check_replaceable(dir / n, written_by_vaup, "vaup run");
  }
}

Manifest write_dataset_set(const std::filesystem::path& dir,
                           const std::vector<std::pair<std::string, std::string>>& files,
                           std::string code_fingerprint) {
  const Manifest manifest = make_manifest(files, std::move(code_fingerprint));
  try {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw std::runtime_error(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
    // A directory where a file goes cannot be renamed over: it fails below, naming the OS's
    // reason, and the old set is refused as half-written.
    check_dataset_dir(dir, true);
    // Temporaries of an earlier write killed midway (their writers gone) are litter.
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const auto name = entry.path().filename().string();
      const auto owner = base::temp_owner(name);
      const bool ours = std::any_of(std::begin(kDatasetFiles), std::end(kDatasetFiles),
                                    [&](std::string_view f) { return name.starts_with(f); }) ||
                        name.starts_with(kManifestFile);
      std::error_code ignored;
      if (owner && ours &&
          entry.symlink_status(ignored).type() == std::filesystem::file_type::regular &&
          base::temp_owner_gone(entry.path(), *owner))
        std::filesystem::remove(entry.path(), ignored);
    }
    std::vector<base::StagedFile> staged;
    staged.reserve(files.size() + 1);
    for (const auto& [name, bytes] : files) staged.emplace_back(dir / name, bytes);
    base::StagedFile manifest_file(dir / kManifestFile, manifest_json(manifest));
    // From here the directory holds no manifest until the new set is complete.
    if (::unlink((dir / kManifestFile).c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error(fmt::format("cannot remove {}: {}", (dir / kManifestFile).string(),
                                           std::strerror(errno)));
    for (auto& f : staged) f.commit();
    for (auto name : kDatasetFiles)
      if (std::none_of(files.begin(), files.end(), [&](const auto& f) { return f.first == name; }))
        base::remove_if_ours(dir / name, written_by_vaup);
    manifest_file.commit();
  } catch (const base::ForeignFile&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw DatasetError(e.what());
  }
  return manifest;
}

}  // namespace vaup::dataset
