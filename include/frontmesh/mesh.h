// frontmesh mesh: the output of the pipeline, plain and NumPy-shaped.
//
//   points          N x 2   node coordinates
//   node_entity     N       the model entity a node lies on (dim 0 point, 1 curve with its
//                           parameter u, 2 surface interior)
//   triangles       M x 3   node indices, counter-clockwise
//   triangle_surface M      surface id of each triangle
//   neighbours      M x 3   neighbours[t][k] = triangle across the edge opposite to corner k
//                           (kNone on the boundary)
//   edges           K x 2   boundary line elements, oriented along their curve (increasing u)
//   edge_curve      K       curve id of each line element
//   point_nodes             geometry points that are nodes (curve ends): (point id, node)
// plus a copy of the model's entities and physical groups, so that writers need nothing else.
// Node indices are 0-based here; writers number nodes 1..N in this order.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "frontmesh/core.h"

namespace frontmesh {

inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct NodeEntity {
  std::int8_t dim = 2;
  int tag = 0;
  double u = 0.0;  // curve parameter when dim == 1
};

struct MeshEntity {
  int dim = 0;
  int tag = 0;
  BBox box;
  Vec2 point;                      // dim 0: the coordinates
  std::vector<int> bounding;       // dim 1: start/end point tags (end negative, as MSH 4.1);
                                   // dim 2: signed curve tags of its loops
  std::vector<int> physical_tags;  // physical groups containing this entity
};

struct MeshPhysical {
  int dim = 0;
  int tag = 0;
  std::string name;
};

struct Mesh {
  std::vector<Vec2> points;
  std::vector<NodeEntity> node_entity;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<int> triangle_surface;
  std::vector<std::array<std::uint32_t, 3>> neighbours;
  std::vector<std::array<std::uint32_t, 2>> edges;
  std::vector<int> edge_curve;
  std::vector<std::pair<int, std::uint32_t>> point_nodes;
  std::vector<MeshEntity> entities;  // points, then curves, then surfaces, each by tag
  std::vector<MeshPhysical> physicals;

  std::size_t node_count() const { return points.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
  // Fills `neighbours` from `triangles` (edges shared by exactly two triangles).
  void compute_neighbours();
  // Pairs only the edges without a neighbour yet (kNone in `neighbours`, which has one entry per
  // triangle): for a table filled part by part, such as each surface's from its half-edges, the
  // edges the parts share. On a table of kNone only, it is compute_neighbours.
  void complete_neighbours();
};

}  // namespace frontmesh
