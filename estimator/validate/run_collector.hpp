#pragma once
// Gathers DEM runs from LCM messages (live or from a log): decodes each
// message by channel, checks its type fingerprint, and files samples under
// their run's header. Bad input is diagnosed and counted, never guessed at.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "malt_rt/dem_run_end_t.hpp"
#include "malt_rt/dem_run_header_t.hpp"
#include "malt_rt/penetration_sample_t.hpp"
#include "validate/diagnostics.hpp"



namespace malt::validate {

struct Sample {
  std::int32_t index{0};
  std::int64_t utime{0};
  double depth{0};    ///< [m]
  double force_z{0};  ///< [N]
};

struct Run {
  malt_rt::dem_run_header_t header;
  std::vector<Sample> samples;  ///< sorted by index once finish() ran
  bool ended{false};
  std::int8_t end_status{-1};
  std::int32_t samples_sent{-1};
};

class RunCollector {
 public:
  /// One LCM message; `where` locates it for diagnostics ("log.lcm event 12").
  void on_message(const std::string& channel, const void* data, std::size_t size, const std::string& where);
  /// Sorts samples and reports runs that never ended or lost samples.
  void finish();

  /// Runs in the order their headers arrived.
  std::vector<const Run*> runs() const;
  std::size_t ended_runs() const;
  Diagnostics& diagnostics() { return diagnostics_; }
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  void on_header(const malt_rt::dem_run_header_t& h, const std::string& where);
  void on_sample(const malt_rt::penetration_sample_t& s, const std::string& where);
  void on_end(const malt_rt::dem_run_end_t& e, const std::string& where);

  std::map<std::string, Run> runs_;
  std::vector<std::string> order_;
  std::map<std::string, std::map<std::int32_t, bool>> seen_;  // run -> indices seen
  Diagnostics diagnostics_;
};

}  // namespace malt::validate
