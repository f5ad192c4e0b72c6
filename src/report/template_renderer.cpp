#include "report/template_renderer.hpp"

#include <fmt/core.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <kainjow/mustache.hpp>
#include <map>
#include <regex>

#include "report/text_escape.hpp"

namespace vaup::report {

namespace mustache = kainjow::mustache;

namespace {

mustache::data to_data(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      mustache::data d{mustache::data::type::object};
      for (const auto& [key, value] : j.items()) d.set(key, to_data(value));
      return d;
    }
    case nlohmann::json::value_t::array: {
      mustache::data d{mustache::data::type::list};
      for (const auto& value : j) d.push_back(to_data(value));
      return d;
    }
    case nlohmann::json::value_t::string:
      return mustache::data{j.get<std::string>()};
    case nlohmann::json::value_t::boolean:
      return mustache::data{j.get<bool>()};
    case nlohmann::json::value_t::null:
      return mustache::data{false};
    default:
      return mustache::data{j.dump()};
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw TemplateError(
        fmt::format("{}: template cannot be read: {}", path.string(), std::strerror(errno)));
  return {std::istreambuf_iterator<char>(in), {}};
}

// Partial names a template refers to, with either delimiter pair the templates use.
std::vector<std::string> partials_named(const std::string& text) {
  static const std::regex kPartial(R"((?:\{\{|<<)>\s*([A-Za-z0-9_.-]+)\s*(?:\}\}|>>))");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kPartial);
       it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1].str());
  return names;
}

// Partials live beside the data, not in it, so a partial may share its name with the context
// key it shows (the partial `provenance` renders the object `provenance`).
class PartialContext : public mustache::context<std::string> {
 public:
  PartialContext(const mustache::data* data, const std::map<std::string, mustache::data>& partials)
      : mustache::context<std::string>(data), partials_(partials) {}
  const mustache::data* get_partial(const std::string& name) const override {
    const auto it = partials_.find(name);
    return it == partials_.end() ? nullptr : &it->second;
  }

 private:
  const std::map<std::string, mustache::data>& partials_;
};

}  // namespace

std::string_view extension_of(DocumentFormat f) {
  return f == DocumentFormat::Markdown ? "md" : "tex";
}

std::string render_document(const std::filesystem::path& templates, DocumentFormat format,
                            const nlohmann::ordered_json& context, std::string_view document) {
  const std::string suffix = fmt::format(".{}.mustache", extension_of(format));
  const auto main_path = templates / (std::string(document) + suffix);
  const std::string main_text = read_file(main_path);

  // Every partial of the format, read up front so a missing one is an error, not silence.
  std::map<std::string, std::string> partials;
  std::vector<std::pair<std::string, std::filesystem::path>> pending{{main_text, main_path}};
  while (!pending.empty()) {
    const auto [text, from] = pending.back();
    pending.pop_back();
    for (const auto& name : partials_named(text)) {
      if (partials.count(name)) continue;
      const auto path = templates / (name + suffix);
      if (!std::filesystem::is_regular_file(path))
        throw TemplateError(
            fmt::format("{}: partial '{}' has no template {}", from.string(), name, path.string()));
      partials[name] = read_file(path);
      pending.emplace_back(partials[name], path);
    }
  }

  const mustache::data data = to_data(context);
  std::map<std::string, mustache::data> partial_data;
  for (const auto& [name, text] : partials) {
    const std::string body = text;
    partial_data.emplace(name, mustache::partial{[body] { return body; }});
  }
  mustache::mustache tmpl{main_text};
  if (!tmpl.is_valid())
    throw TemplateError(fmt::format("{}: {}", main_path.string(), tmpl.error_message()));
  for (const auto& [name, text] : partials) {
    mustache::mustache check{text};
    if (!check.is_valid())
      throw TemplateError(
          fmt::format("{}: {}", (templates / (name + suffix)).string(), check.error_message()));
  }
  if (format == DocumentFormat::Latex)
    tmpl.set_custom_escape([](const std::string& s) { return latex_escape_linked(s); });
  else
    tmpl.set_custom_escape([](const std::string& s) { return markdown_escape(s); });
  PartialContext ctx(&data, partial_data);
  std::string out = tmpl.render(ctx);
  if (!tmpl.is_valid())
    throw TemplateError(fmt::format("{}: {}", main_path.string(), tmpl.error_message()));
  return out;
}

}  // namespace vaup::report
