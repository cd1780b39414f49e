#pragma once
// The 3D view: one actor per stored model, the module's overlays (markers, outline, region),
// pick mode, and side-by-side linked viewports with per-vertex colours (view.* events).
#include <map>
#include <string>
#include <vector>

#include <QWidget>
#include <vtkSmartPointer.h>

#include "planner/host/model_store.h"
#include "planner/json.h"
#include "planner/vtk/surface_picker.h"
#include "view_interaction.h"

class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkActor2D;
class vtkCamera;
class vtkGenericOpenGLRenderWindow;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace planner::app {

class ModelView : public QWidget {
    Q_OBJECT
public:
    explicit ModelView(const host::ModelStore& store, QWidget* parent = nullptr);
    ~ModelView() override;

    // After the store added, changed or removed `id`.
    void syncModel(const std::string& id);
    void resetCamera();
    void render();
    // A view.pick / view.overlay / view.show event; other events are ignored.
    void handleViewEvent(const Json& event);
    // Back to one viewport with every visible model, no overlays; no pick mode unless
    // `keepPickMode` (the menu's "Single view": the module still waits for markers).
    void resetViewState(bool keepPickMode = false);
    bool pickModeActive() const { return !pickCommand_.empty(); }

signals:
    // The view wants the module to run `command` with `args` (a pick, a drag end).
    void commandRequested(const QString& command, const QString& argsJson);
    void statusMessage(const QString& text);

private:
    struct Overlay {
        std::vector<Vec3> points;
        std::vector<Vec3> polyline;
        std::vector<int> triangles;
    };
    struct Scalars {
        std::string name;
        std::vector<double> values;
        // Signed values: a diverging map (blue below 0, white at 0, red above), symmetric about 0
        // unless a range is given, with what each side means in the legend.
        bool diverging = false;
        std::string negative, positive;
        bool hasRange = false;  // "range": [low, high]; else the values' span (symmetric when diverging)
        double low = 0.0, high = 1.0;
    };
    struct ModelActors {
        vtkSmartPointer<vtkPolyData> poly;
        vtkSmartPointer<vtkActor> surface;
        std::vector<vtkSmartPointer<vtkActor>> overlay;
    };

    void rebuildModel(const std::string& id);
    void updateScaleBar();  // before every render: its length in mm at the camera's focal point
    void rebuildOverlay(const std::string& id);
    void rebuildScene();
    double modelSize(const std::string& id) const;
    vtkRenderer* rendererOf(const std::string& id) const;
    int markerNear(const std::string& id, int x, int y) const;

    PickingTrackballStyle::Press onPress(int x, int y);
    void onClick(int x, int y);
    void onDrag(int x, int y);
    void onRelease(int x, int y);

    const host::ModelStore& store_;
    QVTKOpenGLNativeWidget* widget_;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkCamera> camera_;
    std::vector<vtkSmartPointer<vtkRenderer>> renderers_;
    vtkSmartPointer<vtkScalarBarActor> scalarBar_;
    std::vector<vtkSmartPointer<vtkTextActor>> labels_;
    vtkSmartPointer<vtkPolyData> scaleBarLine_;
    vtkSmartPointer<vtkActor2D> scaleBar_;
    vtkSmartPointer<vtkTextActor> scaleBarText_;
    std::map<std::string, ModelActors> actors_;
    std::map<std::string, Overlay> overlays_;
    std::map<std::string, Scalars> scalars_;
    std::vector<std::string> shownIds_;  // view.show: only these (empty: every visible model)
    bool compare_ = false;
    bool cameraInitialised_ = false;

    std::string pickModel_, pickCommand_, dragCommand_;
    int dragIndex_ = -1;
    Vec3 dragPosition_;
    int dragTriangle_ = -1;
    vtk::SurfacePicker picker_;
};

}  // namespace planner::app
