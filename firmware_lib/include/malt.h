/* C API of the MALT-RT estimator core (extended MALT, Iikawa & Katsuragi 2025).
 * For C controllers and PLC runtimes. Same model as malt::Model<T>: configure
 * once (parameters in double, SI units), then call malt_force / malt_forcef
 * every control tick. No heap, no blocking; every failure is a returned
 * status, and configure names the bad field.
 *
 *   malt_soil soil; malt_intruder tool; malt_options opt; malt_model model;
 *   malt_soil_default(&soil); malt_intruder_default(&tool); malt_options_default(&opt);
 *   malt_field bad;
 *   if (malt_configure(&soil, &tool, &opt, &model, &bad) != MALT_OK) { ...malt_field_name(bad)... }
 *   malt_force_result f = malt_force(&model, depth_m);
 */
#ifndef MALT_H
#define MALT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum malt_status {
  MALT_OK = 0,
  MALT_NOT_FINITE = 16,    /* a NaN or Inf input */
  MALT_OUT_OF_RANGE = 17,  /* outside the documented domain */
  MALT_INCONSISTENT = 18,  /* fields that conflict, or a null pointer */
  MALT_NOT_CONFIGURED = 19 /* force on a model that never configured */
} malt_status;

typedef enum malt_field {
  MALT_FIELD_NONE = 0,
  MALT_FIELD_FRICTION_ANGLE, MALT_FIELD_GRAIN_DENSITY, MALT_FIELD_PACKING_FRACTION,
  MALT_FIELD_GRAVITY, MALT_FIELD_COHESION, MALT_FIELD_GRAIN_FRICTION,
  MALT_FIELD_SHAPE, MALT_FIELD_TIP_HALF_ANGLE, MALT_FIELD_BASE_HALF_WIDTH,
  MALT_FIELD_PRISM_LENGTH, MALT_FIELD_BODY_LENGTH, MALT_FIELD_INTERFACE_FRICTION,
  MALT_FIELD_TOOTH_COUNT, MALT_FIELD_FAILURE_MODE, MALT_FIELD_COHESION_RULE,
  MALT_FIELD_ACCURACY, MALT_FIELD_DEPTH
} malt_field;

enum { MALT_CONE = 0, MALT_SQUARE_PYRAMID = 1, MALT_TRIANGULAR_PRISM = 2 };
enum { MALT_GENERAL_FAILURE = 0, MALT_PUNCHING = 1 };
enum { MALT_COHESION_AS_GIVEN = 0, MALT_COHESION_TABLE7 = 1 };
enum { MALT_ACCURACY_FAST = 0, MALT_ACCURACY_LOW = 1, MALT_ACCURACY_STANDARD = 2, MALT_ACCURACY_HIGH = 3 };
enum { MALT_FLAG_ABOVE_SURFACE = 1, MALT_FLAG_PAST_TIP = 2, MALT_FLAG_PAST_BODY = 4 };

typedef struct malt_soil {
  double friction_angle;   /* phi, angle of repose [rad] */
  double grain_density;    /* rho_g [kg/m^3] */
  double packing_fraction; /* psi [-] */
  double gravity;          /* g [m/s^2] */
  double cohesion;         /* C [Pa] */
  double grain_friction;   /* mu_gg [-] */
} malt_soil;

typedef struct malt_intruder {
  int shape;                 /* MALT_CONE, MALT_SQUARE_PYRAMID, MALT_TRIANGULAR_PRISM */
  double tip_half_angle;     /* Theta [rad] */
  double base_half_width;    /* R or l [m] */
  double prism_length;       /* l_c, prism only [m] */
  double body_length;        /* shaft above the tip [m], HUGE_VAL for endless */
  double interface_friction; /* mu_og [-] */
  uint16_t tooth_count;      /* N identical teeth [-] */
} malt_intruder;

typedef struct malt_options {
  int failure_mode;       /* MALT_GENERAL_FAILURE or MALT_PUNCHING */
  int cohesion_rule;      /* MALT_COHESION_AS_GIVEN or MALT_COHESION_TABLE7 */
  int interface_friction; /* nonzero: apply Eq. 15 */
  int accuracy;           /* MALT_ACCURACY_* */
} malt_options;

typedef struct malt_force_result {
  double force;    /* F_p [N] */
  double friction; /* friction term [N] */
  double cohesion; /* cohesion term [N] */
  double slope;    /* dF_p/dz [N/m] */
  malt_status status;
  uint8_t flags;   /* MALT_FLAG_* */
} malt_force_result;

typedef struct malt_force_resultf {
  float force, friction, cohesion, slope;
  malt_status status;
  uint8_t flags;
} malt_force_resultf;

typedef struct malt_coefficients {
  double K_phi, K_c;            /* as used in Eq. 4 (after Eq. 15) */
  double K_phi_mode, K_c_mode;  /* of the failure mode, before Eq. 15 */
  double friction_factor, n;    /* Eq. 15 */
  double tip_correction;        /* f(Theta), Eq. 9 */
  double bulk_cohesion;         /* C' [Pa] */
  double characteristic_depth;  /* z*, Eq. 11 [m] */
} malt_coefficients;

/* Opaque, fixed-size model storage: declare it anywhere (stack, static). */
typedef struct malt_model { double opaque_[32]; } malt_model;
typedef struct malt_modelf { double opaque_[16]; } malt_modelf;

void malt_soil_default(malt_soil* soil);         /* paper's type C bed, dry */
void malt_intruder_default(malt_intruder* tool); /* paper's 30 deg cone */
void malt_options_default(malt_options* opt);    /* Table 7, general failure */

/* On failure *model is left as it was and *bad_field (if not NULL) names the field. */
malt_status malt_configure(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                           malt_model* model, malt_field* bad_field);
malt_status malt_configuref(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                            malt_modelf* model, malt_field* bad_field);
/* Zero-initialised storage reads as "not configured". */
void malt_model_init(malt_model* model);
void malt_modelf_init(malt_modelf* model);

malt_force_result malt_force(const malt_model* model, double depth);
malt_force_resultf malt_forcef(const malt_modelf* model, float depth);
malt_status malt_force_batch(const malt_model* model, const double* depths, malt_force_result* out, size_t count);
malt_status malt_force_batchf(const malt_modelf* model, const float* depths, malt_force_resultf* out, size_t count);

malt_status malt_coefficients_get(const malt_model* model, malt_coefficients* out);

const char* malt_status_name(malt_status status);
const char* malt_field_name(malt_field field);

#ifdef __cplusplus
}
#endif

#endif /* MALT_H */
