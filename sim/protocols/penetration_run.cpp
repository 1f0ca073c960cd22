#include "protocols/penetration_run.hpp"

#include <chrono>
#include <cmath>
#include <random>

namespace malt::sim {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::settle: return "settle";
    case Phase::relax: return "relax";
    case Phase::penetrate: return "penetrate";
    case Phase::done: return "done";
  }
  return "?";
}

PenetrationRun::PenetrationRun(const Scene& scene) : scene_(scene), world_(scene.world) {}

void PenetrationRun::start(const RainColumn* column) {
  // A loose lattice with random jitter (deterministic from the seed), every
  // grain at rest: the column falls and settles onto the floor (or, into a
  // column, onto its base).
  const std::vector<double> radii = grain_radii(scene_);
  double r_max = 0;
  for (double r : radii) r_max = std::fmax(r_max, r);
  const double a = kRainLatticePitch * r_max;
  const Domain& d = scene_.world.domain;
  // Counted in size_t: a box far wider than its grains has more lattice
  // sites per layer than an int holds (the scene check bounds d/a).
  const std::size_t nx = std::max<std::size_t>(1, static_cast<std::size_t>(d.lx / a));
  const std::size_t ny = std::max<std::size_t>(1, static_cast<std::size_t>(d.ly / a));
  const std::size_t per_layer = nx * ny;
  const double ax = d.lx / static_cast<double>(nx), ay = d.ly / static_cast<double>(ny);
  std::mt19937_64 rng(scene_.seed ^ 0x5eedULL);
  std::uniform_real_distribution<double> jitter(-0.08 * a, 0.08 * a);
  auto site = [&](std::size_t k) {  // lattice site k, layer by layer, before jitter
    const std::size_t in_layer = k % per_layer;
    return Vec3((static_cast<double>(in_layer % nx) + 0.5) * ax, (static_cast<double>(in_layer / nx) + 0.5) * ay,
                static_cast<double>(k / per_layer));  // z: the layer
  };
  // Into a column: only the sites whose jittered grain stays inside it.
  auto inside = [&](const Vec3& x) {
    if (column == nullptr) return true;
    return std::hypot(x.x() - column->axis_x, x.y() - column->axis_y) < column->radius - r_max - 0.12 * a;
  };
  // A column with no site inside it would never be filled: look at the
  // sites of its bounding square only (a box may hold millions per layer).
  std::size_t sites_in_layer = 1;
  if (column != nullptr) {
    sites_in_layer = 0;
    const auto index = [](double v, double step, std::size_t count) {
      return std::min(count - 1, static_cast<std::size_t>(std::fmax(0.0, v / step)));
    };
    const std::size_t x0 = index(column->axis_x - column->radius, ax, nx);
    const std::size_t x1 = index(column->axis_x + column->radius, ax, nx);
    const std::size_t y0 = index(column->axis_y - column->radius, ay, ny);
    const std::size_t y1 = index(column->axis_y + column->radius, ay, ny);
    for (std::size_t iy = y0; iy <= y1; ++iy)
      for (std::size_t ix = x0; ix <= x1; ++ix) sites_in_layer += inside(site(iy * nx + ix)) ? 1 : 0;
  }
  const double base = column != nullptr ? column->base : 0.0;
  double top = 0;
  std::size_t next = 0;
  for (std::size_t k = 0; k < radii.size() && sites_in_layer > 0; ++k) {
    Vec3 x = site(next++);
    while (!inside(x)) x = site(next++);
    x.x() += jitter(rng);
    x.y() += jitter(rng);
    x.z() = base + 1.1 * r_max + x.z() * a + 0.5 * std::fabs(jitter(rng));  // the order of the whole-box rain
    world_.add_particle(x, radii[k]);
    top = std::fmax(top, x.z() - base);
  }
  state_ = RunState{};
  state_.phase = Phase::settle;
  state_.phase_start = 0;
  // The column needs at least its free-fall time to land.
  state_.settle_min_time = scene_.world.gravity > 0 ? 1.5 * std::sqrt(2.0 * top / scene_.world.gravity) : 0.0;
  apply_phase_settings();
  world_.rebuild();
}

