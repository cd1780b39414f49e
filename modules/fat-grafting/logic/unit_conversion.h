#pragma once
// The module's three unit systems: the model store's decimetres, the physics' metres and
// kilograms, and what the surgeon reads (mm, cm², cm³).
#include "planner/mesh.h"

namespace planner::fat_grafting::units {

constexpr double kMetresPerDm = 0.1;
constexpr double kDmPerMm = 0.01;
constexpr double kCm2PerDm2 = 100.0;
constexpr double kCm3PerDm3 = 1000.0;
constexpr double kCm3PerM3 = 1e6;
constexpr double kCm2PerM2 = 1e4;

inline double mmToDm(double mm) { return mm * kDmPerMm; }
inline double dmToMm(double dm) { return dm / kDmPerMm; }
inline double cm3ToM3(double cm3) { return cm3 / kCm3PerM3; }
inline double m3ToCm3(double m3) { return m3 * kCm3PerM3; }
inline double dm3ToCm3(double dm3) { return dm3 * kCm3PerDm3; }
inline double dm2ToCm2(double dm2) { return dm2 * kCm2PerDm2; }

inline TriMesh dmToMetres(const TriMesh& dm) {
    TriMesh m = dm;
    m.V *= kMetresPerDm;
    return m;
}

}  // namespace planner::fat_grafting::units
