#include "validate/validator.hpp"

#include <cmath>
#include <cstdio>

#include "fields/input_fields.hpp"

#include "run_header_model.hpp"

namespace malt::validate {

const char* variant_name(Variant v) { return v == Variant::unmodified ? "unmodified" : "modified"; }

ForcePairs force_pairs(const Run& run, Variant variant, Diagnostics* diagnostics) {
  const auto& h = run.header;
  Soil soil;
  Intruder tool;
  model_inputs(h, soil, tool);
  ForcePairs p;
  const Options options = variant == Variant::unmodified ? Options::unmodified() : Options::modified(failure_mode_of(h));
  Modeld model;
  const ConfigResult cfg = Modeld::configure(soil, tool, options, model);
  if (!cfg.ok()) {
    p.message = "header rejected by the model: " + fields::rejection(cfg, soil, tool, options);
    return p;
  }
  for (const Sample& s : run.samples) {
    if (s.depth <= 0) continue;
    const ForceResult<double> f = model.force(s.depth);
    if (is_error(f.status)) {
      if (diagnostics != nullptr)
        diagnostics->note("sample_rejected", "run '" + h.run_id + "' sample " + std::to_string(s.index) + ": depth " +
                                                 status_name(f.status));
      continue;
    }
    p.depth.push_back(s.depth);
    p.dem.push_back(s.force_z);
    p.model.push_back(f.force);
  }
  p.ok = true;
  return p;
}

std::string engine_substitutes(const std::string& engine) {
  const std::string key = "substitutes: ";
  const std::size_t at = engine.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  const std::size_t end = engine.find(')', from);
  return engine.substr(from, end == std::string::npos ? std::string::npos : end - from);
}

std::vector<RunResult> validate_run(const Run& run, Diagnostics& diagnostics) {
  const auto& h = run.header;
  Soil soil;
  Intruder tool;
  model_inputs(h, soil, tool);
  std::vector<RunResult> out;
  // A run that never ended (truncated log, crashed engine) or ended badly
  // covers an unknown part of the penetration: its k would be misleading.
  std::string incomplete;
  if (!run.ended) incomplete = "incomplete run: no end message";
  else if (run.end_status != 0) incomplete = "run ended with status " + std::to_string(run.end_status);
  for (Variant variant : {Variant::unmodified, Variant::modified}) {
    RunResult r;
    r.run_id = h.run_id;
    r.bed_type = h.bed_type;
    r.cohesive = h.cohesion > 0;
    r.shape = tool.shape;
    r.tip_half_angle_deg = h.tip_half_angle / limits::deg;
    r.interface_friction = h.interface_friction;
    r.variant = variant;
    r.substitutes = engine_substitutes(h.engine);
    const ForcePairs pairs = force_pairs(run, variant, &diagnostics);
    if (!pairs.ok) {
      r.message = pairs.message;
      diagnostics.note("header_rejected", "run '" + h.run_id + "': " + r.message);
      out.push_back(r);
      break;  // same inputs: the other variant would fail the same way
    }
    r.fit = fit_through_origin(pairs.dem, pairs.model);
    r.ok = r.fit.ok && incomplete.empty();
    if (!incomplete.empty()) {
      r.message = incomplete + " (k over the received samples: " + std::to_string(r.fit.k) + ")";
    } else if (!r.ok) {
      r.message = "fewer than 2 usable samples, or zero DEM force";
      diagnostics.note("run_not_fitted", "run '" + h.run_id + "' (" + variant_name(variant) + "): " + r.message);
    }
    out.push_back(r);
  }
  return out;
}

Summary summarize(const std::vector<RunResult>& results, Variant variant) {
  Summary s;
  s.variant = variant;
  double sum = 0, sum2 = 0;
  for (const RunResult& r : results) {
    if (!r.ok || r.variant != variant) continue;
    const double d = std::fabs(r.fit.k - 1.0);
    sum += d;
    sum2 += d * d;
    ++s.runs;
  }
  if (s.runs > 0) s.mean_abs_k_minus_1 = sum / static_cast<double>(s.runs);
  if (s.runs > 1) {
    const double n = static_cast<double>(s.runs);
    s.std_abs_k_minus_1 = std::sqrt(std::fmax(0.0, (sum2 - n * s.mean_abs_k_minus_1 * s.mean_abs_k_minus_1) / (n - 1)));
  }
  return s;
}

std::string summary_text(const Summary& s, const char* plus_minus) {
  if (s.runs == 0) return "no runs";
  char buf[96];
  if (s.runs == 1)
    std::snprintf(buf, sizeof buf, "%.3f %s n/a over 1 run", s.mean_abs_k_minus_1, plus_minus);
  else
    std::snprintf(buf, sizeof buf, "%.3f %s %.3f over %zu runs", s.mean_abs_k_minus_1, plus_minus, s.std_abs_k_minus_1,
                  s.runs);
  return buf;
}

}  // namespace malt::validate
