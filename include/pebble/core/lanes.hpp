#pragma once
// The number types the contact laws and rolling models are written over: double for the scalar
// path, and a batch of doubles (one contact per lane) for the vector path. A policy written
// with the functions of namespace `lane` (choose, max, min, sqrt, all, any) and with vec3_of<T>
// for its vectors runs in both. For double every function is the plain scalar operation, so the
// scalar path computes what it computed before the laws were templated, to the bit.
//
// The vector path is built on xsimd (Debian's libxsimd-dev, header-only): batches of the widest
// double registers the compiler targets (2 lanes for the portable x86-64 build, 4 with AVX2, 8
// with AVX-512; docs/benchmarks.md says why xsimd). Without xsimd only the scalar path exists.
//
// Locals that are not const. In the contact kernels, vectors, batches and the structs built from
// them (frames, geometries, loads) are declared without const even where they are never changed.
// GCC 12's scalar replacement of aggregates gives up on a const local of aggregate type whose
// value is stored into it after inlining ("a store to a read-only decl" in its
// -fdump-tree-sra-details), and such a local then lives on the stack: a store where it is made
// and a load at every use. Dropping const from those locals cut the lane kernel of the settled
// bed from 5 062 691 to 4 749 828 instructions per step, and the scalar walk from 5 098 579 to
// 4 786 291 (callgrind, portable build; docs/benchmarks.md). A policy author need not follow
// the rule: in pebble's own laws it saved under 0.2 %.
#include <pebble/core/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#if __has_include(<xsimd/xsimd.hpp>)
#include <xsimd/xsimd.hpp>
#define PEBBLE_HAS_LANES 1
#else
#define PEBBLE_HAS_LANES 0
#endif

namespace pebble {

namespace lane {

/// The vector of a number type: Eigen's for double, lane_vec3 for a batch.
template <class T>
struct vector_of {
  using type = vec3;
};

}  // namespace lane

template <class T>
using vec3_of = typename lane::vector_of<T>::type;

namespace lane {

// Scalar forms. The choices keep the operand order of the scalar code they replace (std::max's
// comparison, a ternary), so that the scalar path is unchanged to the bit.
inline double choose(bool condition, double yes, double no) noexcept {
  return condition ? yes : no;
}
inline vec3 choose(bool condition, const vec3& yes, const vec3& no) noexcept {
  return condition ? yes : no;
}
inline double max(double a, double b) noexcept {
  return std::max(a, b);
}
inline double min(double a, double b) noexcept {
  return std::min(a, b);
}
inline double sqrt(double a) noexcept {
  return std::sqrt(a);
}
inline bool all(bool condition) noexcept {
  return condition;
}
inline bool any(bool condition) noexcept {
  return condition;
}
/// f applied to each lane; for a scalar, to the scalar. For functions without a lane form whose
/// result must match the scalar path exactly (std::pow).
template <class F>
double each(double a, F&& f) noexcept {
  return f(a);
}

/// How many contacts a number type carries.
template <class T>
inline constexpr std::size_t width = 1;

/// The value at p as the number type T: one double, or a batch of the doubles from p on.
template <class T>
T load(const double* p) noexcept {
  return *p;
}
/// A condition's lanes as bits, lane k at bit k.
inline std::uint64_t bits(bool condition) noexcept {
  return condition;
}
/// The bits of the first `count` lanes of T (all of them when count exceeds its width).
template <class T>
std::uint64_t first_lanes(std::size_t count) noexcept {
  return count >= width<T> ? ~std::uint64_t{0} >> (64 - width<T>) : (std::uint64_t{1} << count) - 1;
}

}  // namespace lane

#if PEBBLE_HAS_LANES

/// A 3-vector with one contact per lane in each component: the subset of Eigen's vector
/// interface the laws use.
template <class B>
struct lane_vec3 {
  B c[3];

  static lane_vec3 Zero() noexcept { return {{B(0.0), B(0.0), B(0.0)}}; }
  /// Every lane holding v.
  static lane_vec3 broadcast(const vec3& v) noexcept { return {{B(v.x()), B(v.y()), B(v.z())}}; }

  B& x() noexcept { return c[0]; }
  B& y() noexcept { return c[1]; }
  B& z() noexcept { return c[2]; }
  const B& x() const noexcept { return c[0]; }
  const B& y() const noexcept { return c[1]; }
  const B& z() const noexcept { return c[2]; }

  // The sums are ordered as Eigen orders them for a 3-vector, (a0 b0 + a1 b1) + a2 b2.
  B dot(const lane_vec3& o) const noexcept { return c[0] * o.c[0] + c[1] * o.c[1] + c[2] * o.c[2]; }
  B squaredNorm() const noexcept { return dot(*this); }
  B norm() const noexcept { return sqrt(squaredNorm()); }  // the number type's own, by ADL
  lane_vec3 cross(const lane_vec3& o) const noexcept {
    return {{c[1] * o.c[2] - c[2] * o.c[1], c[2] * o.c[0] - c[0] * o.c[2],
             c[0] * o.c[1] - c[1] * o.c[0]}};
  }

