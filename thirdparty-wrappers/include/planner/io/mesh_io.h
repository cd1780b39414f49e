#pragma once
// Mesh files in and out. The only door to assimp: everything else sees planner::TriMesh.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/export.h"
#include "planner/mesh.h"
#include "planner/vertex_attributes.h"
#include "planner/units.h"

namespace planner::io {

// Thrown for every unreadable or invalid file; what() names the file and the problem,
// e.g. "head.ply: vertex 12 has a NaN coordinate".
class MeshFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ImportOptions {
    LengthUnit unit = LengthUnit::Decimetre;  // what one file unit is
    double scale = 1.0;                       // extra factor applied on top of `unit`
    // When the file states its unit (our PLY "comment unit mm", OBJ "# unit: mm", STL header
    // "unit: mm"), use that instead of `unit`. Off by default: the caller's choice wins.
    bool useStatedUnit = false;
};

struct ImportedMesh {
    TriMesh mesh;           // in decimetres, the system's internal unit
    std::string format;     // "ply", "obj", "stl", "gltf", ...
    double toDecimetres{};  // file coordinates x toDecimetres = stored decimetres
    std::optional<LengthUnit> statedUnit;  // the unit the file itself names, if it names one
    std::vector<std::string> warnings;     // what was changed on reading (a scan turned outward)
    // The frame the file states, as 3D Slicer writes it: "SPACE=RAS" or "SPACE=LPS" in a PLY or
    // OBJ comment, the STL or legacy VTK header, a VTP's field data "SPACE". "" = not stated.
    // A RAS file is turned into LPS on reading (x and y negated), the frame markups are read in
    // (geometry/markups.h), so a model and its markups agree; write it back with the same frame.
    std::string frame;
    // Lower-case hex SHA-256 of the bytes read (`sha256sum FILE`): what report.json's inputs name,
    // the file as it was when loaded, not as it may be at export time.
    std::string sha256;
    // Per-vertex colours and texture coordinates, in the order of mesh.V (planner/mesh.h): PLY
    // red/green/blue(/alpha) and s/t (or u/v, texture_u/texture_v) with "comment TextureFile";
    // OBJ "v x y z r g b", vt and the first material's map_Kd (a vertex given two vt on a seam
    // keeps its first one, and `warnings` says so); VTK/VTP unsigned-char point scalars of 3 or 4
    // components and TCoords; glTF and the other assimp formats the first colour set, the first
    // UV set and the diffuse/base-colour texture file. textureImage is an absolute path (an
    // image embedded in a glTF is not carried). STL has none.
    VertexAttributes attributes;
};

enum class MeshFormat { Ply, Stl, Obj, Vtk, Vtp };

struct WriteOptions {
    LengthUnit unit = LengthUnit::Decimetre;  // the file's 1 is one `unit` x `scale`
    double scale = 1.0;
    // "RAS": the file is in RAS (x and y negated on the way out) and says SPACE=RAS; "LPS": says
    // SPACE=LPS; "": says nothing. The mesh given is in LPS either way.
    std::string frame;
    // A per-vertex scalar (#V values, or none): PLY `property float quality` (MeshLab and
    // CloudCompare read it as quality), VTK/VTP point data named `scalarName` (active scalars).
    // STL and OBJ have no field for it.
    std::vector<double> vertexScalar;
    std::string scalarName = "quality";
    bool normals = false;  // area-weighted vertex normals: PLY nx ny nz, OBJ vn, VTK/VTP point normals
    // Colours and texture coordinates (#V rows each, or none): PLY uchar red green blue alpha and
    // float s t (+ "comment TextureFile IMAGE"); OBJ "v x y z r g b", vt, and a material file
    // beside it (PATH with .mtl) whose map_Kd names textureImage; VTK/VTP point data "Colors"
    // (unsigned char RGBA; the scalar stays the active one) and TCoords (+ field data
    // "TextureFile" in a VTP). textureImage is written as given (the caller makes it relative).
    // STL has no field for them.
    VertexAttributes attributes;
};

// Reads any triangle mesh assimp reads (OBJ, STL, PLY, glTF/GLB, ...) and VTK's polygonal
// .vtk (legacy) and .vtp (XML) through VTK's own readers (polygons triangulated). Merges duplicate
// vertices only where the file itself shares them; never reorders the file's vertices.
// Throws MeshFileError.
// PLY and OBJ are parsed here, not by assimp: coordinates keep every bit of the file (assimp
// stores floats), vertices keep the file's order and count, and PLY header counts are checked
// against the file size before anything is allocated. STL (whose triangles carry their own
// corner copies) is welded by exact position, numbered in order of first use. Other formats
// (glTF/GLB, FBX, DAE, 3DS, OFF, ...) go through assimp in float precision; all meshes of the
// scene are joined, each placed by its node transform.
PLANNER_API ImportedMesh readMesh(const std::string& path, const ImportOptions& options = {});

// The material file an OBJ written with a texture gets: PATH with its extension replaced by .mtl.
PLANNER_API std::string objMaterialPath(const std::string& objPath);

// Writes `mesh` (given in decimetres) in `unit` (so the file's 1 = one `unit`), stating the
// unit in the file (PLY/OBJ comment; STL header). Writes to a temporary file beside `path`
// and renames it, so `path` is either the old file or the complete new one. Throws MeshFileError.
PLANNER_API void writeMesh(const std::string& path, const TriMesh& mesh, MeshFormat format,
                           LengthUnit unit = LengthUnit::Decimetre, double scale = 1.0);

PLANNER_API void writeMesh(const std::string& path, const TriMesh& mesh, MeshFormat format, const WriteOptions& options);

// "ply" | "stl" | "obj" | "vtk" | "vtp" from a file name's extension; throws MeshFileError otherwise.
PLANNER_API MeshFormat formatFromPath(const std::string& path);
// The format named "ply", "stl", "obj", "vtk" or "vtp"; nullopt for any other name.
PLANNER_API std::optional<MeshFormat> formatFromName(const std::string& name);
PLANNER_API const char* formatName(MeshFormat format);

}  // namespace planner::io