void PenetrationRun::apply_phase_settings() {
  GrainInteraction g = scene_.world.grains;
  std::uint32_t effects = scene_.world.effects;
  if (state_.phase == Phase::settle) {
    g.friction = scene_.preparation.rain_friction;
    g.rolling_shape = scene_.preparation.rain_rolling_shape;
    g.cohesion = 0;
    effects &= ~kCohesion;
    if (g.rolling_shape == 0.0) effects &= ~(kRolling | kTwisting);  // χ = 0: no torque, no cost
  }
  world_.set_grains(g);
  world_.set_effects(effects);
}

double PenetrationRun::depth() const {
  return state_.bed.surface_height - world_.intruder().apex.z();
}

bool PenetrationRun::step_settle() {
  const double t = world_.time() - state_.phase_start;
  if (world_.steps() % 200 != 0) return true;
  const BedMeasure m = measure_bed(world_);
  const bool calm = t >= state_.settle_min_time && m.max_speed < scene_.preparation.settle_speed;
  if (calm || t >= scene_.preparation.settle_time_max) {
    state_.settled = calm;
    state_.bed = m;
    state_.phase = Phase::relax;
    state_.phase_start = world_.time();
    apply_phase_settings();
    world_.rebuild();  // the cohesion reach may change the neighbour cut-off
  }
  return true;
}

bool PenetrationRun::step_relax() {
  if (world_.time() - state_.phase_start >= scene_.preparation.relax_time) {
    state_.bed = measure_bed(world_);
    begin_penetration();
  }
  return true;
}

namespace {

/// Stable ids of the grains farther than `radius` from the vertical axis
/// through `apex` (periodic images: the nearest).
std::vector<std::uint32_t> far_grains(const Particles& p, const Domain& d, const Vec3& apex, double radius) {
  std::vector<std::uint32_t> ids;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 rel = d.image(p.x[i] - apex);
    if (rel.x() * rel.x() + rel.y() * rel.y() > radius * radius) ids.push_back(p.id[i]);
  }
  return ids;
}

}  // namespace

void PenetrationRun::begin_penetration() {
  state_.phase = Phase::penetrate;
  state_.phase_start = world_.time();
  const PenetrationSpec& pen = scene_.penetration;
  const Domain& d = scene_.world.domain;
  Vec3 apex(0.5 * d.lx, 0.5 * d.ly, state_.bed.surface_height + pen.start_gap);
  // Grains stick out of a rough surface above the equivalent flat one: lift
  // the tip until it touches none of them, or the first step would find an
  // overlap blow-up against the intruder.
  const IntruderSurface surface(pen.intruder);
  const Particles& p = world_.particles();
  for (int pass = 0; pass < 100; ++pass) {
    double lift = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double gap = surface.query(d.image(p.x[i] - apex)).gap;
      if (gap < p.r[i]) lift = std::fmax(lift, p.r[i] - gap);
    }
    if (lift == 0) break;
    apex.z() += lift + 1e-6;
  }
  world_.set_intruder(pen.intruder, apex, Vec3(0, 0, -pen.velocity));
  if (pen.freeze_beyond > 0) world_.pin(far_grains(p, d, apex, pen.freeze_beyond * 2.0 * pen.intruder.base_half_width));
  // Samples on the grid k Δz of depth, starting above the surface.
  const double dz = pen.sample_dz, start_depth = state_.bed.surface_height - apex.z();
  state_.next_sample_depth = (std::floor(start_depth / dz + 1e-9) + 1.0) * dz;
  state_.force_sum.setZero();
  state_.force_steps = 0;
  state_.next_snapshot_depth = 0;
  start_strain_rate(scene_, state_.bed.surface_height, state_.strain);
}

