// The legacy .vtk file's geometry checked before VTK's reader sees it: VTK 9.1's legacy reader
// writes out of bounds on a cell section whose counts disagree with its data (one corrupted byte
// on a POLYGONS line was enough, fuzz_vtk), so the points and every cell section are walked here
// (counts, sizes, point ids in range; ASCII and BINARY, the 4.2 and the 5.1 cell layouts), and
// every word and header line fits VTK's 256-character buffers (a longer one overflowed them), and
// only the geometry is handed on: the attribute sections after it (POINT_DATA, CELL_DATA, ...)
// are not used for a model and are left out.
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

class Cursor {
public:
    Cursor(const std::string& name, const std::string& bytes) : name_(name), b_(bytes) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw MeshFileError(name_ + ": not a readable VTK polygonal data file (" + what + ")");
    }
    size_t at() const { return p_; }
    bool done() const { return p_ >= b_.size(); }
    // The next line (without its end), the cursor after it.
    std::string line() {
        const size_t end = b_.find('\n', p_);
        std::string out = b_.substr(p_, end == std::string::npos ? std::string::npos : end - p_);
        p_ = end == std::string::npos ? b_.size() : end + 1;
        if (!out.empty() && out.back() == '\r') out.pop_back();
        if (out.size() > kLongest) fail("a line of more than 255 characters");
        checkText(out);
        return out;
    }
    // The rest of a header line, which must be empty: VTK reads its data right after the
    // header's words, wherever the line ends.
    void endOfLine() {
        const std::string rest = line();
        if (rest.find_first_not_of(" \t") != std::string::npos) fail("words after a section's header");
    }
    void skipBlank() {
        while (p_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[p_]))) ++p_;
    }
    std::string token() {
        skipBlank();
        const size_t start = p_;
        while (p_ < b_.size() && !std::isspace(static_cast<unsigned char>(b_[p_]))) ++p_;
        if (p_ - start > kLongest) fail("a word of more than 255 characters");
        std::string out = b_.substr(start, p_ - start);
        checkText(out);
        return out;
    }
    // Whether the next word is `word` (the cursor stays when it is not; binary data may follow).
    bool nextIs(const std::string& word) {
        const size_t from = p_;
        skipBlank();
        const bool is = b_.compare(p_, word.size(), word) == 0 &&
                        (p_ + word.size() == b_.size() || std::isspace(static_cast<unsigned char>(b_[p_ + word.size()])));
        if (!is) p_ = from;
        return is;
    }
    // ASCII numbers: the whole word must be the number.
    long long integer() {
        const std::string t = token();
        char* end = nullptr;
        const long long v = std::strtoll(t.c_str(), &end, 10);
        if (t.empty() || end != t.c_str() + t.size()) fail("\"" + t.substr(0, 20) + "\" where a whole number belongs");
        return v;
    }
    void number() {
        const std::string t = token();
        char* end = nullptr;
        std::strtod(t.c_str(), &end);
        if (t.empty() || end != t.c_str() + t.size()) fail("\"" + t.substr(0, 20) + "\" where a number belongs");
    }
    // Past `count` values of `size` bytes.
    void skipBinary(size_t count, size_t size) {
        if (count > (b_.size() - p_) / size) fail("the data ends before its count");
        p_ += count * size;
    }
    long long binaryInteger(size_t size) {
        if (b_.size() - p_ < size) fail("the data ends before its count");
        unsigned long long v = 0;
        for (size_t k = 0; k < size; ++k) v = (v << 8) | static_cast<unsigned char>(b_[p_ + k]);
        p_ += size;
        if (size == 4) return static_cast<long long>(static_cast<std::int32_t>(static_cast<std::uint32_t>(v)));
        return static_cast<long long>(v);
    }
    // A count that the file's remaining bytes can hold (one byte per value at least).
    long long count(long long v, const char* what) const {
        if (v < 0 || static_cast<unsigned long long>(v) > b_.size()) fail(std::string("an impossible ") + what);
        return v;
    }

private:
    // Text VTK reads as words and lines: no control character (a NUL in a number crashed it).
    void checkText(const std::string& text) const {
        for (const char ch : text) {
            const auto u = static_cast<unsigned char>(ch);
            if ((u < 0x20 && ch != '\t') || u == 0x7f) fail("a control character in its text");
        }
    }
    static constexpr size_t kLongest = 255;  // VTK's reader reads words and lines into char[256]
    std::string name_;
    const std::string& b_;
    size_t p_ = 0;
};

size_t typeSize(const std::string& type) {
    if (type == "unsigned_char" || type == "char") return 1;
    if (type == "unsigned_short" || type == "short") return 2;
    if (type == "unsigned_int" || type == "int" || type == "float" || type == "vtktypeint32" || type == "vtktypeuint32") return 4;
    if (type == "unsigned_long" || type == "long" || type == "double" || type == "vtkIdType" || type == "vtktypeint64" ||
        type == "vtktypeuint64")
        return 8;
    return 0;
}

