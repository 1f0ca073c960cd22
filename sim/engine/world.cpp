#include "engine/world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "engine/force_loop.hpp"

namespace malt::sim {

std::string StepError::message() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "step %ld: particle %u, contact with %s: %s", step, particle, partner.c_str(),
                cause.c_str());
  return detail.empty() ? std::string(buf) : std::string(buf) + "; " + detail;
}

std::string World::failure_detail(const StepError& e) const {
  const auto index_of = [&](std::uint32_t id) {
    return static_cast<std::size_t>(std::find(p_.id.begin(), p_.id.end(), id) - p_.id.begin());
  };
  const std::size_t n = p_.size(), i = index_of(e.particle);
  if (i >= n) return "";
  double fastest = 0;
  for (const Vec3& v : p_.v) fastest = std::max(fastest, v.norm());
  char buf[320];
  const std::size_t j = e.partner_is_grain ? index_of(e.partner_id) : n;
  if (j < n) {
    // The pair's overlap and closing speed (> 0 approaching) from the state
    // of the failed step; F_n is the Hertz force at that overlap.
    const Vec3 d = s_.domain.image(p_.x[i] - p_.x[j]);
    const double dist = d.norm(), overlap = p_.r[i] + p_.r[j] - dist;
    const double closing = dist > 0 ? -(p_.v[i] - p_.v[j]).dot(d / dist) : 0.0;
    const double r_eff = p_.r[i] * p_.r[j] / (p_.r[i] + p_.r[j]);
    const double fn = overlap > 0 ? hertz_stiffness(LawConstants::of(s_.material), r_eff, overlap).kn * overlap : 0.0;
    std::snprintf(buf, sizeof buf,
                  "overlap %.3g of the smaller radius, closing at %.3g m/s, Hertz force %.3g N (%.3g grain "
                  "weights); speeds %.3g and %.3g m/s, the fastest grain %.3g m/s",
                  overlap / std::min(p_.r[i], p_.r[j]), closing, fn, fn / (p_.m[i] * s_.gravity), p_.v[i].norm(),
                  p_.v[j].norm(), fastest);
  } else {
    std::snprintf(buf, sizeof buf, "grain speed %.3g m/s, the fastest grain %.3g m/s, intruder %.3g m/s",
                  p_.v[i].norm(), fastest, intruder_.present ? intruder_.velocity.norm() : 0.0);
  }
  return buf;
}

std::string World::check(const WorldSettings& s, double min_radius) {
  const Material& m = s.material;
  if (!(m.youngs_modulus > 0)) return "material.youngs_modulus must be > 0";
  if (!(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5)) return "material.poisson_ratio must be in [0, 0.5)";
  if (!(m.restitution > 0 && m.restitution <= 1)) return "material.restitution must be in (0, 1]";
  if (!(m.density > 0)) return "material.density must be > 0";
  if (!(s.timestep > 0)) return "timestep must be > 0";
  if (!(min_radius > 0)) return "grain radius must be > 0";
  if ((s.effects & kCohesion) && s.grains.cohesion > 0 && !(s.grains.friction > 0))
    return "cohesion needs grains.friction > 0 (Eq. 3 divides C by mu_gg)";
  const double tr = rayleigh_time(m, min_radius);
  if (s.timestep > s.max_dt_rayleigh * tr) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "timestep %.3g s is too large: the Rayleigh time of the smallest grain (r = %.3g m) is %.3g s, "
                  "and the step must not exceed %.2g of it (%.3g s)",
                  s.timestep, min_radius, tr, s.max_dt_rayleigh, s.max_dt_rayleigh * tr);
    return buf;
  }
  return "";
}

World::World(const WorldSettings& s) : s_(s), law_(LawConstants::of(s.material)) { set_effects(s.effects); }

void World::set_effects(std::uint32_t mask) {
  const std::uint32_t dropped = s_.effects & ~mask;
  s_.effects = mask & kAllEffects;
  if (dropped != 0) {  // an effect switched off forgets its history, at the grain pairs and at the walls
    list_.clear_unused_parts(s_.effects);
    for (PairHistory& h : hist_.floor) clear_unused_parts(h, s_.effects);
    for (PairHistory& h : hist_.intruder) clear_unused_parts(h, s_.effects);
  }
  law_ = LawConstants::of(s_.material);
  if (!(s_.effects & kDamping)) law_.set_damping(0.0);
  forces_ = force_function(s_.effects);
}

void World::set_intruder(const IntruderGeometry& g, const Vec3& apex, const Vec3& velocity) {
  surface_ = std::make_unique<IntruderSurface>(g);
  intruder_.present = true;
  intruder_.apex = apex;
  intruder_.velocity = velocity;
  for (auto& h : hist_.intruder) h = PairHistory{};
}

