// The neighbour search against brute force, for polydisperse packings (size ratio 5 and 10),
// and contact histories across rebuilds and renumberings.
#include <pebble/neighbor/verlet_list.hpp>
#include <pebble/neighbor/wall_list.hpp>
#include <pebble/pebble.hpp>
#include <pebble/state/reorder.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <support/scenes.hpp>
#include <utility>

namespace {

using namespace pebble;

struct counted_history {
  int value = 0;
  void mirror() noexcept { value = -value; }  // a sign that follows the pair's sides
};

using pair_set = std::set<std::pair<std::uint32_t, std::uint32_t>>;

pair_set brute_force(const std::vector<vec3>& x, const std::vector<double>& r, double skin) {
  pair_set out;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j)
      if ((x[j] - x[i]).norm() < r[i] + r[j] + skin) out.emplace(i, j);
  return out;
}

template <class History>
pair_set listed(const neighbor::verlet_list<History>& list) {
  pair_set out;
  for (std::uint32_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t s = list.row_begin(i); s < list.row_end(i); ++s)
      out.emplace(i, list.neighbor(s));
  return out;
}

/// Random polydisperse spheres in a box: radii uniform in [r_max / ratio, r_max].
void random_packing(std::size_t n, double ratio, unsigned seed, std::vector<vec3>& x,
                    std::vector<double>& r) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double r_max = 0.005, side = 0.08;
  x.clear();
  r.clear();
  for (std::size_t i = 0; i < n; ++i) {
    x.emplace_back(side * u(rng), side * u(rng), 0.5 * side * u(rng));
    r.push_back(r_max * (1 / ratio + (1 - 1 / ratio) * u(rng)));
  }
}

}  // namespace

TEST_CASE("the Verlet list holds exactly the pairs within the skin (size ratios 1, 5 and 10)") {
  for (double ratio : {1.0, 5.0, 10.0}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      CAPTURE(ratio);
      CAPTURE(seed);
      std::vector<vec3> x;
      std::vector<double> r;
      random_packing(2000, ratio, seed, x, r);
      neighbor::verlet_list<counted_history> list;
      const double skin = 0.0005;
      list.build(x, r, skin, [](std::uint32_t i) { return index_range{i, i + 1}; });
      const pair_set expected = brute_force(x, r, skin);
      REQUIRE(expected.size() > 1000);
      CHECK(listed(list) == expected);
      for (std::uint32_t i = 0; i < list.rows(); ++i)  // rows ascending: what the merge needs
        for (std::uint32_t s = list.row_begin(i) + 1; s < list.row_end(i); ++s)
          CHECK(list.neighbor(s - 1) < list.neighbor(s));
    }
  }
}

TEST_CASE("elements of one body are never paired, every other pair within the skin is") {
  // Bodies of one to four consecutive elements, as clumps number them, packed densely enough
  // that most of a body's elements overlap each other.
  std::vector<vec3> x;
  std::vector<double> r;
  random_packing(2400, 2, 4, x, r);
  std::vector<std::uint32_t> first_of_body{0};
  std::mt19937 rng(8);
  while (first_of_body.back() < x.size())
    first_of_body.push_back(
        std::min<std::uint32_t>(first_of_body.back() + 1 + static_cast<std::uint32_t>(rng() % 4),
                                static_cast<std::uint32_t>(x.size())));
  std::vector<index_range> body(x.size());
  for (std::size_t b = 0; b + 1 < first_of_body.size(); ++b)
    for (std::uint32_t e = first_of_body[b]; e < first_of_body[b + 1]; ++e)
      body[e] = {first_of_body[b], first_of_body[b + 1]};
  for (std::uint32_t b = 0; b + 1 < first_of_body.size(); ++b)  // a body's elements close up
    for (std::uint32_t e = first_of_body[b] + 1; e < first_of_body[b + 1]; ++e)
      x[e] = x[first_of_body[b]] + vec3(0.004 * (e - first_of_body[b]), 0, 0);
  const double skin = 0.0005;
  neighbor::verlet_list<counted_history> list;
  list.build(
      x, r, skin, [&](std::uint32_t i) { return body[i]; }, 3,
      [](auto& task) {
        for (unsigned p = 3; p-- > 0;) task(p);
      });
  pair_set expected;
  std::size_t within_bodies = 0;
  for (const auto& [i, j] : brute_force(x, r, skin)) {
    if (body[i].first == body[j].first)
      ++within_bodies;
    else
      expected.emplace(i, j);
  }
  REQUIRE(within_bodies > 1000);  // the search met many pairs it must leave out
  REQUIRE(expected.size() > 1000);
  CHECK(listed(list) == expected);
}

