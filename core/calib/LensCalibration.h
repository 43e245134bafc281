#pragma once
// LensCalibration: a LensModel from photographs of a flat chessboard (Zhang's method, OpenCV
// calib3d): cv::findChessboardCorners, cv::cornerSubPix, cv::calibrateCamera.
//
// The board is named by its inner corners, COLS x ROWS as OpenCV's pattern size (the 9 x 6 of
// OpenCV's left01.jpg ... left14.jpg has 10 x 7 squares). The corner refinement window is a
// quarter of the image's smallest corner spacing each side (2 to 11 px): a fixed 11 x 11 window,
// OpenCV's C++ sample's, reaches across small squares and doubles the RMS on that series
// (0.41 px), the Python sample's 5 x 5 gives 0.196 px, the quarter 0.184 px; chosen by the
// held-out reprojection of alternate images of that series (LensCalibrationTest).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "camera/LensModel.h"

namespace visguide {

struct ChessboardSpec {
    cv::Size inner_corners;  // COLS x ROWS
    double square_mm = 0;

    // "COLSxROWS" (e.g. "9x6"), each 2 to 100; std::invalid_argument otherwise.
    static cv::Size parseCorners(const std::string& text);
    // The corners' positions on the board (mm, z = 0), row by row as OpenCV orders them.
    std::vector<cv::Point3f> boardPoints() const;
};

struct LensCalibrationView {
    std::string name;
    bool found = false;                // the board was found and used
    std::vector<cv::Point2f> corners;  // refined, in OpenCV's order
    double rms_px = 0;                 // this view's reprojection RMS (when found)
};

struct LensCalibrationResult {
    LensModel lens;                          // rms_px: over all corners of the views used
    std::vector<LensCalibrationView> views;  // in the order given
    int used() const;
};

class LensCalibration {
  public:
    // Below this many views with the board found there is no calibration.
    static constexpr int kMinViews = 3;

    // The board's inner corners in an 8-bit grey image, refined to sub-pixel; empty when the
    // board is not found (wholly) in it.
    static std::vector<cv::Point2f> findCorners(const cv::Mat& grey, cv::Size inner_corners);

    // Finds the board in each image (8-bit grey, all of one size) and calibrates from those it
    // is found in. std::invalid_argument when the spec is bad, the images differ in size or are
    // empty, or fewer than kMinViews show the board (the message names those that do not).
    static LensCalibrationResult calibrate(const std::vector<cv::Mat>& images,
                                           const std::vector<std::string>& names,
                                           const ChessboardSpec& board);

    // Reprojection RMS (px) of corners found in a view the lens was not calibrated on: the
    // board's pose by cv::solvePnP with the lens fixed, then the corners projected through it.
    static double heldOutRms(const LensModel& lens, const ChessboardSpec& board,
                             const std::vector<cv::Point2f>& corners);
};

}  // namespace visguide
