#pragma once
// ObjectFinder: finds every instance of every trained class in an image (the paper's
// ObjectFinder / VLOCATE), each with a sub-pixel pose.
//
// Method (Steger-style shape-based matching):
//  1. Top pyramid level (part radius ~10-20 px): exhaustive search over all rotations (and a few
//     scales) with precomputed rotated templates of quantised gradient orientations, scored on
//     LINE-MOD-style spread response maps (polarity-invariant, one add per feature per pixel);
//     CoarseSearch computes its result exactly without scoring every pixel (README, Speed).
//  2. Candidates are tracked down the pyramid by pattern search on the mean |cos| between the
//     model's and the image's gradient directions.
//  3. Full resolution: least squares (Gauss-Newton, Tukey-weighted) of (u, v, angle, scale)
//     fitting each model edge point to the image edge found along its normal.
//  4. Verification: the score is normalised against the full model (points out of view or
//     hidden count as missing); the model's interior must not lie on belt and its holes must not
//     be mostly filled (rejects the plate of another size, the strip one hole shorter, a washer).
//  5. Non-maximum suppression between overlapping candidates of all classes.
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/FindResult.h"
#include "vision/Segmenter.h"
#include "vision/ShapeModel.h"

namespace visguide {

struct FinderSettings {
    double min_score = 0.65;     // final, against the full model
    double coarse_score = 0.45;  // top level, fraction of the template's maximum
    // Tracking (mean |cos| of gradient directions): candidates below these are dropped after
    // the top level and after each level below it. Measured on VisionBench: real parts score
    // >= 0.68 at the top level and >= 0.72 below, the median candidate later rejected ~0.6.
    double track_score_top = 0.55;
    double track_score = 0.6;
    // Scale range of the search and tracking down the pyramid. Wider lets a candidate at the
    // coarse levels shrink onto a neighbour's edges (an LA in a COIN's notch, issue 3).
    double scale_min = 0.92, scale_max = 1.08;
    // Scale range of the full-resolution fit, which starts from the tracked pose: parts up to
    // +-10% off the trained size (part-to-part differences, perspective) are measured there.
    double refine_scale_min = 0.85,
           refine_scale_max = 1.15;   // part-to-part size and perspective +-10%
    double min_top_radius_px = 12;    // the top level is the highest where the part is this big
    double max_belt_fraction = 0.03;  // of interior samples lying on belt
    double max_filled_holes = 0.6;    // of hole samples lying on material
    int max_candidates_per_class = 60;
    // Parts of both polarities in one frame (a dark and a light colour of a class on a grey
    // belt): the segmentation's min_part_area_px is then taken from the classes (see
    // ObjectFinder::segmenterSettings).
    bool both_polarities = true;
    SegmenterSettings segmentation;
};

class ObjectFinder {
  public:
    explicit ObjectFinder(FinderSettings settings = {});
    ~ObjectFinder();
    ObjectFinder(ObjectFinder&&) noexcept;
    ObjectFinder& operator=(ObjectFinder&&) noexcept;

    // Precomputes the model's rotated top-level templates. Replaces a model of the same name.
    void addModel(const ShapeModel& model);
    void clear();
    int modelCount() const;

    // Throws std::invalid_argument on an empty or unsupported image.
    FindResult find(const cv::Mat& image) const;
    // What an empty region of interest means to find(): look for a light table in the image
    // (vision/BeltRegion's beltRegionOr, the one rule), or the whole image, when the caller has
    // looked already (PickPlanner segments with the same region).
    enum class EmptyRegion { FindTable, WholeImage };
    // Only inside a region of interest: `roi` is CV_8U of the image's size, non-zero inside (the
    // belt or table); empty: see EmptyRegion. Segmentation, search and scoring ignore what lies
    // outside, so the dark surroundings of a light table are neither belt nor part. Throws
    // std::invalid_argument when the roi has another size or type.
    FindResult find(const cv::Mat& image, const cv::Mat& roi,
                    EmptyRegion empty = EmptyRegion::FindTable) const;

    const FinderSettings& settings() const { return settings_; }
    // The segmentation settings for a full-resolution image of these classes: with
    // both_polarities, a region of the other polarity counts as parts from half the smallest
    // class's area at the smallest scale searched (SegmenterSettings::min_part_area_px). The
    // clear-grip test segments with these, so that a part of either polarity blocks a finger.
    SegmenterSettings segmenterSettings() const;

  private:
    struct Prepared;
    FinderSettings settings_;
    std::vector<std::unique_ptr<Prepared>> models_;
};

}  // namespace visguide
