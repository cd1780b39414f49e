#include "view_interaction.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace planner::app {

vtkStandardNewMacro(PickingTrackballStyle);

void PickingTrackballStyle::OnLeftButtonDown() {
    const int* p = GetInteractor()->GetEventPosition();
    if (onPress && onPress(p[0], p[1])) {
        taken_ = true;
        return;
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
}

void PickingTrackballStyle::OnMouseMove() {
    if (taken_) {
        const int* p = GetInteractor()->GetEventPosition();
        if (onDrag) onDrag(p[0], p[1]);
        return;
    }
    vtkInteractorStyleTrackballCamera::OnMouseMove();
}

void PickingTrackballStyle::OnLeftButtonUp() {
    if (taken_) {
        taken_ = false;
        const int* p = GetInteractor()->GetEventPosition();
        if (onRelease) onRelease(p[0], p[1]);
        return;
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
}

}  // namespace planner::app