TEST_CASE("an outlying particle does not break the search (the grid coarsens instead)") {
  std::vector<vec3> x;
  std::vector<double> r;
  random_packing(500, 5, 4, x, r);
  x.emplace_back(1e4, -3e3, 7e2);  // far away: the bounding box becomes huge
  r.push_back(0.005);
  neighbor::verlet_list<counted_history> list;
  list.build(x, r, 0.001, [](std::uint32_t i) { return index_range{i, i + 1}; });
  CHECK(listed(list) == brute_force(x, r, 0.001));
}

namespace {

constexpr double tagged_skin = 0.0008;

int tag(std::uint32_t i, std::uint32_t j) {
  return static_cast<int>(i * 7919 + j);
}

/// A polydisperse packing and its Verlet list, every pair's history tagged with tag(i, j).
struct tagged_packing {
  std::vector<vec3> x;
  std::vector<double> r;
  neighbor::verlet_list<counted_history> list;

  explicit tagged_packing(unsigned seed) {
    random_packing(1500, 5, seed, x, r);
    list.build(x, r, tagged_skin, any_pair);
    for (std::uint32_t i = 0; i < list.rows(); ++i)
      for (std::uint32_t s = list.row_begin(i); s < list.row_end(i); ++s)
        list.history(s).value = tag(i, list.neighbor(s));
  }
  static index_range any_pair(std::uint32_t i) { return {i, i + 1}; }
};

}  // namespace

TEST_CASE("histories of pairs present before and after a rebuild are carried over") {
  tagged_packing packing(5);
  auto& [x, r, list] = packing;
  const pair_set before = listed(list);
  std::mt19937 rng(9);
  std::normal_distribution<double> jitter(0, 0.0003);
  for (vec3& p : x) p += vec3(jitter(rng), jitter(rng), jitter(rng));
  list.build(x, r, tagged_skin, tagged_packing::any_pair);
  std::size_t kept = 0, fresh = 0;
  for (std::uint32_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t s = list.row_begin(i); s < list.row_end(i); ++s) {
      const std::uint32_t j = list.neighbor(s);
      if (before.count({i, j})) {
        CHECK(list.history(s).value == tag(i, j));
        ++kept;
      } else {
        CHECK(list.history(s).value == 0);
        ++fresh;
      }
    }
  CHECK(kept > 1000);
  CHECK(fresh > 100);
}

namespace {

/// A random permutation of n indices: element e becomes new_of_old[e].
std::vector<std::uint32_t> shuffled(std::size_t n, unsigned seed) {
  std::vector<std::uint32_t> p(n);
  std::iota(p.begin(), p.end(), 0u);
  std::mt19937 rng(seed);
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

/// The points renumbered: out[new_of_old[e]] = x[e].
template <class T>
std::vector<T> renumbered(const std::vector<T>& x, const std::vector<std::uint32_t>& new_of_old) {
  std::vector<T> out(x.size());
  for (std::size_t e = 0; e < x.size(); ++e) out[new_of_old[e]] = x[e];
  return out;
}

}  // namespace

TEST_CASE("renumbering the elements keeps every pair's history for the next build") {
  tagged_packing packing(7);
  auto& [x, r, list] = packing;
  const pair_set before = listed(list);
  // Three elements more than the list knows (added since its build), which it must accept.
  for (int k = 0; k < 3; ++k) {
    x.emplace_back(0.02 * k, 0.1, 0.1);
    r.push_back(0.001);
  }
  const std::vector<std::uint32_t> new_of_old = shuffled(x.size(), 12);
  const std::vector<std::uint32_t> old_of_new = state::inverse(new_of_old);
  list.renumber(new_of_old);
  list.build(renumbered(x, new_of_old), renumbered(r, new_of_old), tagged_skin,
             tagged_packing::any_pair);
  std::size_t kept = 0, swapped = 0;
  for (std::uint32_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t s = list.row_begin(i); s < list.row_end(i); ++s) {
      const std::uint32_t a = old_of_new[i], b = old_of_new[list.neighbor(s)];
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      REQUIRE(before.count({lo, hi}) == 1);  // same positions: the same pairs
      CHECK(list.history(s).value == (a < b ? tag(lo, hi) : -tag(lo, hi)));  // swapped: mirrored
      ++kept;
      swapped += a > b;
    }
  CHECK(kept == before.size());
  CHECK(swapped > kept / 4);  // a random renumbering swaps about half
}

TEST_CASE("renumbering a wall's candidates keeps their histories") {
  std::vector<vec3> x;
  std::vector<double> r;
  random_packing(1500, 5, 8, x, r);
  const wall::plane floor{{0, 0, 0.01}, {0, 0, 1}};  // candidates: the elements low in the box
  neighbor::wall_list<counted_history> list;
  list.build(floor, x, r, 0.001);
  REQUIRE(list.size() > 100);
  for (std::size_t k = 0; k < list.size(); ++k)
    list.history(k).value = static_cast<int>(list.element(k)) + 1;
  const std::vector<std::uint32_t> new_of_old = shuffled(x.size(), 13);
  const std::vector<std::uint32_t> old_of_new = state::inverse(new_of_old);
  const std::size_t candidates = list.size();
  list.renumber(new_of_old);
  list.build(floor, renumbered(x, new_of_old), renumbered(r, new_of_old), 0.001);
  REQUIRE(list.size() == candidates);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (k > 0) CHECK(list.element(k - 1) < list.element(k));
    CHECK(list.history(k).value == static_cast<int>(old_of_new[list.element(k)]) + 1);
  }
}

