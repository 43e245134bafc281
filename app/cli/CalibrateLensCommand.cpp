// `visguide calibrate-lens (--images A.jpg,B.jpg,... | --folder DIR) --board COLSxROWS
// --square MM --out LENS.yml`: the lens (camera matrix and distortion, OpenCV calib3d) from
// photographs of a flat chessboard, written as OpenCV FileStorage YAML for `calibrate --lens`.
// Prints the RMS reprojection error in pixels, each image used with its own RMS, and each image
// the board is not found in. Bad input exits 2 and writes nothing: an image that does not
// decode, images of different sizes, fewer than 3 images showing the board.
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "calib/LensCalibration.h"
#include "camera/ImageListSource.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"

namespace visguide::cli {
namespace {

std::vector<std::string> imagePaths(const CommandLine& args) {
    if (args.has("--images") == args.has("--folder"))
        throw UsageError("give the chessboard images by --images A,B,... or by --folder DIR");
    if (args.has("--folder")) {
        try {
            return ImageListSource::imageFilesIn(args.value("--folder"));
        } catch (const std::exception& e) {
            throw UsageError(std::string("option --folder: ") + e.what());
        }
    }
    std::vector<std::string> paths;
    const std::string list = args.value("--images");
    size_t start = 0;
    while (true) {
        const size_t comma = list.find(',', start);
        const std::string path =
            list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (path.empty()) throw UsageError("option --images: an empty file name in '" + list + "'");
        paths.push_back(path);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return paths;
}

int runCalibrateLens(const CommandLine& args) {
    args.allowOnly({"--images", "--folder", "--board", "--square", "--out"});
    // Every option is checked before an image is read.
    const std::vector<std::string> paths = imagePaths(args);
    ChessboardSpec board;
    try {
        board.inner_corners = ChessboardSpec::parseCorners(args.value("--board"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option --board: ") + e.what());
    }
    board.square_mm = args.number("--square", 1e-3, 1e4);
    const std::string out_path = args.value("--out");

    std::vector<cv::Mat> images;
    for (const std::string& p : paths) images.push_back(readGreyImage(p));
    LensCalibrationResult result;
    try {
        result = LensCalibration::calibrate(images, paths, board);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    result.lens.save(out_path);  // atomic: a temporary file renamed over out_path

    const LensModel& lens = result.lens;
    char line[512];
    std::snprintf(line, sizeof line, "rms_px %.4f (%d of %zu images, board %dx%d, square %g mm)",
                  lens.rms_px, result.used(), result.views.size(), board.inner_corners.width,
                  board.inner_corners.height, board.square_mm);
    std::cout << line << "\n";
    for (const LensCalibrationView& v : result.views) {
        if (v.found)
            std::snprintf(line, sizeof line, "used %s rms_px %.4f", v.name.c_str(), v.rms_px);
        else
            std::snprintf(line, sizeof line, "rejected %s: the %dx%d board is not found",
                          v.name.c_str(), board.inner_corners.width, board.inner_corners.height);
        std::cout << line << "\n";
    }
    const cv::Matx33d& K = lens.camera_matrix;
    std::snprintf(line, sizeof line, "camera_matrix fx %.3f fy %.3f cx %.3f cy %.3f (%dx%d)",
                  K(0, 0), K(1, 1), K(0, 2), K(1, 2), lens.image_width, lens.image_height);
    std::cout << line << "\n";
    std::cout << "distortion";
    for (const double d : lens.distortion) {
        std::snprintf(line, sizeof line, " %.6f", d);
        std::cout << line;
    }
    std::cout << (lens.distortion.size() == 5 ? " (k1 k2 p1 p2 k3)\n" : " (OpenCV order)\n");
    std::cout << "wrote " << out_path << "\n";
    return 0;
}

const RegisterCommand reg{
    {"calibrate-lens",
     "calibrate-lens (--images A.jpg,B.jpg,... | --folder DIR) --board COLSxROWS --square MM "
     "--out LENS.yml   the lens from chessboard photographs (COLSxROWS inner corners)",
     {},
     runCalibrateLens}};

}  // namespace
}  // namespace visguide::cli
