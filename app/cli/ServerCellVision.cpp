#include "cli/ServerCellVision.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "cli/CommandLine.h"
#include "grasp/SymmetricTurns.h"

namespace visguide::cli {
namespace {

using nlohmann::json;

// How far (mm) the server's base position of an instance may be from the run's: its replies
// carry 4 decimals, two calibrations that differ move the view by far more.
constexpr double kCalibrationToleranceMm = 0.01;

double number(const json& j, const char* field) {
    const auto it = j.find(field);
    if (it == j.end() || !it->is_number())
        throw UsageError(std::string("the reply's instance has no number \"") + field + "\"");
    return it->get<double>();
}

}  // namespace

ServerCellVision::ServerCellVision(std::string host_port, std::string token)
    : host_port_(std::move(host_port)), token_(std::move(token)) {
    try {
        client_.connectTo(host_port_);
    } catch (const server::VisionClientError& e) {
        throw UsageError("--server " + host_port_ + ": " + e.what());
    }
}

ServerCellVision::~ServerCellVision() {
    if (!reference_given_ || !client_.connected()) return;
    try {
        json request = {{"cmd", "reference"}};
        if (!token_.empty()) request["token"] = token_;
        client_.call(request, 2000);
    } catch (const std::exception&) {
        // The run is over; a server that does not answer now keeps the reference.
    }
}

json ServerCellVision::call(json request, const cv::Mat& image) {
    if (!token_.empty()) request["token"] = token_;
    json reply;
    try {
        reply = image.empty() ? client_.call(request)
                              : client_.callWithImage(request, encodeImage(image));
    } catch (const server::VisionClientError& e) {
        throw UsageError("--server " + host_port_ + ": " + e.what());
    }
    if (reply["ok"] != true)
        throw UsageError("--server " + host_port_ + ": " + request["cmd"].get<std::string>() +
                         ": " +
                         (reply["error"].is_string() ? reply["error"].get<std::string>()
                                                     : std::string("an error reply")));
    return reply;
}

std::string ServerCellVision::encodeImage(const cv::Mat& image) {
    // Lossless, so the server sees the run's pixels; PGM (no compression) for a grey frame.
    std::vector<uchar> bytes;
    const bool grey = image.type() == CV_8UC1;
    if (!cv::imencode(grey ? ".pgm" : ".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1}))
        throw UsageError("cannot encode a frame for the vision server");
    return std::string(bytes.begin(), bytes.end());
}

void ServerCellVision::start(const CellVisionSetup& setup) {
    calib_ = setup.calib;
    classes_ = setup.classes;
    const json status = call({{"cmd", "status"}});
    std::set<std::string> theirs, ours;
    for (const json& c : status["classes"])
        if (c.is_string()) theirs.insert(c.get<std::string>());
    for (const TaughtClass* tc : classes_) ours.insert(tc->name);
    if (theirs != ours) {
        auto list = [](const std::set<std::string>& s) {
            std::string out;
            for (const std::string& n : s) out += (out.empty() ? "" : ",") + n;
            return out.empty() ? std::string("none") : out;
        };
        throw UsageError("--server " + host_port_ + " has the classes " + list(theirs) +
                         ", the run " + list(ours) +
                         " (serve the files `visguide run --export-cell DIR` writes)");
    }
    call({{"cmd", "reference"}}, setup.empty_belt);
    reference_given_ = true;
}

std::vector<Instance> ServerCellVision::locate(const cv::Mat& image) {
    try {
        return locateOrThrow(image);
    } catch (const json::exception& e) {
        throw UsageError("--server " + host_port_ + ": not a locate reply: " + e.what());
    }
}

std::vector<Instance> ServerCellVision::locateOrThrow(const cv::Mat& image) {
    const json reply = call({{"cmd", "locate"}, {"reach", false}}, image);
    std::vector<Instance> out;
    decisions_.clear();
    const bool doubtful = reply.value("belt_doubtful", false);
    const Location X_base_vis = calib_->X_base_vis();
    for (const json& ij : reply["instances"]) {
        Instance inst;
        inst.model = ij.value("model", std::string());
        const auto tc = std::find_if(classes_.begin(), classes_.end(),
                                     [&](const TaughtClass* c) { return c->name == inst.model; });
        if (tc == classes_.end())
            throw UsageError("--server " + host_port_ + " located a '" + inst.model +
                             "', not a class of the run");
        inst.score = number(ij, "score");
        inst.u = number(ij, "u");
        inst.v = number(ij, "v");
        inst.angle_deg = number(ij, "angle");
        inst.scale = number(ij, "scale");
        inst.symmetry_order = static_cast<int>(number(ij, "symmetry_order"));
        // The server's calibration must be the run's: the controller tracks what it is told in
        // its own to.cam.
        const Eigen::Vector2d p_vis = calib_->pixelToVis({inst.u, inst.v});
        const Eigen::Vector3d p_base =
            (X_base_vis * Location::trans(p_vis.x(), p_vis.y(), 0)).translation();
        const double off = std::hypot(p_base.x() - number(ij, "x"), p_base.y() - number(ij, "y"));
        if (!(off <= kCalibrationToleranceMm))
            throw UsageError("--server " + host_port_ + " has another calibration than the run: " +
                             "it puts a " + inst.model + " " + std::to_string(off) +
                             " mm from where the run's to.cam does (serve the cal.yml `visguide "
                             "run --export-cell DIR` writes)");
        CellGripDecision d;
        d.belt_doubtful = doubtful;
        if (ij["grip"].is_number_integer()) {
            d.grip = ij["grip"].get<int>() - 1;  // 1-based in the reply
            const int turn = ij["grips"].at(static_cast<size_t>(d.grip)).at("turn").get<int>();
            const std::vector<double> turns = symmetricTurnsDeg((*tc)->model.symmetryOrder());
            if (d.grip >= static_cast<int>((*tc)->grips.size()) || turn < 0 ||
                turn >= static_cast<int>(turns.size()))
                throw UsageError("--server " + host_port_ + " chose grip " +
                                 std::to_string(d.grip + 1) + " at turn " + std::to_string(turn) +
                                 " of a " + inst.model + ": the run's class has no such grip");
            d.turn_deg = turns[static_cast<size_t>(turn)];
        }
        decisions_.push_back(d);
        out.push_back(std::move(inst));
    }
    return out;
}

CellGripDecision ServerCellVision::decide(std::size_t i) { return decisions_.at(i); }

}  // namespace visguide::cli
