// The force loop of one effect combination (included by world.cpp only).
//
// Each pair is evaluated once (half lists), by the thread that owns the
// list's grain; the partner's share is added to it directly when only one
// thread feeds that partner, else kept in a slot and summed after the pass
// in entry order (engine/partner_plan.hpp). No atomics, and the same numbers
// for any number of threads.
//
// (1) Per thread, the grain pairs. Without cohesion, the entries that touch
// are collected into blocks and each block is evaluated without branches
// (engine/pair_block.hpp); with cohesion (tails, bonds) each entry goes
// through grain_contact(). Either way grain i's force is m g plus its pairs
// in entry order. (2) After all threads: the shared partners' slots.
// (3) Per thread, each grain's floor and intruder contacts, the blow-up and
// NaN checks, what its partners gave it, the step's second half kick (Eq. 1)
// and the next step's first (World::v_half_), done here so that the grains
// are streamed once instead of three times.
// The intruder's force is summed in particle order.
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
  const double dt = s_.timestep, half_dt = 0.5 * dt;
  const Vec3 gravity(0, 0, -s_.gravity);
  const bool with_intruder = intruder_.present && surface_;
  const Vec3 apex = intruder_.apex, v_intruder = intruder_.velocity;
  Vec3 box = Vec3::Zero();
  if (with_intruder) box = surface_->half_extent();
  const double blowup = s_.blowup_overlap;
  bool failed = false;
  if (recv_f_.size() != n) {  // what each grain receives from other grains' lists (zeroed again by pass 3)
    recv_f_.assign(n, Vec3::Zero());
    recv_t_.assign(n, Vec3::Zero());
  }
  int pass_threads = 1;
