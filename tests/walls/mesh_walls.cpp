// Triangle-mesh walls: the nearest point of a triangle in each of its regions, welding and the
// shared features, STL files in both formats and their refusal when malformed, and contacts
// through the simulation: a sphere sliding over a flat region of many triangles moves exactly as
// over a plane, one rolling over a convex ridge feels a force that turns continuously, one in a
// concave corner feels both faces as with two planes, the per-triangle loads, and a turning
// mesh in the VTK output.
#include <pebble/io/stl_reader.hpp>
#include <pebble/pebble.hpp>
#include <pebble/wall/mesh.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/csv_read.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>
#include <support/vtk_read.hpp>
#include <vector>

namespace {

using namespace pebble;
using test::close_to;
using test::relative;
using test::same;

struct mesh_config : test::bundle<contact::hertz_mindlin, rolling::none, integrate::velocity_verlet,
                                  false, shape::sphere> {
  using walls = pebble::walls<wall::plane, wall::mesh>;
};

/// The square [-h, h]^2 at height z as an irregular fan of triangles about an off-centre point
/// and subdivided edges: shared edges and vertices in every direction.
wall::mesh flat_square(double h, double z) {
  std::vector<vec3> v{{0.013, -0.007, z}};
  const int per_side = 7;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k) {
      const double s = -h + 2 * h * k / per_side;
      const vec3 corners[4] = {{s, -h, z}, {h, s, z}, {-s, h, z}, {-h, -s, z}};
      v.push_back(corners[side]);
    }
  std::vector<wall::triangle_indices> t;
  const auto ring = static_cast<std::uint32_t>(v.size() - 1);
  for (std::uint32_t k = 0; k < ring; ++k) t.push_back({0, 1 + k, 1 + (k + 1) % ring});
  return wall::mesh(v, t);
}

/// An axis-aligned box [0, a]^3 open at the top, two triangles per face, as a triangle soup
/// (every triangle with its own three vertices, as an STL file has them).
io::stl_triangles open_box(double a) {
  io::stl_triangles soup;
  const auto quad = [&](vec3 p, vec3 q, vec3 r, vec3 s) {
    for (const vec3& x : {p, q, r, p, r, s}) soup.vertices.push_back(x);
    const auto n = static_cast<std::uint32_t>(soup.vertices.size());
    soup.triangles.push_back({n - 6, n - 5, n - 4});
    soup.triangles.push_back({n - 3, n - 2, n - 1});
  };
  quad({0, 0, 0}, {a, 0, 0}, {a, a, 0}, {0, a, 0});
  quad({0, 0, 0}, {0, 0, a}, {a, 0, a}, {a, 0, 0});
  quad({0, a, 0}, {a, a, 0}, {a, a, a}, {0, a, a});
  quad({0, 0, 0}, {0, a, 0}, {0, a, a}, {0, 0, a});
  quad({a, 0, 0}, {a, 0, a}, {a, a, a}, {a, a, 0});
  return soup;
}

std::string ascii_stl(const io::stl_triangles& soup) {
  std::string out = "solid box made by a test\n";
  for (const auto& t : soup.triangles) {
    out += "  facet normal 0 0 0\n    outer loop\n";
    for (const std::uint32_t v : t) {
      char line[128];
      std::snprintf(line, sizeof line, "      vertex %.9g %.9g %.9g\n", soup.vertices[v].x(),
                    soup.vertices[v].y(), soup.vertices[v].z());
      out += line;
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid box\n";
}

std::string binary_stl(const io::stl_triangles& soup) {
  std::string out(80, ' ');
  const auto count = static_cast<std::uint32_t>(soup.triangles.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : soup.triangles) {
    float values[12] = {};
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k)
        values[3 + 3 * v + k] = static_cast<float>(soup.vertices[t[v]][k]);
    out.append(reinterpret_cast<const char*>(values), sizeof values);
    out.append(2, '\0');
  }
  return out;
}

}  // namespace

