#pragma once
// Fat-graft follow-up: how much of the injected volume is still there.
#include <stdexcept>

namespace planner::geometry {

struct GraftRetention {
    double retainedVolume = 0.0;  // the unit of the inputs (cm³ in the module)
    double percent = 0.0;         // retained / injected x 100
};

// `gainedVolume`: the signed volume between the pre-op and the post-op surface inside the
// graft's outline (volume_between_surfaces.h, pre-op as A, post-op as B); `injectedVolume` > 0.
// The retained volume is the gain itself (a loss is a negative retention). Throws
// std::invalid_argument for an injected volume that is not positive.
inline GraftRetention graftRetention(double gainedVolume, double injectedVolume) {
    if (!(injectedVolume > 0)) throw std::invalid_argument("the injected volume must be positive");
    return GraftRetention{gainedVolume, 100.0 * gainedVolume / injectedVolume};
}

}  // namespace planner::geometry
