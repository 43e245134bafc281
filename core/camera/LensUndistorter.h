#pragma once
// LensUndistorter: a LensModel applied to images, its remap tables computed once (at
// construction) so a stream of frames pays only the remap (about a millisecond for 1280x1024).
//
// The undistorted image has the lens's size and camera matrix (LensModel.h): a barrel lens's
// outer rim falls outside it, and where an output pixel's ray falls outside the sensor (the
// corners, for a pincushion lens) there is no measurement. The nearest border pixel is repeated
// there, not black, so it reads as the background at the border rather than as a dark part, and
// validMask() says where that is. The remap tables are OpenCV's fixed point (1/32 px).
#include <opencv2/core.hpp>

#include "camera/LensModel.h"

namespace visguide {

class LensUndistorter {
  public:
    // std::invalid_argument when the lens does not validate.
    explicit LensUndistorter(LensModel lens);

    const LensModel& lens() const { return lens_; }
    // The image undistorted, same type and size (bilinear). std::invalid_argument when the image
    // is not the lens's size.
    cv::Mat apply(const cv::Mat& image) const;
    // CV_8UC1 of the lens's size: 255 where the undistorted pixel was seen by the sensor.
    const cv::Mat& validMask() const { return valid_; }

  private:
    LensModel lens_;
    cv::Mat map1_, map2_;  // fixed-point maps (CV_16SC2 + CV_16UC1) for cv::remap
    cv::Mat valid_;
};

}  // namespace visguide
