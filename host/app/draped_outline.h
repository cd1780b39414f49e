#pragma once
// The region's outline drawn on the skin: the closed polyline through the markers, sampled
// every `stepDm`, each sample moved to the closest point of the surface and lifted `liftDm`
// along that triangle's normal, so the line follows the surface and does not sink under it.
#include <vector>

#include "planner/mesh.h"

class vtkAbstractCellLocator;
class vtkPolyData;

namespace planner::app {

// `surface`: the triangles `locator` was built on. `polyline`: #P points (dm), closed (the last
// joins the first). Returns the draped points in order (at most `maxSamples`).
std::vector<Vec3> drapeClosedPolyline(vtkPolyData* surface, vtkAbstractCellLocator* locator, const std::vector<Vec3>& polyline,
                                      double stepDm, double liftDm, int maxSamples = 4000);

}  // namespace planner::app
