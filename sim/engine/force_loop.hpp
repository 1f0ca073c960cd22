// The force loop of one effect combination (included by world.cpp only).
//
// Each pair is evaluated once (half lists), by the thread that owns the
// list's grain; the partner's share is added to it directly when only one
// thread feeds that partner, else kept in a slot and summed after the pass
// in entry order (engine/partner_plan.hpp). No atomics, and the same numbers
// for any number of threads. The passes, in order:
//   plan_threads        the threads' chunks and slots (one thread)
//   pairs_in_blocks     grain pairs: the entries that touch are collected
//                       into blocks, each evaluated without branches
//                       (engine/pair_block.hpp) by flush_block; with
//                       cohesion, the tail pairs of Eq. 3 take their places
//                       in the block, evaluated one by one (grain_contact)
//   sum_shared_slots    the shared partners' slots, in entry order
//   grain_pass          per grain: floor and intruder contacts, the blow-up
//                       and NaN checks, what its partners gave it, the step's
//                       second half kick (Eq. 1) and the next step's first
//                       (World::v_half_), so that the grains are streamed
//                       once instead of three times
//   intruder_force_sum  the intruder's force, in particle order
// Either pair pass gives grain i m g plus its pairs in entry order.
#pragma once
#include <omp.h>

#include <cmath>
#include <cstdint>

#include "engine/pair_block.hpp"
#include "engine/world.hpp"

