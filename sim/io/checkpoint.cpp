#include "io/checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>
#include <vector>

#include "atomic_file.hpp"

namespace malt::sim {
namespace {

constexpr char kMagic[8] = {'M', 'A', 'L', 'T', 'C', 'K', 'P', 'T'};

/// The contact history's layout, "name:width" per part ("flag" for a
/// flag), as engine/history.hpp declares it: stored in each checkpoint, so
/// a build whose effects keep other parts refuses it by name instead of
/// misreading it.
std::string history_layout() {
  std::string layout;
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    if (!layout.empty()) layout += ',';
    layout += P::name;
    if constexpr (P::is_flag) {
      layout += ":flag";
    } else {
      layout += ":" + std::to_string(sizeof(typename P::Value) / sizeof(double));
    }
  });
  return layout;
}
static_assert(sizeof(V3<double>) == 3 * sizeof(double));
static_assert(HistoryParts::flags <= 8, "a history's flags are packed in one byte");

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

struct Out {
  std::string b;
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void vec3(const Vec3& v) {
    pod(v.x());
    pod(v.y());
    pod(v.z());
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    b += s;
  }
  void value(const V3<double>& v) {
    pod(v.x);
    pod(v.y);
    pod(v.z);
  }
  void value(double v) { pod(v); }
  /// The parts of engine/history.hpp in order, the flags packed in one byte
  /// after them (bit b: the b-th flag).
  void history(const PairHistory& h) {
    std::uint8_t flags = 0;
    unsigned bit = 0;
    HistoryParts::each([&](auto part) {
      using P = decltype(part);
      if constexpr (P::is_flag) {
        flags = static_cast<std::uint8_t>(flags | ((h.*P::member != 0 ? 1U : 0U) << bit++));
      } else {
        value(h.*P::member);
      }
    });
    pod(flags);
  }
  template <typename T, typename F>
  void list(const std::vector<T>& v, F each) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) each(x);
  }
};

struct In {
  const std::string& b;
  std::size_t at{0};
  bool ok{true};
  template <typename T>
  T pod() {
    T v{};
    if (at + sizeof v > b.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  Vec3 vec3() {
    const double x = pod<double>(), y = pod<double>(), z = pod<double>();
    return Vec3(x, y, z);
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    if (!ok || n > b.size() - at) {
      ok = false;
      return {};
    }
    std::string s = b.substr(at, n);
    at += n;
    return s;
  }
  void value(V3<double>& v) {
    v.x = pod<double>();
    v.y = pod<double>();
    v.z = pod<double>();
  }
  void value(double& v) { v = pod<double>(); }
  /// As Out::history() writes it.
  PairHistory history() {
    PairHistory h;
    HistoryParts::each([&](auto part) {
      using P = decltype(part);
      if constexpr (!P::is_flag) value(h.*P::member);
    });
    const auto flags = pod<std::uint8_t>();
    unsigned bit = 0;
    HistoryParts::each([&](auto part) {
      using P = decltype(part);
      if constexpr (P::is_flag) h.*P::member = static_cast<std::uint16_t>((flags >> bit++) & 1U);
    });
    return h;
  }
  /// A count no larger than the bytes left could hold (a corrupt count fails here).
  std::size_t count(std::size_t min_bytes_each) {
    const auto n = pod<std::uint64_t>();
    if (!ok || (min_bytes_each > 0 && n > (b.size() - at) / min_bytes_each)) {
      ok = false;
      return 0;
    }
    return static_cast<std::size_t>(n);
  }
};

/// Reads and checks the file: header, size, checksum, history layout. The
/// payload's fields after the layout start at `body`.
bool read_file(const std::string& path, std::string& payload, std::size_t& body, std::string& error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    error = path + ": cannot open the checkpoint";
    return false;
  }
  const std::string all((std::istreambuf_iterator<char>(f)), {});
  const std::size_t head = sizeof kMagic + 4 + 8;
  if (all.size() < head + 8 || std::memcmp(all.data(), kMagic, sizeof kMagic) != 0) {
    error = path + ": not a MALT-RT checkpoint (bad magic or too short)";
    return false;
  }
  std::uint32_t version;
  std::uint64_t size, sum;
  std::memcpy(&version, all.data() + 8, 4);
  std::memcpy(&size, all.data() + 12, 8);
  if (version != kCheckpointVersion) {
    error = path + ": checkpoint version " + std::to_string(version) + ", this build reads version " +
            std::to_string(kCheckpointVersion) + " only (make it again with this build)";
    return false;
  }
  if (size != all.size() - head - 8) {
    error = path + ": truncated or padded checkpoint (" + std::to_string(all.size()) + " bytes, header says " +
            std::to_string(size + head + 8) + ")";
    return false;
  }
  payload = all.substr(head, size);
  std::memcpy(&sum, all.data() + head + size, 8);
  if (sum != fnv1a(payload)) {
    error = path + ": checkpoint checksum mismatch (the file is damaged)";
    return false;
  }
  In in{payload};
  const std::string layout = in.text();
  if (!in.ok || layout != history_layout()) {
    error = path + ": the checkpoint's contact histories are laid out as '" + layout + "', this build's as '" +
            history_layout() + "'";
    return false;
  }
  body = in.at;
  return true;
}

}  // namespace

