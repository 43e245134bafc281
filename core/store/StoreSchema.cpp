#include "store/StoreSchema.h"

#include <sqlite3.h>
#include <sys/stat.h>

#include <cstdio>
#include <functional>
#include <vector>

#include "store/ModelDatabase.h"
#include "store/SqliteConnection.h"
#include "store/SqliteTransaction.h"
#include "store/StoreError.h"

namespace visguide {

namespace {

const char* const kFormat = "visguide-models";

// kMigrations[v] takes a database from schema version v to v + 1. Version 0 is a database
// whose meta table exists but holds no model tables yet: creating a new database runs every
// step, so creation and upgrade share one code path. Add a step here for every new version.
const std::vector<std::function<void(SqliteConnection&)>>& migrations() {
    static const std::vector<std::function<void(SqliteConnection&)>> steps = {
        [](SqliteConnection& db) {
            db.exec(R"SQL(
CREATE TABLE calibrations (
  name       TEXT PRIMARY KEY NOT NULL,
  yaml       TEXT NOT NULL,
  updated_at TEXT NOT NULL);
CREATE TABLE classes (
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL UNIQUE,
  model_json TEXT NOT NULL,
  notes      TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL,
  updated_at TEXT NOT NULL);
CREATE TABLE grips (
  class_id   INTEGER NOT NULL REFERENCES classes(id) ON DELETE CASCADE,
  position   INTEGER NOT NULL CHECK (position >= 1),
  x_off      REAL NOT NULL,
  y_off      REAL NOT NULL,
  rz_off     REAL NOT NULL,
  z_off      REAL NOT NULL,
  teach_model_angle_deg REAL NOT NULL,
  opening_mm REAL NOT NULL CHECK (opening_mm >= 0),
  fingers    TEXT NOT NULL CHECK (json_valid(fingers)),
  safety_margin_mm REAL NOT NULL CHECK (safety_margin_mm >= 0),
  viewing    TEXT NOT NULL CHECK (viewing IN ('outside-is-not-clear', 'outside-is-clear')),
  rob_x REAL NOT NULL, rob_y REAL NOT NULL, rob_z REAL NOT NULL,
  rob_yaw REAL NOT NULL, rob_pitch REAL NOT NULL, rob_roll REAL NOT NULL,
  note       TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (class_id, position));
)SQL");
        },
    };
    return steps;
}

void setVersion(SqliteConnection& db, int version) {
    db.exec("PRAGMA user_version = " + std::to_string(version));
    db.prepare("UPDATE meta SET value = ? WHERE key = 'schema_version'")
        .bind(1, std::to_string(version))
        .run();
}

std::string hex(long long v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%08llX", static_cast<unsigned long long>(v) & 0xFFFFFFFFull);
    return buf;
}

std::string tableList(SqliteConnection& db) {
    SqliteStatement s =
        db.prepare("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
    std::string list;
    while (s.step()) list += (list.empty() ? "" : ", ") + s.columnText(0);
    return list.empty() ? "none" : list;
}

}  // namespace

void StoreSchema::migrate(SqliteConnection& db, int from) {
    SqliteTransaction tx(db);
    for (int v = from; v < ModelDatabase::kSchemaVersion; ++v) {
        migrations().at(static_cast<std::size_t>(v))(db);
        setVersion(db, v + 1);
    }
    tx.commit();
}

int StoreSchema::version(SqliteConnection& db) {
    return static_cast<int>(db.queryInt("PRAGMA user_version"));
}

void StoreSchema::create(SqliteConnection& db) {
    static_assert(ModelDatabase::kSchemaVersion >= 1, "schema version starts at 1");
    {
        SqliteTransaction tx(db);
        db.exec("PRAGMA application_id = " + std::to_string(ModelDatabase::kApplicationId));
        db.exec("CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL)");
        db.prepare("INSERT INTO meta (key, value) VALUES ('format', ?), ('schema_version', '0')")
            .bind(1, std::string(kFormat))
            .run();
        tx.commit();
    }
    migrate(db, 0);
}

int StoreSchema::check(SqliteConnection& db) {
    const std::string& path = db.path();
    // The first read: on a writable connection this also rolls back a hot journal left by a
    // crash, and it is where SQLite notices a file that is not a database at all.
    long long tables = 0;
    try {
        tables = db.queryInt("SELECT count(*) FROM sqlite_master");
    } catch (const StoreBusyError&) {
        throw;  // locked by another process: nothing is wrong with the file
    } catch (const StoreError& e) {
        if (sqlite3_extended_errcode(db.handle()) == SQLITE_READONLY_ROLLBACK)
            throw StoreError("database '" + path +
                             "' has a hot journal (a write was interrupted) that this read-only "
                             "open cannot roll back: open it once with write access to recover it");
        throw StoreError("'" + path + "' is a damaged SQLite database (" + e.what() + ")");
    }

    // A truncated file can still have an intact first page; its header then promises more pages
    // than the file holds.
    const long long pageSize = db.queryInt("PRAGMA page_size");
    const long long pageCount = db.queryInt("PRAGMA page_count");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && st.st_size < pageSize * pageCount)
        throw StoreError("database '" + path + "' is truncated: its header promises " +
                         std::to_string(pageCount) + " pages of " + std::to_string(pageSize) +
                         " bytes (" + std::to_string(pageSize * pageCount) +
                         " bytes), the file has " + std::to_string(st.st_size) + " bytes");

    std::string check;
    try {
        SqliteStatement s = db.prepare("PRAGMA quick_check(5)");
        while (s.step()) check += (check.empty() ? "" : "; ") + s.columnText(0);
    } catch (const StoreBusyError&) {
        throw;
    } catch (const StoreError& e) {
        check = e.what();
    }
    if (check != "ok")
        throw StoreError("database '" + path + "' is corrupt (PRAGMA quick_check: " + check + ")");

    const long long appId = db.queryInt("PRAGMA application_id");
    const bool hasMeta =
        db.queryInt("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'") ==
        1;
    std::string format, metaVersion;
    if (hasMeta) {
        SqliteStatement s =
            db.prepare("SELECT key, value FROM meta WHERE key IN ('format', 'schema_version')");
        while (s.step()) (s.columnText(0) == "format" ? format : metaVersion) = s.columnText(1);
    }
    if (appId != ModelDatabase::kApplicationId || format != kFormat)
        throw StoreError("'" + path + "' is a SQLite database but not a VisGuide model database " +
                         "(application_id " + hex(appId) + ", expected " +
                         hex(ModelDatabase::kApplicationId) + "; " + std::to_string(tables) +
                         " schema objects, tables: " + tableList(db) + ")");

    const int version = StoreSchema::version(db);
    if (metaVersion != std::to_string(version))
        throw StoreError("database '" + path + "' is inconsistent: PRAGMA user_version is " +
                         std::to_string(version) + " but meta.schema_version is '" + metaVersion +
                         "'");
    if (version > ModelDatabase::kSchemaVersion)
        throw StoreError("database '" + path + "' has schema version " + std::to_string(version) +
                         ", newer than this build of VisGuide reads (" +
                         std::to_string(ModelDatabase::kSchemaVersion) +
                         "); it was left unchanged, open it with a newer VisGuide");
    if (version < 0)
        throw StoreError("database '" + path + "' has an invalid schema version " +
                         std::to_string(version));
    return version;
}

}  // namespace visguide
