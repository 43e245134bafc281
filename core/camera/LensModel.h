#pragma once
// LensModel: a real camera's intrinsics as OpenCV's calib3d models them (issue 10): the camera
// matrix K = [fx s cx; 0 fy cy; 0 0 1], the distortion coefficients in OpenCV's order
// (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1, s2, s3, s4[, tx, ty]]]]: 4, 5, 8, 12 or 14 of them) and
// the image size they were calibrated at.
//
// Undistorting keeps K: an undistorted pixel is where an ideal pinhole camera with the same K
// would have imaged the ray, so pixel scale and principal point stay as they were and a pixel
// measured in a distorted image (a calibration pair, a corner) and the same point found in the
// undistorted image agree. Pixels as in CameraModel: the centre of the top-left pixel is (0, 0).
//
// The YAML uses the keys of OpenCV's own calibration sample (camera_matrix,
// distortion_coefficients, image_width, image_height), so that sample's output loads too.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace visguide {

class LensModel {
  public:
    cv::Matx33d camera_matrix = cv::Matx33d::eye();
    std::vector<double> distortion;  // OpenCV order; empty is refused by validate()
    int image_width = 0, image_height = 0;
    double rms_px = 0;  // reprojection RMS of the calibration that made it (0 when not known)

    // std::invalid_argument naming the problem: fx, fy not positive, a bottom row not 0 0 1,
    // a coefficient count OpenCV has no model for, non-finite numbers, no image size.
    void validate() const;
    cv::Size imageSize() const { return {image_width, image_height}; }

    // Raw (distorted) pixels to undistorted pixels of the same K, and back. undistortPoints
    // iterates to 1e-9 px of reprojection; distortPoints is OpenCV's forward model, exact.
    std::vector<cv::Point2d> undistortPoints(const std::vector<cv::Point2d>& raw_px) const;
    Eigen::Vector2d undistortPoint(const Eigen::Vector2d& raw_px) const;
    std::vector<cv::Point2d> distortPoints(const std::vector<cv::Point2d>& undistorted_px) const;

    // OpenCV FileStorage: write() puts the keys into an open map (the calibration file nests
    // them under `lens`), read() takes them back from one; `source` names the file in errors
    // (std::runtime_error, one line).
    void write(cv::FileStorage& fs) const;
    static LensModel read(const cv::FileNode& map, const std::string& source);
    // A file of its own, written atomically (a temporary renamed over `path`).
    void save(const std::string& path) const;
    static LensModel load(const std::string& path);
    std::string toYaml() const;
    static LensModel fromYaml(const std::string& yaml, const std::string& source);

    bool operator==(const LensModel& o) const;
};

}  // namespace visguide
