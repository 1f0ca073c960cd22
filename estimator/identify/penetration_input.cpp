#include "identify/penetration_input.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sys/stat.h>

#include "can/candump.hpp"
#include "can/codec.hpp"
#include "input_file.hpp"
#include "lcmlog/event_log.hpp"
#include "validate/run_collector.hpp"
#include "validate/sources.hpp"

namespace malt::identify {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// One CSV row: "depth_m,force_N" (more columns ignored). False on a row
/// that is not two numbers.
bool parse_csv_row(const std::string& line, double& z, double& f) {
  const char* p = line.c_str();
  char* end = nullptr;
  z = std::strtod(p, &end);
  if (end == p) return false;
  while (*end == ' ' || *end == '\t') ++end;
  if (*end != ',') return false;
  p = end + 1;
  f = std::strtod(p, &end);
  if (end == p) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0' || *end == ',';
}

bool read_csv(const std::string& path, PenetrationInput& out, std::string& error) {
  std::string content;
  if (!read_input_file(path, "CSV file", InputKind::file_or_fifo, content, error)) return false;
  PenetrationRun run;
  run.name = path;
  std::size_t begin = 0;
  long line_no = 0;
  while (begin < content.size()) {
    std::size_t end = content.find('\n', begin);
    if (end == std::string::npos) end = content.size();
    const std::string line = content.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    double z = 0, f = 0;
    if (!parse_csv_row(line, z, f)) {
      if (run.samples.empty() && line_no == 1) continue;  // a header
      out.issues.push_back({path + ":" + std::to_string(line_no), "not 'depth_m,force_N': " + line});
      continue;
    }
    run.samples.push_back(Sample{z, f, line_no});
  }
  out.runs.push_back(std::move(run));
  return true;
}

// The node's pairing (node_core.cpp, on_measured_force): a MEASURED_FORCE
// belongs to the last DEPTH, while that is fresh. Frames that do not decode
// (CRC, DLC, not available) are named by their line and skipped.
bool read_candump(const std::string& path, const CandumpSettings& settings, PenetrationInput& out,
                  std::string& error) {
  if (!check_input_file(path, "candump log", InputKind::file_or_fifo, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  PenetrationRun run;
  run.name = path;
  std::string line, why;
  long line_no = 0;
  bool have_depth = false;
  double depth = 0;
  can::Micros depth_time = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no);
    if (line.find("DROPCOUNT") != std::string::npos) continue;
    can::LogFrame f;
    const can::LineKind kind = can::parse_candump_line(line, f, why);
    if (kind == can::LineKind::blank_or_comment) continue;
    if (kind == can::LineKind::error) {
      out.issues.push_back({where, why + (in.eof() ? " (the log's last line: truncated?)" : "")});
      continue;
    }
    const auto message = can::classify_rx(settings.ids, f.frame);
    if (message && *message == can::Message::depth) {
      can::DepthMsg m;
      const can::DecodeError e = can::decode_depth(f.frame, m);
      if (e != can::DecodeError::none) {
        out.issues.push_back({where, std::string("DEPTH does not decode (") + can::decode_error_name(e) + "); skipped"});
        continue;
      }
      have_depth = true;
      depth = m.depth;
      depth_time = f.time;
      continue;
    }
    if (!can::is_measured_force(settings.ids, f.frame)) {
      ++out.ignored_frames;
      continue;
    }
    can::MeasuredForceMsg m;
    const can::DecodeError e = can::decode_measured_force(f.frame, m);
    if (e != can::DecodeError::none) {
      out.issues.push_back(
          {where, std::string("MEASURED_FORCE does not decode (") + can::decode_error_name(e) + "); skipped"});
      continue;
    }
    if (!have_depth || f.time - depth_time > settings.depth_timeout || f.time < depth_time) {
      ++out.unpaired_forces;  // the node counts these too (measured_unpaired): not damage
      continue;
    }
    run.samples.push_back(Sample{depth, m.force, line_no});
  }
  if (!in.eof()) out.issues.push_back({path, "read error before the end of the file"});
  out.runs.push_back(std::move(run));
  return true;
}

// The validator's reading (validate/run_collector): samples filed under
// their run's header, sorted by index; damage and gaps are its diagnostics.
bool read_dem_lcm(const std::string& path, PenetrationInput& out, std::string& error) {
  validate::RunCollector collector;
  if (!validate::read_log(path, collector, &error)) return false;
  collector.finish();
  for (const validate::Run* r : collector.runs()) {
    PenetrationRun run;
    run.name = r->header.run_id;
    run.has_header = true;
    run.header = r->header;
    run.samples.reserve(r->samples.size());
    for (const validate::Sample& s : r->samples) run.samples.push_back(Sample{s.depth, s.force_z, s.index});
    out.runs.push_back(std::move(run));
  }
  // Other channels (a run's strain-rate field, say) are not damage: counted.
  const std::string other = "unknown_channel: ";
  std::int64_t listed = 0;
  for (const std::string& m : collector.diagnostics().messages()) {
    ++listed;
    if (m.compare(0, other.size(), other) != 0) out.issues.push_back({"", m});
  }
  out.other_channel_events = collector.diagnostics().count("unknown_channel");
  const std::int64_t unlisted = collector.diagnostics().total() - listed;
  if (unlisted > 0) out.issues.push_back({path, std::to_string(unlisted) + " more problems (counted, not listed)"});
  return true;
}

}  // namespace

const char* format_name(InputFormat f) {
  switch (f) {
    case InputFormat::csv: return "CSV";
    case InputFormat::candump: return "candump log";
    case InputFormat::dem_lcm: return "DEM LCM log";
  }
  return "?";
}

bool detect_format(const std::string& path, InputFormat& out, std::string& error) {
  if (ends_with(path, ".lcm")) {
    out = InputFormat::dem_lcm;
    return true;
  }
  if (!check_input_file(path, "input", InputKind::file_or_fifo, error)) return false;
  // A FIFO can be read once only: it is CSV unless named .lcm (as before).
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) {
    out = InputFormat::csv;
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  unsigned char magic[4] = {};
  in.read(reinterpret_cast<char*>(magic), 4);
  const std::uint32_t word = (std::uint32_t{magic[0]} << 24) | (std::uint32_t{magic[1]} << 16) |
                             (std::uint32_t{magic[2]} << 8) | std::uint32_t{magic[3]};
  if (in.gcount() == 4 && word == lcmlog::kSyncWord) {
    out = InputFormat::dem_lcm;
    return true;
  }
  in.clear();
  in.seekg(0);
  std::string line;
  for (int n = 0; n < 50 && std::getline(in, line); ++n) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[first] == ';') continue;
    out = line[first] == '(' ? InputFormat::candump : InputFormat::csv;
    return true;
  }
  out = InputFormat::csv;
  return true;
}

std::string PenetrationInput::where(const PenetrationRun& run, const Sample& s) const {
  if (format == InputFormat::dem_lcm) return path + ": run '" + run.name + "' sample " + std::to_string(s.place);
  return path + ":" + std::to_string(s.place);
}

bool read_penetration_input(const std::string& path, const CandumpSettings& candump, PenetrationInput& out,
                            std::string& error) {
  out = PenetrationInput{};
  out.path = path;
  if (!detect_format(path, out.format, error)) return false;
  switch (out.format) {
    case InputFormat::csv: return read_csv(path, out, error);
    case InputFormat::candump: return read_candump(path, candump, out, error);
    case InputFormat::dem_lcm: return read_dem_lcm(path, out, error);
  }
  return false;
}

}  // namespace malt::identify