TEST_CASE("the nearest point of a triangle: face, each edge and each corner") {
  const vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  using wall::triangle_feature;
  const auto check = [&](const vec3& x, const vec3& point, triangle_feature feature) {
    const wall::triangle_point p = wall::nearest_on_triangle(x, a, b, c);
    CAPTURE(x.transpose());
    CHECK(same(p.point, point));
    CHECK(p.feature == feature);
  };
  check({0.2, 0.3, 0.5}, {0.2, 0.3, 0}, triangle_feature::face);
  check({0.5, -0.4, -0.1}, {0.5, 0, 0}, triangle_feature::edge_ab);
  check({0.8, 0.6, 0.3}, {0.6, 0.4, 0}, triangle_feature::edge_bc);
  check({-0.3, 0.5, 0.2}, {0, 0.5, 0}, triangle_feature::edge_ca);
  check({-0.2, -0.1, 0.4}, a, triangle_feature::corner_a);
  check({1.5, -0.2, 0}, b, triangle_feature::corner_b);
  check({-0.1, 1.3, -0.2}, c, triangle_feature::corner_c);
}

TEST_CASE("a mesh welds equal vertices, finds its shared edges and refuses bad triangles") {
  const io::stl_triangles soup = open_box(0.1);
  const wall::mesh_geometry g(soup.vertices, soup.triangles, "box");
  CHECK(g.triangles() == 10);
  CHECK(g.vertices() == 8);  // 30 listed, 8 distinct
  CHECK(g.edges() == 17);    // 12 box edges less the top's 4, and one diagonal per face
  CHECK(g.area(0) == close_to(0.005));
  CHECK(same(g.normal(0), {0, 0, 1}));

  const std::vector<vec3> v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  CHECK(test::contains(test::message_of<invalid_parameter>([&] {
                         wall::mesh_geometry(v, {{0, 1, 3}, {0, 1, 2}}, "m");
                       }),
                       "m: triangle 1 is degenerate (area 0 m^2; allowed range ("));
  CHECK(test::contains(test::message_of<invalid_parameter>([&] {
                         wall::mesh_geometry(v, {{0, 1, 4}}, "m");
                       }),
                       "m: triangle 0 has the vertex index 4; allowed range [0, 4)"));
  CHECK(
      test::contains(test::message_of<invalid_parameter>([&] { wall::mesh_geometry(v, {}, "m"); }),
                     "m has 0 triangles"));
  CHECK(test::contains(test::message_of<invalid_parameter>([&] {
                         wall::mesh_geometry({{0, 0, 0}, {1, 0, NAN}, {0, 1, 0}}, {{0, 1, 2}}, "m");
                       }),
                       "m: vertex 1"));
}

TEST_CASE("STL files: ASCII and binary give the same mesh; malformed ones are refused") {
  const auto dir = std::filesystem::temp_directory_path() / "pebble_test_stl";
  std::filesystem::create_directories(dir);
  const io::stl_triangles soup = open_box(100);  // millimetres
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  const wall::mesh ascii = io::read_stl(write("box_ascii.stl", ascii_stl(soup)), 0.001);
  const wall::mesh binary = io::read_stl(write("box_binary.stl", binary_stl(soup)), 0.001);
  REQUIRE(ascii.geometry->triangles() == 10);
  REQUIRE(binary.geometry->triangles() == 10);
  for (std::size_t t = 0; t < 10; ++t)
    for (int k = 0; k < 3; ++k) {
      CHECK(same(ascii.geometry->corners(t)[k], binary.geometry->corners(t)[k]));
      CHECK(same(ascii.geometry->corners(t)[k], 0.001 * soup.vertices[soup.triangles[t][k]]));
    }
  // A binary file whose header begins with "solid" is still binary (its size says so).
  std::string solid_header = binary_stl(soup);
  std::memcpy(solid_header.data(), "solid", 5);
  CHECK(io::read_stl(write("solid_binary.stl", solid_header)).geometry->triangles() == 10);

  const auto refused = [&](const std::string& bytes) {
    return test::message_of<invalid_parameter>([&] { io::read_stl(write("bad.stl", bytes)); });
  };
  const std::string text = ascii_stl(soup);
  CHECK(test::contains(refused(text.substr(0, text.size() / 2)), "(truncated?)"));
  std::string wrong = text;
  std::memcpy(wrong.data() + wrong.find("outer"), "inner", 5);
  CHECK(test::contains(refused(wrong), "line 3 has 'inner' where 'outer' was expected"));
  std::string not_a_number = text;
  not_a_number[not_a_number.find("vertex 0") + 7] = 'x';
  CHECK(test::contains(refused(not_a_number), "has 'x' where a finite number was expected"));
  const std::string bytes = binary_stl(soup);
  CHECK(test::contains(refused(bytes.substr(0, bytes.size() - 7)),
                       "is neither binary STL (its size is not 84 + 50 n bytes) nor ASCII STL"));
  io::stl_triangles flat = soup;
  flat.vertices[2] = flat.vertices[1];  // the first triangle collapses to a segment
  CHECK(test::contains(refused(binary_stl(flat)), "triangle 0 is degenerate"));
  CHECK(test::contains(
      test::message_of<invalid_parameter>([&] { io::read_stl(dir / "missing.stl"); }),
      "read_stl: cannot open"));
}

