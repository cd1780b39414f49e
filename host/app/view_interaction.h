#pragma once
// VTK's trackball camera (left rotate, middle pan, wheel zoom, `r` resets) with hooks: a left
// press on a marker is taken (the marker is dragged, the camera stays); a left press on the
// surface is a click only if the mouse is released without moving: a drag that starts on the
// face rotates, as everywhere else.
#include <functional>

#include <vtkInteractorStyleTrackballCamera.h>

namespace planner::app {

class PickingTrackballStyle : public vtkInteractorStyleTrackballCamera {
public:
    static PickingTrackballStyle* New();
    vtkTypeMacro(PickingTrackballStyle, vtkInteractorStyleTrackballCamera)

    enum class Press { Ignore, Take, Click };
    // Display coordinates (VTK's: origin bottom-left). onPress: Take (onDrag, onRelease
    // follow), Click (onClick at the press position if released within a few pixels, else
    // the drag rotates) or Ignore (rotate).
    std::function<Press(int x, int y)> onPress;
    std::function<void(int x, int y)> onDrag;
    std::function<void(int x, int y)> onRelease;
    std::function<void(int x, int y)> onClick;

    void OnLeftButtonDown() override;
    void OnMouseMove() override;
    void OnLeftButtonUp() override;

private:
    bool taken_ = false;
    bool clickPending_ = false;  // a press on the surface: a click unless it moves
    int pressX_ = 0, pressY_ = 0;
};

}  // namespace planner::app
