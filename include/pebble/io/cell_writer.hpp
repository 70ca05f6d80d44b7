#pragma once
// Sampling-grid output (observe/sampling_grid.hpp): write_cells writes a grid's window to one
// CSV file, a row per cell (its index, the centre in the layout's coordinates, the mean
// particle count, mean and spread of the velocity components, solid fraction, coordination and
// the histogram's fractions); cell_writer is an observer that samples at every call and, at
// the end of each window of `window` seconds, writes <prefix>_NNNNNN.csv and starts the next.
#include <pebble/core/archive.hpp>
#include <pebble/core/error.hpp>
#include <pebble/io/numbered_files.hpp>
#include <pebble/observe/sampling_grid.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>

namespace pebble::io {

template <class Layout>
void write_cells(std::ostream& out, const sampling_grid<Layout>& grid, double window_end) {
  const auto& names = Layout::coordinate_names;
  const auto& components = Layout::component_names;
  out << "time,cell," << names[0] << ',' << names[1] << ',' << names[2] << ",particles";
  for (const char* c : components) out << ",mean_" << c;
  for (const char* c : components) out << ",deviation_" << c;
  out << ",solid_fraction,coordination";
  if (grid.histogram())
    for (std::size_t b = 0; b < grid.histogram()->bins; ++b) out << ",bin_" << b;
  out << '\n';
  for (std::size_t cell = 0; cell < grid.cells(); ++cell) {
    const cell_statistics s = grid.statistics(cell);
    const vec3 c = grid.layout().centre(cell);
    out << window_end << ',' << cell << ',' << c.x() << ',' << c.y() << ',' << c.z() << ','
        << s.particles;
    for (int k = 0; k < 3; ++k) out << ',' << s.mean_velocity[k];
    for (int k = 0; k < 3; ++k) out << ',' << s.velocity_deviation[k];
    out << ',' << s.solid_fraction << ',' << s.coordination;
    for (const double h : s.histogram) out << ',' << h;
    out << '\n';
  }
}

template <class Layout>
class cell_writer {
 public:
  cell_writer(std::filesystem::path prefix, sampling_grid<Layout> grid, double window)
      : files_(std::make_shared<numbered_files>(std::move(prefix), "cell_writer")),
        grid_(std::make_shared<sampling_grid<Layout>>(std::move(grid))),
        window_(window) {
    pebble::detail::require_positive("cell_writer: window", window);
  }

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    if (!started_) {
      started_ = true;
      end_ = sim.time() + window_;
    }
    (*grid_)(sim);
    if (sim.time() + 1e-6 * sim.time_step() < end_) return;
    std::ofstream out = files_->open_next(".csv");
    write_cells(out, *grid_, sim.time());
    files_->written(out);
    grid_->reset();
    end_ += window_;
  }

  std::size_t files() const noexcept { return files_->count(); }
  const sampling_grid<Layout>& grid() const noexcept { return *grid_; }

  /// Writes or reads the files written, the window's sums and its end (checkpoints:
  /// core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    pebble::detail::persist_shared(a, files_);
    pebble::detail::persist_shared(a, grid_);
    a(end_, started_, once_);
  }

 private:
  std::shared_ptr<numbered_files> files_;
  std::shared_ptr<sampling_grid<Layout>> grid_;  // shared so that the writer stays copyable
  double window_;
  double end_ = 0;
  bool started_ = false;
  once_per_step once_;
};

}  // namespace pebble::io
