#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "mesh_io_detail.h"

namespace planner::io::detail {
namespace {

struct PositionKey {
    std::uint64_t bits[3];
    bool operator==(const PositionKey& o) const {
        return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
    }
};

struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull ^ (b >> 29);
        return static_cast<std::size_t>(h);
    }
};

PositionKey keyOf(const Vertices& V, Eigen::Index row) {
    PositionKey key{};
    for (int a = 0; a < 3; ++a) {
        const double value = V(row, a) + 0.0;  // -0.0 and +0.0 are the same place
        std::memcpy(&key.bits[a], &value, sizeof value);
    }
    return key;
}

}  // namespace

TriMesh weldIdenticalVertices(const TriMesh& soup) {
    std::unordered_map<PositionKey, int, PositionHash> firstSeen;
    firstSeen.reserve(static_cast<std::size_t>(soup.V.rows()));
    std::vector<int> newIndex(static_cast<std::size_t>(soup.V.rows()), -1);
    std::vector<Eigen::Index> keptRows;
    keptRows.reserve(static_cast<std::size_t>(soup.V.rows()));

    // Number vertices in the order the triangles first use them, as the file lists them.
    auto assign = [&](int vertex) {
        auto& slot = newIndex[static_cast<std::size_t>(vertex)];
        if (slot >= 0) return slot;
        auto [it, inserted] = firstSeen.emplace(keyOf(soup.V, vertex), static_cast<int>(keptRows.size()));
        if (inserted) keptRows.push_back(vertex);
        slot = it->second;
        return slot;
    };

    TriMesh welded;
    welded.F.resize(soup.F.rows(), 3);
    for (Eigen::Index t = 0; t < soup.F.rows(); ++t)
        for (int c = 0; c < 3; ++c) welded.F(t, c) = assign(soup.F(t, c));
    welded.V.resize(static_cast<Eigen::Index>(keptRows.size()), 3);
    for (std::size_t i = 0; i < keptRows.size(); ++i)
        welded.V.row(static_cast<Eigen::Index>(i)) = soup.V.row(keptRows[i]);
    return welded;
}

}  // namespace planner::io::detail
