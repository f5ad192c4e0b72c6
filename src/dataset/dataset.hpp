#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dataset/ablation.hpp"
#include "dataset/claims.hpp"
#include "dataset/counts.hpp"
#include "dataset/differences.hpp"
#include "dataset/extensions.hpp"
#include "dataset/manifest.hpp"
#include "dataset/performance.hpp"
#include "dataset/provenance.hpp"
#include "dataset/reference_evidence.hpp"
#include "dataset/replicates.hpp"
#include "dataset/verification.hpp"

namespace vaup::dataset {

// The dataset as read back from a data directory: what `vaup run` collects (counts,
// performance, ablation, provenance) and, once `vaup verify --write` ran, the verification.
struct Dataset {
  std::filesystem::path dir;
  Manifest manifest;  // every file of the set below was read against it
  std::vector<CountsRow> counts;
  std::optional<std::vector<PerformanceRow>> performance;  // nullopt: no performance.json
  std::optional<AblationData> ablation;                    // nullopt: no ablation.json
  std::optional<Provenance> provenance;                    // nullopt: no provenance.json
  std::optional<Verification> verification;                // nullopt: no verification.json
  // performance.json's rows carry their curves (and the set has curves.csv); false: written
  // with "dataset": {"curves": false}.
  bool performance_curves = true;
  // Evidence from runs of the thesis code (`vaup trial-exact --out`, `vaup streams --out`).
  std::optional<TrialExact> trial_exact;
  std::optional<SharedStreams> shared_streams;
  // The thesis's claims judged (`vaup claims --write`).
  std::optional<ClaimsRecord> claims;
  // Each text-versus-code difference on its own (`vaup differences --out`).
  std::optional<Differences> differences;
  // The chapter "Beyond the thesis" (`vaup extensions --write`).
  std::optional<Extensions> extensions;
  // Settings shown by more than one table, their runs compared (`vaup replicates --write`).
  std::optional<Replicates> replicates;
};

// Which files must be there; counts.json always must.
struct Required {
  bool performance = false;
  bool ablation = false;
  bool provenance = false;
  bool verification = false;
};

// Which files to read at all (a file not read is not judged: `vaup verify` reads no
// verification.json, so a stale one cannot stop its own rewrite).
struct Wanted {
  bool performance = true;
  bool ablation = true;
  bool provenance = true;
  bool verification = true;
  bool reference_evidence = true;  // trial_exact.json and shared_streams.json
  bool claims = true;              // claims.json
};

// Reads every wanted file of the dataset in `dir` that is there, each checked against
// manifest.json (a set written halfway, a file changed since or one left from another run is
// refused), and verification.json only when it judged this very set. Throws DatasetError naming
// the file, and the key path of anything missing, malformed, of the wrong type or not a known
// id, and what to run.
Dataset load_dataset(const std::filesystem::path& dir, const Required& required = {},
                     const Wanted& wanted = {});

}  // namespace vaup::dataset
