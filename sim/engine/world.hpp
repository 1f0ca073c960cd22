// The DEM world: grains, floor, the intruder, and one velocity-Verlet step
// (Eq. 1) with the contact kernel instantiated for the scene's effects.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "engine/contact_law.hpp"
#include "engine/domain.hpp"
#include "engine/effects.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particles.hpp"
#include "engine/pair_block.hpp"
#include "engine/partner_plan.hpp"
#include "engine/walls.hpp"
#include "geometry/intruder_surface.hpp"

namespace malt::sim {

struct WorldSettings {
  Domain domain;
  Material material;
  GrainInteraction grains;
  std::uint32_t effects{kAllEffects};
  double timestep{4e-6};         ///< Δt [s]
  double gravity{9.81};          ///< [m/s²], acting along -z
  double skin_fraction{0.08};    ///< Verlet skin as a fraction of the largest diameter [-] (docs/sim-performance.md)
  double blowup_overlap{0.25};   ///< an overlap beyond this fraction of the smaller radius is a blow-up [-]
  /// Δt must not exceed this fraction of the Rayleigh time [-]; the paper's
  /// 4e-6 s for 1.7 mm grains is 0.55 of it.
  double max_dt_rayleigh{0.6};
  /// Beds smaller than this run each step on one thread: below it the
  /// fork/join of the parallel loops costs more than it saves (measured on
  /// 2 cores: 250 grains 1.5 s on one thread, 1.9 s on two; 1,500 grains
  /// 20.3 s on one, 15.6 s on two), and two small runs sharing a machine
  /// do not thrash each other's spinning threads. The result is the same
  /// bits either way.
  std::uint32_t parallel_min_grains{1000};
  /// Every this many steps the threads' shares of the grains are moved so
  /// that they finish together (measured times; partner_plan.hpp). The
  /// shares never change the results.
  std::uint32_t balance_every_steps{200};
};

/// The intruder as the engine drives it: its apex moves at a constant velocity.
struct IntruderState {
  bool present{false};
  Vec3 apex{Vec3::Zero()};      ///< position of the tip [m]
  Vec3 velocity{Vec3::Zero()};  ///< [m/s] (negative z: downwards)
  Vec3 force{Vec3::Zero()};     ///< total force of the grains on it, last step [N]
};

/// Why a step failed: which particle, which contact, what.
struct StepError {
  bool failed{false};
  long step{0};
  std::uint32_t particle{0};  ///< stable id
  std::string partner;        ///< "particle N", "floor", "intruder"
  std::string cause;
  /// For a grain partner: its stable id (partner_is_grain).
  std::uint32_t partner_id{0};
  bool partner_is_grain{false};
  /// How the contact moved when it failed (World::failure_detail): what
  /// tells a step too large (grains meeting fast) from grains too soft
  /// (slow crushing under a steady load).
  std::string detail;
  std::string message() const;
};

class World {
 public:
  /// Checks the settings (Δt against the Rayleigh time, parameters); an empty
  /// string when they are usable, else what is wrong.
  static std::string check(const WorldSettings& s, double min_radius);

  explicit World(const WorldSettings& s);
  void set_intruder(const IntruderGeometry& g, const Vec3& apex, const Vec3& velocity);
  void remove_intruder() { intruder_.present = false; }
  /// The sand pile's cylinder and saucer (engine/walls.hpp); a lifted
  /// cylinder's bottom rises by lift_speed Δt each step. Putting in walls
  /// forgets every grain's wall contacts.
  void set_walls(const Walls& w);
  const Walls& walls() const { return walls_; }
  /// The walls as they move (checkpoints restore them; the protocol takes
  /// the cylinder out once lifted clear).
  Walls& walls_state() { return walls_; }
  /// Pins the grains of these stable ids where they are now: from here on
  /// each step puts them back there with zero velocity, spin and half-step
  /// velocities (the sand pile's glued base, protocols/repose_run.hpp; the
  /// frozen far field of a penetration, `penetration.freeze_beyond`). The
  /// other grains meet them as fixed, rough obstacles; a pair of two pinned
  /// grains is left out of the lists from their next rebuild on, as its
  /// force moves nothing (that is what freezing saves). Replaces any earlier
  /// set; an empty one pins nothing, and then no pass runs at all (the same
  /// bits as before pinning existed). Ids must be < the grain count.
  void pin(const std::vector<std::uint32_t>& ids);
  /// The pinned grains' stable ids, ascending.
  const std::vector<std::uint32_t>& pinned() const { return pinned_ids_; }
  bool is_pinned(std::uint32_t id) const { return id < pin_flag_.size() && pin_flag_[id] != 0; }
  void set_grains(const GrainInteraction& g) { s_.grains = g; }
  void set_effects(std::uint32_t mask);