std::string checkpoint_bytes(const std::string& scene_text, const PenetrationRun& run) {
  Out o;
  o.text(history_layout());
  o.text(scene_text);
  const RunState& s = run.state();
  o.pod(static_cast<std::int32_t>(s.phase));
  o.pod(s.phase_start);
  o.pod(s.settle_min_time);
  o.pod(s.bed.packing_fraction);
  o.pod(s.bed.surface_height);
  o.pod(s.bed.max_speed);
  o.pod(s.next_sample_depth);
  o.vec3(s.force_sum);
  o.pod(s.force_steps);
  o.pod(s.next_snapshot_depth);
  o.pod(static_cast<std::uint8_t>(s.settled));
  o.list(s.samples, [&](const Sample& x) {
    o.pod(x.time);
    o.pod(x.depth);
    o.vec3(x.force);
  });
  const World& w = run.world();
  o.pod(w.time());
  o.pod(w.steps());
  const IntruderState& in = w.intruder();
  o.pod(static_cast<std::uint8_t>(in.present));
  o.vec3(in.apex);
  o.vec3(in.velocity);
  o.vec3(in.force);
  const Particles& p = w.particles();
  o.pod(static_cast<std::uint64_t>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    o.vec3(p.x[i]);
    o.vec3(p.v[i]);
    o.vec3(p.w[i]);
    o.vec3(p.f[i]);
    o.vec3(p.t[i]);
    o.pod(p.r[i]);
    o.pod(p.id[i]);
    o.history(w.histories().floor[i]);
    o.history(w.histories().intruder[i]);
    o.vec3(w.histories().x_at_build[i]);
  }
  o.list(w.neighbors().offsets(), [&](std::uint32_t x) { o.pod(x); });
  o.list(w.neighbors().entries(), [&](const NeighborEntry& e) {
    o.pod(e.j);
    o.history(e.h);
  });

  std::string file(kMagic, sizeof kMagic);
  const std::uint32_t version = kCheckpointVersion;
  const std::uint64_t size = o.b.size(), sum = fnv1a(o.b);
  file.append(reinterpret_cast<const char*>(&version), 4);
  file.append(reinterpret_cast<const char*>(&size), 8);
  file += o.b;
  file.append(reinterpret_cast<const char*>(&sum), 8);
  return file;
}

bool save_checkpoint(const std::string& path, const std::string& scene_text, const PenetrationRun& run,
                     std::string& error) {
  return write_checkpoint_bytes(path, checkpoint_bytes(scene_text, run), error);
}

bool write_checkpoint_bytes(const std::string& path, const std::string& file, std::string& error) {
  return write_file_atomically(path, file, error);
}

