// malt.h over malt::Model<T>. The opaque C storage holds a trivially copyable
// Model, copied in with memcpy (no placement construction, no heap).
#include "malt.h"

#include <cstring>
#include <limits>
#include <new>  // std::launder only: nothing here allocates
#include <type_traits>

#include "malt/field_range.hpp"
#include "malt/model.hpp"
#include "c_api_convert.hpp"

namespace {

using malt::c_api::to_intruder;
using malt::c_api::to_options;
using malt::c_api::to_soil;

static_assert(std::is_trivially_copyable_v<malt::Model<double>>, "C storage needs a trivially copyable model");
static_assert(sizeof(malt::Model<double>) <= sizeof(malt_model), "malt_model storage too small");
static_assert(sizeof(malt::Model<float>) <= sizeof(malt_modelf), "malt_modelf storage too small");
static_assert(alignof(malt::Model<double>) <= alignof(malt_model), "malt_model alignment");
// malt.h's shape codes are the values of malt::Shape, one per row of kShapes.
static_assert(MALT_CONE == static_cast<int>(malt::Shape::cone), "MALT_CONE");
static_assert(MALT_SQUARE_PYRAMID == static_cast<int>(malt::Shape::square_pyramid), "MALT_SQUARE_PYRAMID");
static_assert(MALT_TRIANGULAR_PRISM == static_cast<int>(malt::Shape::triangular_prism), "MALT_TRIANGULAR_PRISM");
static_assert(malt::shape_count == 3, "a new shape needs its MALT_ code in malt.h and a line above");
constexpr int flag(malt::ForceFlag f) { return static_cast<int>(f); }
static_assert(MALT_FLAG_BEYOND_TESTED == flag(malt::flag_beyond_tested) && MALT_FLAG_PAST_BODY == flag(malt::flag_past_body) &&
                  MALT_FLAG_PAST_TIP == flag(malt::flag_past_tip) &&
                  MALT_FLAG_ABOVE_SURFACE == flag(malt::flag_above_surface),
              "malt.h's flags are malt::ForceFlag");
static_assert(MALT_FIELD_DEPTH == static_cast<int>(malt::Field::depth), "malt.h's fields are malt::Field");

template <typename T, typename Storage>
malt_status configure(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                      Storage* model, malt_field* bad_field) {
  if (bad_field != nullptr) *bad_field = MALT_FIELD_NONE;
  if (soil == nullptr || tool == nullptr || opt == nullptr || model == nullptr) return MALT_INCONSISTENT;
  malt::Model<T> m;
  const malt::ConfigResult r = malt::Model<T>::configure(to_soil<T>(*soil), to_intruder<T>(*tool), to_options(*opt), m);
  if (!r.ok()) {
    if (bad_field != nullptr) *bad_field = static_cast<malt_field>(r.field);
    return static_cast<malt_status>(r.status);
  }
  std::memcpy(model->opaque_, &m, sizeof m);
  return MALT_OK;
}

template <typename T, typename Storage>
const malt::Model<T>* view(const Storage* s) {
  return std::launder(reinterpret_cast<const malt::Model<T>*>(s->opaque_));
}

template <typename T, typename Storage>
void init(Storage* s) {
  if (s == nullptr) return;
  const malt::Model<T> blank;
  std::memcpy(s->opaque_, &blank, sizeof blank);
}

template <typename R, typename T, typename Storage>
R force(const Storage* model, T depth) {
  R out{};
  if (model == nullptr) {
    out.status = MALT_INCONSISTENT;
    return out;
  }
  const malt::ForceResult<T> f = view<T>(model)->force(depth);
  out.force = f.force;
  out.friction = f.friction;
  out.cohesion = f.cohesion;
  out.slope = f.slope;
  out.status = static_cast<malt_status>(f.status);
  out.flags = f.flags;
  return out;
}

template <typename R, typename T, typename Storage>
malt_status force_batch(const Storage* model, const T* depths, R* out, size_t count) {
  if (count > 0 && (model == nullptr || depths == nullptr || out == nullptr)) return MALT_INCONSISTENT;
  malt_status worst = MALT_OK;
  for (size_t i = 0; i < count; ++i) {
    out[i] = force<R>(model, depths[i]);
    if (out[i].status > worst) worst = out[i].status;
  }
  return worst;
}

}  // namespace