// Cell offsets and point ids: the signed types VTK writes them in (a short or char would be
// read by VTK as negative ids past 32767 / 127).
bool idType(const std::string& type) {
    return type == "int" || type == "long" || type == "vtkIdType" || type == "vtktypeint32" || type == "vtktypeint64";
}

struct GeometryWalker {
    Cursor& c;
    bool binary;
    bool offsetsLayout;  // 5.x files: OFFSETS and CONNECTIVITY; 4.x: counts and ids (VTK decides by the version)
    long long points = -1;

    long long value(size_t size) { return binary ? c.binaryInteger(size) : c.integer(); }

    void readPoints(long long n, const std::string& type) {
        const size_t size = typeSize(type);
        if (size == 0) c.fail("points of an unknown type \"" + type.substr(0, 20) + "\"");
        points = c.count(n, "number of points");
        if (binary) {
            c.skipBinary(static_cast<size_t>(3 * points), size);
        } else {
            for (long long i = 0; i < 3 * points; ++i) c.number();
        }
    }

    void checkId(long long id) const {
        if (id < 0 || id >= points) c.fail("a cell names point " + std::to_string(id) + " of " + std::to_string(points));
    }

    // VERTICES / LINES / POLYGONS / TRIANGLE_STRIPS a b: 4.2 (a cells in b integers: a count,
    // then that many ids) or 5.1 (OFFSETS of a values, CONNECTIVITY of b ids).
    void readCells(long long a, long long b) {
        if (points < 0) c.fail("cells before the points");
        c.count(a, "number of cells");
        c.count(b, "cell size");
        if (c.nextIs("OFFSETS") != offsetsLayout)
            c.fail(offsetsLayout ? "a version 5 cell section without OFFSETS" : "OFFSETS in a file of version 4 or older");
        if (offsetsLayout) {
            c.token();
            if (a < 1 || (a == 1 && b != 0)) c.fail("a cell section without its leading offset");
            const std::string type = c.token();
            const size_t size = typeSize(type);
            if (!idType(type)) c.fail("offsets of a type VTK does not write them in");
            c.endOfLine();
            long long previous = 0;
            for (long long i = 0; i < a; ++i) {
                const long long o = value(size);
                if ((i == 0 && o != 0) || o < previous || o > b) c.fail("cell offsets out of order or beyond the connectivity");
                previous = o;
            }
            if (a > 0 && previous != b) c.fail("the last cell offset is not the connectivity's size");
            if (c.token() != "CONNECTIVITY") c.fail("OFFSETS without CONNECTIVITY");
            const std::string connectivityType = c.token();
            const size_t idSize = typeSize(connectivityType);
            if (!idType(connectivityType)) c.fail("connectivity of a type VTK does not write it in");
            c.endOfLine();
            for (long long i = 0; i < b; ++i) checkId(value(idSize));
            return;
        }
        // 4.2: a count, then that many ids, per cell.
        long long used = 0;
        for (long long cell = 0; cell < a; ++cell) {
            const long long k = value(4);
            if (k < 0 || k > b - used - 1) c.fail("a cell longer than its section");
            used += 1 + k;
            for (long long j = 0; j < k; ++j) checkId(value(4));
        }
        if (used != b) c.fail("a cell section whose size does not match its cells");
    }
};

}  // namespace

size_t checkLegacyVtkGeometry(const std::string& name, const std::string& bytes) {
    Cursor c(name, bytes);
    const std::string first = c.line();
    const std::string prefix = "# vtk DataFile Version ";
    if (first.rfind(prefix, 0) != 0 || first.size() <= prefix.size() || !std::isdigit(static_cast<unsigned char>(first[prefix.size()])))
        c.fail("no \"# vtk DataFile Version N.M\" first line");
    const bool offsetsLayout = std::atoi(first.c_str() + prefix.size()) >= 5;
    c.line();  // the title
    const std::string encoding = c.token();
    if (encoding != "ASCII" && encoding != "BINARY") c.fail("neither ASCII nor BINARY");
    if (c.token() != "DATASET" || c.token() != "POLYDATA") c.fail("not DATASET POLYDATA");
    c.endOfLine();
    GeometryWalker r{c, encoding == "BINARY", offsetsLayout};
    while (true) {
        c.skipBlank();
        const size_t start = c.at();
        if (c.done()) return start;
        const std::string keyword = c.token();
        if (keyword == "POINTS") {
            const long long n = c.integer();
            const std::string type = c.token();
            c.endOfLine();
            r.readPoints(n, type);
        } else if (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" || keyword == "TRIANGLE_STRIPS") {
            const long long a = c.integer(), b = c.integer();
            c.endOfLine();
            r.readCells(a, b);
        } else if (keyword == "METADATA") {  // 5.1: information keys, up to an empty line
            c.line();
            while (!c.done() && !c.line().empty()) {
            }
        } else {
            if (r.points < 0) c.fail("no POINTS before \"" + keyword.substr(0, 20) + "\"");
            return start;  // POINT_DATA, CELL_DATA, FIELD ...: attributes, not geometry
        }
    }
}

}  // namespace planner::io::detail
