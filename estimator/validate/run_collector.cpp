#include "validate/run_collector.hpp"

#include <algorithm>
#include <cmath>

#include "channels.hpp"

namespace malt::validate {
namespace {

template <typename Msg>
bool decode(Msg& msg, const void* data, std::size_t size) {
  if (size > static_cast<std::size_t>(INT32_MAX)) return false;
  const int n = msg.decode(data, 0, static_cast<int>(size));
  return n >= 0 && static_cast<std::size_t>(n) == size;
}

}  // namespace

void RunCollector::on_message(const std::string& channel, const void* data, std::size_t size,
                              const std::string& where) {
  if (channel == channels::dem_header) {
    malt_rt::dem_run_header_t h;
    if (!decode(h, data, size)) {
      diagnostics_.note("corrupt_or_foreign_message", where + ": " + channel +
                                                          " does not decode as dem_run_header_t (wrong type, "
                                                          "fingerprint or truncated)");
      return;
    }
    on_header(h, where);
  } else if (channel == channels::dem_sample) {
    malt_rt::penetration_sample_t s;
    if (!decode(s, data, size)) {
      diagnostics_.note("corrupt_or_foreign_message", where + ": " + channel + " does not decode as penetration_sample_t");
      return;
    }
    on_sample(s, where);
  } else if (channel == channels::dem_end) {
    malt_rt::dem_run_end_t e;
    if (!decode(e, data, size)) {
      diagnostics_.note("corrupt_or_foreign_message", where + ": " + channel + " does not decode as dem_run_end_t");
      return;
    }
    on_end(e, where);
  } else if (channel == channels::validation || channel == channels::force_estimate) {
    // Our own outputs on the same bus: not input, not an error.
  } else {
    diagnostics_.note("unknown_channel", where + ": channel '" + channel.substr(0, 64) + "' ignored");
  }
}

void RunCollector::on_header(const malt_rt::dem_run_header_t& h, const std::string& where) {
  if (runs_.count(h.run_id) != 0) {
    diagnostics_.note("duplicate_header", where + ": run '" + h.run_id + "' has a second header; the first is kept");
    return;
  }
  Run run;
  run.header = h;
  runs_.emplace(h.run_id, std::move(run));
  order_.push_back(h.run_id);
}

void RunCollector::on_sample(const malt_rt::penetration_sample_t& s, const std::string& where) {
  const auto it = runs_.find(s.run_id);
  if (it == runs_.end()) {
    diagnostics_.note("sample_without_header", where + ": sample " + std::to_string(s.index) + " of unknown run '" +
                                                   s.run_id + "' dropped");
    return;
  }
  if (it->second.ended) {
    diagnostics_.note("sample_after_end", where + ": sample " + std::to_string(s.index) + " of run '" + s.run_id +
                                              "' after its end message dropped");
    return;
  }
  if (!std::isfinite(s.depth) || !std::isfinite(s.force_z)) {
    diagnostics_.note("non_finite_sample", where + ": sample " + std::to_string(s.index) + " of run '" + s.run_id +
                                               "' has NaN/Inf depth or force; dropped");
    return;
  }
  auto& seen = seen_[s.run_id];
  if (seen.count(s.index) != 0) {
    diagnostics_.note("duplicate_sample", where + ": sample " + std::to_string(s.index) + " of run '" + s.run_id +
                                              "' repeated; the first is kept");
    return;
  }
  if (!seen.empty() && s.index < seen.rbegin()->first) {
    diagnostics_.note("out_of_order_sample", where + ": sample " + std::to_string(s.index) + " of run '" + s.run_id +
                                                 "' arrived after " + std::to_string(seen.rbegin()->first) +
                                                 "; placed by index");
  }
  seen[s.index] = true;
  it->second.samples.push_back(Sample{s.index, s.utime, s.depth, s.force_z});
}

void RunCollector::on_end(const malt_rt::dem_run_end_t& e, const std::string& where) {
  const auto it = runs_.find(e.run_id);
  if (it == runs_.end()) {
    diagnostics_.note("end_without_header", where + ": end of unknown run '" + e.run_id + "'");
    return;
  }
  if (it->second.ended) {
    diagnostics_.note("duplicate_end", where + ": run '" + e.run_id + "' ended twice");
    return;
  }
  it->second.ended = true;
  it->second.end_status = e.status;
  it->second.samples_sent = e.samples_sent;
}

void RunCollector::finish() {
  for (auto& kv : runs_) {
    Run& run = kv.second;
    std::sort(run.samples.begin(), run.samples.end(), [](const Sample& a, const Sample& b) { return a.index < b.index; });
    if (!run.ended) {
      diagnostics_.note("run_without_end", "run '" + kv.first + "' has no end message (" +
                                               std::to_string(run.samples.size()) + " samples received)");
    } else if (run.samples_sent >= 0 && static_cast<std::size_t>(run.samples_sent) != run.samples.size()) {
      diagnostics_.note("samples_missing", "run '" + kv.first + "': " + std::to_string(run.samples_sent) +
                                               " samples sent, " + std::to_string(run.samples.size()) + " usable");
    }
  }
}

std::vector<const Run*> RunCollector::runs() const {
  std::vector<const Run*> out;
  for (const std::string& id : order_) out.push_back(&runs_.at(id));
  return out;
}

std::size_t RunCollector::ended_runs() const {
  std::size_t n = 0;
  for (const auto& kv : runs_) n += kv.second.ended ? 1 : 0;
  return n;
}

}  // namespace malt::validate
