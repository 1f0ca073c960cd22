#include "io/checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <string_view>
#include <type_traits>
#include <vector>

#include "atomic_file.hpp"
#include "input_file.hpp"
#include "io/saved_run.hpp"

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

std::uint64_t fnv1a(std::string_view bytes) {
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
        flags = static_cast<std::uint8_t>(flags | ((P::in(h) != 0 ? 1U : 0U) << bit++));
      } else {
        value(P::in(h));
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
      if constexpr (!P::is_flag) value(P::in(h));
    });
    const auto flags = pod<std::uint8_t>();
    unsigned bit = 0;
    HistoryParts::each([&](auto part) {
      using P = decltype(part);
      if constexpr (P::is_flag) P::in(h) = static_cast<std::uint16_t>((flags >> bit++) & 1U);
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

/// The bytes of one stored history (Out::history): its values, then one
/// byte of flags.
std::size_t history_bytes() {
  std::size_t n = 1;
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    if constexpr (!P::is_flag) n += sizeof(typename P::Value);
  });
  return n;
}

void write_grid(Out& o, const StrainRateGrid& g) {
  o.pod(g.x_min);
  o.pod(g.z_min);
  o.pod(g.cell);
  o.pod(static_cast<std::int32_t>(g.nx));
  o.pod(static_cast<std::int32_t>(g.nz));
  o.pod(g.y_plane);
  o.pod(g.half_thickness);
  o.pod(g.min_samples);
}

/// A grid whose nx × nz cells, at `bytes_per_cell` each, fit in what is left.
bool read_grid(In& in, StrainRateGrid& g, std::size_t bytes_per_cell) {
  g.x_min = in.pod<double>();
  g.z_min = in.pod<double>();
  g.cell = in.pod<double>();
  g.nx = in.pod<std::int32_t>();
  g.nz = in.pod<std::int32_t>();
  g.y_plane = in.pod<double>();
  g.half_thickness = in.pod<double>();
  g.min_samples = in.pod<std::uint32_t>();
  if (!in.ok || g.nx < 0 || g.nz < 0) return false;
  const auto cells = static_cast<std::uint64_t>(g.nx) * static_cast<std::uint64_t>(g.nz);
  return cells <= (in.b.size() - in.at) / bytes_per_cell;
}

/// The strain-rate probe's progress (protocols/strain_rate_probe.hpp): the
/// current window's sums and every finished window.
void write_strain_rate(Out& o, const StrainRateProgress& p) {
  o.pod(static_cast<std::uint8_t>(p.active));
  o.pod(static_cast<std::int32_t>(p.window));
  o.pod(p.window_from);
  o.pod(p.window_to);
  write_grid(o, p.sums.grid());
  o.pod(static_cast<std::uint64_t>(p.sums.snapshots()));
  o.list(p.sums.cell_sums(), [&](const StrainRateAccumulator::CellSums& c) {
    o.pod(c.n);
    o.pod(c.x);
    o.pod(c.z);
    o.pod(c.ux);
    o.pod(c.uz);
  });
  o.list(p.done, [&](const StrainRateWindow& w) {
    o.pod(static_cast<std::int32_t>(w.index));
    o.pod(w.depth_from);
    o.pod(w.depth_to);
    o.pod(w.time);
    o.pod(static_cast<std::uint64_t>(w.snapshots));
    write_grid(o, w.grid);
    o.list(w.gamma_dot, [&](double g) { o.pod(g); });
    o.list(w.samples, [&](std::uint32_t n) { o.pod(n); });
    for (double x : {w.rule.threshold, w.rule.axis_x, w.rule.half_width, w.rule.tip_z, w.rule.reach}) o.pod(x);
    o.pod(static_cast<std::uint8_t>(w.verdict.ok));
    o.pod(static_cast<std::uint8_t>(w.verdict.general));
    o.pod(static_cast<std::uint64_t>(w.verdict.region_cells));
    o.pod(w.verdict.surface_reach);
    o.pod(w.reach_half_threshold);
    o.pod(w.reach_double_threshold);
  });
}

