#pragma once
// planner::TriMesh <-> vtkPolyData. Coordinates are copied as they are (decimetres stay
// decimetres); vertex order and triangle order are kept so that indices mean the same on
// both sides (picks report triangle ids the module understands).
#include <string>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "planner/mesh.h"

namespace planner::vtk {

// V #V×3, F #F×3 → polydata with #V points and #F triangle cells, plus point normals
// (for smooth shading). Throws std::invalid_argument for an index out of range.
vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh);

// Triangle cells only (others are skipped); points as they are.
TriMesh fromPolyData(vtkPolyData* polyData);

// Attaches one value per point as the active point scalars, named `name`. Throws
// std::invalid_argument when values.size() != number of points.
void setPointScalars(vtkPolyData* polyData, const std::string& name, const std::vector<double>& values);

// Points (N×3) as polydata with one vertex cell each, or a closed polyline through them.
vtkSmartPointer<vtkPolyData> pointsPolyData(const std::vector<Vec3>& points);
vtkSmartPointer<vtkPolyData> closedPolylinePolyData(const std::vector<Vec3>& points);
// The given triangles of `mesh` only (for highlighting a region), points shared with `mesh`.
vtkSmartPointer<vtkPolyData> trianglesSubset(const TriMesh& mesh, const std::vector<int>& triangles);

}  // namespace planner::vtk
