#pragma once
// The one rule for which turns of a located part hold it the same way. A part with rotational
// symmetry of order n looks the same turned by 360/n, so vision knows its angle only modulo
// 360/n and a taught grip may be applied at any of the n equivalent angles; the clear-grip test
// and the reach check then choose among them (core/picking/PickPlanner). A round part (order 0,
// vision's ShapeModel::kRound) has no angle at all: it is tried at 12 turns of 30 degrees.
#include <algorithm>
#include <vector>

namespace visguide {

// The turns (deg, CCW, the first 0) at which a part of symmetry order `order` (1: none, n >= 2,
// 0: round) looks the same, in the order they are tried.
inline std::vector<double> symmetricTurnsDeg(int order) {
    const int n = order == 0 ? 12 : std::max(order, 1);
    std::vector<double> turns;
    turns.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) turns.push_back(360.0 * k / n);
    return turns;
}

}  // namespace visguide
