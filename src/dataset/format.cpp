#include "dataset/format.hpp"

#include <fmt/format.h>

namespace vaup::dataset {

void read_format(const OrderedJson& j, std::string_view rewrite, OlderFormats older) {
  const std::string kRewrite =
      rewrite.empty() ? std::string("run `vaup run` (and `vaup verify --write`) to write it again")
                      : std::string(rewrite);
  if (!j.is_object() || !j.contains("format"))
    fail(fmt::format("no \"format\": a vaup-dataset/1 file or older; this vaup reads {}; {}",
                     kDatasetFormat, kRewrite));
  std::string format;
  field(j, "format", format);
  if (format == kDatasetFormat) return;
  if (format == kDatasetFormat2) {
    if (older == OlderFormats::Format2) return;
    fail_at("format",
            fmt::format("'{}': written by an older vaup (performance.csv then held the curves in "
                        "long form); this vaup reads {}; {}",
                        format, kDatasetFormat, kRewrite));
  }
  fail_at("format", fmt::format("'{}' is not a format this vaup reads ({}); {}", format,
                                kDatasetFormat, kRewrite));
}

}  // namespace vaup::dataset