TEST_CASE("a sphere sliding over a flat region of many triangles moves exactly as over a plane") {
  // Thrown along the floor with spin, it slides across shared edges and vertices of the fan:
  // one contact at every step whose force equals the plane's to round-off, tangential spring and
  // all (a contact that lost its history on a new triangle would differ at once).
  const test::glass_and_wall m({}, {.restitution = 0.5, .friction = 0.3});
  const auto run = [&](bool on_mesh, std::vector<vec3>& forces) {
    simulation<mesh_config> sim(m.mats);
    if (on_mesh)
      sim.add_wall(flat_square(0.05, 0), m.steel);
    else
      sim.add_wall(wall::plane{}, m.steel);
    const double r = 0.002;
    const particle_id p = sim.add(shape::sphere{r}, m.glass, {-0.03, -0.02, r - 1e-7});
    sim.set_velocity(p, {0.3, 0.2, 0});
    sim.set_angular_velocity(p, {0, 0, 40});
    sim.gravity({0, 0, -9.81});
    sim.time_step(0.1 * sim.rayleigh_time_step());
    while (sim.time() < 0.15) {
      sim.step();
      forces.push_back(sim.force(p));
    }
    return sim.position(p);
  };
  std::vector<vec3> on_plane, on_mesh;
  const vec3 end_plane = run(false, on_plane), end_mesh = run(true, on_mesh);
  REQUIRE(on_plane.size() == on_mesh.size());
  double worst = 0, largest = 0;
  for (std::size_t s = 0; s < on_plane.size(); ++s) {
    worst = std::max(worst, (on_plane[s] - on_mesh[s]).norm());
    largest = std::max(largest, on_plane[s].norm());
  }
  CHECK((end_plane - vec3(-0.03, -0.02, 0)).norm() > 0.03);  // it crossed many triangles
  CHECK(worst < 1e-9 * largest);
  CHECK(test::close(end_mesh, end_plane, 1e-9));
}

TEST_CASE("spheres pressed onto a flat grid of triangles, anywhere, each feel one contact") {
  // A square grid, each square cut along a diagonal and every inner vertex jittered within the
  // plane: six triangles round each inner vertex, with angles from 18 to 130 degrees. A
  // triangle that does not have the face under a sphere can still be within its radius at an
  // edge or corner, at vertices whose triangles are narrow; each sphere must feel the face alone,
  // with the plane's force.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const int cells = 8;
  const double h = 0.04 / cells;
  std::vector<vec3> v;
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j) {
      const bool inner = i > 0 && j > 0 && i < cells && j < cells;
      const double dx = inner ? jitter(random) : 0.0;  // drawn in this order
      const double dy = inner ? jitter(random) : 0.0;
      v.emplace_back(h * (i + dx), h * (j + dy), 0);
    }
  std::vector<wall::triangle_indices> t;
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (cells + 1) + j); };
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  const test::glass_and_wall m;
  const double r = 0.0015, overlap = 2e-5;
  const auto load = [&](bool mesh, const vec3& x) {
    simulation<mesh_config> sim(m.mats);
    if (mesh)
      sim.add_wall(wall::mesh(v, t), m.steel);
    else
      sim.add_wall(wall::plane{}, m.steel);
    const particle_id p = sim.add(shape::sphere{r}, m.glass, x);
    sim.time_step(1e-7);
    sim.update_loads();
    return std::pair{sim.force(p), observe(sim).wall_contacts};
  };
  std::uniform_real_distribution<double> coordinate(0.002, 0.038);
  double worst = 0;
  std::size_t single = 0;
  const int spheres = 400;
  for (int k = 0; k < spheres; ++k) {
    const vec3 x(coordinate(random), coordinate(random), r - overlap);
    const auto [on_plane, plane_contacts] = load(false, x);
    const auto [on_mesh, mesh_contacts] = load(true, x);
    REQUIRE(plane_contacts == 1);
    single += mesh_contacts == 1;
    worst = std::max(worst, (on_mesh - on_plane).norm() / on_plane.norm());
  }
  CHECK(single == spheres);
  CHECK(worst < 1e-9);
}

