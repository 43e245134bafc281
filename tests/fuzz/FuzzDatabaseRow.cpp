// libFuzzer target: a model database whose rows were written by anything but VisGuide (a hand
// edit in the sqlite3 shell, another program, a damaged page), read as every command reads it:
// ModelDatabase::open (read-only), classNames, loadClass and loadAll, then the classes installed
// by the planner and located on a small fixed image (`visguide locate`). The fuzzer's bytes are
// the rows, as text; SQLite's column affinity turns text that looks like a number into one, as
// the sqlite3 shell would, and the table's CHECK constraints are switched off for the write, as
// a hostile editor could:
//   line 1          the class's name
//   line 2          its model_json (one line)
//   lines 3, 4, ... one grip row each, columns separated by tabs, in the grips table's order:
//                   position, x_off, y_off, rz_off, z_off, teach_model_angle_deg, opening_mm,
//                   fingers, safety_margin_mm, viewing, rob_x .. rob_roll, note
// A row the reader refuses is a StoreError (`models list` shows it as invalid; exit 2); a class
// the planner refuses is an std::invalid_argument. Anything else thrown, a crash, a hang, or a
// grip that loads with a value the validation forbids is a finding.
#include <sqlite3.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "FuzzSupport.h"
#include "picking/PickPlanner.h"
#include "store/ModelDatabase.h"

using namespace visguide;

namespace {

constexpr int kGripColumns = 18;  // position .. note, class_id left out
constexpr int kMaxGrips = 64;

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator)) parts.push_back(part);
    return parts;
}

// An empty VisGuide database, made once by VisGuide itself; every input starts from a copy.
const std::string& emptyDatabase() {
    static const std::string path = [] {
        const std::string p = fuzz::writeInput("", "empty.db");
        std::filesystem::remove(p);
        (void)ModelDatabase::open(p, OpenMode::CreateIfMissing);
        return p;
    }();
    return path;
}

void exec(sqlite3* db, const char* sql) {
    if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) std::abort();
}

// Writes the input's rows behind VisGuide's back. False when SQLite itself refuses them (a
// NOT NULL or UNIQUE violation): such a file cannot exist, so there is nothing to read.
bool writeRows(const std::string& path, const std::vector<std::string>& lines) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
        std::abort();
    exec(db, "PRAGMA ignore_check_constraints = ON");
    exec(db, "PRAGMA synchronous = OFF");
    exec(db, "BEGIN");
    bool ok = true;
    sqlite3_stmt* cls = nullptr;
    sqlite3_prepare_v2(db,
                       "INSERT INTO classes (id, name, model_json, created_at, updated_at)"
                       " VALUES (1, ?, ?, '2026-01-01T00:00:00Z', '2026-01-01T00:00:00Z')",
                       -1, &cls, nullptr);
    sqlite3_bind_text(cls, 1, lines[0].data(), static_cast<int>(lines[0].size()), SQLITE_TRANSIENT);
    sqlite3_bind_text(cls, 2, lines[1].data(), static_cast<int>(lines[1].size()), SQLITE_TRANSIENT);
    ok = sqlite3_step(cls) == SQLITE_DONE;
    sqlite3_finalize(cls);
    sqlite3_stmt* grip = nullptr;
    sqlite3_prepare_v2(db,
                       "INSERT INTO grips (class_id, position, x_off, y_off, rz_off, z_off,"
                       " teach_model_angle_deg, opening_mm, fingers, safety_margin_mm, viewing,"
                       " rob_x, rob_y, rob_z, rob_yaw, rob_pitch, rob_roll, note)"
                       " VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                       -1, &grip, nullptr);
    for (std::size_t i = 2; ok && i < lines.size() && i < 2 + kMaxGrips; ++i) {
        const std::vector<std::string> columns = split(lines[i], '\t');
        sqlite3_reset(grip);
        for (int c = 0; c < kGripColumns; ++c) {
            const std::string value = c < static_cast<int>(columns.size()) ? columns[c] : "";
            sqlite3_bind_text(grip, c + 1, value.data(), static_cast<int>(value.size()),
                              SQLITE_TRANSIENT);
        }
        ok = sqlite3_step(grip) == SQLITE_DONE;
    }
    sqlite3_finalize(grip);
    exec(db, ok ? "COMMIT" : "ROLLBACK");
    sqlite3_close(db);
    return ok;
}

bool finite(const Grip& g) {
    const double values[] = {
        g.gs.x_off,   g.gs.y_off,        g.gs.rz_off, g.gs.z_off, g.gs.teach_model_angle_deg,
        g.opening_mm, g.safety_margin_mm};
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return g.opening_mm >= 0 && g.safety_margin_mm >= 0 && g.fingers.size() == 2 &&
           g.pt_rob.isometry().matrix().allFinite();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> lines = split(fuzz::bytesOf(data, size), '\n');
    if (lines.size() < 2) return 0;
    const std::string path = fuzz::writeInput("", "rows.db");
    std::filesystem::copy_file(emptyDatabase(), path,
                               std::filesystem::copy_options::overwrite_existing);
    if (!writeRows(path, lines)) return 0;

    std::vector<PartClassRecord> classes;
    try {
        const ModelDatabase db = ModelDatabase::open(path, OpenMode::ReadOnly);
        for (const std::string& name : db.classNames()) (void)db.loadClass(name);
        classes = db.loadAll();
    } catch (const StoreError&) {
        return 0;
    }
    for (const PartClassRecord& c : classes)
        for (const Grip& g : c.grips)
            if (!finite(g)) std::abort();  // loaded although the validation forbids it
    try {
        const PickPlanner planner(fuzz::smallCoinCalibration(), classes);
        (void)planner.plan(fuzz::smallCoinImage());
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
