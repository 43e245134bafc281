// `visguide calibrate`: camera-robot calibration (the paper's to.cam[cam]) from a CSV of point
// pairs, written as OpenCV FileStorage YAML. Bad input exits 2 and writes nothing.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "calib/Calibration.h"
#include "calib/CalibrationFit.h"
#include "calib/CalibrationPairsCsv.h"
#include "camera/RegionOfInterest.h"
#include "cli/CommandLine.h"

namespace visguide::cli {
namespace {

int runCalibrate(const CommandLine& args) {
    args.allowOnly({"--pairs", "--out", "--model", "--table-z", "--camera", "--image-size", "--roi",
                    "--roi-polygon"});
    // Every argument is checked before the pairs are read, so no bad flag costs a fit.
    const std::string pairs_path = args.value("--pairs");
    const std::string out_path = args.value("--out");
    CalibrationModel model = CalibrationModel::Similarity;
    try {
        model = calibrationModelFromString(args.valueOr("--model", "similarity"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option --model: ") + e.what());
    }
    const double table_z = args.numberOr("--table-z", 0.0, -1e5, 1e5);
    const std::string camera = args.valueOr("--camera", "cam1");
    if (camera.empty()) throw UsageError("option --camera is empty");
    int width = 1280, height = 1024;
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
        const std::vector<CalibrationPair> pairs = CalibrationPairsCsv::read(pairs_path);
        cal = CalibrationFit::fit(pairs, model, table_z, width, height, camera);
        roi.requireInside(width, height);
        cal.roi = roi;
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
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
    if (!cal.roi.isWholeImage())
        std::cout << "roi_polygon " << cal.roi.toString() << " (" << cal.roi.polygon().size()
                  << " vertices)\n";
    std::cout << "wrote " << out_path << "\n";
    return 0;
}

const RegisterCommand reg{
    {"calibrate",
     "calibrate --pairs PAIRS.csv --out CAL.yml [--model similarity|affine|homography] "
     "[--table-z MM] [--camera NAME] [--image-size W,H] [--roi X,Y,W,H | --roi-polygon U1,V1,...]  "
     " fit to.cam from u,v,x,y pairs",
     {},
     runCalibrate}};

}  // namespace
}  // namespace visguide::cli
