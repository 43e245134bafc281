#include "camera/SceneFile.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "limits/TextInput.h"
#include "scene/PartLibrary.h"

namespace visguide {

namespace scene_json {

using json = nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw SceneFileError(source + ": " + what);
}

void allowKeys(const json& obj, const std::string& source, const std::string& where,
               const std::set<std::string>& known) {
    if (!obj.is_object()) fail(source, where + " must be a JSON object");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        if (known.count(it.key())) continue;
        std::string names;
        for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
        fail(source, "unknown key \"" + it.key() + "\" in " + where + " (known: " + names + ")");
    }
}

double number(const json& obj, const char* key, double fallback, const std::string& source,
              const std::string& where) {
    if (!obj.contains(key)) return fallback;
    const json& v = obj.at(key);
    if (!v.is_number()) fail(source, where + "." + key + " must be a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(source, where + "." + key + " is not a finite number");
    return d;
}

int integer(const json& obj, const char* key, int fallback, int lo, int hi,
            const std::string& source, const std::string& where) {
    const double d = number(obj, key, fallback, source, where);
    if (d != std::floor(d) || d < lo || d > hi)
        fail(source, where + "." + key + " = " + json(d).dump() + " must be a whole number in [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(d);
}

bool boolean(const json& obj, const char* key, bool fallback, const std::string& source,
             const std::string& where) {
    if (!obj.contains(key)) return fallback;
    if (!obj.at(key).is_boolean())
        fail(source, where + "." + key + " must be true or false, got " + obj.at(key).dump());
    return obj.at(key).get<bool>();
}

std::string text(const json& obj, const char* key, const std::string& fallback,
                 const std::string& source, const std::string& where) {
    if (!obj.contains(key)) return fallback;
    if (!obj.at(key).is_string())
        fail(source, where + "." + key + " must be a string, got " + obj.at(key).dump());
    return obj.at(key).get<std::string>();
}

json readJson(const std::string& path) {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw SceneFileError(path + ": no such file or not readable");
    std::string text;
    try {
        text = readTextFileBounded(path, path);
    } catch (const InputLimitError& e) {
        throw SceneFileError(e.what());
    }
    return parseJsonText(text, path);
}

json parseJsonText(const std::string& text, const std::string& source) {
    try {
        // Refused unparsed when nested deeper than any scene (the parser and the json values
        // recurse); the size was bounded when the file was read.
        requireJsonNesting(text, source);
    } catch (const InputLimitError& e) {
        throw SceneFileError(e.what());
    }
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw SceneFileError(source + ": not valid JSON: " + oneLine(e.what()));
    } catch (const json::exception& e) {
        // e.g. out_of_range 406: a number too large for a double (1e999)
        throw SceneFileError(source + ": not a finite number in the JSON: " + oneLine(e.what()));
    }
}

void requireKeys(const json& obj, const std::string& source, const std::string& where,
                 const std::set<std::string>& needed) {
    if (!obj.is_object()) fail(source, where + " must be a JSON object");
    for (const std::string& k : needed)
        if (!obj.contains(k)) fail(source, where + "." + k + " is missing");
}

const std::set<std::string>& cellFileSections() {
    static const std::set<std::string> sections{"robot", "camera", "belt", "gripper", "render"};
    return sections;
}

std::string directoryOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

SceneCamera parseCamera(const json& c, const std::string& source) {
    allowKeys(c, source, "camera",
              {"x", "y", "table_z", "height_mm", "mm_per_px", "yaw", "width", "height"});
    SceneCamera cam;
    cam.x = number(c, "x", cam.x, source, "camera");
    cam.y = number(c, "y", cam.y, source, "camera");
    cam.table_z = number(c, "table_z", cam.table_z, source, "camera");
    cam.height_mm = number(c, "height_mm", cam.height_mm, source, "camera");
    cam.mm_per_px = number(c, "mm_per_px", cam.mm_per_px, source, "camera");
    cam.yaw_deg = number(c, "yaw", cam.yaw_deg, source, "camera");
    cam.width = integer(c, "width", cam.width, 1, 20000, source, "camera");
    cam.height = integer(c, "height", cam.height, 1, 20000, source, "camera");
    if (double(cam.width) * cam.height > limits::kMaxImageMegapixels * 1e6)
        fail(source, "camera image " + std::to_string(cam.width) + "x" +
                         std::to_string(cam.height) + " is over the limit of " +
                         std::to_string(int(limits::kMaxImageMegapixels)) + " megapixels");
    if (!(cam.height_mm > 0)) fail(source, "camera.height_mm must be > 0");
    if (!(cam.mm_per_px > 0)) fail(source, "camera.mm_per_px must be > 0");
    return cam;
}

RenderSettings parseRender(const json& r, const std::string& source, std::string& polarity) {
    allowKeys(r, source, "render",
              {"polarity", "belt_grey", "part_grey", "gain", "gradient", "gradient_deg",
               "gradient_shape", "noise", "blur", "motion_blur", "motion_blur_deg", "highlights",
               "random_highlights", "texture_grey", "texture_scale_px", "texture_seed", "seed"});
    const std::string w = "render";
    polarity = text(r, "polarity", "dark-on-bright", source, w);
    RenderSettings s;
    if (polarity == "dark-on-bright")
        s = RenderSettings::darkOnBright();
    else if (polarity == "bright-on-dark")
        s = RenderSettings::brightOnDark();
    else
        fail(source,
             "render.polarity \"" + polarity + "\" is not one of dark-on-bright, bright-on-dark");
    s.belt_grey = number(r, "belt_grey", s.belt_grey, source, w);
    s.part_grey = number(r, "part_grey", s.part_grey, source, w);
    s.gain = number(r, "gain", s.gain, source, w);
    s.gradient = number(r, "gradient", s.gradient, source, w);
    s.gradient_deg = number(r, "gradient_deg", s.gradient_deg, source, w);
    const std::string shape = text(r, "gradient_shape", "linear", source, w);
    if (shape == "linear")
        s.gradient_shape = RenderSettings::Gradient::Linear;
    else if (shape == "radial")
        s.gradient_shape = RenderSettings::Gradient::Radial;
    else
        fail(source, "render.gradient_shape \"" + shape + "\" is not one of linear, radial");
    s.noise_sigma = number(r, "noise", s.noise_sigma, source, w);
    s.blur_sigma_px = number(r, "blur", s.blur_sigma_px, source, w);
    s.motion_blur_px = number(r, "motion_blur", s.motion_blur_px, source, w);
    s.motion_blur_deg = number(r, "motion_blur_deg", s.motion_blur_deg, source, w);
    s.random_highlights = integer(r, "random_highlights", 0, 0, 1000, source, w);
    s.texture_grey = number(r, "texture_grey", s.texture_grey, source, w);
    s.texture_scale_px = number(r, "texture_scale_px", s.texture_scale_px, source, w);
    s.texture_seed =
        static_cast<std::uint64_t>(integer(r, "texture_seed", 1, 0, 2147483647, source, w));
    s.seed = static_cast<std::uint64_t>(integer(r, "seed", 1, 0, 2147483647, source, w));
    if (r.contains("highlights")) {
        const json& hs = r.at("highlights");
        if (!hs.is_array()) fail(source, "render.highlights must be an array");
        for (size_t i = 0; i < hs.size(); ++i) {
            const std::string hw = "render.highlights[" + std::to_string(i) + "]";
            allowKeys(hs[i], source, hw, {"u", "v", "sigma_px", "amplitude_grey"});
            RenderSettings::Highlight h;
            h.u = number(hs[i], "u", h.u, source, hw);
            h.v = number(hs[i], "v", h.v, source, hw);
            h.sigma_px = number(hs[i], "sigma_px", h.sigma_px, source, hw);
            h.amplitude_grey = number(hs[i], "amplitude_grey", h.amplitude_grey, source, hw);
            s.highlights.push_back(h);
        }
    }
    try {
        s.validate();
    } catch (const std::invalid_argument& e) {
        fail(source, e.what());
    }
    return s;
}

}  // namespace scene_json

