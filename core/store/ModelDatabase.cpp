#include "store/ModelDatabase.h"

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "limits/TextInput.h"
#include "store/GripJson.h"
#include "store/SqliteConnection.h"
#include "store/SqliteTransaction.h"
#include "store/StoreSchema.h"
#include "store/StoreValidation.h"

namespace visguide {

namespace {

const char* const kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

// Refuses, before SQLite touches it, a file that cannot be a SQLite database at all.
void checkSqliteHeader(const std::string& path, long long size) {
    static const char kMagic[16] = "SQLite format 3";  // 15 characters and the NUL
    if (size < 100)
        throw StoreError("'" + path + "' is not a SQLite database: " + std::to_string(size) +
                         " bytes, shorter than a SQLite header (100 bytes)");
    unsigned char h[100] = {};
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(h), sizeof h))
        throw StoreError("cannot read '" + path + "': " + std::strerror(errno));
    if (std::memcmp(h, kMagic, sizeof kMagic) != 0)
        throw StoreError("'" + path +
                         "' is not a SQLite database (its first 16 bytes are not "
                         "the 'SQLite format 3' header)");

    // A truncated file: the header's page count (valid when the change counter at 24 equals the
    // version-valid-for number at 92) promises more than the file holds. With a hot journal
    // next to it the file may legitimately be mid-recovery, and SQLite must see it first.
    auto be32 = [&](int at) {
        return (std::uint32_t(h[at]) << 24) | (std::uint32_t(h[at + 1]) << 16) |
               (std::uint32_t(h[at + 2]) << 8) | std::uint32_t(h[at + 3]);
    };
    const long long pageSize = h[16] == 0 && h[17] == 1 ? 65536 : (h[16] << 8) | h[17];
    const long long pages = be32(28);
    struct stat journal {};
    const bool hotJournal =
        ::stat((path + "-journal").c_str(), &journal) == 0 && journal.st_size > 0;
    if (!hotJournal && be32(24) == be32(92) && pages > 0 && size < pages * pageSize)
        throw StoreError("database '" + path + "' is truncated: its header promises " +
                         std::to_string(pages) + " pages of " + std::to_string(pageSize) +
                         " bytes (" + std::to_string(pages * pageSize) + " bytes), the file has " +
                         std::to_string(size) + " bytes");
}

// The recognition model names itself ({"name": ...}: the finder reports instances under it and
// the planner finds their grips by it), so the class's name is written into it whenever a class
// is stored or renamed: a class renamed, or imported under another name, must not keep finding
// its parts under the old one (issue 12). A model that is not such an object is left as it is.
std::string withModelName(const std::string& model_json, const std::string& name) {
    if (jsonNestingDepth(model_json) > limits::kMaxNestingDepth) return model_json;
    nlohmann::json model = nlohmann::json::parse(model_json, nullptr, false);
    if (!model.is_object()) return model_json;
    const auto it = model.find("name");
    if (it == model.end() || !it->is_string() || it->get<std::string>() == name) return model_json;
    *it = name;
    return model.dump();
}

// A writer killed late in its commit leaves a hot journal; a read-only connection cannot roll it
// back and SQLite then refuses every read. When the file is a VisGuide database (its header's
// application_id) and this process may write it, one read on a read-write connection rolls the
// journal back, as the next writer would have: the file is then exactly as before the write.
// (A journal that belongs to a live writer is not hot; SQLite then only waits for, or reads
// past, the writer.)
void recoverHotJournal(const std::string& path) {
    struct stat journal {};
    if (::stat((path + "-journal").c_str(), &journal) != 0 || journal.st_size == 0) return;
    if (::access(path.c_str(), W_OK) != 0) return;
    unsigned char h[72] = {};
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return;
    const std::uint32_t appId = (std::uint32_t(h[68]) << 24) | (std::uint32_t(h[69]) << 16) |
                                (std::uint32_t(h[70]) << 8) | std::uint32_t(h[71]);
    if (appId != static_cast<std::uint32_t>(ModelDatabase::kApplicationId)) return;
    SqliteConnection rw(path, SQLITE_OPEN_READWRITE);
    sqlite3_busy_timeout(rw.handle(), 5000);
    try {
        rw.queryInt("SELECT count(*) FROM sqlite_master");
    } catch (const StoreBusyError&) {
        throw;
    } catch (const StoreError&) {
        // Left to the read-only open, which says what is wrong.
    }
}

