# Statistics and verdicts: the dataset judged against the published tables.
# One file a job; every verify/*.cpp belongs to the library.
file(GLOB VAUP_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vaup_verify STATIC ${VAUP_VERIFY_SOURCES})
target_link_libraries(vaup_verify PUBLIC vaup_dataset vaup_published vaup_mdp fmt::fmt Boost::headers)
vaup_build_fast(vaup_verify PCH vaup_pch UPPER)
