// The intruder of intruder_surface.hpp as a closed triangle mesh, for what
// needs a surface made of triangles rather than the engine's exact analytic
// one: ParaView snapshots (io/vtk_writer.hpp) and the LIGGGHTS deck, whose
// walls are STL meshes (liggghts/deck_writer.hpp).
//
// Frame: the apex at the origin, tip pointing down (-z), the body above up to
// g.height(); the same frame as IntruderSurface::query. The square pyramid and
// the triangular prism are polyhedra, meshed exactly from IntruderSurface's
// faces; the cone is the inscribed polyhedron with `segments` facets around
// (its volume is short of the cone's by the factor sin(2π/n)·n/(2π), 0.16 %
// at 64).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/particles.hpp"
#include "geometry/intruder_surface.hpp"

namespace malt::sim {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  /// Indices into `vertices`, counter-clockwise seen from outside (the
  /// right-hand normal points out of the solid). Every vertex is shared by
  /// its triangles, so the mesh is closed: each edge belongs to two triangles.
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// `segments` (cone only) is clamped to at least 3.
TriangleMesh intruder_mesh(const IntruderGeometry& g, int segments = 64);

/// Unit outward normal of triangle k (zero for a degenerate one).
Vec3 triangle_normal(const TriangleMesh& m, std::size_t k);

/// Volume enclosed (divergence theorem: Σ a·(b×c)/6); positive when outward.
double mesh_volume(const TriangleMesh& m);

/// ASCII STL of the mesh moved by `offset` (STL has no shared vertices: every
/// facet repeats its three corners). Written atomically (path.tmp, rename).
bool write_stl_ascii(const TriangleMesh& m, const Vec3& offset, const std::string& path, std::string& error);

}  // namespace malt::sim
