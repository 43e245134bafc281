// `visguide render --scene SCENE.json --out IMG.png [--seed N] [--truth TRUTH.json]`: renders a
// scene file (camera/SceneFile.h) through the simulated camera. --truth writes what the renderer
// knows of each part (SceneRenderer::renderWithTruth), the ground truth vision is tested against.
// Both files are written to a temporary name and renamed, so a failure leaves no half file.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "camera/SceneFile.h"
#include "camera/SceneRenderer.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"

namespace visguide::cli {
namespace {

std::string extensionOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return path.substr(dot);
}

void renameOver(const std::string& tmp, const std::string& path) {
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw UsageError("cannot write " + path + " (rename of " + tmp + " failed)");
    }
}

nlohmann::json truthJson(const SceneFile& file, const Scene& scene, const RenderResult& result) {
    nlohmann::json parts = nlohmann::json::array();
    for (size_t i = 0; i < result.parts.size(); ++i) {
        const PartTruth& t = result.parts[i];
        // The face's centre of mass in the base frame: what a located instance's x, y estimate.
        const Eigen::Vector2d C_base = scene.parts[i].pointInBase(scene.parts[i].shape->centroid());
        parts.push_back({{"index", i},
                         {"shape", file.parts[i].shape},
                         {"u", rounded(t.uv_C.x(), 6)},
                         {"v", rounded(t.uv_C.y(), 6)},
                         {"mia_deg", rounded(t.mia_deg, 6)},
                         {"u_origin", rounded(t.uv_origin.x(), 6)},
                         {"v_origin", rounded(t.uv_origin.y(), 6)},
                         {"x_axis_deg", rounded(t.x_axis_deg, 6)},
                         {"area_px", rounded(t.area_px, 4)},
                         {"top_z", rounded(t.top_z, 6)},
                         {"x_C", rounded(C_base.x(), 6)},
                         {"y_C", rounded(C_base.y(), 6)},
                         {"x", file.parts[i].pose.x},
                         {"y", file.parts[i].pose.y},
                         {"theta", file.parts[i].pose.theta_deg},
                         {"upside_down", t.upside_down},
                         {"in_view", t.in_view}});
    }
    return {{"width", result.image.cols}, {"height", result.image.rows}, {"parts", parts}};
}

int runRender(const CommandLine& args) {
    args.allowOnly({"--scene", "--out", "--seed", "--truth"});
    const std::string scene_path = args.value("--scene");
    const std::string out = args.value("--out");
    const std::string ext = extensionOf(out);
    if (ext != ".png" && ext != ".PNG" && ext != ".pgm" && ext != ".tif" && ext != ".tiff")
        throw UsageError("--out " + out + ": write a lossless image (.png, .pgm or .tif)");
    const std::string truth_path = args.valueOr("--truth", "");
    if (args.has("--truth") && truth_path.empty()) throw UsageError("option --truth is empty");
    // Nothing is written when an output would land on an input or on the other output.
    requireNotDirectory(out, "--out");
    requireDistinctFiles(out, "--out", scene_path, "--scene");
    if (!truth_path.empty()) {
        requireNotDirectory(truth_path, "--truth");
        requireDistinctFiles(truth_path, "--truth", scene_path, "--scene");
        requireDistinctFiles(truth_path, "--truth", out, "--out");
    }
    SceneFile file;
    try {
        file = SceneFile::load(scene_path);
    } catch (const SceneFileError& e) {
        throw UsageError(e.what());
    }
    if (args.has("--seed")) {
        const double seed = args.number("--seed", 0, 2147483647.0);
        if (seed != static_cast<double>(static_cast<long>(seed)))
            throw UsageError("option --seed must be a whole number, got " + args.value("--seed"));
        file.render.seed = static_cast<std::uint64_t>(seed);
    }

    RenderResult result;
    const Scene scene = file.scene();
    try {
        const SceneRenderer renderer(file.camera.model(), file.renderSettings(scene));
        result = renderer.renderWithTruth(scene);
    } catch (const std::exception& e) {
        throw UsageError(scene_path + ": cannot render: " + e.what());
    }

    const std::string tmp = out + ".tmp" + ext;
    bool written = false;
    try {
        written = cv::imwrite(tmp, result.image);
    } catch (const cv::Exception&) {
        written = false;
    }
    if (!written) {
        std::remove(tmp.c_str());
        throw UsageError("cannot write image " + out);
    }
    if (!truth_path.empty()) {
        const std::string ttmp = truth_path + ".tmp";
        std::ofstream t(ttmp, std::ios::binary | std::ios::trunc);
        t << truthJson(file, scene, result).dump(2) << "\n";
        t.close();
        if (!t) {
            std::remove(ttmp.c_str());
            std::remove(tmp.c_str());
            throw UsageError("cannot write truth " + truth_path);
        }
        try {
            renameOver(ttmp, truth_path);
        } catch (const UsageError&) {
            std::remove(tmp.c_str());  // no temporary image left behind either
            throw;
        }
    }
    renameOver(tmp, out);
    size_t in_view = 0;
    for (const PartTruth& p : result.parts) in_view += p.in_view ? 1 : 0;
    std::cout << "rendered " << out << ": " << result.image.cols << "x" << result.image.rows << ", "
              << result.parts.size() << " part(s), " << in_view << " in view, seed "
              << file.render.seed << "\n";
    return 0;
}

const RegisterCommand reg{
    {"render",
     "render --scene SCENE.json --out IMG.png [--seed N] [--truth TRUTH.json]   render a scene "
     "file through the simulated camera",
     {},
     runRender}};

}  // namespace
}  // namespace visguide::cli
