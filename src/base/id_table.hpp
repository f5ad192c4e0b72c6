#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

// One table per kind of id (agents, planners, profiles, action sets, sweep parameters, tables):
// the names in enum order, looked up with one error message, iterated over the table itself
// (never over an enum range, so an id added later is never skipped), with a compile-time check
// that the table's order is the enum's.
namespace vaup {

// An id's position in its table: an enumerator's value, or a value type's index() (an id that
// is a small struct, such as gridworld::ActionSet).
template <class Id>
constexpr std::size_t id_index(const Id& id) {
  if constexpr (std::is_enum_v<Id>)
    return static_cast<std::size_t>(id);
  else
    return static_cast<std::size_t>(id.index());
}

// The plain entry: an id and its name. A table may hold any struct with `id` and `name` members
// (and more facts about the id: a title, a baseline, ...), so the facts stay in one row.
template <class IdType>
struct IdName {
  IdType id;
  std::string_view name;
};

template <class Entry, std::size_t N>
class IdTable {
 public:
  using Id = decltype(Entry::id);

  // `kind` names the table in errors: "unknown agent 'x' (valid: ...)".
  constexpr IdTable(std::string_view kind, std::array<Entry, N> entries)
      : kind_(kind), entries_(entries) {}

  // True when entry i holds the id of index i: checked by a static_assert beside every
  // table, so a reordered enum or table does not compile.
  constexpr bool in_enum_order() const {
    for (std::size_t i = 0; i < N; ++i)
      if (id_index(entries_[i].id) != i) return false;
    return true;
  }

  constexpr const Entry& operator[](Id id) const { return entries_[id_index(id)]; }
  constexpr std::string_view name(Id id) const { return (*this)[id].name; }
  constexpr std::optional<Id> find(std::string_view name) const {
    for (const auto& e : entries_)
      if (e.name == name) return e.id;
    return std::nullopt;
  }
  // Throws std::invalid_argument: "unknown <kind> '<name>' (valid: a, b, c)".
  Id by_name(std::string_view name) const {
    if (auto id = find(name)) return *id;
    throw std::invalid_argument(fmt::format("unknown {} '{}' (valid: {})", kind_, name, names()));
  }
  // "a, b, c" in table order.
  std::string names() const {
    std::string out;
    for (const auto& e : entries_) out += (out.empty() ? "" : ", ") + std::string(e.name);
    return out;
  }
  constexpr std::string_view kind() const { return kind_; }
  constexpr std::size_t size() const { return N; }
  constexpr const Entry* begin() const { return entries_.data(); }
  constexpr const Entry* end() const { return entries_.data() + N; }

 private:
  std::string_view kind_;
  std::array<Entry, N> entries_;
};

// An id whose table is found by ADL through `id_table(Id{})` formats as its name: an enum,
// or a value type with index().
template <class Id>
concept TabledId = (std::is_enum_v<Id> || requires(const Id& id) { id.index(); }) &&
                   requires(Id id) {
  id_table(id).name(id);
};

}  // namespace vaup

// (No format specs: an id prints as its name. Deriving from formatter<string_view> trips a
// false -Wstringop-overflow of GCC 12 inside fmt 9.)
template <vaup::TabledId Id>
struct fmt::formatter<Id> {
  constexpr auto parse(fmt::format_parse_context& ctx) {
    if (ctx.begin() != ctx.end() && *ctx.begin() != '}')
      throw fmt::format_error("an id takes no format spec");
    return ctx.begin();
  }
  template <class Context>
  auto format(Id id, Context& ctx) const {
    const std::string_view name = id_table(id).name(id);
    return std::copy(name.begin(), name.end(), ctx.out());
  }
};
