// How many of a settled clump bed's element-pair candidates a test of the bodies' bounding
// spheres could skip: the element pairs listed (surface gap below the skin) whose bodies'
// bounding spheres, centred on the bodies' centres of mass, are apart. A body-pair test before
// the element pairs can save at most these; it costs one test per listed body pair. Printed for
// the settled beds of bench_clump_bed (4000 bodies, skin 0.1 d), spheres for reference.
//
//   bench_clump_candidates
#include <cstdio>
#include <set>
#include <support/shaped_bed.hpp>
#include <utility>
#include <vector>

namespace {

using namespace pebble;

constexpr std::size_t n = 4000;

template <class Sim>
void count(const char* label, Sim&& sim) {
  for (int k = 0; k < 200; ++k) sim.step();
  const auto& bodies = sim.bodies();
  const std::vector<vec3>& x = bodies.element_positions();
  const std::vector<double>& r = bodies.element_radii();
  std::vector<double> bound(bodies.size(), 0.0);  // bounding radius about the centre of mass
  for (std::uint32_t e = 0; e < x.size(); ++e) {
    const std::uint32_t b = bodies.body_of(e);
    bound[b] = std::max(bound[b], (x[e] - bodies.position[b]).norm() + r[e]);
  }
  neighbor::verlet_list<rolling::no_history> list;
  list.build(x, r, sim.skin(), [&](std::uint32_t i) {
    const std::uint32_t b = bodies.body_of(i);
    return index_range{bodies.first_element(b), bodies.first_element(b + 1)};
  });
  std::size_t touching = 0, bounds_apart = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> body_pairs;
  for (std::uint32_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t slot = list.row_begin(i); slot < list.row_end(i); ++slot) {
      const std::uint32_t j = list.neighbor(slot);
      const std::uint32_t a = bodies.body_of(i), b = bodies.body_of(j);
      body_pairs.insert({std::min(a, b), std::max(a, b)});
      const double reach = r[i] + r[j];
      if ((x[j] - x[i]).squaredNorm() < reach * reach) ++touching;
      const double bounds = bound[a] + bound[b];
      if ((bodies.position[b] - bodies.position[a]).squaredNorm() >= bounds * bounds)
        ++bounds_apart;
    }
  const auto per = [](std::size_t a, std::size_t b) {
    return static_cast<double>(a) / static_cast<double>(b);
  };
  std::printf(
      "%-22s element candidates %6zu, touching %6zu (%.2f candidates per contact), body pairs "
      "%6zu (%.2f element candidates each); bounding spheres apart: %zu candidates (%.1f %%)\n",
      label, list.size(), touching, per(list.size(), touching), body_pairs.size(),
      per(list.size(), body_pairs.size()), bounds_apart, 100 * per(bounds_apart, list.size()));
}

}  // namespace

int main() {
  const bench::bed_materials m;
  const shape::sphere sphere{0.005};
  count("spheres", bench::load_shaped(
                       bench::settled_shaped_bed("sphere", sphere, n, 1.05 * bench::bead_diameter),
                       sphere, m));
  const shape::clump tri = bench::tri_sphere();
  count("tri-sphere clumps",
        bench::load_shaped(
            bench::settled_shaped_bed("tri_sphere", tri, n, 1.6 * bench::bead_diameter), tri, m));
  // The rods settled as axisymmetric clumps (as bench_clump_bed does), loaded as general ones.
  count("three-sphere rods",
        bench::load_shaped(bench::settled_shaped_bed("rod", bench::rod_axisymmetric(), n,
                                                     2.1 * bench::bead_diameter),
                           bench::rod_general(), m));
}