namespace malt::sim {

template <std::uint32_t Mask>
bool World::forces_and_kick(StepError& error) {
  using E = Effects<Mask>;
  const std::size_t n = p_.size();
  const bool with_intruder = intruder_.present && surface_;
  bool failed = false;
  if (recv_f_.size() != n) {  // what each grain receives from other grains' lists (zeroed again by grain_pass)
    recv_f_.assign(n, Vec3::Zero());
    recv_t_.assign(n, Vec3::Zero());
  }
  int pass_threads = 1;
  const double pass_started = omp_get_wtime();
#pragma omp parallel if (n >= s_.parallel_min_grains)
  {
#pragma omp single
    {
      const double planning = omp_get_wtime();
      pass_threads = plan_threads();
      times_.plan += omp_get_wtime() - planning;
    }
    // (implicit barrier: every thread sees the plan)
    const int thread = omp_get_thread_num();
    // Private copies of the law and the grains' parameters: the loops store
    // doubles, which the compiler must otherwise assume may change a law
    // constant, and reload it for every entry (each pass copies the rest of
    // what it reads into its own locals: a struct of them was slower).
    const LawConstants law = law_;
    const GrainInteraction grains = s_.grains;
    const std::uint32_t first = plan_.chunk_begin(thread), last = plan_.chunk_end(thread);
    ThreadScratch& mine = scratch_[thread];
    mine.failures.clear();
    mine.intruder_forces.clear();
    const double started = omp_get_wtime();
    pairs_in_blocks<E>(first, last, law, grains, plan_.slot_begin(thread), mine);
    const double paired = omp_get_wtime();
    mine.busy += paired - started;
#pragma omp barrier
    const double met = omp_get_wtime();
    sum_shared_slots();
    const double resumed = omp_get_wtime();
    grain_pass<Mask>(first, last, law, grains, with_intruder, mine, failed, error);
    mine.grains_done = omp_get_wtime();
    mine.busy += mine.grains_done - resumed;
    // times_.threads is sized by plan_threads (the single above).
    PassTimes& t = times_.threads[thread];
    t.pairs += paired - started;
    t.wait_pairs += met - paired;
    t.sums += resumed - met;
    t.grains += mine.grains_done - resumed;
  }  // omp parallel
  const double pass_done = omp_get_wtime();
  times_.forces += pass_done - pass_started;
  for (int t = 0; t < pass_threads; ++t) times_.threads[t].wait_end += pass_done - scratch_[t].grains_done;
  if (with_intruder) intruder_.force = intruder_force_sum(pass_threads);
  return !failed;
}

/// Partner j's share of a pair: directly when this thread alone feeds j,
/// else into its slot.
MALT_SIM_INLINE void World::give(std::uint32_t j, std::uint32_t slot, const Vec3& f, const Vec3& t) {
  if (slot != kNoSlot) {
    slot_f_[slot] = f;
    slot_t_[slot] = t;
  } else {
    recv_f_[j] -= f;
    recv_t_[j] += t;
  }
}

/// A blow-up of pair (i, partner): the first one of each grain is kept.
MALT_SIM_INLINE void World::note_pair_blowup(ThreadScratch& mine, std::uint32_t i, std::uint32_t partner) {
  if (mine.failures.empty() || mine.failures.back().grain != i) mine.failures.push_back({i, p_.id[partner]});
}

/// Evaluates the block collected so far and hands each pair's share to its
/// two grains, in the order the pairs were added; empties the block.
template <class E>
MALT_SIM_INLINE void World::flush_block(const LawConstants& law, const GrainInteraction& grains, double dt,
                                        double blowup, ThreadScratch& mine) {
  PairBlock& block = mine.block;
  evaluate_block<E>(block, law, grains, dt);
  for (std::uint32_t q = 0; q < block.count; ++q) {
    const std::uint32_t i = block.i[q], j = block.j[q];
    if constexpr (kBlockHasTails<E>) {
      if (block.tail.get(q)) {  // evaluated when added; a force along n only
        const Vec3 f = vec3(block.tail_force.get(q));
        p_.f[i] += f;
        give(j, block.slot[q], f, Vec3::Zero());
        continue;
      }
    }
    block.store_history<E>(q, list_, block.k[q]);
    const Vec3 f = vec3(block.force.get(q));
    p_.f[i] += f;
    p_.t[i] += vec3(block.torque.get(q));
    give(j, block.slot[q], f, vec3(block.torque_partner.get(q)));
    // not std::fmin: a libm call
    const double r_min = block.ri.v[q] < block.rj.v[q] ? double{block.ri.v[q]} : double{block.rj.v[q]};
    if (double{block.overlap.v[q]} > blowup * r_min) note_pair_blowup(mine, i, j);
  }
  block.count = 0;
}

template <class E>
void World::pairs_in_blocks(std::uint32_t first, std::uint32_t last, const LawConstants& law,
                            const GrainInteraction& grains, std::uint32_t next_slot, ThreadScratch& mine) {
  // Private copies (the loop stores doubles: see forces_and_kick).
  const Domain domain = s_.domain;
  const Vec3 gravity(0, 0, -s_.gravity);
  const double dt = s_.timestep, blowup = s_.blowup_overlap;
  const bool any_shared = plan_.shared_count() > 0;  // none with one thread: skip the per-entry lookup
  PairBlock& block = mine.block;
  block.count = 0;
  for (std::uint32_t i = first; i < last; ++i) {
    p_.f[i] = p_.m[i] * gravity;
    p_.t[i].setZero();
    const Vec3 xi = p_.x[i], vi = v_half_[i], wi = w_half_[i];
    const double ri = p_.r[i], mi = p_.m[i];
    for (std::uint32_t e = list_.begin(i); e < list_.end(i); ++e) {
      const std::uint32_t j = list_.partner(e);
      const std::uint32_t slot = any_shared && plan_.shared(j) ? next_slot++ : kNoSlot;
      const Vec3 d = domain.image(xi - p_.x[j]);
      const double dist2 = d.squaredNorm();
      std::uint16_t& touched = list_.touched(e);
      if (!interacts<E>(grains, dist2, ri + p_.r[j])) {
        if (touched) list_.forget<E>(e);
        if (slot != kNoSlot) give(j, slot, Vec3::Zero(), Vec3::Zero());
        continue;
      }
      touched = 1;
      const std::uint32_t q = block.add(e, i, j, slot, d, dist2, vi, v_half_[j], wi, w_half_[j], ri, p_.r[j], mi,
                                        p_.m[j]);
      if constexpr (kBlockHasTails<E>) {
        // δ as grain_geometry() makes it, so that the two paths split the
        // pairs exactly where contact_law() does.
        if ((ri + p_.r[j]) - std::sqrt(dist2) <= 0.0) {
          PairHistory h = list_.load<E>(e);
          const ContactResult c = grain_contact_in_range<E>(law, grains, d, dist2, ri, p_.r[j], mi, p_.m[j], vi,
                                                            v_half_[j], wi, w_half_[j], dt, h);
          list_.store<E>(e, h);
          block.set_tail(q, c.force);
          block.clear_history<E>(q);  // defined lanes for the law that runs on them unused
          if (block.full()) flush_block<E>(law, grains, dt, blowup, mine);
          continue;
        }
        list_.part<BondedPart>(e) = 1;  // a touching pair bonds (Eq. 3)
      }
      block.load_history<E>(q, list_, e);
      if (block.full()) flush_block<E>(law, grains, dt, blowup, mine);
    }
  }
  flush_block<E>(law, grains, dt, blowup, mine);
}

/// The shared partners sum their slots in entry order (the serial order).
/// Called by every thread of the pass (a worksharing loop).
MALT_SIM_INLINE void World::sum_shared_slots() {
#pragma omp for schedule(static)
  for (std::size_t s = 0; s < plan_.shared_count(); ++s) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::uint32_t q = plan_.slots_begin(s); q < plan_.slots_end(s); ++q) {
      f -= slot_f_[plan_.slot(q)];
      t += slot_t_[plan_.slot(q)];
    }
    recv_f_[plan_.shared_grain(s)] = f;
    recv_t_[plan_.shared_grain(s)] = t;
  }  // implicit barrier: every grain's receipts are complete
}

