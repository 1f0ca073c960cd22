// A penetration run as the validation pipeline's LCM messages (msgs/lcm):
// header, samples and run end, on the simulated clock (utime = simulated
// time in µs) so that the same scene gives byte-identical logs.
#pragma once
#include <string>

#include "malt_rt/dem_run_end_t.hpp"
#include "malt_rt/dem_run_header_t.hpp"
#include "malt_rt/penetration_sample_t.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim {

/// dem_run_end_t.status (and write_results' status): how a run ended.
namespace run_end_status {
constexpr int complete = 0;
constexpr int interrupted = 1;  ///< a checkpoint was written
constexpr int failed = 2;
}  // namespace run_end_status

std::string run_id_of(const Scene& s);
malt_rt::dem_run_header_t run_header(const PenetrationRun& run);
malt_rt::penetration_sample_t run_sample(const PenetrationRun& run, const Sample& s, int index);
malt_rt::dem_run_end_t run_end(const PenetrationRun& run, int status, double wall_time, const std::string& message);

}  // namespace malt::sim
