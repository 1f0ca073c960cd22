// Shared by the DEM simulator's libFuzzer targets (checkpoints, beds): the
// fuzzer's bytes either are a whole checkpoint file (they start with the
// magic "MALTCKPT") or are a payload that this wraps into a file with a
// valid header and checksum, so that mutations reach the fields behind the
// checksum (what a forger can write) instead of stopping at it.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>

#include "engine/world.hpp"
#include "io/checkpoint.hpp"

namespace malt::sim::fuzz {

inline std::string as_checkpoint_file(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.rfind("MALTCKPT", 0) == 0) return bytes;
  std::string file = "MALTCKPT";
  const std::uint32_t version = kCheckpointVersion;
  const std::uint64_t n = bytes.size();
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a, as io/checkpoint.cpp
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  file.append(reinterpret_cast<const char*>(&version), 4);
  file.append(reinterpret_cast<const char*>(&n), 8);
  file += bytes;
  file.append(reinterpret_cast<const char*>(&h), 8);
  return file;
}

/// A loaded state must survive a few steps of the engine (a blow-up or a
/// NaN is an ordinary, reported failure; a crash is not).
inline void step_a_little(World& w) {
  StepError e;
  for (int k = 0; k < 3 && w.step(e); ++k) {
  }
}

}  // namespace malt::sim::fuzz
