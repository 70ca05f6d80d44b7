#pragma once
// VTK XML PolyData output: one .vtp file per frame (points at the element centres with radius,
// velocity, angular velocity and force) and a .pvd collection that ParaView opens as a time
// series. In ParaView, show the points with the "Point Gaussian" representation scaled by radius.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace pebble::io {

class vtk_writer {
 public:
  /// Frames go to <prefix>_NNNNNN.vtp and the collection to <prefix>.pvd; the directory is
  /// created if needed.
  explicit vtk_writer(std::filesystem::path prefix) : prefix_(std::move(prefix)) {
    if (prefix_.filename().empty())
      throw invalid_parameter("vtk_writer: prefix '" + prefix_.string() +
                              "' has no file name part");
  }

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!prefix_.parent_path().empty()) std::filesystem::create_directories(prefix_.parent_path());
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "_%06zu.vtp", frames_.size());
    const std::filesystem::path file = prefix_.string() + suffix;
    write_frame(sim, file);
    frames_.emplace_back(sim.time(), file.filename().string());
    write_collection();
  }

  std::size_t frames() const noexcept { return frames_.size(); }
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
    std::ofstream out(file);
    if (!out) throw std::runtime_error("vtk_writer: cannot write " + file.string());
    out.precision(10);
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
    out << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  }

  void write_collection() const {
    std::ofstream out(collection());
    if (!out) throw std::runtime_error("vtk_writer: cannot write " + collection().string());
    out.precision(12);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, name] : frames_)
      out << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << name << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
  }

  std::filesystem::path prefix_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace pebble::io
