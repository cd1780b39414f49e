// PLY is read here rather than by assimp: assimp (built with float ai_real) would round
// `property double` coordinates, and its loader trusts header counts. Reading it ourselves keeps
// the file's vertex order and count exactly, makes write/read round trips bitwise exact, and lets
// a hostile header ("element vertex 4000000000") be refused before anything is allocated.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <vector>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Encoding { Ascii, BinaryLittle, BinaryBig };

std::optional<Scalar> scalarFromName(const std::string& name) {
    if (name == "char" || name == "int8") return Scalar::Int8;
    if (name == "uchar" || name == "uint8") return Scalar::UInt8;
    if (name == "short" || name == "int16") return Scalar::Int16;
    if (name == "ushort" || name == "uint16") return Scalar::UInt16;
    if (name == "int" || name == "int32") return Scalar::Int32;
    if (name == "uint" || name == "uint32") return Scalar::UInt32;
    if (name == "float" || name == "float32") return Scalar::Float32;
    if (name == "double" || name == "float64") return Scalar::Float64;
    return std::nullopt;
}

std::size_t byteSize(Scalar s) {
    switch (s) {
        case Scalar::Int8: case Scalar::UInt8: return 1;
        case Scalar::Int16: case Scalar::UInt16: return 2;
        case Scalar::Int32: case Scalar::UInt32: case Scalar::Float32: return 4;
        case Scalar::Float64: return 8;
    }
    return 1;
}

struct Property {
    std::string name;
    Scalar type = Scalar::Float32;
    bool isList = false;
    Scalar countType = Scalar::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

struct Header {
    Encoding encoding = Encoding::Ascii;
    std::vector<Element> elements;
    std::size_t dataOffset = 0;
    std::optional<LengthUnit> statedUnit;
    std::string textureFile;  // "comment TextureFile NAME" (MeshLab's, trimesh's)
};

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
    throw MeshFileError(name + ": " + problem);
}

Header parseHeader(const std::string& name, const std::string& bytes) {
    Header header;
    std::size_t pos = 0;
    int lineNumber = 0;
    bool sawFormat = false;
    for (;;) {
        const std::size_t eol = bytes.find('\n', pos);
        if (eol == std::string::npos) fail(name, "PLY header has no end_header line (truncated file?)");
        std::string line = bytes.substr(pos, eol - pos);
        pos = eol + 1;
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream in(line);
        std::string keyword;
        in >> keyword;
        if (lineNumber == 1) {
            if (keyword != "ply") fail(name, "not a PLY file (first line is not 'ply')");
            continue;
        }
        const std::string where = "PLY header line " + std::to_string(lineNumber) + ": ";
        if (keyword.empty() || keyword == "obj_info") continue;
        if (keyword == "comment") {
            std::string word, unitText;
            in >> word >> unitText;
            if (word == "unit" || word == "unit:" || word == "units") {
                if (auto unit = unitFromStatement(unitText)) header.statedUnit = unit;
            }
            if (word == "TextureFile") header.textureFile = unitText;
            continue;
        }
        if (keyword == "format") {
            std::string encoding, version;
            in >> encoding >> version;
            if (encoding == "ascii") header.encoding = Encoding::Ascii;
            else if (encoding == "binary_little_endian") header.encoding = Encoding::BinaryLittle;
            else if (encoding == "binary_big_endian") header.encoding = Encoding::BinaryBig;
            else fail(name, where + "unknown format '" + encoding + "'");
            sawFormat = true;
            continue;
        }
        if (keyword == "element") {
            Element element;
            std::string countText;
            in >> element.name >> countText;
            const char* first = countText.data();
            const char* last = first + countText.size();
            auto [end, ec] = std::from_chars(first, last, element.count);
            if (element.name.empty() || ec != std::errc() || end != last)
                fail(name, where + "element needs a name and a non-negative count");
            header.elements.push_back(element);
            continue;
        }
        if (keyword == "property") {
            if (header.elements.empty()) fail(name, where + "property before any element");
            Property property;
            std::string typeName;
            in >> typeName;
            if (typeName == "list") {
                std::string countName, itemName;
                in >> countName >> itemName >> property.name;
                auto countType = scalarFromName(countName);
                auto itemType = scalarFromName(itemName);
                if (!countType || !itemType || property.name.empty())
                    fail(name, where + "malformed list property");
                if (*countType == Scalar::Float32 || *countType == Scalar::Float64)
                    fail(name, where + "a list's length cannot be a floating-point type");
                property.isList = true;
                property.countType = *countType;
                property.type = *itemType;
            } else {
                auto type = scalarFromName(typeName);
                in >> property.name;
                if (!type || property.name.empty())
                    fail(name, where + "unknown property type '" + typeName + "'");
                property.type = *type;
            }
            header.elements.back().properties.push_back(property);
            continue;
        }
        if (keyword == "end_header") break;
        fail(name, where + "unexpected keyword '" + keyword + "'");
    }
    if (!sawFormat) fail(name, "PLY header has no format line");
    header.dataOffset = pos;
    return header;
}

