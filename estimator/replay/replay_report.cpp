#include "replay/replay_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "can/codec.hpp"
#include "channels.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/force_estimate_t.hpp"
#include "validate/regression.hpp"

namespace malt::replay {

namespace {

double deg(double rad) { return rad / limits::deg; }

std::string soil_line(const char* what, const SoilEstimates& s) {
  char buf[320];
  if (!s.last.valid) {
    std::snprintf(buf, sizeof buf, "    %s: %ld SOIL_ESTIMATE frames, the last without an estimate (flags 0x%02X)\n", what,
                  s.frames, s.last.flags);
    return buf;
  }
  std::snprintf(buf, sizeof buf,
                "    %s: phi = %.2f +- %.2f deg, C' = %.0f +- %.0f Pa, %s failure, flags 0x%02X (last of %ld "
                "SOIL_ESTIMATE frames, t = %.3f s)\n",
                what, deg(s.last.friction_angle), deg(s.last.friction_angle_sigma), s.last.bulk_cohesion,
                s.last.bulk_cohesion_sigma, s.last.failure_mode == 1 ? "punching" : "general", s.last.flags, s.frames,
                static_cast<double>(s.last_time) * 1e-6);
  return buf;
}

nlohmann::json soil_json(const SoilEstimates& s) {
  return {{"frames", s.frames},
          {"undecodable", s.undecodable},
          {"valid", s.last.valid},
          {"phi_deg", deg(s.last.friction_angle)},
          {"phi_sigma_deg", deg(s.last.friction_angle_sigma)},
          {"bulk_cohesion_Pa", s.last.bulk_cohesion},
          {"bulk_cohesion_sigma_Pa", s.last.bulk_cohesion_sigma},
          {"mode", s.last.failure_mode == 1 ? "punching" : "general"},
          {"flags", s.last.flags}};
}

bool shows_soil(const Result& r) { return r.identifier_on || r.recorded_soil.frames > 0 || r.recorded_soil.undecodable > 0; }

}  // namespace

std::string identified_soil_text(const Result& r) {
  if (!shows_soil(r)) return "";
  std::string t = "  identified soil (SOIL_ESTIMATE frames as a reader of the bus decodes them; docs/identifier.md):\n";
  char buf[320];
  std::snprintf(buf, sizeof buf, "    configured: phi = %.2f deg, C = %.0f Pa, mu_gg = %.2f, C' = %.0f Pa (Table 7)%s\n",
                deg(r.configured_soil.friction_angle), r.configured_soil.cohesion, r.configured_soil.grain_friction,
                r.configured_bulk_cohesion, " (at the start; PARAM sets may change it)");
  t += buf;
  if (r.identifier_on)
    t += r.replayed_soil.frames > 0 ? soil_line("replayed node", r.replayed_soil)
                                    : "    replayed node: no SOIL_ESTIMATE (no MEASURED_FORCE paired with a fresh DEPTH)\n";
  else
    t += "    replayed node: identifier off (node.identifier.enabled = false in its configuration)\n";
  if (r.recorded_soil.frames > 0) t += soil_line("recorded (the live node's)", r.recorded_soil);
  if (r.recorded_soil.undecodable > 0 || r.replayed_soil.undecodable > 0) {
    std::snprintf(buf, sizeof buf, "    SOIL_ESTIMATE frames that do not decode: %ld recorded, %ld replayed\n",
                  r.recorded_soil.undecodable, r.replayed_soil.undecodable);
    t += buf;
  }
  return t;
}

Comparison compare(const Result& r) {
  Comparison c;
  const std::vector<double>& recorded = r.compared_recorded;
  const std::vector<double>& predicted = r.compared_predicted;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    const double e = predicted[i] - recorded[i];
    sum += e;
    sum2 += e * e;
    c.max_abs_error = std::fmax(c.max_abs_error, std::fabs(e));
  }
  c.pairs = static_cast<long>(recorded.size());
  if (c.pairs > 0) {
    c.mean_error = sum / static_cast<double>(c.pairs);
    c.rms_error = std::sqrt(sum2 / static_cast<double>(c.pairs));
  }
  const validate::Fit fit = validate::fit_through_origin(recorded, predicted);
  c.fitted = fit.ok;
  c.k = fit.k;
  c.r_squared = fit.r_squared;
  return c;
}

