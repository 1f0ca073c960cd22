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

  if (failures == 0) printf("c_api: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