namespace {

using json = nlohmann::json;
using namespace scene_json;

ScenePartSpec parsePart(const json& p, size_t i, const std::string& source) {
    const std::string w = "parts[" + std::to_string(i) + "]";
    allowKeys(p, source, w, {"shape", "x", "y", "theta", "base_height", "upside_down", "grey"});
    ScenePartSpec spec;
    if (!p.contains("shape")) fail(source, w + " has no \"shape\"");
    spec.shape = text(p, "shape", "", source, w);
    try {
        samplePart(spec.shape);
    } catch (const std::invalid_argument& e) {
        fail(source, w + ".shape: " + e.what());
    }
    spec.pose.x = number(p, "x", 0, source, w);
    spec.pose.y = number(p, "y", 0, source, w);
    spec.pose.theta_deg = number(p, "theta", 0, source, w);
    spec.base_height_mm = number(p, "base_height", 0, source, w);
    if (spec.base_height_mm < 0) fail(source, w + ".base_height must be >= 0");
    spec.upside_down = boolean(p, "upside_down", false, source, w);
    if (p.contains("grey")) {
        spec.grey = number(p, "grey", 0, source, w);
        if (!(*spec.grey >= 0 && *spec.grey <= 1000))
            fail(source, w + ".grey must be 0 .. 1000 grey levels");
    }
    return spec;
}

}  // namespace

CameraModel SceneCamera::model() const {
    return CameraModel::downLooking(x, y, table_z, height_mm, mm_per_px, yaw_deg, width, height);
}

