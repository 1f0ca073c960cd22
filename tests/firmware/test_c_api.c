/* The C API exercised from C: configure, force, float variant, errors,
 * batch, coefficients. Exits non-zero on the first failed check. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "malt.h"

static int failures = 0;
#define CHECK(cond)                                                  \
  do {                                                               \
    if (!(cond)) {                                                   \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                    \
    }                                                                \
  } while (0)

int main(void) {
  malt_soil soil;
  malt_intruder tool;
  malt_options opt;
  malt_model model;
  malt_modelf modelf;
  malt_field bad = MALT_FIELD_DEPTH;
  malt_soil_default(&soil);
  malt_intruder_default(&tool);
  malt_options_default(&opt);
  malt_model_init(&model);
  malt_modelf_init(&modelf);

  /* Not configured yet. */
  CHECK(malt_force(&model, 0.01).status == MALT_NOT_CONFIGURED);

  soil.cohesion = 800.0;
  CHECK(malt_configure(&soil, &tool, &opt, &model, &bad) == MALT_OK);
  CHECK(bad == MALT_FIELD_NONE);
  CHECK(malt_configuref(&soil, &tool, &opt, &modelf, &bad) == MALT_OK);

  malt_force_result f = malt_force(&model, 0.03);
  malt_force_resultf ff = malt_forcef(&modelf, 0.03f);
  CHECK(f.status == MALT_OK);
  CHECK(f.force > 0.0 && fabs(f.force - (f.friction + f.cohesion)) < 1e-9 * f.force);
  CHECK(fabs((double)ff.force - f.force) < 1e-4 * f.force);
  CHECK(f.slope > 0.0);

  malt_coefficients c;
  CHECK(malt_coefficients_get(&model, &c) == MALT_OK);
  CHECK(c.K_phi_mode > 104.0 && c.K_phi_mode < 105.0); /* type C, general failure (Eq. 7) */
  CHECK(fabs(c.K_phi - c.friction_factor * c.K_phi_mode) < 1e-9 * c.K_phi); /* Eq. 15, n = 0.42 */
  CHECK(c.bulk_cohesion == 800.0);

  /* A NaN field is rejected by name and the model keeps its last good state. */
  malt_soil broken = soil;
  broken.packing_fraction = NAN;
  CHECK(malt_configure(&broken, &tool, &opt, &model, &bad) == MALT_NOT_FINITE);
  CHECK(bad == MALT_FIELD_PACKING_FRACTION);
  CHECK(strcmp(malt_field_name(bad), "soil.packing_fraction") == 0);
  CHECK(malt_force(&model, 0.03).force == f.force);

  /* Flat punch rejected. */
  malt_intruder flat = tool;
  flat.tip_half_angle = 1.5707963267948966;
  CHECK(malt_configure(&soil, &flat, &opt, &model, &bad) == MALT_OUT_OF_RANGE);
  CHECK(bad == MALT_FIELD_TIP_HALF_ANGLE);

  /* Bad enum from C. */
  malt_intruder weird = tool;
  weird.shape = 42;
  CHECK(malt_configure(&soil, &weird, &opt, &model, &bad) == MALT_OUT_OF_RANGE);
  CHECK(bad == MALT_FIELD_SHAPE);

  /* NaN depth, batch. */
  CHECK(malt_force(&model, NAN).status == MALT_NOT_FINITE);
  double depths[3] = {0.0, 0.02, 0.04};
  malt_force_result out[3];
  CHECK(malt_force_batch(&model, depths, out, 3) == MALT_OK);
  CHECK(out[0].force == 0.0 && out[1].force < out[2].force);
  float depthsf[2] = {0.01f, NAN};
  malt_force_resultf outf[2];
  CHECK(malt_force_batchf(&modelf, depthsf, outf, 2) == MALT_NOT_FINITE);

  /* Null pointers are refused, not dereferenced. */
  CHECK(malt_configure(NULL, &tool, &opt, &model, &bad) == MALT_INCONSISTENT);
  CHECK(malt_force(NULL, 0.1).status == MALT_INCONSISTENT);
  CHECK(strcmp(malt_status_name(MALT_OUT_OF_RANGE), "out of range") == 0);

  /* The range a refused field had to be in (the same table configure uses). */
  malt_range range;
  CHECK(malt_field_range(MALT_FIELD_TIP_HALF_ANGLE, NULL, NULL, NULL, &range) == MALT_OK);
  CHECK(range.hi < flat.tip_half_angle && range.lo > 0.0 && strcmp(range.unit, "rad") == 0);
  CHECK(malt_field_range(MALT_FIELD_BODY_LENGTH, NULL, NULL, NULL, &range) == MALT_OK);
  CHECK(range.infinity_ok && isinf(range.hi));
  CHECK(malt_field_range(MALT_FIELD_TOOTH_COUNT, NULL, NULL, NULL, &range) == MALT_OK);
  CHECK(range.integer && range.lo == 1.0 && range.hi == 1024.0);
  /* Punching with the table7 rule: mu_gg >= psi C / 1e9 (C' stays finite). */
  malt_soil cohesive = soil;
  cohesive.cohesion = 5e8;
  cohesive.grain_friction = 1e-300;
  malt_options punching = opt;
  punching.failure_mode = MALT_PUNCHING;
  CHECK(malt_configure(&cohesive, &tool, &punching, &model, &bad) == MALT_INCONSISTENT);
  CHECK(bad == MALT_FIELD_GRAIN_FRICTION);
  CHECK(malt_field_range(bad, &cohesive, &tool, &punching, &range) == MALT_OK);
  CHECK(range.depends && fabs(range.lo - cohesive.packing_fraction * 5e8 / 1e9) < 1e-15 && range.note[0] != 0);
  CHECK(malt_field_range(MALT_FIELD_GRAIN_FRICTION, &cohesive, NULL, &punching, &range) == MALT_INCONSISTENT);
  CHECK(malt_field_range((malt_field)99, NULL, NULL, NULL, &range) == MALT_OUT_OF_RANGE);
  /* The cohesion rule that reads C as a measured bulk cohesion. */
  punching.cohesion_rule = MALT_COHESION_AS_GIVEN;
  cohesive.grain_friction = 0.8;
  CHECK(malt_configure(&cohesive, &tool, &punching, &model, &bad) == MALT_OK);
  CHECK(malt_coefficients_get(&model, &c) == MALT_OK && c.bulk_cohesion == 5e8);
  /* Defaults: table7 and the fast accuracy setting. */
  CHECK(opt.cohesion_rule == MALT_COHESION_TABLE7 && opt.accuracy == MALT_ACCURACY_FAST);

  /* The online identifier: samples of the type C cone with C = 800 Pa
   * (the model's own forces, no noise, the surface known) give phi back. */
  {
    malt_soil truth_soil = soil;
    truth_soil.cohesion = 800.0;
    malt_model truth;
    CHECK(malt_configure(&truth_soil, &tool, &opt, &truth, &bad) == MALT_OK);
    malt_identifier_config icfg;
    malt_identifier_config_default(&icfg);
    icfg.offset_half_range = 0.0;
    icfg.offset_count = 1;
    malt_identifier id;
    malt_identifierf idf;
    int setting = -1;
    CHECK(malt_identifier_configure(&soil, &tool, &opt, &icfg, &id, &bad, &setting) == MALT_OK);
    CHECK(setting == MALT_SETTING_NONE);
    CHECK(malt_identifier_configuref(&soil, &tool, &opt, &icfg, &idf, &bad, &setting) == MALT_OK);
    for (int i = 1; i <= 300; ++i) {
      const double z = 0.0003 * i;
      const double f = malt_force(&truth, z).force;
      CHECK(malt_identifier_update(&id, z, f) == MALT_SAMPLE_ACCEPTED);
      CHECK(malt_identifier_updatef(&idf, (float)z, (float)f) == MALT_SAMPLE_ACCEPTED);
    }
    CHECK(malt_identifier_update(&id, NAN, 1.0) == MALT_SAMPLE_REJECTED_INPUT);
    CHECK(malt_identifier_update(&id, 0.001, 1.0) == MALT_SAMPLE_IGNORED_MOTION);
    malt_soil_estimate est, estf;
    CHECK(malt_identifier_estimate(&id, &est) == MALT_OK);
    CHECK(malt_identifier_estimatef(&idf, &estf) == MALT_OK);
    CHECK(est.valid && est.mode == MALT_GENERAL_FAILURE);
    CHECK(fabs(est.friction_angle - soil.friction_angle) < 1e-6);
    CHECK(fabs(est.bulk_cohesion - 800.0) < 0.01);
    CHECK(fabs(estf.friction_angle - soil.friction_angle) < 1e-3);
    CHECK(est.rejected == 1 && est.ignored == 1 && (est.flags & MALT_ID_FLAG_MOTION_IGNORED));
    icfg.forgetting_factor = 2.0;
    CHECK(malt_identifier_configure(&soil, &tool, &opt, &icfg, &id, &bad, &setting) == MALT_OUT_OF_RANGE);
    CHECK(setting == MALT_SETTING_FORGETTING_FACTOR);
    CHECK(strcmp(malt_identifier_setting_name(setting), "identifier.forgetting_factor") == 0);
    CHECK(malt_identifier_estimate(NULL, &est) == MALT_INCONSISTENT);
  }

  if (failures == 0) printf("c_api: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