TEST_CASE("a list built in pieces, in any order, equals one built whole") {
  std::vector<vec3> x;
  std::vector<double> r;
  random_packing(1500, 5, 6, x, r);
  const double skin = 0.0008;
  const auto any = [](std::uint32_t i) { return index_range{i, i + 1}; };
  const auto backwards = [](unsigned parts) {
    return [parts](auto& task) {
      for (unsigned p = parts; p-- > 0;) task(p);
    };
  };
  neighbor::verlet_list<counted_history> whole, pieces;
  whole.build(x, r, skin, any);
  pieces.build(x, r, skin, any, 3, backwards(3));
  for (auto* list : {&whole, &pieces})
    for (std::uint32_t i = 0; i < list->rows(); ++i)
      for (std::uint32_t s = list->row_begin(i); s < list->row_end(i); ++s)
        list->history(s).value = static_cast<int>(i * 7919 + list->neighbor(s));
  std::mt19937 rng(10);
  std::normal_distribution<double> jitter(0, 0.0003);
  for (vec3& p : x) p += vec3(jitter(rng), jitter(rng), jitter(rng));
  whole.build(x, r, skin, any);
  pieces.build(x, r, skin, any, 5, backwards(5));  // a different number of pieces this time
  REQUIRE(whole.rows() == pieces.rows());
  REQUIRE(whole.size() == pieces.size());
  REQUIRE(whole.size() > 1000);
  bool same = true;
  for (std::uint32_t i = 0; i < whole.rows(); ++i) {
    same = same && whole.row_begin(i) == pieces.row_begin(i);
    for (std::uint32_t s = whole.row_begin(i); s < whole.row_end(i); ++s)
      same = same && whole.neighbor(s) == pieces.neighbor(s) &&
             whole.history(s).value == pieces.history(s).value;
  }
  CHECK(same);
}

namespace {

/// 60 polydisperse spheres poured into a corner: they collide, slide and rest on each other.
std::vector<vec3> pour(double skin, std::uint64_t& builds) {
  test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 60; ++i)
    sim.add(shape::sphere{0.001 + 0.004 * u(rng)}, m.glass,
            {0.011 * (i % 4), 0.011 * ((i / 4) % 4), 0.006 + 0.011 * (i / 16)});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  sim.add_wall(wall::plane{{-0.006, 0, 0}, {1, 0, 0}}, m.steel);
  sim.add_wall(wall::plane{{0, -0.006, 0}, {0, 1, 0}}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.skin(skin);
  sim.time_step(0.1 * sim.rayleigh_time_step());
  std::size_t contact_steps = 0;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    if (k % 100 == 0) contact_steps += observe(sim).particle_contacts > 5;
  }
  REQUIRE(contact_steps > 300);  // the spheres do rest and slide on each other
  builds = sim.list_builds();
  std::vector<vec3> x;
  for (std::uint32_t i = 0; i < sim.size(); ++i) x.push_back(sim.position({i}));
  return x;
}
}  // namespace

TEST_CASE("rebuilds change nothing: a pour with a small skin matches one that never rebuilds") {
  std::uint64_t many = 0, once = 0;
  const auto a = pour(0.0001, many);
  const auto b = pour(1.0, once);  // a skin larger than the scene: one build, all pairs listed
  REQUIRE(many > 50);
  REQUIRE(once == 1);
  // The same arithmetic in the same order: histories carried over exactly give identical runs.
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == b[i]);
}
