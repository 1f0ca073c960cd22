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
 *
 * A refused value: malt_field_range() gives the range the field had to be
 * in, the same range that the node's configuration and `malt predict` quote
 * for the same value (they all validate through malt::Model::validate).
 *
 * Cohesion rule (opt.cohesion_rule), for punching only (general failure
 * uses C' = C under both rules):
 *   MALT_COHESION_TABLE7 (default): soil.cohesion is the DEM's interparticle
 *     parameter C, as in the paper's modified model (Table 7), and the model
 *     uses C' = psi C / mu_gg: type A, C = 100 Pa, mu_gg = 0.1 -> C' = 600 Pa.
 *   MALT_COHESION_AS_GIVEN: soil.cohesion is already the bulk cohesion C'
 *     (a shear-box or triaxial value): C' = C.
 *     malt_options_default(&opt); opt.cohesion_rule = MALT_COHESION_AS_GIVEN;
 *     soil.cohesion = 450.0;  (measured bulk cohesion [Pa])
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
/* force() flags. PAST_TIP: the body above the tip is in the bed and adds
 * K_phi rho_g psi g S(h) (z - h) without f(Theta). BEYOND_TESTED: the tip is
 * more than 3 widths (2 l) below full burial, z > h + 6 l, far past the
 * paper's runs (which end at z = h): the force is an extrapolation. */
enum { MALT_FLAG_ABOVE_SURFACE = 1, MALT_FLAG_PAST_TIP = 2, MALT_FLAG_PAST_BODY = 4, MALT_FLAG_BEYOND_TESTED = 8 };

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
  int cohesion_rule;      /* MALT_COHESION_TABLE7 (default) or MALT_COHESION_AS_GIVEN: see above */
  int interface_friction; /* nonzero: apply Eq. 15 */
  int accuracy;           /* MALT_ACCURACY_*, default FAST (quickest and most accurate but HIGH in double) */
} malt_options;

/* The accepted range of one field, SI units (angles in rad). */
typedef struct malt_range {
  double lo, hi;      /* bounds; hi is +inf where infinity_ok */
  int lo_open;        /* nonzero: lo itself is refused, (lo, hi] */
  int infinity_ok;    /* nonzero: +inf is accepted (body_length) */
  int integer;        /* nonzero: whole numbers only (counts, enum codes) */
  int used;           /* zero: these inputs ignore the field (prism_length of a cone) */
  int depends;        /* nonzero: the bounds depend on other fields, see note */
  const char* unit;   /* "" when dimensionless or a code; never NULL */
  const char* note;   /* why a dependent bound; "" otherwise; never NULL */
} malt_range;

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

/* The range `field` must lie in, given the other inputs (mu_gg's lower bound
 * depends on psi, C, the failure mode and the cohesion rule). soil, tool and
 * opt may all be NULL: the field's range on its own. MALT_INCONSISTENT if
 * out is NULL or only some of soil, tool, opt are; MALT_OUT_OF_RANGE for an
 * unknown field. */
malt_status malt_field_range(malt_field field, const malt_soil* soil, const malt_intruder* tool,
                             const malt_options* opt, malt_range* out);

const char* malt_status_name(malt_status status);
const char* malt_field_name(malt_field field);

/* ---- Online soil identifier (penetrometer mode; docs/identifier.md) ----
 * From measured force and depth while pushing in: phi and C' with 1-sigma
 * uncertainties, for both failure modes, and the chosen one.
 *   malt_identifier id; malt_identifier_config cfg; malt_identifier_config_default(&cfg);
 *   malt_identifier_configure(&soil, &tool, &opt, &cfg, &id, &bad_field, &bad_setting);
 *   malt_identifier_update(&id, depth_m, force_n);       every sample
 *   malt_identifier_estimate(&id, &est);                 at the rate needed
 * soil: rho_g, psi, g are used (phi, C, mu_gg are what is identified). */
