#pragma once
// The hand-written baseline: Hertz-Mindlin, no rolling, spheres, plane walls, velocity Verlet
// with the predicted end-of-step velocity for the damping and the half-step velocity (the one
// that moved the positions) for the tangential springs, written out by hand with nothing
// generic: one fused pass for kick, drift, prediction and the neighbour-list displacement test,
// the contact loops with the force law inlined, one pass for the correction. It implements
// exactly the physics of pebble's composed simulator with the same configuration (a test checks
// that both give the same trajectory), so the benchmark measures what composition costs.
//
// Constructed with `lanes`, it evaluates the sphere-sphere contacts as pebble's vector path does
// (vector_contacts), written out by hand on xsimd batches: the touching pairs compacted into a
// buffer of lanes, the force law on the batch, the loads added lane by lane in candidate order.
// Its two body passes then also run in lanes, `width` bodies at a time read as three batches of
// their packed components.
//
// Its vector locals that GCC 12 would keep on the stack when const are not const, as in pebble's
// kernels (core/lanes.hpp, "Locals that are not const"), so that neither side pays for it.
#include <pebble/core/vec3.hpp>
#include <pebble/state/packed_lanes.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>
#include <xsimd/xsimd.hpp>

namespace pebble::bench {

class hertz_baseline {
 public:
  struct plane {
    vec3 point, normal;
  };
  struct pair_constants {
    double effective_young, effective_shear;
    double normal_damping, tangential_damping;  ///< c_n / sqrt(S_n m*), c_t / sqrt(S_t m*)
    double friction;
    double shear_young_root = 0;  ///< sqrt(G*/E*), set by the constructor
  };
  /// The constants of pebble's Hertz-Mindlin coefficients of a pair (not a plastic one).
  template <class Coefficients>
  static pair_constants constants_of(const Coefficients& c) {
    if (c.plastic) throw std::invalid_argument("the baseline has no plastic normal damping");
    return {c.effective_young, c.effective_shear, c.normal_damping, c.tangential_damping,
            c.friction};
  }

  hertz_baseline(const std::vector<vec3>& x, const std::vector<double>& r, double density,
                 pair_constants particle, pair_constants wall, std::vector<plane> walls,
                 vec3 gravity, double dt, double skin, bool lanes = false)
      : lanes_(lanes),
        x_(x),
        v_(x.size(), vec3::Zero()),
        w_(v_),
        f_(v_),
        t_(v_),
        f_prev_(v_),
        t_prev_(v_),
        v_drift_(v_),
        w_drift_(v_),
        r_(r),
        pp_(with_root(particle)),
        pw_(with_root(wall)),
        gravity_(gravity),
        dt_(dt),
        skin_(skin) {
    for (double ri : r) {
      const double m = density * 4.0 / 3.0 * M_PI * ri * ri * ri;
      inv_m_.push_back(1 / m);
      inv_i_.push_back(1 / (0.4 * m * ri * ri));
      r_max_ = std::max(r_max_, ri);
    }
    for (const plane& p : walls) walls_.push_back({p, {}, {}, {}, vec3::Zero(), vec3::Zero()});
    rebuild();
    forces(0);  // the loads of the start, springs untouched
  }

  void step() {
    const double h = dt_, half = 0.5 * dt_;
    const std::size_t n = x_.size();
    double moved = 0;
    std::size_t i = 0;
    if (lanes_) moved = advance_in_lanes(h, half, i);
    for (; i < n; ++i) {
      const vec3 a = gravity_ + inv_m_[i] * f_[i];
      vec3 v_half = v_[i] + half * a;
      x_[i] += h * v_half;
      v_[i] = v_half + half * a;  // predicted v_{n+1}, corrected below
      vec3 alpha = inv_i_[i] * t_[i];
      v_drift_[i] = v_half;
      w_drift_[i] = w_[i] + half * alpha;
      w_[i] += h * alpha;
      f_prev_[i] = f_[i];
      t_prev_[i] = t_[i];
      moved = std::max(moved, (x_[i] - x_ref_[i]).squaredNorm());
    }
    if (moved > 0.25 * skin_ * skin_) rebuild();
    forces(h);
    i = 0;
    if (lanes_) correct_in_lanes(half, i);
    for (; i < n; ++i) {
      v_[i] += half * inv_m_[i] * (f_[i] - f_prev_[i]);
      w_[i] += half * inv_i_[i] * (t_[i] - t_prev_[i]);
    }
  }

