#pragma once
// Near symmetry: the turns about its frame's origin under which a part's outline nearly repeats
// without repeating closely enough to be called symmetric (ShapeModel's symmetry order). A blade
// whose two ends differ a little, a strip with one chamfered end: the coarse search sees both
// ways round as equally good, so ObjectFinder tries each candidate turned by these too and lets
// the full-resolution fit pick the way round that matches.
#include <cstddef>
#include <vector>

#include "vision/ShapeModel.h"

namespace visguide {

// At most this many turns: a part of a higher symmetry order (a gear) repeats under every one
// of its turns to within the fit's noise, so trying them all buys nothing.
constexpr size_t kMaxNearSymmetricTurns = 3;

struct NearTurn {
    double turn = 0;       // rad
    double agreement = 0;  // mean |cos|, 0..1
};

// Turns (rad, in (0, 2 pi)) at which the model's level-0 edge points, turned about the origin,
// agree with the unturned outline on at least `min_agreement` of their gradient direction (mean
// |cos| against the outline drawn a pixel wide), but below `max_agreement`: the local maxima over
// 1-degree steps at least 10 degrees from none, best first, at most kMaxNearSymmetricTurns.
// These include the turns of a symmetric part whose ends differ by a pixel (ShapeModel's
// symmetry test calls the blade of pca_test1 2-fold symmetric: 0.973; each end still fits its
// own end best). Above `max_agreement` the outline repeats exactly (a rendered LIG: 0.997) and
// either way round fits alike, so trying both would only cost time. Empty for a round part.
std::vector<NearTurn> nearSymmetricTurns(const ShapeModel& model, double min_agreement = 0.7,
                                         double max_agreement = 0.99);

}  // namespace visguide
