#pragma once
// Appends a scalar's bytes in little-endian order, whatever the host's order.
#include <algorithm>
#include <cstring>
#include <string>

namespace planner::io::detail {

template <typename T>
void appendLittleEndian(std::string& out, T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if constexpr (__BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__) std::reverse(raw, raw + sizeof(T));
    out.append(raw, sizeof(T));
}

}  // namespace planner::io::detail