std::string classWhere(const std::string& className, std::size_t number) {
    return "class '" + className + "' grip " + std::to_string(number);
}

}  // namespace

ModelDatabase ModelDatabase::open(const std::string& path, OpenMode mode) {
    if (path.empty()) throw StoreError("database path is empty");
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    bool fresh = false;
    if (!exists) {
        if (mode != OpenMode::CreateIfMissing)
            throw StoreError("database '" + path + "' does not exist");
        fresh = true;
    } else if (!S_ISREG(st.st_mode)) {
        throw StoreError("database '" + path + "' is not a regular file");
    } else if (st.st_size == 0) {
        // An empty file holds nothing to lose (SQLite itself reads it as an empty database).
        if (mode != OpenMode::CreateIfMissing)
            throw StoreError("database '" + path +
                             "' is an empty file (0 bytes), not a VisGuide "
                             "model database");
        fresh = true;
    } else {
        checkSqliteHeader(path, st.st_size);
        if (mode == OpenMode::ReadOnly) recoverHotJournal(path);
    }
    const bool readOnly =
        mode == OpenMode::ReadOnly || (exists && ::access(path.c_str(), W_OK) != 0);
    if (fresh && readOnly)
        throw StoreError("database '" + path + "' is empty and not writable; cannot create it");

    const int flags =
        readOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | (fresh ? SQLITE_OPEN_CREATE : 0);
    auto db = std::make_unique<SqliteConnection>(path, flags);
    // Another process writing (the Studio while the CLI teaches) is waited for, not an error.
    sqlite3_busy_timeout(db->handle(), 5000);
    // Nothing, not even a per-connection pragma, runs before an existing file is known to be ours.
    const int version = fresh ? 0 : StoreSchema::check(*db);
    db->exec("PRAGMA foreign_keys = ON");
    if (!readOnly) {
        db->exec("PRAGMA synchronous = FULL");
        db->exec("PRAGMA journal_mode = DELETE");
    }
    if (fresh) {
        StoreSchema::create(*db);
    } else if (version < kSchemaVersion) {
        if (readOnly)
            throw StoreError("database '" + path + "' has schema version " +
                             std::to_string(version) + " and needs an upgrade to " +
                             std::to_string(kSchemaVersion) + ", but it is opened read-only");
        StoreSchema::migrate(*db, version);
    }
    return ModelDatabase(std::move(db), path, readOnly);
}

ModelDatabase::ModelDatabase(std::unique_ptr<SqliteConnection> db, std::string path, bool readOnly)
    : db_(std::move(db)), path_(std::move(path)), readOnly_(readOnly) {}

ModelDatabase::ModelDatabase(ModelDatabase&&) noexcept = default;
ModelDatabase& ModelDatabase::operator=(ModelDatabase&&) noexcept = default;
ModelDatabase::~ModelDatabase() = default;

int ModelDatabase::schemaVersion() const { return StoreSchema::version(*db_); }

void ModelDatabase::requireWritable(const char* operation) const {
    if (readOnly_)
        throw StoreError("database '" + path_ + "' is open read-only: cannot " + operation);
}

void ModelDatabase::step(const char* name) const {
    // Every write statement must sit inside its BEGIN IMMEDIATE ... COMMIT: one that ran in
    // autocommit mode is already durable and cannot be rolled back, so a crash or failure later
    // in the same write would leave it half done. Say so loudly rather than lose atomicity.
    if (sqlite3_get_autocommit(db_->handle()) != 0)
        throw StoreError("database '" + path_ + "': internal error: write step '" + name +
                         "' ran outside a transaction (it is committed and cannot be rolled back)");
    if (hook_) hook_(name);
}

std::optional<long long> ModelDatabase::findClassId(const std::string& name) const {
    SqliteStatement s = db_->prepare("SELECT id FROM classes WHERE name = ?");
    s.bind(1, name);
    if (!s.step()) return std::nullopt;
    return s.columnInt(0);
}

