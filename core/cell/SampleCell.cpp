#include "cell/SampleCell.h"

#include <cmath>
#include <stdexcept>

#include "calib/CalibrationFit.h"
#include "camera/SceneRenderer.h"
#include "cellfile/SampleCellDescription.h"
#include "grasp/GraspFrames.h"
#include "picking/GripTeacher.h"
#include "robot/ScaraKinematics.h"
#include "scene/PartLibrary.h"
#include "scene/Scene.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"

namespace visguide {

namespace {
using meccano::kPitch;

// One grip as the operator places it on the part: tool point at (x, y) of the part frame,
// fingers closing along direction beta (deg, part frame), tool point `z` above the table.
struct GripPlacement {
    double x, y, beta_deg;
};

std::vector<GripPlacement> placementsFor(const std::string& name) {
    // Across a strip on a hole, so the fingers land on belt on both sides of it.
    if (name == "LIG") return {{-kPitch, 0, 90}, {kPitch, 0, 90}};
    if (name == "COIN") return {{2 * kPitch, 0, 90}, {0, 2 * kPitch, 0}};
    if (name == "TE") return {{-kPitch, 0, 90}, {0, -2 * kPitch, 0}};
    if (name == "LA") return {{3.5 * kPitch, 7.0, 90}, {0.7 * kPitch, kPitch, 0}};
    throw std::invalid_argument("no grips known for class '" + name +
                                "' (the sample cell teaches COIN, TE, LIG, LA)");
}

// A tool frame pointing down whose y axis (the closing direction) heads at beta in the plane:
// x = y turned +90 deg seen from above.
Location downTool(double x, double y, double z, double beta_deg) {
    return Location::trans(x, y, z) * Location::rz(beta_deg + 90) * Location::rx(180);
}
}  // namespace

const TaughtClass& SampleCell::taught(const std::string& name) const {
    for (const auto& c : classes)
        if (c.name == name) return c;
    throw std::invalid_argument("class '" + name + "' is not taught in this cell");
}

Calibration SampleCell::shiftedCalibration(const Calibration& calib, double error_mm) {
    Calibration c = calib;
    Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
    T(0, 2) = error_mm / std::sqrt(2.0);
    T(1, 2) = error_mm / std::sqrt(2.0);
    c.H_base_px = T * calib.H_base_px;
    return c;
}

SampleCell SampleCell::fromClasses(const std::vector<ClassSpec>& specs,
                                   const std::string& provenance) {
    return fromClasses(sampleCellDescription(), specs, provenance);
}

SampleCell SampleCell::fromClasses(const CellDescription& description,
                                   const std::vector<ClassSpec>& specs,
                                   const std::string& provenance) {
    if (specs.empty()) throw std::invalid_argument("no part classes to run with");
    SampleCell cell = build(description, {});
    const SceneRenderer renderer(cell.camera, cell.render);
    const Location X_base_vis = cell.calib.X_base_vis();
    for (const ClassSpec& spec : specs) {
        if (spec.grips.empty())
            throw std::invalid_argument("class '" + spec.name + "' has no grips taught");
        for (std::size_t g = 0; g < spec.grips.size(); ++g)
            if (spec.grips[g].fingers.size() != 2)
                throw std::invalid_argument("class '" + spec.name + "' grip " +
                                            std::to_string(g + 1) + " has " +
                                            std::to_string(spec.grips[g].fingers.size()) +
                                            " fingers; the cell's gripper has " +
                                            std::to_string(cell.description.gripper.fingers));
        TaughtClass tc;
        tc.name = spec.name;
        tc.shape = samplePart(spec.name);
        tc.model = spec.model;
        tc.grips = spec.grips;
        Scene scene;
        scene.table_z = cell.table_z;
        const Eigen::Vector2d c = tc.shape->centroid();
        const PlanarPose pose{cell.description.camera.x - c.x(),
                              cell.description.camera.y + 10 - c.y(), 20};
        scene.addPart(tc.shape, pose);
        ObjectFinder finder;
        finder.addModel(tc.model);
        const FindResult found = finder.find(renderer.render(scene));
        if (found.instances.size() != 1)
            throw std::runtime_error("class '" + spec.name + "': its model finds " +
                                     std::to_string(found.instances.size()) +
                                     " instances of the part alone, expected 1");
        const Instance& inst = found.instances.front();
        const Eigen::Vector2d uv(inst.u, inst.v);
        const Eigen::Vector2d p_vis_C = cell.calib.pixelToVis(uv);
        const double theta = cell.calib.pixelAngleToVisDeg(uv, inst.angle_deg);
        const Location X_base_part = Location::trans(pose.x, pose.y, cell.table_z, pose.theta_deg);
        for (const Grip& g : tc.grips)
            tc.X_part_tool.push_back(
                X_base_part.inverse() *
                graspToolInBase(X_base_vis, instanceObjectFrame(g.gs, p_vis_C, theta), g.gs));
        cell.classes.push_back(std::move(tc));
    }
    cell.provenance = provenance;
    return cell;
}

SampleCell SampleCell::build(const std::vector<std::string>& class_names) {
    return build(sampleCellDescription(), class_names);
}

SampleCell SampleCell::build(const CellDescription& description,
                             const std::vector<std::string>& class_names) {
    SampleCell cell;
    cell.description = description;
    cell.table_z = description.tableZ();
    cell.camera = description.cameraModel();
    cell.robot = description.robot();
    cell.X_flange_tool = description.X_flange_tool;
    cell.render = description.render;
    cell.calib_plane_z = cell.table_z + meccano::kThickness;

    // Camera-robot calibration: a target of the parts' thickness stepped over a 7 x 5 grid of
    // the view, its centre seen in the image (here: projected through the camera).
    std::vector<CalibrationPair> pairs;
    // The grid spans 270 x 200 mm about the point under the camera (of its 320 x 256 mm view).
    const Eigen::Vector2d centre(description.camera.x, description.camera.y);
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 5; ++j) {
            const Eigen::Vector3d p(centre.x() - 135 + 45.0 * i, centre.y() - 100 + 50.0 * j,
                                    cell.calib_plane_z);
            pairs.push_back({cell.camera.project(p), p.head<2>()});
        }
    cell.calib = CalibrationFit::fit(pairs, CalibrationModel::Similarity, cell.calib_plane_z,
                                     cell.camera.width, cell.camera.height, "conveyor");

