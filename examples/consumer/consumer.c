/* A C controller's use of the installed MALT-RT core: configure once, then
 * one force per control tick. Prints F_p at the depth given (m, default
 * 0.03), in double and float, then shows a refused input by name.
 * consumer.cpp does the same through the C++ API and prints the same lines. */
#include <stdio.h>
#include <stdlib.h>

#include <malt.h>

int main(int argc, char** argv) {
  const double depth = argc > 1 ? strtod(argv[1], NULL) : 0.03;
  malt_soil soil;
  malt_intruder tool;
  malt_options opt;
  malt_model model;
  malt_modelf modelf;
  malt_field bad = MALT_FIELD_NONE;
  malt_soil_default(&soil); /* the paper's type C bed */
  malt_intruder_default(&tool); /* 30 deg cone */
  malt_options_default(&opt);
  soil.cohesion = 800.0; /* Pa */
  tool.tooth_count = 5;
  if (malt_configure(&soil, &tool, &opt, &model, &bad) != MALT_OK ||
      malt_configuref(&soil, &tool, &opt, &modelf, &bad) != MALT_OK) {
    fprintf(stderr, "consumer: model rejects %s\n", malt_field_name(bad));
    return 1;
  }
  const malt_force_result f = malt_force(&model, depth);
  const malt_force_resultf ff = malt_forcef(&modelf, (float)depth);
  printf("double: F_p %.9e N, friction %.9e N, cohesion %.9e N, status %s\n", f.force, f.friction, f.cohesion,
         malt_status_name(f.status));
  printf("float: F_p %.5e N, status %s\n", (double)ff.force, malt_status_name(ff.status));

  soil.gravity = -9.8;
  const malt_status s = malt_configure(&soil, &tool, &opt, &model, &bad);
  printf("refused: %s (%s)\n", malt_field_name(bad), malt_status_name(s));
  return f.status == MALT_OK && ff.status == MALT_OK && s != MALT_OK ? 0 : 1;
}
