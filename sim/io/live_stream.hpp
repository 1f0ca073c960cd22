// A run's live LCM stream (output.lcm_url, --lcm-url): the header once,
// before the first sample or the run end, whichever comes first; then
// samples, strain-rate windows and the end. Both engines publish through it.
#pragma once
#include <memory>
#include <string>

#include "protocols/penetration_run.hpp"

namespace lcm {
class LCM;
}

namespace malt::sim {

class LiveStream {
 public:
  LiveStream();
  ~LiveStream();
  /// Without a URL it sends nothing. `engine` goes into the header, as
  /// write_results' (io/run_log.hpp). False if the URL does not open.
  bool open(const std::string& url, const std::string& engine = "malt-sim");
  /// The header's engine, until the header is sent (LIGGGHTS's version is
  /// known once its log starts).
  void set_engine(const std::string& engine) { engine_ = engine; }
  void sample(const PenetrationRun& run, const Sample& s);
  void strain_rate(const PenetrationRun& run, const StrainRateWindow& w);
  void end(const PenetrationRun& run, int status, double wall, const std::string& message);

 private:
  void header(const PenetrationRun& run);
  std::unique_ptr<lcm::LCM> bus_;
  std::string engine_;
  bool header_sent_{false};
};

}  // namespace malt::sim
