#include "study/study_log.hpp"

#include <cstring>

#include "channels.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/dem_run_end_t.hpp"
#include "malt_rt/dem_run_header_t.hpp"

namespace malt::sim {

RunOutcome read_run_outcome(const std::string& path) {
  RunOutcome r;
  lcmlog::EventLogReader log;
  if (!log.open(path)) return r;
  lcmlog::Event e;
  while (log.next(e)) {
    const int size = static_cast<int>(e.data.size());
    if (e.channel == channels::dem_header) {
      malt_rt::dem_run_header_t h;
      if (h.decode(e.data.data(), 0, size) >= 0) r.particles = static_cast<long>(h.particle_count);
    } else if (e.channel == channels::dem_end) {
      malt_rt::dem_run_end_t end;
      if (end.decode(e.data.data(), 0, size) < 0) continue;
      r.found = true;
      r.status = end.status;
      r.wall_time = end.wall_time;
      r.samples = end.samples_sent;
      r.message = end.message;
    }
  }
  return r;
}

bool merge_run_logs(const std::vector<std::string>& logs, const std::string& out, std::string& error) {
  lcmlog::EventLogWriter w;
  if (!w.open(out)) {
    error = w.error();
    return false;
  }
  for (const std::string& path : logs) {
    lcmlog::EventLogReader r;
    if (!r.open(path)) {
      error = r.error();
      return false;
    }
    lcmlog::Event e;
    while (r.next(e))
      if (!w.write(e.utime, e.channel, e.data.data(), e.data.size())) {
        error = w.error();
        return false;
      }
    if (!r.issues().empty()) {
      error = path + ": damaged at byte " + std::to_string(r.issues().front().offset) + ": " + r.issues().front().what;
      return false;
    }
  }
  if (!w.commit()) {
    error = w.error();
    return false;
  }
  return true;
}

}  // namespace malt::sim
