#include "io/run_log.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

#include "atomic_file.hpp"
#include "channels.hpp"
#include "io/phase_costs_output.hpp"
#include "io/run_messages.hpp"
#include "io/strain_rate_output.hpp"
#include "lcmlog/event_log.hpp"

namespace malt::sim {
namespace {

template <typename Msg>
bool log_message(lcmlog::EventLogWriter& w, std::int64_t utime, const char* channel, const Msg& m) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  if (m.encode(buf.data(), 0, static_cast<int>(buf.size())) < 0) return false;
  return w.write(utime, channel, buf.data(), buf.size());
}

}  // namespace

bool write_results(const PenetrationRun& run, const std::string& dir, int status, double wall,
                   const std::string& message, std::string& error, const std::string& engine) {
  lcmlog::EventLogWriter log;
  if (!log.open(dir + "/run.lcm")) {
    error = log.error();
    return false;
  }
  auto header = run_header(run);
  header.engine = engine;
  bool ok = log_message(log, header.utime, channels::dem_header, header);
  std::ostringstream csv;
  csv << "time_s,depth_m,force_z_N,force_x_N,force_y_N\n";
  csv.precision(10);
  int index = 0;
  for (const Sample& s : run.state().samples) {
    const auto m = run_sample(run, s, index++);
    ok = ok && log_message(log, m.utime, channels::dem_sample, m);
    csv << s.time << ',' << s.depth << ',' << s.force.z() << ',' << s.force.x() << ',' << s.force.y() << '\n';
  }
  for (const StrainRateWindow& w : run.state().strain.done) {
    const auto m = strain_rate_message(run, w);
    ok = ok && log_message(log, m.utime, channels::dem_strain_rate, m);
  }
  const auto end = run_end(run, status, wall, message);
  ok = ok && log_message(log, end.utime, channels::dem_end, end);
  if (!ok || !log.commit()) {
    error = log.error().empty() ? dir + "/run.lcm: encode failed" : log.error();  // it names the file and the reason
    return false;
  }
  const std::string text = csv.str();
  return write_file_atomically(
             dir + "/samples.csv", [&](std::ostream& out, std::string&) { return static_cast<bool>(out << text); },
             error) &&
         write_strain_rate_json(run, dir, error) &&
         write_phase_costs_json(run, dir, run.world().threads(), error);
}


}  // namespace malt::sim