// The fewest bytes an element's rows can take, so that a header's counts can be checked
// against the file's size before anything is allocated.
std::uint64_t minimumRowBytes(const Element& element, Encoding encoding) {
    std::uint64_t bytes = 0;
    for (const auto& p : element.properties) {
        if (encoding == Encoding::Ascii) bytes += 2;  // one digit and one separator
        else bytes += byteSize(p.isList ? p.countType : p.type);
    }
    return bytes;
}

class Reader {
public:
    Reader(const std::string& name, const std::string& bytes, std::size_t offset, Encoding encoding)
        : name_(name), data_(bytes.data()), pos_(offset), size_(bytes.size()), encoding_(encoding) {}

    std::size_t remaining() const { return size_ - pos_; }

    // `element` and `row` only name the place in error messages.
    double readNumber(Scalar type, const std::string& element, std::uint64_t row) {
        return encoding_ == Encoding::Ascii ? readAscii(type, element, row)
                                            : readBinary(type, element, row);
    }

    // Text rows end with a line break. A file cut inside its last number still parses (the
    // number cut short, "124" read as "1", often another valid index): the missing line
    // break is what shows it.
    void checkAsciiEnd() const {
        std::size_t p = pos_;
        while (p < size_ && (data_[p] == ' ' || data_[p] == '\t')) ++p;
        if (p >= size_ || (data_[p] != '\n' && data_[p] != '\r'))
            throw MeshFileError(name_ + ": the last row does not end with a line break (truncated file?)");
    }

private:
    double readBinary(Scalar type, const std::string& element, std::uint64_t row) {
        const std::size_t n = byteSize(type);
        if (remaining() < n) truncated(element, row);
        unsigned char raw[8];
        std::memcpy(raw, data_ + pos_, n);
        pos_ += n;
        const bool fileLittle = encoding_ == Encoding::BinaryLittle;
        const bool hostLittle = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
        if (fileLittle != hostLittle) std::reverse(raw, raw + n);
        switch (type) {
            case Scalar::Int8: { std::int8_t v; std::memcpy(&v, raw, 1); return v; }
            case Scalar::UInt8: { std::uint8_t v; std::memcpy(&v, raw, 1); return v; }
            case Scalar::Int16: { std::int16_t v; std::memcpy(&v, raw, 2); return v; }
            case Scalar::UInt16: { std::uint16_t v; std::memcpy(&v, raw, 2); return v; }
            case Scalar::Int32: { std::int32_t v; std::memcpy(&v, raw, 4); return v; }
            case Scalar::UInt32: { std::uint32_t v; std::memcpy(&v, raw, 4); return v; }
            case Scalar::Float32: { float v; std::memcpy(&v, raw, 4); return v; }
            case Scalar::Float64: { double v; std::memcpy(&v, raw, 8); return v; }
        }
        return 0.0;
    }

