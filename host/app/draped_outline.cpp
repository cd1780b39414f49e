#include "draped_outline.h"

#include <algorithm>
#include <cmath>

#include <vtkAbstractCellLocator.h>
#include <vtkCell.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace planner::app {

namespace {

// The unit normal of `cellId` from its first three points (winding order); zero if degenerate.
Vec3 cellNormal(vtkPolyData* surface, vtkIdType cellId) {
    vtkCell* cell = surface->GetCell(cellId);
    if (!cell || cell->GetNumberOfPoints() < 3) return Vec3::Zero();
    double a[3], b[3], c[3];
    cell->GetPoints()->GetPoint(0, a);
    cell->GetPoints()->GetPoint(1, b);
    cell->GetPoints()->GetPoint(2, c);
    const Vec3 n = (Vec3(b[0], b[1], b[2]) - Vec3(a[0], a[1], a[2])).cross(Vec3(c[0], c[1], c[2]) - Vec3(a[0], a[1], a[2]));
    const double length = n.norm();
    return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

}  // namespace

std::vector<Vec3> drapeClosedPolyline(vtkPolyData* surface, vtkAbstractCellLocator* locator, const std::vector<Vec3>& polyline,
                                      double stepDm, double liftDm, int maxSamples) {
    std::vector<Vec3> out;
    const size_t n = polyline.size();
    if (n < 2 || !surface || !locator || !(stepDm > 0)) return out;
    double perimeter = 0;
    for (size_t i = 0; i < n; ++i) perimeter += (polyline[(i + 1) % n] - polyline[i]).norm();
    // A coarser step when the outline is long: the sample count stays bounded.
    const double step = std::max(stepDm, perimeter / std::max(maxSamples, 1));
    for (size_t i = 0; i < n; ++i) {
        const Vec3& a = polyline[i];
        const Vec3& b = polyline[(i + 1) % n];
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int k = 0; k < pieces; ++k) {
            const Vec3 p = a + (b - a) * (double(k) / pieces);
            double query[3] = {p.x(), p.y(), p.z()}, closest[3];
            vtkIdType cellId = -1;
            int subId = 0;
            double distance2 = 0;
            locator->FindClosestPoint(query, closest, cellId, subId, distance2);
            if (cellId < 0) {
                out.push_back(p);
                continue;
            }
            out.push_back(Vec3(closest[0], closest[1], closest[2]) + liftDm * cellNormal(surface, cellId));
        }
    }
    return out;
}

}  // namespace planner::app
