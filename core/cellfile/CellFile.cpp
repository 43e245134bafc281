#include "cellfile/CellFile.h"

#include <cmath>

#include "robot/ScaraKinematics.h"

namespace visguide {
namespace {

using json = nlohmann::json;
using namespace scene_json;

const json& section(const json& doc, const char* name, const std::string& source) {
    const json& s = doc.at(name);
    if (!s.is_object()) fail(source, std::string(name) + " must be a JSON object");
    return s;
}

// Every key required, each a finite number.
double required(const json& obj, const char* key, const std::string& source,
                const std::string& where) {
    return number(obj, key, 0.0, source, where);
}

void requirePositive(double v, const std::string& source, const std::string& field) {
    if (!(v > 0)) fail(source, field + " must be > 0, got " + json(v).dump());
}

Location location(const json& obj, const char* key, const std::string& source,
                  const std::string& where) {
    const std::string w = where + "." + key;
    if (!obj.at(key).is_object()) fail(source, w + " must be a JSON object");
    const json& l = obj.at(key);
    const std::set<std::string> keys{"x", "y", "z", "yaw", "pitch", "roll"};
    allowKeys(l, source, w, keys);
    requireKeys(l, source, w, keys);
    return Location::trans(required(l, "x", source, w), required(l, "y", source, w),
                           required(l, "z", source, w), required(l, "yaw", source, w),
                           required(l, "pitch", source, w), required(l, "roll", source, w));
}

void parseRobot(const json& r, const std::string& source, CellDescription& cell) {
    const std::set<std::string> keys{"model", "tool", "safe"};
    allowKeys(r, source, "robot", keys);
    requireKeys(r, source, "robot", keys);
    cell.robot_model = text(r, "model", "", source, "robot");
    try {
        (void)scaraModel(cell.robot_model);
    } catch (const std::exception& e) {
        fail(source, "robot.model: " + std::string(e.what()));
    }
    cell.X_flange_tool = location(r, "tool", source, "robot");
    cell.X_base_safe = location(r, "safe", source, "robot");
    if (!isReachable(cell.robot(), cell.X_base_safe, ArmConfig::Lefty, cell.X_flange_tool))
        fail(source, "robot.safe " + cell.X_base_safe.toString(2) + " is out of the " +
                         cell.robot_model + "'s reach with robot.tool " +
                         cell.X_flange_tool.toString(2));
}

void parseBelt(const json& b, const std::string& source, BeltDescription& belt) {
    const std::set<std::string> keys{"speed_mm_s",    "direction_x", "direction_y",
                                     "counts_per_mm", "width_mm",    "lateral_centre_mm",
                                     "entry_along_mm"};
    allowKeys(b, source, "belt", keys);
    requireKeys(b, source, "belt", keys);
    belt.speed_mm_s = required(b, "speed_mm_s", source, "belt");
    if (!(belt.speed_mm_s > 0 && belt.speed_mm_s <= 2000))
        fail(source, "belt.speed_mm_s must be in (0, 2000], got " + json(belt.speed_mm_s).dump());
    const Eigen::Vector2d d(required(b, "direction_x", source, "belt"),
                            required(b, "direction_y", source, "belt"));
    if (!(d.norm() > 1e-9)) fail(source, "belt.direction_x, belt.direction_y must not both be 0");
    belt.direction_base = d.normalized();
    belt.counts_per_mm = required(b, "counts_per_mm", source, "belt");
    requirePositive(belt.counts_per_mm, source, "belt.counts_per_mm");
    belt.width_mm = required(b, "width_mm", source, "belt");
    requirePositive(belt.width_mm, source, "belt.width_mm");
    belt.lateral_centre_mm = required(b, "lateral_centre_mm", source, "belt");
    belt.entry_along_mm = required(b, "entry_along_mm", source, "belt");
}

void parseGripper(const json& g, const std::string& source, GripperDescription& gripper) {
    const std::set<std::string> keys{"fingers",          "max_stroke_mm", "finger_width_mm",
                                     "finger_height_mm", "opening_mm",    "safety_margin_mm"};
    allowKeys(g, source, "gripper", keys);
    requireKeys(g, source, "gripper", keys);
    // The clear-grip test and ParallelGripper know a parallel two-finger gripper only.
    gripper.fingers = integer(g, "fingers", 0, 2, 2, source, "gripper");
    gripper.max_stroke_mm = required(g, "max_stroke_mm", source, "gripper");
    requirePositive(gripper.max_stroke_mm, source, "gripper.max_stroke_mm");
    gripper.finger_width_mm = required(g, "finger_width_mm", source, "gripper");
    requirePositive(gripper.finger_width_mm, source, "gripper.finger_width_mm");
    gripper.finger_height_mm = required(g, "finger_height_mm", source, "gripper");
    requirePositive(gripper.finger_height_mm, source, "gripper.finger_height_mm");
    gripper.opening_mm = required(g, "opening_mm", source, "gripper");
    if (!(gripper.opening_mm > 0 && gripper.opening_mm <= gripper.max_stroke_mm))
        fail(source, "gripper.opening_mm must be in (0, gripper.max_stroke_mm = " +
                         json(gripper.max_stroke_mm).dump() + "], got " +
                         json(gripper.opening_mm).dump());
    gripper.safety_margin_mm = required(g, "safety_margin_mm", source, "gripper");
    if (!(gripper.safety_margin_mm >= 0))
        fail(source,
             "gripper.safety_margin_mm must be >= 0, got " + json(gripper.safety_margin_mm).dump());
}

}  // namespace

CellDescription CellFile::fromJson(const json& doc, const std::string& source) {
    try {
        allowKeys(doc, source, "the cell document", cellFileSections());
        requireKeys(doc, source, "the cell document", cellFileSections());
        CellDescription cell;
        cell.source = source;
        parseRobot(section(doc, "robot", source), source, cell);
        const json& camera = section(doc, "camera", source);
        requireKeys(camera, source, "camera",
                    {"x", "y", "table_z", "height_mm", "mm_per_px", "yaw", "width", "height"});
        cell.camera = parseCamera(camera, source);
        parseBelt(section(doc, "belt", source), source, cell.belt);
        parseGripper(section(doc, "gripper", source), source, cell.gripper);
        cell.render = parseRender(section(doc, "render", source), source, cell.polarity);
        return cell;
    } catch (const SceneFileError& e) {
        throw CellFileError(e.what());
    }
}

CellDescription CellFile::fromText(const std::string& text, const std::string& source) {
    json doc;
    try {
        doc = parseJsonText(text, source);
    } catch (const SceneFileError& e) {
        throw CellFileError(e.what());
    }
    return fromJson(doc, source);
}

CellDescription CellFile::load(const std::string& path) {
    json doc;
    try {
        doc = readJson(path);
    } catch (const SceneFileError& e) {
        throw CellFileError(e.what());
    }
    return fromJson(doc, path);
}

}  // namespace visguide
