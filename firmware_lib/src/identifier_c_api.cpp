// malt.h's malt_identifier_* over malt::Identifier<T>, stored as the model's
// C API stores its model: a trivially copyable object copied with memcpy.
#include <cstring>
#include <new>  // std::launder only: nothing here allocates
#include <type_traits>

#include "c_api_convert.hpp"
#include "malt.h"
#include "malt/identifier.hpp"

namespace {

using malt::c_api::clamp_enum;
using malt::c_api::to_intruder;
using malt::c_api::to_options;
using malt::c_api::to_soil;

static_assert(std::is_trivially_copyable_v<malt::Identifier<double>>, "C storage needs a trivially copyable identifier");
static_assert(sizeof(malt::Identifier<double>) <= sizeof(malt_identifier), "malt_identifier storage too small");
static_assert(sizeof(malt::Identifier<float>) <= sizeof(malt_identifierf), "malt_identifierf storage too small");
static_assert(alignof(malt::Identifier<double>) <= alignof(malt_identifier), "malt_identifier alignment");
static_assert(int{MALT_ID_FLAG_INPUT_REJECTED} == int{malt::id_flag_input_rejected} &&
                  int{MALT_ID_FLAG_MOTION_IGNORED} == int{malt::id_flag_motion_ignored} &&
                  int{MALT_ID_FLAG_MODE_AMBIGUOUS} == int{malt::id_flag_mode_ambiguous} &&
                  int{MALT_ID_FLAG_OUTSIDE_MODEL} == int{malt::id_flag_outside_model} &&
                  int{MALT_ID_FLAG_OFFSET_NOT_SEPARABLE} == int{malt::id_flag_offset_not_separable} &&
                  int{MALT_ID_FLAG_NOT_SEPARABLE} == int{malt::id_flag_not_separable} &&
                  int{MALT_ID_FLAG_DEPTH_RANGE} == int{malt::id_flag_depth_range},
              "malt.h's identifier flags are malt::IdentifierFlag");
static_assert(MALT_SETTING_MODE == static_cast<int>(malt::IdentifierSetting::mode), "malt.h's settings");
static_assert(MALT_MODE_PUNCHING == static_cast<int>(malt::ModeChoice::punching), "malt.h's mode choices");
static_assert(MALT_SAMPLE_NOT_CONFIGURED == static_cast<int>(malt::SampleStatus::not_configured), "sample status");

template <typename T>
malt::IdentifierConfigT<T> to_config(const malt_identifier_config& c) {
  malt::IdentifierConfigT<T> o;
  o.forgetting_factor = static_cast<T>(c.forgetting_factor);
  o.offset_half_range = static_cast<T>(c.offset_half_range);
  o.offset_count = clamp_enum(c.offset_count);
  o.min_depth_range = static_cast<T>(c.min_depth_range);
  o.min_samples = static_cast<std::uint16_t>(c.min_samples < 0 ? 0 : (c.min_samples > 65535 ? 65535 : c.min_samples));
  o.condition_limit = static_cast<T>(c.condition_limit);
  o.gate_sigmas = static_cast<T>(c.gate_sigmas);
  o.force_floor = static_cast<T>(c.force_floor);
  o.force_max = static_cast<T>(c.force_max);
  o.mode_boundary = static_cast<T>(c.mode_boundary);
  o.mode = static_cast<malt::ModeChoice>(clamp_enum(c.mode));
  return o;
}

template <typename T, typename Storage>
malt::Identifier<T>* view(Storage* s) {
  return std::launder(reinterpret_cast<malt::Identifier<T>*>(s->opaque_));
}

template <typename T, typename Storage>
malt_status configure(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                      const malt_identifier_config* cfg, Storage* id, malt_field* bad_field, int* bad_setting) {
  if (bad_field != nullptr) *bad_field = MALT_FIELD_NONE;
  if (bad_setting != nullptr) *bad_setting = MALT_SETTING_NONE;
  if (soil == nullptr || tool == nullptr || opt == nullptr || cfg == nullptr || id == nullptr) return MALT_INCONSISTENT;
  malt::Identifier<T> m;
  const malt::IdentifierConfigResult r = malt::Identifier<T>::configure(
      to_soil<T>(*soil), to_intruder<T>(*tool), to_options(*opt), to_config<T>(*cfg), m);
  if (!r.ok()) {
    if (bad_field != nullptr) *bad_field = static_cast<malt_field>(r.field);
    if (bad_setting != nullptr) *bad_setting = static_cast<int>(r.setting);
    return static_cast<malt_status>(r.status);
  }
  std::memcpy(id->opaque_, &m, sizeof m);
  return MALT_OK;
}

template <typename T>
malt_soil_candidate to_c(const malt::SoilCandidate<T>& c) {
  return malt_soil_candidate{c.friction_angle, c.friction_angle_sigma, c.bulk_cohesion, c.bulk_cohesion_sigma,
                             c.a, c.b, c.a_sigma, c.b_sigma, c.in_regime ? 1 : 0, c.outside_model ? 1 : 0};
}

template <typename T, typename Storage>
malt_status estimate(Storage* id, malt_soil_estimate* out) {
  if (id == nullptr || out == nullptr) return MALT_INCONSISTENT;
  malt::Identifier<T>* m = view<T>(id);
  if (!m->configured()) return MALT_NOT_CONFIGURED;
  const malt::SoilEstimate<T> e = m->estimate();
  malt_soil_estimate o{};
  o.valid = e.valid ? 1 : 0;
  o.mode = static_cast<int>(e.mode);
  o.candidates[0] = to_c(e.candidates[0]);
  o.candidates[1] = to_c(e.candidates[1]);
  o.friction_angle = e.friction_angle;
  o.friction_angle_sigma = e.friction_angle_sigma;
  o.bulk_cohesion = e.bulk_cohesion;
  o.bulk_cohesion_sigma = e.bulk_cohesion_sigma;
  o.surface_offset = e.surface_offset;
  o.surface_offset_sigma = e.surface_offset_sigma;
  o.condition = e.condition;
  o.residual_rms = e.residual_rms;
  o.depth_range = e.depth_range;
  o.accepted = e.accepted;
  o.ignored = e.ignored;
  o.rejected = e.rejected;
  o.outliers = e.outliers;
  o.flags = e.flags;
  *out = o;
  return MALT_OK;
}

}  // namespace

