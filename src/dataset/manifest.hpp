#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/json_io.hpp"

namespace vaup::dataset {

// manifest.json: which files make up one dataset, each with its SHA-256 and size, and the
// code fingerprint (study/code_fingerprint.hpp) of the store's units they came from. `vaup run`
// writes it last, after every file of the set is in place, so a set written halfway has no
// manifest; a file changed, removed or left over from another run no longer matches it. The id (the
// SHA-256 of the file list as `sha256sum` prints it) is what verification.json names as the dataset
// it judged.
struct ManifestFile {
  std::string name;
  std::string sha256;
  std::uint64_t bytes = 0;
  friend bool operator==(const ManifestFile&, const ManifestFile&) = default;
};

struct Manifest {
  std::string format;            // kManifestFormat
  std::string code_fingerprint;  // of the store's units
  std::vector<ManifestFile> files;
  std::string id;
  friend bool operator==(const Manifest&, const Manifest&) = default;
};

inline constexpr std::string_view kManifestFile = "manifest.json";
inline constexpr std::string_view kManifestFormat = "vaup-manifest/1";

// The files a manifest may list, in the order it lists them: what `vaup run` writes (all of
// them but curves.csv when its suites leave the curves out, "dataset": {"curves": false}).
// (verification.json names the manifest instead; trial_exact.json and shared_streams.json are
// evidence from the thesis's code, written on their own.)
inline constexpr std::string_view kDatasetFiles[] = {
    "counts.json", "counts.csv",    "performance.json", "performance.csv",
    "curves.csv",  "ablation.json", "provenance.json"};

void to_json(OrderedJson& j, const ManifestFile& f);
void from_json(const OrderedJson& j, ManifestFile& f);
void to_json(OrderedJson& j, const Manifest& m);
void from_json(const OrderedJson& j, Manifest& m);

// The manifest of these files' bytes, listed in kDatasetFiles order (a name outside that list is
// a logic error).
Manifest make_manifest(const std::vector<std::pair<std::string, std::string>>& files,
                       std::string code_fingerprint);

std::string manifest_json(const Manifest& m);

// Whether `path`, a file of a dataset directory, is one vaup wrote: listed with its SHA-256 by
// the directory's manifest.json, or known by its content (every JSON file of a dataset is an
// object whose "format" is vaup-dataset/N or vaup-manifest/N, every CSV opens with its
// unit_key column, the codebook with its title). A link, a directory or a device never is.
bool written_by_vaup(const std::filesystem::path& path);

// Throws base::ForeignFile naming the first file where `vaup run` writes its dataset in `dir`
// (manifest.json, kDatasetFiles, the codebook README.md) that vaup did not write: a file or a
// link, and unless `files_and_links_only`, a directory, device or fifo.
void check_dataset_dir(const std::filesystem::path& dir, bool files_and_links_only = false);

// Writes `files` (name, bytes) into `dir` as one set: every file staged first (a failure there
// leaves the old set whole), then the old manifest removed, the files renamed into place, the
// files of the old set that the new one lacks removed, and the new manifest written last.
// Nothing is written before check_dataset_dir passed. Throws DatasetError naming the file and
// the OS's reason, base::ForeignFile for a file there that vaup did not write.
Manifest write_dataset_set(const std::filesystem::path& dir,
                           const std::vector<std::pair<std::string, std::string>>& files,
                           std::string code_fingerprint);

}  // namespace vaup::dataset
