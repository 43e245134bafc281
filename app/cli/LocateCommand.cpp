// `visguide locate --db DB --calib CAL.yml --image IMG [--json]`: installs the classes of the
// model database (paper, section 5, step 2), locates every instance in IMG, runs the clear-grip
// test over each class's grips and prints the collision-free grasp CF of each instance.
//
// Many images in one process: `--images A,B,...`, `--folder DIR` (its images sorted by name),
// `--video FILE` or `--camera N` (OpenCV VideoCapture), at most `--frames N` of them. The classes
// are installed once; each image is then reported as it is done: with --json one JSON document
// per line (the fields below, compact, plus "frame"), else the text block of one image. An image
// that cannot be had (a file that does not decode, a size the calibration is not for) is reported
// in its place, as {"image", "frame", "error"} and one line on stderr, and the run goes on; the
// exit status is then 2.
//
// Only the region of interest is looked at: the calibration's (calibrate --roi), or --roi /
// --roi-polygon for this run; a finger over the outside is out of view.
//
// JSON (a public contract: fields are added, never renamed or dropped):
// {"image", "width", "height", "instances": [{"model", "score", "u", "v", "angle", "x", "y",
//  "rz", "grips": [{"grip", "clear", "location": {"x","y","z","yaw","pitch","roll"},
//  "fingers": [{"background", "clearance_mm", "visible"}], ...}], "grip", "pick", ...}], ...}
// u, v, angle: the instance's object frame (model frame: C and MIA) in pixels, angle from +u
// towards +v; x, y, rz: the same frame in the robot base; scale its size relative to the trained
// part (the grips' offsets are scaled by it). `grip` is the first grip (1-based) that is clear
// and reachable, or null; `pick` its tool location, or null.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "camera/ImageListSource.h"
#include "camera/VideoCaptureSource.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"
#include "cli/LocateReport.h"
#include "picking/PickPlanner.h"