std::string report_text(const std::string& name, const Input& in, const Result& r, const Comparison& c) {
  std::ostringstream t;
  char buf[256];
  t << "replay of " << name << "\n";
  std::snprintf(buf, sizeof buf, "  frames in %zu, DEPTH %ld, answered %ld, dropped (no FORCE) %ld\n", in.frames.size(),
                r.depth_frames, r.answered, r.depth_frames - r.answered);
  t << buf;
  std::snprintf(buf, sizeof buf, "  DEPTH frames missed before an accepted one (its counter step; lost on the bus or rejected): %u\n",
                r.counters.lost_frames);
  t << buf;
  std::snprintf(buf, sizeof buf,
                "  rejected: crc %u, dlc %u, sequence %u, range %u; stale periods %u; not for the node's input %u"
                " (MEASURED_FORCE, recorded FORCE/STATUS)\n",
                r.counters.crc_errors, r.counters.dlc_errors, r.counters.sequence_errors, r.counters.range_errors,
                r.counters.timeouts, r.counters.ignored);
  t << buf;
  std::snprintf(buf, sizeof buf, "  FORCE flagged %ld (stale %ld); parameter sets accepted %u, rejected %u\n",
                r.flagged_forces, r.stale_forces, r.counters.param_accepted, r.counters.param_rejected);
  t << buf;
  t << "  latency in the replay: 0 us on the virtual clock (FORCE in the same iteration as its DEPTH)\n";
  const LatencyStats& rl = r.recorded_latency;
  if (rl.answered > 0) {
    std::snprintf(buf, sizeof buf, "  latency in the recording (%ld of %ld DEPTH answered): p50 %.0f us, p99 %.0f us, max %.0f us\n",
                  rl.answered, rl.depth_frames, rl.p50_us, rl.p99_us, rl.max_us);
    t << buf;
  }
  if (c.pairs > 0) {
    std::snprintf(buf, sizeof buf,
                  "  against the recording (%ld pairs): mean error %.3f N, RMS %.3f N, max |error| %.3f N, k %.4f, R2 %.4f\n",
                  c.pairs, c.mean_error, c.rms_error, c.max_abs_error, c.k, c.r_squared);
    t << buf;
  } else {
    t << "  no recorded forces in the input (no MEASURED_FORCE frames or DEM samples)\n";
  }
  if (in.discontinuities > 0 || r.clock_jumps > 0) {
    std::snprintf(buf, sizeof buf, "  timestamp discontinuities: %ld in the input (resynchronised, see below), %ld more "
                  "gaps jumped by the clock\n", in.discontinuities, r.clock_jumps);
    t << buf;
  }
  t << identified_soil_text(r);
  if (r.stopped) t << "  STOPPED EARLY: an output could not be written\n";
  std::snprintf(buf, sizeof buf, "  input: %ld comment lines, %ld DROPCOUNT lines, %ld frames on unknown ids, %zu problems%s\n",
                in.comment_lines, in.dropcount_lines, in.unknown_id_frames, in.issues.size(),
                in.complete ? "" : " (stopped at the first: --on-error fatal)");
  t << buf;
  for (const InputIssue& i : in.issues) t << "    " << i.where << ": " << i.what << "\n";
  if (!in.dem.run_id.empty()) {
    std::snprintf(buf, sizeof buf, "  DEM run '%s' replayed; %ld samples of other runs in the log skipped (--run picks one)\n",
                  in.dem.run_id.c_str(), in.other_run_samples);
    t << buf;
  }
  return t.str();
}