  /// The particles, to change by hand: the next step then takes its
  /// half-step velocities from them again (see v_half_). Call it again
  /// after each step that follows: a reference kept across steps does not
  /// tell the world that they changed.
  Particles& particles() {
    half_ready_ = false;
    return p_;
  }
  const Particles& particles() const { return p_; }
  void add_particle(const Vec3& x, double radius);
  /// Must be called after particles were added or moved by hand.
  void rebuild();

  /// One step; false with `error` filled on NaN or overlap blow-up (the
  /// state is then that of the failed step: restore a snapshot).
  bool step(StepError& error);

  double time() const { return time_; }
  long steps() const { return steps_; }
  const IntruderState& intruder() const { return intruder_; }
  const IntruderSurface* intruder_surface() const { return surface_.get(); }
  const WorldSettings& settings() const { return s_; }
  double kinetic_energy() const;
  double potential_energy() const;  ///< gravity [J]
  /// Hertz normal elastic energy, 8/15 E* √R* δ^{5/2} per contact (floor and
  /// intruder included); tangential springs not included [J].
  double elastic_energy() const;
  const NeighborList& neighbors() const { return list_; }
  std::size_t memory_bytes() const;
  /// Threads the force loop and the rebuilds run on (one below
  /// settings().parallel_min_grains).
  int threads() const { return build_threads(); }

  /// Where the steps' time went since reset_step_times() (omp_get_wtime
  /// around the parts: a measurement, not state). Per thread of the force
  /// pass, and for the whole step on the calling thread. How long a thread
  /// waits is where the second core is lost (docs/sim-performance.md).
  struct PassTimes {
    double pairs{0};       ///< its pair loop over its chunk [s]
    double wait_pairs{0};  ///< at the barrier after the pair loops [s]
    double sums{0};        ///< the shared partners' slot sums, and the barrier after them [s]
    double grains{0};      ///< its per-grain pass (walls, kick) [s]
    double wait_end{0};    ///< from its grain pass's end to the pass's end, the join included [s]
  };
  struct StepTimes {
    double drift{0};   ///< the drift and the skin check, fork and join included [s]
    double plan{0};    ///< the pass's chunks, slots and balancing (one thread) [s]
    double forces{0};  ///< the whole force pass, fork and join included [s]
    std::vector<PassTimes> threads;  ///< of the force pass, by thread
  };
  const StepTimes& step_times() const { return times_; }
  void reset_step_times();

  // For checkpoints.
  ParticleHistories& histories() { return hist_; }
  const ParticleHistories& histories() const { return hist_; }
  /// Puts back lists saved from this world (same particles, same order).
  void restore_neighbors(std::vector<std::uint32_t> offsets, const std::vector<NeighborEntry>& entries);
  void restore_clock(double time, long steps) {
    time_ = time;
    steps_ = steps;
  }
  IntruderState& intruder_state() { return intruder_; }

 private:
  void configure_neighbors();
  int build_threads() const;  ///< threads for a list rebuild (as for the force loop)
  std::string failure_detail(const StepError& e) const;
  using ForceFn = bool (World::*)(StepError&);
  static ForceFn force_function(std::uint32_t mask);
  template <std::size_t... M>
  static ForceFn pick(std::uint32_t mask, std::index_sequence<M...>);