  lane_vec3 operator-() const noexcept { return {{-c[0], -c[1], -c[2]}}; }
  lane_vec3& operator+=(const lane_vec3& o) noexcept {
    for (int a = 0; a < 3; ++a) c[a] += o.c[a];
    return *this;
  }
  lane_vec3& operator-=(const lane_vec3& o) noexcept {
    for (int a = 0; a < 3; ++a) c[a] -= o.c[a];
    return *this;
  }
  template <class S>
  lane_vec3& operator*=(const S& s) noexcept {
    for (int a = 0; a < 3; ++a) c[a] *= s;
    return *this;
  }
  friend lane_vec3 operator+(lane_vec3 a, const lane_vec3& b) noexcept { return a += b; }
  friend lane_vec3 operator-(lane_vec3 a, const lane_vec3& b) noexcept { return a -= b; }
  friend lane_vec3 operator*(const B& s, const lane_vec3& v) noexcept {
    return {{s * v.c[0], s * v.c[1], s * v.c[2]}};
  }
  friend lane_vec3 operator*(const lane_vec3& v, const B& s) noexcept {
    return {{v.c[0] * s, v.c[1] * s, v.c[2] * s}};
  }
  friend lane_vec3 operator/(const lane_vec3& v, const B& s) noexcept {
    return {{v.c[0] / s, v.c[1] / s, v.c[2] / s}};
  }
  friend lane_vec3 operator*(double s, const lane_vec3& v) noexcept { return B(s) * v; }
  friend lane_vec3 operator*(const lane_vec3& v, double s) noexcept { return v * B(s); }
};

/// Part of v perpendicular to the unit vector n, in every lane (core/vec3.hpp's for one).
template <class B>
lane_vec3<B> tangential_part(const lane_vec3<B>& v, const lane_vec3<B>& n) noexcept {
  return v - v.dot(n) * n;
}

namespace lane {

/// The vector path's number type: a batch of the widest double registers targeted.
using batch = xsimd::batch<double>;
using mask = xsimd::batch_bool<double>;

template <>
struct vector_of<batch> {
  using type = lane_vec3<batch>;
};
template <>
inline constexpr std::size_t width<batch> = batch::size;

inline batch choose(const mask& condition, const batch& yes, const batch& no) noexcept {
  return xsimd::select(condition, yes, no);
}
inline lane_vec3<batch> choose(const mask& condition, const lane_vec3<batch>& yes,
                               const lane_vec3<batch>& no) noexcept {
  return {{choose(condition, yes.c[0], no.c[0]), choose(condition, yes.c[1], no.c[1]),
           choose(condition, yes.c[2], no.c[2])}};
}
// std::max(a, b) is (a < b) ? b : a and std::min(a, b) is (b < a) ? b : a; the same choices
// give the same lanes where the hardware min and max would differ (signed zeros, NaN).
inline batch max(const batch& a, const batch& b) noexcept {
  return xsimd::select(a < b, b, a);
}
inline batch min(const batch& a, const batch& b) noexcept {
  return xsimd::select(b < a, b, a);
}
inline batch sqrt(const batch& a) noexcept {
  return xsimd::sqrt(a);
}
inline bool all(const mask& condition) noexcept {
  return xsimd::all(condition);
}
inline bool any(const mask& condition) noexcept {
  return xsimd::any(condition);
}
template <>
inline batch load<batch>(const double* p) noexcept {
  return batch::load_unaligned(p);
}
/// A condition register's lanes as bits. xsimd 8 (Debian 12) has no such operation: the
/// register is an AVX-512 mask already, or a vector whose sign bits are read out.
template <class Register>
std::uint64_t register_bits(const Register& r) noexcept {
  if constexpr (std::is_integral_v<Register>) return r;
#if defined(__AVX__)
  else if constexpr (sizeof(Register) == 32)
    return static_cast<std::uint64_t>(_mm256_movemask_pd(r));
#endif
  else
    return static_cast<std::uint64_t>(_mm_movemask_pd(r));
}
inline std::uint64_t bits(const mask& condition) noexcept {
  return register_bits<mask::register_type>(condition);
}
template <class F>
batch each(const batch& a, F&& f) noexcept {
  alignas(batch::arch_type::alignment()) double values[batch::size];
  a.store_aligned(values);
  for (double& v : values) v = f(v);
  return batch::load_aligned(values);
}

}  // namespace lane

#endif

}  // namespace pebble