  const std::vector<vec3>& positions() const { return x_; }
  const std::vector<vec3>& velocities() const { return v_; }
  const std::vector<vec3>& angular_velocities() const { return w_; }
  std::size_t touching() const { return touching_; }
  /// The force on wall k, and its torque about the origin, from the last evaluation.
  const vec3& wall_force(std::size_t k) const { return walls_[k].force; }
  const vec3& wall_torque(std::size_t k) const { return walls_[k].torque; }

 private:
  struct wall_list {
    plane p;
    std::vector<std::uint32_t> element;
    std::vector<vec3> spring;
    std::vector<std::uint32_t> old_element;
    vec3 force = vec3::Zero(), torque = vec3::Zero();  ///< on the wall; torque about the origin
  };

  static pair_constants with_root(pair_constants c) {
    c.shear_young_root = std::sqrt(c.effective_shear / c.effective_young);
    return c;
  }

  /// Hertz-Mindlin on one contact; returns the force on i and advances the spring by the
  /// tangential part of v_drift (the relative velocity that moved the positions) times h.
  vec3 hertz_mindlin(const vec3& n, double overlap, const vec3& v_rel, const vec3& v_drift,
                     double h, double radius, double mass, const pair_constants& c,
                     vec3& spring) const {
    const double vn = v_rel.dot(n);
    vec3 vt = v_rel - vn * n;
    const double a = std::sqrt(radius * overlap);
    const double sn = 2 * c.effective_young * a, st = 8 * c.effective_shear * a;
    const double root = std::sqrt(sn * mass);
    const double fn = std::max(0.0, 2.0 / 3.0 * sn * overlap + c.normal_damping * root * vn);
    const double before = spring.squaredNorm();
    if (before != 0) {
      const double along = spring.dot(n);
      spring -= along * n;
      const double share = along * along / before;
      if (share < 1e-4) {
        spring *=
            1 + share * (1.0 / 2 + share * (3.0 / 8 + share * (5.0 / 16 + share * (35.0 / 128))));
      } else {
        const double after = spring.squaredNorm();
        if (after > 0) spring *= std::sqrt(before / after);
      }
    }
    spring += h * (v_drift - v_drift.dot(n) * n);
    vec3 ft = -c.tangential_damping * (2 * c.shear_young_root * root) * vt - st * spring;
    const double limit = c.friction * fn, ft2 = ft.squaredNorm();
    if (ft2 > limit * limit) {
      ft *= limit / std::sqrt(ft2);
      spring = ft * (-1 / st);
    }
    return ft - fn * n;
  }

  /// The loads; the springs advance over h (0: the loads of the state as it is).
  void forces(double h) {
    const std::size_t n = x_.size();
    for (std::size_t i = 0; i < n; ++i) {
      f_[i].setZero();
      t_[i].setZero();
    }
    touching_ = 0;
    if (lanes_)
      pair_forces_in_lanes(h);
    else
      pair_forces(h);
    for (wall_list& wl : walls_) {
      wl.force.setZero();
      wl.torque.setZero();
      for (std::size_t k = 0; k < wl.element.size(); ++k) {
        const std::uint32_t e = wl.element[k];
        const double overlap = r_[e] - (x_[e] - wl.p.point).dot(wl.p.normal);
        if (overlap <= 0) {
          wl.spring[k].setZero();
          continue;
        }
        ++touching_;
        const vec3 nrm = -wl.p.normal;
        const vec3 arm = (r_[e] - 0.5 * overlap) * nrm;
        const vec3 force = hertz_mindlin(nrm, overlap, v_[e] + w_[e].cross(arm),
                                         v_drift_[e] + w_drift_[e].cross(arm), h, r_[e],
                                         1 / inv_m_[e], pw_, wl.spring[k]);
        f_[e] += force;
        t_[e] += arm.cross(force);
        wl.force -= force;
        wl.torque -= (x_[e] + arm).cross(force);
      }
    }
  }

