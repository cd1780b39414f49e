#include "planner/vtk/surface_picker.h"

#include <algorithm>

#include <vtkCellPicker.h>
#include <vtkPropCollection.h>

namespace planner::vtk {

SurfacePicker::SurfacePicker() : picker_(vtkSmartPointer<vtkCellPicker>::New()) {
    // A tight tolerance: a click near a silhouette should not snap to the far side.
    picker_->SetTolerance(0.0005);
}

SurfacePicker::~SurfacePicker() = default;

std::optional<SurfacePick> SurfacePicker::pick(vtkRenderer* renderer, double x, double y,
                                               const std::vector<vtkProp*>& only) {
    if (!renderer) return std::nullopt;
    picker_->InitializePickList();
    picker_->SetPickFromList(!only.empty());
    for (vtkProp* prop : only) picker_->AddPickList(prop);
    if (!picker_->Pick(x, y, 0.0, renderer)) return std::nullopt;
    if (picker_->GetCellId() < 0) return std::nullopt;
    SurfacePick hit;
    hit.prop = picker_->GetViewProp();
    double p[3];
    picker_->GetPickPosition(p);
    hit.position = Vec3(p[0], p[1], p[2]);
    hit.triangle = static_cast<int>(picker_->GetCellId());
    return hit;
}

}  // namespace planner::vtk
