// The map's picture, drawn headless: the PNG decodes (zlib) to the pixels rendered; the bump is
// red in the view and nothing else is, a dent is blue; the colour bar runs blue - white - red and
// carries its labels.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>

#include <zlib.h>

#include "bump_scene.h"
#include "logic/compare_job.h"
#include "logic/map_image.h"
#include "numbers.h"
#include "planner/io/png_image.h"

namespace planner::compare {
namespace {

using planner::test::kDmPerMm;

std::uint32_t bigEndian(const std::string& s, size_t at) {
    std::uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
    return v;
}

// The pixels of a PNG encodePng wrote (one IDAT, filter 0 rows), checking every chunk's CRC.
io::RgbImage decode(const std::string& png) {
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    io::RgbImage out;
    std::string packed;
    for (size_t at = 8; at + 12 <= png.size();) {
        const std::uint32_t length = bigEndian(png, at);
        const std::string type = png.substr(at + 4, 4);
        const std::string typed = png.substr(at + 4, 4 + length);
        EXPECT_EQ(bigEndian(png, at + 8 + length),
                  static_cast<std::uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size()))))
            << type;
        if (type == "IHDR") {
            out.width = static_cast<int>(bigEndian(png, at + 8));
            out.height = static_cast<int>(bigEndian(png, at + 12));
        }
        if (type == "IDAT") packed += png.substr(at + 8, length);
        at += 12 + length;
    }
    const size_t row = static_cast<size_t>(out.width) * 3;
    std::string raw((row + 1) * static_cast<size_t>(out.height), '\0');
    uLongf size = static_cast<uLongf>(raw.size());
    EXPECT_EQ(::uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(packed.data()),
                           static_cast<uLong>(packed.size())),
              Z_OK);
    for (int y = 0; y < out.height; ++y) {
        EXPECT_EQ(raw[static_cast<size_t>(y) * (row + 1)], '\0');
        out.rgb.insert(out.rgb.end(), raw.begin() + static_cast<long>(static_cast<size_t>(y) * (row + 1) + 1),
                       raw.begin() + static_cast<long>(static_cast<size_t>(y + 1) * (row + 1)));
    }
    return out;
}

struct Counts {
    int red = 0, blue = 0, white = 0;
};
Counts count(const io::RgbImage& im, int x0, int x1, int y0, int y1) {
    Counts c;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = &im.rgb[(static_cast<size_t>(y) * static_cast<size_t>(im.width) + static_cast<size_t>(x)) * 3];
            if (p[0] > 150 && p[1] < 90 && p[2] < 90) ++c.red;
            if (p[2] > 150 && p[0] < 90) ++c.blue;
            if (p[0] > 230 && p[1] > 230 && p[2] > 230) ++c.white;
        }
    return c;
}

TEST(CompareMapImage, TheBumpIsRedADentBlueAndTheLegendReadsInMm) {
    const planner::test::BumpScene s = planner::test::makeBumpScene();
    std::atomic<bool> cancel{false};
    CompareInput in;
    in.aDm = TriMesh{s.before.V * kDmPerMm, s.before.F};
    in.bDm = TriMesh{s.after.V * kDmPerMm, s.after.F};
    in.align = Align::None;
    for (const Vec3& m : s.markers) in.outlineDm.push_back(m * kDmPerMm);
    const CompareResult r = runCompare(in, cancel);
    const double range = r.report["distance"]["colour_range_mm"][1].get<double>();
    const MapPicture pic;
    const io::RgbImage image = renderDistanceMap(r.bAlignedDm, r.distanceMm, r.covered, r.inside, range, pic);
    ASSERT_EQ(image.width, pic.width);
    ASSERT_EQ(image.height, pic.viewHeight + pic.legendHeight);
    const io::RgbImage back = decode(io::encodePng(image));
    EXPECT_EQ(back.width, image.width);
    EXPECT_EQ(back.height, image.height);
    EXPECT_TRUE(back.rgb == image.rgb) << "the PNG does not decode to the pixels drawn";

    // The view: the bump in red, no blue (nothing is inside A), the rest near white (0 mm).
    const Counts view = count(image, 0, pic.width, 0, pic.viewHeight);
    EXPECT_GT(view.red, 200);
    EXPECT_EQ(view.blue, 0);
    EXPECT_GT(view.white, 20 * view.red) << "the unchanged skin is not white";
    // The legend: blue on the left of the bar, red on the right, white labels under it.
    const int bar = pic.viewHeight + 20, left = pic.width / 10, right = pic.width - pic.width / 10;
    EXPECT_GT(count(image, left, left + 40, bar, bar + 20).blue, 700);
    EXPECT_GT(count(image, right - 40, right, bar, bar + 20).red, 700);
    EXPECT_GT(count(image, 0, pic.width, pic.viewHeight + 60, pic.viewHeight + 90).white, 500) << "no labels";

    // The same bump as a dent (A and B swapped): blue where it was red.
    std::vector<double> dent(r.distanceMm.size());
    for (size_t i = 0; i < dent.size(); ++i) dent[i] = -r.distanceMm[i];
    const Counts inward = count(renderDistanceMap(r.bAlignedDm, dent, r.covered, r.inside, range, pic), 0, pic.width, 0, pic.viewHeight);
    EXPECT_GT(inward.blue, 200);
    EXPECT_EQ(inward.red, 0);
    EXPECT_THROW(renderDistanceMap(r.bAlignedDm, {}, r.covered, r.inside, range), std::invalid_argument);
    EXPECT_THROW(io::encodePng(io::RgbImage{2, 2, {1, 2, 3}}), std::invalid_argument);
}

}  // namespace
}  // namespace planner::compare
