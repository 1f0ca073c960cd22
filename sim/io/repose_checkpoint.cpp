#include "io/repose_checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "atomic_file.hpp"

namespace malt::sim {
namespace {

constexpr char kMagic[8] = {'M', 'A', 'L', 'T', 'P', 'I', 'L', 'E'};
constexpr std::size_t kHead = sizeof kMagic + 4 + 8;

template <typename T>
void put(std::string& b, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct Reader {
  const std::string& b;
  std::size_t at{0};
  bool ok{true};
  template <typename T>
  T get() {
    T v{};
    if (!ok || at + sizeof v > b.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
};

/// The inner checkpoint's bytes and where the pile's part starts.
bool open_file(const std::string& all, const std::string& name, std::string& payload, std::string& inner,
               std::size_t& rest, std::uint32_t& version, std::string& error) {
  if (all.size() < kHead + 8 || std::memcmp(all.data(), kMagic, sizeof kMagic) != 0) {
    error = name + ": not a MALT-RT sand-pile checkpoint (bad magic or too short; malt-sim repose writes them)";
    return false;
  }
  std::uint64_t size, sum;
  std::memcpy(&version, all.data() + 8, 4);
  std::memcpy(&size, all.data() + 12, 8);
  if (version < 1 || version > kReposeCheckpointVersion) {
    error = name + ": sand-pile checkpoint version " + std::to_string(version) + ", this build reads versions 1 to " +
            std::to_string(kReposeCheckpointVersion);
    return false;
  }
  if (size != all.size() - kHead - 8) {
    error = name + ": truncated or padded sand-pile checkpoint";
    return false;
  }
  payload = all.substr(kHead, size);
  std::memcpy(&sum, all.data() + kHead + size, 8);
  if (sum != checkpoint_checksum(payload)) {
    error = name + ": sand-pile checkpoint checksum mismatch (the file is damaged)";
    return false;
  }
  Reader in{payload};
  const auto n = in.get<std::uint64_t>();
  if (!in.ok || n > payload.size() - in.at) {
    error = name + ": damaged sand-pile checkpoint (inner checkpoint)";
    return false;
  }
  inner = payload.substr(in.at, n);
  rest = in.at + n;
  return true;
}

}  // namespace

std::string repose_checkpoint_bytes(const std::string& scene_text, const ReposeRun& run,
                                    const std::string& output_dir) {
  std::string p;
  const std::string inner = checkpoint_bytes(scene_text, run.preparation(), output_dir);
  put(p, static_cast<std::uint64_t>(inner.size()));
  p += inner;
  const ReposeState& s = run.state();
  put(p, static_cast<std::int32_t>(s.phase));
  put(p, s.phase_start);
  put(p, s.lift_start);
  put(p, s.calm_since);
  put(p, static_cast<std::uint8_t>(s.stopped));
  put(p, s.max_speed);
  put(p, s.next_frame);
  put(p, static_cast<std::int64_t>(s.frames));
  const Walls& w = run.world().walls();
  put(p, static_cast<std::uint8_t>(w.cylinder.present));
  put(p, w.cylinder.bottom);
  put(p, w.cylinder.lift_speed);
  put(p, static_cast<std::uint8_t>(w.saucer.present));
  const ParticleHistories& h = run.world().histories();
  const std::size_t n = run.world().particles().size();
  put(p, static_cast<std::uint64_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    append_history_bytes(p, i < h.cylinder.size() ? h.cylinder[i] : PairHistory{});
    append_history_bytes(p, i < h.saucer.size() ? h.saucer[i] : PairHistory{});
  }
  const std::vector<std::uint32_t>& pinned = run.world().pinned();
  put(p, static_cast<std::uint64_t>(pinned.size()));
  for (std::uint32_t id : pinned) put(p, id);
  std::string file(kMagic, sizeof kMagic);
  const std::uint32_t version = kReposeCheckpointVersion;
  const std::uint64_t size = p.size(), sum = checkpoint_checksum(p);
  put(file, version);
  put(file, size);
  file += p;
  put(file, sum);
  return file;
}

bool save_repose_checkpoint(const std::string& path, const std::string& scene_text, const ReposeRun& run,
                            std::string& error, const std::string& output_dir) {
  return write_file_atomically(path, repose_checkpoint_bytes(scene_text, run, output_dir), error);
}

bool read_repose_checkpoint_origin(const std::string& path, CheckpointOrigin& origin, std::string& error) {
  std::string all, payload, inner;
  std::size_t rest = 0;
  std::uint32_t version = 0;
  return read_checkpoint_file(path, all, error) && open_file(all, path, payload, inner, rest, version, error) &&
         checkpoint_origin_from_bytes(inner, path + " (inner checkpoint)", origin, error);
}

bool load_repose_checkpoint(const std::string& path, ReposeRun& run, std::string& error) {
  std::string all, payload, inner;
  std::size_t rest = 0;
  std::uint32_t version = 0;
  if (!read_checkpoint_file(path, all, error) || !open_file(all, path, payload, inner, rest, version, error))
    return false;
  // The pile's part first, so that nothing is loaded from a file whose end is bad.
  Reader in{payload, rest};
  ReposeState s;
  const auto phase = in.get<std::int32_t>();
  s.phase_start = in.get<double>();
  s.lift_start = in.get<double>();
  s.calm_since = in.get<double>();
  s.stopped = in.get<std::uint8_t>() != 0;
  s.max_speed = in.get<double>();
  s.next_frame = in.get<double>();
  s.frames = static_cast<long>(in.get<std::int64_t>());
  const bool cylinder = in.get<std::uint8_t>() != 0;
  const double bottom = in.get<double>(), lift_speed = in.get<double>();
  const bool saucer = in.get<std::uint8_t>() != 0;
  const auto n = in.get<std::uint64_t>();
  std::vector<PairHistory> hc, hs;
  for (std::uint64_t i = 0; in.ok && i < n && in.at < payload.size(); ++i) {
    PairHistory a, b;
    in.ok = read_history_bytes(payload, in.at, a) && read_history_bytes(payload, in.at, b);
    hc.push_back(a);
    hs.push_back(b);
  }
  std::vector<std::uint32_t> pinned;  // version 1: none (a smooth saucer)
  if (version >= 2) {
    const auto count = in.get<std::uint64_t>();
    if (in.ok && count <= n) {
      for (std::uint64_t k = 0; in.ok && k < count; ++k) pinned.push_back(in.get<std::uint32_t>());
    } else {
      in.ok = false;
    }
  }
  auto bad = [&](const std::string& why) {
    error = path + ": " + why;
    return false;
  };
  if (!in.ok || hc.size() != n || in.at != payload.size()) return bad("damaged sand-pile checkpoint (pile state)");
  if (phase < 0 || phase > static_cast<int>(ReposePhase::done)) return bad("unknown pile phase " + std::to_string(phase));
  s.phase = static_cast<ReposePhase>(phase);
  const Walls start = run.initial_walls();
  const double top = start.cylinder.bottom + 2.0 * start.cylinder.height;
  if (!(std::isfinite(bottom) && bottom >= start.cylinder.bottom && bottom <= top) ||
      !(lift_speed == 0 || lift_speed == run.scene().repose.lift_speed) || !saucer)
    return bad("the walls' state (cylinder rim at " + std::to_string(bottom) + " m, lift speed " +
               std::to_string(lift_speed) + " m/s) is not one this scene's run reaches");
  for (double t : {s.phase_start, s.lift_start, s.max_speed, s.next_frame})
    if (!std::isfinite(t) || t < 0) return bad("a time or speed of the pile's progress is not finite and >= 0");
  if (!std::isfinite(s.calm_since) || s.frames < 0) return bad("the pile's calm time or frame count is out of range");
  for (std::size_t k = 0; k < pinned.size(); ++k)
    if (pinned[k] >= n || (k > 0 && pinned[k] <= pinned[k - 1]))
      return bad("pinned grain " + std::to_string(pinned[k]) + " is not a grain id (0.." + std::to_string(n - 1) +
                 ", ascending, each once)");
  const bool glued = run.scene().repose.saucer_surface == SaucerSurface::glued;
  if (!pinned.empty() && (!glued || s.phase < ReposePhase::lift))
    return bad(std::to_string(pinned.size()) + " pinned grains, but " +
               (glued ? "a glued saucer pins them only as the lift begins"
                      : "the scene's saucer is smooth (repose.saucer_surface)"));
  for (std::size_t i = 0; i < hc.size(); ++i)
    for (const PairHistory* h : {&hc[i], &hs[i]})
      if (!std::isfinite(h->shear.x) || !std::isfinite(h->shear.y) || !std::isfinite(h->shear.z) ||
          !std::isfinite(h->twist) || !std::isfinite(h->roll.x) || !std::isfinite(h->roll.y) ||
          !std::isfinite(h->roll.z))
        return bad("grain " + std::to_string(i) + ": a wall contact's history is not finite");
  if (!load_checkpoint_from_bytes(inner, path, run.preparation(), error)) return false;
  World& w = run.world();
  if (w.particles().size() != n) return bad("the pile's histories are for " + std::to_string(n) + " grains, the run has " +
                                            std::to_string(w.particles().size()));
  Walls walls = start;
  walls.cylinder.present = cylinder;
  walls.cylinder.bottom = bottom;
  walls.cylinder.lift_speed = lift_speed;
  w.set_walls(walls);
  w.histories().cylinder = std::move(hc);
  w.histories().saucer = std::move(hs);
  w.pin(pinned);  // where the inner checkpoint put them: where they were pinned
  run.state() = s;
  return true;
}

}  // namespace malt::sim
