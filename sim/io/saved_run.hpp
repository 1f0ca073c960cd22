// A checkpoint's run as read from its bytes, before anything of it is used:
// io/checkpoint.cpp reads it, check_saved_run() decides whether it may be
// used, and only then does it replace a run's state. A forged or damaged
// checkpoint with a valid checksum (counts, offsets, indices or physical
// values that no run can produce) is refused here, naming the first bad
// field, and the run it was to be loaded into is left untouched.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "engine/neighbor_list.hpp"
#include "engine/world.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

namespace malt::sim {

struct SavedRun {
  RunState state;
  double time{0};  ///< simulated [s]
  long steps{0};
  IntruderState intruder;
  // The grains, in their saved order (structure of arrays, as Particles).
  std::vector<Vec3> x, v, w, f, t;
  std::vector<double> r;
  std::vector<std::uint32_t> id;
  std::vector<PairHistory> floor, intruder_contact;
  std::vector<Vec3> x_at_build;
  std::vector<std::uint32_t> offsets;  ///< neighbour list of grain i: entries [offsets[i], offsets[i + 1])
  std::vector<NeighborEntry> entries;
  std::vector<std::uint32_t> pinned;  ///< stable ids, ascending (World::pin); version 4: none
};

/// Empty when `saved` is a state that a run of `scene` can reach (as far as
/// using it safely needs: every count, index and offset in range, every
/// number finite and physical); otherwise what is wrong, e.g. "grain 3
/// (id 17): radius -0.001 m is outside the scene's radii [0.00085, 0.00115] m".
std::string check_saved_run(const SavedRun& saved, const Scene& scene);

}  // namespace malt::sim
