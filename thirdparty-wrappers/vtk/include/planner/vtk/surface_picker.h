#pragma once
// A click on a surface, through vtkCellPicker: which actor, which triangle, where.
#include <optional>
#include <vector>

#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "planner/mesh.h"

class vtkCellPicker;

namespace planner::vtk {

struct SurfacePick {
    vtkProp* prop = nullptr;  // the actor hit
    Vec3 position;            // world coordinates (the model's, decimetres)
    int triangle = -1;        // cell id in that actor's polydata = triangle index in its TriMesh
};

class SurfacePicker {
public:
    SurfacePicker();
    ~SurfacePicker();
    SurfacePicker(const SurfacePicker&) = delete;
    SurfacePicker& operator=(const SurfacePicker&) = delete;

    // (x, y) in VTK display coordinates (origin bottom-left, device pixels). When `only` is
    // not empty, other props are not pickable (a model behind a marker still gets the hit).
    std::optional<SurfacePick> pick(vtkRenderer* renderer, double x, double y,
                                    const std::vector<vtkProp*>& only = {});

private:
    vtkSmartPointer<vtkCellPicker> picker_;
};

}  // namespace planner::vtk