    const SceneRenderer renderer(cell.camera, cell.render);
    for (const std::string& name : class_names) {
        TaughtClass tc;
        tc.name = name;
        tc.shape = samplePart(name);
        // The operator lays the part alone under the camera, near the view centre, turned.
        Scene scene;
        scene.table_z = cell.table_z;
        const Eigen::Vector2d c = tc.shape->centroid();
        const PlanarPose pose{cell.description.camera.x - c.x(),
                              cell.description.camera.y + 10 - c.y(), 20};
        scene.addPart(tc.shape, pose);
        const cv::Mat image = renderer.render(scene);
        tc.model = ShapeModel::train(name, image);
        const Location X_base_part = Location::trans(pose.x, pose.y, cell.table_z, pose.theta_deg);
        for (const GripPlacement& g : placementsFor(name)) {
            // Tool point at mid-thickness of the part: the fingers hold its edges.
            const Location X_part_tool = downTool(g.x, g.y, meccano::kThickness / 2, g.beta_deg);
            const Location pt_rob = X_base_part * X_part_tool;  // HERE pt.rob
            if (!isReachable(cell.robot, pt_rob, ArmConfig::Lefty, cell.X_flange_tool))
                throw std::runtime_error("teaching pose of " + name + " is not reachable");
            // The cell's gripper as the operator starts with it (sample cell: 18 mm opening over
            // 12.7 mm strips, 2.65 mm of air each side; 4 x 8 mm fingers; a 1 mm (4 px) safety
            // margin of physical air beside a finger: the clearance it is compared with is
            // already a lower bound).
            const GripperDescription& hand = description.gripper;
            Grip gripper;
            gripper.opening_mm = hand.opening_mm;
            gripper.fingers.assign(static_cast<std::size_t>(hand.fingers),
                                   FingerShape{hand.finger_width_mm, hand.finger_height_mm});
            gripper.safety_margin_mm = hand.safety_margin_mm;
            gripper.note = "taught by the sample cell";
            // Steps 8-13 as an operator's teach-grasp runs them, on the same image.
            const TaughtGrip taught =
                teachGrip(image, cv::Mat(), cell.calib, tc.model, pt_rob, gripper);
            if (!taught.clearance.clear)
                throw std::runtime_error(
                    "sample grip of " + name +
                    " is not clear on its teaching image: " + taught.clearance.reason);
            tc.grips.push_back(taught.grip);
            tc.X_part_tool.push_back(X_part_tool);
        }
        cell.classes.push_back(std::move(tc));
    }
    cell.provenance =
        "classes trained from rendered single-part images; grips taught from pt.rob as "
        "teach-grasp teaches them (no model database)";
    return cell;
}

}  // namespace visguide