extern "C" {

void malt_soil_default(malt_soil* soil) {
  if (soil == nullptr) return;
  const malt::Soil d;
  *soil = malt_soil{d.friction_angle, d.grain_density, d.packing_fraction, d.gravity, d.cohesion, d.grain_friction};
}

void malt_intruder_default(malt_intruder* tool) {
  if (tool == nullptr) return;
  const malt::Intruder d;
  *tool = malt_intruder{static_cast<int>(d.shape), d.tip_half_angle, d.base_half_width, d.prism_length,
                        d.body_length, d.interface_friction, d.tooth_count};
}

void malt_options_default(malt_options* opt) {
  if (opt == nullptr) return;
  const malt::Options d;
  *opt = malt_options{static_cast<int>(d.failure_mode), static_cast<int>(d.cohesion_rule), d.interface_friction ? 1 : 0,
                      static_cast<int>(d.accuracy)};
}

malt_status malt_configure(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                           malt_model* model, malt_field* bad_field) {
  return configure<double>(soil, tool, opt, model, bad_field);
}

malt_status malt_configuref(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                            malt_modelf* model, malt_field* bad_field) {
  return configure<float>(soil, tool, opt, model, bad_field);
}

void malt_model_init(malt_model* model) { init<double>(model); }
void malt_modelf_init(malt_modelf* model) { init<float>(model); }

malt_force_result malt_force(const malt_model* model, double depth) {
  return force<malt_force_result>(model, depth);
}

malt_force_resultf malt_forcef(const malt_modelf* model, float depth) {
  return force<malt_force_resultf>(model, depth);
}

malt_status malt_force_batch(const malt_model* model, const double* depths, malt_force_result* out, size_t count) {
  return force_batch(model, depths, out, count);
}

malt_status malt_force_batchf(const malt_modelf* model, const float* depths, malt_force_resultf* out, size_t count) {
  return force_batch(model, depths, out, count);
}

malt_status malt_field_range(malt_field field, const malt_soil* soil, const malt_intruder* tool,
                             const malt_options* opt, malt_range* out) {
  if (out == nullptr) return MALT_INCONSISTENT;
  const bool none = soil == nullptr && tool == nullptr && opt == nullptr;
  const bool all = soil != nullptr && tool != nullptr && opt != nullptr;
  if (!none && !all) return MALT_INCONSISTENT;
  const auto f = static_cast<malt::Field>(field);
  if (field <= MALT_FIELD_NONE || field > MALT_FIELD_DEPTH) return MALT_OUT_OF_RANGE;
  const malt::FieldRange<double> r =
      none ? malt::field_range<double>(f)
           : malt::field_range(f, to_soil<double>(*soil), to_intruder<double>(*tool), to_options(*opt));
  *out = malt_range{r.lo, r.hi, r.lo_open ? 1 : 0, r.infinity_ok ? 1 : 0, r.integer ? 1 : 0, r.used ? 1 : 0,
                    r.depends ? 1 : 0, r.unit, r.note};
  return MALT_OK;
}

malt_status malt_coefficients_get(const malt_model* model, malt_coefficients* out) {
  if (model == nullptr || out == nullptr) return MALT_INCONSISTENT;
  const malt::Model<double>* m = view<double>(model);
  if (!m->configured()) return MALT_NOT_CONFIGURED;
  const malt::Coefficients<double>& c = m->coefficients();
  *out = malt_coefficients{c.K_phi, c.K_c, c.failure.K_phi, c.failure.K_c, c.friction_factor,
                           c.n, c.tip_correction, c.bulk_cohesion, c.characteristic_depth};
  return MALT_OK;
}

const char* malt_status_name(malt_status status) { return malt::status_name(static_cast<malt::Status>(status)); }
const char* malt_field_name(malt_field field) { return malt::field_name(static_cast<malt::Field>(field)); }

}  // extern "C"
