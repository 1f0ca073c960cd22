#include "protocols/repose_run.hpp"

#include <cmath>

namespace malt::sim {

const char* repose_phase_name(ReposePhase p) {
  switch (p) {
    case ReposePhase::prepare: return "prepare";
    case ReposePhase::relax: return "relax";
    case ReposePhase::lift: return "lift";
    case ReposePhase::discharge: return "discharge";
    case ReposePhase::done: return "done";
  }
  return "?";
}

ReposeRun::ReposeRun(const Scene& scene) : scene_(scene), prep_(scene) { prep_.world().set_walls(initial_walls()); }

Walls ReposeRun::initial_walls() const {
  const ReposeSpec& r = scene_.repose;
  const Domain& d = scene_.world.domain;
  Walls w;
  w.friction = r.wall_friction;
  w.saucer_friction = r.saucer_friction;
  w.saucer.present = true;
  w.saucer.axis_x = 0.5 * d.lx;
  w.saucer.axis_y = 0.5 * d.ly;
  w.saucer.radius = r.saucer_radius;
  w.saucer.z = r.saucer_height;
  w.cylinder.present = true;
  w.cylinder.axis_x = w.saucer.axis_x;
  w.cylinder.axis_y = w.saucer.axis_y;
  w.cylinder.radius = r.cylinder_radius;
  w.cylinder.bottom = r.saucer_height;  // standing on the saucer
  w.cylinder.height = r.cylinder_height;
  w.cylinder.lift_speed = 0;
  return w;
}

PileSurfaceSettings ReposeRun::surface_settings() const {
  const ReposeSpec& r = scene_.repose;
  PileSurfaceSettings s;
  s.axis_x = 0.5 * scene_.world.domain.lx;
  s.axis_y = 0.5 * scene_.world.domain.ly;
  s.bin_width = r.bin_width;
  s.sectors = r.sectors;
  s.fit_from = r.fit_from;
  s.fit_to = r.fit_to;
  s.z_floor = r.saucer_height;  // fallen grains lie on the floor, far below
  return s;
}

void ReposeRun::start() {
  const Walls w = initial_walls();
  RainColumn column;
  column.axis_x = w.cylinder.axis_x;
  column.axis_y = w.cylinder.axis_y;
  column.radius = w.cylinder.radius;
  column.base = w.saucer.z;
  prep_.start(&column);
  world().set_walls(w);  // sized for the grains now there
  state_ = ReposeState{};
}

long ReposeRun::grains_on_saucer() const {
  const Particles& p = world().particles();
  const SaucerWall& s = initial_walls().saucer;
  const Domain& d = scene_.world.domain;
  long n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 rel = d.image(p.x[i] - Vec3(s.axis_x, s.axis_y, 0.0));
    if (rel.z() > s.z && std::hypot(rel.x(), rel.y()) <= s.radius) ++n;
  }
  return n;
}

double ReposeRun::fastest_on_saucer() const {
  const Particles& p = world().particles();
  const SaucerWall& s = initial_walls().saucer;
  const Domain& d = scene_.world.domain;
  double v = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 rel = d.image(p.x[i] - Vec3(s.axis_x, s.axis_y, 0.0));
    if (rel.z() > s.z && std::hypot(rel.x(), rel.y()) <= s.radius && !world().is_pinned(p.id[i]))
      v = std::fmax(v, p.v[i].norm());
  }
  return v;
}

std::vector<std::uint32_t> ReposeRun::grains_touching_saucer() const {
  const Particles& p = world().particles();
  const SaucerWall& s = initial_walls().saucer;
  const Domain& d = scene_.world.domain;
  std::vector<std::uint32_t> ids;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 rel = d.image(p.x[i] - Vec3(s.axis_x, s.axis_y, 0.0));
    const double gap = rel.z() - s.z;  // the centre's height above the saucer's plane
    if (gap > 0 && gap < p.r[i] && std::hypot(rel.x(), rel.y()) <= s.radius) ids.push_back(p.id[i]);
  }
  return ids;
}

void ReposeRun::begin(ReposePhase p, const ReposeHooks& hooks, const char* frame_label) {
  if (hooks.on_frame && frame_label != nullptr) hooks.on_frame(world(), state_, frame_label);
  state_.phase = p;
  state_.phase_start = world().time();
}

void ReposeRun::check_discharge(const ReposeHooks& hooks) {
  const ReposeSpec& r = scene_.repose;
  const double t = world().time();
  if (r.vtk_every_s > 0 && t >= state_.next_frame) {
    if (hooks.on_frame) hooks.on_frame(world(), state_, "discharge");
    state_.next_frame += r.vtk_every_s;
  }
  if (world().steps() % 200 != 0) return;
  state_.max_speed = fastest_on_saucer();
  if (state_.max_speed < r.stop_speed) {
    if (state_.calm_since < 0) state_.calm_since = t;
  } else {
    state_.calm_since = -1;
  }
  const bool calm = state_.calm_since >= 0 && t - state_.calm_since >= r.stop_hold;
  if (calm || t - state_.lift_start >= r.discharge_time_max) {
    state_.stopped = calm;
    begin(ReposePhase::done, hooks, "final");
  }
}

RunStatus ReposeRun::run(const std::atomic<bool>& stop, const ReposeHooks& hooks, std::string& error) {
  const ReposeSpec& r = scene_.repose;
  if (state_.phase == ReposePhase::prepare) {
    RunHooks prep_hooks;
    prep_hooks.on_progress = [&](const World& w, const RunState&) {
      if (hooks.on_progress) hooks.on_progress(w, state_);
    };
    // Rain and settle; PenetrationRun switches to the type's μ_gg, χ and
    // effects as its relax phase begins, and stops there.
    const RunStatus s = prep_.run(stop, prep_hooks, error, Phase::relax);
    if (s != RunStatus::done) return s;
    begin(ReposePhase::relax, hooks, "rained");
  }
  World& w = world();
  while (state_.phase != ReposePhase::done) {
    if (stop.load(std::memory_order_relaxed)) return RunStatus::interrupted;
    StepError err;
    if (!w.step(err)) {
      error = err.message();
      return RunStatus::failed;
    }
    const double t = w.time();
    switch (state_.phase) {
      case ReposePhase::relax:
        if (t - state_.phase_start >= r.relax_time) {
          if (r.saucer_surface == SaucerSurface::glued) w.pin(grains_touching_saucer());
          begin(ReposePhase::lift, hooks, "relaxed");
          state_.lift_start = t;
          w.walls_state().cylinder.lift_speed = r.lift_speed;
        }
        break;
      case ReposePhase::lift: {
        CylinderWall& c = w.walls_state().cylinder;
        if (c.bottom - r.saucer_height >= r.cylinder_height) {  // clear of the pile (fill <= height)
          begin(ReposePhase::discharge, hooks, "lifted");
          c.present = false;
          state_.next_frame = t + r.vtk_every_s;
        }
        break;
      }
      case ReposePhase::discharge: check_discharge(hooks); break;
      case ReposePhase::prepare:
      case ReposePhase::done: break;
    }
    if (hooks.on_progress && w.steps() % 1000 == 0) hooks.on_progress(w, state_);
  }
  return RunStatus::done;
}

}  // namespace malt::sim