template <std::uint32_t Mask>
void World::grain_pass(std::uint32_t first, std::uint32_t last, const LawConstants& law,
                       const GrainInteraction& grains, bool with_intruder, ThreadScratch& mine, bool& failed,
                       StepError& error) {
  using E = Effects<Mask>;
  // Private copies (the loop stores doubles: see forces_and_kick).
  const Domain domain = s_.domain;
  const double dt = s_.timestep, half_dt = 0.5 * s_.timestep, blowup = s_.blowup_overlap;
  const Vec3 apex = intruder_.apex, v_intruder = intruder_.velocity;
  const Vec3 box = with_intruder ? surface_->half_extent() : Vec3(Vec3::Zero());
  const bool with_walls = walls_.any();
  std::size_t next_failure = 0;
  const std::size_t failures = mine.failures.size();
  for (std::uint32_t i = first; i < last; ++i) {
    Vec3 f = p_.f[i], t = p_.t[i];
    const Vec3 xi = p_.x[i], vi = v_half_[i], wi = w_half_[i];
    const double ri = p_.r[i], mi = p_.m[i];
    // The first failure of this grain (the message is built only on failure):
    const char* bad = nullptr;      // its cause
    const char* partner = nullptr;  // "floor", "intruder", ...; nullptr: the grain partner_id
    std::uint32_t partner_id = 0;   // stable id
    if (next_failure < failures && mine.failures[next_failure].grain == i) {
      bad = "overlap blow-up (overlap beyond the limit of the smaller radius: time step too large or grains too soft)";
      partner_id = mine.failures[next_failure++].partner_id;
    }
    // Floor at z = 0 (friction μ_gg, also Eq. 2's twisting limit); most grains are far above it.
    if (xi.z() >= ri) {
      forget(hist_.floor[i]);
    } else {
      const ContactResult c = wall_contact<E>(law, grains, Vec3::UnitZ(), xi.z(), ri, mi, vi, wi, Vec3::Zero(),
                                              grains.friction, dt, hist_.floor[i]);
      f += c.force;
      t += c.torque;
      if (c.active && c.overlap > blowup * ri && bad == nullptr) {
        bad = "overlap blow-up against the floor";
        partner = "floor";
      }
    }
    if (with_intruder) {
      const Vec3 rel = domain.image(xi - apex);
      // One branch for the four compares (&, not &&): each alone is unpredictable.
      if ((std::fabs(rel.x()) < box.x() + ri) & (std::fabs(rel.y()) < box.y() + ri) & (rel.z() > -ri) &
          (rel.z() < box.z() + ri)) {
        const SurfaceQuery q = surface_->query(rel);
        // Intruder contacts: μ_og (wall_contact: Eq. 2's moments too, no cohesion).
        const ContactResult c =
            wall_contact<E>(law, grains, q.normal, q.gap, ri, mi, vi, wi, v_intruder, grains.intruder_friction, dt,
                            hist_.intruder[i]);
        f += c.force;
        t += c.torque;
        if (c.active) mine.intruder_forces.push_back(-c.force);
        if (c.active && c.overlap > blowup * ri && bad == nullptr) {
          bad = "overlap blow-up against the intruder";
          partner = "intruder";
        }
      } else {
        forget(hist_.intruder[i]);
      }
    }
    if (with_walls) walls_on_grain<E>(i, law, grains, dt, blowup, f, t, bad, partner);
    const bool finite = std::isfinite(f.x()) & std::isfinite(f.y()) & std::isfinite(f.z()) &
                        std::isfinite(t.squaredNorm()) & std::isfinite(xi.squaredNorm());  // one branch
    if (!finite && bad == nullptr) {
      bad = "non-finite force, torque or position (NaN or Inf)";
      partner = "its contacts";
    }
    // Own pairs, floor, intruder, then what the partners' lists gave; then
    // the step's second half kick (Eq. 1), here while the grain is in cache.
    f += recv_f_[i];
    t += recv_t_[i];
    recv_f_[i].setZero();
    recv_t_[i].setZero();
    p_.f[i] = f;
    p_.t[i] = t;
    kick(i, vi, wi, f, t, half_dt);
    if (bad != nullptr) record_failure(i, bad, partner, partner_id, failed, error);
  }
}

