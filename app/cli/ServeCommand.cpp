// `visguide serve --db DB --calib CAL.yml [--bind ADDR] [--port N] [--token T | --token-file F]
// [--source camera:N|video:FILE|folder:DIR] [--idle-timeout S] [--robot R] [--tool ...]
// [--roi ... | --roi-polygon ...]`: the vision server for a robot controller (issue 14).
//
// The classes are installed once, at the start and on "reload"; then every request is served
// from memory over TCP, one JSON line each (app/server/ServerProtocol.h; the README's "The vision
// server" lists requests and replies). The commands:
//   {"cmd": "locate", "image": FILE}  the image file located: the reply carries the fields of
//                                      `locate --json` (LocateReport.h) and "frame"
//   {"cmd": "locate", "image_bytes": N} the same for the image file whose N bytes follow the
//                                      request's newline (no shared file system needed)
//   {"cmd": "grab"}                    the same for the next image of --source
//   "reach": false in locate or grab   reach left to the client (a part on a moving belt, as
//                                      `run --server` judges it at the interception point)
//   {"cmd": "next_pick" [, "grab": true]}
//                                      the next instance of the last image located that has a
//                                      clear pick and was not given yet: "pick" (the chosen
//                                      grip's tool location), "grip", "index" and "instance";
//                                      with "grab": true a new image is grabbed first
//   {"cmd": "reference", "image": FILE} the empty belt: the segmenter's reference from now on
//                                      (or "image_bytes": N as for locate)
//   {"cmd": "reload"}                  the model database read again (the old classes stay in
//                                      use when the new ones cannot be installed)
//   {"cmd": "status"}
// Bad startup arguments: one line on stderr, exit 2. SIGTERM or SIGINT: the requests in progress
// are answered, the connections closed, exit 0.
#include <QCoreApplication>
#include <QHostAddress>
#include <QTimer>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <optional>

#include "camera/ImageFile.h"
#include "camera/VideoCaptureSource.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"
#include "cli/LocateReport.h"
#include "limits/TextInput.h"
#include "server/ShutdownSignals.h"
#include "server/VisionServer.h"

namespace visguide::cli {
namespace {

using nlohmann::json;

// --source KIND:VALUE.
struct SourceOption {
    std::string kind, value;
};

SourceOption sourceOption(const std::string& text) {
    const size_t colon = text.find(':');
    if (colon == std::string::npos || colon + 1 == text.size())
        throw UsageError("option --source must be camera:N, video:FILE or folder:DIR, got '" +
                         text + "'");
    SourceOption s{text.substr(0, colon), text.substr(colon + 1)};
    if (s.kind != "camera" && s.kind != "video" && s.kind != "folder")
        throw UsageError("option --source: unknown kind '" + s.kind +
                         "' (camera:N, video:FILE or folder:DIR)");
    return s;
}

std::string stringField(const json& request, const char* field) {
    const auto it = request.find(field);
    if (it == request.end() || !it->is_string() || it->get<std::string>().empty())
        throw UsageError(request["cmd"].get<std::string>() + " needs \"" + field +
                         "\": a non-empty string");
    return it->get<std::string>();
}

bool boolField(const json& request, const char* field) {
    const auto it = request.find(field);
    if (it == request.end()) return false;
    if (!it->is_boolean()) throw UsageError(std::string("\"") + field + "\" must be true or false");
    return it->get<bool>();
}

// The commands of the protocol, on the server's worker thread (one request at a time).
class VisionService : public server::RequestHandler {
  public:
    VisionService(PlannerOptions options, std::string calib_path, const Calibration& calib,
                  RegionOfInterest roi, std::optional<SourceOption> source_option,
                  std::unique_ptr<ImageSource> source)
        : options_(std::move(options)),
          calib_path_(std::move(calib_path)),
          roi_(std::move(roi)),
          calibrated_(calib),
          source_option_(std::move(source_option)),
          source_(std::move(source)),
          started_(std::chrono::steady_clock::now()) {
        // The region is given in the source image's pixels; the planner works in the
        // calibrated image (the rectified view when the calibration rectifies).
        roi_ = calibrated_.toView(roi_, "the region of interest");
        planner_ = makePlanner(options_, calibrated_.calibration(), &class_names_);
    }