Scene SceneFile::scene() const {
    Scene scene;
    scene.table_z = camera.table_z;
    for (const ScenePartSpec& p : parts) {
        scene.addPart(samplePart(p.shape), p.pose, p.base_height_mm);
        scene.parts.back().upside_down = p.upside_down;
    }
    return scene;
}

RenderSettings SceneFile::renderSettings(const Scene& scene) const {
    RenderSettings out = render;
    for (size_t i = 0; i < parts.size() && i < scene.parts.size(); ++i)
        if (parts[i].grey) out.part_grey_by_id[scene.parts[i].id] = *parts[i].grey;
    return out;
}

SceneFile SceneFile::fromJson(const json& doc, const std::string& source,
                              const std::string& base_dir) {
    allowKeys(doc, source, "the document", {"cell", "camera", "render", "parts"});
    json camera = json::object(), render = json::object();
    if (doc.contains("cell")) {
        const std::string ref = text(doc, "cell", "", source, "the document");
        const std::string path = !ref.empty() && ref[0] == '/' ? ref : base_dir + "/" + ref;
        const json cell = readJson(path);
        // The cell file's other sections (robot, belt, gripper) are cellfile/CellFile's to read;
        // a scene takes its camera and lighting. "parts" was always allowed there, and ignored.
        std::set<std::string> sections = cellFileSections();
        sections.insert("parts");
        allowKeys(cell, path, "the cell document", sections);
        if (cell.contains("camera")) camera = cell.at("camera");
        if (cell.contains("render")) render = cell.at("render");
        if (!camera.is_object()) fail(path, "camera must be a JSON object");
        if (!render.is_object()) fail(path, "render must be a JSON object");
    }
    // The scene's own keys win over the cell's, key by key.
    if (doc.contains("camera")) {
        if (!doc.at("camera").is_object()) fail(source, "camera must be a JSON object");
        camera.update(doc.at("camera"));
    }
    if (doc.contains("render")) {
        if (!doc.at("render").is_object()) fail(source, "render must be a JSON object");
        render.update(doc.at("render"));
    }
    SceneFile f;
    f.camera = parseCamera(camera, source);
    f.render = parseRender(render, source, f.polarity);
    if (doc.contains("parts")) {
        const json& parts = doc.at("parts");
        if (!parts.is_array()) fail(source, "parts must be an array");
        for (size_t i = 0; i < parts.size(); ++i) f.parts.push_back(parsePart(parts[i], i, source));
    }
    return f;
}

SceneFile SceneFile::load(const std::string& path) {
    return fromJson(readJson(path), path, directoryOf(path));
}

json SceneFile::toJson() const {
    json doc;
    doc["camera"] = {{"x", camera.x},
                     {"y", camera.y},
                     {"table_z", camera.table_z},
                     {"height_mm", camera.height_mm},
                     {"mm_per_px", camera.mm_per_px},
                     {"yaw", camera.yaw_deg},
                     {"width", camera.width},
                     {"height", camera.height}};
    const RenderSettings& s = render;
    json r = {{"polarity", polarity},
              {"belt_grey", s.belt_grey},
              {"part_grey", s.part_grey},
              {"gain", s.gain},
              {"gradient", s.gradient},
              {"gradient_deg", s.gradient_deg},
              {"gradient_shape",
               s.gradient_shape == RenderSettings::Gradient::Radial ? "radial" : "linear"},
              {"noise", s.noise_sigma},
              {"blur", s.blur_sigma_px},
              {"motion_blur", s.motion_blur_px},
              {"motion_blur_deg", s.motion_blur_deg},
              {"random_highlights", s.random_highlights},
              {"texture_grey", s.texture_grey},
              {"texture_scale_px", s.texture_scale_px},
              {"texture_seed", s.texture_seed},
              {"seed", s.seed}};
    r["highlights"] = json::array();
    for (const auto& h : s.highlights)
        r["highlights"].push_back({{"u", h.u},
                                   {"v", h.v},
                                   {"sigma_px", h.sigma_px},
                                   {"amplitude_grey", h.amplitude_grey}});
    doc["render"] = r;
    doc["parts"] = json::array();
    for (const ScenePartSpec& p : parts) {
        json part = {{"shape", p.shape},
                     {"x", p.pose.x},
                     {"y", p.pose.y},
                     {"theta", p.pose.theta_deg},
                     {"base_height", p.base_height_mm},
                     {"upside_down", p.upside_down}};
        if (p.grey) part["grey"] = *p.grey;
        doc["parts"].push_back(part);
    }
    return doc;
}

void SceneFile::save(const std::string& path) const {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw SceneFileError(path + ": cannot write " + tmp);
        out << toJson().dump(2) << "\n";
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw SceneFileError(path + ": writing " + tmp + " failed");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw SceneFileError(path + ": cannot rename " + tmp + " over it");
    }
}

}  // namespace visguide
