#pragma once
// Python's arrays are in millimetres, the model store in decimetres. The conversions are the
// ones planner-cli's own reading does, so that a model file in mm at scale 1 reaches the logic
// with the very bits planner-cli's store holds (io::readMesh: file x lengthFactor(unit, dm) x
// scale; markers: mm x 0.01, as the modules' markers.load).
#include <algorithm>

#include "planner/mesh.h"
#include "planner/units.h"

namespace planner::python {


inline Vertices dmFromMm(const Vertices& mm) { return mm * lengthFactor(LengthUnit::Millimetre, LengthUnit::Decimetre); }

// The result's vertices in mm: a vertex the run left where it was (the result copies it bit for
// bit, at its index) is the caller's own row again, not a round trip through decimetres.
inline Vertices mmFromDm(const Vertices& resultDm, const Vertices& inputDm, const Vertices& inputMm) {
    Vertices mm = resultDm / lengthFactor(LengthUnit::Millimetre, LengthUnit::Decimetre);
    const Eigen::Index shared = std::min(resultDm.rows(), inputDm.rows());
    for (Eigen::Index v = 0; v < shared; ++v)
        if (resultDm.row(v) == inputDm.row(v)) mm.row(v) = inputMm.row(v);
    return mm;
}

}  // namespace planner::python