    json handle(const json& request) override {
        const std::string cmd = request["cmd"];
        if (cmd == "locate") {
            std::string label;
            const cv::Mat image = requestImage(request, &label);
            return locate(image, label, reachCheck(request));
        }
        if (cmd == "grab") return grab(reachCheck(request));
        if (cmd == "reference") return reference(request);
        if (cmd == "next_pick") return nextPick(boolField(request, "grab"));
        if (cmd == "reload") return reload();
        if (cmd == "status") return status();
        throw UsageError("unknown cmd '" + cmd +
                         "' (locate, grab, next_pick, reference, reload, status, auth, mode)");
    }

  private:
    // The image of a locate or reference request: the file "image" names, or the bytes of an
    // image file sent after the request's line ("image_bytes": N; the server hands them over as
    // "image_data"). `label` names it in messages and replies.
    static cv::Mat requestImage(const json& request, std::string* label) {
        const auto data = request.find("image_data");
        if (data == request.end()) {
            *label = stringField(request, "image");
            return readGreyImage(*label);
        }
        if (!data->is_binary())
            throw UsageError(
                "\"image_data\" is not a request field: send \"image_bytes\": N "
                "and then the N bytes of the image file");
        if (request.contains("image"))
            throw UsageError(
                "a request names an image file (\"image\") or sends one "
                "(\"image_bytes\"), not both");
        const std::vector<std::uint8_t>& bytes = data->get_binary();
        *label = "image_bytes";
        try {
            return decodeGreyImage(
                std::string(bytes.begin(), bytes.end()),
                "the request's image (" + std::to_string(bytes.size()) + " bytes)");
        } catch (const ImageReadError& e) {
            throw UsageError(e.what());
        }
    }

    // What next_pick serves from: the last image located and which of its picks were given.
    struct LastImage {
        std::string label;
        long frame = 0;
        json instances;
        std::vector<bool> given;
    };

    // "reach": false: the client judges reach itself, later (a part on a moving belt, as `run
    // --server` does at the interception point); every grip then counts as reachable here.
    static ReachCheck reachCheck(const json& request) {
        const auto it = request.find("reach");
        if (it == request.end()) return ReachCheck::AtImage;
        if (!it->is_boolean()) throw UsageError("\"reach\" must be true or false");
        return it->get<bool>() ? ReachCheck::AtImage : ReachCheck::ByCaller;
    }

    // {"cmd": "reference", "image": FILE} (or "image_bytes"): the empty belt, the segmenter's
    // reference for every image located from now on; without an image the reference is dropped.
    json reference(const json& request) {
        if (!request.contains("image") && !request.contains("image_data")) {
            planner_->setBeltReference(cv::Mat());
            reference_.clear();
            reference_image_.release();
            return {{"reference", nullptr}};
        }
        std::string path;
        const cv::Mat raw = requestImage(request, &path);
        const cv::Mat image = calibrated_(raw);  // size checked, lens undone, rectified
        planner_->setBeltReference(image);
        reference_ = path;
        reference_image_ = image;
        return {{"reference", path}, {"width", raw.cols}, {"height", raw.rows}};
    }

    json locate(const cv::Mat& raw, const std::string& label,
                ReachCheck reach = ReachCheck::AtImage) {
        const cv::Mat image = calibrated_(raw);  // size checked, lens undone, rectified
        if (!reference_image_.empty() && reference_image_.size() != image.size())
            throw UsageError(label + ": the image is " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + ", the belt reference " + reference_ +
                             " is " + std::to_string(reference_image_.cols) + "x" +
                             std::to_string(reference_image_.rows));
        if (roi_mask_.empty() || roi_mask_.size() != image.size())
            roi_mask_ = regionOfInterestMask(roi_, image);
        PickPlan plan;
        try {
            plan = planner_->plan(image, roi_mask_, reach);
        } catch (const std::invalid_argument& e) {  // a region too small to fit the belt in
            throw UsageError(label + ": " + e.what());
        }
        toSourcePixels(plan, calibrated_);
        json doc = planJson(plan, label, raw);
        doc["frame"] = frames_;
        if (reach == ReachCheck::ByCaller) doc["reach_checked"] = false;
        last_ = LastImage{label, frames_, doc["instances"],
                          std::vector<bool>(doc["instances"].size(), false)};
        ++frames_;
        return doc;
    }