void World::set_walls(const Walls& w) {
  walls_ = w;
  for (auto* h : {&hist_.cylinder, &hist_.saucer}) h->assign(p_.size(), PairHistory{});
}

void World::pin(const std::vector<std::uint32_t>& ids) {
  std::vector<std::uint32_t> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  // A grain let go must find its pinned partners again at once (the lists
  // leave out pairs of two pinned grains); a grain newly pinned can wait
  // for the next rebuild: its pairs are only extra work until then.
  bool released = false;
  for (std::uint32_t id : pinned_ids_) released = released || !std::binary_search(sorted.begin(), sorted.end(), id);
  pinned_ids_ = std::move(sorted);
  pin_flag_.clear();
  pin_x_.clear();
  if (!pinned_ids_.empty()) {
    pin_flag_.assign(p_.size(), 0);
    pin_x_.assign(p_.size(), Vec3::Zero());
    for (std::uint32_t id : pinned_ids_) pin_flag_.at(id) = 1;
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.id[i] < pin_flag_.size() && pin_flag_[p_.id[i]] != 0) pin_x_[p_.id[i]] = p_.x[i];
  }
  if (released && p_.size() > 0) rebuild();
  half_ready_ = false;  // the next step makes its half-step velocities again, the pinned ones zero
}

void World::hold_pinned() {
  const std::size_t n = p_.size();
  const bool halves = v_half_.size() == n && w_half_.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t id = p_.id[i];
    if (id >= pin_flag_.size() || pin_flag_[id] == 0) continue;
    p_.x[i] = pin_x_[id];
    p_.v[i].setZero();
    p_.w[i].setZero();
    if (halves) {
      v_half_[i].setZero();
      w_half_[i].setZero();
    }
  }
}

void World::add_particle(const Vec3& x, double radius) {
  Vec3 pos = x;
  s_.domain.wrap(pos);
  p_.add(pos, radius, s_.material.density);
  if (!pin_flag_.empty()) {  // a new grain is free; the flags stay one per id
    pin_flag_.push_back(0);
    pin_x_.emplace_back(Vec3::Zero());
  }
  hist_.floor.emplace_back();
  hist_.intruder.emplace_back();
  if (walls_.any()) {  // a scene without a sand pile keeps no histories for its walls
    hist_.cylinder.resize(hist_.floor.size());
    hist_.saucer.resize(hist_.floor.size());
  }
  half_ready_ = false;
}

void World::configure_neighbors() {
  double r_max = 0;
  for (double r : p_.r) r_max = std::fmax(r_max, r);
  const double reach = (s_.effects & kCohesion) ? s_.grains.cohesion_range : 0.0;
  list_.configure(reach, s_.skin_fraction * 2.0 * r_max);
}

int World::build_threads() const {
  return p_.size() >= s_.parallel_min_grains ? omp_get_max_threads() : 1;
}

void World::rebuild() {
  configure_neighbors();
  list_.build(p_, hist_, s_.domain, build_threads(), pin_flag_);
  half_ready_ = false;  // the particles were re-sorted
}

void World::restore_neighbors(std::vector<std::uint32_t> offsets, const std::vector<NeighborEntry>& entries) {
  configure_neighbors();
  list_.restore(std::move(offsets), entries);
  half_ready_ = false;
}

double World::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * p_.m[i] * p_.v[i].squaredNorm() + 0.5 / p_.inv_i[i] * p_.w[i].squaredNorm();
  return e;
}

double World::potential_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) e += p_.m[i] * s_.gravity * p_.x[i].z();
  return e;
}

double World::elastic_energy() const {
  auto hertz = [&](double r_eff, double overlap) {
    return overlap > 0.0 ? 8.0 / 15.0 * law_.e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5) : 0.0;
  };
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t k = list_.begin(i); k < list_.end(i); ++k) {
      const std::uint32_t j = list_.partner(k);  // half lists: each pair once
      const double dist = s_.domain.image(p_.x[i] - p_.x[j]).norm();
      e += hertz(p_.r[i] * p_.r[j] / (p_.r[i] + p_.r[j]), p_.r[i] + p_.r[j] - dist);
    }
    e += hertz(p_.r[i], p_.r[i] - p_.x[i].z());
    if (intruder_.present && surface_)
      e += hertz(p_.r[i], p_.r[i] - surface_->query(s_.domain.image(p_.x[i] - intruder_.apex)).gap);
  }
  return e;
}

