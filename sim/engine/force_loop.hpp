// The force loop of one effect combination (included by world.cpp only).
// Each pair is evaluated once (half lists), by the thread that owns the
// list's grain; the partner's share is added to it directly when only one
// thread feeds that partner, else kept in a slot and summed after the pass
// in entry order (engine/partner_plan.hpp). No atomics, and the same numbers
// for any number of threads. The intruder's force is summed in particle
// order.
#pragma once
#include <omp.h>

#include <cmath>

#include "engine/world.hpp"

namespace malt::sim {

template <std::uint32_t Mask>
bool World::compute_forces(StepError& error) {
  using E = Effects<Mask>;
  const std::size_t n = p_.size();
  const double dt = s_.timestep;
  const Vec3 gravity(0, 0, -s_.gravity);
  const bool with_intruder = intruder_.present && surface_;
  const Vec3 apex = intruder_.apex, v_intruder = intruder_.velocity;
  Vec3 box = Vec3::Zero();
  if (with_intruder) box = surface_->half_extent();
  const double blowup = s_.blowup_overlap;
  bool failed = false;
  if (recv_f_.size() != n) {  // what each grain receives from other grains' lists (zeroed by step())
    recv_f_.assign(n, Vec3::Zero());
    recv_t_.assign(n, Vec3::Zero());
  }
#pragma omp parallel if (n >= s_.parallel_min_grains)
  {
#pragma omp single
  {
    plan_.prepare(list_, n, omp_get_num_threads());
    if (slot_f_.size() != plan_.slot_count()) {  // exact sizes: no doubling slack
      slot_f_.assign(plan_.slot_count(), Vec3::Zero());
      slot_t_.assign(plan_.slot_count(), Vec3::Zero());
      slot_f_.shrink_to_fit();
      slot_t_.shrink_to_fit();
    }
  }  // implicit barrier: every thread sees the plan
  const int thread = omp_get_thread_num();
  std::uint32_t slot = plan_.slot_begin(thread);
  for (std::size_t i = plan_.chunk_begin(thread); i < plan_.chunk_end(thread); ++i) {
    Vec3 f = p_.m[i] * gravity;
    Vec3 t = Vec3::Zero();
    const Vec3 xi = p_.x[i], vi = p_.v[i], wi = p_.w[i];
    const double ri = p_.r[i], mi = p_.m[i];
    const char* bad = nullptr;         // set on the first failure of this grain
    const char* partner = nullptr;     // "floor", "intruder", ...; nullptr: the grain partner_id
    std::uint32_t partner_id = 0;      // stable id (the message is built only on failure)
    for (std::uint32_t k = list_.begin(i); k < list_.end(i); ++k) {
      const std::uint32_t j = list_.partner(k);
      const ContactResult c = grain_contact<E>(law_, s_.grains, s_.domain.image(xi - p_.x[j]), ri, p_.r[j], mi,
                                               p_.m[j], vi, p_.v[j], wi, p_.w[j], dt, list_.history(k));
      if (plan_.shared(j)) {  // summed in entry order after the pass
        slot_f_[slot] = c.force;
        slot_t_[slot] = c.torque_partner;
        ++slot;
      } else if (c.active) {  // this thread alone feeds j, in entry order
        recv_f_[j] -= c.force;
        recv_t_[j] += c.torque_partner;
      }
      if (!c.active) continue;
      f += c.force;
      t += c.torque;
      if (c.overlap > blowup * (ri < p_.r[j] ? ri : p_.r[j]) && bad == nullptr) {  // not std::fmin: a libm call
        bad = "overlap blow-up (overlap beyond the limit of the smaller radius: time step too large or grains too soft)";
        partner_id = p_.id[j];
      }
    }
    // Floor at z = 0 (friction μ_gg).
    {
      const ContactResult c = wall_contact<E>(law_, Vec3::UnitZ(), xi.z(), ri, mi, vi, wi, Vec3::Zero(),
                                              s_.grains.friction, dt, hist_.floor[i]);
      f += c.force;
      t += c.torque;
      if (c.active && c.overlap > blowup * ri && bad == nullptr) {
        bad = "overlap blow-up against the floor";
        partner = "floor";
      }
    }
    Vec3 fi = Vec3::Zero();
    if (with_intruder) {
      const Vec3 rel = s_.domain.image(xi - apex);
      if (std::fabs(rel.x()) < box.x() + ri && std::fabs(rel.y()) < box.y() + ri && rel.z() > -ri &&
          rel.z() < box.z() + ri) {
        const SurfaceQuery q = surface_->query(rel);
        // Intruder contacts: Hertz-Mindlin with μ_og, no rolling, twisting or cohesion.
        const ContactResult c = wall_contact<Effects<Mask & (kDamping | kTangential)>>(
            law_, q.normal, q.gap, ri, mi, vi, wi, v_intruder, s_.grains.intruder_friction, dt, hist_.intruder[i]);
        f += c.force;
        t += c.torque;
        fi = -c.force;
        if (c.active && c.overlap > blowup * ri && bad == nullptr) {
          bad = "overlap blow-up against the intruder";
          partner = "intruder";
        }
      } else {
        forget(hist_.intruder[i]);
      }
    }
    intruder_force_[i] = fi;
    p_.f[i] = f;
    p_.t[i] = t;
    if (bad == nullptr && !(std::isfinite(f.x()) && std::isfinite(f.y()) && std::isfinite(f.z()) &&
                            std::isfinite(t.squaredNorm()) && std::isfinite(xi.squaredNorm()))) {
      bad = "non-finite force, torque or position (NaN or Inf)";
      partner = "its contacts";
    }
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
  // The shared partners sum their slots in entry order (the serial order).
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
  }
  }  // omp parallel
  if (with_intruder) {
    Vec3 total = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) total += intruder_force_[i];
    intruder_.force = total;
  }
  return !failed;
}

}  // namespace malt::sim
