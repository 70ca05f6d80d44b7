#pragma once
// VTK XML PolyData output: one .vtp file per frame (points at the element centres with radius,
// velocity, angular velocity and force), with the walls, if any, in a second .vtp per frame
// (their triangles, each wall's index in the order of simulation::for_each_wall, and the surface
// velocity at every point), and a .pvd collection that ParaView opens as a time series of two
// parts. In ParaView, show the points with the "Point Gaussian" representation scaled by radius.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/io/text_io.hpp>
#include <pebble/wall/surface_mesh.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pebble::io {

class vtk_writer {
 public:
  /// Frames go to <prefix>_NNNNNN.vtp, the walls to <prefix>_walls_NNNNNN.vtp and the
  /// collection to <prefix>.pvd; the directory is created if needed.
  explicit vtk_writer(std::filesystem::path prefix) : prefix_(std::move(prefix)) {
    if (prefix_.filename().empty())
      throw invalid_parameter("vtk_writer: prefix '" + prefix_.string() +
                              "' has no file name part");
  }

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    if (!prefix_.parent_path().empty()) std::filesystem::create_directories(prefix_.parent_path());
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "_%06zu.vtp", frames_.size());
    const std::filesystem::path file = prefix_.string() + suffix;
    const std::filesystem::path walls = prefix_.string() + "_walls" + suffix;
    write_frame(sim, file);
    const bool has_walls = write_walls(sim, walls);
    frames_.push_back({sim.time(), file.filename().string(),
                       has_walls ? walls.filename().string() : std::string()});
    write_collection();
  }

  std::size_t frames() const noexcept { return frames_.size(); }

  /// Writes or reads the frames written so far (checkpoints: core/archive.hpp): a run resumed
  /// from a checkpoint numbers its frames on and lists the earlier ones in the collection.
  template <class Archive>
  void persist(Archive& a) {
    a(frames_, once_);
  }
  std::filesystem::path collection() const { return prefix_.string() + ".pvd"; }

 private:
  static void write_vectors(std::ofstream& out, const char* name, const std::vector<vec3>& v) {
    out << "<DataArray type=\"Float64\" Name=\"" << name
        << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const vec3& x : v) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    out << "</DataArray>\n";
  }

  template <class Simulation>
  static void write_frame(const Simulation& sim, const std::filesystem::path& file) {
    std::ofstream out = open_output(file, "vtk_writer", 10);
    const auto& b = sim.bodies();
    const std::size_t n = b.element_count();
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
        << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n<Points>\n";
    write_vectors(out, "position", b.element_positions());
    out << "</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
           "format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << i << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << i + 1 << '\n';
    out << "</DataArray>\n</Verts>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (double r : b.element_radii()) out << r << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"body\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < n; ++e)
      out << sim.particle_at(b.body_of(static_cast<std::uint32_t>(e))) << '\n';
    out << "</DataArray>\n";
    // Body fields, one value per element (an element shows its body's motion and load).
    std::vector<vec3> per_element(n);
    const auto body_field = [&](const char* name, const std::vector<vec3>& field) {
      for (std::size_t e = 0; e < n; ++e)
        per_element[e] = field[b.body_of(static_cast<std::uint32_t>(e))];
      write_vectors(out, name, per_element);
    };
    std::vector<vec3> spin(b.size());
    for (std::uint32_t i = 0; i < b.size(); ++i) spin[i] = b.angular_velocity_of(i);
    body_field("velocity", b.velocity);
    body_field("angular_velocity", spin);
    body_field("force", b.force);
    if constexpr (Simulation::has_orientation) write_orientations(out, b);
    out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    check_written(out, file, "vtk_writer");
  }

  /// For clumps, per element: the body's clump type (its index among the stored types) and its
  /// axis, the symmetry axis of an axisymmetric clump or the body-frame x axis (the principal
  /// axis of least inertia) of a general one, with the whole quaternion (w, x, y, z) for the
  /// latter: ParaView's Glyph filter orients arrows or ellipsoids by "axis".
  template <class Bodies>
  static void write_orientations(std::ofstream& out, const Bodies& b) {
    const std::size_t n = b.element_count();
    out << "<DataArray type=\"Int64\" Name=\"clump_type\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < n; ++e)
      out << b.classes[b.body_class[b.body_of(static_cast<std::uint32_t>(e))]].type << '\n';
    out << "</DataArray>\n";
    std::vector<vec3> axis(n);
    using orientation = std::remove_cvref_t<decltype(b.orientation[0])>;
    for (std::size_t e = 0; e < n; ++e) {
      const auto& o = b.orientation[b.body_of(static_cast<std::uint32_t>(e))];
      if constexpr (std::is_same_v<orientation, vec3>)
        axis[e] = o;
      else
        axis[e] = o * vec3::UnitX();
    }
    write_vectors(out, "axis", axis);
    if constexpr (!std::is_same_v<orientation, vec3>) {
      out << "<DataArray type=\"Float64\" Name=\"orientation\" NumberOfComponents=\"4\" "
             "format=\"ascii\">\n";
      for (std::size_t e = 0; e < n; ++e) {
        const auto& q = b.orientation[b.body_of(static_cast<std::uint32_t>(e))];
        out << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << '\n';
      }
      out << "</DataArray>\n";
    }
  }

  /// The walls' triangles; false (and no file) when the simulation has no wall.
  template <class Simulation>
  static bool write_walls(const Simulation& sim, const std::filesystem::path& file) {
    const auto& x = sim.bodies().element_positions();
    wall::display_bounds bounds;
    if (!x.empty()) bounds.low = bounds.high = x[0];
    for (const vec3& p : x) {
      bounds.low = bounds.low.cwiseMin(p);
      bounds.high = bounds.high.cwiseMax(p);
    }
    wall::surface_mesh mesh;
    std::vector<std::int64_t> wall_of_triangle;
    std::vector<vec3> surface_velocity;
    std::int64_t walls = 0;
    sim.for_each_wall([&](const auto& w, auto id, const vec3&) {
      const std::size_t first_point = mesh.points.size();
      w.tessellate(mesh, bounds);
      for (std::size_t k = first_point; k < mesh.points.size(); ++k)
        surface_velocity.push_back(sim.wall_velocity_at(id, mesh.points[k]));
      wall_of_triangle.resize(mesh.triangles.size(), walls++);
    });
    if (walls == 0) return false;
    std::ofstream out = open_output(file, "vtk_writer", 10);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
        << "<Piece NumberOfPoints=\"" << mesh.points.size() << "\" NumberOfPolys=\""
        << mesh.triangles.size() << "\">\n<Points>\n";
    write_vectors(out, "position", mesh.points);
    out << "</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
           "format=\"ascii\">\n";
    for (const auto& t : mesh.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) out << 3 * (k + 1) << '\n';
    out << "</DataArray>\n</Polys>\n<CellData Scalars=\"wall\">\n"
        << "<DataArray type=\"Int64\" Name=\"wall\" format=\"ascii\">\n";
    for (std::int64_t w : wall_of_triangle) out << w << '\n';
    out << "</DataArray>\n</CellData>\n<PointData Vectors=\"velocity\">\n";
    write_vectors(out, "velocity", surface_velocity);
    out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    check_written(out, file, "vtk_writer");
    return true;
  }

  void write_collection() const {
    std::ofstream out = open_output(collection(), "vtk_writer");
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const frame& f : frames_) {
      out << "<DataSet timestep=\"" << f.time << "\" part=\"0\" file=\"" << f.particles << "\"/>\n";
      if (!f.walls.empty())
        out << "<DataSet timestep=\"" << f.time << "\" part=\"1\" file=\"" << f.walls << "\"/>\n";
    }
    out << "</Collection>\n</VTKFile>\n";
    check_written(out, collection(), "vtk_writer");
  }

  struct frame {
    double time = 0;
    std::string particles, walls;  ///< file names; walls empty when there are none

    template <class Archive>
    void persist(Archive& a) {
      a(time, particles, walls);
    }
  };

  std::filesystem::path prefix_;
  std::vector<frame> frames_;
  once_per_step once_;
};

}  // namespace pebble::io
