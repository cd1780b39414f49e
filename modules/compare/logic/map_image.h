#pragma once
// A picture of the distance map without a display: a small software rasterizer (orthographic,
// z-buffered, Gouraud-interpolated distances, flat Lambert shading) in the desktop's diverging
// colours (blue inside, white at 0, red outside; grey where A does not reach), with a colour bar
// and its labels in mm under the view. It runs in CI without X or Xvfb: VTK here renders only
// through an X display, and VTK's offscreen (OSMesa/EGL) build is not what Debian ships.
#include <vector>

#include "planner/io/png_image.h"
#include "planner/mesh.h"

namespace planner::compare {

struct MapPicture {
    int width = 900;
    int viewHeight = 720;   // the model; the legend strip below it
    int legendHeight = 110;
};

// The view looks at the part that matters: the outline's vertices (`inside`) along their mean
// normal, else the vertices that changed (|distance| >= a tenth of the range) along their
// |distance|-weighted mean normal, else along +z; "up" is +y (or +z when the view is along y).
// The whole covered surface is framed. meshDm #V x 3 (dm), distanceMm/covered/inside #V,
// rangeMm > 0: the colours saturate at ±rangeMm. Throws std::invalid_argument on size mismatches.
io::RgbImage renderDistanceMap(const TriMesh& meshDm, const std::vector<double>& distanceMm, const std::vector<char>& covered,
                               const std::vector<char>& inside, double rangeMm, const MapPicture& picture = {});

// The diverging colour of `distanceMm` at ±rangeMm (the desktop's, model_view.cpp), 0..1 each.
Vec3 divergingColour(double distanceMm, double rangeMm);

}  // namespace planner::compare
