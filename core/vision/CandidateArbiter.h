#pragma once
// CandidateArbiter: decides which candidates are parts. verify() checks a candidate against the
// segmentation (the model's interior must not lie on belt, its holes must not be mostly filled:
// this rejects a plate of another size, a strip one hole shorter, a washer); suppress() keeps,
// among candidates of all classes claiming the same material, the best scoring one, and drops a
// weaker candidate that overlaps a stronger one other than by lying under it.
#include <vector>

#include <opencv2/core.hpp>

#include "vision/Candidate.h"

namespace visguide {

class CandidateArbiter {
public:
    // `mask_level1`: the foreground mask at half resolution (CV_8U, non-zero = part).
    CandidateArbiter(cv::Mat mask_level1, double max_belt_fraction, double max_filled_holes);

    bool verify(const Candidate& candidate) const;
    std::vector<Candidate> suppress(std::vector<Candidate> candidates) const;

private:
    // A weaker candidate may overlap a stronger one only by lying under it (a covered part): its
    // outline is then hidden wherever the stronger one's material is. When instead its outline
    // shows there (segmentation boundaries deep inside the stronger one: its holes), it is a
    // class fitted across parts, explaining their edges (issue 3: a TE across a COIN and the LA
    // in its notch, the TE's holes on theirs, score 0.71).
    bool showsEdgesInside(const Candidate& weak, const Candidate& strong) const;
    // Of the weak candidate's edge points.
    static constexpr double kMaxEdgesShownInside = 0.04;

    void maskGradient(int x, int y, double& gx, double& gy) const;

    cv::Mat mask_;
    double max_belt_fraction_, max_filled_holes_;
};

}  // namespace visguide