/// The cylinder (moving up at its lift speed) and the saucer: the same
/// wall_contact() as the floor and the intruder, each with its friction.
template <class E>
void World::walls_on_grain(std::uint32_t i, const LawConstants& law, const GrainInteraction& grains, double dt,
                           double blowup, Vec3& f, Vec3& t, const char*& bad, const char*& partner) {
  const Vec3 xi = p_.x[i], vi = v_half_[i], wi = w_half_[i];
  const double ri = p_.r[i], mi = p_.m[i];
  auto touch = [&](bool present, const SurfaceQuery& q, const Vec3& v_wall, double friction, PairHistory& h,
                   const char* name) {
    if (!present || q.gap >= ri) {
      forget(h);
      return;
    }
    const ContactResult c =
        wall_contact<E>(law, grains, q.normal, q.gap, ri, mi, vi, wi, v_wall, friction, dt, h);
    f += c.force;
    t += c.torque;
    if (c.active && c.overlap > blowup * ri && bad == nullptr) {
      bad = "overlap blow-up against a wall of the sand pile";
      partner = name;
    }
  };
  const CylinderWall& cyl = walls_.cylinder;
  const SaucerWall& sau = walls_.saucer;
  const Vec3 cyl_axis(cyl.axis_x, cyl.axis_y, 0.0), sau_axis(sau.axis_x, sau.axis_y, 0.0);
  const SurfaceQuery qc = cyl.present ? cylinder_query(cyl, s_.domain.image(xi - cyl_axis)) : SurfaceQuery{};
  touch(cyl.present, qc, Vec3(0, 0, cyl.lift_speed), walls_.friction, hist_.cylinder[i], "cylinder");
  const SurfaceQuery qs = sau.present ? saucer_query(sau, s_.domain.image(xi - sau_axis)) : SurfaceQuery{};
  touch(sau.present, qs, Vec3::Zero(), walls_.saucer_friction, hist_.saucer[i], "saucer");
}

/// The step's velocities from the half-step ones vi, wi, and the next
/// step's half-step ones (the same expression as make_half_step_velocities()).
MALT_SIM_INLINE void World::kick(std::uint32_t i, const Vec3& vi, const Vec3& wi, const Vec3& f, const Vec3& t,
                                 double half_dt) {
  const Vec3 v_step = vi + half_dt * p_.inv_m[i] * f, w_step = wi + half_dt * p_.inv_i[i] * t;
  p_.v[i] = v_step;
  p_.w[i] = w_step;
  v_half_[i] = v_step + half_dt * p_.inv_m[i] * f;
  w_half_[i] = w_step + half_dt * p_.inv_i[i] * t;
}

/// Keeps the failure of the grain with the smallest stable id, whichever
/// thread finds it.
MALT_SIM_INLINE void World::record_failure(std::uint32_t i, const char* cause, const char* partner,
                                           std::uint32_t partner_id, bool& failed, StepError& error) {
#pragma omp critical(malt_sim_step_error)
  if (!failed || p_.id[i] < error.particle) {
    failed = true;
    error.failed = true;
    error.step = steps_;
    error.particle = p_.id[i];
    error.partner = partner != nullptr ? partner : "particle " + std::to_string(partner_id);
    error.partner_id = partner_id;
    error.partner_is_grain = partner == nullptr;
    error.cause = cause;
  }
}

/// In particle order whatever the thread count: each thread kept the forces
/// of its chunk's grains in grain order. (Per thread rather than per grain:
/// a per-grain array written by every thread and read here moved a cache
/// line between the cores for every 3 grains.)
inline Vec3 World::intruder_force_sum(int threads) const {
  Vec3 total = Vec3::Zero();
  for (int t = 0; t < threads; ++t)
    for (const Vec3& f : scratch_[t].intruder_forces) total += f;
  return total;
}

}  // namespace malt::sim
