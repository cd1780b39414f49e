// .vtk (legacy) and .vtp (XML) polygonal models, 3D Slicer's own formats, through VTK's readers
// and writers; the one file of planner_io that includes VTK. Both read from and write to memory,
// so a write still goes through writeFileAtomically.
#include <string>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

std::string fieldString(vtkPolyData* data, const char* name) {
    vtkFieldData* fields = data->GetFieldData();
    auto* array = fields ? vtkStringArray::SafeDownCast(fields->GetAbstractArray(name)) : nullptr;
    return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

void addFieldString(vtkPolyData* data, const char* name, const std::string& value) {
    vtkNew<vtkStringArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    data->GetFieldData()->AddArray(array);
}

// Every polygon's and strip's point ids in range, before the triangle filter reads the points
// they name (VTK's XML reader does not check them).
void checkCellIds(const std::string& name, vtkPolyData* data) {
    const vtkIdType n = data->GetNumberOfPoints();
    vtkNew<vtkIdList> cell;
    for (vtkCellArray* cells : {data->GetPolys(), data->GetStrips()}) {
        if (!cells) continue;
        for (cells->InitTraversal(); cells->GetNextCell(cell);)
            for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
                if (cell->GetId(k) < 0 || cell->GetId(k) >= n)
                    throw MeshFileError(name + ": a polygon names point " + std::to_string(cell->GetId(k)) + " of " +
                                        std::to_string(n));
    }
}

// The point colours: the active scalars when they are unsigned char RGB(A) (as Slicer and
// ParaView store colours), else an unsigned char array named Colors, RGBA or RGB.
vtkUnsignedCharArray* pointColours(vtkPointData* points) {
    auto fits = [](vtkDataArray* a) {
        auto* c = vtkUnsignedCharArray::SafeDownCast(a);
        return c && (c->GetNumberOfComponents() == 3 || c->GetNumberOfComponents() == 4) ? c : nullptr;
    };
    if (auto* c = fits(points->GetScalars())) return c;
    for (const char* name : {"Colors", "RGBA", "RGB"})
        if (auto* c = fits(points->GetArray(name))) return c;
    return nullptr;
}

void readAttributes(vtkPolyData* out, vtkPolyData* file, VertexAttributes& a) {
    const vtkIdType n = out->GetNumberOfPoints();
    if (vtkUnsignedCharArray* c = pointColours(out->GetPointData()); c && c->GetNumberOfTuples() == n) {
        const int k = c->GetNumberOfComponents();
        a.colours.setConstant(n, 4, 255);
        for (vtkIdType v = 0; v < n; ++v)
            for (int j = 0; j < k; ++j) a.colours(v, j) = c->GetValue(v * k + j);
    }
    if (vtkDataArray* t = out->GetPointData()->GetTCoords(); t && t->GetNumberOfTuples() == n && t->GetNumberOfComponents() >= 2) {
        a.uv.resize(n, 2);
        for (vtkIdType v = 0; v < n; ++v) a.uv.row(v) << t->GetComponent(v, 0), t->GetComponent(v, 1);
        a.textureImage = fieldString(file, "TextureFile");
    }
}

}  // namespace

ParsedMesh readVtk(const std::string& name, const std::string& bytes, bool xml) {
    vtkSmartPointer<vtkPolyData> data;
    if (xml) {
        vtkNew<vtkXMLPolyDataReader> reader;
        reader->ReadFromInputStringOn();
        reader->SetInputString(bytes);
        reader->Update();
        if (reader->GetErrorCode() != 0 || !reader->GetOutput())
            throw MeshFileError(name + ": VTK cannot read it as XML polygonal data (.vtp)");
        data = reader->GetOutput();
    } else {
        vtkNew<vtkPolyDataReader> reader;
        reader->ReadFromInputStringOn();
        // Only the geometry, checked first (vtk_legacy_check.cpp: VTK's reader trusts the counts).
        reader->SetInputString(bytes.substr(0, checkLegacyVtkGeometry(name, bytes)));
        if (!reader->IsFilePolyData())
            throw MeshFileError(name + ": not a VTK polygonal data file (only POLYDATA .vtk files are models)");
        reader->Update();
        data = reader->GetOutput();
        if (!data) throw MeshFileError(name + ": VTK cannot read it");
    }
    checkCellIds(name, data);
    // Polygons and strips into triangles; points stay as they are, in their order.
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(data);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    vtkPolyData* out = triangles->GetOutput();

    ParsedMesh parsed;
    parsed.format = xml ? "vtp" : "vtk";
    const vtkIdType n = out->GetNumberOfPoints();
    parsed.mesh.V.resize(n, 3);
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        out->GetPoint(i, p);
        parsed.mesh.V.row(i) << p[0], p[1], p[2];
    }
    vtkCellArray* polys = out->GetPolys();
    parsed.mesh.F.resize(polys->GetNumberOfCells(), 3);
    vtkNew<vtkIdList> cell;
    Eigen::Index t = 0;
    for (polys->InitTraversal(); polys->GetNextCell(cell);) {
        if (cell->GetNumberOfIds() != 3) continue;
        for (int k = 0; k < 3; ++k) parsed.mesh.F(t, k) = static_cast<int>(cell->GetId(k));
        ++t;
    }
    parsed.mesh.F.conservativeResize(t, 3);
    if (t == 0) throw MeshFileError(name + ": has no triangles (points or lines only)");
    readAttributes(out, data, parsed.attributes);
    if (xml) {
        const std::string space = fieldString(data, "SPACE");
        if (space == "RAS" || space == "LPS") parsed.frame = space;
        parsed.statedUnit = unitFromStatement(fieldString(data, "unit"));
    } else {
        parsed.frame = statedFrame(bytes, "vtk");
        const std::size_t second = bytes.find('\n');
        const std::string header = second == std::string::npos ? "" : bytes.substr(second + 1, bytes.find('\n', second + 1) - second - 1);
        if (const auto at = header.find("unit: "); at != std::string::npos)
            parsed.statedUnit = unitFromStatement(header.substr(at + 6, header.find_first_of(" ;", at + 6) - at - 6));
    }
    return parsed;
}

