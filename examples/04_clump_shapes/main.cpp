// Clump shapes and their fidelity: Favier's inscribed axisymmetric clumps for a cylinder, a
// prolate and an oblate spheroid and a tapered cylinder with 1 to 20 elements (volume error and
// largest surface deviation against the solid), the Santos et al. multi-sphere particles fitted
// to their tabulated volumes and areas, and sand-like grains. Writes each shape as a clump file
// under out/04_clump_shapes/.
#include <pebble/io/clump_file.hpp>
#include <pebble/clumps.hpp>
#include <pebble/shape/generate/equal_spheres.hpp>
#include <pebble/shape/generate/profile.hpp>
#include <pebble/shape/generate/sand.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main() {
  using namespace pebble;
  namespace gen = pebble::shape::generate;
  const std::filesystem::path out = "out/04_clump_shapes";
  std::filesystem::create_directories(out);
  const double d = 0.01;
  struct solid {
    const char* name;
    gen::profile p;
    double width;
  };
  const std::vector<solid> solids{{"cylinder k=2", gen::cylinder(d, 2), d},
                                  {"cylinder k=4", gen::cylinder(d, 4), d},
                                  {"prolate 2:1", gen::spheroid(d, d / 2), d},
                                  {"oblate 1:2", gen::spheroid(d / 4, d / 2), d},
                                  {"taper 2:1", gen::cone(2 * d, d / 2, d / 4), d}};
  std::printf("pebble example 04: clump shapes\n\n");
  std::printf(
      "Favier inscribed axisymmetric clumps: volume error %% / largest surface deviation (%% of "
      "width)\n");
  std::printf("  %-14s", "solid");
  const std::vector<int> counts{1, 2, 3, 5, 10, 20};
  for (int n : counts) std::printf("  %11d", n);
  std::printf("\n");
  for (const auto& s : solids) {
    std::printf("  %-14s", s.name);
    for (int n : counts) {
      try {
        const auto c = gen::inscribe(s.name, s.p, n);
        const auto f = gen::measure(c, s.p);
        std::printf("  %5.1f/%5.1f", 100 * f.volume_error, 100 * f.surface_deviation / s.width);
      } catch (const invalid_parameter&) {
        std::printf("  %11s", "apart");  // the inscribed elements do not reach each other
      }
    }
    std::printf("\n");
  }
  std::printf("  ('apart': so few elements inscribed in the solid do not touch each other)\n\n");

  std::printf("Santos et al. Shapes 2-4 (Table 2), inside the 10 mm circumscribed sphere\n");
  std::printf("  %-9s %-9s %9s %9s %8s %10s %10s %12s\n", "particle", "layout", "V [mm3]",
              "A [mm2]", "psi", "d [mm]", "s [mm]", "bound [mm]");
  const char* layouts[] = {"pair", "triangle", "triangle"};
  for (int k = 2; k <= 4; ++k) {
    const shape::clump c = gen::santos_particle(k);
    const auto m = gen::measure_union(c.input_elements());
    const auto& e = c.input_elements();
    std::printf("  shape-%d   %-9s %9.2f %9.2f %8.3f %10.3f %10.3f %12.3f\n", k, layouts[k - 2],
                m.volume * 1e9, m.area * 1e6, gen::sphericity(m.volume, m.area), 2e3 * e[0].radius,
                1e3 * (e[1].centre - e[0].centre).norm(), 2e3 * c.bounding_radius());
    io::write_clump(out / ("santos-shape-" + std::to_string(k) + ".txt"), c);
  }
  std::printf("\nSand-like grains (d_eq = 0.34 mm)\n  %-8s %8s %10s %10s\n", "spheres", "target",
              "aspect", "V error");
  const double volume = 4.0 / 3 * M_PI * std::pow(0.00017, 3);
  for (double aspect : {1.11, 1.5, 1.92}) {
    for (int n : {6, 8}) {
      const shape::clump c =
          gen::sand_grain("grain", n, aspect, volume, static_cast<unsigned>(n * 31 + aspect * 100));
      std::printf("  %-8d %8.2f %10.3f %+9.2e\n", n, aspect, gen::aspect_ratio(c),
                  c.volume() / volume - 1);
      char name[64];
      std::snprintf(name, sizeof name, "sand-%d-%.2f.txt", n, aspect);
      io::write_clump(out / name, c);
    }
  }
  std::printf("\n  wrote clump files to %s\n", out.string().c_str());
}
