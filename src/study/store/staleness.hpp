#pragma once

#include <map>
#include <string>
#include <string_view>

#include "study/config/unit.hpp"
#include "study/store/result_store.hpp"
#include "study/store/unit_result.hpp"

namespace vaup::study {

// Stale units, found without recomputing everything. A stored unit whose code fingerprint
// (code_fingerprint.hpp) is not the binary's — or that has none, written before fingerprints —
// may hold results the current code would not compute. `vaup run` then reruns a sample: the
// first trial of each such unit (1/trials of its work; its stream does not depend on the other
// trials, so the sample is the same whatever the thread count). Stored aggregates (tallies,
// mean, std) are recomputed from the stored trials with the current code too. When every sample
// of a kind agrees bit for bit with what is stored, its units are re-stamped with the new
// fingerprint; when one differs, every unit of that kind with another fingerprint is stale and
// recomputed.
//
// The kind is the study and the agent ("counts mf-aup"): a change to the penalty shows in the
// units of the penalised agents, and all their units (every section, action set, level and
// setting) are recomputed rather than trusting the samples of the others.
std::string stale_kind(const Unit& unit);

// Kinds a sample found stale under one code fingerprint, kept in the store (.vaup-stale.json)
// so a run stopped before recomputing them, and `vaup status`, know without sampling again.
struct StaleRecord {
  std::string code_fingerprint;
  std::map<std::string, std::string> kinds;  // kind -> what the sample found
};
// The store's record, or an empty one when there is none (or it is unreadable).
StaleRecord load_stale_record(const ResultStore& store);
void save_stale_record(const ResultStore& store, const StaleRecord& record);

enum class Freshness {
  Current,     // computed or re-checked by this code
  Unstamped,   // written before code fingerprints: to be sampled
  Differs,     // another code fingerprint: to be sampled
  FoundStale,  // another fingerprint, and a sample found its kind stale: to be recomputed
};
// `record` is consulted only when it is of `code_fingerprint`.
Freshness freshness_of(const Unit& unit, const UnitResult& result,
                       std::string_view code_fingerprint, const StaleRecord& record);

// Whether a sampled first trial and the aggregates recomputed from the stored trials agree with
// the stored result; when not, `why` says what differs.
bool sample_agrees(const Unit& unit, const UnitResult& stored, const agents::TrialResult& sample,
                   std::string& why);

}  // namespace vaup::study
