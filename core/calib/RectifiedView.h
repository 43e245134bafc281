#pragma once
// RectifiedView: the camera's image resampled onto the table plane (issue 10, perspective), for
// a calibration whose map is not a similarity (a camera that does not look straight down). In
// the view a part has the same size and shape wherever it lies, so the locator's similarity
// pose fits it as it fits a straight-down view, and the scale it measures is the part's own.
//
// The view's pixels are a similarity of the table plane: the scale (mmPerPixel) and the
// direction of the image's axes at the image centre are kept, so a camera that looks nearly
// straight down gets nearly its own image back. The view is as large as the image's footprint
// on the plane plus a pixel of margin each side, so nothing the camera sees is cut off; its
// pixels outside the footprint were not seen, and its region of interest is the footprint (or
// the calibration's region, mapped into the view). Pixel coordinates of the source are those
// H_base_px maps (undistorted when the calibration has a lens).
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/Calibration.h"
#include "camera/RegionOfInterest.h"

namespace visguide {

struct RectifiedView {
    // Of the view image: a similarity map, no lens, rectify off, the view's size and region.
    Calibration calibration;
    Eigen::Matrix3d H_view_px = Eigen::Matrix3d::Identity();  // source (u, v, 1) -> view pixel
    cv::Size source_size;

    Eigen::Vector2d toView(const Eigen::Vector2d& source_px) const;
    Eigen::Vector2d toSource(const Eigen::Vector2d& view_px) const;
    // A direction at view pixel view_px (deg from +u towards +v) as the source image shows it.
    double angleToSourceDeg(const Eigen::Vector2d& view_px, double angle_deg) const;
    // A region of the source image in the view; the whole source image is its footprint.
    RegionOfInterest toView(const RegionOfInterest& source_roi) const;
};

// The view of `calib` (its image size must be known). std::invalid_argument when the view would
// hold more than 4 times the image's pixels: the camera looks too obliquely at the table.
RectifiedView rectifiedView(const Calibration& calib);

}  // namespace visguide