long long ModelDatabase::classId(const std::string& name) const {
    validateName(name, "class name");
    const auto id = findClassId(name);
    if (!id) throw StoreError("database '" + path_ + "' has no class '" + name + "'");
    return *id;
}

void ModelDatabase::touchClass(long long id) {
    db_->prepare(std::string("UPDATE classes SET updated_at = ") + kNow + " WHERE id = ?")
        .bind(1, id)
        .run();
    step("classes.touch");
}

void ModelDatabase::insertGrips(long long id, const std::string& className,
                                const std::vector<Grip>& grips, int firstNumber) {
    SqliteStatement s = db_->prepare(
        "INSERT INTO grips (class_id, position, x_off, y_off, rz_off, z_off, teach_model_angle_deg,"
        " opening_mm, fingers, safety_margin_mm, viewing, rob_x, rob_y, rob_z, rob_yaw, rob_pitch,"
        " rob_roll, note) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    int number = firstNumber;
    for (const Grip& g : grips) {
        const LocationTuple t = g.pt_rob.decompose();
        s.bind(1, id).bind(2, number).bind(3, g.gs.x_off).bind(4, g.gs.y_off).bind(5, g.gs.rz_off);
        s.bind(6, g.gs.z_off).bind(7, g.gs.teach_model_angle_deg).bind(8, g.opening_mm);
        s.bind(9, fingersToJson(g.fingers).dump()).bind(10, g.safety_margin_mm);
        s.bind(11, viewingName(g.viewing)).bind(12, t.x).bind(13, t.y).bind(14, t.z);
        s.bind(15, t.yaw).bind(16, t.pitch).bind(17, t.roll).bind(18, g.note);
        try {
            s.run();
        } catch (const StoreError& e) {
            throw StoreError(classWhere(className, static_cast<std::size_t>(number)) +
                             " not saved: " + e.what());
        }
        step("grips.insert");
        ++number;
    }
}

std::vector<Grip> ModelDatabase::loadGrips(long long id, const std::string& className) const {
    SqliteStatement s = db_->prepare(
        "SELECT position, x_off, y_off, rz_off, z_off, teach_model_angle_deg, opening_mm, fingers,"
        " safety_margin_mm, viewing, rob_x, rob_y, rob_z, rob_yaw, rob_pitch, rob_roll, note"
        " FROM grips WHERE class_id = ? ORDER BY position");
    s.bind(1, id);
    std::vector<Grip> grips;
    while (s.step()) {
        const auto number = static_cast<std::size_t>(s.columnInt(0));
        const std::string where = "database '" + path_ + "' " + classWhere(className, number);
        if (number != grips.size() + 1)
            throw StoreError(where + ": grip numbers are not consecutive (expected " +
                             std::to_string(grips.size() + 1) + ")");
        // A REAL column holds whatever was written to it: text that is not a number stays text
        // (and would read as 0), NULL reads as 0. Every value is checked as an import is.
        static const char* const kColumns[] = {"position",   "x_off",   "y_off",
                                               "rz_off",     "z_off",   "teach_model_angle_deg",
                                               "opening_mm", "fingers", "safety_margin_mm",
                                               "viewing",    "rob_x",   "rob_y",
                                               "rob_z",      "rob_yaw", "rob_pitch",
                                               "rob_roll"};
        const auto real = [&](int column) {
            if (!s.columnIsNumber(column))
                throw StoreError(where + ": " + kColumns[column] + " is stored as " +
                                 (s.columnIsNull(column) ? "NULL" : "text") + ", not a number");
            return s.columnDouble(column);
        };
        Grip g;
        g.gs.x_off = real(1);
        g.gs.y_off = real(2);
        g.gs.rz_off = real(3);
        g.gs.z_off = real(4);
        g.gs.teach_model_angle_deg = real(5);
        g.opening_mm = real(6);
        const std::string fingers_text = s.columnText(7);
        if (jsonNestingDepth(fingers_text) > 2)
            throw StoreError(where + ": fingers is not a list of finger sizes");
        nlohmann::json fingers = nlohmann::json::parse(fingers_text, nullptr, false);
        g.fingers = fingersFromJson(fingers, where + " fingers");
        g.safety_margin_mm = real(8);
        g.viewing = viewingFromName(s.columnText(9), where + " viewing");
        g.pt_rob = Location::trans(real(10), real(11), real(12), real(13), real(14), real(15));
        g.note = s.columnText(16);
        validateGrip(g, where);
        grips.push_back(std::move(g));
    }
    return grips;
}

void ModelDatabase::writeClassInTransaction(const PartClassRecord& r, bool replaceGrips) {
    db_->prepare(std::string("INSERT INTO classes (name, model_json, notes, created_at, updated_at)"
                             " VALUES (?, ?, ?, ") +
                 kNow + ", " + kNow +
                 ")"
                 " ON CONFLICT (name) DO UPDATE SET model_json = excluded.model_json,"
                 " notes = excluded.notes, updated_at = excluded.updated_at")
        .bind(1, r.name)
        .bind(2, withModelName(r.model_json, r.name))
        .bind(3, r.notes)
        .run();
    step("classes.upsert");
    if (!replaceGrips) return;
    const long long id = *findClassId(r.name);
    db_->prepare("DELETE FROM grips WHERE class_id = ?").bind(1, id).run();
    step("grips.delete");
    insertGrips(id, r.name, r.grips, 1);
}

namespace {

void validateRecord(const PartClassRecord& r) {
    validateName(r.name, "class name");
    if (r.model_json.empty()) throw StoreError("class '" + r.name + "': model_json is empty");
    for (std::size_t i = 0; i < r.grips.size(); ++i)
        validateGrip(r.grips[i], classWhere(r.name, i + 1));
}

}  // namespace

void ModelDatabase::saveClass(const PartClassRecord& r) {
    requireWritable("save a class");
    validateRecord(r);
    SqliteTransaction tx(*db_);
    writeClassInTransaction(r, !r.grips.empty());
    tx.commit();
}

void ModelDatabase::writeClass(const PartClassRecord& r, IfExists ifExists) {
    requireWritable("write a class");
    validateRecord(r);
    SqliteTransaction tx(*db_);
    if (ifExists == IfExists::Fail && findClassId(r.name))
        throw StoreError("database '" + path_ + "' already has a class '" + r.name + "'");
    writeClassInTransaction(r, true);
    tx.commit();
}

int ModelDatabase::appendGrip(const std::string& className, const Grip& grip) {
    requireWritable("append a grip");
    SqliteTransaction tx(*db_);
    const long long id = classId(className);
    SqliteStatement count =
        db_->prepare("SELECT coalesce(max(position), 0) FROM grips WHERE class_id = ?");
    count.bind(1, id);
    count.step();
    const int next = static_cast<int>(count.columnInt(0)) + 1;
    validateGrip(grip, classWhere(className, static_cast<std::size_t>(next)));
    insertGrips(id, className, {grip}, next);
    touchClass(id);
    tx.commit();
    return next;
}

void ModelDatabase::replaceGrips(const std::string& className, const std::vector<Grip>& grips) {
    requireWritable("replace grips");
    for (std::size_t i = 0; i < grips.size(); ++i)
        validateGrip(grips[i], classWhere(className, i + 1));
    SqliteTransaction tx(*db_);
    const long long id = classId(className);
    db_->prepare("DELETE FROM grips WHERE class_id = ?").bind(1, id).run();
    step("grips.delete");
    insertGrips(id, className, grips, 1);
    touchClass(id);
    tx.commit();
}

void ModelDatabase::removeGrip(const std::string& className, int number) {
    requireWritable("remove a grip");
    SqliteTransaction tx(*db_);
    const long long id = classId(className);
    std::vector<Grip> grips = loadGrips(id, className);
    if (number < 1 || static_cast<std::size_t>(number) > grips.size())
        throw StoreError("class '" + className + "' has no grip " + std::to_string(number) +
                         " (it has " + std::to_string(grips.size()) + ")");
    grips.erase(grips.begin() + (number - 1));
    // Rewriting the rest keeps the numbers 1..k without a window where two grips share one.
    db_->prepare("DELETE FROM grips WHERE class_id = ?").bind(1, id).run();
    step("grips.delete");
    insertGrips(id, className, grips, 1);
    touchClass(id);
    tx.commit();
}

bool ModelDatabase::removeClass(const std::string& name) {
    requireWritable("remove a class");
    validateName(name, "class name");
    SqliteTransaction tx(*db_);
    db_->prepare("DELETE FROM classes WHERE name = ?").bind(1, name).run();
    const bool removed = db_->changes() > 0;
    step("classes.delete");
    tx.commit();
    return removed;
}

void ModelDatabase::renameClass(const std::string& from, const std::string& to) {
    requireWritable("rename a class");
    validateName(to, "new class name");
    SqliteTransaction tx(*db_);
    const long long id = classId(from);
    if (from == to) return;
    if (findClassId(to))
        throw StoreError("cannot rename class '" + from + "' to '" + to + "': database '" + path_ +
                         "' already has a class '" + to + "'");
    std::string model_json;
    {
        SqliteStatement s = db_->prepare("SELECT model_json FROM classes WHERE id = ?");
        s.bind(1, id);
        if (s.step()) model_json = s.columnText(0);
    }
    db_->prepare(std::string("UPDATE classes SET name = ?, model_json = ?, updated_at = ") + kNow +
                 " WHERE id = ?")
        .bind(1, to)
        .bind(2, withModelName(model_json, to))
        .bind(3, id)
        .run();
    step("classes.rename");
    tx.commit();
}

std::vector<std::string> ModelDatabase::classNames() const {
    SqliteStatement s = db_->prepare("SELECT name FROM classes ORDER BY name");
    std::vector<std::string> names;
    while (s.step()) names.push_back(s.columnText(0));
    return names;
}

std::optional<PartClassRecord> ModelDatabase::loadClass(const std::string& name) const {
    validateName(name, "class name");
    SqliteStatement s = db_->prepare(
        "SELECT id, name, model_json, notes, created_at, updated_at FROM classes WHERE name = ?");
    s.bind(1, name);
    if (!s.step()) return std::nullopt;
    PartClassRecord r;
    r.name = s.columnText(1);
    r.model_json = s.columnText(2);
    r.notes = s.columnText(3);
    r.created_at = s.columnText(4);
    r.updated_at = s.columnText(5);
    r.grips = loadGrips(s.columnInt(0), r.name);
    return r;
}

std::vector<PartClassRecord> ModelDatabase::loadAll() const {
    // One read transaction, so that a concurrent writer cannot show us half of its change.
    db_->exec("BEGIN");
    try {
        std::vector<PartClassRecord> all;
        for (const std::string& name : classNames()) all.push_back(*loadClass(name));
        db_->exec("COMMIT");
        return all;
    } catch (...) {
        sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

void ModelDatabase::saveCalibration(const std::string& name, const std::string& yaml) {
    requireWritable("save a calibration");
    validateName(name, "calibration name");
    if (yaml.empty()) throw StoreError("calibration '" + name + "': YAML text is empty");
    SqliteTransaction tx(*db_);
    db_->prepare(std::string("INSERT INTO calibrations (name, yaml, updated_at) VALUES (?, ?, ") +
                 kNow +
                 ") ON CONFLICT (name) DO UPDATE SET yaml = excluded.yaml, updated_at = "
                 "excluded.updated_at")
        .bind(1, name)
        .bind(2, yaml)
        .run();
    step("calibrations.upsert");
    tx.commit();
}

std::optional<std::string> ModelDatabase::calibrationYaml(const std::string& name) const {
    validateName(name, "calibration name");
    SqliteStatement s = db_->prepare("SELECT yaml FROM calibrations WHERE name = ?");
    s.bind(1, name);
    if (!s.step()) return std::nullopt;
    return s.columnText(0);
}

std::vector<std::string> ModelDatabase::calibrationNames() const {
    SqliteStatement s = db_->prepare("SELECT name FROM calibrations ORDER BY name");
    std::vector<std::string> names;
    while (s.step()) names.push_back(s.columnText(0));
    return names;
}

bool ModelDatabase::removeCalibration(const std::string& name) {
    requireWritable("remove a calibration");
    validateName(name, "calibration name");
    SqliteTransaction tx(*db_);
    db_->prepare("DELETE FROM calibrations WHERE name = ?").bind(1, name).run();
    const bool removed = db_->changes() > 0;
    step("calibrations.delete");
    tx.commit();
    return removed;
}

}  // namespace visguide
