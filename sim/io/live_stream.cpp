#include "io/live_stream.hpp"

#include <lcm/lcm-cpp.hpp>

#include "channels.hpp"
#include "io/run_messages.hpp"
#include "io/strain_rate_output.hpp"

namespace malt::sim {

LiveStream::LiveStream() = default;
LiveStream::~LiveStream() = default;

bool LiveStream::open(const std::string& url, const std::string& engine) {
  engine_ = engine;
  if (url.empty()) return true;
  bus_ = std::make_unique<lcm::LCM>(url);
  return bus_->good();
}

void LiveStream::sample(const PenetrationRun& run, const Sample& s) {
  if (!bus_) return;
  header(run);
  const auto m = run_sample(run, s, static_cast<int>(run.state().samples.size()) - 1);
  bus_->publish(channels::dem_sample, &m);
}

void LiveStream::strain_rate(const PenetrationRun& run, const StrainRateWindow& w) {
  if (!bus_) return;
  header(run);
  const auto m = strain_rate_message(run, w);
  bus_->publish(channels::dem_strain_rate, &m);
}

void LiveStream::end(const PenetrationRun& run, int status, double wall, const std::string& message) {
  if (!bus_) return;
  header(run);
  const auto e = run_end(run, status, wall, message);
  bus_->publish(channels::dem_end, &e);
}

void LiveStream::header(const PenetrationRun& run) {
  if (header_sent_) return;
  auto h = run_header(run);
  h.engine = engine_;
  bus_->publish(channels::dem_header, &h);
  header_sent_ = true;
}

}  // namespace malt::sim
