#include "calib/CalibratedImages.h"

#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace visguide {

void requireImageFitsCalibration(const cv::Mat& image, const Calibration& calib) {
    // A calibration of unknown image size (from pairs alone) takes an image of any size.
    if (calib.imageSizeKnown() &&
        (image.cols != calib.image_width || image.rows != calib.image_height))
        throw CalibratedImageError("image is " + std::to_string(image.cols) + "x" +
                                   std::to_string(image.rows) + " but the calibration is for " +
                                   std::to_string(calib.image_width) + "x" +
                                   std::to_string(calib.image_height));
    try {
        calib.roi.requireInside(image.cols, image.rows);
    } catch (const std::invalid_argument& e) {
        throw CalibratedImageError(std::string("the calibration's ") + e.what());
    }
}

namespace {

// One remap from the source image to the view, the lens undone on the way: for a view pixel p,
// initUndistortRectifyMap takes (newK R)^-1 p as the undistorted normalised ray, so with
// newK = I and R = H_view_px K that ray is K^-1 H_view_px^-1 p, the source pixel's.
void viewMaps(const RectifiedView& view, const std::optional<LensModel>& lens, cv::Mat& map1,
              cv::Mat& map2) {
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
    if (lens) {
        K = cv::Mat(lens->camera_matrix).clone();
        D = cv::Mat(lens->distortion, true);
    }
    cv::Mat H;
    cv::eigen2cv(view.H_view_px, H);
    const cv::Mat R = H * K;
    const cv::Size size(view.calibration.image_width, view.calibration.image_height);
    cv::Mat map_x, map_y;
    cv::initUndistortRectifyMap(K, D, R, cv::Mat::eye(3, 3, CV_64F), size, CV_32FC1, map_x, map_y);
    cv::convertMaps(map_x, map_y, map1, map2, CV_16SC2);
}

}  // namespace

CalibratedImages::CalibratedImages(Calibration calib) : calib_(std::move(calib)) {
    try {
        if (calib_.lens) calib_.lens->validate();
        if (calib_.rectify) {
            view_ = rectifiedView(calib_);
            viewMaps(*view_, calib_.lens, map1_, map2_);
        } else if (calib_.lens) {
            undistorter_.emplace(*calib_.lens);
        }
    } catch (const std::invalid_argument& e) {
        throw CalibratedImageError(std::string("the calibration's ") + e.what());
    }
}

cv::Mat CalibratedImages::operator()(const cv::Mat& image) const {
    requireImageFitsCalibration(image, calib_);
    if (view_) {
        // Outside the footprint the nearest border pixel, not black: it reads as background.
        cv::Mat out;
        cv::remap(image, out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        return out;
    }
    if (!undistorter_) return image;
    try {
        return undistorter_->apply(image);
    } catch (const std::invalid_argument& e) {
        throw CalibratedImageError(std::string("the calibration's ") + e.what());
    }
}

cv::Mat CalibratedImages::roiMask(cv::Size size) const {
    const RegionOfInterest& roi = calibration().roi;
    if (roi.isWholeImage()) return {};
    try {
        roi.requireInside(size.width, size.height);
    } catch (const std::invalid_argument& e) {
        throw CalibratedImageError(std::string("the calibration's ") + e.what());
    }
    return roi.mask(size.width, size.height);
}

Eigen::Vector2d CalibratedImages::toView(const Eigen::Vector2d& source_px) const {
    return view_ ? view_->toView(source_px) : source_px;
}

Eigen::Vector2d CalibratedImages::toSource(const Eigen::Vector2d& view_px) const {
    return view_ ? view_->toSource(view_px) : view_px;
}

double CalibratedImages::angleToSourceDeg(const Eigen::Vector2d& view_px, double angle_deg) const {
    return view_ ? view_->angleToSourceDeg(view_px, angle_deg) : angle_deg;
}

RegionOfInterest CalibratedImages::toView(const RegionOfInterest& source_roi) const {
    return view_ ? view_->toView(source_roi) : source_roi;
}

RegionOfInterest CalibratedImages::toSource(const RegionOfInterest& view_roi) const {
    if (!view_ || view_roi.isWholeImage()) return view_roi;
    std::vector<cv::Point2d> polygon;
    for (const cv::Point2d& v : view_roi.polygon()) {
        const Eigen::Vector2d p = view_->toSource({v.x, v.y});
        polygon.emplace_back(p.x(), p.y());
    }
    return RegionOfInterest(std::move(polygon));
}

}  // namespace visguide
