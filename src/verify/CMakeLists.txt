# Statistics and verdicts: the dataset judged against the published tables.
add_library(vaup_verify STATIC
  equivalence.cpp
  global_test.cpp
  reference_traces.cpp
  raw_trials.cpp
  statistics.cpp
  transcription.cpp
  claim_statistics.cpp
  claim_spec.cpp
  claims.cpp
  differences.cpp
  extensions.cpp
  extensions_reseeds.cpp
  replicates.cpp
  verification.cpp
  verification_ablation.cpp
  verification_performance.cpp)
target_link_libraries(vaup_verify PUBLIC vaup_dataset vaup_published vaup_mdp fmt::fmt Boost::headers)
vaup_build_fast(vaup_verify PCH vaup_pch UPPER)
