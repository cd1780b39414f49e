#include "planner/vtk/poly_data.h"

#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataNormals.h>

namespace planner::vtk {

namespace {

vtkSmartPointer<vtkPoints> toPoints(const Vertices& V) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(V.rows());
    for (Eigen::Index i = 0; i < V.rows(); ++i) points->SetPoint(i, V(i, 0), V(i, 1), V(i, 2));
    return points;
}

vtkSmartPointer<vtkPoints> toPoints(const std::vector<Vec3>& P) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(P.size()));
    for (size_t i = 0; i < P.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), P[i].data());
    return points;
}

}  // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh) {
    const Eigen::Index n = mesh.V.rows();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->AllocateExact(mesh.F.rows(), mesh.F.rows() * 3);
    for (Eigen::Index t = 0; t < mesh.F.rows(); ++t) {
        vtkIdType ids[3];
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.F(t, k);
            if (v < 0 || v >= n)
                throw std::invalid_argument("toPolyData: triangle " + std::to_string(t) + " uses vertex " +
                                            std::to_string(v) + " of " + std::to_string(n));
            ids[k] = v;
        }
        cells->InsertNextCell(3, ids);
    }
    auto raw = vtkSmartPointer<vtkPolyData>::New();
    raw->SetPoints(toPoints(mesh.V));
    raw->SetPolys(cells);

    // Normals for smooth shading only: no splitting (it would add points and break the
    // one-to-one vertex indices), no reordering of cells.
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(raw);
    normals->SplittingOff();
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
    return out;
}

TriMesh fromPolyData(vtkPolyData* polyData) {
    TriMesh mesh;
    if (!polyData) return mesh;
    const vtkIdType n = polyData->GetNumberOfPoints();
    mesh.V.resize(n, 3);
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        polyData->GetPoint(i, p);
        mesh.V.row(i) << p[0], p[1], p[2];
    }
    std::vector<Eigen::Vector3i> tris;
    vtkCellArray* polys = polyData->GetPolys();
    if (polys) {
        auto it = ::vtk::TakeSmartPointer(polys->NewIterator());
        for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
            vtkIdType count;
            const vtkIdType* ids;
            it->GetCurrentCell(count, ids);
            if (count == 3)
                tris.emplace_back(static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]));
        }
    }
    mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (size_t t = 0; t < tris.size(); ++t) mesh.F.row(static_cast<Eigen::Index>(t)) = tris[t].transpose();
    return mesh;
}

void setPointScalars(vtkPolyData* polyData, const std::string& name, const std::vector<double>& values) {
    if (static_cast<vtkIdType>(values.size()) != polyData->GetNumberOfPoints())
        throw std::invalid_argument("scalars '" + name + "': " + std::to_string(values.size()) + " values for " +
                                    std::to_string(polyData->GetNumberOfPoints()) + " vertices");
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name.c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
    polyData->GetPointData()->AddArray(array);
    polyData->GetPointData()->SetActiveScalars(name.c_str());
}

vtkSmartPointer<vtkPolyData> pointsPolyData(const std::vector<Vec3>& points) {
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    for (size_t i = 0; i < points.size(); ++i) {
        vtkIdType id = static_cast<vtkIdType>(i);
        cells->InsertNextCell(1, &id);
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(toPoints(points));
    out->SetVerts(cells);
    return out;
}

vtkSmartPointer<vtkPolyData> closedPolylinePolyData(const std::vector<Vec3>& points) {
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    if (points.size() >= 2) {
        cells->InsertNextCell(static_cast<vtkIdType>(points.size() + 1));
        for (size_t i = 0; i <= points.size(); ++i) cells->InsertCellPoint(static_cast<vtkIdType>(i % points.size()));
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(toPoints(points));
    out->SetLines(cells);
    return out;
}

vtkSmartPointer<vtkPolyData> trianglesSubset(const TriMesh& mesh, const std::vector<int>& triangles) {
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    for (int t : triangles) {
        if (t < 0 || t >= mesh.F.rows()) continue;
        vtkIdType ids[3] = {mesh.F(t, 0), mesh.F(t, 1), mesh.F(t, 2)};
        cells->InsertNextCell(3, ids);
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(toPoints(mesh.V));
    out->SetPolys(cells);
    return out;
}

}  // namespace planner::vtk
