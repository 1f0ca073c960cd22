// A C++ controller's use of the installed MALT-RT core (malt/malt.hpp):
// the same model and output lines as consumer.c, so the two can be compared.
#include <cstdio>
#include <cstdlib>

#include <malt/malt.hpp>

int main(int argc, char** argv) {
  const double depth = argc > 1 ? std::strtod(argv[1], nullptr) : 0.03;
  malt::Soil soil;  // defaults: the paper's type C bed
  malt::Intruder tool;  // 30 deg cone
  soil.cohesion = 800.0;  // Pa
  tool.tooth_count = 5;
  malt::Modeld model;
  malt::Modelf modelf;
  malt::ConfigResult r = malt::Modeld::configure(soil, tool, malt::Options{}, model);
  if (r.ok()) {
    malt::Soilf soilf;
    malt::Intruderf toolf;
    soilf.cohesion = 800.0f;
    toolf.tooth_count = 5;
    r = malt::Modelf::configure(soilf, toolf, malt::Options{}, modelf);
  }
  if (!r.ok()) {
    std::fprintf(stderr, "consumer: model rejects %s\n", malt::field_name(r.field));
    return 1;
  }
  const malt::ForceResult<double> f = model.force(depth);
  const malt::ForceResult<float> ff = modelf.force(static_cast<float>(depth));
  std::printf("double: F_p %.9e N, friction %.9e N, cohesion %.9e N, status %s\n", f.force, f.friction, f.cohesion,
              malt::status_name(f.status));
  std::printf("float: F_p %.5e N, status %s\n", static_cast<double>(ff.force), malt::status_name(ff.status));

  soil.gravity = -9.8;
  const malt::ConfigResult bad = malt::Modeld::configure(soil, tool, malt::Options{}, model);
  std::printf("refused: %s (%s)\n", malt::field_name(bad.field), malt::status_name(bad.status));
  return f.status == malt::Status::ok && ff.status == malt::Status::ok && !bad.ok() ? 0 : 1;
}
