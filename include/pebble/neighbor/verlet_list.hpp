#pragma once
// Verlet list of element pairs with a skin, built from linked cells, in compressed rows: row i
// holds the candidates j > i whose surfaces are closer than the skin, in ascending order, and a
// history slot per candidate. Sorted rows let a rebuild carry histories over by a merge.
#include <pebble/core/index_range.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/neighbor/carry_history.hpp>
#include <pebble/neighbor/cell_grid.hpp>
#include <pebble/state/reorder.hpp>

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pebble::neighbor {

template <class History>
class verlet_list {
  /// The number type of the candidates' distance tests: a batch of lanes where the build has
  /// them, one candidate at a time otherwise.
#if PEBBLE_HAS_LANES
  using number = lane::batch;
#else
  using number = double;
#endif
  static constexpr std::uint32_t width = lane::width<number>;

 public:
  /// Rebuilds the list for elements at `positions` with `radii`: a pair (i, j) is a candidate
  /// when its surface gap is below `skin` and j lies outside body_of(i), the elements that
  /// never pair with i: the elements of one body are numbered consecutively, so it is one
  /// range holding i ({i, i + 1} for spheres). Histories of pairs in both the old and new lists
  /// are kept.
  template <class BodyOf>
  void build(const std::vector<vec3>& positions, const std::vector<double>& radii, double skin,
             BodyOf&& body_of) {
    build(positions, radii, skin, body_of, 1, [](auto& task) { task(0u); });
  }

  /// The same, with the pairs found in `parts` consecutive pieces of the elements: run(task)
  /// must call task(p) once for every p in [0, parts), in any order or concurrently.
  template <class BodyOf, class Run>
  void build(const std::vector<vec3>& positions, const std::vector<double>& radii, double skin,
             BodyOf&& body_of, unsigned parts, Run&& run) {
    const auto n = static_cast<std::uint32_t>(positions.size());
    double largest = 0;
    for (double r : radii) largest = std::max(largest, r);
    grid_.build(positions, 2 * largest + skin);

    old_begin_.swap(row_begin_);
    old_neighbor_.swap(neighbor_);
    old_history_.swap(history_);
    found_.resize(parts);
    // The candidates' centres and radii in cell order, so that the ranges of the search read
    // them contiguously, a batch of lanes at a time (core/lanes.hpp). The tail is padded with
    // one batch of zeros: a range's last batch may read past its end, and its lanes there are
    // dropped.
    const std::uint32_t* order = grid_.cell_order().data();
    for (auto* column : {&by_cell_x_, &by_cell_y_, &by_cell_z_, &by_cell_radius_}) {
      column->resize(n + width);
      std::fill(column->begin() + n, column->end(), 0.0);
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      const vec3& x = positions[order[k]];
      by_cell_x_[k] = x.x();
      by_cell_y_[k] = x.y();
      by_cell_z_[k] = x.z();
      by_cell_radius_[k] = radii[order[k]];
    }
    // First each piece finds the pairs of the elements of its cells with the half of their
    // neighbourhood ahead of them (cell_grid::for_each_cell_ahead: each pair once), each as
    // (smaller, larger); then the pairs are counted into rows and placed; then each piece sorts
    // its rows and carries their histories.
    auto find = [&](unsigned part) {
      std::vector<std::uint64_t>& found = found_[part];
      std::size_t used = 0;
      grid_.for_each_cell_ahead(share_of(n, parts, part), [&](const cell_grid::cell_ahead& cell) {
        for (std::uint32_t at = cell.members.first; at < cell.members.last; ++at) {
          const std::uint32_t i = order[at];
          const number x(by_cell_x_[at]), y(by_cell_y_[at]), z(by_cell_z_[at]);
          const number ri(by_cell_radius_[at]), gap(skin);
          const index_range own = body_of(i);
          const std::uint32_t own_size = own.last - own.first;
          const auto search = [&](std::uint32_t first, std::uint32_t last) {
            if (found.size() < used + (last - first))
              found.resize(std::max(2 * found.size(), used + (last - first)));
            std::uint64_t* out = found.data();
            for (std::uint32_t k = first; k < last; k += width) {
              // The sums, in their order, of one pair's test: (xj - xi).squaredNorm() against
              // (ri + rj + skin)^2.
              const number dx = lane::load<number>(&by_cell_x_[k]) - x,
                           dy = lane::load<number>(&by_cell_y_[k]) - y,
                           dz = lane::load<number>(&by_cell_z_[k]) - z;
              const number reach = ri + lane::load<number>(&by_cell_radius_[k]) + gap;
              std::uint64_t hits = lane::bits(dx * dx + dy * dy + dz * dz < reach * reach) &
                                   lane::first_lanes<number>(last - k);
              for (; hits != 0; hits &= hits - 1) {
                const std::uint32_t j =
                    order[k + static_cast<std::uint32_t>(std::countr_zero(hits))];
                // j - own.first wraps around below the body: one comparison tests both ends.
                if (j - own.first >= own_size)
                  out[used++] = std::uint64_t{std::min(i, j)} << 32 | std::max(i, j);
              }
            }
          };
          search(at + 1, cell.rest_end);
          for (std::uint32_t r = 0; r < cell.row_count; ++r)
            search(cell.rows[r].first, cell.rows[r].last);
        }
      });
      found.resize(used);
    };
    run(find);
    row_begin_.assign(n + 1, 0);
    for (const std::vector<std::uint64_t>& found : found_)
      for (std::uint64_t pair : found) ++row_begin_[(pair >> 32) + 1];
    for (std::uint32_t i = 0; i < n; ++i) row_begin_[i + 1] += row_begin_[i];
    neighbor_.resize(row_begin_[n]);
    history_.resize(row_begin_[n]);
    fill_.assign(row_begin_.begin(), row_begin_.end() - 1);
    for (const std::vector<std::uint64_t>& found : found_)
      for (std::uint64_t pair : found)
        neighbor_[fill_[pair >> 32]++] = static_cast<std::uint32_t>(pair);
    const std::uint32_t old_rows =
        old_begin_.empty() ? 0 : static_cast<std::uint32_t>(old_begin_.size() - 1);
    auto place = [&](unsigned part) {
      const index_range rows = share_of(n, parts, part);
      for (std::uint32_t i = rows.first; i < rows.last; ++i) {
        const std::uint32_t nb = row_begin_[i], ne = row_begin_[i + 1];
        std::sort(neighbor_.begin() + nb, neighbor_.begin() + ne);
        std::uint32_t ob = 0, oe = 0;
        if (i < old_rows) {
          ob = old_begin_[i];
          oe = old_begin_[i + 1];
        }
        carry_history(old_neighbor_.data() + ob, old_history_.data() + ob, oe - ob,
                      neighbor_.data() + nb, history_.data() + nb, ne - nb);
      }
    };
    run(place);
  }

  /// Writes or reads the pairs and their histories (checkpoints: core/archive.hpp); reading
  /// checks that the rows are ascending and name elements below `elements` only afterwards
  /// (names_elements_below).
  template <class Archive>
  void persist(Archive& a) {
    a(row_begin_, neighbor_, history_);
    a.require(neighbor_.size() == history_.size() &&
                  (row_begin_.empty()
                       ? neighbor_.empty()
                       : row_begin_.front() == 0 && row_begin_.back() == neighbor_.size() &&
                             std::is_sorted(row_begin_.begin(), row_begin_.end())),
              "the pair list's rows do not fit together");
  }
  /// Whether every pair (i, j) has i < j < elements and the rows are no more than `elements`.
  bool names_elements_below(std::size_t elements) const noexcept {
    if (rows() > elements) return false;
    for (std::uint32_t i = 0; i < rows(); ++i)
      for (std::uint32_t s = row_begin_[i]; s < row_begin_[i + 1]; ++s)
        if (neighbor_[s] <= i || neighbor_[s] >= elements) return false;
    return true;
  }

  std::size_t rows() const noexcept {
    return row_begin_.empty() ? 0 : row_begin_.size() - 1;
  }
  std::uint32_t row_begin(std::uint32_t i) const noexcept {
    return row_begin_[i];
  }
  std::uint32_t row_end(std::uint32_t i) const noexcept {
    return row_begin_[i + 1];
  }
  std::uint32_t neighbor(std::uint32_t slot) const noexcept {
    return neighbor_[slot];
  }
  History& history(std::uint32_t slot) noexcept {
    return history_[slot];
  }
  const History& history(std::uint32_t slot) const noexcept {
    return history_[slot];
  }
  std::size_t size() const noexcept {
    return neighbor_.size();
  }

  /// Renumbers the elements: element e becomes new_of_old[e] (a permutation covering at least
  /// the listed rows; the pairs of elements renumbered to state::dropped are dropped). The pairs
  /// and their histories are kept, each in the row of its smaller new index and in ascending order,
  /// so that the next build carries them over as if the list had been built in the new numbering; a
  /// pair whose sides swap has its history mirrored (History::mirror). Allocates; meant for the
  /// rare re-sorting of bodies.
  void renumber(const std::vector<std::uint32_t>& new_of_old) {
    const auto n = static_cast<std::uint32_t>(std::count_if(
        new_of_old.begin(), new_of_old.end(), [](std::uint32_t k) { return k != state::dropped; }));
    std::vector<std::uint32_t> begin(n + 1, 0);
    const auto for_each_pair = [&](auto&& f) {
      for (std::uint32_t i = 0; i < rows(); ++i)
        for (std::uint32_t slot = row_begin_[i]; slot < row_begin_[i + 1]; ++slot) {
          const std::uint32_t a = new_of_old[i], b = new_of_old[neighbor_[slot]];
          if (a != state::dropped && b != state::dropped)
            f(std::min(a, b), std::max(a, b), slot, a > b);
        }
    };
    for_each_pair([&](std::uint32_t row, std::uint32_t, std::uint32_t, bool) { ++begin[row + 1]; });
    for (std::uint32_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
    std::vector<std::uint32_t> neighbor(begin[n]), fill(begin.begin(), begin.end() - 1);
    std::vector<History> history(begin[n]);
    for_each_pair([&](std::uint32_t row, std::uint32_t partner, std::uint32_t slot, bool swapped) {
      const std::uint32_t k = fill[row]++;
      neighbor[k] = partner;
      history[k] = history_[slot];
      if (swapped) history[k].mirror();
    });
    for (std::uint32_t i = 0; i < n; ++i)  // rows are short: insertion sort, keys and histories
      for (std::uint32_t k = begin[i] + 1; k < begin[i + 1]; ++k)
        for (std::uint32_t m = k; m > begin[i] && neighbor[m - 1] > neighbor[m]; --m) {
          std::swap(neighbor[m - 1], neighbor[m]);
          std::swap(history[m - 1], history[m]);
        }
    row_begin_.swap(begin);
    neighbor_.swap(neighbor);
    history_.swap(history);
  }

  /// Drops all pairs and histories (the element set changed).
  void clear() noexcept {
    row_begin_.clear();
    neighbor_.clear();
    history_.clear();
  }

 private:
  cell_grid grid_;
  std::vector<std::uint32_t> row_begin_, neighbor_, old_begin_, old_neighbor_, fill_;
  std::vector<History> history_, old_history_;
  /// The pairs each piece found, (smaller << 32 | larger), before they are placed in rows.
  std::vector<std::vector<std::uint64_t>> found_;
  /// The elements' centres and radii in the grid's cell order, padded by one batch.
  std::vector<double> by_cell_x_, by_cell_y_, by_cell_z_, by_cell_radius_;
};

}  // namespace pebble::neighbor
