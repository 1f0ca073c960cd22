// The online soil identifier ("penetrometer mode"): from measured force F
// and depth z while the tool is pushed in, estimate the soil's φ and C'.
//
// Eq. 4 at a known depth is linear in two gains:
//   F_p(z) = c (f(Θ, φ) V_tip(ζ) + V_body(ζ)) + b S_p(ζ),   ζ = z - z0,
//   c = N K_φ^μ(φ) ρ_g ψ g      (Eq. 7 or 14, with Eq. 15)
//   b = N K_c^μ(φ) C'            (Eq. 8 or 14, with Eq. 15; Table 7)
// with V_tip, V_body, S_p from Geometry (Eq. 5-6 and the body past the tip)
// and z0 the unknown depth of the free surface. The friction gain of the
// issue, a = f c, is the model's tip gain. Because f(Θ) multiplies only the
// tip's volume, the identifier keeps the least-squares statistics of the
// three regressors (V_tip, V_body, S_p): an RLS in information form with a
// forgetting factor, M ← λ M + x xᵀ, y ← λ y + x F (the covariance is
// σ² M⁻¹; no Riccati update is needed because M is only 3 x 3). For any
// φ the 2-parameter fit with regressors (f(φ) V_tip + V_body, S_p) follows
// exactly from M, which lets the inversion solve
//   c_model(φ) = c_fit(φ)
// by a bracketed monotone solve over [0, 60°] on the fast (Chebyshev)
// coefficient path, and then C' = b_fit / (N K_c^μ(φ)). Both failure modes
// are solved; the choice follows the paper's φ boundary (see ModeChoice).
// z0: a bounded 1-D search over a fixed grid of offsets, each with its own
// statistics (which include the regressors' depth derivatives), refined by
// a Gauss-Newton step from the nearest grid point; z0 is then the third
// fitted parameter and its correlation with (c, b) enters φ's and C"s σ.
//
// Fixed-size storage (plain arrays: firmware_lib depends on libm only, and
// 3 x 3 symmetric sums need no matrix library), no heap, no exceptions.
// docs/identifier.md describes the method, the flags and the tolerances.
#pragma once
#include <cstddef>
#include <cstdint>

#include "malt/geometry.hpp"
#include "malt/limits.hpp"
#include "malt/params.hpp"
#include "malt/status.hpp"

