// libFuzzer target: arbitrary CAN traffic into the codec and the node core.
// Each 14-byte record is one frame (flags, 4-byte id, dlc, 8 data bytes);
// time advances by a byte of the input. Invariants are checked with abort().
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "can/codec.hpp"
#include "node/node_core.hpp"

namespace {
malt::node::NodeCore make_core(bool j1939, std::uint8_t max_counter_delta) {
  malt::node::NodeConfig cfg;
  cfg.ids.j1939 = j1939;
  cfg.max_counter_delta = max_counter_delta;
  malt::Modeld model;
  malt::Soil soil;
  soil.cohesion = 500;
  malt::Modeld::configure(soil, malt::Intruder{}, malt::Options{}, model);
  malt::node::NodeCore core(cfg);
  core.install_model(model, 1);
  return core;
}

void check(bool ok) {
  if (!ok) std::abort();
}

void check_outputs(const malt::node::Outputs& out) {
  check(out.count >= 0 && out.count <= malt::node::Outputs::kCapacity);
  for (int i = 0; i < out.count; ++i) {
    check(out.frames[i].dlc == 8);
    malt::can::ForceMsg f;
    if (malt::can::decode_force(out.frames[i], f) == malt::can::DecodeError::none)
      check(std::isfinite(f.force) && f.force >= 0);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // Byte 0: the id format (bit 0) and the accepted counter step, 1..7 (bits 1-3).
  malt::node::NodeCore core = make_core(data[0] & 1, static_cast<std::uint8_t>(1 + ((data[0] >> 1) & 7) % 7));
  malt::can::Micros now = 0;
  for (std::size_t off = 1; off + 14 <= size; off += 14) {
    const std::uint8_t* r = data + off;
    malt::can::Frame f;
    f.extended = (r[0] & 1) != 0;
    f.rtr = (r[0] & 2) != 0;
    std::memcpy(&f.id, r + 1, 4);
    f.id &= f.extended ? 0x1FFFFFFFU : 0x7FFU;
    if (r[0] & 4) f.id = 0x300U + (r[0] >> 6);  // steer some frames onto the node's ids
    f.dlc = static_cast<std::uint8_t>(r[5] % 9);
    std::memcpy(f.data, r + 6, 8);
    malt::can::DepthMsg d;
    malt::can::ParamMsg p;
    malt::can::StatusMsg s;
    malt::can::ForceMsg fm;
    (void)malt::can::decode_depth(f, d);
    (void)malt::can::decode_param(f, p);
    (void)malt::can::decode_status(f, s);
    (void)malt::can::decode_force(f, fm);
    check_outputs(core.on_frame(f, now));
    malt::node::ParamRequest req;
    if (core.take_param_request(req)) {
      malt::Modeld m;
      const malt::ConfigResult res = malt::Modeld::configure(req.soil, req.intruder, req.options, m);
      core.complete_param_request(req, res, m);
      check(res.ok() == (core.param_set_id() == req.set_id) || req.set_id == 1);
    }
    now += r[0] * 1000;
    check_outputs(core.tick(now));
  }
  return 0;
}
