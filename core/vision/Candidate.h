#pragma once
// Candidate: an instance hypothesis of one class on its way from the coarse search to a reported
// Instance.
#include <vector>

#include "vision/MatchPose.h"
#include "vision/ModelFootprint.h"
#include "vision/ShapeModel.h"

namespace visguide {

struct Candidate {
    const ShapeModel* model = nullptr;
    const ModelFootprint* footprint = nullptr;
    MatchPose pose;
    // Other orientations of the same class at the same place that tracked nearly as well (a
    // near-symmetric part): the full-resolution fit keeps whichever scores best.
    std::vector<MatchPose> alternatives;
    double coverage = 0;  // model points in view, of all
    double ms = 0;        // refinement time
    int cls = 0;          // index in FindResult::per_class
};

}  // namespace visguide