namespace malt {

/// What update() did with one sample.
enum class SampleStatus : std::uint8_t {
  accepted = 0,          ///< used in the fit
  ignored_motion = 1,    ///< not deeper than the deepest sample so far (retracting or stationary)
  rejected_input = 2,    ///< NaN, Inf, |z| > depth_max or |F| > force_max: state kept
  rejected_outlier = 3,  ///< residual beyond the gate: state kept (the depth still advances)
  not_configured = 4,    ///< update() on an identifier that never configured
};

/// Estimate flags (bit mask, SoilEstimate::flags).
enum IdentifierFlag : std::uint16_t {
  id_flag_none = 0,
  /// Fewer than min_samples accepted, or less depth range than min_depth_range.
  id_flag_depth_range = 1U << 0,
  /// The (a, b) information matrix has a condition number (of its
  /// correlation form, (1 + |r|)/(1 - |r|)) above condition_limit.
  id_flag_not_separable = 1U << 1,
  /// z0 cannot be told apart from a and b: z0 was not fitted with (a, b)
  /// (docs/identifier.md) and the residual has no interior minimum in the
  /// search range, or σ(z0) exceeds half of that range.
  /// For a dry bed this is the rule, not the exception: V(ζ + δ) ≈ V(ζ) +
  /// δ S(ζ), so a shift of the surface looks like cohesion to first order.
  id_flag_offset_not_separable = 1U << 2,
  /// φ at 0 or 60° (the gain lies outside what the model can produce), or C'
  /// significantly negative (< -3σ - 1 Pa) or above 1e9 Pa.
  id_flag_outside_model = 1U << 3,
  /// Neither candidate lies in its own φ regime (ModeChoice::automatic).
  id_flag_mode_ambiguous = 1U << 4,
  /// The last sample was ignored: the tool is retracting or stationary.
  id_flag_motion_ignored = 1U << 5,
  /// The last sample was rejected (NaN or out of range input, or an outlier).
  id_flag_input_rejected = 1U << 6,
};

/// How the failure mode of the reported estimate is chosen.
enum class ModeChoice : std::uint8_t {
  /// The paper's φ boundary (Sec. 3.2, Table 7): punching where its own φ
  /// lies below mode_boundary, general failure where its own φ lies at or
  /// above it; if neither, the one nearer the boundary, flagged ambiguous.
  /// A documented choice, not a law: the paper notes ψ moves the boundary.
  automatic = 0,
  general = 1,   ///< always general failure (Eq. 7-8)
  punching = 2,  ///< always punching (Eq. 14)
};

inline constexpr EnumName<ModeChoice> kModeChoices[] = {
    {ModeChoice::automatic, "auto"}, {ModeChoice::general, "general"}, {ModeChoice::punching, "punching"}};

/// Most z0 candidates the fixed storage holds.
constexpr int kMaxOffsetCandidates = 9;

/// Settings of the identifier, plain values with units (SI).
template <typename T>
struct IdentifierConfigT {
  T forgetting_factor{T(1)};         ///< λ per accepted sample, (0.5, 1]; 1 = no forgetting [-]
  T offset_half_range{T(0.005)};     ///< z0 searched in [-w, w]; 0 = surface known exactly [m]
  std::uint8_t offset_count{9};      ///< z0 grid points, odd, 1..kMaxOffsetCandidates (1 if w = 0) [-]
  T min_depth_range{T(0.01)};        ///< accepted depth span before an estimate is trusted [m]
  std::uint16_t min_samples{10};     ///< accepted samples before an estimate is trusted [-]
  T condition_limit{T(1e3)};         ///< (a, b) separability threshold, see id_flag_not_separable [-]
  T gate_sigmas{T(6)};               ///< outlier gate on the relative residual, in σ; 0 = off [-]
  T force_floor{T(1)};               ///< relative residuals below this |F̂| are taken against it [N]
  T force_max{T(1e7)};               ///< |F| above this is rejected as input [N]
  T mode_boundary{T(30.3 * limits::deg)};  ///< φ boundary of ModeChoice::automatic [rad]
  ModeChoice mode{ModeChoice::automatic};
};
using IdentifierConfig = IdentifierConfigT<double>;
using IdentifierConfigf = IdentifierConfigT<float>;

/// The identifier settings, for the results of configure().
enum class IdentifierSetting : std::uint8_t {
  none = 0,
  forgetting_factor,
  offset_half_range,
  offset_count,
  min_depth_range,
  min_samples,
  condition_limit,
  gate_sigmas,
  force_floor,
  force_max,
  mode_boundary,
  mode,
};
const char* identifier_setting_name(IdentifierSetting s) noexcept;

struct IdentifierConfigResult {
  Status status{Status::ok};
  Field field{Field::none};                            ///< a model input (soil, intruder, options)
  IdentifierSetting setting{IdentifierSetting::none};  ///< or an identifier setting
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

/// The soil under one failure mode.
template <typename T>
struct SoilCandidate {
  T friction_angle{};        ///< φ [rad]
  T friction_angle_sigma{};  ///< 1σ, delta method [rad]
  T bulk_cohesion{};         ///< C' (bulk, Table 7's C' column) [Pa], clamped at 0
  T bulk_cohesion_sigma{};   ///< 1σ, delta method [Pa]
  T a{};                     ///< friction gain N f K_φ^μ ρ_g ψ g at this φ [N/m³]
  T b{};                     ///< cohesion gain N K_c^μ C' [N/m²]
  T a_sigma{};               ///< [N/m³]
  T b_sigma{};               ///< [N/m²]
  bool in_regime{false};     ///< φ on this mode's side of mode_boundary
  bool outside_model{false}; ///< φ clamped to 0 or 60°, or C' outside its range
};

template <typename T>
struct SoilEstimate {
  bool valid{false};                          ///< a fit exists (at least 2 samples with depth)
  FailureMode mode{FailureMode::general};     ///< the chosen candidate
  SoilCandidate<T> candidates[2]{};           ///< indexed by FailureMode (general, punching)
  T friction_angle{};                         ///< φ of the chosen candidate [rad]
  T friction_angle_sigma{};                   ///< [rad]
  T bulk_cohesion{};                          ///< C' of the chosen candidate [Pa]
  T bulk_cohesion_sigma{};                    ///< [Pa]
  T surface_offset{};                         ///< z0: the free surface lies at z = z0 [m]
  T surface_offset_sigma{};                   ///< [m] (0 when the surface is known)
  T condition{};                              ///< of the (a, b) information matrix [-]
  T residual_rms{};                           ///< weighted RMS residual of the fit [N]
  T depth_range{};                            ///< deepest minus shallowest accepted sample [m]
  std::uint32_t accepted{0}, ignored{0}, rejected{0}, outliers{0};  ///< sample counts
  std::uint16_t flags{0};                     ///< IdentifierFlag bits
};

template <typename T>
class Identifier {
 public:
  /// Validates the model inputs as Model::configure does (φ, C and μ_gg of
  /// `soil` and options.failure_mode are not used: they are what is
  /// identified) and the settings; configures `out` with empty statistics.
  /// On failure `out` is left untouched.
  static IdentifierConfigResult configure(const SoilT<T>& soil, const IntruderT<T>& intruder,
                                          const Options& options, const IdentifierConfigT<T>& config,
                                          Identifier& out) noexcept;

  /// One measured sample: tip depth z [m] (positive down, from the nominal
  /// surface) and force F [N] on all teeth. O(offset_count), no solve.
  SampleStatus update(T z, T force) noexcept;

