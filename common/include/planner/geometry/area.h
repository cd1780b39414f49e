#pragma once
// Surface areas and the area-weighted masses the PBD particles carry (thesis §4: a particle's
// mass is the object's mass times the share of the area of its triangles).
#include <Eigen/Core>

#include "planner/export.h"
#include "planner/mesh.h"

namespace planner::geometry {

// Sum of the triangle areas, in the mesh unit squared.
PLANNER_API double surfaceArea(const TriMesh& mesh);

// #V vector: a third of the area of every triangle touching each vertex (barycentric dual
// area). Sums to surfaceArea(mesh); vertices in no triangle get 0.
PLANNER_API Eigen::VectorXd vertexAreas(const Vertices& V, const Triangles& F);
inline Eigen::VectorXd vertexAreas(const TriMesh& mesh) { return vertexAreas(mesh.V, mesh.F); }

// #V vector: totalMass shared by vertexAreas, normalised so it sums to totalMass. Throws
// std::invalid_argument for a mesh of zero area or a negative or non-finite mass.
PLANNER_API Eigen::VectorXd vertexMasses(const TriMesh& mesh, double totalMass);

}  // namespace planner::geometry