bool read_strain_rate(In& in, StrainRateProgress& p) {
  p = StrainRateProgress{};
  p.active = in.pod<std::uint8_t>() != 0;
  p.window = in.pod<std::int32_t>();
  p.window_from = in.pod<double>();
  p.window_to = in.pod<double>();
  constexpr std::size_t sum_bytes = 4 + 4 * sizeof(double);
  StrainRateGrid grid;
  if (!read_grid(in, grid, sum_bytes)) return false;
  const auto snapshots = in.pod<std::uint64_t>();
  std::vector<StrainRateAccumulator::CellSums> sums(in.count(sum_bytes));
  for (auto& c : sums) {
    c.n = in.pod<std::uint32_t>();
    c.x = in.pod<double>();
    c.z = in.pod<double>();
    c.ux = in.pod<double>();
    c.uz = in.pod<double>();
  }
  if (!in.ok) return false;
  p.sums = StrainRateAccumulator(grid);
  if (!p.sums.restore(std::move(sums), static_cast<std::size_t>(snapshots))) return false;
  const std::size_t windows = in.count(16 * sizeof(double));
  for (std::size_t k = 0; k < windows && in.ok; ++k) {
    StrainRateWindow w;
    w.index = in.pod<std::int32_t>();
    w.depth_from = in.pod<double>();
    w.depth_to = in.pod<double>();
    w.time = in.pod<double>();
    w.snapshots = static_cast<std::size_t>(in.pod<std::uint64_t>());
    if (!read_grid(in, w.grid, 1)) return false;
    w.gamma_dot.resize(in.count(sizeof(double)));
    for (double& g : w.gamma_dot) g = in.pod<double>();
    w.samples.resize(in.count(4));
    for (std::uint32_t& n : w.samples) n = in.pod<std::uint32_t>();
    for (double* x : {&w.rule.threshold, &w.rule.axis_x, &w.rule.half_width, &w.rule.tip_z, &w.rule.reach})
      *x = in.pod<double>();
    w.verdict.ok = in.pod<std::uint8_t>() != 0;
    w.verdict.general = in.pod<std::uint8_t>() != 0;
    w.verdict.region_cells = static_cast<std::size_t>(in.pod<std::uint64_t>());
    w.verdict.surface_reach = in.pod<double>();
    w.reach_half_threshold = in.pod<double>();
    w.reach_double_threshold = in.pod<double>();
    p.done.push_back(std::move(w));
  }
  return in.ok;
}

/// Checks a whole checkpoint held in memory: header, size, checksum,
/// history layout. `name` is for messages (the file's path). The payload's
/// fields after the layout start at `body`.
bool open_payload(const std::string& all, const std::string& name, std::string& payload, std::size_t& body,
                  std::string& error, std::uint32_t* version_out = nullptr) {
  const std::size_t head = sizeof kMagic + 4 + 8;
  if (all.size() < head + 8 || std::memcmp(all.data(), kMagic, sizeof kMagic) != 0) {
    error = name + ": not a MALT-RT checkpoint (bad magic or too short)";
    return false;
  }
  std::uint32_t version;
  std::uint64_t size, sum;
  std::memcpy(&version, all.data() + 8, 4);
  std::memcpy(&size, all.data() + 12, 8);
  if (version != kCheckpointVersion && version != 4) {
    // What each older version lacks, so that the refusal says why.
    const char* lacks = version == 1 ? "version 1 has no history layout; "
                        : version == 2 ? "version 2 does not record its output directory; "
                        : version == 3 ? "version 3 has no strain-rate windows; "
                                       : "";
    error = name + ": checkpoint version " + std::to_string(version) + ", this build reads version " +
            std::to_string(kCheckpointVersion) + " and 4 only (" + lacks + "make it again with this build)";
    return false;
  }
  if (size != all.size() - head - 8) {
    error = name + ": truncated or padded checkpoint (" + std::to_string(all.size()) + " bytes, header says " +
            std::to_string(size + head + 8) + ")";
    return false;
  }
  payload = all.substr(head, size);
  std::memcpy(&sum, all.data() + head + size, 8);
  if (sum != fnv1a(payload)) {
    error = name + ": checkpoint checksum mismatch (the file is damaged)";
    return false;
  }
  In in{payload};
  const std::string layout = in.text();
  if (!in.ok || layout != history_layout()) {
    error = name + ": the checkpoint's contact histories are laid out as '" + layout + "', this build's as '" +
            history_layout() + "'";
    return false;
  }
  body = in.at;
  if (version_out != nullptr) *version_out = version;
  return true;
}

}  // namespace