std::size_t World::memory_bytes() const {
  const std::size_t n = p_.size();
  return n * (5 * sizeof(Vec3) + 4 * sizeof(double) + sizeof(std::uint32_t)) +
         (hist_.floor.capacity() + hist_.intruder.capacity() + hist_.cylinder.capacity() + hist_.saucer.capacity()) *
             sizeof(PairHistory) +
         hist_.x_at_build.capacity() * sizeof(Vec3) +
         list_.bytes() +
         (recv_f_.capacity() + recv_t_.capacity() + slot_f_.capacity() + slot_t_.capacity() + v_half_.capacity() +
          w_half_.capacity()) * sizeof(Vec3) +
         plan_.bytes();
}

void World::make_half_step_velocities() {
  const double half = 0.5 * s_.timestep;
  const std::size_t n = p_.size();
  v_half_.resize(n);
  w_half_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    v_half_[i] = p_.v[i] + half * p_.inv_m[i] * p_.f[i];
    w_half_[i] = p_.w[i] + half * p_.inv_i[i] * p_.t[i];
  }
  if (!pinned_ids_.empty()) hold_pinned();  // a pinned grain's force must not move it
  half_ready_ = true;
}

bool World::step(StepError& error) {
  const double dt = s_.timestep;
  const std::size_t n = p_.size();
  // Velocity Verlet (Eq. 1): half kick, drift, forces, half kick. The first
  // half kick was made by the last step's force pass (v_half_).
  if (!half_ready_ || v_half_.size() != n) make_half_step_velocities();
  // The skin check rides along with the drift (one pass over the grains);
  // a max is exact, so the reduction order does not matter.
  const bool checked = hist_.x_at_build.size() == n;
  double moved2 = checked ? 0.0 : 1e300;
  const double drift_started = omp_get_wtime();
  // Each thread drifts the grains whose forces it computes (the force
  // loop's chunks), so that a grain's data stays in one core's cache; a
  // grain handled by one core here and the other there costs a transfer
  // of each of its cache lines twice a step.
#pragma omp parallel reduction(max : moved2) if (n >= s_.parallel_min_grains)
  {
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    std::size_t first = n * thread / threads, last = n * (thread + 1) / threads;
    if (plan_.has_chunks(threads, n)) {
      first = plan_.chunk_begin(thread);
      last = plan_.chunk_end(thread);
    }
    for (std::size_t i = first; i < last; ++i) {
      p_.x[i] += dt * v_half_[i];
      s_.domain.rewrap(p_.x[i]);
      if (checked) {  // a compare, not std::fmax (a libm call); a NaN is caught by the force loop
        const double d2 = s_.domain.image(p_.x[i] - hist_.x_at_build[i]).squaredNorm();
        if (d2 > moved2) moved2 = d2;
      }
    }
  }
  times_.drift += omp_get_wtime() - drift_started;
  if (intruder_.present) intruder_.apex += dt * intruder_.velocity;
  if (walls_.cylinder.present) walls_.cylinder.bottom += dt * walls_.cylinder.lift_speed;
  if (list_.moved_too_far(moved2)) {
    list_.build(p_, hist_, s_.domain, build_threads(), pin_flag_);
    make_half_step_velocities();  // the particles were re-sorted: in their new order
  }
  ++steps_;
  time_ += dt;
  const bool ok = (this->*forces_)(error);  // forces, then the second half kick (force_loop.hpp)
  if (!ok) error.detail = failure_detail(error);
  // Pinned grains took their forces like any other (their neighbours need
  // the pairs' histories); put them back where they stay, at rest.
  if (!pinned_ids_.empty()) hold_pinned();
  return ok;
}

void World::reset_step_times() { times_ = StepTimes{}; }

int World::plan_threads() {
  const int threads = omp_get_num_threads();
  const std::size_t n = p_.size();
  if (scratch_.size() < static_cast<std::size_t>(threads)) scratch_.resize(threads);
  if (times_.threads.size() < static_cast<std::size_t>(threads)) times_.threads.resize(threads);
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
  return threads;
}

// ---- one force function per combination of effects ---------------------
// 2^5 instantiations of the force loop; the scene's mask picks one at
// set-up, so the inner loop never tests for an effect at run time.

template <std::size_t... M>
World::ForceFn World::pick(std::uint32_t mask, std::index_sequence<M...>) {
  static constexpr ForceFn table[] = {&World::forces_and_kick<static_cast<std::uint32_t>(M)>...};
  return table[mask];
}

World::ForceFn World::force_function(std::uint32_t mask) {
  return pick(mask & kAllEffects, std::make_index_sequence<std::size_t{1} << kEffectCount>{});
}

}  // namespace malt::sim
