#include "node/node_core.hpp"

#include <cmath>
#include <cstring>

#include "can/crc8.hpp"

namespace malt::node {
namespace {

std::uint8_t saturate8(std::uint32_t v) noexcept { return static_cast<std::uint8_t>(v > 255U ? 255U : v); }

/// PARAM field values (indices 1..17, DBC order) to model inputs. Angles
/// travel in degrees on the bus and are converted here, at the edge.
ParamRequest to_request(std::uint16_t set_id, const float* v) noexcept {
  ParamRequest r;
  r.set_id = set_id;
  auto d = [v](int i) { return static_cast<double>(v[i]); };
  r.soil.friction_angle = d(1) * limits::deg;
  r.soil.grain_density = d(2);
  r.soil.packing_fraction = d(3);
  r.soil.gravity = d(4);
  r.soil.cohesion = d(5);
  r.soil.grain_friction = d(6);
  auto small_enum = [](double x) -> std::uint8_t {  // non-integers become 255, which validate() rejects
    return (x >= 0 && x <= 254 && x == std::floor(x)) ? static_cast<std::uint8_t>(x) : std::uint8_t{255};
  };
  r.intruder.shape = static_cast<Shape>(small_enum(d(7)));
  r.intruder.tip_half_angle = d(8) * limits::deg;
  r.intruder.base_half_width = d(9);
  r.intruder.prism_length = d(10);
  r.intruder.body_length = d(11);
  r.intruder.interface_friction = d(12);
  const double teeth = d(13);
  r.intruder.tooth_count = (teeth >= 0 && teeth <= 65535 && teeth == std::floor(teeth)) ? static_cast<std::uint16_t>(teeth) : 0;
  r.options.failure_mode = static_cast<FailureMode>(small_enum(d(14)));
  r.options.cohesion_rule = static_cast<CohesionRule>(small_enum(d(15)));
  r.options.interface_friction = d(16) != 0.0;
  r.options.accuracy = static_cast<Accuracy>(small_enum(d(17)));
  return r;
}

}  // namespace

void NodeCore::install_model(const Modeld& model, std::uint16_t set_id) noexcept {
  model_ = model;
  set_id_ = set_id;
}

IdentifierConfigResult NodeCore::configure_identifier(const Soil& soil, const Intruder& intruder,
                                                      const Options& options) noexcept {
  if (!config_.identifier.enabled) return {};
  // A new soil or tool makes the old statistics meaningless: start afresh.
  have_measured_counter_ = false;
  samples_since_estimate_ = false;
  last_soil_ = SoilEstimate<double>{};
  const IdentifierConfigResult r =
      Identifierd::configure(soil, intruder, options, config_.identifier.config, identifier_);
  if (!r.ok()) identifier_ = Identifierd{};  // off, not stale: no estimate of the old tool
  return r;
}

bool NodeCore::stale(Micros now) const noexcept {
  return have_depth_ && now - last_depth_time_ > config_.depth_timeout;
}

can::NodeState NodeCore::state(Micros now) const noexcept {
  if (bus_fault_) return can::NodeState::bus_fault;
  if (!model_.configured()) return can::NodeState::no_model;
  if (!have_depth_) return can::NodeState::init;
  return stale(now) ? can::NodeState::stale : can::NodeState::running;
}

void NodeCore::count_decode_error(can::DecodeError e) noexcept {
  switch (e) {
    case can::DecodeError::crc: ++counters_.crc_errors; break;
    case can::DecodeError::rtr:
    case can::DecodeError::dlc: ++counters_.dlc_errors; break;
    case can::DecodeError::not_available: ++counters_.range_errors; break;
    case can::DecodeError::none: break;
  }
}

Outputs NodeCore::on_frame(const Frame& frame, Micros now) noexcept {
  Outputs out;
  ++counters_.frames_in;
  if (identifier_.configured() && can::is_measured_force(config_.ids, frame)) {
    on_measured_force(frame, now);
    return out;  // the estimate leaves in tick(), at its own period
  }
  const auto kind = can::classify_rx(config_.ids, frame);
  if (!kind) {
    ++counters_.ignored;
    return out;
  }
  if (*kind == can::Message::depth) on_depth(frame, now, out);
  if (*kind == can::Message::param) on_param(frame);
  return out;
}

void NodeCore::on_depth(const Frame& frame, Micros now, Outputs& out) noexcept {
  can::DepthMsg m;
  const can::DecodeError e = can::decode_depth(frame, m);
  if (e != can::DecodeError::none) {
    count_decode_error(e);
    return;
  }
  // Rolling counter (AUTOSAR E2E's rule with MaxDeltaCounter): the step from
  // the last accepted counter, mod 16. 0 is a repeat: rejected. 1 is the
  // next frame; 2..max_counter_delta means frames were lost on the way, and
  // this one is fresh and valid, so it is accepted and the lost ones are
  // counted. A larger step is a sequence error: rejected, and the
  // expectation follows the new counter (the next frame in that sequence
  // is accepted). After a stale period any counter starts a fresh sequence.
  std::uint32_t lost = 0;
  if (have_counter_ && !stale(now)) {
    const auto delta = static_cast<std::uint8_t>((m.counter - last_counter_) & 0x0FU);
    if (delta == 0 || delta > config_.max_counter_delta) {
      ++counters_.sequence_errors;
      if (delta != 0) last_counter_ = m.counter;
      return;
    }
    lost = delta - 1U;
  }
  const ForceResult<double> f = model_.force(m.depth);
  if (is_error(f.status)) {  // NaN cannot arrive as an integer; |z| > limit can
    ++counters_.range_errors;
    return;
  }
  counters_.lost_frames += lost;
  have_counter_ = true;
  last_counter_ = m.counter;
  have_depth_ = true;
  was_stale_ = false;
  last_depth_time_ = now;
  last_depth_ = m.depth;
  last_force_ = f;
  ++counters_.depth_ok;
  std::uint8_t extra = 0;
  // "Outside model": above the surface, past the body, or beyond the tested
  // range (the 4-bit ForceStatus has no spare bit; LCM carries all flags).
  if (f.flags & (flag_above_surface | flag_past_body | flag_beyond_tested))
    extra = static_cast<std::uint8_t>(extra | can::force_outside_model);
  out.push(force_frame(extra));
}

void NodeCore::on_measured_force(const Frame& frame, Micros now) noexcept {
  can::MeasuredForceMsg m;
  const can::DecodeError e = can::decode_measured_force(frame, m);
  if (e != can::DecodeError::none) {
    count_decode_error(e);
    return;
  }
  // Its own rolling counter, DEPTH's rule (repeat or too large a step:
  // rejected, the expectation follows a jump). Lost frames are not counted:
  // a lost load-cell sample costs the fit nothing but one sample.
  if (have_measured_counter_) {
    const auto delta = static_cast<std::uint8_t>((m.counter - last_measured_counter_) & 0x0FU);
    if (delta == 0 || delta > config_.max_counter_delta) {
      ++counters_.sequence_errors;
      if (delta != 0) last_measured_counter_ = m.counter;
      return;
    }
  }
  have_measured_counter_ = true;
  last_measured_counter_ = m.counter;
  // The force belongs to the depth of the same instant: the last DEPTH,
  // while it is fresh. Without one the sample cannot be placed.
  if (!have_depth_ || stale(now)) {
    ++counters_.measured_unpaired;
    return;
  }
  // One update(): O(offset_count), no solve. The identifier itself rejects
  // out-of-range input and ignores samples that are not deeper (retracting
  // or stationary), its state kept; the flags say so in the next estimate.
  (void)identifier_.update(last_depth_, m.force);
  ++counters_.measured_ok;
  samples_since_estimate_ = true;
}

Frame NodeCore::soil_estimate_frame() noexcept {
  last_soil_ = identifier_.estimate();
  can::SoilEstimateMsg sm;
  sm.valid = last_soil_.valid;
  sm.friction_angle = last_soil_.friction_angle;
  sm.friction_angle_sigma = last_soil_.friction_angle_sigma;
  sm.bulk_cohesion = last_soil_.bulk_cohesion;
  sm.bulk_cohesion_sigma = last_soil_.bulk_cohesion_sigma;
  sm.failure_mode = static_cast<std::uint8_t>(last_soil_.mode);
  sm.flags = static_cast<std::uint8_t>(last_soil_.flags & 0x7FU);
  sm.counter = soil_counter_;
  soil_counter_ = static_cast<std::uint8_t>((soil_counter_ + 1U) & 0x0FU);
  Frame f;
  (void)can::encode_soil_estimate(sm, f);  // saturation: the top raw codes read "that or more"
  can::address_tx(config_.ids, can::Message::soil_estimate, f);
  ++counters_.soil_estimates_out;
  return f;
}

Frame NodeCore::force_frame(std::uint8_t extra_status) noexcept {
  can::ForceMsg fm;
  fm.force = last_force_.force;
  fm.friction = last_force_.friction;
  fm.cohesion = last_force_.cohesion;
  fm.status = extra_status;
  if (!model_.configured()) fm.status = static_cast<std::uint8_t>(fm.status | can::force_no_model);
  fm.counter = force_counter_;
  force_counter_ = static_cast<std::uint8_t>((force_counter_ + 1U) & 0x0FU);
  Frame f;
  can::encode_force(fm, f, nullptr);
  can::address_tx(config_.ids, can::Message::force, f);
  ++counters_.forces_out;
  return f;
}

Outputs NodeCore::tick(Micros now) noexcept {
  Outputs out;
  if (stale(now)) {
    if (!was_stale_) {
      was_stale_ = true;
      ++counters_.timeouts;
      last_stale_force_time_ = now - config_.stale_force_period;  // flag at once
    }
    if (config_.stale_policy == StalePolicy::flag && now - last_stale_force_time_ >= config_.stale_force_period) {
      last_stale_force_time_ = now;
      out.push(force_frame(can::force_stale));
    }
  }
  // The identifier's estimate (two bracketed solves) at its own period, and
  // only when new samples came in: off the DEPTH -> FORCE path.
  if (identifier_.configured() && samples_since_estimate_ &&
      (!estimate_sent_ || now - last_estimate_time_ >= config_.identifier.estimate_period)) {
    estimate_sent_ = true;
    last_estimate_time_ = now;
    samples_since_estimate_ = false;
    out.push(soil_estimate_frame());
  }
  if (!status_sent_ || now - last_status_time_ >= config_.status_period) {
    status_sent_ = true;
    last_status_time_ = now;
    can::StatusMsg s;
    s.state = state(now);
    s.param_result = param_result_;
    s.counter = status_counter_;
    status_counter_ = static_cast<std::uint8_t>((status_counter_ + 1U) & 0x0FU);
    s.param_set_id = static_cast<std::uint16_t>(set_id_ & 0x0FFFU);
    s.crc_errors = saturate8(counters_.crc_errors);
    s.sequence_errors = saturate8(counters_.sequence_errors);
    s.dlc_errors = saturate8(counters_.dlc_errors);
    s.range_errors = saturate8(counters_.range_errors);
    Frame f;
    can::encode_status(s, f);
    can::address_tx(config_.ids, can::Message::status, f);
    out.push(f);
  }
  return out;
}

void NodeCore::on_param(const Frame& frame) noexcept {
  can::ParamMsg p;
  const can::DecodeError e = can::decode_param(frame, p);
  if (e != can::DecodeError::none) {
    count_decode_error(e);
    return;
  }
  if (p.index == can::kParamBegin) {
    if (p.version != can::kParamFormatVersion || p.field_count != can::kParamFieldCount) {
      staging_ = false;
      param_result_ = param_version;
      ++counters_.param_rejected;
      return;
    }
    staging_ = true;
    staging_set_id_ = p.set_id;
    staging_mask_ = 0;
    return;
  }
  if (!staging_ || p.set_id_low != (staging_set_id_ & 0xFFU)) {
    if (p.index == can::kParamCommit || staging_) {
      param_result_ = param_set_mismatch;
      ++counters_.param_rejected;
      staging_ = false;
    }
    return;
  }
  if (p.index >= 1 && p.index <= can::kParamFieldCount) {
    staging_values_[p.index] = p.value;
    staging_mask_ |= 1U << p.index;
    return;
  }
  if (p.index != can::kParamCommit) return;  // unknown index: ignored (counted by nobody, harmless)
  staging_ = false;
  const std::uint32_t all = ((1U << (can::kParamFieldCount + 1)) - 1U) & ~1U;
  if (p.set_id != staging_set_id_) {
    param_result_ = param_set_mismatch;
  } else if (staging_mask_ != all) {
    param_result_ = param_incomplete;
  } else {
    std::uint8_t bytes[4 * can::kParamFieldCount];
    for (int i = 1; i <= can::kParamFieldCount; ++i) {
      std::uint32_t bits;
      std::memcpy(&bits, &staging_values_[i], sizeof bits);
      for (int b = 0; b < 4; ++b) bytes[4 * (i - 1) + b] = static_cast<std::uint8_t>(bits >> (8 * b));
    }
    if (can::crc16_ccitt(bytes, sizeof bytes) != p.crc16) {
      param_result_ = param_crc;
    } else {
      request_ = to_request(staging_set_id_, staging_values_);
      request_pending_ = true;
      return;  // result after configuration
    }
  }
  ++counters_.param_rejected;
}

bool NodeCore::take_param_request(ParamRequest& out) noexcept {
  if (!request_pending_) return false;
  request_pending_ = false;
  out = request_;
  return true;
}

void NodeCore::complete_param_request(const ParamRequest& request, const ConfigResult& result,
                                      const Modeld& model) noexcept {
  if (result.ok() && model.configured()) {
    model_ = model;  // swapped in whole
    set_id_ = request.set_id;
    param_result_ = param_none;
    ++counters_.param_accepted;
    (void)configure_identifier(request.soil, request.intruder, request.options);
    return;
  }
  // The field says what was wrong (NaN and out-of-range alike).
  param_result_ = static_cast<std::uint8_t>(param_model_rejected_base + static_cast<std::uint8_t>(result.field));
  ++counters_.param_rejected;
}

}  // namespace malt::node
