// `visguide teach-grasp --db DB --name NAME --image IMG --calib CAL.yml
//      --here X,Y,Z,YAW,PITCH,ROLL --opening MM --finger-width MM --finger-height MM`
// appends one grip to a trained class: the paper's Fig. 4 procedure with pt.rob = --here (the
// V+ location where the tool held the part seen in IMG), the blob located in IMG as vis.loc
// (C, null orientation), and the fingerprint model FGP_m of section 5, which must pass the
// clear-grip test on IMG (the operator placed the gripper where its fingers touch only belt).
#include <iomanip>
#include <iostream>

#include "cli/CliSupport.h"
#include "cli/CommandLine.h"
#include "grasp/GraspTeaching.h"
#include "picking/GripTeacher.h"
#include "robot/ScaraKinematics.h"
#include "vision/ShapeModel.h"

namespace visguide::cli {
namespace {

void printTrace(const GraspTeaching& t) {
    std::cout << "  pt.rob   = " << t.pt_rob.toString() << "\n"
              << "  pt.vis   = " << t.pt_vis.toString() << "   (to.cam : pt.vis = pt.rob)\n"
              << "  vis.loc  = " << t.vis_loc.toString() << "   (blob C, null orientation)\n"
              << "  grip.par = " << t.grip_par.toString() << "\n"
              << "  rot_rz   = " << t.rot_rz.toString()
              << "   (to.cam : vis.loc : grip.par : rot_rz = pt.rob)\n";
}

int runTeachGrasp(const CommandLine& args) {
    args.allowOnly({"--db", "--name", "--image", "--calib", "--here", "--opening", "--finger-width",
                    "--finger-height", "--safety-margin", "--robot", "--note", "--viewing",
                    "--force", "--tool", "--roi", "--roi-polygon"});
    const std::string name = className(args.value("--name"));
    const std::vector<double> here = args.numbers("--here", 6);
    const Location pt_rob = Location::trans(here[0], here[1], here[2], here[3], here[4], here[5]);
    Grip grip;
    grip.opening_mm = args.number("--opening", 0.0, 500.0);
    const double finger_width = args.number("--finger-width", 1e-3, 200.0);
    const double finger_height = args.number("--finger-height", 1e-3, 200.0);
    grip.fingers = {{finger_width, finger_height}, {finger_width, finger_height}};
    grip.safety_margin_mm = args.numberOr("--safety-margin", 0.0, 0.0, 100.0);
    grip.note = args.valueOr("--note", "");
    const std::string viewing = args.valueOr("--viewing", "outside-is-not-clear");
    if (viewing == "outside-is-clear")
        grip.viewing = FingerViewing::OutsideIsClear;
    else if (viewing != "outside-is-not-clear")
        throw UsageError("--viewing must be outside-is-not-clear or outside-is-clear");
    grip.pt_rob = pt_rob;

    const ScaraModel* robot = nullptr;
    try {
        robot = &scaraModel(robotOption(args));
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
    const Location X_flange_tool = toolOption(args);
    if (!isReachable(*robot, pt_rob, ArmConfig::Righty, X_flange_tool) &&
        !isReachable(*robot, pt_rob, ArmConfig::Lefty, X_flange_tool)) {
        std::string why;
        try {
            inverseKinematics(*robot, pt_rob, ArmConfig::Righty, X_flange_tool);
        } catch (const std::exception& e) {
            why = e.what();
        }
        throw UsageError("--here is not a location the " + robot->name + " reaches: " + why);
    }

    const cv::Mat raw = readGreyImage(args.value("--image"));
    const Calibration source_calib = readCalibration(args.value("--calib"));
    const CalibratedImages calibrated(source_calib);
    const Calibration& calib = calibrated.calibration();  // the calibrated image's
    const cv::Mat image = calibrated(raw);  // size checked, lens undone, rectified when asked
    ModelDatabase db = openDatabase(args.value("--db"), OpenMode::MustExist);
    const auto record = db.loadClass(name);
    if (!record)
        throw UsageError("class '" + name + "' is not in " + args.value("--db") +
                         ": run visguide train first");
    ShapeModel model;
    try {
        model = ShapeModel::fromJson(record->model_json);
    } catch (const std::exception& e) {
        throw UsageError("class '" + name + "' has no usable recognition model: " + e.what());
    }

    model.rename(name);  // the class's name rules (a model may carry an older one)
    const cv::Mat roi_mask = regionOfInterestMask(
        calibrated.toView(regionOfInterestOption(args, source_calib), "the region of interest"),
        image);
    TaughtGrip taught;
    try {
        taught = teachGrip(image, roi_mask, calib, model, pt_rob, grip);
    } catch (const TeachError& e) {
        throw UsageError(std::string(e.what()) + " in " + args.value("--image"));
    }
    grip = taught.grip;
    const GraspTeaching& teaching = taught.teaching;
    const GripClearance& clearance = taught.clearance;
    std::cout << std::fixed << std::setprecision(3);
    for (size_t f = 0; f < clearance.fingers.size(); ++f) {
        const FingerClearance& fc = clearance.fingers[f];
        std::cout << "  finger " << f + 1 << ": background " << fc.background_fraction
                  << ", clearance " << fc.clearance_mm << " mm"
                  << (fc.visible ? "" : ", not visible") << "\n";
    }
    if (!clearance.clear && !args.has("--force"))
        throw UsageError("the grip is not clear in " + args.value("--image") + ": " +
                         clearance.reason + " (place the fingers over belt only, or --force)");

    const int number = db.appendGrip(name, grip);
    printTrace(teaching);
    std::cout << "taught grip " << number << " of '" << name << "': Gs_m = {x_off " << grip.gs.x_off
              << ", y_off " << grip.gs.y_off << ", rz_off " << grip.gs.rz_off << ", z_off "
              << grip.gs.z_off << "}, grip.trans = TRANS(0, 0, " << grip.gs.z_off
              << ", 0, 180, 0), clear " << (clearance.clear ? "yes" : "no (forced)") << "\n";
    return 0;
}

const RegisterCommand reg{
    {"teach-grasp",
     "teach-grasp --db DB --name NAME --image IMG --calib CAL.yml --here X,Y,Z,YAW,PITCH,ROLL "
     "--opening MM --finger-width MM --finger-height MM [--safety-margin MM] [--tool "
     "X,Y,Z,YAW,PITCH,ROLL] "
     "[--roi X,Y,W,H | --roi-polygon U1,V1,...] [--force]",
     {"--force"},
     runTeachGrasp}};

}  // namespace
}  // namespace visguide::cli