  /// The sphere-sphere loads, one contact at a time.
  void pair_forces(double h) {
    const std::size_t n = x_.size();
    for (std::uint32_t i = 0; i < n; ++i) {
      vec3 xi = x_[i], vi = v_[i], wi = w_[i], vdi = v_drift_[i], wdi = w_drift_[i];
      const double ri = r_[i];
      vec3 fi = vec3::Zero(), ti = vec3::Zero();
      for (std::uint32_t s = row_[i]; s < row_[i + 1]; ++s) {
        const std::uint32_t j = nbr_[s];
        const vec3 d = x_[j] - xi;
        const double reach = ri + r_[j], dist2 = d.squaredNorm();
        if (dist2 >= reach * reach) {
          spring_[s].setZero();
          continue;
        }
        ++touching_;
        const double dist = std::sqrt(dist2), overlap = reach - dist;
        const double mass_sum = inv_m_[i] + inv_m_[j];
        const double q = 1 / (dist * reach * mass_sum);
        const vec3 nrm = d * (reach * mass_sum * q);
        // The arms l_i n and -l_j n lie along the normal: w x arm = l (w x n).
        const double li = ri - 0.5 * overlap, lj = r_[j] - 0.5 * overlap;
        const vec3 v_rel = (vi - v_[j]) + (li * wi + lj * w_[j]).cross(nrm);
        const vec3 v_drift = (vdi - v_drift_[j]) + (li * wdi + lj * w_drift_[j]).cross(nrm);
        const vec3 force =
            hertz_mindlin(nrm, overlap, v_rel, v_drift, h, ri * r_[j] * dist * mass_sum * q,
                          dist * reach * q, pp_, spring_[s]);
        fi += force;
        vec3 turn = nrm.cross(force);
        ti += li * turn;
        f_[j] -= force;
        t_[j] -= -lj * turn;
      }
      f_[i] += fi;
      t_[i] += ti;
    }
  }

