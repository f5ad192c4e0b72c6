#include "study/store/store_snapshot.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <stdexcept>

namespace vaup::study {

StoreSnapshot::StoreSnapshot(const ResultStore& store, const std::vector<Unit>& units, int jobs)
    : store_(&store) {
  // Every path once (suites may plan a unit twice), then each file on its own task.
  std::vector<std::pair<const Unit*, ResultStore::Loaded*>> todo;
  for (const auto& u : units)
    if (auto [it, fresh] = loaded_.try_emplace(u.relative_path()); fresh)
      todo.emplace_back(&u, &it->second);
  tbb::task_arena arena(jobs > 0 ? jobs : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
      auto& [unit, slot] = todo[i];
      *slot = store.load(*unit);
      if (slot->result) {
        slot->result->curves.clear();
        slot->result->curves.shrink_to_fit();
      }
    });
  });
}

const ResultStore::Loaded& StoreSnapshot::at(const Unit& unit) const {
  const auto it = loaded_.find(unit.relative_path());
  if (it == loaded_.end())
    throw std::logic_error("StoreSnapshot: " + unit.label() + " was not read");
  return it->second;
}

const UnitResult& StoreSnapshot::result(const Unit& unit) const {
  const auto& loaded = at(unit);
  if (!loaded.result)
    throw std::runtime_error(fmt::format("{} has no result in {} ({}); run `vaup run` first",
                                         unit.label(), store_->root().string(),
                                         loaded.problem.empty() ? "missing" : loaded.problem));
  return *loaded.result;
}

}  // namespace vaup::study
