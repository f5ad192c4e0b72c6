# The codebook's prose, embedded so every dataset directory `vaup run` writes gets the codebook
# (codebook.hpp); its column tables are filled in from the CSVs' column entries and its key
# tables from the JSON records' key entries (codebook_columns.hpp). Editing it reconfigures.
# report/data/README.md is the codebook as derived (tests/codebook_test.cpp checks it; the
# `codebook` target below writes it).
set(VAUP_CODEBOOK_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/codebook.md.in)
file(READ ${VAUP_CODEBOOK_SOURCE} VAUP_CODEBOOK_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VAUP_CODEBOOK_SOURCE})
configure_file(codebook.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/codebook.cpp @ONLY)

# The dataset's files, one record type per file, and the collection of the dataset from a unit
# store; every dataset/*.cpp but the codebook's own writer (below) belongs to the library.
file(GLOB VAUP_DATASET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER VAUP_DATASET_SOURCES EXCLUDE REGEX "/codebook_main\\.cpp$")
add_library(vaup_dataset STATIC ${VAUP_DATASET_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/codebook.cpp)
target_link_libraries(vaup_dataset PUBLIC vaup_study vaup_ablation vaup_plan nlohmann_json::nlohmann_json
                                          fmt::fmt)
vaup_build_fast(vaup_dataset PCH vaup_pch UPPER)

# `cmake --build build --target codebook` writes the codebook as this build derives it into the
# committed dataset directories (report/data, report/data/extensions-full), as `vaup run` would,
# after an edit of codebook.md.in, of a CSV column's doc() or of a JSON key's key_doc(); built
# only for it.
add_executable(vaup_codebook EXCLUDE_FROM_ALL codebook_main.cpp)
target_link_libraries(vaup_codebook PRIVATE vaup_dataset)
add_custom_target(
  codebook
  COMMAND vaup_codebook ${PROJECT_SOURCE_DIR}/report/data
  COMMAND vaup_codebook ${PROJECT_SOURCE_DIR}/report/data/extensions-full
  COMMENT "Writing the committed datasets' README.md, the codebook as derived")
