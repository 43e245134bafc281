#pragma once
// SceneFile: a scene, its camera and its lighting as a readable JSON file, so that a cell's
// images can be rendered from the command line (visguide render) and committed as text.
//
//   {
//     "cell": "cell.json",            optional: camera and render taken from this file (a path
//                                     relative to this one); keys given here override its keys
//     "camera": {                     CameraModel::downLooking(x, y, table_z, height_mm,
//       "x": 450, "y": 0,               mm_per_px, yaw, width, height): the table point under
//       "table_z": 0,                   the camera (base mm), the table plane's z,
//       "height_mm": 800,               the camera's height above the table,
//       "mm_per_px": 0.25,              pixel size on the table,
//       "yaw": 0,                       turn of +u about base z (deg),
//       "width": 1280, "height": 1024   image size (px)
//     },
//     "render": {                     RenderSettings (every key optional)
//       "polarity": "dark-on-bright", "dark-on-bright" or "bright-on-dark" (the preset greys)
//       "belt_grey", "part_grey",       override the preset's reflectances
//       "gain": 1, "gradient": 0, "gradient_deg": 0, "gradient_shape": "linear" | "radial",
//       "noise": 0,                     additive noise sigma (grey levels)
//       "blur": 0,                      Gaussian defocus sigma (px)
//       "motion_blur": 0, "motion_blur_deg": 0,
//       "highlights": [{"u", "v", "sigma_px", "amplitude_grey"}], "random_highlights": 0,
//       "texture_grey": 0, "texture_scale_px": 6, "texture_seed": 1,
//       "seed": 1
//     },
//     "parts": [                      in order; a part's index is its place here (0-based)
//       {"shape": "COIN", "x": 450, "y": 0, "theta": 30,   PartLibrary name, pose of the part's
//        "base_height": 0, "upside_down": false}           own frame in base (mm, deg)
//        "grey": 215                                       optional: this part's reflectance
//                                                          (another colour), else part_grey
//     ]
//   }
//
// Unknown keys are errors (a typo must not silently render the default), as are numbers that
// are not finite and shapes PartLibrary does not know. Every error is a SceneFileError whose
// message names the file and the key.
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "camera/CameraModel.h"
#include "camera/RenderSettings.h"
#include "scene/Scene.h"

namespace visguide {

struct SceneFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The downLooking parameters, kept as given so that a saved file reads like the loaded one.
struct SceneCamera {
    double x = 450, y = 0, table_z = 0, height_mm = 800, mm_per_px = 0.25, yaw_deg = 0;
    int width = 1280, height = 1024;

    CameraModel model() const;
};

struct ScenePartSpec {
    std::string shape;
    PlanarPose pose;
    double base_height_mm = 0;
    bool upside_down = false;
    // The part's own reflectance in grey levels under unit light (a part of another colour);
    // none: the render's part_grey.
    std::optional<double> grey;
};

// The JSON field rules every description file shares (scenes here, the cell file in
// cellfile/CellFile): each error is a SceneFileError "SOURCE: WHERE.KEY ...", one line.
namespace scene_json {
[[noreturn]] void fail(const std::string& source, const std::string& what);
// Unknown keys are errors (a typo must not silently take the default), named with the known.
void allowKeys(const nlohmann::json& obj, const std::string& source, const std::string& where,
               const std::set<std::string>& known);
// Each of `needed` must be there ("WHERE.KEY is missing").
void requireKeys(const nlohmann::json& obj, const std::string& source, const std::string& where,
                 const std::set<std::string>& needed);
// A finite number; `fallback` when the key is absent.
double number(const nlohmann::json& obj, const char* key, double fallback,
              const std::string& source, const std::string& where);
int integer(const nlohmann::json& obj, const char* key, int fallback, int lo, int hi,
            const std::string& source, const std::string& where);
bool boolean(const nlohmann::json& obj, const char* key, bool fallback, const std::string& source,
             const std::string& where);
std::string text(const nlohmann::json& obj, const char* key, const std::string& fallback,
                 const std::string& source, const std::string& where);
// A JSON file read through limits/TextInput (bounded size, bounded nesting) and parsed.
nlohmann::json readJson(const std::string& path);
// The same for a text already in memory; `source` names it.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);
std::string directoryOf(const std::string& path);
// The "camera" and "render" sections as a scene or a cell file holds them (keys optional,
// defaults as documented above).
SceneCamera parseCamera(const nlohmann::json& camera, const std::string& source);
RenderSettings parseRender(const nlohmann::json& render, const std::string& source,
                           std::string& polarity);
// The top-level sections of a cell file (samples/cell/cell.json, read by cellfile/CellFile).
const std::set<std::string>& cellFileSections();
}  // namespace scene_json

class SceneFile {
  public:
    SceneCamera camera;
    std::string polarity = "dark-on-bright";
    RenderSettings render;
    std::vector<ScenePartSpec> parts;

    // The scene on the table: table_z from the camera, parts from PartLibrary, ids 1, 2, ...
    Scene scene() const;
    // `render` with each part's own grey, by the ids of `scene` (made by scene()).
    RenderSettings renderSettings(const Scene& scene) const;

    // `source` names the document in messages; `base_dir` resolves a relative "cell".
    static SceneFile fromJson(const nlohmann::json& doc, const std::string& source,
                              const std::string& base_dir);
    static SceneFile load(const std::string& path);
    // Everything explicit (no "cell" reference), so the file stands alone.
    nlohmann::json toJson() const;
    // Writes a temporary file beside `path` and renames it over `path`.
    void save(const std::string& path) const;
};

}  // namespace visguide
