#pragma once
// CalibratedImages: the image as a calibration sees it, the one place images meet calibrations
// (the command line's train, teach-grasp and locate, and the Studio's real camera view all read
// through it). An image is checked against the calibration -- the size it was made for (any size
// when that is unknown) and its region of interest inside the image -- then, when the calibration
// has a lens, undistorted (camera/LensUndistorter.h); without a lens the image is returned as is.
//
// For a stream of images keep one CalibratedImages: the lens's remap tables are made once.
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>

#include "calib/Calibration.h"
#include "calib/RectifiedView.h"
#include "camera/LensUndistorter.h"

namespace visguide {

// An image the calibration does not take, or a lens that does not validate; what() is one line
// ("image is 640x480 but the calibration is for 1280x1024", "the calibration's region of
// interest: vertex 3 ... is outside the 640x480 image", "the calibration's lens: ...").
struct CalibratedImageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// CalibratedImageError unless `image` has the calibration's image size (when known) and the
// calibration's region of interest lies inside it. The image is not undistorted here.
void requireImageFitsCalibration(const cv::Mat& image, const Calibration& calib);

class CalibratedImages {
  public:
    // CalibratedImageError when the calibration's lens does not validate or it cannot be
    // rectified.
    explicit CalibratedImages(Calibration calib);

    // `image` checked by requireImageFitsCalibration, then undistorted when there is a lens and
    // rectified when asked.
    cv::Mat operator()(const cv::Mat& image) const;

    // Of the calibrated image: the source's calibration, or the rectified view's (a similarity,
    // its own size and region of interest, no lens).
    const Calibration& calibration() const { return view_ ? view_->calibration : calib_; }
    const Calibration& sourceCalibration() const { return calib_; }
    bool rectifies() const { return view_.has_value(); }
    // The calibration's region of interest as a mask for the calibrated image of `size` (empty
    // for the whole image, as PickPlanner::plan takes it). CalibratedImageError when a vertex
    // lies outside.
    cv::Mat roiMask(cv::Size size) const;

    // Source pixels <-> calibrated image pixels, and a region of the source in the calibrated
    // image (the identity unless rectified).
    Eigen::Vector2d toView(const Eigen::Vector2d& source_px) const;
    Eigen::Vector2d toSource(const Eigen::Vector2d& view_px) const;
    double angleToSourceDeg(const Eigen::Vector2d& view_px, double angle_deg) const;
    RegionOfInterest toView(const RegionOfInterest& source_roi) const;
    // A region drawn on the calibrated image, in the source's pixels (the whole stays whole).
    RegionOfInterest toSource(const RegionOfInterest& view_roi) const;

  private:
    Calibration calib_;
    std::optional<LensUndistorter> undistorter_;  // a lens without rectification
    std::optional<RectifiedView> view_;
    cv::Mat map1_, map2_;  // the view's remap (lens included), fixed point
};

}  // namespace visguide
