#pragma once
// Internals of planner_io shared by its readers and writers; not installed, not public.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/io/mesh_io.h"

namespace planner::io::detail {

// What a format reader hands back, in the file's own coordinates (no unit applied yet).
struct ParsedMesh {
    TriMesh mesh;
    std::string format;
    std::optional<LengthUnit> statedUnit;
    std::vector<std::string> warnings;
    std::string frame;  // "RAS" | "LPS" | "" as the file states it (ImportedMesh::frame)
    VertexAttributes attributes;  // textureImage as the file names it (readMesh makes it absolute)
};

// .vtk (legacy polydata) and .vtp through VTK's readers; the frame from a VTP's field data.
ParsedMesh readVtk(const std::string& name, const std::string& bytes, bool xml);
// A legacy .vtk file's points and cell sections checked (counts, sizes, ids; throws MeshFileError
// naming what is wrong); returns where its geometry ends (the attribute sections start).
size_t checkLegacyVtkGeometry(const std::string& name, const std::string& bytes);
std::string encodeVtk(const std::string& name, const TriMesh& fileCoordinates, const WriteOptions& options,
                      const Eigen::MatrixXd& normals, bool xml);

// "RAS" | "LPS" | "": the SPACE= a PLY/OBJ comment, an STL or legacy VTK header states.
std::string statedFrame(const std::string& bytes, const std::string& format);
// #V x 3 area-weighted unit vertex normals (zero for an unused vertex).
Eigen::MatrixXd vertexNormalsOf(const TriMesh& mesh);

// `bytes` is the whole file; `name` is what error messages call it.
ParsedMesh readPly(const std::string& name, const std::string& bytes);
ParsedMesh readObj(const std::string& name, const std::string& bytes);
// Everything else goes through assimp, which opens `path` itself (glTF pulls in its .bin).
// `bytes` is the file as read (for glTF: to count the triangles it declares).
ParsedMesh readWithAssimp(const std::string& path, const std::string& extension, const std::string& bytes);

// How many triangles a glTF (.gltf text or .glb bytes) declares over all its meshes'
// primitives; nullopt when the JSON cannot be read that far.
std::optional<std::uint64_t> gltfTriangleCount(const std::string& bytes);

// Throws MeshFileError when an OFF header's counts are not numbers, exceed int or cannot fit
// in the file's size: before anything is allocated for them.
void checkOffHeader(const std::string& name, const std::string& bytes);

// Merges vertices whose coordinates are bitwise equal, numbering the survivors in order of
// first appearance. For formats (STL) whose triangles carry their own copies of each corner.
TriMesh weldIdenticalVertices(const TriMesh& soup);

// Throws MeshFileError "<name>: vertex 12 has a non-finite coordinate (nan, 0, 1)" or
// "<name>: triangle 7 refers to vertex 99 but there are only 40 vertices".
void validateMesh(const std::string& name, const TriMesh& mesh);
// Triangles that face both ways are refused (MeshFileError naming an edge where they flip); a
// closed surface whose triangles all face inward is turned outward, and `warnings` says so.
void orientOutward(const std::string& name, TriMesh& mesh, std::vector<std::string>& warnings);
// Degenerate and duplicate triangles (geometry/triangle_defects.h): counted, one named, in
// `warnings`; the mesh is read as it is.
void warnOfTriangleDefects(const std::string& name, const TriMesh& mesh, std::vector<std::string>& warnings);

// `normals`: #V x 3 or empty (none written).
std::string encodePly(const TriMesh& fileCoordinates, const WriteOptions& options, const Eigen::MatrixXd& normals);
std::string encodeStl(const std::string& name, const TriMesh& fileCoordinates, const WriteOptions& options);
// `materialFile`: the .mtl's file name the OBJ names in mtllib ("" = no material).
std::string encodeObj(const TriMesh& fileCoordinates, const WriteOptions& options, const Eigen::MatrixXd& normals,
                      const std::string& materialFile = "");
// The first newmtl's map_Kd of an MTL file's text ("" when there is none).
std::string mtlDiffuseMap(const std::string& mtlText);

// "comment unit mm" style lines carry a unit name; nullopt where the text is no unit we know.
std::optional<LengthUnit> unitFromStatement(const std::string& text);

// Lower-case extension without the dot ("" when there is none).
std::string lowerExtension(const std::string& path);

// Shortest text that reads back to exactly `value` (locale-independent, unlike printf).
std::string formatExact(double value);

}  // namespace planner::io::detail