    json grab(ReachCheck reach = ReachCheck::AtImage) {
        if (!source_option_)
            throw UsageError(
                "no image source: start serve with --source camera:N, video:FILE or "
                "folder:DIR");
        // A folder or a video replays from its start once it has given every image.
        if (!source_ || !source_->hasNext())
            source_ = openImageSource(source_option_->kind, source_option_->value, "--source");
        cv::Mat raw;
        try {
            raw = source_->grab();
        } catch (const VideoSourceError& e) {
            source_.reset();  // opened again on the next grab
            throw UsageError(e.what());
        } catch (const ImageReadError& e) {  // a folder's bad file; the next grab moves on
            throw UsageError(e.what());
        }
        return locate(raw, source_->lastLabel(), reach);
    }

    json nextPick(bool grab_first) {
        if (grab_first) grab();
        if (!last_)
            throw UsageError(
                "no image located yet: send locate or grab first, or next_pick with "
                "\"grab\": true");
        for (size_t i = 0; i < last_->given.size(); ++i) {
            const json& inst = last_->instances[i];
            if (last_->given[i] || !inst["pick"].is_object()) continue;
            last_->given[i] = true;
            size_t left = 0;
            for (size_t j = i + 1; j < last_->given.size(); ++j)
                if (!last_->given[j] && last_->instances[j]["pick"].is_object()) ++left;
            return {{"image", last_->label},  {"frame", last_->frame}, {"index", i},
                    {"model", inst["model"]}, {"grip", inst["grip"]},  {"pick", inst["pick"]},
                    {"instance", inst},       {"picks_left", left}};
        }
        throw UsageError("no clear pick left in " + last_->label + " (" +
                         std::to_string(last_->given.size()) +
                         " instance(s)): grab or locate another image");
    }

    json reload() {
        std::vector<std::string> names;
        std::unique_ptr<PickPlanner> planner =
            makePlanner(options_, calibrated_.calibration(), &names);
        if (!reference_image_.empty()) planner->setBeltReference(reference_image_);
        planner_ = std::move(planner);  // only once the new classes are installed
        class_names_ = std::move(names);
        last_.reset();  // its picks came from the old classes
        return {{"db", options_.db_path}, {"classes", class_names_}};
    }

    json status() const {
        size_t left = 0;
        if (last_)
            for (size_t i = 0; i < last_->given.size(); ++i)
                if (!last_->given[i] && last_->instances[i]["pick"].is_object()) ++left;
        const double uptime =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        return {{"db", options_.db_path},
                {"calib", calib_path_},
                {"reference", reference_.empty() ? json(nullptr) : json(reference_)},
                {"classes", class_names_},
                {"source", source_option_ ? json(source_option_->kind + ":" + source_option_->value)
                                          : json(nullptr)},
                {"images", frames_},
                {"last_image", last_ ? json(last_->label) : json(nullptr)},
                {"picks_left", left},
                {"uptime_s", rounded(uptime, 3)}};
    }