void PenetrationRun::restart_penetration() {
  state_.samples.clear();
  apply_phase_settings();
  begin_penetration();
}

bool PenetrationRun::step_penetrate(const RunHooks& hooks) {
  state_.force_sum += world_.intruder().force;
  ++state_.force_steps;
  const double z = depth();
  if (z >= state_.next_sample_depth - 1e-12 * scene_.penetration.sample_dz) {
    Sample s;
    s.time = world_.time();
    s.depth = state_.next_sample_depth;
    s.force = state_.force_sum / static_cast<double>(state_.force_steps);
    state_.samples.push_back(s);
    if (hooks.on_sample) hooks.on_sample(s);
    state_.force_sum.setZero();
    state_.force_steps = 0;
    state_.next_sample_depth += scene_.penetration.sample_dz;
  }
  const double every = scene_.output.vtk_every_depth;
  if (every > 0 && z >= state_.next_snapshot_depth) {
    if (hooks.on_depth_snapshot) hooks.on_depth_snapshot(world_, state_);
    state_.next_snapshot_depth += every;
  }
  step_strain_rate(hooks, z);
  if (z >= scene_.penetration.target_depth) state_.phase = Phase::done;
  return true;
}

void PenetrationRun::step_strain_rate(const RunHooks& hooks, double z) {
  StrainRateProgress& p = state_.strain;
  if (!p.active) return;
  // The velocities after this step, sampled on the step grid of the scene.
  if (z >= p.window_from && world_.steps() % scene_.strain_rate.every_steps == 0) p.sums.add(world_.particles());
  if (z < p.window_to && z < scene_.penetration.target_depth) return;
  const StrainRateField field = close_strain_rate_window(scene_, world_.intruder().apex, z, world_.time(), p);
  if (hooks.on_strain_window) hooks.on_strain_window(p.done.back(), field);
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The rebuilds' stage times that `now` adds to `before`, into `into`.
void add_rebuild_times(BuildTimes& into, const BuildTimes& now, const BuildTimes& before) {
  into.sort += now.sort - before.sort;
  into.search += now.search - before.search;
  into.file += now.file - before.file;
  into.carry += now.carry - before.carry;
  into.store += now.store - before.store;
}

}  // namespace

RunStatus PenetrationRun::run(const std::atomic<bool>& stop, const RunHooks& hooks, std::string& error,
                               Phase until) {
  while (state_.phase != Phase::done && state_.phase != until) {
    if (stop.load(std::memory_order_relaxed)) return RunStatus::interrupted;
    // Timed per step (one clock read against thousands of pairs), into
    // the phase the step belongs to: the one it began in.
    PhaseCost& cost = costs_[static_cast<std::size_t>(state_.phase)];
    const auto t0 = Clock::now();
    const long builds0 = world_.neighbors().builds();
    const BuildTimes times0 = world_.neighbors().build_times();
    StepError err;
    const bool ok = world_.step(err);
    if (ok) {
      switch (state_.phase) {
        case Phase::settle: step_settle(); break;
        case Phase::relax: step_relax(); break;
        case Phase::penetrate: step_penetrate(hooks); break;
        case Phase::done: break;
      }
    }
    ++cost.steps;
    cost.rebuilds += world_.neighbors().builds() - builds0;
    add_rebuild_times(cost.rebuild, world_.neighbors().build_times(), times0);
    cost.grains = world_.particles().size();
    cost.seconds += seconds_since(t0);
    if (!ok) {
      error = err.message();
      return RunStatus::failed;
    }
    if (hooks.on_progress && world_.steps() % 1000 == 0) {
      const auto h0 = Clock::now();
      hooks.on_progress(world_, state_);
      cost.output_seconds += seconds_since(h0);
    }
  }
  return RunStatus::done;
}

}  // namespace malt::sim
