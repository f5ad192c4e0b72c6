#pragma once

#include <string>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/store/result_store.hpp"

namespace vaup::study::ablation {

// An ablation table of `seeds` master seeds s, s + 1, ... split into one piece per seed, so the
// seeds can run on different machines. Piece k is the one-seed table of master seed s + k: its
// trials use trial_seed(s + k, ...), exactly the k-th seed's of the whole table, so the table
// assembled from its pieces equals the table run whole (share, marks, episodes, boards).
// Pieces are stored like tables (they are one-seed tables).
std::vector<AblationUnit> seed_pieces(const AblationUnit& table);

// Expected cost of one seed of the table in trial-steps (as study::expected_cost): each level's
// learners trained once (the planners reuse them; planning itself is not counted).
double expected_seed_cost(const AblationUnit& table);

// Runs one piece unless it is stored (or always, with `force`); true when it ran.
bool run_piece(const ResultStore& store, const AblationUnit& piece, int jobs, bool force);

// How many of the table's pieces are stored.
int stored_pieces(const ResultStore& store, const AblationUnit& table);

// The whole table from its stored pieces, or nullopt when a piece is missing or unusable (then
// `problem` names it if it exists but cannot be used). `seconds` is the pieces' sum.
std::optional<nlohmann::json> assemble_from_pieces(const ResultStore& store,
                                                   const AblationUnit& table, std::string& problem);

// When some of the table's pieces are stored (a sharded run was under way), computes the
// missing ones, assembles the table and stores it as the table's result; true when it did.
// With no piece stored it does nothing (the table is cheaper run whole) and returns false.
bool complete_from_pieces(const ResultStore& store, const AblationUnit& table, int jobs);

}  // namespace vaup::study::ablation
