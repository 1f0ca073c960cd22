#include "replay/replay_input.hpp"

#include <cstdio>
#include <fstream>
#include <set>

#include "can/codec.hpp"
#include "channels.hpp"
#include "input_file.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/dem_run_header_t.hpp"
#include "malt_rt/penetration_sample_t.hpp"
#include "replay/timeline.hpp"
#include "run_header_model.hpp"

namespace malt::replay {

bool is_node_frame(const can::IdConfig& ids, const can::Frame& f) {
  if (f.extended != ids.j1939) return false;
  for (can::Message m : {can::Message::depth, can::Message::force, can::Message::status, can::Message::param,
                         can::Message::measured_force, can::Message::soil_estimate}) {
    const std::uint32_t id = can::id_of(ids, m);
    if (ids.j1939 ? can::pgn_of(id) == can::pgn_of(f.id) : id == f.id) return true;
  }
  return false;
}

bool read_candump(const std::string& path, const can::IdConfig& ids, OnError policy, Input& out,
                  std::string& error, can::Micros max_gap) {
  // Read once, line by line: a FIFO will do.
  if (!check_input_file(path, "candump log", InputKind::file_or_fifo, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::string line, why;
  long number = 0;
  Timeline clock(max_gap);
  std::set<std::uint32_t> unknown;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number);
    if (line.find("DROPCOUNT") != std::string::npos) {
      ++out.dropcount_lines;
      continue;
    }
    can::LogFrame f;
    const can::LineKind kind = can::parse_candump_line(line, f, why);
    if (kind == can::LineKind::blank_or_comment) {
      ++out.comment_lines;
      continue;
    }
    Timeline::Verdict when = Timeline::Verdict::in_order;
    if (kind == can::LineKind::frame) when = clock.place(f.time, f.time);
    if (kind == can::LineKind::error || when == Timeline::Verdict::backwards ||
        when == Timeline::Verdict::out_of_range) {
      out.issues.push_back({where, kind == can::LineKind::error          ? why
                                   : when == Timeline::Verdict::backwards ? "timestamp goes backwards; frame skipped"
                                                                          : "the replay's clock would run past its end; frame skipped"});
      if (policy == OnError::fatal) {
        out.complete = false;
        return true;
      }
      continue;
    }
    if (when == Timeline::Verdict::discontinuity) {
      ++out.discontinuities;
      out.issues.push_back({where, clock.what()});
      if (policy == OnError::fatal) {
        out.complete = false;
        return true;
      }
    }
    if (!is_node_frame(ids, f.frame)) {
      ++out.unknown_id_frames;
      if (unknown.insert(f.frame.id | (f.frame.extended ? 0x80000000U : 0U)).second) {
        char what[96];
        std::snprintf(what, sizeof what, "unknown id 0x%X (%s); skipped, and every later frame on it counted",
                      static_cast<unsigned>(f.frame.id), f.frame.extended ? "29-bit" : "11-bit");
        out.issues.push_back({where, what});
        if (policy == OnError::fatal) {
          out.complete = false;
          return true;
        }
      }
      continue;
    }
    out.frames.push_back(f);
  }
  if (!in.eof()) out.issues.push_back({path, "read error before the end of the file"});
  return true;
}

bool read_dem_lcm(const std::string& path, const can::IdConfig& ids, const std::string& run_id, OnError policy,
                  Input& out, std::string& error, can::Micros max_gap) {
  lcmlog::EventLogReader reader;
  if (!reader.open(path)) {
    error = reader.error();
    return false;
  }
  lcmlog::Event ev;
  std::uint8_t counter = 0;
  Timeline clock(max_gap);
  std::string run = run_id;
  long other_run_samples = 0;
  while (reader.next(ev)) {
    const std::string where = path + " event " + std::to_string(ev.number);
    if (ev.channel == channels::dem_header && !out.dem.present) {
      malt_rt::dem_run_header_t h;
      if (h.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) < 0) {
        ++out.damaged_headers;
        out.issues.push_back({where, "MALT_DEM_HEADER does not decode as dem_run_header_t"});
        continue;
      }
      if (!run.empty() && h.run_id != run) continue;
      run = h.run_id;
      out.dem.present = true;
      out.dem.run_id = h.run_id;
      model_inputs(h, out.dem.soil, out.dem.intruder);
      out.dem.options = Options::modified(failure_mode_of(h));
      continue;
    }
    if (ev.channel != channels::dem_sample) continue;  // run ends, others: not bus traffic
    malt_rt::penetration_sample_t s;
    if (s.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) < 0) {
      out.issues.push_back({where, "MALT_DEM_SAMPLE does not decode as penetration_sample_t"});
      if (policy == OnError::fatal) {
        out.complete = false;
        return true;
      }
      continue;
    }
    if (run.empty()) run = s.run_id;  // samples without a header: the first run seen
    if (s.run_id != run) {
      ++other_run_samples;
      continue;
    }
    can::Micros t = 0;
    const Timeline::Verdict when = s.utime >= 0 && s.utime <= can::kMaxLogSeconds * 1000000LL
                                       ? clock.place(s.utime, t)
                                       : Timeline::Verdict::out_of_range;
    if (when == Timeline::Verdict::backwards || when == Timeline::Verdict::out_of_range) {
      out.issues.push_back({where, when == Timeline::Verdict::backwards ? "sample time goes backwards; skipped"
                                                                        : "sample time out of range; skipped"});
      continue;
    }
    if (when == Timeline::Verdict::discontinuity) {
      ++out.discontinuities;
      out.issues.push_back({where, clock.what()});
    }
    can::LogFrame depth;
    depth.time = t;
    depth.interface = "dem";
    can::encode_depth(can::DepthMsg{s.depth, s.velocity, true, counter}, depth.frame);
    can::address_tx(ids, can::Message::depth, depth.frame);
    can::LogFrame measured = depth;
    can::encode_measured_force(can::MeasuredForceMsg{s.force_z < 0 ? 0.0 : s.force_z, counter}, measured.frame);
    can::address_tx(ids, can::Message::measured_force, measured.frame);
    counter = static_cast<std::uint8_t>((counter + 1) & 15);
    out.frames.push_back(measured);  // the measurement first: it is what the machine saw at that depth
    out.frames.push_back(depth);
  }
  if (!out.dem.present && !run_id.empty() && out.frames.empty()) {
    error = path + ": no run '" + run_id + "' in the log";
    return false;
  }
  if (!out.dem.present)
    out.issues.push_back({path, run.empty() ? "no DEM run in the log"
                                            : "no header for run '" + run + "': the node's configured model is used"});
  out.other_run_samples = other_run_samples;
  for (const auto& issue : reader.issues())
    out.issues.push_back({path + " byte " + std::to_string(issue.offset), issue.what});
  return true;
}

}  // namespace malt::replay