extern "C" {

void malt_identifier_config_default(malt_identifier_config* cfg) {
  if (cfg == nullptr) return;
  const malt::IdentifierConfig d;
  *cfg = malt_identifier_config{d.forgetting_factor, d.offset_half_range, d.offset_count, d.min_depth_range,
                                d.min_samples, d.condition_limit, d.gate_sigmas, d.force_floor,
                                d.force_max, d.mode_boundary, static_cast<int>(d.mode)};
}

malt_status malt_identifier_configure(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                                      const malt_identifier_config* cfg, malt_identifier* id, malt_field* bad_field,
                                      int* bad_setting) {
  return configure<double>(soil, tool, opt, cfg, id, bad_field, bad_setting);
}

malt_status malt_identifier_configuref(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                                       const malt_identifier_config* cfg, malt_identifierf* id, malt_field* bad_field,
                                       int* bad_setting) {
  return configure<float>(soil, tool, opt, cfg, id, bad_field, bad_setting);
}

malt_sample_status malt_identifier_update(malt_identifier* id, double depth, double force) {
  if (id == nullptr) return MALT_SAMPLE_NOT_CONFIGURED;
  return static_cast<malt_sample_status>(view<double>(id)->update(depth, force));
}

malt_sample_status malt_identifier_updatef(malt_identifierf* id, float depth, float force) {
  if (id == nullptr) return MALT_SAMPLE_NOT_CONFIGURED;
  return static_cast<malt_sample_status>(view<float>(id)->update(depth, force));
}

malt_status malt_identifier_estimate(malt_identifier* id, malt_soil_estimate* out) { return estimate<double>(id, out); }
malt_status malt_identifier_estimatef(malt_identifierf* id, malt_soil_estimate* out) { return estimate<float>(id, out); }

void malt_identifier_reset(malt_identifier* id) {
  if (id != nullptr) view<double>(id)->reset();
}
void malt_identifier_resetf(malt_identifierf* id) {
  if (id != nullptr) view<float>(id)->reset();
}

const char* malt_identifier_setting_name(int setting) {
  if (setting < 0 || setting > MALT_SETTING_MODE) return "unknown setting";
  return malt::identifier_setting_name(static_cast<malt::IdentifierSetting>(setting));
}

}  // extern "C"
