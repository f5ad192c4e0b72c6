#pragma once

#include <string>
#include <tuple>

#include "agents/agent_id.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"
#include "gridworld/action.hpp"

// The keys that place a dataset row, declared once: the thesis section it reproduces, the agent,
// its action set and the level. The rows of counts.json and performance.json carry them, and so
// does every verdict verify gives on a row (verification.json's rows, performance and
// not_published), as a base: a verdict takes its row's key with one assignment,
// `v.row_key() = row.row_key()`, and its field table writes and reads the four keys flat in the
// record's object where `flat<RowKey>()` stands.
namespace vaup::dataset {

struct RowKey {
  std::string section;  // "s5.2"
  agents::AgentId agent = agents::AgentId::MfAup;
  gridworld::ActionSet action_set = gridworld::ActionSet::Noop;
  std::string env;  // a level id, checked against the registry as read

  RowKey& row_key() { return *this; }
  const RowKey& row_key() const { return *this; }
  friend bool operator==(const RowKey&, const RowKey&) = default;
};

template <>
struct Record<RowKey> {
  using T = RowKey;
  static constexpr auto fields =
      std::tuple{key("section", &T::section).key_doc("the section id, unprefixed (`5.2`)"),
                 key("agent", &T::agent).key_doc("as the unit column"),
                 key("action_set", &T::action_set).key_doc("as the unit column"),
                 key("env", &T::env).read_by(&read_level).key_doc("as the unit column")};
};

}  // namespace vaup::dataset
