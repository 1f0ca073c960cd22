#include "validate/sources.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>

#include "lcmlog/event_log.hpp"

namespace malt::validate {

bool read_log(const std::string& path, RunCollector& collector, std::string* error) {
  lcmlog::EventLogReader reader;
  if (!reader.open(path)) {
    if (error) *error = reader.error();
    return false;
  }
  lcmlog::Event ev;
  while (reader.next(ev)) {
    collector.on_message(ev.channel, ev.data.data(), ev.data.size(), path + " event " + std::to_string(ev.number));
  }
  for (const lcmlog::LogIssue& issue : reader.issues()) {
    collector.diagnostics().note("damaged_log", path + " at byte " + std::to_string(issue.offset) + ": " + issue.what);
  }
  return true;
}

namespace {
struct LiveHandler {
  RunCollector* collector;
  std::int64_t received{0};
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    ++received;
    collector->on_message(channel, rbuf->data, rbuf->data_size, "live " + channel + " #" + std::to_string(received));
  }
};
}  // namespace

bool listen_live(const LiveOptions& options, RunCollector& collector, std::string* error) {
  lcm::LCM bus(options.url);
  if (!bus.good()) {
    if (error) *error = "cannot open LCM URL '" + options.url + "'";
    return false;
  }
  LiveHandler handler{&collector};
  lcm::Subscription* sub = bus.subscribe(".*", &LiveHandler::handle, &handler);
  // LCM drops messages beyond a subscriber's queue (30 by default); a DEM
  // run arrives in bursts, so keep a deep queue rather than lose samples.
  if (sub != nullptr) sub->setQueueCapacity(100000);
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last = start;
  for (;;) {
    const int rc = bus.handleTimeout(100);
    const auto now = clock::now();
    if (rc > 0) last = now;
    if (rc < 0) {
      if (error) *error = "LCM receive failed on '" + options.url + "'";
      return false;
    }
    if (options.expected_runs > 0 && collector.ended_runs() >= static_cast<std::size_t>(options.expected_runs)) break;
    if (std::chrono::duration<double>(now - last).count() > options.idle_timeout_s) break;
    if (std::chrono::duration<double>(now - start).count() > options.max_time_s) break;
  }
  return true;
}

}  // namespace malt::validate
