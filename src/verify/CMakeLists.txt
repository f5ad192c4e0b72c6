# Statistics and verdicts: the dataset judged against the published tables.
add_library(vaup_verify STATIC
  statistics.cpp
  claim_statistics.cpp
  claim_spec.cpp
  claims.cpp
  differences.cpp
  verification.cpp)
target_link_libraries(vaup_verify PUBLIC vaup_dataset vaup_published fmt::fmt Boost::headers)
