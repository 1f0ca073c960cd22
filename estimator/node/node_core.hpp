// The CAN node's decision logic as one pure core: frames and time in,
// frames out, no I/O, no heap, no clock of its own. The SocketCAN driver and
// the replay tool are thin loops around it, so replay reproduces live
// behaviour exactly.
//
//   on_frame(frame, now)  -> FORCE for each valid DEPTH (same call);
//                            MEASURED_FORCE -> one identifier update()
//   tick(now)             -> STATUS heartbeat, stale handling, and (with the
//                            identifier) SOIL_ESTIMATE at its own period
//   take_param_request()  -> a committed PARAM set to configure off the hot path
//   complete_param_request(...) swaps the new model in whole, or keeps the old
#pragma once
#include <cstdint>

#include "can/codec.hpp"
#include "can/frame.hpp"
#include "can/ids.hpp"
#include "malt/malt.hpp"

namespace malt::node {

using can::Frame;
using can::Micros;

enum class StalePolicy : std::uint8_t {
  flag,  ///< keep sending the last FORCE every stale_force_period with the stale bit
  stop,  ///< send no FORCE until a fresh DEPTH arrives
};

/// The largest DEPTH counter step the node accepts (see on_depth): one
/// lost frame in a row by default, never more than 7 (half the 4-bit
/// counter's cycle, so that an old, delayed frame is never taken for a jump
/// forwards).
constexpr std::uint8_t kDefaultMaxCounterDelta = 2;
constexpr std::uint8_t kLargestMaxCounterDelta = 7;

/// The online soil identifier on the node (docs/identifier.md): one
/// update() per accepted MEASURED_FORCE at the last fresh DEPTH, and one
/// estimate() (the two bracketed solves) per estimate_period in tick(),
/// never in the DEPTH -> FORCE call.
struct IdentifierSettings {
  bool enabled{false};
  IdentifierConfig config{};          ///< forgetting factor, surface-offset range, ...
  Micros estimate_period{100000};     ///< SOIL_ESTIMATE period while samples arrive [us]
};

struct NodeConfig {
  can::IdConfig ids;
  /// DEPTH counter rule, in the spirit of AUTOSAR E2E's MaxDeltaCounter: a
  /// step of 1..max_counter_delta (mod 16) is accepted and the frames it
  /// skipped are counted lost; a repeat (step 0) or a larger step is
  /// rejected. 1..kLargestMaxCounterDelta [-]
  std::uint8_t max_counter_delta{kDefaultMaxCounterDelta};
  Micros depth_timeout{100000};       ///< DEPTH older than this is stale [us]
  Micros status_period{100000};       ///< STATUS heartbeat period [us]
  Micros stale_force_period{100000};  ///< FORCE period while stale, policy flag [us]
  StalePolicy stale_policy{StalePolicy::flag};
  IdentifierSettings identifier{};
};

/// At most this many frames leave one call.
struct Outputs {
  static constexpr int kCapacity = 4;
  Frame frames[kCapacity];
  int count{0};
  void push(const Frame& f) noexcept {
    if (count < kCapacity) frames[count++] = f;
  }
};

/// PARAM result codes (STATUS ParamResult, see the DBC).
enum ParamResult : std::uint8_t {
  param_none = 0,
  param_crc = 1,
  param_incomplete = 2,
  param_version = 3,
  param_set_mismatch = 4,
  param_model_rejected_base = 8,  ///< + malt::Field code
};

struct ParamRequest {
  std::uint16_t set_id{0};
  Soil soil;
  Intruder intruder;
  Options options;
};

struct Counters {
  std::uint32_t frames_in{0}, depth_ok{0}, forces_out{0};
  std::uint32_t crc_errors{0}, sequence_errors{0}, dlc_errors{0}, range_errors{0};
  std::uint32_t timeouts{0}, param_accepted{0}, param_rejected{0}, ignored{0};
  /// DEPTH frames missed before an accepted one, from its counter step (2
  /// and up): lost on the bus, or received and rejected (a bad CRC, say).
  std::uint32_t lost_frames{0};
  /// MEASURED_FORCE frames fed to the identifier, and those dropped before
  /// it (decode, counter, no fresh DEPTH to pair with: also in the error
  /// counters above except the last), and SOIL_ESTIMATE frames sent.
  std::uint32_t measured_ok{0}, measured_unpaired{0}, soil_estimates_out{0};
};

class NodeCore {
 public:
  explicit NodeCore(const NodeConfig& config) noexcept : config_(config) {}

