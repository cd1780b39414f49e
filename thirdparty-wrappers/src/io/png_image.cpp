#include "planner/io/png_image.h"

#include <stdexcept>

#include <zlib.h>

#include "planner/files/write_file_atomically.h"

namespace planner::io {
namespace {

void appendU32BigEndian(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

// One chunk: length, type, data, CRC-32 of type and data (big-endian, PNG's byte order).
void appendChunk(std::string& out, const char type[5], const std::string& data) {
    appendU32BigEndian(out, static_cast<std::uint32_t>(data.size()));
    const std::string typed = std::string(type, 4) + data;
    out += typed;
    appendU32BigEndian(out, static_cast<std::uint32_t>(
                                ::crc32(0L, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size()))));
}

}  // namespace

std::string encodePng(const RgbImage& image) {
    constexpr int kMaxSide = 16384;
    if (image.width <= 0 || image.height <= 0 || image.width > kMaxSide || image.height > kMaxSide)
        throw std::invalid_argument("a PNG image must be 1 to 16384 pixels a side");
    const size_t row = static_cast<size_t>(image.width) * 3;
    if (image.rgb.size() != row * static_cast<size_t>(image.height))
        throw std::invalid_argument("the PNG image's pixels do not match its size");
    // Each row: its filter type (0, none), then its pixels.
    std::string raw;
    raw.reserve((row + 1) * static_cast<size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        raw.push_back('\0');
        raw.append(reinterpret_cast<const char*>(image.rgb.data()) + row * static_cast<size_t>(y), row);
    }
    uLongf packedSize = ::compressBound(static_cast<uLong>(raw.size()));
    std::string packed(packedSize, '\0');
    if (::compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(raw.data()),
                    static_cast<uLong>(raw.size()), 6) != Z_OK)
        throw std::runtime_error("the PNG image could not be compressed");
    packed.resize(packedSize);

    std::string header;
    appendU32BigEndian(header, static_cast<std::uint32_t>(image.width));
    appendU32BigEndian(header, static_cast<std::uint32_t>(image.height));
    header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, no interlace
    std::string out("\x89PNG\r\n\x1a\n", 8);
    appendChunk(out, "IHDR", header);
    appendChunk(out, "IDAT", packed);
    appendChunk(out, "IEND", std::string());
    return out;
}

void writePng(const std::string& path, const RgbImage& image) { files::writeFileAtomically(path, encodePng(image)); }

}  // namespace planner::io