void append_history_bytes(std::string& bytes, const PairHistory& h) {
  Out o;
  o.history(h);
  bytes += o.b;
}

bool read_history_bytes(const std::string& bytes, std::size_t& at, PairHistory& h) {
  In in{bytes, at};
  h = in.history();
  if (!in.ok) return false;
  at = in.at;
  return true;
}

std::uint64_t checkpoint_checksum(const std::string& bytes) { return fnv1a(bytes); }

bool read_checkpoint_file(const std::string& path, std::string& bytes, std::string& error) {
  // A regular file: a resume reads it twice (the scene, then the state).
  return read_input_file(path, "checkpoint", InputKind::regular_file, bytes, error);
}

void checkpoint_bytes_into(std::string& bytes, const std::string& scene_text, const PenetrationRun& run,
                          const std::string& output_dir) {
  // One buffer for the whole file: the header, the payload, its checksum.
  // Sized up front from the grain and entry counts, so that it is neither
  // regrown (a doubling string holds two copies while it moves) nor copied
  // into a second string: a 50,000-grain bed's checkpoint is tens of MB.
  // The caller's buffer is reused (the last good state is rewritten every
  // thousand steps): no second one beside it, no fresh pages each time.
  const std::size_t grains = run.world().particles().size(), entries = run.world().neighbors().entry_count();
  const std::size_t per_grain = 5 * sizeof(Vec3) + sizeof(double) + sizeof(std::uint32_t) + 2 * history_bytes() +
                                sizeof(Vec3);
  const std::size_t per_entry = sizeof(std::uint32_t) + history_bytes();
  const std::size_t estimate = 4096 + scene_text.size() + output_dir.size() + run.state().samples.size() * 40 +
                               grains * (per_grain + sizeof(std::uint32_t)) + entries * per_entry;  // + offsets
  Out o;
  o.b.swap(bytes);
  o.b.clear();
  o.b.reserve(estimate + estimate / 16 + (1U << 16));  // the strain-rate windows are not counted above
  o.b.append(kMagic, sizeof kMagic);
  const std::uint32_t version = kCheckpointVersion;
  o.pod(version);
  o.pod(std::uint64_t{0});  // the payload's size, filled in below
  const std::size_t body = o.b.size();
  o.text(history_layout());
  o.text(output_dir);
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
  write_strain_rate(o, s.strain);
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
  // The entries in place (NeighborList::entries() would copy them all first).
  const NeighborList& list = w.neighbors();
  o.pod(static_cast<std::uint64_t>(list.entry_count()));
  for (std::uint32_t k = 0; k < list.entry_count(); ++k) {
    o.pod(list.partner(k));
    o.history(list.history(k));
  }
  o.list(w.pinned(), [&](std::uint32_t id) { o.pod(id); });  // version 5

  const std::uint64_t size = o.b.size() - body;
  const std::uint64_t sum = fnv1a(std::string_view(o.b).substr(body));
  std::memcpy(&o.b[body - sizeof size], &size, sizeof size);
  o.pod(sum);
  bytes.swap(o.b);
}