typedef enum malt_sample_status {
  MALT_SAMPLE_ACCEPTED = 0, MALT_SAMPLE_IGNORED_MOTION = 1, MALT_SAMPLE_REJECTED_INPUT = 2,
  MALT_SAMPLE_REJECTED_OUTLIER = 3, MALT_SAMPLE_NOT_CONFIGURED = 4
} malt_sample_status;
enum { MALT_MODE_AUTO = 0, MALT_MODE_GENERAL = 1, MALT_MODE_PUNCHING = 2 };
enum {
  MALT_ID_FLAG_DEPTH_RANGE = 1, MALT_ID_FLAG_NOT_SEPARABLE = 2, MALT_ID_FLAG_OFFSET_NOT_SEPARABLE = 4,
  MALT_ID_FLAG_OUTSIDE_MODEL = 8, MALT_ID_FLAG_MODE_AMBIGUOUS = 16, MALT_ID_FLAG_MOTION_IGNORED = 32,
  MALT_ID_FLAG_INPUT_REJECTED = 64
};
/* A refused setting (malt_identifier_configure's *bad_setting). */
enum {
  MALT_SETTING_NONE = 0, MALT_SETTING_FORGETTING_FACTOR, MALT_SETTING_OFFSET_HALF_RANGE, MALT_SETTING_OFFSET_COUNT,
  MALT_SETTING_MIN_DEPTH_RANGE, MALT_SETTING_MIN_SAMPLES, MALT_SETTING_CONDITION_LIMIT, MALT_SETTING_GATE_SIGMAS,
  MALT_SETTING_FORCE_FLOOR, MALT_SETTING_FORCE_MAX, MALT_SETTING_MODE_BOUNDARY, MALT_SETTING_MODE
};

typedef struct malt_identifier_config {
  double forgetting_factor;  /* lambda per accepted sample, (0.5, 1] */
  double offset_half_range;  /* z0 searched in [-w, w] [m]; 0: surface known */
  int offset_count;          /* odd, 1..9 */
  double min_depth_range;    /* [m] */
  int min_samples;
  double condition_limit;    /* (a, b) separability threshold */
  double gate_sigmas;        /* outlier gate; 0 off */
  double force_floor;        /* [N] */
  double force_max;          /* [N] */
  double mode_boundary;      /* phi boundary of MALT_MODE_AUTO [rad] */
  int mode;                  /* MALT_MODE_* */
} malt_identifier_config;

typedef struct malt_soil_candidate {
  double friction_angle, friction_angle_sigma; /* [rad] */
  double bulk_cohesion, bulk_cohesion_sigma;   /* C' [Pa] */
  double a, b, a_sigma, b_sigma;               /* gains [N/m^3], [N/m^2] */
  int in_regime, outside_model;
} malt_soil_candidate;

typedef struct malt_soil_estimate {
  int valid;
  int mode;                                    /* MALT_GENERAL_FAILURE or MALT_PUNCHING */
  malt_soil_candidate candidates[2];           /* [MALT_GENERAL_FAILURE], [MALT_PUNCHING] */
  double friction_angle, friction_angle_sigma; /* of the chosen mode [rad] */
  double bulk_cohesion, bulk_cohesion_sigma;   /* [Pa] */
  double surface_offset, surface_offset_sigma; /* z0 [m] */
  double condition, residual_rms, depth_range;
  uint32_t accepted, ignored, rejected, outliers;
  uint16_t flags;                              /* MALT_ID_FLAG_* */
} malt_soil_estimate;

typedef struct malt_identifier { double opaque_[320]; } malt_identifier;
typedef struct malt_identifierf { double opaque_[160]; } malt_identifierf;

void malt_identifier_config_default(malt_identifier_config* cfg);
/* On failure *id is left as it was; *bad_field names a model input or
 * *bad_setting an identifier setting (either may be NULL). */
malt_status malt_identifier_configure(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                                      const malt_identifier_config* cfg, malt_identifier* id,
                                      malt_field* bad_field, int* bad_setting);
malt_status malt_identifier_configuref(const malt_soil* soil, const malt_intruder* tool, const malt_options* opt,
                                       const malt_identifier_config* cfg, malt_identifierf* id,
                                       malt_field* bad_field, int* bad_setting);
malt_sample_status malt_identifier_update(malt_identifier* id, double depth, double force);
malt_sample_status malt_identifier_updatef(malt_identifierf* id, float depth, float force);
/* The estimate in double for both (the float identifier's values widened). */
malt_status malt_identifier_estimate(malt_identifier* id, malt_soil_estimate* out);
malt_status malt_identifier_estimatef(malt_identifierf* id, malt_soil_estimate* out);
void malt_identifier_reset(malt_identifier* id);
void malt_identifier_resetf(malt_identifierf* id);
const char* malt_identifier_setting_name(int setting);

#ifdef __cplusplus
}
#endif

#endif /* MALT_H */
