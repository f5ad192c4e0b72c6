#include "dataset/transcription.hpp"

#include "dataset/record.hpp"

namespace vaup::dataset {

template <>
struct Record<TranscriptionCell> {
  using T = TranscriptionCell;
  static constexpr auto fields =
      std::tuple{key("table", &T::table), key("row", &T::row), key("column", &T::column),
                 key("printed", &T::printed), key("raw", &T::raw)};
};
VAUP_JSON_RECORD(OrderedJson, TranscriptionCell)

template <>
struct Record<Transcription> {
  using T = Transcription;
  static constexpr auto fields =
      std::tuple{key("file", &T::file),
                 key("publication", &T::publication),
                 key("commits", &T::commits),
                 key("stored_columns", &T::stored_columns),
                 key("tally_tables", &T::tally_tables),
                 key("tally_tables_equal", &T::tally_tables_equal),
                 key("reversed_tables", &T::reversed_tables),
                 key("performance_cells", &T::performance_cells),
                 key("performance_cells_equal", &T::performance_cells_equal),
                 key("tolerance", &T::tolerance),
                 key("differing", &T::differing)};
};
VAUP_JSON_RECORD(OrderedJson, Transcription)

}  // namespace vaup::dataset