    double readAscii(Scalar type, const std::string& element, std::uint64_t row) {
        while (pos_ < size_ && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
        if (pos_ >= size_) truncated(element, row);
        const char* first = data_ + pos_;
        const char* last = data_ + size_;
        double value = 0.0;
        std::from_chars_result result{};
        if (type == Scalar::Float32 || type == Scalar::Float64) {
            result = std::from_chars(first, last, value);
        } else {
            std::int64_t integer = 0;
            result = std::from_chars(first, last, integer);
            value = static_cast<double>(integer);
        }
        if (result.ec != std::errc() ||
            (result.ptr < last && !std::isspace(static_cast<unsigned char>(*result.ptr))))
            throw MeshFileError(name_ + ": " + element + " " + std::to_string(row) +
                                " holds something that is not a number");
        pos_ = static_cast<std::size_t>(result.ptr - data_);
        return value;
    }

    [[noreturn]] void truncated(const std::string& element, std::uint64_t row) const {
        throw MeshFileError(name_ + ": file ends in the middle of " + element + " " +
                            std::to_string(row) + " (truncated file)");
    }

    const std::string& name_;
    const char* data_;
    std::size_t pos_;
    std::size_t size_;
    Encoding encoding_;
};

int findProperty(const Element& element, const std::string& propertyName) {
    for (std::size_t i = 0; i < element.properties.size(); ++i)
        if (element.properties[i].name == propertyName) return static_cast<int>(i);
    return -1;
}

// The first of `names` the element has as a scalar property, else -1.
int findAnyProperty(const Element& element, std::initializer_list<const char*> names) {
    for (const char* n : names)
        if (int i = findProperty(element, n); i >= 0 && !element.properties[static_cast<std::size_t>(i)].isList) return i;
    return -1;
}

// A colour channel as 0..255: integer types as they are, floating point ones as 0..1.
unsigned char colourByte(double value, Scalar type) {
    const double v = (type == Scalar::Float32 || type == Scalar::Float64) ? value * 255.0 : value;
    return static_cast<unsigned char>(std::clamp(std::round(v), 0.0, 255.0));
}

}  // namespace