bool read_checkpoint_scene(const std::string& path, std::string& scene_text, std::string& error) {
  std::string payload;
  std::size_t body = 0;
  if (!read_file(path, payload, body, error)) return false;
  In in{payload, body};
  scene_text = in.text();
  if (!in.ok) error = path + ": damaged checkpoint (scene text)";
  return in.ok;
}

bool load_checkpoint(const std::string& path, PenetrationRun& run, std::string& error) {
  std::string payload;
  std::size_t body = 0;
  if (!read_file(path, payload, body, error)) return false;
  In in{payload, body};
  in.text();  // the scene: the caller built `run` from it
  RunState s;
  const auto phase = in.pod<std::int32_t>();
  if (phase < 0 || phase > 3) {
    error = path + ": unknown run phase " + std::to_string(phase);
    return false;
  }
  s.phase = static_cast<Phase>(phase);
  s.phase_start = in.pod<double>();
  s.settle_min_time = in.pod<double>();
  s.bed.packing_fraction = in.pod<double>();
  s.bed.surface_height = in.pod<double>();
  s.bed.max_speed = in.pod<double>();
  s.next_sample_depth = in.pod<double>();
  s.force_sum = in.vec3();
  s.force_steps = in.pod<long>();
  s.next_snapshot_depth = in.pod<double>();
  s.settled = in.pod<std::uint8_t>() != 0;
  const std::size_t ns = in.count(40);
  for (std::size_t k = 0; k < ns && in.ok; ++k) {
    Sample x;
    x.time = in.pod<double>();
    x.depth = in.pod<double>();
    x.force = in.vec3();
    s.samples.push_back(x);
  }
  const double time = in.pod<double>();
  const long steps = in.pod<long>();
  IntruderState intr;
  intr.present = in.pod<std::uint8_t>() != 0;
  intr.apex = in.vec3();
  intr.velocity = in.vec3();
  intr.force = in.vec3();
  const std::size_t n = in.count(8);
  World& w = run.world();
  if (!in.ok || w.particles().size() != 0) {
    error = path + (in.ok ? ": restore into a world that already has grains" : ": damaged checkpoint (header)");
    return false;
  }
  const double density = run.scene().world.material.density;
  std::vector<PairHistory> floor(n), intruder(n);
  std::vector<Vec3> at_build(n);
  Particles& p = w.particles();
  for (std::size_t i = 0; i < n && in.ok; ++i) {
    const Vec3 x = in.vec3(), v = in.vec3(), om = in.vec3(), f = in.vec3(), t = in.vec3();
    const double r = in.pod<double>();
    const auto id = in.pod<std::uint32_t>();
    p.add(x, r, density);
    p.v.back() = v;
    p.w.back() = om;
    p.f.back() = f;
    p.t.back() = t;
    p.id.back() = id;
    floor[i] = in.history();
    intruder[i] = in.history();
    at_build[i] = in.vec3();
  }
  std::vector<std::uint32_t> offsets(in.count(4));
  for (auto& x : offsets) x = in.pod<std::uint32_t>();
  std::vector<NeighborEntry> entries(in.count(4));
  for (auto& e : entries) {
    e.j = in.pod<std::uint32_t>();
    e.h = in.history();
  }
  if (!in.ok || in.at != payload.size() || offsets.size() != n + 1 || (n > 0 && offsets.back() != entries.size())) {
    error = path + ": damaged checkpoint (grains or neighbour lists)";
    return false;
  }
  for (const NeighborEntry& e : entries)
    if (e.j >= n) {
      error = path + ": damaged checkpoint (neighbour index out of range)";
      return false;
    }
  run.state() = s;
  run.apply_phase_settings();
  if (intr.present) run.world().set_intruder(run.scene().penetration.intruder, intr.apex, intr.velocity);
  run.world().intruder_state().force = intr.force;
  ParticleHistories& h = w.histories();
  h.floor = std::move(floor);
  h.intruder = std::move(intruder);
  h.x_at_build = std::move(at_build);
  w.restore_neighbors(std::move(offsets), entries);
  w.restore_clock(time, steps);
  return true;
}

}  // namespace malt::sim
