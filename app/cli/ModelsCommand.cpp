// `visguide models list|show NAME|remove NAME|export NAME FILE|import FILE --db DB`: the model
// database's part classes, and moving one class between cells as a readable JSON file.
#include <iomanip>
#include <iostream>

#include "cli/CliSupport.h"
#include "cli/CommandLine.h"
#include "cli/RobotExport.h"
#include "limits/TextInput.h"
#include "store/ClassExchange.h"
#include "store/GripJson.h"
#include "store/StoreValidation.h"
#include "vision/ShapeModel.h"

namespace visguide::cli {
namespace {

void requireArgs(const std::vector<std::string>& pos, size_t n, const std::string& usage) {
    if (pos.size() != n) throw UsageError("usage: visguide models " + usage + " --db DB");
}

std::string symmetryOf(const std::string& model_json) {
    try {
        const ShapeModel m = ShapeModel::fromJson(model_json);
        return m.isRound() ? "round" : std::to_string(m.symmetryOrder());
    } catch (const std::exception&) {
        return "invalid";
    }
}

// Why the class's recognition model cannot be used, or "" when it can.
std::string modelProblem(const std::string& model_json) {
    try {
        (void)ShapeModel::fromJson(model_json);
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

// The import's model must be one the finder can search with (ShapeModel::fromJson refuses
// anything out of range, over a limit or outside the model's radius).
void checkModel(const std::string& model_json) { (void)ShapeModel::fromJson(model_json); }

int runModels(const CommandLine& args) {
    args.allowOnly({"--db", "--replace", "--as", "--lang", "--out", "--calib"}, 3);
    const auto& pos = args.positional();
    if (pos.empty())
        throw UsageError(
            "usage: visguide models list|show NAME|remove NAME|export NAME FILE|import FILE|"
            "export-robot NAME --lang vplus|urscript --db DB");
    const std::string verb = pos[0];
    const std::string db_path = args.value("--db");
    if (verb != "export-robot")
        for (const char* flag : {"--lang", "--out", "--calib"})
            if (args.has(flag)) throw UsageError(std::string("unknown option ") + flag);
    try {
        if (verb == "list") {
            requireArgs(pos, 1, "list");
            const ModelDatabase db = openDatabase(db_path, OpenMode::ReadOnly);
            std::cout << std::left << std::setw(16) << "class" << std::setw(7) << "grips"
                      << std::setw(10) << "symmetry"
                      << "updated\n";
            // A class whose row fails validation is listed with the reason; it is never used
            // (locate, teach-grasp and run refuse it).
            for (const std::string& name : db.classNames()) {
                std::optional<PartClassRecord> c;
                try {
                    c = db.loadClass(name);
                } catch (const StoreError& e) {
                    std::cout << std::left << std::setw(16) << name << std::setw(7) << "?"
                              << std::setw(10) << "invalid" << e.what() << "\n";
                    continue;
                }
                if (!c) continue;  // removed meanwhile
                const std::string problem = modelProblem(c->model_json);
                std::cout << std::left << std::setw(16) << c->name << std::setw(7)
                          << c->grips.size() << std::setw(10) << symmetryOf(c->model_json)
                          << (problem.empty() ? c->updated_at : problem) << "\n";
            }
            return 0;
        }
        if (verb == "show") {
            requireArgs(pos, 2, "show NAME");
            const ModelDatabase db = openDatabase(db_path, OpenMode::ReadOnly);
            const auto c = db.loadClass(pos[1]);
            if (!c) throw UsageError("no class '" + pos[1] + "' in " + db_path);
            std::cout << "class " << c->name << " (symmetry " << symmetryOf(c->model_json)
                      << ", created " << c->created_at << ", updated " << c->updated_at << ")\n";
            if (const std::string problem = modelProblem(c->model_json); !problem.empty())
                std::cout << "  recognition model invalid, not used: " << problem << "\n";
            std::cout << std::fixed << std::setprecision(3);
            for (size_t i = 0; i < c->grips.size(); ++i) {
                const Grip& g = c->grips[i];
                std::cout << "  grip " << i + 1 << ": Gs_m = {x_off " << g.gs.x_off << ", y_off "
                          << g.gs.y_off << ", rz_off " << g.gs.rz_off << ", z_off " << g.gs.z_off
                          << "}, opening " << g.opening_mm << " mm, fingers " << g.fingers.size();
                if (!g.fingers.empty())
                    std::cout << " x " << g.fingers[0].width_mm << " x " << g.fingers[0].height_mm
                              << " mm";
                std::cout << ", margin " << g.safety_margin_mm << " mm, pt.rob "
                          << g.pt_rob.toString(2) << "\n";
            }
            return 0;
        }
        if (verb == "remove") {
            requireArgs(pos, 2, "remove NAME");
            ModelDatabase db = openDatabase(db_path, OpenMode::MustExist);
            if (!db.removeClass(pos[1]))
                throw UsageError("no class '" + pos[1] + "' in " + db_path);
            std::cout << "removed class '" << pos[1] << "'\n";
            return 0;
        }
        if (verb == "export") {
            requireArgs(pos, 3, "export NAME FILE");
            requireDistinctFiles(pos[2], "FILE", db_path, "--db");
            requireNotDirectory(pos[2], "FILE");
            const ModelDatabase db = openDatabase(db_path, OpenMode::ReadOnly);
            if (!db.loadClass(pos[1])) throw UsageError("no class '" + pos[1] + "' in " + db_path);
            ClassExchange::exportClass(db, pos[1], pos[2]);
            std::cout << "exported class '" << pos[1] << "' to " << pos[2] << "\n";
            return 0;
        }
        if (verb == "export-robot") {
            requireArgs(pos, 2, "export-robot NAME --lang vplus|urscript [--out FILE]");
            const RobotLanguage lang = robotLanguage(args.value("--lang"));
            std::optional<std::string> out;
            if (args.has("--out")) {
                out = args.value("--out");
                requireDistinctFiles(*out, "--out", db_path, "--db");
                requireNotDirectory(*out, "--out");
            }
            std::optional<Location> X_base_vis;
            if (args.has("--calib")) {
                if (out) requireDistinctFiles(*out, "--out", args.value("--calib"), "--calib");
                // The vis frame the grips were taught in: the calibrated image's (the rectified
                // view's when the calibration rectifies).
                X_base_vis = CalibratedImages(readCalibration(args.value("--calib")))
                                 .calibration()
                                 .X_base_vis();
            }
            const ModelDatabase db = openDatabase(db_path, OpenMode::ReadOnly);
            const auto c = db.loadClass(pos[1]);
            if (!c) throw UsageError("no class '" + pos[1] + "' in " + db_path);
            if (c->grips.empty()) throw UsageError("class '" + pos[1] + "' has no grip taught");
            const std::string text =
                robotGripDefinitions(*c, lang, X_base_vis, "the model database " + db_path);
            if (!out) {
                std::cout << text;
                return 0;
            }
            writeTextFileAtomically(*out, text, "robot export");
            std::cout << "exported " << c->grips.size() << " grip(s) of class '" << c->name
                      << "' to " << *out << "\n";
            return 0;
        }
        if (verb == "import") {
            requireArgs(pos, 2, "import FILE");
            requireDistinctFiles(db_path, "--db", pos[1], "FILE");
            std::optional<std::string> as;
            if (args.has("--as")) as = className(args.value("--as"));
            // The whole file, its model included, is validated before the database is opened:
            // a refused import creates no database.
            PartClassRecord record = ClassExchange::readClassFile(pos[1], checkModel);
            if (as) {
                validateName(*as, "--as");
                record.name = *as;  // the database renames the model with it
            }
            ModelDatabase db = openDatabase(db_path, OpenMode::CreateIfMissing);
            db.writeClass(record, args.has("--replace") ? IfExists::Replace : IfExists::Fail);
            const std::string name = record.name;
            std::cout << "imported class '" << name << "' from " << pos[1] << "\n";
            return 0;
        }
    } catch (const StoreError& e) {
        throw UsageError(e.what());
    }
    throw UsageError("unknown models verb '" + verb +
                     "' (list, show, remove, export, import, export-robot)");
}

const RegisterCommand reg{{"models",
                           "models list|show NAME|remove NAME|export NAME FILE|import FILE --db DB"
                           " | models export-robot NAME --lang vplus|urscript --db DB "
                           "[--out FILE] [--calib CAL.yml]",
                           {"--replace"},
                           runModels}};

}  // namespace
}  // namespace visguide::cli