  WorldSettings s_;
  LawConstants law_;
  Particles p_;
  ParticleHistories hist_;
  NeighborList list_;
  IntruderState intruder_;
  std::unique_ptr<IntruderSurface> surface_;
  Walls walls_;
  // What each grain receives from the pairs in other grains' lists (force,
  // torque), added to f and t and zeroed in the force loop's last pass; and
  // the slots of the entries whose partner is fed by more than one thread
  // (partner_plan.hpp).
  std::vector<Vec3> recv_f_, recv_t_, slot_f_, slot_t_;
  // The half-step velocities v + Δt/2 F/m and ω + Δt/2 T/I (Eq. 1) that the
  // next drift and force pass use, made by the force loop's last pass while
  // it has F and T at hand: the drift then streams neither F, T nor the
  // masses. p_.v and p_.w stay the velocities at the step (what observers
  // and checkpoints see). Made again from p_ when the particles were
  // changed by hand (half_ready_ false) or re-sorted: the same expression,
  // so the same bits either way.
  std::vector<Vec3> v_half_, w_half_;
  bool half_ready_{false};
  void make_half_step_velocities();
  // Pinned grains by stable id (pin()): the flag and where each stays; the
  // grains are re-sorted at rebuilds, so a pass goes by p_.id.
  std::vector<std::uint32_t> pinned_ids_;
  std::vector<std::uint8_t> pin_flag_;
  std::vector<Vec3> pin_x_;
  void hold_pinned();  ///< puts the pinned grains back, at rest (only when some are pinned)
  PartnerPlan plan_;
  // Per thread: the block of touching pairs being collected, and the grains
  // whose pairs blew up this step (first partner of each).
  struct PairFailure {
    std::uint32_t grain, partner_id;
  };
  struct alignas(64) ThreadScratch {  // own cache lines: no false sharing between threads
    PairBlock block;
    std::vector<PairFailure> failures;
    /// The intruder's force from each grain of the chunk touching it, in
    /// grain order: joined in chunk order they are in particle order.
    std::vector<Vec3> intruder_forces;
    double busy{0};  ///< seconds in the pair and grain passes since the last balancing
    double grains_done{0};  ///< omp_get_wtime() at the end of its grain pass (StepTimes)
  };
  std::vector<ThreadScratch> scratch_;
  /// The step's forces and its second half kick (force_loop.hpp), and its
  /// passes in the order they run. The three loops over a chunk are
  /// functions of their own on purpose: inlined into one function, GCC kept
  /// the pair loop's invariants (the grain's position and velocities, the
  /// box) on the stack and the pass took ~5 % longer (measured with
  /// bench_sim); the small helpers are inline.
  template <std::uint32_t Mask>
  bool forces_and_kick(StepError& error);
  int plan_threads();  ///< (one thread) the chunks, slots and balancing; the thread count
  template <class E>
  [[gnu::noinline]] void pairs_in_blocks(std::uint32_t first, std::uint32_t last, const LawConstants& law,
                                         const GrainInteraction& grains, std::uint32_t next_slot,
                                         ThreadScratch& mine);
  template <class E>
  MALT_SIM_INLINE void flush_block(const LawConstants& law, const GrainInteraction& grains, double dt, double blowup,
                                   ThreadScratch& mine);
  MALT_SIM_INLINE void give(std::uint32_t j, std::uint32_t slot, const Vec3& f, const Vec3& t);
  MALT_SIM_INLINE void note_pair_blowup(ThreadScratch& mine, std::uint32_t i, std::uint32_t partner);
  MALT_SIM_INLINE void sum_shared_slots();
  /// Grain i against the cylinder and the saucer (walls present only).
  template <class E>
  [[gnu::noinline]] void walls_on_grain(std::uint32_t i, const LawConstants& law, const GrainInteraction& grains,
                                        double dt, double blowup, Vec3& f, Vec3& t, const char*& bad,
                                        const char*& partner);
  template <std::uint32_t Mask>
  [[gnu::noinline]] void grain_pass(std::uint32_t first, std::uint32_t last, const LawConstants& law,
                                    const GrainInteraction& grains, bool with_intruder, ThreadScratch& mine,
                                    bool& failed, StepError& error);
  MALT_SIM_INLINE void kick(std::uint32_t i, const Vec3& vi, const Vec3& wi, const Vec3& f, const Vec3& t,
                            double half_dt);
  MALT_SIM_INLINE void record_failure(std::uint32_t i, const char* cause, const char* partner, std::uint32_t partner_id,
                                      bool& failed, StepError& error);
  Vec3 intruder_force_sum(int threads) const;
  std::uint32_t steps_since_balance_{0};
  ForceFn forces_{nullptr};
  double time_{0};
  StepTimes times_;
  long steps_{0};
};

}  // namespace malt::sim
