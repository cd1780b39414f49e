#pragma once
// Far-away strays: vertices (or whole small pieces) of a scan lying far from the rest of it, as
// a scanner's artefact or a broken export leaves them (one vertex 100 m away). Left alone they
// reach the region as a spike and the outline is refused for a reason that does not name them.
#include <string>
#include <vector>

#include "planner/mesh.h"

namespace planner::fat_grafting {

struct FarStrays {
    std::vector<int> vertices;  // the stray vertices (referenced by a triangle), ascending
    Vec3 centre = Vec3::Zero(); // the median of the referenced vertices
    double bulkRadius = 0;      // 95 % of the referenced vertices lie within it of `centre`
    double limit = 0;           // factor x bulkRadius: beyond it a vertex is a stray
    int farthest = -1;          // the stray farthest from `centre`
    double farthestDistance = 0;
};

// mesh: V #V x 3, F #F x 3 (any unit; distances come back in it). A referenced vertex is a stray
// when it is farther than `factor` x bulkRadius from the centre; unreferenced vertices are not
// part of the surface and are never strays.
FarStrays findFarStrays(const TriMesh& mesh, double factor = 5.0);

// The message for the surgeon, distances in mm: `mmPerUnit` converts the mesh's unit.
std::string farStraysMessage(const FarStrays& strays, double mmPerUnit);

// True when a stray shares a triangle with a vertex within `radius` of `centre`: it would reach
// a region there (a spike out of the surface) rather than float apart from it.
bool straysReach(const TriMesh& mesh, const FarStrays& strays, const Vec3& centre, double radius);

}  // namespace planner::fat_grafting