std::string checkpoint_bytes(const std::string& scene_text, const PenetrationRun& run, const std::string& output_dir) {
  std::string bytes;
  checkpoint_bytes_into(bytes, scene_text, run, output_dir);
  return bytes;
}

bool save_checkpoint(const std::string& path, const std::string& scene_text, const PenetrationRun& run,
                     std::string& error, const std::string& output_dir) {
  return write_checkpoint_bytes(path, checkpoint_bytes(scene_text, run, output_dir), error);
}

bool write_checkpoint_bytes(const std::string& path, const std::string& file, std::string& error) {
  return write_file_atomically(path, file, error);
}

bool checkpoint_origin_from_bytes(const std::string& bytes, const std::string& name, CheckpointOrigin& origin,
                                  std::string& error) {
  std::string payload;
  std::size_t body = 0;
  if (!open_payload(bytes, name, payload, body, error)) return false;
  In in{payload, body};
  origin.output_dir = in.text();
  origin.scene_text = in.text();
  if (!in.ok) error = name + ": damaged checkpoint (output directory or scene text)";
  return in.ok;
}

bool checkpoint_scene_from_bytes(const std::string& bytes, const std::string& name, std::string& scene_text,
                                 std::string& error) {
  CheckpointOrigin origin;
  if (!checkpoint_origin_from_bytes(bytes, name, origin, error)) return false;
  scene_text = std::move(origin.scene_text);
  return true;
}

bool read_checkpoint_origin(const std::string& path, CheckpointOrigin& origin, std::string& error) {
  std::string bytes;
  return read_checkpoint_file(path, bytes, error) && checkpoint_origin_from_bytes(bytes, path, origin, error);
}

bool read_checkpoint_scene(const std::string& path, std::string& scene_text, std::string& error) {
  std::string bytes;
  return read_checkpoint_file(path, bytes, error) && checkpoint_scene_from_bytes(bytes, path, scene_text, error);
}

namespace {

/// The payload after the scene text, as checkpoint_bytes() wrote it. Every
/// count is bounded by the bytes left (In::count), so a forged count cannot
/// make it allocate more than the file's size.
bool read_saved_run(In& in, std::uint32_t version, SavedRun& s, std::string& why) {
  RunState& st = s.state;
  const auto phase = in.pod<std::int32_t>();
  if (phase < 0 || phase > 3) {
    why = "unknown run phase " + std::to_string(phase);
    return false;
  }
  st.phase = static_cast<Phase>(phase);
  st.phase_start = in.pod<double>();
  st.settle_min_time = in.pod<double>();
  st.bed.packing_fraction = in.pod<double>();
  st.bed.surface_height = in.pod<double>();
  st.bed.max_speed = in.pod<double>();
  st.next_sample_depth = in.pod<double>();
  st.force_sum = in.vec3();
  st.force_steps = in.pod<long>();
  st.next_snapshot_depth = in.pod<double>();
  st.settled = in.pod<std::uint8_t>() != 0;
  const std::size_t ns = in.count(5 * sizeof(double));
  for (std::size_t k = 0; k < ns && in.ok; ++k) {
    Sample x;
    x.time = in.pod<double>();
    x.depth = in.pod<double>();
    x.force = in.vec3();
    st.samples.push_back(x);
  }
  if (!read_strain_rate(in, st.strain)) {
    why = "damaged checkpoint (strain-rate windows)";
    return false;
  }
  s.time = in.pod<double>();
  s.steps = in.pod<long>();
  s.intruder.present = in.pod<std::uint8_t>() != 0;
  s.intruder.apex = in.vec3();
  s.intruder.velocity = in.vec3();
  s.intruder.force = in.vec3();
  const std::size_t grain_bytes = 6 * 3 * sizeof(double) + sizeof(double) + 4 + 2 * history_bytes();
  const std::size_t n = in.count(grain_bytes);
  if (!in.ok) {
    why = "damaged checkpoint (header)";
    return false;
  }
  for (auto* v : {&s.x, &s.v, &s.w, &s.f, &s.t, &s.x_at_build}) v->resize(n);
  s.r.resize(n);
  s.id.resize(n);
  s.floor.resize(n);
  s.intruder_contact.resize(n);
  for (std::size_t i = 0; i < n && in.ok; ++i) {
    s.x[i] = in.vec3();
    s.v[i] = in.vec3();
    s.w[i] = in.vec3();
    s.f[i] = in.vec3();
    s.t[i] = in.vec3();
    s.r[i] = in.pod<double>();
    s.id[i] = in.pod<std::uint32_t>();
    s.floor[i] = in.history();
    s.intruder_contact[i] = in.history();
    s.x_at_build[i] = in.vec3();
  }
  s.offsets.resize(in.count(4));
  for (auto& x : s.offsets) x = in.pod<std::uint32_t>();
  s.entries.resize(in.count(4 + history_bytes()));
  for (auto& e : s.entries) {
    e.j = in.pod<std::uint32_t>();
    e.h = in.history();
  }
  if (version >= 5) {
    s.pinned.resize(in.count(4));
    for (auto& id : s.pinned) id = in.pod<std::uint32_t>();
  }
  if (!in.ok || in.at != in.b.size()) {
    why = "damaged checkpoint (grains or neighbour lists)";
    return false;
  }
  return true;
}

}  // namespace

