#pragma once
// CandidateArbiter: decides which candidates are parts. verify() checks a candidate against the
// segmentation (the model's interior must not lie on belt, its holes must not be mostly filled:
// this rejects a plate of another size, a strip one hole shorter, a washer); suppress() keeps,
// among candidates of all classes claiming the same material, the best scoring one, and drops a
// weaker candidate that overlaps a stronger one other than by lying under it.
#include <opencv2/core.hpp>
#include <vector>

#include "vision/Candidate.h"
#include "vision/Segmenter.h"

namespace visguide {

class CandidateArbiter {
  public:
    // `mask_level1`: the foreground mask at half resolution (CV_8U, non-zero = part).
    CandidateArbiter(cv::Mat mask_level1, double max_belt_fraction, double max_filled_holes);
    // With the segmentation's flattened image and the grey image at the mask's resolution, belt
    // that is glare (brighter than the belt where parts are darker, or saturated) is told apart
    // from missing material.
    CandidateArbiter(const Segmentation& level1, cv::Mat grey_level1, double max_belt_fraction,
                     double max_filled_holes);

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

    // Glare: a specular highlight saturates a patch of a metal part, a hole in the mask. Belt
    // that the candidate's interior lies on counts as glare, not as missing material, up to
    // kMaxGlareFraction of the interior samples, where it is
    //  - brighter than the belt by kGlareContrast of the part level when parts are darker, or
    //    saturated and clearly brighter than the belt (a belt lit or exposed to saturation is
    //    saturated itself: there a saturated pixel says nothing; missing material shows the
    //    belt's grey), or
    //    within kGlareRim of the model radius of such a pixel (the spot's rim, where its light
    //    falls off through the belt's grey), or
    //  - an enclosed patch (a background component off the image border) of at most
    //    kMaxGlarePatch of the model's area, which the part's material closes all round, or
    //  - where the nearest material well inside the part (no belt within kSoftDepthPx, beyond
    //    the blur of a sharp edge) is lit by kLitFraction of the part level or more, and lies
    //    within kGlareReach of the square root of the model's area: a highlight's light fades
    //    into the part over many pixels, where missing material ends at the part's sharp edge.
    //    This holds where the belt is clipped too, where the core's saturation says nothing.
    // Missing material (a plate of another size, a strip one hole shorter) is belt open to the
    // outside that ends at the part's sharp edge, and is still refused.
    static constexpr double kMaxGlareFraction = 0.5;
    static constexpr double kMaxGlarePatch = 0.35;
    static constexpr double kGlareContrast = 0.5;
    static constexpr double kGlareRim = 0.12;
    static constexpr double kGlareReach = 0.6;
    static constexpr double kLitFraction = 0.2;
    static constexpr int kSoftDepthPx = 2;
    bool isGlare(const cv::Point& p, double max_patch, double rim) const;
    // Of `belt` (level-1 pixels of the candidate's interior), those not beside softly lit
    // material (the last rule above); `material`: its interior samples on material.
    int notBesideSoftLight(const Candidate& fd, const std::vector<cv::Point>& belt,
                           const std::vector<cv::Point>& material) const;
    // The median level (on normalized_) of the candidate's interior samples on material.
    double partLevel(const std::vector<cv::Point>& material) const;
    // Material of the candidate's box with no belt within kSoftDepthPx (the box's outside counts
    // as belt), CV_8U 0 / 255.
    cv::Mat deepMaterial(const cv::Rect& box) const;
    // Whether the deep pixel nearest to p (Euclidean, within `reach`) is lit below `lit_below`
    // on N's scale; false when none lies within reach. Searched in squares around p, nearest
    // first, for the few belt samples that ask (no distance transform of the box per candidate).
    bool nearestDeepIsLit(const cv::Mat& deep, const cv::Point& box_tl, const cv::Point& p,
                          double reach, float lit_below) const;
    // Whether a bright pixel lies within `rim` (Euclidean, level-1 px) of p: looked up around
    // the few belt pixels that ask, not by a distance transform of the whole frame per image.
    bool nearBrightPixel(const cv::Point& p, double rim) const;
    void labelBackground() const;        // once per frame, on the first candidate that needs it
    mutable cv::Mat background_labels_;  // CV_32S, 0 on material
    mutable std::vector<int> enclosed_area_;  // per label: area if enclosed, else -1

    cv::Mat mask_;
    cv::Mat normalized_, grey_;         // may be empty: then only enclosed patches are glare
    double saturated_glare_below_ = 0;  // on normalized_: a saturated pixel brighter than belt
    double max_belt_fraction_, max_filled_holes_;
};

}  // namespace visguide
