// LCM channel names of MALT-RT (one place, so publishers and subscribers agree).
#pragma once

namespace malt::channels {
constexpr const char* dem_header = "MALT_DEM_HEADER";
constexpr const char* dem_sample = "MALT_DEM_SAMPLE";
constexpr const char* dem_end = "MALT_DEM_END";
constexpr const char* dem_strain_rate = "MALT_DEM_STRAIN_RATE";
constexpr const char* validation = "MALT_VALIDATION";
constexpr const char* force_estimate = "MALT_FORCE_ESTIMATE";
constexpr const char* soil_estimate = "MALT_SOIL_ESTIMATE";
constexpr const char* repose_result = "MALT_REPOSE_RESULT";
}  // namespace malt::channels