  using batch = xsimd::batch<double>;
  static constexpr std::size_t width = batch::size;
  /// Touching pairs waiting for their batch, one per lane, each vector component by component.
  struct lane_buffer {
    std::size_t count = 0;
    std::uint32_t i[width], j[width], slot[width];
    alignas(64) double d[3][width], d2[width], ri[width], rj[width], mass_sum[width];
    alignas(64) double vi[3][width], wi[3][width], vj[3][width], wj[3][width];
    alignas(64) double vdi[3][width], wdi[3][width], vdj[3][width], wdj[3][width];
    alignas(64) double spring[3][width];
    std::uint32_t row = UINT32_MAX;
    vec3 fi = vec3::Zero(), ti = vec3::Zero();
  };
  struct lanes3 {
    batch x, y, z;
  };
  static void put(double (&a)[3][width], std::size_t l, const vec3& v) {
    a[0][l] = v.x();
    a[1][l] = v.y();
    a[2][l] = v.z();
  }
  static lanes3 load(const double (&a)[3][width]) {
    return {batch::load_aligned(a[0]), batch::load_aligned(a[1]), batch::load_aligned(a[2])};
  }
  static void store(const lanes3& v, double (&a)[3][width]) {
    v.x.store_aligned(a[0]);
    v.y.store_aligned(a[1]);
    v.z.store_aligned(a[2]);
  }
  static batch dot(const lanes3& a, const lanes3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static lanes3 cross(const lanes3& a, const lanes3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  static lanes3 scaled(const batch& s, const lanes3& v) { return {s * v.x, s * v.y, s * v.z}; }
  static lanes3 plus(const lanes3& a, const lanes3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  static lanes3 minus(const lanes3& a, const lanes3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
  }
  static lanes3 chosen(const xsimd::batch_bool<double>& c, const lanes3& a, const lanes3& b) {
    return {xsimd::select(c, a.x, b.x), xsimd::select(c, a.y, b.y), xsimd::select(c, a.z, b.z)};
  }

  /// Body i's place in `width` packed vectors. The shuffles between packed vectors and lanes
  /// (per-body scalars spread over the three batches, one component of each vector per lane)
  /// are pebble's (state/packed_lanes.hpp): data movement, no physics.
  static double* flat(std::vector<vec3>& a, std::size_t i) { return a[i].data(); }
  using packed = state::packed_lanes::packed;

  /// The first loop of step() on whole batches of bodies; returns the largest squared
  /// displacement and leaves i at the first body left for the scalar loop.
  double advance_in_lanes(double h, double half, std::size_t& i) {
    alignas(64) double pattern[3 * width];
    for (std::size_t k = 0; k < 3 * width; ++k) pattern[k] = gravity_[static_cast<int>(k % 3)];
    batch moved(0.0);
    for (; i + width <= x_.size(); i += width) {
      const auto index = static_cast<std::uint32_t>(i);
      const packed m = state::packed_lanes::spread_scalars(inv_m_, index);
      const packed inertia = state::packed_lanes::spread_scalars(inv_i_, index);
      packed offset;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t o = k * width;
        const batch f = batch::load_unaligned(flat(f_, i) + o);
        const batch t = batch::load_unaligned(flat(t_, i) + o);
        const batch w = batch::load_unaligned(flat(w_, i) + o);
        const batch a = batch::load_aligned(pattern + o) + m.c[k] * f;
        const batch v_half = batch::load_unaligned(flat(v_, i) + o) + half * a;
        const batch x = batch::load_unaligned(flat(x_, i) + o) + h * v_half;
        const batch alpha = inertia.c[k] * t;
        x.store_unaligned(flat(x_, i) + o);
        (v_half + half * a).store_unaligned(flat(v_, i) + o);
        v_half.store_unaligned(flat(v_drift_, i) + o);
        (w + half * alpha).store_unaligned(flat(w_drift_, i) + o);
        (w + h * alpha).store_unaligned(flat(w_, i) + o);
        f.store_unaligned(flat(f_prev_, i) + o);
        t.store_unaligned(flat(t_prev_, i) + o);
        offset.c[k] = x - batch::load_unaligned(flat(x_ref_, i) + o);
      }
      using state::packed_lanes::component;
      const batch dx = component<0>(offset), dy = component<1>(offset), dz = component<2>(offset);
      moved = xsimd::max(moved, (dx * dx + dy * dy) + dz * dz);  // the order of squaredNorm()
    }
    alignas(64) double lanes[width];
    moved.store_aligned(lanes);
    return *std::max_element(lanes, lanes + width);
  }

  /// The correction loop of step() on whole batches of bodies.
  void correct_in_lanes(double half, std::size_t& i) {
    for (; i + width <= x_.size(); i += width) {
      const auto index = static_cast<std::uint32_t>(i);
      const packed m = state::packed_lanes::spread_scalars(inv_m_, index);
      const packed inertia = state::packed_lanes::spread_scalars(inv_i_, index);
      for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t o = k * width;
        const batch df =
            batch::load_unaligned(flat(f_, i) + o) - batch::load_unaligned(flat(f_prev_, i) + o);
        const batch dt =
            batch::load_unaligned(flat(t_, i) + o) - batch::load_unaligned(flat(t_prev_, i) + o);
        (batch::load_unaligned(flat(v_, i) + o) + half * m.c[k] * df)
            .store_unaligned(flat(v_, i) + o);
        (batch::load_unaligned(flat(w_, i) + o) + half * inertia.c[k] * dt)
            .store_unaligned(flat(w_, i) + o);
      }
    }
  }

  /// The sphere-sphere loads, a batch of touching pairs at a time.
  void pair_forces_in_lanes(double h) {
    const std::uint32_t n = static_cast<std::uint32_t>(x_.size());
    lane_buffer b;
    for (std::uint32_t i = 0; i < n; ++i) {
      vec3 xi = x_[i];
      const double ri = r_[i];
      for (std::uint32_t s = row_[i]; s < row_[i + 1]; ++s) {
        const std::uint32_t j = nbr_[s];
        const vec3 d = x_[j] - xi;
        const double reach = ri + r_[j], dist2 = d.squaredNorm();
        if (dist2 >= reach * reach) {
          spring_[s].setZero();
          continue;
        }
        ++touching_;
        if (b.count == width) evaluate_lanes(b, h);
        const std::size_t l = b.count++;
        b.i[l] = i;
        b.j[l] = j;
        b.slot[l] = s;
        put(b.d, l, d);
        b.d2[l] = dist2;
        b.ri[l] = ri;
        b.rj[l] = r_[j];
        b.mass_sum[l] = inv_m_[i] + inv_m_[j];
        put(b.vi, l, v_[i]);
        put(b.wi, l, w_[i]);
        put(b.vj, l, v_[j]);
        put(b.wj, l, w_[j]);
        put(b.vdi, l, v_drift_[i]);
        put(b.wdi, l, w_drift_[i]);
        put(b.vdj, l, v_drift_[j]);
        put(b.wdj, l, w_drift_[j]);
        put(b.spring, l, spring_[s]);
      }
    }
    if (b.count > 0) evaluate_lanes(b, h);
    if (b.row != UINT32_MAX) {
      f_[b.row] += b.fi;
      t_[b.row] += b.ti;
    }
  }

  /// Hertz-Mindlin on the buffered pairs (lanes past count repeat the first pair), the springs
  /// written back, the loads added in candidate order with each row's own sum added last.
  void evaluate_lanes(lane_buffer& b, double h) {
    for (std::size_t l = b.count; l < width; ++l) {
      for (auto* a : {&b.d, &b.vi, &b.wi, &b.vj, &b.wj, &b.vdi, &b.wdi, &b.vdj, &b.wdj, &b.spring})
        for (int k = 0; k < 3; ++k) (*a)[k][l] = (*a)[k][0];
      for (auto* a : {&b.d2, &b.ri, &b.rj, &b.mass_sum}) (*a)[l] = (*a)[0];
    }
    const pair_constants& c = pp_;
    const batch ri = batch::load_aligned(b.ri), rj = batch::load_aligned(b.rj);
    const batch mass_sum = batch::load_aligned(b.mass_sum);
    const batch dist = xsimd::sqrt(batch::load_aligned(b.d2)), reach = ri + rj;
    const batch overlap = reach - dist, q = 1.0 / (dist * reach * mass_sum);
    const lanes3 n = scaled(reach * mass_sum * q, load(b.d));
    const batch li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
    const lanes3 wj = load(b.wj), wdj = load(b.wdj);
    const lanes3 v_rel =
        plus(minus(load(b.vi), load(b.vj)), cross(plus(scaled(li, load(b.wi)), scaled(lj, wj)), n));
    const lanes3 v_drift = plus(minus(load(b.vdi), load(b.vdj)),
                                cross(plus(scaled(li, load(b.wdi)), scaled(lj, wdj)), n));
    const batch radius = ri * rj * dist * mass_sum * q, mass = dist * reach * q;
    // Hertz-Mindlin, as hertz_mindlin() above, its branches as lane-wise selections.
    const batch vn = dot(v_rel, n);
    const lanes3 vt = minus(v_rel, scaled(vn, n));
    const batch a = xsimd::sqrt(radius * overlap);
    const batch sn = 2 * c.effective_young * a, st = 8 * c.effective_shear * a;
    const batch root = xsimd::sqrt(sn * mass);
    const batch pushed = 2.0 / 3.0 * sn * overlap + c.normal_damping * root * vn;
    const batch fn = xsimd::select(pushed > 0.0, pushed, batch(0.0));
    lanes3 spring = load(b.spring);
    const batch before = dot(spring, spring);
    const auto wound = before != 0.0;
    const batch along = dot(spring, n);
    spring = minus(spring, scaled(along, n));
    const batch share = along * along / xsimd::select(wound, before, batch(1.0));
    const batch series =
        1.0 + share * (1.0 / 2 + share * (3.0 / 8 + share * (5.0 / 16 + share * (35.0 / 128))));
    const batch after = dot(spring, spring);
    const auto rescaled = after > 0.0;
    const batch by_root = xsimd::sqrt(before / xsimd::select(rescaled, after, batch(1.0)));
    const batch scale =
        xsimd::select(share < 1e-4, series, xsimd::select(rescaled, by_root, batch(1.0)));
    spring = chosen(wound, scaled(scale, spring), load(b.spring));
    spring = plus(spring, scaled(batch(h), minus(v_drift, scaled(dot(v_drift, n), n))));
    lanes3 ft = minus(scaled(-c.tangential_damping * (2 * c.shear_young_root * root), vt),
                      scaled(st, spring));
    const batch limit = c.friction * fn, ft2 = dot(ft, ft);
    const auto sliding = ft2 > limit * limit;
    const lanes3 capped = scaled(limit / xsimd::sqrt(xsimd::select(sliding, ft2, batch(1.0))), ft);
    ft = chosen(sliding, capped, ft);
    spring = chosen(sliding, scaled(-1.0 / st, capped), spring);
    const lanes3 force = minus(ft, scaled(fn, n));
    const lanes3 turn = cross(n, force);
    alignas(64) double f[3][width], ti[3][width], tj[3][width];
    store(force, f);
    store(scaled(li, turn), ti);
    store(scaled(-lj, turn), tj);
    store(spring, b.spring);
    for (std::size_t l = 0; l < b.count; ++l) {
      spring_[b.slot[l]] = {b.spring[0][l], b.spring[1][l], b.spring[2][l]};
      if (b.i[l] != b.row) {
        if (b.row != UINT32_MAX) {
          f_[b.row] += b.fi;
          t_[b.row] += b.ti;
        }
        b.row = b.i[l];
        b.fi.setZero();
        b.ti.setZero();
      }
      vec3 fl(f[0][l], f[1][l], f[2][l]);
      b.fi += fl;
      b.ti += vec3(ti[0][l], ti[1][l], ti[2][l]);
      f_[b.j[l]] -= fl;
      t_[b.j[l]] -= vec3(tj[0][l], tj[1][l], tj[2][l]);
    }
    b.count = 0;
  }

  /// Linked cells of edge 2 r_max + skin over the bounding box, rows of j > i sorted, springs
  /// carried over by merging the sorted old and new rows.
  void rebuild() {
    const std::uint32_t n = static_cast<std::uint32_t>(x_.size());
    vec3 lo = x_[0], hi = x_[0];
    for (const vec3& p : x_) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double cell = 2 * r_max_ + skin_;
    int dims[3];
    for (int k = 0; k < 3; ++k) dims[k] = static_cast<int>((hi[k] - lo[k]) / cell) + 1;
    const auto coord = [&](const vec3& p, int k) {
      return std::min(static_cast<int>((p[k] - lo[k]) / cell), dims[k] - 1);
    };
    const auto index = [&](int cx, int cy, int cz) {
      return (static_cast<std::size_t>(cz) * dims[1] + cy) * dims[0] + cx;
    };
    const std::size_t cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    std::vector<std::uint32_t> start(cells + 1, 0), sorted(n), fill;
    for (std::uint32_t i = 0; i < n; ++i)
      ++start[index(coord(x_[i], 0), coord(x_[i], 1), coord(x_[i], 2)) + 1];
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    fill.assign(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i)
      sorted[fill[index(coord(x_[i], 0), coord(x_[i], 1), coord(x_[i], 2))]++] = i;

    std::vector<std::uint32_t> row{0}, nbr;
    for (std::uint32_t i = 0; i < n; ++i) {
      const int cx = coord(x_[i], 0), cy = coord(x_[i], 1), cz = coord(x_[i], 2);
      for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, dims[2] - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, dims[1] - 1); ++y)
          for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, dims[0] - 1); ++x)
            for (std::uint32_t k = start[index(x, y, z)]; k < start[index(x, y, z) + 1]; ++k) {
              const std::uint32_t j = sorted[k];
              const double reach = r_[i] + r_[j] + skin_;
              if (j > i && (x_[j] - x_[i]).squaredNorm() < reach * reach) nbr.push_back(j);
            }
      std::sort(nbr.begin() + row.back(), nbr.end());
      row.push_back(static_cast<std::uint32_t>(nbr.size()));
    }
    std::vector<vec3> spring(nbr.size(), vec3::Zero());
    for (std::uint32_t i = 0; i + 1 < row_.size() && i < n; ++i) {
      std::uint32_t a = row_[i];
      for (std::uint32_t b = row[i]; b < row[i + 1]; ++b) {
        while (a < row_[i + 1] && nbr_[a] < nbr[b]) ++a;
        if (a < row_[i + 1] && nbr_[a] == nbr[b]) spring[b] = spring_[a];
      }
    }
    row_.swap(row);
    nbr_.swap(nbr);
    spring_.swap(spring);

    for (wall_list& wl : walls_) {
      std::vector<std::uint32_t> element;
      std::vector<vec3> carried;
      std::size_t a = 0;
      for (std::uint32_t e = 0; e < n; ++e) {
        if ((x_[e] - wl.p.point).dot(wl.p.normal) >= r_[e] + skin_) continue;
        while (a < wl.element.size() && wl.element[a] < e) ++a;
        element.push_back(e);
        carried.push_back(a < wl.element.size() && wl.element[a] == e ? wl.spring[a]
                                                                      : vec3::Zero());
      }
      wl.element.swap(element);
      wl.spring.swap(carried);
    }
    x_ref_ = x_;
  }

  bool lanes_;
  std::vector<vec3> x_, v_, w_, f_, t_, f_prev_, t_prev_, v_drift_, w_drift_, x_ref_;
  std::vector<double> r_, inv_m_, inv_i_;
  std::vector<std::uint32_t> row_, nbr_;
  std::vector<vec3> spring_;
  std::vector<wall_list> walls_;
  pair_constants pp_, pw_;
  vec3 gravity_;
  double dt_, skin_, r_max_ = 0;
  std::size_t touching_ = 0;
};

}  // namespace pebble::bench
