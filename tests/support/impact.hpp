#pragma once
// A head-on impact measured from positions and loads: two equal spheres approaching each other,
// or one sphere falling onto the plane z = 0. Used by the impact verification, the stress tests
// and the accuracy benchmark.
#include <pebble/pebble.hpp>

#include <algorithm>
#include <optional>
#include <support/bundle.hpp>

namespace pebble::test {

struct measured_impact {
  double max_overlap = 0, max_force = 0, contact_time = 0, restitution = 0;
};

/// Approach speed v, spheres of `radius` and material `body`; against a plane of material
/// `wall`, or a second sphere when `wall` is empty. The run ends when the contact opens (the
/// contact time interpolated linearly inside the step) or after 10^6 steps.
template <class Cfg>
measured_impact run_impact(typename Cfg::contact law, const materials& mats, material_id body,
                           std::optional<material_id> wall, double v, double dt,
                           double radius = 0.005) {
  simulation<Cfg> sim(mats, law);
  const double r = radius, gap = 2e-4 * radius;
  particle_id a, b;
  if (wall) {
    a = sim.add(shape::sphere{r}, body, {0, 0, r + gap}, {0, 0, -v});
    sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, *wall);
  } else {
    a = sim.add(shape::sphere{r}, body, {0, 0, 0}, {0.5 * v, 0, 0});
    b = sim.add(shape::sphere{r}, body, {2 * r + gap, 0, 0}, {-0.5 * v, 0, 0});
  }
  sim.time_step(dt);
  sim.on_warning([](const std::string&) {});  // callers choose coarse steps on purpose
  const auto overlap = [&] {
    return wall ? r - sim.position(a).z() : 2 * r - (sim.position(b) - sim.position(a)).norm();
  };
  measured_impact out;
  double previous = overlap(), start = -1;
  for (long k = 0; k < 1000000; ++k) {
    sim.step();
    const double now = overlap();
    out.max_overlap = std::max(out.max_overlap, now);
    out.max_force = std::max(out.max_force, sim.force(a).norm());
    if (previous <= 0 && now > 0) start = sim.time() - dt * now / (now - previous);
    if (start >= 0 && previous > 0 && now <= 0) {
      out.contact_time = sim.time() - dt * (-now) / (previous - now) - start;
      break;
    }
    previous = now;
  }
  const double rebound = wall ? sim.velocity(a).z() : sim.velocity(b).x() - sim.velocity(a).x();
  out.restitution = rebound / v;
  return out;
}

/// A sphere of `radius` hitting the plane z = 0 at normal speed vn and tangential speed vt
/// along x, without spin; returns its velocity and angular velocity once it has left.
struct oblique_outcome {
  vec3 velocity, angular_velocity;
};

template <class Cfg>
oblique_outcome run_oblique(typename Cfg::contact law, const materials& mats, material_id body,
                            material_id wall, double vn, double vt, double dt,
                            double radius = 0.005) {
  simulation<Cfg> sim(mats, law);
  const double r = radius;
  sim.add(shape::sphere{r}, body, {0, 0, r + 2e-5 * r}, {vt, 0, -vn});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, wall);
  sim.time_step(dt);
  sim.on_warning([](const std::string&) {});
  while (sim.position({0}).z() < r + 4e-5 * r) sim.step();
  return {sim.velocity({0}), sim.angular_velocity({0})};
}

}  // namespace pebble::test