std::string report_json(const std::string& name, const Input& in, const Result& r, const Comparison& c) {
  nlohmann::json j;
  j["input"] = name;
  j["frames_in"] = in.frames.size();
  j["depth_frames"] = r.depth_frames;
  j["answered"] = r.answered;
  j["dropped"] = r.depth_frames - r.answered;
  j["flagged_forces"] = r.flagged_forces;
  j["stale_forces"] = r.stale_forces;
  j["rejected"] = {{"crc", r.counters.crc_errors}, {"dlc", r.counters.dlc_errors},
                   {"sequence", r.counters.sequence_errors}, {"range", r.counters.range_errors}};
  j["lost_frames"] = r.counters.lost_frames;
  j["discontinuities"] = in.discontinuities;
  j["clock_jumps"] = r.clock_jumps;
  j["stale_periods"] = r.counters.timeouts;
  j["ignored_ids"] = r.counters.ignored;
  j["param_sets"] = {{"accepted", r.counters.param_accepted}, {"rejected", r.counters.param_rejected}};
  j["latency_us"] = 0;  // virtual clock
  j["recorded_latency_us"] = {{"answered", r.recorded_latency.answered}, {"depth_frames", r.recorded_latency.depth_frames},
                              {"p50", r.recorded_latency.p50_us}, {"p99", r.recorded_latency.p99_us},
                              {"max", r.recorded_latency.max_us}};
  j["unknown_id_frames"] = in.unknown_id_frames;
  j["dem_run"] = in.dem.run_id;
  j["other_run_samples"] = in.other_run_samples;
  j["comment_lines"] = in.comment_lines;
  j["dropcount_lines"] = in.dropcount_lines;
  j["comparison"] = {{"pairs", c.pairs},         {"mean_error_N", c.mean_error}, {"rms_error_N", c.rms_error},
                     {"max_abs_error_N", c.max_abs_error}, {"k", c.k}, {"r_squared", c.r_squared},
                     {"fitted", c.fitted}};
  j["input_problems"] = nlohmann::json::array();
  for (const InputIssue& i : in.issues) j["input_problems"].push_back({{"where", i.where}, {"what", i.what}});
  j["input_complete"] = in.complete;
  if (shows_soil(r))
    j["identified_soil"] = {{"identifier_on", r.identifier_on},
                            {"configured",
                             {{"phi_deg", deg(r.configured_soil.friction_angle)},
                              {"cohesion_Pa", r.configured_soil.cohesion},
                              {"bulk_cohesion_Pa", r.configured_bulk_cohesion}}},
                            {"replayed", soil_json(r.replayed_soil)},
                            {"recorded", soil_json(r.recorded_soil)}};
  return j.dump(2) + "\n";
}

std::string bus_candump(const Result& r) {
  std::string out;
  for (const can::LogFrame& f : r.bus) out += can::format_candump_line(f) + "\n";
  return out;
}

int encode_estimate(const Pair& p, std::uint8_t* buf, int size) {
  malt_rt::force_estimate_t m{};
  m.utime = p.time;
  m.depth = p.depth;
  m.force = p.predicted;
  m.status = static_cast<std::int8_t>(p.status);
  return m.encode(buf, 0, size);
}

bool write_estimates_lcm(const Result& r, const std::string& path, std::string& error) {
  lcmlog::EventLogWriter w;
  if (!w.open(path)) {
    error = w.error();
    return false;
  }
  std::uint8_t buf[256];
  for (const Pair& p : r.pairs) {
    const int n = encode_estimate(p, buf, sizeof buf);
    if (n < 0 || !w.write(p.time, channels::force_estimate, buf, static_cast<std::size_t>(n))) {
      error = "cannot write " + path + (w.error().empty() ? "" : ": " + w.error());
      return false;
    }
  }
  if (!w.commit()) {
    error = w.error();
    return false;
  }
  return true;
}

std::string pair_csv_line(const Pair& p) {
  // Seconds with all six microsecond digits (epoch times need 16 digits).
  char time[32];
  std::snprintf(time, sizeof time, "%lld.%06lld", static_cast<long long>(p.time / 1000000),
                static_cast<long long>(p.time % 1000000));
  std::ostringstream csv;
  csv.precision(10);
  csv << time << ',' << p.depth << ',' << p.recorded << ',' << p.predicted << ',' << int(p.status) << '\n';
  return csv.str();
}

std::string pairs_csv(const Result& r) {
  std::string csv = kPairsCsvHeader;
  for (const Pair& p : r.pairs) csv += pair_csv_line(p);
  return csv;
}

}  // namespace malt::replay
