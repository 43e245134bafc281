// `visguide calibrate`: camera-robot calibration (the paper's to.cam[cam]) from a CSV of point
// pairs, written as OpenCV FileStorage YAML. Bad input exits 2 and writes nothing.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "calib/Calibration.h"
#include "calib/CalibrationFit.h"
#include "calib/CalibrationPairsCsv.h"
#include "calib/RectifiedView.h"
#include "camera/RegionOfInterest.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"

namespace visguide::cli {
namespace {

int runCalibrate(const CommandLine& args) {
    args.allowOnly({"--pairs", "--out", "--model", "--table-z", "--camera", "--image-size", "--roi",
                    "--roi-polygon", "--lens", "--rectify"});
    // Every argument is checked before the pairs are read, so no bad flag costs a fit.
    const std::string pairs_path = args.value("--pairs");
    const std::string out_path = args.value("--out");
    requireDistinctFiles(out_path, "--out", pairs_path, "--pairs");
    if (args.has("--lens")) requireDistinctFiles(out_path, "--out", args.value("--lens"), "--lens");
    CalibrationModel model = CalibrationModel::Similarity;
    try {
        model = calibrationModelFromString(args.valueOr("--model", "similarity"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option --model: ") + e.what());
    }
    const double table_z = args.numberOr("--table-z", 0.0, -1e5, 1e5);
    const std::string camera = args.valueOr("--camera", "cam1");
    if (camera.empty()) throw UsageError("option --camera is empty");
    int width = 0, height = 0;  // unknown: pairs alone know no image size
    if (args.has("--image-size")) {
        const std::vector<double> wh = args.numbers("--image-size", 2);
        for (const double v : wh)
            if (v != static_cast<int>(v) || v < 1 || v > 100000)
                throw UsageError(
                    "option --image-size: width and height must be positive whole "
                    "numbers of pixels, got " +
                    args.value("--image-size"));
        width = static_cast<int>(wh[0]);
        height = static_cast<int>(wh[1]);
    }
    // A lens knows its image size; pixel pairs measured in its distorted images are undistorted
    // before the fit, so H_base_px maps undistorted pixels.
    std::optional<LensModel> lens;
    if (args.has("--lens")) {
        lens = readLens(args.value("--lens"));
        if (args.has("--image-size") &&
            (width != lens->image_width || height != lens->image_height))
            throw UsageError("option --image-size " + args.value("--image-size") +
                             " disagrees with the lens " + args.value("--lens") + ", made for " +
                             std::to_string(lens->image_width) + "x" +
                             std::to_string(lens->image_height) + " images");
        width = lens->image_width;
        height = lens->image_height;
    }
    RegionOfInterest roi;
    if (args.has("--roi") && args.has("--roi-polygon"))
        throw UsageError(
            "options --roi and --roi-polygon give the region of interest two ways: "
            "give one");
    try {
        if (args.has("--roi")) roi = RegionOfInterest::parseRectangle(args.value("--roi"));
        if (args.has("--roi-polygon"))
            roi = RegionOfInterest::parsePolygon(args.value("--roi-polygon"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option ") + (args.has("--roi") ? "--roi" : "--roi-polygon") +
                         ": " + e.what());
    }

    Calibration cal;
    try {
        std::vector<CalibrationPair> pairs = CalibrationPairsCsv::read(pairs_path);
        if (lens) {
            // The distortion polynomial holds only over the image it was fitted on; beyond it
            // (pairs measured with another camera or resolution) it diverges.
            for (size_t i = 0; i < pairs.size(); ++i) {
                const Eigen::Vector2d& uv = pairs[i].uv;
                if (uv.x() < -0.5 || uv.y() < -0.5 || uv.x() > lens->image_width - 0.5 ||
                    uv.y() > lens->image_height - 0.5) {
                    char where[160];
                    std::snprintf(
                        where, sizeof where,
                        "pair %zu: pixel (%.2f, %.2f) is outside the %dx%d image of the lens ",
                        i + 1, uv.x(), uv.y(), lens->image_width, lens->image_height);
                    throw UsageError(where + args.value("--lens"));
                }
            }
            for (CalibrationPair& p : pairs) p.uv = lens->undistortPoint(p.uv);
        }
        cal = CalibrationFit::fit(pairs, model, table_z, width, height, camera);
        cal.lens = lens;
        if (cal.imageSizeKnown()) roi.requireInside(width, height);
        cal.roi = roi;
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    std::optional<RectifiedView> view;
    if (args.has("--rectify")) {
        if (!cal.imageSizeKnown())
            throw UsageError(
                "option --rectify needs the image size: give --image-size W,H (or --lens)");
        cal.rectify = true;
        try {
            view = rectifiedView(cal);  // refused here, not when the file is first used
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("option --rectify: ") + e.what());
        }
    }
    cal.save(out_path);  // atomic: a temporary file renamed over out_path

    const double worst = cal.residuals_mm.empty()
                             ? 0.0
                             : *std::max_element(cal.residuals_mm.begin(), cal.residuals_mm.end());
    char line[256];
    std::snprintf(line, sizeof line, "rms_mm %.4f (%zu pairs, %s, %s)", cal.rms_mm,
                  cal.residuals_mm.size(), calibrationModelName(model),
                  cal.reflected() ? "reflected" : "not reflected");
    std::cout << line << "\n";
    std::snprintf(line, sizeof line, "max_mm %.4f\nmm_per_px %.6f", worst, cal.mmPerPixel());
    std::cout << line << "\n";
    std::cout << "X_base_vis " << cal.X_base_vis().toString(4) << "\n";
    if (cal.lens) {
        std::snprintf(line, sizeof line,
                      "lens %dx%d, fx %.2f fy %.2f cx %.2f cy %.2f, %zu coefficients, k1 %.5f "
                      "(pairs undistorted before the fit)",
                      cal.lens->image_width, cal.lens->image_height, cal.lens->camera_matrix(0, 0),
                      cal.lens->camera_matrix(1, 1), cal.lens->camera_matrix(0, 2),
                      cal.lens->camera_matrix(1, 2), cal.lens->distortion.size(),
                      cal.lens->distortion[0]);
        std::cout << line << "\n";
    }
    if (view) {
        std::snprintf(line, sizeof line,
                      "rectified view %dx%d px at %.6f mm/px (images are rectified onto the table "
                      "plane before use)",
                      view->calibration.image_width, view->calibration.image_height,
                      view->calibration.mmPerPixel());
        std::cout << line << "\n";
    }
    if (!cal.roi.isWholeImage())
        std::cout << "roi_polygon " << cal.roi.toString() << " (" << cal.roi.polygon().size()
                  << " vertices)\n";
    std::cout << "wrote " << out_path << "\n";
    return 0;
}

const RegisterCommand reg{
    {"calibrate",
     "calibrate --pairs PAIRS.csv --out CAL.yml [--model similarity|affine|homography] "
     "[--table-z MM] [--camera NAME] [--image-size W,H] [--roi X,Y,W,H | --roi-polygon U1,V1,...] "
     "[--lens LENS.yml] [--rectify]   fit to.cam from u,v,x,y pairs",
     {"--rectify"},
     runCalibrate}};

}  // namespace
}  // namespace visguide::cli
