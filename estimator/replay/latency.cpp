#include "replay/latency.hpp"

#include <algorithm>
#include <cmath>

namespace malt::replay {
namespace {
bool is(const can::IdConfig& ids, can::Message m, const can::Frame& f) {
  if (f.extended != ids.j1939) return false;
  const std::uint32_t id = can::id_of(ids, m);
  return ids.j1939 ? can::pgn_of(id) == can::pgn_of(f.id) : id == f.id;
}
double percentile(const std::vector<double>& sorted, double q) {
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size()))) - 1;
  return sorted[std::min(i, sorted.size() - 1)];
}
}  // namespace

LatencyStats depth_to_force_latency(const std::vector<can::LogFrame>& bus, const can::IdConfig& ids) {
  LatencyStats s;
  std::vector<double> lat;
  bool waiting = false;
  can::Micros depth_time = 0;
  for (const can::LogFrame& f : bus) {
    if (is(ids, can::Message::depth, f.frame)) {
      ++s.depth_frames;
      waiting = true;
      depth_time = f.time;
    } else if (waiting && is(ids, can::Message::force, f.frame)) {
      lat.push_back(static_cast<double>(f.time - depth_time));
      waiting = false;
    }
  }
  s.answered = static_cast<long>(lat.size());
  if (lat.empty()) return s;
  std::sort(lat.begin(), lat.end());
  s.p50_us = percentile(lat, 0.50);
  s.p99_us = percentile(lat, 0.99);
  s.max_us = lat.back();
  return s;
}

}  // namespace malt::replay