#pragma omp parallel if (n >= s_.parallel_min_grains)
  {
#pragma omp single
  {
    const int threads = omp_get_num_threads();
    pass_threads = threads;
    if (scratch_.size() < static_cast<std::size_t>(threads)) scratch_.resize(threads);
    if (plan_.prepare(list_, n, threads) || threads == 1) {
      steps_since_balance_ = 0;
      for (ThreadScratch& ts : scratch_) ts.busy = 0;
    } else if (++steps_since_balance_ >= s_.balance_every_steps) {
      std::vector<double> busy(threads);
      for (int t = 0; t < threads; ++t) busy[t] = scratch_[t].busy;
      plan_.rebalance(list_, n, busy);
      steps_since_balance_ = 0;
      for (ThreadScratch& ts : scratch_) ts.busy = 0;
    }
    if (slot_f_.size() != plan_.slot_count()) {  // exact sizes: no doubling slack
      slot_f_.assign(plan_.slot_count(), Vec3::Zero());
      slot_t_.assign(plan_.slot_count(), Vec3::Zero());
      slot_f_.shrink_to_fit();
      slot_t_.shrink_to_fit();
    }
  }  // implicit barrier: every thread sees the plan
  const int thread = omp_get_thread_num();
  // Private copies: the loops store doubles, which the compiler must
  // otherwise assume may change the box size or a law constant, and reload
  // them for every entry.
  const LawConstants law = law_;
  const Domain domain = s_.domain;
  const GrainInteraction grains = s_.grains;
  const double started = omp_get_wtime();
  ThreadScratch& mine = scratch_[thread];
  mine.failures.clear();
  mine.intruder_forces.clear();
  const std::uint32_t first = plan_.chunk_begin(thread), last = plan_.chunk_end(thread);
  // A blow-up of pair (i, partner): the first one of each grain is kept.
  auto pair_blew_up = [&](std::uint32_t i, std::uint32_t partner) {
    if (mine.failures.empty() || mine.failures.back().grain != i) mine.failures.push_back({i, p_.id[partner]});
  };
  // Partner j's share: directly when this thread alone feeds j, else into its slot.
  auto give = [&](std::uint32_t j, std::uint32_t slot, const Vec3& f, const Vec3& t) {
    if (slot != kNoSlot) {
      slot_f_[slot] = f;
      slot_t_[slot] = t;
    } else {
      recv_f_[j] -= f;
      recv_t_[j] += t;
    }
  };
  std::uint32_t next_slot = plan_.slot_begin(thread);
  const bool any_shared = plan_.shared_count() > 0;  // none with one thread: skip the per-entry lookup

  // (1) Grain pairs.
  if constexpr (!E::cohesion) {
    PairBlock& block = mine.block;
    block.count = 0;
    auto flush = [&] {
      evaluate_block<E>(block, law, grains, dt);
      for (std::uint32_t q = 0; q < block.count; ++q) {
        const std::uint32_t i = block.i[q], j = block.j[q];
        block.store_history<E>(q, list_.history(block.k[q]));
        const Vec3 f(block.fx[q], block.fy[q], block.fz[q]);
        p_.f[i] += f;
        p_.t[i] += Vec3(block.tx[q], block.ty[q], block.tz[q]);
        give(j, block.slot[q], f, Vec3(block.px[q], block.py[q], block.pz[q]));
        const double r_min = block.ri[q] < block.rj[q] ? block.ri[q] : block.rj[q];  // not std::fmin: a libm call
        if (block.overlap[q] > blowup * r_min) pair_blew_up(i, j);
      }
      block.count = 0;
    };
    for (std::uint32_t i = first; i < last; ++i) {
      p_.f[i] = p_.m[i] * gravity;
      p_.t[i].setZero();
      const Vec3 xi = p_.x[i], vi = v_half_[i], wi = w_half_[i];
      const double ri = p_.r[i], mi = p_.m[i];
      for (std::uint32_t k = list_.begin(i); k < list_.end(i); ++k) {
        const std::uint32_t j = list_.partner(k);
        const std::uint32_t slot = any_shared && plan_.shared(j) ? next_slot++ : kNoSlot;
        const Vec3 d = domain.image(xi - p_.x[j]);
        const double dist2 = d.squaredNorm();
        std::uint16_t& touched = list_.touched(k);
        if (!interacts<E>(grains, dist2, ri + p_.r[j])) {
          if (touched) forget<E>(list_.history(k));
          if (slot != kNoSlot) give(j, slot, Vec3::Zero(), Vec3::Zero());
          continue;
        }
        touched = 1;
        block.add<E>(k, i, j, slot, d, dist2, vi, v_half_[j], wi, w_half_[j], ri, p_.r[j], mi, p_.m[j], list_.history(k));
        if (block.full()) flush();
      }
    }
    flush();
  } else {
    for (std::uint32_t i = first; i < last; ++i) {
      Vec3 f = p_.m[i] * gravity;
      Vec3 t = Vec3::Zero();
      const Vec3 xi = p_.x[i], vi = v_half_[i], wi = w_half_[i];
      const double ri = p_.r[i], mi = p_.m[i];
      for (std::uint32_t k = list_.begin(i); k < list_.end(i); ++k) {
        const std::uint32_t j = list_.partner(k);
        const std::uint32_t slot = any_shared && plan_.shared(j) ? next_slot++ : kNoSlot;
        const ContactResult c = grain_contact<E>(law, grains, domain.image(xi - p_.x[j]), ri, p_.r[j], mi,
                                                 p_.m[j], vi, v_half_[j], wi, w_half_[j], dt, list_.history(k));
        if (slot != kNoSlot || c.active) give(j, slot, c.force, c.torque_partner);
        if (!c.active) continue;
        f += c.force;
        t += c.torque;
        if (c.overlap > blowup * (ri < p_.r[j] ? ri : p_.r[j])) pair_blew_up(i, j);
      }
      p_.f[i] = f;
      p_.t[i] = t;
    }
  }

  mine.busy += omp_get_wtime() - started;
  // (2) The shared partners sum their slots in entry order (the serial order).
#pragma omp barrier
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
  const double resumed = omp_get_wtime();

  // (3) Floor, intruder, checks, receipts, half kick.
  std::size_t next_failure = 0;
  const std::size_t failures = mine.failures.size();
  for (std::uint32_t i = first; i < last; ++i) {
    Vec3 f = p_.f[i], t = p_.t[i];
    const Vec3 xi = p_.x[i], vi = v_half_[i], wi = w_half_[i];
    const double ri = p_.r[i], mi = p_.m[i];
    const char* bad = nullptr;      // the first failure of this grain
    const char* partner = nullptr;  // "floor", "intruder", ...; nullptr: the grain partner_id
    std::uint32_t partner_id = 0;   // stable id (the message is built only on failure)
    if (next_failure < failures && mine.failures[next_failure].grain == i) {
      bad = "overlap blow-up (overlap beyond the limit of the smaller radius: time step too large or grains too soft)";
      partner_id = mine.failures[next_failure++].partner_id;
    }
    // Floor at z = 0 (friction μ_gg); most grains are far above it.
    if (xi.z() >= ri) {
      forget(hist_.floor[i]);
    } else {
      const ContactResult c = wall_contact<E>(law, Vec3::UnitZ(), xi.z(), ri, mi, vi, wi, Vec3::Zero(),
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
        // Intruder contacts: Hertz-Mindlin with μ_og, no rolling, twisting or cohesion.
        const ContactResult c = wall_contact<Effects<Mask & (kDamping | kTangential)>>(
            law, q.normal, q.gap, ri, mi, vi, wi, v_intruder, grains.intruder_friction, dt, hist_.intruder[i]);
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
    // The step's velocities, and the next step's half-step ones (the same
    // expression as make_half_step_velocities()).
    const Vec3 v_step = vi + half_dt * p_.inv_m[i] * f, w_step = wi + half_dt * p_.inv_i[i] * t;
    p_.v[i] = v_step;
    p_.w[i] = w_step;
    v_half_[i] = v_step + half_dt * p_.inv_m[i] * f;
    w_half_[i] = w_step + half_dt * p_.inv_i[i] * t;
    if (bad != nullptr) {
#pragma omp critical(malt_sim_step_error)
      if (!failed || p_.id[i] < error.particle) {
        failed = true;
        error.failed = true;
        error.step = steps_;
        error.particle = p_.id[i];
        error.partner = partner != nullptr ? partner : "particle " + std::to_string(partner_id);
        error.cause = bad;
      }
    }
  }
  mine.busy += omp_get_wtime() - resumed;
  }  // omp parallel
  if (with_intruder) {
    // In particle order whatever the thread count (the grains not touching
    // it gave +0, which changes no sum that starts at +0). Kept per thread
    // instead of per grain: a per-grain array written by every thread and
    // read here moved a cache line between the cores for every 3 grains.
    Vec3 total = Vec3::Zero();
    for (int t = 0; t < pass_threads; ++t)
      for (const Vec3& f : scratch_[t].intruder_forces) total += f;
    intruder_.force = total;
  }
  return !failed;
}

}  // namespace malt::sim
