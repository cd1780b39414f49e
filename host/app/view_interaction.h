#pragma once
// VTK's trackball camera (left rotate, middle pan, wheel zoom, `r` resets) with one hook:
// a left press the view wants (a pick, a marker drag) is consumed and does not rotate.
#include <functional>

#include <vtkInteractorStyleTrackballCamera.h>

namespace planner::app {

class PickingTrackballStyle : public vtkInteractorStyleTrackballCamera {
public:
    static PickingTrackballStyle* New();
    vtkTypeMacro(PickingTrackballStyle, vtkInteractorStyleTrackballCamera)

    // Display coordinates (VTK's: origin bottom-left). onPress returns true to take the press.
    std::function<bool(int x, int y)> onPress;
    std::function<void(int x, int y)> onDrag;
    std::function<void(int x, int y)> onRelease;

    void OnLeftButtonDown() override;
    void OnMouseMove() override;
    void OnLeftButtonUp() override;

private:
    bool taken_ = false;
};

}  // namespace planner::app