  /// The model to start with (from the configuration file) and its set id.
  void install_model(const Modeld& model, std::uint16_t set_id) noexcept;
  /// Configures the soil identifier (when config.identifier.enabled) from
  /// the same inputs as the model, with empty statistics. Also done by
  /// complete_param_request for each accepted set. On a refusal the
  /// identifier is off until the next accepted set.
  IdentifierConfigResult configure_identifier(const Soil& soil, const Intruder& intruder,
                                              const Options& options) noexcept;

  Outputs on_frame(const Frame& frame, Micros now) noexcept;
  Outputs tick(Micros now) noexcept;

  bool take_param_request(ParamRequest& out) noexcept;
  void complete_param_request(const ParamRequest& request, const ConfigResult& result, const Modeld& model) noexcept;

  /// The driver reports an interface down / bus-off condition.
  void set_bus_fault(bool fault) noexcept { bus_fault_ = fault; }

  can::NodeState state(Micros now) const noexcept;
  const Counters& counters() const noexcept { return counters_; }
  std::uint16_t param_set_id() const noexcept { return set_id_; }
  std::uint8_t last_param_result() const noexcept { return param_result_; }
  const Modeld& model() const noexcept { return model_; }
  /// The last FORCE sent (for monitoring, e.g. LCM publication).
  const ForceResult<double>& last_force() const noexcept { return last_force_; }
  double last_depth() const noexcept { return last_depth_; }
  /// The last SOIL_ESTIMATE's estimate (valid false before one).
  const SoilEstimate<double>& last_soil_estimate() const noexcept { return last_soil_; }
  bool identifier_active() const noexcept { return identifier_.configured(); }

 private:
  void on_depth(const Frame& frame, Micros now, Outputs& out) noexcept;
  void on_param(const Frame& frame) noexcept;
  void on_measured_force(const Frame& frame, Micros now) noexcept;
  Frame soil_estimate_frame() noexcept;
  void count_decode_error(can::DecodeError e) noexcept;
  Frame force_frame(std::uint8_t extra_status) noexcept;
  bool stale(Micros now) const noexcept;

  NodeConfig config_;
  Modeld model_;
  std::uint16_t set_id_{0};
  Counters counters_;
  bool bus_fault_{false};

  // DEPTH history
  bool have_depth_{false};
  bool have_counter_{false};
  std::uint8_t last_counter_{0};
  Micros last_depth_time_{0};
  double last_depth_{0};
  ForceResult<double> last_force_{};
  bool was_stale_{false};

  // soil identifier (MEASURED_FORCE history, its own counter sequence)
  Identifierd identifier_{};
  bool have_measured_counter_{false};
  std::uint8_t last_measured_counter_{0};
  bool samples_since_estimate_{false};
  bool estimate_sent_{false};
  Micros last_estimate_time_{0};
  SoilEstimate<double> last_soil_{};

  // outputs
  std::uint8_t soil_counter_{0};
  std::uint8_t force_counter_{0};
  std::uint8_t status_counter_{0};
  bool status_sent_{false};
  Micros last_status_time_{0};
  Micros last_stale_force_time_{0};

  // PARAM staging
  bool staging_{false};
  std::uint16_t staging_set_id_{0};
  std::uint32_t staging_mask_{0};
  float staging_values_[can::kParamFieldCount + 1]{};
  bool request_pending_{false};
  ParamRequest request_{};
  std::uint8_t param_result_{param_none};
};

}  // namespace malt::node
