#pragma once
// Candidate elements of one wall: those whose surface is within the skin of the wall at the last
// build, ascending, each with a history slot carried across rebuilds.
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/neighbor/candidate_order.hpp>
#include <pebble/neighbor/carry_history.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pebble::neighbor {

template <class History>
class wall_list {
 public:
  template <class Wall>
  void build(const Wall& wall, const std::vector<vec3>& positions, const std::vector<double>& radii,
             double skin) {
    old_elements_.swap(elements_);
    old_history_.swap(history_);
    elements_.clear();
    for (std::uint32_t e = 0; e < positions.size(); ++e)
      if (wall.signed_distance(positions[e]) < radii[e] + skin) elements_.push_back(e);
    history_.resize(elements_.size());
    carry_history(old_elements_.data(), old_history_.data(), old_elements_.size(), elements_.data(),
                  history_.data(), elements_.size());
  }

  /// Renumbers the elements: element e becomes new_of_old[e]. The candidates keep their
  /// histories and are put back in ascending order, so the next build carries them over.
  void renumber(const std::vector<std::uint32_t>& new_of_old) {
    const std::vector<std::uint32_t> order = renumbered_order(elements_, new_of_old);
    std::vector<std::uint32_t> elements(order.size());
    std::vector<History> history(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      elements[k] = new_of_old[elements_[order[k]]];
      history[k] = history_[order[k]];
    }
    elements_.swap(elements);
    history_.swap(history);
  }

  /// No candidates and no histories (the wall was disabled).
  void clear() noexcept {
    elements_.clear();
    history_.clear();
  }

  /// Writes or reads the candidates and their histories (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(elements_, history_);
    a.require(elements_.size() == history_.size(), "a wall's candidates and histories differ");
  }
  /// Whether every candidate names an element below `elements`.
  bool names_elements_below(std::size_t elements) const noexcept {
    return std::all_of(elements_.begin(), elements_.end(),
                       [&](std::uint32_t e) { return e < elements; });
  }

  std::size_t size() const noexcept { return elements_.size(); }
  /// The candidates whose elements lie in `elements` (a range of element indices).
  index_range within(index_range elements) const noexcept {
    return candidates_within(elements_, elements);
  }
  std::uint32_t element(std::size_t k) const noexcept { return elements_[k]; }
  History& history(std::size_t k) noexcept { return history_[k]; }
  const History& history(std::size_t k) const noexcept { return history_[k]; }

 private:
  std::vector<std::uint32_t> elements_, old_elements_;
  std::vector<History> history_, old_history_;
};

}  // namespace pebble::neighbor
