#pragma once
// A model's colours and texture coordinates carried to a surface made from it (the refined,
// remeshed region of a run, before the solver moves it).
#include "planner/mesh.h"
#include "planner/vertex_attributes.h"

namespace planner::fat_grafting {

// `input` (V #V_in x 3, F) with `attributes` (#V_in rows each, or none); `madeV` #V_out x 3 in the
// same unit: the surface made from the input, its first vertices the input's (the refinement and
// the remeshing append vertices, and slide some along the surface, but never renumber them).
// A vertex i < #V_in at exactly (bitwise) the input's position keeps attribute i byte for byte;
// every other vertex (added, or slid along the surface) takes the barycentric blend of the
// corners of the input triangle closest to it, colours rounded (so within the corners' range).
// The closest point is where a split or a slide put the vertex: on the input surface.
// textureImage is carried as it is.
VertexAttributes transferVertexAttributes(const TriMesh& input, const VertexAttributes& attributes, const Vertices& madeV);

}  // namespace planner::fat_grafting
