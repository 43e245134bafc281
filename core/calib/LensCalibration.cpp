#include "calib/LensCalibration.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace visguide {
namespace {

// The smallest distance between neighbouring corners along the board's rows and columns.
double smallestSpacing(const std::vector<cv::Point2f>& c, cv::Size n) {
    double d = 1e30;
    for (int r = 0; r < n.height; ++r)
        for (int k = 0; k < n.width; ++k) {
            const int i = r * n.width + k;
            if (k + 1 < n.width) d = std::min(d, double(cv::norm(c[i] - c[i + 1])));
            if (r + 1 < n.height) d = std::min(d, double(cv::norm(c[i] - c[i + n.width])));
        }
    return d;
}

void validateSpec(const ChessboardSpec& board) {
    const cv::Size n = board.inner_corners;
    if (n.width < 2 || n.height < 2 || n.width > 100 || n.height > 100)
        throw std::invalid_argument("the board needs 2 to 100 inner corners each way, got " +
                                    std::to_string(n.width) + "x" + std::to_string(n.height));
    if (!std::isfinite(board.square_mm) || !(board.square_mm > 0))
        throw std::invalid_argument("the board's square size must be a positive number of mm");
}

std::string boardName(cv::Size n) {
    return std::to_string(n.width) + "x" + std::to_string(n.height);
}

}  // namespace

cv::Size ChessboardSpec::parseCorners(const std::string& text) {
    const size_t x = text.find_first_of("xX");
    auto whole = [&](const std::string& s) {
        if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string::npos)
            throw std::invalid_argument("board '" + text +
                                        "' is not COLSxROWS (inner corners, e.g. 9x6)");
        return std::stoi(s);
    };
    if (x == std::string::npos)
        throw std::invalid_argument("board '" + text +
                                    "' is not COLSxROWS (inner corners, e.g. 9x6)");
    const cv::Size n(whole(text.substr(0, x)), whole(text.substr(x + 1)));
    if (n.width < 2 || n.height < 2 || n.width > 100 || n.height > 100)
        throw std::invalid_argument("board '" + text +
                                    "': 2 to 100 inner corners each way (COLSxROWS)");
    return n;
}

std::vector<cv::Point3f> ChessboardSpec::boardPoints() const {
    std::vector<cv::Point3f> p;
    p.reserve(size_t(inner_corners.area()));
    for (int r = 0; r < inner_corners.height; ++r)
        for (int c = 0; c < inner_corners.width; ++c)
            p.emplace_back(float(c * square_mm), float(r * square_mm), 0.0f);
    return p;
}

int LensCalibrationResult::used() const {
    return int(std::count_if(views.begin(), views.end(),
                             [](const LensCalibrationView& v) { return v.found; }));
}

std::vector<cv::Point2f> LensCalibration::findCorners(const cv::Mat& grey, cv::Size n) {
    if (grey.empty() || grey.type() != CV_8UC1)
        throw std::invalid_argument("chessboard search needs an 8-bit grey image");
    std::vector<cv::Point2f> corners;
    const bool found = cv::findChessboardCorners(
        grey, n, corners,
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
    if (!found || corners.size() != size_t(n.area())) return {};
    const int half = std::clamp(int(std::lround(0.25 * smallestSpacing(corners, n))), 2, 11);
    cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
    return corners;
}

LensCalibrationResult LensCalibration::calibrate(const std::vector<cv::Mat>& images,
                                                 const std::vector<std::string>& names,
                                                 const ChessboardSpec& board) {
    validateSpec(board);
    if (images.size() != names.size())
        throw std::invalid_argument("lens calibration: one name per image");
    if (images.empty()) throw std::invalid_argument("lens calibration: no images");
    const cv::Size size = images.front().size();
    for (size_t i = 0; i < images.size(); ++i) {
        if (images[i].empty()) throw std::invalid_argument(names[i] + " is empty");
        if (images[i].size() != size)
            throw std::invalid_argument(names[i] + " is " + std::to_string(images[i].cols) + "x" +
                                        std::to_string(images[i].rows) + " but " + names[0] +
                                        " is " + std::to_string(size.width) + "x" +
                                        std::to_string(size.height) +
                                        ": one lens calibration is for one image size");
    }

    LensCalibrationResult result;
    std::vector<std::vector<cv::Point2f>> image_points;
    std::vector<std::vector<cv::Point3f>> board_points;
    const std::vector<cv::Point3f> on_board = board.boardPoints();
    std::string missing;
    for (size_t i = 0; i < images.size(); ++i) {
        LensCalibrationView v;
        v.name = names[i];
        v.corners = findCorners(images[i], board.inner_corners);
        v.found = !v.corners.empty();
        if (v.found) {
            image_points.push_back(v.corners);
            board_points.push_back(on_board);
        } else {
            missing += (missing.empty() ? "" : ", ") + names[i];
        }
        result.views.push_back(std::move(v));
    }
    if (int(image_points.size()) < kMinViews)
        throw std::invalid_argument(
            "the " + boardName(board.inner_corners) + " board is found in " +
            std::to_string(image_points.size()) + " of " + std::to_string(images.size()) +
            " images, at least " + std::to_string(kMinViews) + " are needed" +
            (missing.empty() ? std::string() : " (not found in " + missing + ")") +
            (image_points.empty() ? "; COLSxROWS counts the inner corners, where four squares "
                                    "meet (a board of 10x7 squares is 9x6)"
                                  : ""));

    cv::Mat K, D;
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat sd_intrinsics, sd_extrinsics, per_view;
    double rms = 0;
    try {
        rms = cv::calibrateCamera(board_points, image_points, size, K, D, rvecs, tvecs,
                                  sd_intrinsics, sd_extrinsics, per_view);
    } catch (const cv::Exception& e) {
        throw std::invalid_argument("calibrateCamera failed: " + e.err);
    }
    result.lens.image_width = size.width;
    result.lens.image_height = size.height;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) result.lens.camera_matrix(r, c) = K.at<double>(r, c);
    result.lens.distortion.assign(D.begin<double>(), D.end<double>());
    result.lens.rms_px = rms;
    try {
        result.lens.validate();
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("the calibration gave no usable lens: ") +
                                    e.what());
    }
    int k = 0;
    for (LensCalibrationView& v : result.views)
        if (v.found) v.rms_px = per_view.at<double>(k++);
    return result;
}

double LensCalibration::heldOutRms(const LensModel& lens, const ChessboardSpec& board,
                                   const std::vector<cv::Point2f>& corners) {
    const std::vector<cv::Point3f> on_board = board.boardPoints();
    if (corners.size() != on_board.size())
        throw std::invalid_argument("held-out view: " + std::to_string(corners.size()) +
                                    " corners for a board of " + std::to_string(on_board.size()));
    const cv::Mat K(lens.camera_matrix);
    const cv::Mat D(lens.distortion, true);
    cv::Mat rvec, tvec;
    cv::solvePnP(on_board, corners, K, D, rvec, tvec);
    std::vector<cv::Point2f> projected;
    cv::projectPoints(on_board, rvec, tvec, K, D, projected);
    double sum = 0;
    for (size_t i = 0; i < corners.size(); ++i) {
        const cv::Point2f d = projected[i] - corners[i];
        sum += double(d.x) * d.x + double(d.y) * d.y;
    }
    return std::sqrt(sum / double(corners.size()));
}

}  // namespace visguide
