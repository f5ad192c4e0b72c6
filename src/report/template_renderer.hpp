#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vaup::report {

// The report's output formats that come from templates.
enum class DocumentFormat { Markdown, Latex };
std::string_view extension_of(DocumentFormat f);  // "md", "tex"

// A template that is missing, names a partial that does not exist, or does not parse.
class TemplateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Renders `templates/<document>.<ext>.mustache` (the article "report", its "companion") with the
// context (a JSON document: objects,
// lists, strings and booleans; numbers print as JSON does). Every `<name>.<ext>.mustache` in
// the directory is the partial `name`. Inserted values are escaped for the format
// (text_escape.hpp); `{{& x}}` / `<<& x>>` would insert raw text, which the templates never do.
std::string render_document(const std::filesystem::path& templates, DocumentFormat format,
                            const nlohmann::ordered_json& context,
                            std::string_view document = "report");

}  // namespace vaup::report
