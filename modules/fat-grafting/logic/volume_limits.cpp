#include "logic/volume_limits.h"

#include <cmath>
#include <cstdio>

namespace planner::fat_grafting {

std::string volumeProblem(const PreparedRegion& prepared, const Parameters& params) {
    if (!(params.volumeCm3 < 0)) return {};
    // The tissue under the outline: its area times the soft-tissue thickness (cm² x cm = cm³).
    const double tissueCm3 = prepared.areaCm2 * params.tissueThicknessMm / 10.0;
    const double limitCm3 = kMaxRemovedTissueFraction * tissueCm3;
    if (-params.volumeCm3 <= limitCm3) return {};
    char text[400];
    std::snprintf(text, sizeof text,
                  "Removing %.3g cm³ from this region (%.3g cm²) would take more than %.0f %% of the soft tissue under "
                  "it (%.3g cm³ for %.3g mm of tissue): at most %.3g cm³. Lower the volume, enlarge the region, or set "
                  "the tissue thickness.",
                  -params.volumeCm3, prepared.areaCm2, 100 * kMaxRemovedTissueFraction, tissueCm3,
                  params.tissueThicknessMm, limitCm3);
    return text;
}

}  // namespace planner::fat_grafting
