#pragma once
// Linked cells over the bounding box of a set of points: a counting sort of point indices by
// cell, so that the points of one cell are contiguous. Cells are numbered with the box's
// shortest axis fastest and its longest slowest, so that consecutive ranges of the sorted
// points are slabs across the longest axis: the cut between two such ranges is the smallest
// cross-section of the box (see simulation::sort_interval). Buffers are reused between builds.
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pebble::neighbor {

class cell_grid {
 public:
  /// Bins the points into cubic cells with edge at least min_cell_size. The edge grows if the
  /// box would need more than max(64, 8 n) cells (a particle far from the rest, even 1e300 m
  /// away), which keeps the memory bounded; the search stays correct, only slower.
  void build(const std::vector<vec3>& points, double min_cell_size) {
    const std::size_t n = points.size();
    vec3 lo = vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const vec3& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (n == 0) lo = hi = vec3::Zero();
    origin_ = lo;
    // The spatial axis of each rank, fastest first: by extent, ties in x, y, z order.
    rank_ = {0, 1, 2};
    std::stable_sort(rank_.begin(), rank_.end(),
                     [&](int a, int b) { return hi[a] - lo[a] < hi[b] - lo[b]; });
    cell_ = min_cell_size;
    const double max_cells = std::max<double>(64.0, 8.0 * static_cast<double>(n));
    for (;;) {  // counted in doubles: a box of 1e7 cells per axis must not overflow an int
      std::array<double, 3> along;
      double total = 1;
      for (int k = 0; k < 3; ++k) {
        along[k] = std::floor((hi[rank_[k]] - lo[rank_[k]]) / cell_) + 1;
        total *= along[k];
      }
      if (total <= max_cells) {
        for (int k = 0; k < 3; ++k) dims_[k] = static_cast<int>(along[k]);
        break;
      }
      if (!std::isfinite(total)) {  // a box whose extent overflows: one cell holds it all
        dims_ = {1, 1, 1};
        cell_ = std::numeric_limits<double>::infinity();
        break;
      }
      cell_ *= 1.5;
    }
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
    cell_begin_.assign(cells + 1, 0);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = static_cast<std::uint32_t>(linear(coordinates(points[i])));
      ++cell_begin_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cell_begin_[c + 1] += cell_begin_[c];
    sorted_.resize(n);
    fill_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      sorted_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
  }

  /// The half of a cell's neighbourhood ahead of it, as ranges of cell_order(): the points of
  /// the cell itself are [members.first, members.last); a member at position k of cell_order()
  /// searches (k, rest_end), the rest of its cell and the next cell along the fastest axis, and
  /// then the rows of three cells one step ahead along the middle axis and the three rows one
  /// step ahead along the slowest. Of two points in neighbouring cells (or in one), exactly one
  /// has the other in its half: a search over these ranges finds each pair once, with half the
  /// candidates of the 27 cells around each point.
  struct cell_ahead {
    index_range members;
    std::uint32_t rest_end;
    std::array<index_range, 4> rows;
    std::uint32_t row_count;
  };

  /// Calls f(cell_ahead) for every cell that holds points and whose first point lies in
  /// `positions` (a range of cell_order()): consecutive ranges of positions share out the cells.
  template <class F>
  void for_each_cell_ahead(index_range positions, F&& f) const {
    const std::size_t cells = cell_begin_.size() - 1;
    // The first cell whose first point lies at or after positions.first.
    std::size_t c = static_cast<std::size_t>(
        std::lower_bound(cell_begin_.begin(), cell_begin_.end() - 1, positions.first) -
        cell_begin_.begin());
    for (; c < cells && cell_begin_[c] < positions.last; ++c) {
      if (cell_begin_[c] == cell_begin_[c + 1]) continue;
      const std::array<int, 3> at = {static_cast<int>(c % dims_[0]),
                                     static_cast<int>(c / dims_[0] % dims_[1]),
                                     static_cast<int>(c / dims_[0] / dims_[1])};
      const int f0 = std::max(at[0] - 1, 0), f1 = std::min(at[0] + 1, dims_[0] - 1);
      cell_ahead ahead{
          {cell_begin_[c], cell_begin_[c + 1]}, cell_begin_[linear({f1, at[1], at[2]}) + 1], {}, 0};
      const auto row = [&](int m, int s) {
        if (m >= 0 && m < dims_[1] && s < dims_[2])
          ahead.rows[ahead.row_count++] = {cell_begin_[linear({f0, m, s})],
                                           cell_begin_[linear({f1, m, s}) + 1]};
      };
      row(at[1] + 1, at[2]);
      for (int m = at[1] - 1; m <= at[1] + 1; ++m) row(m, at[2] + 1);
      f(ahead);
    }
  }

  /// The point indices in cell order (within a cell, ascending).
  const std::vector<std::uint32_t>& cell_order() const noexcept { return sorted_; }

  double cell_size() const noexcept { return cell_; }

 private:
  std::array<int, 3> coordinates(const vec3& p) const noexcept {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] =
          std::clamp(static_cast<int>((p[rank_[k]] - origin_[rank_[k]]) / cell_), 0, dims_[k] - 1);
    return c;
  }
  std::size_t linear(const std::array<int, 3>& c) const noexcept {
    return (static_cast<std::size_t>(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0];
  }

  vec3 origin_ = vec3::Zero();
  double cell_ = 1;
  std::array<int, 3> rank_{0, 1, 2};
  std::array<int, 3> dims_{1, 1, 1};  ///< cells along each rank's axis
  std::vector<std::uint32_t> cell_begin_, cell_of_, sorted_, fill_;
};

}  // namespace pebble::neighbor
