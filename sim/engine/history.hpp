// What a contact remembers between steps, declared part by part together with
// the effect that owns each part (HistoryParts below). Everything that holds,
// copies, clears or saves histories is derived from that list: the neighbour
// list's arrays (one per part) and the carry-over at a rebuild
// (neighbor_list.*), clearing the parts of an effect switched off, forgetting
// an ended contact (forget<E>), the block kernel's lanes (pair_block.hpp), the
// contacts with the walls (floor, intruder: one PairHistory per grain and
// wall, engine/world.hpp) and the checkpoint layout (io/checkpoint.cpp). A new effect with a history adds
// a member to PairHistory and its part to HistoryParts, nothing else.
#pragma once
#include <cstdint>
#include <type_traits>

#include "engine/effects.hpp"
#include "engine/lane_math.hpp"

namespace malt::sim {

/// One contact's history (a pair's, or a grain's against the floor or the
/// intruder). Value-initialised: a contact that never touched.
struct PairHistory {
  V3<double> shear{};  ///< tangential spring ξ [m]
  V3<double> roll{};   ///< rolling rotation δθ_r [rad]
  double twist{0};     ///< twisting rotation δθ_s [rad]
  // Flags are 16-bit on purpose: a store through a byte type may alias any
  // object, which would make the compiler reload every array pointer of the
  // force loop after each one.
  std::uint16_t bonded{0};   ///< Eq. 3: was in contact, the tail applies (0/1)
  std::uint16_t touched{0};  ///< holds state (cheap test before clearing it) (0/1)
};

/// The owner of a part that belongs to the contact itself, not to an effect.
constexpr std::uint32_t kTheContact = 0;

/// One part of PairHistory: its member and the effect that owns it. Its
/// Value is a 3-vector, a number or a 0/1 flag (std::uint16_t).
template <auto Member, std::uint32_t Owner>
struct HistoryPart {
  using Value = std::remove_reference_t<decltype(PairHistory{}.*Member)>;
  static_assert(std::is_same_v<Value, V3<double>> || std::is_same_v<Value, double> ||
                    std::is_same_v<Value, std::uint16_t>,
                "a history part is a 3-vector, a number or a flag");
  static constexpr auto member = Member;
  static constexpr std::uint32_t owner = Owner;
  static constexpr bool is_flag = std::is_same_v<Value, std::uint16_t>;
  /// Whether the effects E read and write this part (never the contact's own).
  template <class E>
  static constexpr bool used_by = (Owner & E::mask) != 0;
};

struct ShearPart : HistoryPart<&PairHistory::shear, kTangential> {
  static constexpr const char* name = "shear";
};
struct RollPart : HistoryPart<&PairHistory::roll, kRolling> {
  static constexpr const char* name = "roll";
};
struct TwistPart : HistoryPart<&PairHistory::twist, kTwisting> {
  static constexpr const char* name = "twist";
};
struct BondedPart : HistoryPart<&PairHistory::bonded, kCohesion> {
  static constexpr const char* name = "bonded";
};
/// Kept by the neighbour list (and the wall contacts) for every contact.
struct TouchedPart : HistoryPart<&PairHistory::touched, kTheContact> {
  static constexpr const char* name = "touched";
};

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
    each_part_of<E>([&](auto part) { h.*decltype(part)::member = {}; });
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
    if (P::owner != kTheContact && !(mask & P::owner)) h.*P::member = {};
  });
}

}  // namespace malt::sim