TEST_CASE("a sphere pushed over a convex ridge feels one contact whose force turns continuously") {
  // A roof of two faces meeting at y = 0 with a 20 degree fall on each side, each face two
  // triangles; the sphere slides across the ridge without friction. The rim contact at the
  // ridge joins the two face contacts: no step changes the force by more than a small part of
  // it, and never are there two contacts (the wall's force would double).
  const test::glass_and_wall m({}, {.restitution = 0.5, .friction = 0.0});
  simulation<mesh_config> sim(m.mats);
  const double fall = std::tan(20 * 3.14159265358979 / 180), h = 0.05;
  const std::vector<vec3> v{{-h, -h, -fall * h}, {h, -h, -fall * h}, {h, 0, 0},
                            {-h, 0, 0},          {h, h, -fall * h},  {-h, h, -fall * h}};
  const auto roof =
      sim.add_wall(wall::mesh(v, {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}, {3, 4, 5}}), m.steel);
  const double r = 0.002;
  const particle_id p =
      sim.add(shape::sphere{r}, m.glass, {0.01, -0.01, -0.01 * fall + r / std::cos(0.349) - 1e-6});
  sim.set_velocity(p, {0, 0.4, 0.4 * fall});
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.05 * sim.rayleigh_time_step());
  double largest_jump = 0, largest = 0;
  vec3 previous = vec3::Zero();
  int contacts_max = 0;
  while (sim.position(p).y() < 0.01) {
    sim.step();
    const vec3 f = sim.wall_force(roof);
    if (previous.norm() > 0 && f.norm() > 0)
      largest_jump = std::max(largest_jump, (f - previous).norm());
    largest = std::max(largest, f.norm());
    previous = f;
    contacts_max = std::max(contacts_max, static_cast<int>(observe(sim).wall_contacts));
  }
  CHECK(largest > 0);
  CHECK(contacts_max == 1);
  CHECK(largest_jump < 0.1 * largest);
}

TEST_CASE("a sphere in a mesh box's corner feels both faces, as in a box of planes") {
  const test::glass_and_wall m;
  const double a = 0.05, r = 0.003;
  const auto run = [&](bool mesh) {
    simulation<mesh_config> sim(m.mats);
    if (mesh) {
      const io::stl_triangles soup = open_box(a);
      sim.add_wall(wall::mesh(soup.vertices, soup.triangles), m.steel);
    } else {
      sim.add_wall(wall::plane{}, m.steel);
      sim.add_wall(wall::plane{vec3::Zero(), {1, 0, 0}}, m.steel);
      sim.add_wall(wall::plane{vec3::Zero(), {0, 1, 0}}, m.steel);
    }
    const particle_id p = sim.add(shape::sphere{r}, m.glass, {r + 1e-4, r + 1e-4, 2 * r});
    sim.gravity({-3, -3, -9.81});  // into the corner
    sim.time_step(0.1 * sim.rayleigh_time_step());
    sim.run(0.3);
    return std::pair{sim.position(p), observe(sim).wall_contacts};
  };
  const auto [in_planes, contacts_planes] = run(false);
  const auto [in_mesh, contacts_mesh] = run(true);
  CHECK(contacts_planes == 3);
  CHECK(contacts_mesh == 3);
  CHECK(test::close(in_mesh, in_planes, 1e-9));
  CHECK(in_mesh.x() < r);  // pressed into each face
}

