#include "scene_animation.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace planner::app {

namespace {

// [[x, y, z], ...] -> a point count, or -1 if malformed.
long scenePointCount(const Json& vertices) {
    if (!vertices.is_array()) return -1;
    for (const Json& p : vertices)
        if (!p.is_array() || p.size() != 3) return -1;
    return static_cast<long>(vertices.size());
}

// Cloths of several densities: one colour each, the first for a single mesh (the ball).
const double kSceneColours[][3] = {{0.85, 0.55, 0.45}, {0.45, 0.65, 0.85}, {0.55, 0.80, 0.50}, {0.90, 0.80, 0.45},
                                   {0.75, 0.55, 0.85}};

}  // namespace

long SceneAnimation::particleCount() const { return particles_ ? static_cast<long>(particles_->GetNumberOfPoints()) : 0; }

bool SceneAnimation::setPositions(vtkPolyData* poly, const Json& vertices) const {
    vtkPoints* points = poly->GetPoints();
    if (!points || scenePointCount(vertices) != points->GetNumberOfPoints()) return false;
    vtkIdType i = 0;
    for (const Json& p : vertices) {
        const double x = p[0].is_number() ? p[0].get<double>() : 0.0;
        const double y = p[1].is_number() ? p[1].get<double>() : 0.0;
        const double z = p[2].is_number() ? p[2].get<double>() : 0.0;
        points->SetPoint(i++, x, y, z);
    }
    points->Modified();
    poly->Modified();
    return true;
}

SceneAnimation::Change SceneAnimation::apply(const Json& event) {
    if (event.value("clear", false)) {
        const bool was = active();
        clear();
        return was ? Change::Cleared : Change::None;
    }
    const Json meshes = event.value("meshes", Json::array());
    const Json particles = event.value("particles", Json::object());
    const Json positions = particles.is_object() ? particles.value("positions", Json::array()) : Json::array();
    if (!meshes.is_array()) return Change::None;
    if (event.value("topology", false)) {
        clear();
        size_t colour = 0;
        for (const Json& m : meshes) {
            const Json vertices = m.value("vertices", Json());
            const Json tris = m.value("triangles", Json());
            const long n = scenePointCount(vertices);
            if (n < 0 || !tris.is_array()) {
                clear();
                return Change::None;
            }
            auto poly = vtkSmartPointer<vtkPolyData>::New();
            auto points = vtkSmartPointer<vtkPoints>::New();
            points->SetNumberOfPoints(n);
            poly->SetPoints(points);
            auto cells = vtkSmartPointer<vtkCellArray>::New();
            for (const Json& t : tris) {
                if (!t.is_array() || t.size() != 3) continue;
                vtkIdType ids[3];
                bool ok = true;
                for (int k = 0; k < 3; ++k) {
                    ids[k] = t[k].is_number_integer() ? t[k].get<vtkIdType>() : -1;
                    ok = ok && ids[k] >= 0 && ids[k] < n;
                }
                if (ok) cells->InsertNextCell(3, ids);
            }
            poly->SetPolys(cells);
            setPositions(poly, vertices);
            auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
            mapper->SetInputData(poly);
            mapper->ScalarVisibilityOff();
            auto actor = vtkSmartPointer<vtkActor>::New();
            actor->SetMapper(mapper);
            const double* rgb = kSceneColours[colour++ % (sizeof kSceneColours / sizeof kSceneColours[0])];
            actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
            // A cloth is seen from both sides.
            actor->GetProperty()->BackfaceCullingOff();
            actor->PickableOff();
            meshes_.push_back(poly);
            actors_.push_back(actor);
        }
        const long n = scenePointCount(positions);
        if (n > 0) {
            particles_ = vtkSmartPointer<vtkPolyData>::New();
            auto points = vtkSmartPointer<vtkPoints>::New();
            points->SetNumberOfPoints(n);
            particles_->SetPoints(points);
            // One vertex cell for all: the points are drawn, nothing else.
            auto verts = vtkSmartPointer<vtkCellArray>::New();
            verts->InsertNextCell(static_cast<vtkIdType>(n));
            for (vtkIdType i = 0; i < n; ++i) verts->InsertCellPoint(i);
            particles_->SetVerts(verts);
            setPositions(particles_, positions);
            auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
            mapper->SetInputData(particles_);
            mapper->ScalarVisibilityOff();
            particleActor_ = vtkSmartPointer<vtkActor>::New();
            particleActor_->SetMapper(mapper);
            particleActor_->GetProperty()->SetColor(0.95, 0.75, 0.35);
            particleActor_->GetProperty()->SetRepresentationToPoints();
            particleActor_->GetProperty()->RenderPointsAsSpheresOn();
            particleActor_->PickableOff();
            actors_.push_back(particleActor_);
        }
        radiusDm_ = particles.is_object() ? particles.value("radius_dm", 0.0) : 0.0;
        scene_ = event.value("scene", std::string());
        ++framesApplied_;
        lastFrame_ = event.value("frame", 0L);
        return active() ? Change::Topology : Change::None;
    }
    if (!active() || meshes.size() != meshes_.size()) return Change::None;
    for (size_t m = 0; m < meshes_.size(); ++m)
        if (!setPositions(meshes_[m], meshes[m].value("vertices", Json()))) return Change::None;
    if (particles_ && !setPositions(particles_, positions)) return Change::None;
    ++framesApplied_;
    lastFrame_ = event.value("frame", 0L);
    return Change::Positions;
}

void SceneAnimation::addTo(vtkRenderer* renderer) const {
    for (const auto& a : actors_) renderer->AddActor(a);
}

void SceneAnimation::removeFrom(vtkRenderer* renderer) const {
    for (const auto& a : actors_) renderer->RemoveActor(a);
}

void SceneAnimation::clear() {
    meshes_.clear();
    actors_.clear();
    particles_ = nullptr;
    particleActor_ = nullptr;
    radiusDm_ = 0.0;
    scene_.clear();
}

void SceneAnimation::updatePointSize(vtkRenderer* renderer) {
    if (!particleActor_ || !renderer || radiusDm_ <= 0) return;
    vtkCamera* camera = renderer->GetActiveCamera();
    const int* size = renderer->GetSize();
    if (!camera || !size || size[1] <= 0) return;
    // The visible height at the focal point (perspective): 2 d tan(angle / 2).
    const double height = 2.0 * camera->GetDistance() * std::tan(0.5 * camera->GetViewAngle() * M_PI / 180.0);
    if (!(height > 0)) return;
    const double pixels = 2.0 * radiusDm_ / height * size[1];
    particleActor_->GetProperty()->SetPointSize(static_cast<float>(std::clamp(pixels, 2.0, 200.0)));
}

}  // namespace planner::app
