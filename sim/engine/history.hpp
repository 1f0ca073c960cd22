// What a contact remembers between steps, declared part by part together with
// the effect that owns each part (HistoryParts below). Everything that holds,
// copies, clears or saves histories is derived from that list: the neighbour
// list's arrays (one per part) and the carry-over at a rebuild
// (neighbor_list.*), clearing the parts of an effect switched off, forgetting
// an ended contact (forget<E>), the block kernel's lanes (pair_block.hpp), the
// contacts with the walls (floor, intruder: one PairHistory per grain and
// wall, engine/world.hpp) and the checkpoint layout (io/checkpoint.cpp). A new
// effect with a history adds a member to PairHistoryOf and its part to
// HistoryParts, nothing else.
#pragma once
#include <cstdint>
#include <type_traits>
#include <utility>

#include "engine/effects.hpp"
#include "engine/lane_math.hpp"

namespace malt::sim {

/// One contact's history (a pair's, or a grain's against the floor or the
/// intruder), in numbers of type T (double but in the block kernel of a
/// single-precision build, pair_block.hpp). Value-initialised: a contact
/// that never touched.
template <class T>
struct PairHistoryOf {
  V3<T> shear{};  ///< tangential spring ξ [m]
  V3<T> roll{};   ///< rolling rotation δθ_r [rad]
  T twist{0};     ///< twisting rotation δθ_s [rad]
  // Flags are 16-bit on purpose: a store through a byte type may alias any
  // object, which would make the compiler reload every array pointer of the
  // force loop after each one.
  std::uint16_t bonded{0};   ///< Eq. 3: was in contact, the tail applies (0/1)
  std::uint16_t touched{0};  ///< holds state (cheap test before clearing it) (0/1)
};
using PairHistory = PairHistoryOf<double>;

/// The number type the neighbour lists store the histories' numbers in (the
/// build's MALT_SIM_LIST_REAL, sim/CMakeLists.txt): double, or float to
/// measure what single precision buys (docs/sim-performance.md). Wall
/// contacts, checkpoints and PairHistory itself stay double.
#ifndef MALT_SIM_LIST_REAL
#define MALT_SIM_LIST_REAL double
#endif
using ListReal = MALT_SIM_LIST_REAL;

/// A history value with its numbers in type R: a number or a 3-vector in R,
/// a flag as it is.
template <class V, class R>
struct ValueIn {
  using type = V;
};
template <class R>
struct ValueIn<double, R> {
  using type = R;
};
template <class R>
struct ValueIn<V3<double>, R> {
  using type = V3<R>;
};

/// A history value in another number type (the same value when both are double).
template <class To>
MALT_SIM_INLINE To convert_value(std::uint16_t a) {
  return a;
}
template <class To, class S>
MALT_SIM_INLINE To convert_value(S a) {
  return static_cast<To>(a);
}
template <class To, class S>
MALT_SIM_INLINE To convert_value(const V3<S>& a) {
  using T = decltype(To{}.x);
  return {static_cast<T>(a.x), static_cast<T>(a.y), static_cast<T>(a.z)};
}

/// The owner of a part that belongs to the contact itself, not to an effect.
constexpr std::uint32_t kTheContact = 0;

/// One part of PairHistory: its member and the effect that owns it. Member
/// gives the part's name and names its member once, for a history of any
/// number type (Member::in(h)): how everything reaches it, and where its
/// Value (a 3-vector, a number or a 0/1 flag, std::uint16_t) comes from.
template <class Member, std::uint32_t Owner>
struct HistoryPart : Member {
  using Value = std::remove_reference_t<decltype(Member::in(std::declval<PairHistory&>()))>;
  static_assert(std::is_same_v<Value, V3<double>> || std::is_same_v<Value, double> ||
                    std::is_same_v<Value, std::uint16_t>,
                "a history part is a 3-vector, a number or a flag");
  static constexpr std::uint32_t owner = Owner;
  static constexpr bool is_flag = std::is_same_v<Value, std::uint16_t>;
  /// Whether the effects E read and write this part (never the contact's own).
  template <class E>
  static constexpr bool used_by = (Owner & E::mask) != 0;
};

// Each part's name and member, in a history of any number type H.
struct ShearMember {
  static constexpr const char* name = "shear";
  template <class H>
  MALT_SIM_INLINE static auto& in(H& h) {
    return h.shear;
  }
};
struct RollMember {
  static constexpr const char* name = "roll";
  template <class H>
  MALT_SIM_INLINE static auto& in(H& h) {
    return h.roll;
  }
};
struct TwistMember {
  static constexpr const char* name = "twist";
  template <class H>
  MALT_SIM_INLINE static auto& in(H& h) {
    return h.twist;
  }
};
struct BondedMember {
  static constexpr const char* name = "bonded";
  template <class H>
  MALT_SIM_INLINE static auto& in(H& h) {
    return h.bonded;
  }
};
struct TouchedMember {
  static constexpr const char* name = "touched";
  template <class H>
  MALT_SIM_INLINE static auto& in(H& h) {
    return h.touched;
  }
};

using ShearPart = HistoryPart<ShearMember, kTangential>;
using RollPart = HistoryPart<RollMember, kRolling>;
using TwistPart = HistoryPart<TwistMember, kTwisting>;
using BondedPart = HistoryPart<BondedMember, kCohesion>;
/// Kept by the neighbour list (and the wall contacts) for every contact.
using TouchedPart = HistoryPart<TouchedMember, kTheContact>;

/// Part P's value as a neighbour list stores it.
template <class P>
using Stored = typename ValueIn<typename P::Value, ListReal>::type;

template <class... P>
struct PartList {
  static constexpr std::size_t count = sizeof...(P);
  static constexpr std::size_t flags = (std::size_t{P::is_flag} + ... + 0);
  /// Calls f(P{}) for each part, in order.
  template <class F>
  MALT_SIM_INLINE static void each(F&& f) {
    (f(P{}), ...);
  }
};
/// Every part, in checkpoint order.
using HistoryParts = PartList<ShearPart, RollPart, TwistPart, BondedPart, TouchedPart>;

/// The parts of a list that Keep<P>::value selects, in order.
template <template <class> class Keep, class List>
struct FilterParts;
template <template <class> class Keep>
struct FilterParts<Keep, PartList<>> {
  using type = PartList<>;
};
template <template <class> class Keep, class P, class... Rest>
struct FilterParts<Keep, PartList<P, Rest...>> {
  template <class... Q>
  static PartList<P, Q...> with_p(PartList<Q...>);
  using rest = typename FilterParts<Keep, PartList<Rest...>>::type;
  using type = std::conditional_t<Keep<P>::value, decltype(with_p(rest{})), rest>;
};

/// Calls f(P{}) for each part that the effects E use.
template <class E, class F>
MALT_SIM_INLINE void each_part_of(F&& f) {
  HistoryParts::each([&](auto part) {
    if constexpr (decltype(part)::template used_by<E>) f(part);
  });
}

/// A Holder<P> for each part P, in the order of the list, found by part:
/// how the neighbour list and the block kernel store histories one array
/// per part.
template <template <class> class Holder, class List = HistoryParts>
struct PerPart;
template <template <class> class Holder, class... P>
struct PerPart<Holder, PartList<P...>> : Holder<P>... {
  template <class Q>
  MALT_SIM_INLINE Holder<Q>& of() {
    return *this;
  }
  template <class Q>
  MALT_SIM_INLINE const Holder<Q>& of() const {
    return *this;
  }
};

/// Forgets a contact that is over (most neighbour entries are not in
/// contact: test one flag instead of rewriting the history every step).
/// Only the parts E uses are cleared: the others are never written (World
/// clears a part when its effect is switched off).
template <class E>
MALT_SIM_INLINE void forget(PairHistory& h) {
  if (h.touched) {
    each_part_of<E>([&](auto part) { decltype(part)::in(h) = {}; });
    h.touched = 0;
  }
}
/// Forgets every part.
MALT_SIM_INLINE void forget(PairHistory& h) { forget<Effects<kAllEffects>>(h); }

/// Clears the parts whose effect is not in `mask` (an effect switched off
/// forgets its history, so that switched on again it starts from nothing):
/// a wall contact's history, as NeighborList::clear_unused_parts does a pair's.
inline void clear_unused_parts(PairHistory& h, std::uint32_t mask) {
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    if (P::owner != kTheContact && !(mask & P::owner)) P::in(h) = {};
  });
}

}  // namespace malt::sim