namespace visguide::cli {
namespace {

// The image source a run reads: one --image, or one of the many-image options.
struct LocateInput {
    std::string single;                   // --image
    std::unique_ptr<ImageSource> source;  // --images, --folder, --video, --camera
    long max_frames = -1;                 // --frames; -1: every image the source has
};

LocateInput openInput(const CommandLine& args) {
    const std::vector<std::string> kinds{"--image", "--images", "--folder", "--video", "--camera"};
    std::string given;
    for (const std::string& k : kinds) {
        if (!args.has(k)) continue;
        if (!given.empty())
            throw UsageError("options " + given + " and " + k + " both name the images: give one");
        given = k;
    }
    if (given.empty())
        throw UsageError(
            "missing the images: give --image, --images, --folder, --video or "
            "--camera");
    LocateInput in;
    if (args.has("--frames")) {
        const double n = args.number("--frames", 1, 1e9);
        if (n != std::floor(n)) throw UsageError("option --frames must be a whole number");
        in.max_frames = static_cast<long>(n);
    }
    try {
        if (given == "--image") {
            in.single = args.value("--image");
        } else if (given == "--images") {
            std::vector<std::string> paths;
            std::stringstream list(args.value("--images"));
            for (std::string p; std::getline(list, p, ',');)
                if (!p.empty()) paths.push_back(p);
            if (paths.empty()) throw UsageError("option --images lists no file");
            in.source = std::make_unique<ImageListSource>(paths);
        } else {
            in.source = openImageSource(given.substr(2), args.value(given), given);
        }
    } catch (const UsageError&) {
        throw;
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
    return in;
}

void printPlanText(const PickPlan& plan, const std::string& label) {
    std::cout << label << ": " << plan.instances.size() << " instance(s) in " << std::fixed
              << std::setprecision(1) << plan.total_ms << " ms\n";
    std::cout << std::left << std::setw(10) << "model" << std::right << std::setw(7) << "score"
              << std::setw(10) << "u" << std::setw(10) << "v" << std::setw(9) << "angle"
              << std::setw(10) << "x mm" << std::setw(10) << "y mm" << std::setw(9) << "rz"
              << "  grip / pick\n";
    for (const InstancePlan& ip : plan.instances) {
        const LocationTuple t = ip.X_base_obj.decompose();
        std::cout << std::left << std::setw(10) << ip.instance.model << std::right
                  << std::setprecision(3) << std::setw(7) << ip.instance.score
                  << std::setprecision(2) << std::setw(10) << ip.instance.u << std::setw(10)
                  << ip.instance.v << std::setw(9) << ip.instance.angle_deg << std::setw(10) << t.x
                  << std::setw(10) << t.y << std::setw(9) << ip.X_base_obj.headingDeg() << "  ";
        if (ip.chosen >= 0) {
            const GripPlan& g = ip.grips[static_cast<size_t>(ip.chosen)];
            std::cout << "grip " << g.number << " at " << g.X_base_tool.toString(2) << "\n";
        } else {
            std::cout << "none: " << ip.why_none << "\n";
        }
    }
}

// The many-image run: every image reported in turn, failures in their place.
int locateMany(const CommandLine& args, ImageSource& source, long max_frames,
               const CalibratedImages& calibrated, const RegionOfInterest& roi,
               const PickPlanner& planner) {
    const bool json = args.has("--json");
    int failed = 0;
    cv::Mat roi_mask;  // made again only when the image size changes
    // A failure in its place: one line on stderr, and the error as the frame's document.
    auto reportFailure = [&](const std::string& label, long frame, const std::string& what) {
        ++failed;
        std::cerr << "visguide locate: "
                  << (what.find(label) == std::string::npos ? label + ": " : "") << what << "\n";
        if (json)
            std::cout << nlohmann::json{{"image", label}, {"frame", frame}, {"error", what}}.dump()
                      << std::endl;
    };
    for (long frame = 0; source.hasNext() && (max_frames < 0 || frame < max_frames); ++frame) {
        cv::Mat raw, image;
        std::string label;
        try {
            raw = source.grab();
            label = source.lastLabel();
            image = calibrated(raw);  // size checked, lens undone, rectified when asked
            if (roi_mask.empty() || roi_mask.size() != image.size())
                roi_mask = regionOfInterestMask(roi, image);
        } catch (const std::exception& e) {
            if (label.empty()) label = source.lastLabel();
            reportFailure(label, frame, e.what());
            if (dynamic_cast<const VideoSourceError*>(&e)) break;  // the stream ended
            continue;
        }
        PickPlan plan;
        try {
            plan = planner.plan(image, roi_mask);
        } catch (const std::invalid_argument& e) {
            // This image cannot be located (too small, or the region leaves too little of it to
            // fit the belt in): reported in its place, as a file that does not decode is.
            reportFailure(label, frame, e.what());
            continue;
        }
        warnWhenBeltClipped(plan, label);
        toSourcePixels(plan, calibrated);
        if (json) {
            nlohmann::json doc = planJson(plan, label, raw);
            doc["frame"] = frame;
            std::cout << doc.dump() << std::endl;
        } else {
            printPlanText(plan, label);
            std::cout.flush();
        }
    }
    return failed > 0 ? 2 : 0;
}

int runLocate(const CommandLine& args) {
    args.allowOnly({"--db", "--calib", "--image", "--json", "--robot", "--tool", "--images",
                    "--folder", "--video", "--camera", "--frames", "--roi", "--roi-polygon"});
    LocateInput input = openInput(args);
    cv::Mat raw, image;
    if (!input.source) raw = readGreyImage(input.single);
    const Calibration source_calib = readCalibration(args.value("--calib"));
    const CalibratedImages calibrated(source_calib);  // the remap tables made once
    // The region is given in the source image's pixels; the planner works in the calibrated one.
    const RegionOfInterest roi =
        calibrated.toView(regionOfInterestOption(args, source_calib), "the region of interest");
    cv::Mat roi_mask;
    if (!input.source) {
        image = calibrated(raw);
        roi_mask = regionOfInterestMask(roi, image);
    }
    const std::unique_ptr<PickPlanner> planner =
        makePlanner(plannerOptions(args), calibrated.calibration());
    if (input.source)
        return locateMany(args, *input.source, input.max_frames, calibrated, roi, *planner);

    PickPlan plan;
    try {
        plan = planner->plan(image, roi_mask);
    } catch (const std::invalid_argument& e) {  // a region too small to fit the belt in
        throw UsageError(e.what());
    }
    warnWhenBeltClipped(plan, input.single);
    toSourcePixels(plan, calibrated);
    if (args.has("--json"))
        std::cout << planJson(plan, input.single, raw).dump(2) << "\n";
    else
        printPlanText(plan, input.single);
    return 0;
}

const RegisterCommand reg{
    {"locate",
     "locate --db DB --calib CAL.yml --image IMG | --images A,B,... | --folder DIR | --video FILE "
     "| --camera N [--frames N] [--json] [--tool X,Y,Z,YAW,PITCH,ROLL]",
     {"--json"},
     runLocate}};

}  // namespace
}  // namespace visguide::cli
