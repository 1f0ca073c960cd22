// Spheres of the DEM bed. Structure of arrays of Eigen 3-vectors: the
// integrator and the contact loop stream through each array in order, and
// particles are kept sorted by cell (see neighbor_grid.hpp) so that the
// neighbours of a particle sit close to it in memory.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cstdint>
#include <vector>

namespace malt::sim {

using Vec3 = Eigen::Vector3d;

struct Particles {
  std::vector<Vec3> x;      ///< centre [m]
  std::vector<Vec3> v;      ///< velocity [m/s]
  std::vector<Vec3> w;      ///< angular velocity [rad/s]
  std::vector<Vec3> f;      ///< force, this step [N]
  std::vector<Vec3> t;      ///< torque, this step [N m]
  std::vector<double> r;    ///< radius [m]
  std::vector<double> m;    ///< mass [kg]
  std::vector<double> inv_m;  ///< 1/m [1/kg]
  std::vector<double> inv_i;  ///< 1/I, I = 2/5 m r² [1/(kg m²)]
  std::vector<std::uint32_t> id;  ///< stable identity (survives sorting) [-]

  std::size_t size() const { return x.size(); }
  void add(const Vec3& position, double radius, double density);
  /// Applies a permutation: new index k holds old index order[k].
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace malt::sim
