#include "view_interaction.h"

#include <cstdlib>

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace planner::app {

namespace {

constexpr int kClickSlopPixels = 4;  // farther than this between press and release: a drag

}  // namespace

vtkStandardNewMacro(PickingTrackballStyle);

void PickingTrackballStyle::OnLeftButtonDown() {
    const int* p = GetInteractor()->GetEventPosition();
    const Press press = onPress ? onPress(p[0], p[1]) : Press::Ignore;
    if (press == Press::Take) {
        taken_ = true;
        return;
    }
    if (press == Press::Click) {
        // Not rotating yet: a click must not turn the camera under the point it places.
        clickPending_ = true;
        pressX_ = p[0];
        pressY_ = p[1];
        return;
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
}

void PickingTrackballStyle::OnMouseMove() {
    const int* p = GetInteractor()->GetEventPosition();
    if (taken_) {
        if (onDrag) onDrag(p[0], p[1]);
        return;
    }
    if (clickPending_) {
        if (std::abs(p[0] - pressX_) + std::abs(p[1] - pressY_) <= kClickSlopPixels) return;
        clickPending_ = false;  // a drag: rotate from here on
        vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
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
    if (clickPending_) {
        clickPending_ = false;
        if (onClick) onClick(pressX_, pressY_);
        return;
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
}

}  // namespace planner::app
