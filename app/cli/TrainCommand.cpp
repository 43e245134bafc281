// `visguide train --db DB --name NAME --image IMG --calib CAL.yml`: trains the recognition
// model of a part class from an image holding one part and stores it in the model database
// (the class's grips, if any, are kept). It looks inside the calibration's region of interest
// (`--roi` here is the rectangle that picks the part, as in the Studio's "Train from box").
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "cli/CliSupport.h"
#include "cli/CommandLine.h"
#include "vision/ShapeModel.h"

namespace visguide::cli {
namespace {

Eigen::Vector2d toEigen(const cv::Point2d& p) { return {p.x, p.y}; }
cv::Point2d toCv(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

// The whole pixels around the rectangle's corners as the calibrated image has them.
cv::Rect rectangleInView(const cv::Rect& r, const CalibratedImages& calibrated) {
    if (!calibrated.rectifies()) return r;
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const cv::Point& c :
         {r.tl(), cv::Point(r.x + r.width - 1, r.y),
          cv::Point(r.x + r.width - 1, r.y + r.height - 1), cv::Point(r.x, r.y + r.height - 1)}) {
        const Eigen::Vector2d p = calibrated.toView(Eigen::Vector2d(c.x, c.y));
        x0 = std::min(x0, p.x());
        y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x());
        y1 = std::max(y1, p.y());
    }
    const int left = static_cast<int>(std::floor(x0)), top = static_cast<int>(std::floor(y0));
    return {left, top, static_cast<int>(std::ceil(x1)) - left + 1,
            static_cast<int>(std::ceil(y1)) - top + 1};
}

int runTrain(const CommandLine& args) {
    args.allowOnly({"--db", "--name", "--image", "--calib", "--at", "--roi"});
    const std::string name = className(args.value("--name"));
    TrainingSelection selection;
    if (args.has("--at") && args.has("--roi"))
        throw UsageError("options --at and --roi choose the part two ways: give one");
    if (args.has("--at")) {
        const std::vector<double> uv = args.numbers("--at", 2);
        selection.has_at = true;
        selection.at = {uv[0], uv[1]};
    }
    if (args.has("--roi")) {
        const std::vector<double> r = args.numbers("--roi", 4);
        for (const double v : r)
            if (v != std::floor(v) || std::abs(v) > 1e6)
                throw UsageError("option --roi: X,Y,W,H must be whole numbers of pixels, got " +
                                 args.value("--roi"));
        if (r[2] < 1 || r[3] < 1)
            throw UsageError("option --roi: the rectangle is empty (" + args.value("--roi") + ")");
        selection.has_rect = true;
        selection.rect = cv::Rect(static_cast<int>(r[0]), static_cast<int>(r[1]),
                                  static_cast<int>(r[2]), static_cast<int>(r[3]));
    }
    const cv::Mat raw = readGreyImage(args.value("--image"));
    const CalibratedImages calibrated(readCalibration(args.value("--calib")));
    const Calibration& calib = calibrated.calibration();  // the calibrated image's
    const cv::Mat image = calibrated(raw);  // size checked, lens undone, rectified when asked
    // --at and --roi are the source image's pixels (the identity unless rectified; a rectangle
    // becomes the one around its corners in the view).
    selection.at = toCv(calibrated.toView(toEigen(selection.at)));
    if (selection.has_rect) selection.rect = rectangleInView(selection.rect, calibrated);
    // The calibration's region of interest is the belt or table: the belt model is fitted
    // inside it and a part reaching out of it is never taken (a light table's dark frame).
    selection.roi = regionOfInterestMask(calib.roi, image);
    ShapeModel model;
    try {
        model = ShapeModel::train(name, image, Segmenter(), selection);
    } catch (const std::exception& e) {
        throw UsageError("cannot train '" + name + "' from " + args.value("--image") + ": " +
                         e.what());
    }
    ModelDatabase db = openDatabase(args.value("--db"), OpenMode::CreateIfMissing);
    PartClassRecord record;
    if (auto existing = db.loadClass(name)) record = *existing;
    record.name = name;
    record.model_json = model.toJson();
    db.saveClass(record);

    const double mm = calib.mmPerPixel();
    const Eigen::Vector2d view_uv = toEigen(model.trainedOrigin());
    const Eigen::Vector2d p_vis_C = calib.pixelToVis(view_uv);
    const Eigen::Vector2d uv = calibrated.toSource(view_uv);
    std::cout << std::fixed << std::setprecision(3) << "trained '" << name << "': area "
              << model.area() * mm * mm << " mm^2, radius " << model.radius() * mm
              << " mm, symmetry "
              << (model.isRound() ? std::string("round") : std::to_string(model.symmetryOrder()))
              << ", model frame at C = (" << uv.x() << ", " << uv.y() << ") px = (" << p_vis_C.x()
              << ", " << p_vis_C.y() << ") mm in vis, MIA " << model.trainedAngleDeg() << " deg; "
              << record.grips.size() << " grip(s) kept\n";
    return 0;
}

const RegisterCommand reg{
    {"train",
     "train --db DB --name NAME --image IMG --calib CAL.yml [--at U,V | --roi X,Y,W,H]",
     {},
     runTrain}};

}  // namespace
}  // namespace visguide::cli