ParsedMesh readPly(const std::string& name, const std::string& bytes) {
    const Header header = parseHeader(name, bytes);

    std::uint64_t needed = 0;
    const std::uint64_t available = bytes.size() - header.dataOffset;
    for (const auto& element : header.elements) {
        const std::uint64_t row = std::max<std::uint64_t>(minimumRowBytes(element, header.encoding), 1);
        if (element.count > available / row ||
            needed + element.count * row > available + (header.encoding == Encoding::Ascii ? 1 : 0))
            fail(name, "header announces " + std::to_string(element.count) + " " + element.name +
                           " rows, but only " + std::to_string(available) +
                           " bytes of data follow (truncated file or corrupt header)");
        needed += element.count * row;
    }

    ParsedMesh parsed;
    parsed.format = "ply";
    parsed.statedUnit = header.statedUnit;
    parsed.attributes.textureImage = header.textureFile;
    std::vector<int> triangles;
    bool sawVertices = false;
    bool sawFaces = false;
    std::uint64_t vertexCount = 0;

    Reader reader(name, bytes, header.dataOffset, header.encoding);
    for (const auto& element : header.elements) {
        const bool isVertex = element.name == "vertex";
        const bool isFace = element.name == "face";
        int coordinate[3] = {-1, -1, -1};
        int colour[4] = {-1, -1, -1, -1};
        int texture[2] = {-1, -1};
        int indexList = -1;
        if (isVertex) {
            if (sawVertices) fail(name, "more than one vertex element");
            sawVertices = true;
            const char* axes[3] = {"x", "y", "z"};
            for (int a = 0; a < 3; ++a) {
                coordinate[a] = findProperty(element, axes[a]);
                if (coordinate[a] < 0 || element.properties[coordinate[a]].isList)
                    fail(name, std::string("vertex element has no scalar property '") + axes[a] + "'");
            }
            if (element.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
                fail(name, "too many vertices (" + std::to_string(element.count) + ")");
            vertexCount = element.count;
            parsed.mesh.V.resize(static_cast<Eigen::Index>(element.count), 3);
            colour[0] = findAnyProperty(element, {"red", "diffuse_red"});
            colour[1] = findAnyProperty(element, {"green", "diffuse_green"});
            colour[2] = findAnyProperty(element, {"blue", "diffuse_blue"});
            colour[3] = findAnyProperty(element, {"alpha", "diffuse_alpha"});
            if (colour[0] >= 0 && colour[1] >= 0 && colour[2] >= 0) {
                parsed.attributes.colours.setConstant(static_cast<Eigen::Index>(element.count), 4, 255);
            } else {
                colour[0] = colour[1] = colour[2] = colour[3] = -1;
            }
            texture[0] = findAnyProperty(element, {"s", "u", "texture_u", "texture_s"});
            texture[1] = findAnyProperty(element, {"t", "v", "texture_v", "texture_t"});
            if (texture[0] >= 0 && texture[1] >= 0) parsed.attributes.uv.resize(static_cast<Eigen::Index>(element.count), 2);
            else texture[0] = texture[1] = -1;
        }
        if (isFace) {
            sawFaces = true;
            indexList = findProperty(element, "vertex_indices");
            if (indexList < 0) indexList = findProperty(element, "vertex_index");
            if (indexList < 0 || !element.properties[indexList].isList)
                fail(name, "face element has no list property 'vertex_indices'");
            // Exact for triangle meshes; bounded by the file's size for any other.
            const std::uint64_t rowBytes = header.encoding == Encoding::Ascii ? 8 : 13;
            triangles.reserve(3 * std::min<std::uint64_t>(element.count, available / rowBytes + 1));
        }

        std::vector<int> polygon;
        for (std::uint64_t row = 0; row < element.count; ++row) {
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (!property.isList) {
                    const double value = reader.readNumber(property.type, element.name, row);
                    const auto r = static_cast<Eigen::Index>(row);
                    for (int a = 0; a < 3; ++a)
                        if (coordinate[a] == static_cast<int>(p)) parsed.mesh.V(r, a) = value;
                    for (int c = 0; c < 4; ++c)
                        if (colour[c] == static_cast<int>(p)) parsed.attributes.colours(r, c) = colourByte(value, property.type);
                    for (int c = 0; c < 2; ++c)
                        if (texture[c] == static_cast<int>(p)) parsed.attributes.uv(r, c) = value;
                    continue;
                }
                const double lengthValue = reader.readNumber(property.countType, element.name, row);
                if (lengthValue < 0 || lengthValue != std::floor(lengthValue))
                    fail(name, element.name + " " + std::to_string(row) + " has a bad list length");
                const auto length = static_cast<std::uint64_t>(lengthValue);
                const bool isIndices = static_cast<int>(p) == indexList;
                if (isIndices) polygon.clear();
                for (std::uint64_t k = 0; k < length; ++k) {
                    const double item = reader.readNumber(property.type, element.name, row);
                    if (!isIndices) continue;
                    if (item < 0 || item >= static_cast<double>(vertexCount) || item != std::floor(item))
                        fail(name, "face " + std::to_string(row) + " refers to vertex " +
                                       formatExact(item) + ", but the file has " +
                                       std::to_string(vertexCount) + " vertices" +
                                       (sawVertices ? "" : " before its faces"));
                    polygon.push_back(static_cast<int>(item));
                }
                // Polygons become fans; PLY faces are convex in practice (assimp does the same).
                if (isIndices)
                    for (std::size_t k = 2; k < polygon.size(); ++k)
                        triangles.insert(triangles.end(), {polygon[0], polygon[k - 1], polygon[k]});
            }
        }
    }

    if (header.encoding == Encoding::Ascii) reader.checkAsciiEnd();
    if (!sawVertices) fail(name, "PLY file has no vertex element (not a mesh)");
    if (!sawFaces || triangles.empty())
        fail(name, "has no triangles (points or lines only)");
    if (triangles.size() / 3 > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        fail(name, "too many triangles");
    parsed.mesh.F = Eigen::Map<const Triangles>(triangles.data(),
                                                static_cast<Eigen::Index>(triangles.size() / 3), 3);
    return parsed;
}

}  // namespace planner::io::detail
