#include "liggghts/liggghts_log.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace malt::sim {
namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// A thermo line starts with two integers (step, atoms): the deck's
// thermo_style puts them first in every phase.
bool thermo_line(const std::string& line, long& step, long& atoms) {
  std::istringstream in(line);
  std::string a, b;
  if (!(in >> a >> b)) return false;
  char* end = nullptr;
  const long s = std::strtol(a.c_str(), &end, 10);
  if (*end != '\0') return false;
  const long n = std::strtol(b.c_str(), &end, 10);
  if (*end != '\0') return false;
  step = s;
  atoms = n;
  return true;
}

}  // namespace

void LiggghtsLog::feed(const std::string& line) {
  if (starts_with(line, "LIGGGHTS (Version ")) {
    const std::size_t from = std::strlen("LIGGGHTS (Version ");
    const std::size_t comma = line.find(',', from);
    version = line.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (!version.empty() && version.back() == ')') version.pop_back();
    return;
  }
  if (starts_with(line, "ERROR")) {
    errors.push_back(line);
    return;
  }
  if (starts_with(line, "MALT phase ")) {
    phase = line.substr(std::strlen("MALT phase "));
    return;
  }
  if (starts_with(line, "MALT done")) {
    done = true;
    return;
  }
  double psi = 0, h = 0;
  if (std::sscanf(line.c_str(), "MALT bed: psi = %lf, surface = %lf m", &psi, &h) == 2) {
    bed_measured = true;
    packing = psi;
    surface = h;
    return;
  }
  long s = 0, n = 0;
  if (thermo_line(line, s, n)) {
    step = s;
    atoms = n;
  }
}

bool GrowingFile::new_lines(std::vector<std::string>& lines, std::string& error) {
  lines.clear();
  std::ifstream in(path_, std::ios::binary);
  if (!in) return true;  // not written yet
  in.seekg(0, std::ios::end);
  const long long size = static_cast<long long>(in.tellg());
  if (size < offset_) {  // truncated under us: read it again from the start
    offset_ = 0;
    partial_.clear();
  }
  if (size == offset_) return true;
  in.seekg(offset_);
  std::string chunk(static_cast<std::size_t>(size - offset_), '\0');
  if (!in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()))) {
    error = path_ + ": cannot read";
    return false;
  }
  offset_ = size;
  std::string text = partial_ + chunk;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    std::string line = text.substr(start, nl - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  partial_ = text.substr(start);
  return true;
}

}  // namespace malt::sim
