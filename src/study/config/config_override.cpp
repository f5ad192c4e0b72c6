#include "study/config/config_override.hpp"

#include <fmt/format.h>

#include "base/json_text.hpp"

namespace vaup::study {

using nlohmann::json;

namespace {

// One step of a path: an object key, an array index or a section id in brackets.
struct Step {
  enum class Kind { Key, Index, Id } kind;
  std::string name;
  std::size_t index = 0;
  bool bracketed = false;  // written "[...]": selects an array element, never an object key
};

bool all_digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

Step plain_step(std::string part) {
  if (all_digits(part) && part.size() < 10)
    return {Step::Kind::Index, part, static_cast<std::size_t>(std::stoul(part))};
  return {Step::Kind::Key, std::move(part)};
}

std::vector<Step> steps_of(const std::string& key, const std::string& arg) {
  std::vector<Step> out;
  std::size_t i = 0;
  const auto bad = [&](const std::string& why) {
    throw ConfigOverrideError(fmt::format("--set {}: {}", arg, why));
  };
  while (i <= key.size()) {
    if (i < key.size() && key[i] == '[') {
      const auto close = key.find(']', i);
      if (close == std::string::npos) bad("'[' without ']' in the key");
      std::string inside = key.substr(i + 1, close - i - 1);
      if (inside.empty()) bad("empty [] in the key");
      if (all_digits(inside) && inside.size() < 10)
        out.push_back(plain_step(inside));
      else
        out.push_back({Step::Kind::Id, inside});
      out.back().bracketed = true;
      i = close + 1;
      if (i == key.size()) break;
      if (key[i] == '.')
        ++i;
      else if (key[i] != '[')
        bad("expected '.' or '[' after ']' in the key");
      continue;
    }
    const auto end = key.find_first_of(".[", i);
    const std::string part = key.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (part.empty()) bad("an empty part in the key (two dots, or a dot at an end)");
    out.push_back(plain_step(part));
    if (end == std::string::npos) break;
    i = key[end] == '.' ? end + 1 : end;
    if (key[end] == '.' && i == key.size()) bad("the key ends with '.'");
  }
  return out;
}

std::string type_name(const json& j) {
  return j.is_object()  ? "an object"
         : j.is_array() ? "an array"
                        : "a " + std::string(j.type_name());
}

}  // namespace

std::string ConfigOverride::text() const {
  return key + "=" + value.dump();
}

ConfigOverride parse_override(std::string_view arg) {
  const auto eq = arg.find('=');
  if (eq == std::string_view::npos)
    throw ConfigOverrideError(fmt::format("--set {}: expected key=value", arg));
  ConfigOverride o;
  o.key = std::string(arg.substr(0, eq));
  if (o.key.empty()) throw ConfigOverrideError(fmt::format("--set {}: the key is empty", arg));
  steps_of(o.key, std::string(arg));  // the path's syntax, checked before any config is read
  const std::string_view text = arg.substr(eq + 1);
  try {
    o.value = parse_json_text(text, "value", true);
  } catch (const JsonNumberError& e) {
    // A number, but none a double holds: never taken as the string it was written as.
    const std::string what = e.what();
    throw ConfigOverrideError(fmt::format("--set {}: {}", arg, what.substr(what.find(": ") + 2)));
  } catch (const JsonTextError&) {
    // Not JSON: a bare word is a string; what looks like JSON gone wrong is an error.
    const bool looks_like_json =
        !text.empty() && std::string_view("[{\"").find(text.front()) != std::string_view::npos;
    if (looks_like_json)
      throw ConfigOverrideError(
          fmt::format("--set {}: the value is not valid JSON (quote a string as '\"...\"')", arg));
    o.value = std::string(text);
  }
  return o;
}

std::vector<ConfigOverride> parse_overrides(const std::vector<std::string>& args) {
  std::vector<ConfigOverride> out;
  for (const auto& a : args) out.push_back(parse_override(a));
  return out;
}

void apply_overrides(json& doc, const std::vector<ConfigOverride>& overrides) {
  for (const auto& o : overrides) {
    const std::string arg = o.text();
    const auto steps = steps_of(o.key, arg);
    json* at = &doc;
    std::string where;  // the path so far, for messages
    for (std::size_t s = 0; s < steps.size(); ++s) {
      const Step& step = steps[s];
      const bool last = s + 1 == steps.size();
      const auto fail = [&](const std::string& why) {
        throw ConfigOverrideError(fmt::format("--set {}: {}", arg, why));
      };
      const std::string named = where.empty() ? "the config" : "'" + where + "'";
      if (at->is_array()) {
        std::size_t index = 0;
        if (step.kind == Step::Kind::Index) {
          index = step.index;
        } else if (step.kind == Step::Kind::Id) {
          index = at->size();
          for (std::size_t k = 0; k < at->size(); ++k)
            if ((*at)[k].is_object() && (*at)[k].value("id", json()) == step.name) index = k;
          if (index == at->size())
            fail(fmt::format("{} has no element with id '{}'", named, step.name));
        } else {
          fail(fmt::format("{} is an array: '{}' is no index (use {}.0 or {}[id])", named,
                           step.name, where, where));
        }
        if (index >= at->size())
          fail(fmt::format("{} has {} element(s), no [{}]", named, at->size(), index));
        where += "[" + step.name + "]";
        at = &(*at)[index];
      } else if (at->is_object() || (at->is_null() && s > 0)) {
        if (at->is_null() && step.bracketed)
          fail(fmt::format("{} is not in the config, so it has no [{}]", named, step.name));
        if (step.bracketed)
          fail(fmt::format("{} is an object: [{}] selects array elements only", named, step.name));
        if (at->is_null()) *at = json::object();
        where += (where.empty() ? "" : ".") + step.name;
        // A missing object on the way is created (e.g. "exploration" absent from the file).
        at = &(*at)[step.name];
      } else {
        fail(fmt::format("{} is {}, not an object or array", named, type_name(*at)));
      }
      if (last) *at = o.value;
    }
  }
}

}  // namespace vaup::study