TEST_CASE("a mesh's per-triangle loads add up to its force and sit under the spheres") {
  const test::glass_and_wall m;
  simulation<mesh_config> sim(m.mats);
  const io::stl_triangles soup = open_box(0.05);
  const auto box = sim.add_wall(wall::mesh(soup.vertices, soup.triangles), m.steel);
  const double r = 0.003;
  sim.add(shape::sphere{r}, m.glass, {0.04, 0.01, r});       // over the first floor triangle
  sim.add(shape::sphere{r}, m.glass, {0.01, 0.04, r});       // over the second
  sim.add(shape::sphere{r}, m.glass, {0.025, 0.025, 0.02});  // falling, above the diagonal
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  const auto file = std::filesystem::temp_directory_path() / "pebble_test_triangle_loads.csv";
  sim.run(0.305, io::triangle_load_writer(file, box, 0.1));
  const std::vector<vec3> f = sim.wall_triangle_forces(box);
  REQUIRE(f.size() == 10);
  vec3 sum = vec3::Zero();
  for (const vec3& x : f) sum += x;
  CHECK(test::close(sum, sim.wall_force(box), 1e-12));
  const double weight = 2500 * 4.0 / 3.0 * 3.14159265358979 * r * r * r * 9.81;
  CHECK(-sum.z() == relative(3 * weight, 1e-3));
  CHECK(-f[0].z() > 0.9 * weight);  // the floor's two triangles carry the three spheres
  CHECK(-f[1].z() > 0.9 * weight);
  for (std::size_t t = 2; t < 10; ++t) CHECK(f[t].norm() == 0.0);

  // The series: three intervals, the floor's two triangles loaded in the last, at rest, their
  // normal stresses the forces over the triangles' area (half the floor, 1.25e-3 m^2).
  const test::csv_table series = test::read_csv(file);
  CHECK(series.header == "time,triangle,force_x,force_y,force_z,normal_stress,samples");
  const auto& rows = series.rows;
  REQUIRE(rows.size() >= 2);
  const auto& a = rows[rows.size() - 2];
  const auto& b = rows.back();
  CHECK(a[0] == relative(0.3, 1e-3));
  CHECK(a[1] == 0);
  CHECK(b[1] == 1);
  CHECK(a[5] + b[5] == relative(3 * weight / 1.25e-3, 2e-3));
  CHECK(a[5] == relative(-a[4] / 1.25e-3, 1e-9));
}

TEST_CASE("a turning mesh appears in the VTK series with its triangles where they are") {
  // A box turned by 30 degrees about z through its centre: the written points are the moved
  // corners, and each point's velocity is omega x (x - pivot).
  const auto dir = std::filesystem::temp_directory_path() / "pebble_test_mesh_output";
  std::filesystem::remove_all(dir);
  const test::glass_and_wall m;
  simulation<mesh_config> sim(m.mats);
  const io::stl_triangles soup = open_box(0.05);
  const auto box = sim.add_wall(wall::mesh(soup.vertices, soup.triangles), m.steel);
  sim.add(shape::sphere{0.003}, m.glass, {0.025, 0.025, 0.02});
  const vec3 pivot(0.025, 0.025, 0);
  const double omega = 2.0, turn = 3.14159265358979 / 6;
  sim.set_wall_motion(box, {.pivot = pivot, .axis = {0, 0, 1}, .angle = wall::steady(omega)});
  sim.time_step(turn / omega / 20000);
  for (int s = 0; s < 20000; ++s) sim.step();
  io::vtk_writer write(dir / "box");
  write(sim);
  const std::string xml = test::slurp(dir / "box_walls_000000.vtp");
  const std::vector<double> x = test::data_array(xml, "position");
  const std::vector<double> velocity = test::data_array(xml, "velocity");
  REQUIRE(x.size() == 3 * 30);  // three points per triangle, ten triangles
  const mat3 turned = Eigen::AngleAxisd(turn, vec3::UnitZ()).toRotationMatrix();
  double off = 0, speed_error = 0;
  for (std::size_t p = 0; p < 30; ++p) {
    const vec3 written(x[3 * p], x[3 * p + 1], x[3 * p + 2]);
    const vec3 original = soup.vertices[soup.triangles[p / 3][p % 3]];
    off = std::max(off, (written - (pivot + turned * (original - pivot))).norm());
    const vec3 v(velocity[3 * p], velocity[3 * p + 1], velocity[3 * p + 2]);
    speed_error = std::max(speed_error, (v - omega * vec3::UnitZ().cross(written - pivot)).norm());
  }
  CHECK(off < 1e-9);  // the file's 10 digits of metres
  CHECK(speed_error < 1e-8);
}