std::string encodeVtk(const std::string& name, const TriMesh& m, const WriteOptions& o, const Eigen::MatrixXd& normals,
                      bool xml) {
    vtkNew<vtkPolyData> data;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(m.V.rows());
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) points->SetPoint(v, m.V(v, 0), m.V(v, 1), m.V(v, 2));
    data->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
        const vtkIdType ids[3] = {m.F(t, 0), m.F(t, 1), m.F(t, 2)};
        polys->InsertNextCell(3, ids);
    }
    data->SetPolys(polys);
    if (normals.rows() > 0) {
        vtkNew<vtkDoubleArray> n;
        n->SetName("Normals");
        n->SetNumberOfComponents(3);
        n->SetNumberOfTuples(normals.rows());
        for (Eigen::Index v = 0; v < normals.rows(); ++v) n->SetTuple3(v, normals(v, 0), normals(v, 1), normals(v, 2));
        data->GetPointData()->SetNormals(n);
    }
    if (!o.vertexScalar.empty()) {
        vtkNew<vtkDoubleArray> s;
        s->SetName(o.scalarName.c_str());
        s->SetNumberOfTuples(static_cast<vtkIdType>(o.vertexScalar.size()));
        for (std::size_t v = 0; v < o.vertexScalar.size(); ++v) s->SetValue(static_cast<vtkIdType>(v), o.vertexScalar[v]);
        data->GetPointData()->SetScalars(s);
    }
    const VertexAttributes& a = o.attributes;
    if (a.colours.rows() == m.V.rows()) {
        // Beside the displacement, which stays the active scalars (what Slicer colours by).
        vtkNew<vtkUnsignedCharArray> c;
        c->SetName("Colors");
        c->SetNumberOfComponents(4);
        c->SetNumberOfTuples(m.V.rows());
        for (Eigen::Index v = 0; v < m.V.rows(); ++v)
            for (int j = 0; j < 4; ++j) c->SetValue(v * 4 + j, a.colours(v, j));
        if (o.vertexScalar.empty()) data->GetPointData()->SetScalars(c);
        else data->GetPointData()->AddArray(c);
    }
    if (a.uv.rows() == m.V.rows()) {
        vtkNew<vtkDoubleArray> t;
        t->SetName("TCoords");
        t->SetNumberOfComponents(2);
        t->SetNumberOfTuples(m.V.rows());
        for (Eigen::Index v = 0; v < m.V.rows(); ++v) t->SetTuple2(v, a.uv(v, 0), a.uv(v, 1));
        data->GetPointData()->SetTCoords(t);
        if (xml && !a.textureImage.empty()) addFieldString(data, "TextureFile", a.textureImage);
    }
    std::string unit = std::string(unitName(o.unit));
    if (o.scale != 1.0) unit += " x " + formatExact(o.scale);
    if (xml) {
        // As 3D Slicer writes a .vtp: the frame in field data "SPACE".
        if (!o.frame.empty()) addFieldString(data, "SPACE", o.frame);
        addFieldString(data, "unit", unit);
        vtkNew<vtkXMLPolyDataWriter> writer;
        writer->SetInputData(data);
        writer->WriteToOutputStringOn();
        writer->SetDataModeToBinary();
        writer->SetCompressorTypeToNone();  // plain base64: any XML reader, not only zlib-aware ones
        if (writer->Write() != 1) throw MeshFileError(name + ": VTK could not encode the model");
        return writer->GetOutputString();
    }
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->WriteToOutputStringOn();
    writer->SetFileTypeToBinary();
    writer->SetFileVersion(42);  // as 3D Slicer writes: 5.1 is not read by VTK < 9 and most other tools
    std::string header = "surgery-planner output. unit: " + unit;
    if (!o.frame.empty()) header += " SPACE=" + o.frame;
    writer->SetHeader(header.c_str());
    if (writer->Write() != 1) throw MeshFileError(name + ": VTK could not encode the model");
    return std::string(writer->GetOutputString(), static_cast<std::size_t>(writer->GetOutputStringLength()));
}

}  // namespace planner::io::detail
