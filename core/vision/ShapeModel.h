#pragma once
// ShapeModel: a trained part class (the ObjectFinder model of the paper, section 5).
//
// Its frame ("loc", x_loc == MIA) is at the centre of mass C of the part's image with its x
// axis on the minimum inertia axis, the MIA's 180-degree ambiguity resolved by the sign of the
// third central moment along the axis (then across it), so that the same physical end of an
// asymmetric part is +x on every instance. All geometry is stored in that frame, in pixels of the
// training image: edge points with their gradient directions at each pyramid level, interior and
// hole sample points for verification.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/Segmenter.h"

namespace visguide {

struct ModelPoint {
    float x = 0, y = 0;    // model frame, level-0 pixels
    float nx = 0, ny = 0;  // unit gradient direction (dark -> bright in the training image)
};

struct ShapeModelLevel {
    std::vector<ModelPoint> points;
};

// Which part of a training image to train from: the operator's choice. The part is always a
// whole blob of the segmentation, never one cut by the image border or reaching out of `roi`.
//  - `at`: the part under this pixel (or the nearest within 5 px of it);
//  - `rect`: the one part lying wholly inside this rectangle;
//  - neither: the one part wholly in view (and inside `roi`); other regions that touch the image
//    border or leave `roi` (a light table's dark frame, the room beyond a belt) are ignored.
// `roi` (CV_8U of the image's size, non-zero inside; empty = the whole image) also limits the
// belt model to the belt or table.
struct TrainingSelection {
    bool has_at = false;
    cv::Point2d at;
    bool has_rect = false;
    cv::Rect rect;
    cv::Mat roi;
};

class ShapeModel {
  public:
    static constexpr int kRound = 0;  // symmetry_order of a round (washer-like) part

    // Trains from the part `selection` names in `image`. Throws std::invalid_argument on an
    // empty or unreadable image or a selection outside it, and std::runtime_error when the
    // selection holds no whole part or, without `at`, more than one.
    static ShapeModel train(const std::string& name, const cv::Mat& image,
                            const Segmenter& segmenter = Segmenter(),
                            const TrainingSelection& selection = {});

    std::string toJson() const;
    // Throws std::runtime_error naming what is wrong (not JSON, missing or bad field, a value
    // out of its range, a point outside the model's radius, over a limit of InputLimits.h):
    // every model it returns is safe to search with.
    static ShapeModel fromJson(const std::string& text);
    // The class it is stored under names it (renaming a class renames its model).
    void rename(const std::string& name);

    const std::string& name() const { return name_; }
    int symmetryOrder() const { return symmetry_order_; }  // 1 = none, n >= 2, 0 = round
    bool isRound() const { return symmetry_order_ == kRound; }
    // Angles are reported modulo this (360 / order, or 360 for an asymmetric part).
    double angleModulusDeg() const;
    double radius() const { return radius_; }  // farthest outline point from C, px
    double area() const { return area_; }
    int levels() const { return static_cast<int>(levels_.size()); }
    const ShapeModelLevel& level(int l) const { return levels_.at(static_cast<size_t>(l)); }
    const std::vector<cv::Point2f>& interiorSamples() const { return interior_; }
    const std::vector<cv::Point2f>& holeSamples() const { return holes_; }
    int polarity() const { return polarity_; }
    double edgeContrast() const { return edge_contrast_; }  // grey levels of the training step
    // |I_part / I_belt - 1| in the training image (Segmentation::part_contrast): a property of
    // the surfaces, not of the light, since gain and gradient multiply both. 0 when unknown (a
    // model file written before it was stored).
    double partContrast() const { return part_contrast_; }
    // The bright side's grey level over the dark side's across the part's edges (the same on
    // its outline and its holes), or 0 when unknown.
    double brightOverDark() const;
    // Where a found instance is reported (its frame's origin), in model coordinates (px, the
    // model frame at C): C itself, or for a part whose outline is nearly a circle the circle's
    // centre (see ShapeModel.cpp, nearCircleCentre). The fit's frame stays at C.
    cv::Point2d reportedOrigin() const { return reported_origin_; }
    // An instance's reported frame in the image from the fitted pose of C (u, v, angle in rad,
    // scale): its origin and, unchanged, its angle.
    cv::Point2d reportedAt(double u, double v, double theta, double scale) const;
    // The reported frame in the training image: its origin (uv_C, or the circle's centre) and the
    // MIA angle (deg, +u towards +v).
    cv::Point2d trainedOrigin() const;
    double trainedAngleDeg() const { return trained_angle_deg_; }

  private:
    std::string name_;
    int symmetry_order_ = 1;
    double radius_ = 0, area_ = 0;
    int polarity_ = 1;
    double edge_contrast_ = 0;
    double part_contrast_ = 0;
    cv::Point2d trained_uv_C_;
    double trained_angle_deg_ = 0;
    cv::Point2d reported_origin_{0, 0};
    std::vector<ShapeModelLevel> levels_;
    std::vector<cv::Point2f> interior_, holes_;
};

}  // namespace visguide
