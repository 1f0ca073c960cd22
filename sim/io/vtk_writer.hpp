// Snapshots for ParaView in the legacy VTK format (ASCII, "DataFile Version
// 3.0"): one file per snapshot, readable by ParaView, VisIt and every VTK
// since 4.x without plugins. Grains are POLYDATA points with one VERTEX cell
// each (without cells ParaView draws nothing in its default Surface view);
// glyph them by the `radius` point array to see spheres. The intruder is a
// POLYDATA triangle mesh in the same world frame.
#pragma once
#include <string>

#include "engine/particles.hpp"
#include "geometry/intruder_mesh.hpp"

namespace malt::sim {

/// Point data: radius [m] (the active scalars), velocity [m/s] (vector), id
/// (stable identity, a field array).
/// Written atomically (path.tmp, then rename).
bool write_particles_vtk(const Particles& p, const std::string& path, std::string& error);

/// The mesh moved by `offset` (e.g. the intruder's apex position).
bool write_mesh_vtk(const TriangleMesh& m, const Vec3& offset, const std::string& path, std::string& error);

}  // namespace malt::sim
