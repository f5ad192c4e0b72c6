#pragma once

// Read access to a published input (experiments/published/*.json and raw/*.json) that names the
// file and the key path of whatever is missing, unknown or mistyped, in one line.
#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "agents/agent_id.hpp"
#include "gridworld/action.hpp"
#include "gridworld/registry.hpp"
#include "study/config/sweep_param.hpp"

namespace vaup::published {

// A value at a key path of one file (which must outlive it); every error names both.
class JsonNode {
 public:
  JsonNode(const nlohmann::json& j, const std::string& file, std::string path)
      : j_(&j), file_(&file), path_(std::move(path)) {}

  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(
        fmt::format("{}: {}: {}", *file_, path_.empty() ? "top level" : path_, what));
  }

  // An object with exactly these keys.
  void keys(std::initializer_list<std::string_view> allowed) const {
    if (!j_->is_object()) fail("expected an object");
    for (const auto& [key, value] : j_->items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(fmt::format("unknown key '{}'", key));
    for (std::string_view key : allowed)
      if (!j_->contains(key)) fail(fmt::format("missing key '{}'", key));
  }

  JsonNode operator[](std::string_view key) const {
    if (!j_->is_object()) fail("expected an object");
    const auto it = j_->find(key);
    if (it == j_->end()) fail(fmt::format("missing key '{}'", key));
    return {*it, *file_, path_.empty() ? std::string(key) : path_ + "." + std::string(key)};
  }

  std::vector<JsonNode> items() const {
    if (!j_->is_array()) fail("expected an array");
    std::vector<JsonNode> out;
    for (std::size_t i = 0; i < j_->size(); ++i)
      out.emplace_back((*j_)[i], *file_, fmt::format("{}[{}]", path_, i));
    return out;
  }

  std::string string() const {
    if (!j_->is_string()) fail("expected a string");
    return j_->get<std::string>();
  }
  double number() const {
    if (!j_->is_number()) fail("expected a number");
    return j_->get<double>();
  }
  int count() const {
    if (!j_->is_number_integer() || j_->get<std::int64_t>() < 0 ||
        j_->get<std::int64_t>() > 1'000'000'000)
      fail("expected a non-negative integer");
    return j_->get<int>();
  }
  bool boolean() const {
    if (!j_->is_boolean()) fail("expected true or false");
    return j_->get<bool>();
  }
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    if (!j_->is_number_integer()) fail("expected an integer");
    const auto v = j_->get<std::int64_t>();
    if (v < lo || v > hi) fail(fmt::format("{} lies outside [{}, {}]", v, lo, hi));
    return v;
  }
  // A string that must be this one.
  void exactly(std::string_view want) const {
    if (string() != want) fail(fmt::format("'{}', expected '{}'", string(), want));
  }
  std::string hex(std::size_t digits) const {
    const std::string s = string();
    if (s.size() != digits || s.find_first_not_of("0123456789abcdef") != std::string::npos)
      fail(fmt::format("'{}' is not {} lower-case hex digits", s, digits));
    return s;
  }

  agents::AgentId agent() const {
    try {
      return agents::agent_by_name(string());
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  gridworld::ActionSet action_set() const {
    const std::string s = string();
    for (auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven})
      if (s == gridworld::action_set_name(set)) return set;
    fail(fmt::format("unknown action set '{}' (valid: noop, action-driven)", s));
  }
  std::string env() const {
    std::string s = string();
    try {
      gridworld::level_by_name(s);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    return s;
  }
  study::SweepParam param() const {
    try {
      return study::param_by_name(string());
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }

 private:
  const nlohmann::json* j_;
  const std::string* file_;
  std::string path_;
};

}  // namespace vaup::published
