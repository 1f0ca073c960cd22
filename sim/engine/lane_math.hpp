// The arithmetic the contact law is written in (contact_effects.hpp): 3-vectors
// as three numbers of type T, and a choice between two outcomes that each host
// of the law makes its own way. The block kernel (pair_block.hpp) runs the law
// once per lane of a vectorised loop; grain_contact() and wall_contact()
// (contact_kernel.hpp) run it for one contact. Every operation is spelled out
// in the order it is rounded (the engine builds with -ffp-contract=off), so
// both hosts give the same bits.
#pragma once
#include <cmath>

#include "engine/particles.hpp"

// The law is a handful of small functions; force them inline so that each
// effect combination compiles to one loop body (GCC otherwise keeps calls,
// and a call in the block loop stops it being vectorised).
#define MALT_SIM_INLINE [[gnu::always_inline]] inline

namespace malt::sim {

// Structs in the law (vectors, the contact frame, results) are held in
// non-const locals on purpose: GCC does not split a const struct that a
// call initialises into plain numbers, and the block loop then is not
// vectorised.

/// A 3-vector as plain numbers (value-initialised: zero).
template <class T>
struct V3 {
  T x, y, z;
};

template <class T>
MALT_SIM_INLINE V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
MALT_SIM_INLINE V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
MALT_SIM_INLINE V3<T> operator*(T s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
MALT_SIM_INLINE V3<T> operator*(const V3<T>& a, T s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
MALT_SIM_INLINE V3<T> operator/(const V3<T>& a, T s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T>
MALT_SIM_INLINE bool operator==(const V3<T>& a, const V3<T>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
template <class T>
MALT_SIM_INLINE T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// a × b, each component rounded as Eigen's cross() rounds it.
template <class T>
MALT_SIM_INLINE V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

MALT_SIM_INLINE V3<double> v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
MALT_SIM_INLINE Vec3 vec3(const V3<double>& v) { return Vec3(v.x, v.y, v.z); }
MALT_SIM_INLINE Vec3 vec3(const V3<float>& v) { return Vec3(double{v.x}, double{v.y}, double{v.z}); }

/// `c ? a : b` per component, written so that a vectorised loop blends
/// instead of branching.
template <class T>
MALT_SIM_INLINE T select(bool c, T a, T b) {
  return c ? a : b;
}
template <class T>
MALT_SIM_INLINE V3<T> select(bool c, const V3<T>& a, const V3<T>& b) {
  return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z};
}

/// How a host takes the law's limits (Coulomb, Eq. 2) and other two-way
/// choices.
enum class Eval {
  /// Both outcomes computed, one kept: no branch, so the block loop
  /// vectorises (the engine's -fno-trapping-math lets the discarded side
  /// divide by zero harmlessly).
  kLanes,
  /// Only the outcome taken: one contact at a time, where a sliding or
  /// limited contact is rare, the branch predicts well and skips the
  /// divisions and roots of the other side.
  kBranches,
};

/// The value of `if_true()` when `c`, else of `if_false()`, evaluated as
/// `How` says. Both give the same bits; only the work done differs.
template <Eval How, class A, class B>
MALT_SIM_INLINE auto choose(bool c, A if_true, B if_false) {
  if constexpr (How == Eval::kLanes) {
    auto a = if_true();
    auto b = if_false();
    return select(c, a, b);
  } else {
    return c ? if_true() : if_false();
  }
}

}  // namespace malt::sim
