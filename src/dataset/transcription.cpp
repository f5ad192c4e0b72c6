#include "dataset/transcription.hpp"

namespace vaup::dataset {

void to_json(OrderedJson& j, const TranscriptionCell& c) {
  j = OrderedJson{{"table", c.table},
                  {"row", c.row},
                  {"column", c.column},
                  {"printed", c.printed},
                  {"raw", c.raw}};
}
void from_json(const OrderedJson& j, TranscriptionCell& c) {
  field(j, "table", c.table);
  field(j, "row", c.row);
  field(j, "column", c.column);
  field(j, "printed", c.printed);
  field(j, "raw", c.raw);
}

void to_json(OrderedJson& j, const Transcription& t) {
  j = OrderedJson{{"file", t.file},
                  {"publication", t.publication},
                  {"commits", t.commits},
                  {"stored_columns", t.stored_columns},
                  {"tally_tables", t.tally_tables},
                  {"tally_tables_equal", t.tally_tables_equal},
                  {"reversed_tables", t.reversed_tables},
                  {"performance_cells", t.performance_cells},
                  {"performance_cells_equal", t.performance_cells_equal},
                  {"tolerance", t.tolerance},
                  {"differing", t.differing}};
}
void from_json(const OrderedJson& j, Transcription& t) {
  field(j, "file", t.file);
  field(j, "publication", t.publication);
  field(j, "commits", t.commits);
  field(j, "stored_columns", t.stored_columns);
  field(j, "tally_tables", t.tally_tables);
  field(j, "tally_tables_equal", t.tally_tables_equal);
  field(j, "reversed_tables", t.reversed_tables);
  field(j, "performance_cells", t.performance_cells);
  field(j, "performance_cells_equal", t.performance_cells_equal);
  field(j, "tolerance", t.tolerance);
  field(j, "differing", t.differing);
}

}  // namespace vaup::dataset