bool load_checkpoint_from_bytes(const std::string& bytes, const std::string& name, PenetrationRun& run,
                                std::string& error, CheckpointUse use) {
  std::string payload;
  std::size_t body = 0;
  std::uint32_t version = 0;
  if (!open_payload(bytes, name, payload, body, error, &version)) return false;
  In in{payload, body};
  in.text();  // the output directory: checkpoint_origin_from_bytes's
  in.text();  // the scene: the caller built `run` from it
  SavedRun s;
  std::string why;
  const bool read = read_saved_run(in, version, s, why);
  // A prepared bed starts its penetration (and its strain-rate windows)
  // afresh under the run's scene: what the preparing scene's probe held is not used.
  if (read && use == CheckpointUse::prepared_bed) s.state.strain = StrainRateProgress{};
  if (!read || !(why = check_saved_run(s, run.scene())).empty()) {
    error = name + ": " + why;
    return false;
  }
  if (use == CheckpointUse::prepared_bed && (s.state.phase != Phase::penetrate || !s.state.samples.empty())) {
    error = name + " is not a prepared bed (phase " + phase_name(s.state.phase) + ", " +
            std::to_string(s.state.samples.size()) + " samples); make one with malt-sim prepare";
    return false;
  }
  World& w = run.world();
  if (w.particles().size() != 0) {
    error = name + ": restore into a world that already has grains";
    return false;
  }
  // Checked: from here on nothing can fail.
  const double density = run.scene().world.material.density;
  Particles& p = w.particles();
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    p.add(s.x[i], s.r[i], density);
    p.v.back() = s.v[i];
    p.w.back() = s.w[i];
    p.f.back() = s.f[i];
    p.t.back() = s.t[i];
    p.id.back() = s.id[i];
  }
  run.state() = std::move(s.state);
  run.apply_phase_settings();
  if (s.intruder.present) w.set_intruder(run.scene().penetration.intruder, s.intruder.apex, s.intruder.velocity);
  w.intruder_state().force = s.intruder.force;
  ParticleHistories& h = w.histories();
  h.floor = std::move(s.floor);
  h.intruder = std::move(s.intruder_contact);
  h.x_at_build = std::move(s.x_at_build);
  w.restore_neighbors(std::move(s.offsets), s.entries);
  w.restore_clock(s.time, s.steps);
  w.pin(s.pinned);  // where they are now is where they were pinned
  return true;
}

bool load_checkpoint(const std::string& path, PenetrationRun& run, std::string& error) {
  std::string bytes;
  return read_checkpoint_file(path, bytes, error) && load_checkpoint_from_bytes(bytes, path, run, error);
}

}  // namespace malt::sim