    PlannerOptions options_;
    std::string calib_path_;
    RegionOfInterest roi_;
    CalibratedImages calibrated_;  // the remap tables (lens, rectification) made once
    std::optional<SourceOption> source_option_;
    std::unique_ptr<ImageSource> source_;
    std::unique_ptr<PickPlanner> planner_;
    std::vector<std::string> class_names_;
    cv::Mat roi_mask_;         // made again only when the image size changes
    std::string reference_;    // the belt reference's file, empty when none
    cv::Mat reference_image_;  // kept for reload (a new planner gets it too)
    std::optional<LastImage> last_;
    long frames_ = 0;
    std::chrono::steady_clock::time_point started_;
};

QHostAddress bindOption(const CommandLine& args) {
    const std::string text = args.valueOr("--bind", "127.0.0.1");
    if (text == "localhost") return QHostAddress::LocalHost;
    QHostAddress address;
    if (!address.setAddress(QString::fromStdString(text)))
        throw UsageError("option --bind: '" + text + "' is not an IP address");
    return address;
}

// A token is one line of printable ASCII without spaces, so it fits in any robot language's
// string literal and on the command line.
std::string checkedToken(const std::string& token, const std::string& what) {
    if (token.empty() || token.size() > 256)
        throw UsageError(what + " must be 1 to 256 characters");
    for (unsigned char c : token)
        if (c <= 0x20 || c >= 0x7f)
            throw UsageError(what + " holds a space, a control or a non-ASCII character");
    return token;
}

std::string tokenOption(const CommandLine& args) {
    if (args.has("--token") && args.has("--token-file"))
        throw UsageError("options --token and --token-file both give the token: give one");
    if (args.has("--token")) return checkedToken(args.value("--token"), "option --token");
    if (!args.has("--token-file")) return {};
    const std::string path = args.value("--token-file");
    std::string text;
    try {
        text = readTextFileBounded(path, "token file '" + path + "'", 4096);
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
    std::string first = text.substr(0, text.find('\n'));
    if (!first.empty() && first.back() == '\r') first.pop_back();
    return checkedToken(first, "the token in --token-file " + path);
}

int wholeNumber(const CommandLine& args, const std::string& flag, double fallback, double lo,
                double hi) {
    const double v = args.numberOr(flag, fallback, lo, hi);
    if (v != std::floor(v)) throw UsageError("option " + flag + " must be a whole number");
    return static_cast<int>(v);
}

int runServe(const CommandLine& args) {
    args.allowOnly({"--db", "--calib", "--bind", "--port", "--token", "--token-file", "--source",
                    "--idle-timeout", "--robot", "--tool", "--roi", "--roi-polygon"});
    server::ServerSettings settings;
    settings.bind = bindOption(args);
    settings.port = static_cast<quint16>(wholeNumber(args, "--port", 7700, 0, 65535));
    settings.token = tokenOption(args);
    settings.idle_timeout_ms = 1000 * wholeNumber(args, "--idle-timeout", 600, 0, 86400);
    std::optional<SourceOption> source_option;
    std::unique_ptr<ImageSource> source;
    if (args.has("--source")) {
        source_option = sourceOption(args.value("--source"));
        source = openImageSource(source_option->kind, source_option->value, "--source");
    }
    const std::string calib_path = args.value("--calib");
    const Calibration calib = readCalibration(calib_path);
    RegionOfInterest roi = regionOfInterestOption(args, calib);
    auto service =
        std::make_unique<VisionService>(plannerOptions(args), calib_path, calib, std::move(roi),
                                        std::move(source_option), std::move(source));

    static int qt_argc = 1;
    static char qt_name[] = "visguide";
    static char* qt_argv[] = {qt_name, nullptr};
    QCoreApplication app(qt_argc, qt_argv);
    server::VisionServer server(std::move(service), settings);
    server::ShutdownSignals stop_signals;
    QObject::connect(&stop_signals, &server::ShutdownSignals::requested, &server, [&](int number) {
        std::cerr << "visguide serve: " << (number == SIGINT ? "SIGINT" : "SIGTERM")
                  << ": answering the requests in progress, then exiting\n";
        server.drain();
        // A client that never reads its reply must not keep the server from ending.
        QTimer::singleShot(10000, &app, [&app] {
            std::cerr << "visguide serve: connections still open after 10 s: exiting\n";
            app.exit(0);
        });
    });
    QObject::connect(&server, &server::VisionServer::drained, &app, [&app] { app.exit(0); });
    std::string error;
    if (!server.listen(&error)) throw UsageError(error);
    const QHostAddress address = server.address();
    const std::string host = address.protocol() == QAbstractSocket::IPv6Protocol
                                 ? "[" + address.toString().toStdString() + "]"
                                 : address.toString().toStdString();
    std::cout << "listening on " << host << ":" << server.port() << std::endl;
    return app.exec();
}

const RegisterCommand reg{
    {"serve",
     "serve --db DB --calib CAL.yml [--bind 127.0.0.1] [--port 7700] [--token T | --token-file F] "
     "[--source camera:N|video:FILE|folder:DIR] [--idle-timeout S]   the vision server for a "
     "robot controller (one JSON request per line over TCP)",
     {},
     runServe}};

}  // namespace
}  // namespace visguide::cli
