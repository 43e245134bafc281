// `visguide run`: the conveyor cell of issue 6 in simulation, with its counters. With --server
// HOST:PORT every frame is located by `visguide serve` (ServerCellVision) instead of in this
// process; --export-cell DIR writes the classes and calibration to serve for that.
#include <unistd.h>

#include <QCoreApplication>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cell/PickingCell.h"
#include "cell/SampleCell.h"
#include "cellfile/CellFile.h"
#include "cellfile/SampleCellDescription.h"
#include "cli/CommandLine.h"
#include "cli/ServerCellVision.h"
#include "store/ModelDatabase.h"

namespace visguide::cli {
namespace {

int integerFlag(const CommandLine& args, const std::string& flag, double fallback, double lo,
                double hi) {
    const double v = args.numberOr(flag, fallback, lo, hi);
    if (v != std::floor(v))
        throw UsageError(flag + " must be a whole number, got " + args.value(flag));
    return static_cast<int>(v);
}

void printProgress(double f) {
    const int width = 40;
    const int filled = static_cast<int>(std::round(f * width));
    std::cerr << "\r[" << std::string(static_cast<size_t>(filled), '#')
              << std::string(static_cast<size_t>(width - filled), '.') << "] " << std::setw(3)
              << static_cast<int>(std::round(f * 100)) << "%" << std::flush;
    if (f >= 1.0) std::cerr << "\n";
}

nlohmann::json toJson(const RunReport& r) {
    return {
        {"parts", r.parts},
        {"parts_seen", r.parts_seen},
        {"picked", r.picked},
        {"skipped_no_clear_grip", r.skipped_no_clear_grip},
        {"missed", r.missed},
        {"collisions", r.collisions},
        {"grasp_failed", r.grasp_failed},
        {"not_seen", r.not_seen},
        {"false_tracks", r.false_tracks},
        {"grasp_error_mm", {{"mean", r.grasp_error_mean_mm}, {"max", r.grasp_error_max_mm}}},
        {"cycle_time_s", r.cycle_time_s},
        {"picks_per_min", r.picks_per_min},
        {"robot_limit_picks_per_min", r.robot_limit_picks_per_min},
        {"arrivals_per_min", r.arrival_per_min},
        {"offered_per_min", r.offered_per_min},
        {"picks_per_min_ceiling", r.picks_per_min_ceiling},
        {"sim_speedup", r.sim_speedup},
        {"sim_speedup_cpu", r.sim_speedup_cpu},
        {"sim_time_s", r.sim_time_s},
        {"cpu_time_s", r.cpu_time_s},
        {"wall_time_s", r.wall_time_s},
        {"images", r.images},
        {"vision_ms_per_image", r.vision_ms_per_image},
        {"find_ms_per_image", r.find_ms_per_image},
        {"clear_grip_ms_per_image", r.clear_grip_ms_per_image},
        {"servo_converged_share", r.servo_converged_share},
        {"settings",
         {{"seed", r.seed},
          {"belt_speed_mm_s", r.belt_speed_mm_s},
          {"touching", r.touching_share},
          {"clear_grip_test", r.clear_grip_test},
          {"servo", r.servo},
          {"calib_error_mm", r.calib_error_mm},
          {"camera_error", r.camera_error.pose},
          {"focal_error_percent", r.camera_error.focal_percent},
          {"robot_error",
           {r.robot_error.a1_mm, r.robot_error.a2_mm, r.robot_error.j1_deg,
            r.robot_error.j2_deg}}}},
        {"models", r.provenance},
    };
}

// --export-cell DIR: what `serve` needs to locate as this run does, DIR/models.db (the run's
// classes and grips) and DIR/cal.yml (to.cam as the run's controller believes it, --calib-error
// included). Neither file may exist yet; on a failure neither is left behind.
int exportCell(const std::string& dir, const SampleCell& cell, const PickingCellConfig& cfg) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw UsageError("--export-cell " + dir + " is not a folder");
    const std::string db_path = (fs::path(dir) / "models.db").string();
    const std::string cal_path = (fs::path(dir) / "cal.yml").string();
    for (const std::string& p : {db_path, cal_path})
        if (fs::exists(p, ec)) throw UsageError("--export-cell: " + p + " exists: not overwritten");
    try {
        {
            ModelDatabase db = ModelDatabase::open(db_path, OpenMode::CreateIfMissing);
            for (const TaughtClass& tc : cell.classes) {
                PartClassRecord rec;
                rec.name = tc.name;
                rec.model_json = tc.model.toJson();
                rec.grips = tc.grips;
                rec.notes = "exported by visguide run --export-cell: " + cell.provenance;
                db.saveClass(rec);
            }
        }
        SampleCell::shiftedCalibration(cell.calib, cfg.calib_error_mm).save(cal_path);
    } catch (const std::exception& e) {
        fs::remove(db_path, ec);
        fs::remove(db_path + "-journal", ec);
        fs::remove(cal_path, ec);
        throw UsageError(std::string("--export-cell: ") + e.what());
    }
    std::cout << "wrote " << db_path << " (" << cell.classes.size() << " classes) and " << cal_path
              << "\nserve them with: visguide serve --db " << db_path << " --calib " << cal_path
              << "\n";
    return 0;
}

// --camera-error DX,DY,DZ,RX,RY,RZ, --focal-error PERCENT, --robot-error DL1,DL2,DJ1,DJ2: how the
// simulated world departs from what the controller believes (WorldErrors).
void readWorldErrors(const CommandLine& args, PickingCellConfig& cfg) {
    auto within = [](const std::string& flag, double v, double limit, const char* unit) {
        if (!(std::abs(v) <= limit)) {
            std::ostringstream msg;
            msg << "option " << flag << ": " << v << " " << unit << " is beyond +-" << limit << " "
                << unit;
            throw UsageError(msg.str());
        }
        return v;
    };
    if (args.has("--camera-error")) {
        const std::vector<double> e = args.numbers("--camera-error", 6);
        for (size_t i = 0; i < 6; ++i)
            cfg.camera_error.pose[i] = i < 3 ? within("--camera-error", e[i], 50, "mm")
                                             : within("--camera-error", e[i], 10, "deg");
    }
    cfg.camera_error.focal_percent = args.numberOr("--focal-error", 0, -20, 20);
    if (args.has("--robot-error")) {
        const std::vector<double> e = args.numbers("--robot-error", 4);
        cfg.robot_error = {
            within("--robot-error", e[0], 20, "mm"), within("--robot-error", e[1], 20, "mm"),
            within("--robot-error", e[2], 5, "deg"), within("--robot-error", e[3], 5, "deg")};
    }
}

int runRun(const CommandLine& args) {
    args.allowOnly({"--parts", "--seed", "--belt-speed", "--touching", "--no-clear-grip", "--servo",
                    "--calib-error", "--json", "--rate", "--db", "--server", "--server-token",
                    "--export-cell", "--cell", "--camera-error", "--focal-error", "--robot-error"});
    if (args.has("--server-token") && !args.has("--server"))
        throw UsageError("--server-token is for --server HOST:PORT");
    if (args.has("--export-cell") && args.has("--server"))
        throw UsageError(
            "--export-cell writes the cell's files and runs nothing: not with --server");
    // The cell: a cell file, else the built-in sample cell (samples/cell/cell.json).
    CellDescription description = sampleCellDescription();
    if (args.has("--cell")) {
        try {
            description = CellFile::load(args.value("--cell"));
        } catch (const CellFileError& e) {
            throw UsageError(std::string("--cell: ") + e.what());
        }
    }
    PickingCellConfig cfg;
    cfg.parts = integerFlag(args, "--parts", 100, 1, 1000000);
    cfg.seed = static_cast<unsigned>(integerFlag(args, "--seed", 1, 0, 4294967295.0));
    cfg.belt_speed_mm_s = args.numberOr("--belt-speed", description.belt.speed_mm_s, 1, 500);
    cfg.touching_share = args.numberOr("--touching", 0.2, 0, 1);
    cfg.clear_grip_test = !args.has("--no-clear-grip");
    cfg.calib_error_mm = args.numberOr("--calib-error", 0, 0, 50);
    readWorldErrors(args, cfg);
    cfg.rate_per_min = args.numberOr("--rate", 50, 1, 300);
    const std::string servo = args.valueOr("--servo", "eol");
    if (servo == "eol")
        cfg.servo = ServoStructure::EndpointOpenLoop;
    else if (servo == "ecl")
        cfg.servo = ServoStructure::EndpointClosedLoop;
    else
        throw UsageError("--servo must be eol or ecl, got '" + servo + "'");
    const bool json = args.has("--json");
    if (isatty(STDERR_FILENO)) cfg.progress = printProgress;

    SampleCell cell;
    if (args.has("--db")) {
        const std::string path = args.value("--db");
        std::vector<ClassSpec> specs;
        try {
            const ModelDatabase db = ModelDatabase::open(path, OpenMode::ReadOnly);
            for (const PartClassRecord& rec : db.loadAll()) {
                ShapeModel model = ShapeModel::fromJson(rec.model_json);
                model.rename(rec.name);  // instances find their class's grips by this name
                specs.push_back({rec.name, model, rec.grips});
            }
            if (specs.empty()) throw std::invalid_argument("it holds no part classes");
            cell = SampleCell::fromClasses(description, specs,
                                           "classes and grips from the model database " + path);
        } catch (const std::exception& e) {
            throw UsageError("--db " + path + ": " + e.what());
        }
    } else {
        cell = SampleCell::build(description, {"COIN", "TE", "LIG"});
    }
    if (args.has("--export-cell")) return exportCell(args.value("--export-cell"), cell, cfg);
    PickingCell picking(cell, cfg);
    RunReport r;
    if (args.has("--server")) {
        // The client's socket wants a Qt application object (no event loop is run: it blocks).
        static int qt_argc = 1;
        static char qt_name[] = "visguide";
        static char* qt_argv[] = {qt_name, nullptr};
        QCoreApplication app(qt_argc, qt_argv);
        ServerCellVision vision(args.value("--server"), args.valueOr("--server-token", ""));
        r = picking.run(vision);
    } else {
        r = picking.run();
    }
    if (json) {
        nlohmann::json doc = toJson(r);
        // Where the frames were located: null in this process, else the server's HOST:PORT.
        doc["vision_server"] =
            args.has("--server") ? nlohmann::json(args.value("--server")) : nlohmann::json(nullptr);
        std::cout << doc.dump(2) << "\n";
        return 0;
    }
    std::cout << std::fixed << std::setprecision(2) << "models:                 " << r.provenance
              << "\n"
              << "vision:                 "
              << (args.has("--server") ? "the vision server at " + args.value("--server")
                                       : std::string("in this process"))
              << "\n"
              << "settings:               " << r.parts << " parts, seed " << r.seed << ", belt "
              << r.belt_speed_mm_s << " mm/s, touching " << r.touching_share << ", clear-grip "
              << (r.clear_grip_test ? "on" : "off") << ", servo " << r.servo << ", calib error "
              << r.calib_error_mm << " mm\n";
    if (r.camera_error.any() || r.robot_error.any()) {
        const auto& c = r.camera_error.pose;
        const RobotError& re = r.robot_error;
        std::cout << "world errors:           camera moved (" << c[0] << ", " << c[1] << ", "
                  << c[2] << ") mm, turned (" << c[3] << ", " << c[4] << ", " << c[5]
                  << ") deg, focal " << r.camera_error.focal_percent << "%; links " << re.a1_mm
                  << ", " << re.a2_mm << " mm, joint zeros " << re.j1_deg << ", " << re.j2_deg
                  << " deg\n";
    }
    std::cout << "parts seen:             " << r.parts_seen << "\n"
              << "picked:                 " << r.picked << "\n"
              << "skipped (no clear grip): " << r.skipped_no_clear_grip << "\n"
              << "missed:                 " << r.missed << "\n"
              << "collisions:             " << r.collisions << "\n"
              << "grasp failed:           " << r.grasp_failed << "\n"
              << "not seen:               " << r.not_seen << "\n"
              << "grasp error (mm):       mean " << r.grasp_error_mean_mm << ", max "
              << r.grasp_error_max_mm << "\n"
              << "cycle time (s):         " << r.cycle_time_s << "\n"
              << "picks per minute:       " << r.picks_per_min << " (robot allows "
              << r.robot_limit_picks_per_min << ", offered " << r.offered_per_min << " (--rate "
              << r.arrival_per_min << " free-standing, plus the touching))\n"
              << "simulation speed-up:    " << r.sim_speedup << "x real time (" << r.sim_time_s
              << " s of belt in " << r.wall_time_s << " s; " << r.sim_speedup_cpu
              << "x by processor time, " << r.cpu_time_s << " s)\n";
    return 0;
}

const RegisterCommand reg{
    {"run",
     "run [--parts N] [--seed S] [--belt-speed MM_S] [--touching SHARE] [--no-clear-grip] "
     "[--servo eol|ecl] [--calib-error MM] [--camera-error DX,DY,DZ,RX,RY,RZ] "
     "[--focal-error PERCENT] [--robot-error DL1,DL2,DJ1,DJ2] [--rate PER_MIN] [--db DB] "
     "[--cell CELL.json] "
     "[--server HOST:PORT [--server-token T]] [--export-cell DIR] [--json]   simulate the "
     "conveyor cell (default: the sample cell, samples/cell/cell.json; vision in this process, "
     "or through `visguide serve` with --server)",
     {"--no-clear-grip", "--json"},
     runRun}};

}  // namespace
}  // namespace visguide::cli
