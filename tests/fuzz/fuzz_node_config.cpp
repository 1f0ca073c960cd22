// libFuzzer target: arbitrary text as the node's TOML configuration. Never
// a crash; an accepted file always yields a model that configures.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "node/node_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  malt::node::FileConfig cfg;
  std::string error;
  if (malt::node::parse_node_config(text, "fuzz.toml", cfg, error)) {
    malt::Modeld m;
    if (!malt::Modeld::configure(cfg.soil, cfg.intruder, cfg.options, m).ok()) std::abort();
  } else if (error.empty()) {
    std::abort();  // a rejection must say why
  }
  return 0;
}