  /// The fit and its inversion from the statistics so far (two bracketed
  /// solves; call at the rate the estimate is needed). Also refreshes the
  /// prediction the outlier gate of update() uses.
  SoilEstimate<T> estimate() noexcept;

  /// The force the last estimate predicts at depth z [N] (0 before one).
  T predict(T z) const noexcept;

  /// Forget every sample; keep the configuration.
  void reset() noexcept;

  bool configured() const noexcept { return configured_; }
  const IdentifierConfigT<T>& config() const noexcept { return config_; }

 private:
  // Information-form RLS of x = (V_tip/ℓ³, V_body/ℓ³, S/ℓ², and their
  // depth derivatives tip_rate/ℓ², body_rate/ℓ², area_slope/ℓ). The last
  // three make dF/dz0 = -(c (f tip_rate + body_rate) + b area_slope) a
  // regressor, so z0 is fitted with (c, b) (Gauss-Newton, full covariance).
  static constexpr int kRegressors = 6;
  static constexpr int kPairs = kRegressors * (kRegressors + 1) / 2;
  struct Stats {
    T m[kPairs];  // upper triangle of Σ x xᵀ, row by row
    T y[kRegressors];
    T yy;
  };
  struct Fit;
  struct OffsetFit;
  struct Gains {  // what the inversion needs of the soil and the tool
    T theta, mu_og, tool_gain;  // tool_gain = N ρ_g ψ g ℓ³ [N]
    T cohesion_scale;           // N ℓ² [m²]
    bool eq15;
  };

  // The sums per grid point k, kept grouped by the part of the tool the
  // sample's ζ = z - z0_k lies in, because in each part most of the six
  // regressors vanish or repeat: in the tip x = (p, 0, q, q, 0, r) with
  // p = V_tip/ℓ³, q = S/ℓ², r = S'/ℓ; along the body x = (P, v, Q, 0, Q, 0)
  // with v = V_body/ℓ³ and the constants P = V_tip(h)/ℓ³, Q = S(h)/ℓ²; past
  // the body x = (P, V, Q, 0, 0, 0). 16 sums a point instead of 28, one
  // part's worth per sample; stats_at(k) rebuilds the 28.
  enum Sum : int {
    tip_pp, tip_pq, tip_pr, tip_qq, tip_qr, tip_rr, tip_pf, tip_qf, tip_rf,
    body_n, body_v, body_vv, body_f, body_vf,
    past_n, past_f,
    kSums
  };
  struct Unit {  // what the regressors need of ℓ and of the tool's constants
    T inv_l, inv_l2, inv_l3;  // 1/ℓ, 1/ℓ², 1/ℓ³
    T tip_volume;             // P
    T base_area;              // Q
    T body_volume_max;        // V past the body (0 for an endless one)
  };

  void accumulate(T z, T force) noexcept;
  Stats stats_at(int k) const noexcept;  // the 28 sums of grid point k
  Stats interpolated(int mid, T t) const noexcept;  // at z0 = offset_at(mid) + t step
  Fit fit_at(const Stats& s, T f) const noexcept;
  OffsetFit offset_fit_at(const Stats& s, T f) const noexcept;  // (c, b, z0 step) at one grid point
  T model_gain(FailureMode mode, T phi) const noexcept;       // c_model(φ), scaled [N]
  T cohesion_factor(FailureMode mode, T phi) const noexcept;  // N K_c^μ(φ) ℓ² [m²]
  // with_offset: the gains of offset_fit_at(s, f) (z0 fitted), else of fit_at(s, f).
  SoilCandidate<T> invert(const Stats& s, FailureMode mode, T sigma2, bool with_offset, bool& ok) const noexcept;
  T offset_at(int k) const noexcept;

  IdentifierConfigT<T> config_{};
  Geometry<T> geometry_{};
  Gains gains_{};
  T scale_{T(1)};  // ℓ, regressor length scale [m]
  Unit unit_{};
  T offsets_[kMaxOffsetCandidates]{};  // z0 of each grid point [m]
  T sums_[kSums][kMaxOffsetCandidates]{};
  T force_squares_{};  // Σ λ^k F², the same at every grid point [N²]
  T weight_{};     // Σ λ^k over accepted samples
  T z_min_{}, z_max_{};
  std::uint32_t accepted_{0}, ignored_{0}, rejected_{0}, outliers_{0};
  SampleStatus last_{SampleStatus::accepted};
  // Outlier gate: the last estimate's prediction and a running relative scale.
  T pred_c_{}, pred_b_{}, pred_f_{}, pred_z0_{};  // pred_f_ = 0: no estimate yet
  bool pred_ok_{false};
  T gate_scale_{T(0.1)};
  std::uint16_t gate_run_{0};
  bool any_{false};
  bool configured_{false};
};

using Identifierd = Identifier<double>;
using Identifierf = Identifier<float>;

extern template class Identifier<float>;
extern template class Identifier<double>;

}  // namespace malt
