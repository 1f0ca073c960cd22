// Umbrella header of the MALT-RT estimator core.
#pragma once
#include "malt/coefficients.hpp"
#include "malt/geometry.hpp"
#include "malt/identifier.hpp"
#include "malt/field_range.hpp"
#include "malt/limits.hpp"
#include "malt/model.hpp"
#include "malt/params.hpp"
#include "malt/status.hpp"
