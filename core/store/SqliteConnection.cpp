#include "store/SqliteConnection.h"

#include <sqlite3.h>

#include <utility>

#include "store/StoreError.h"

namespace visguide {

void throwIfBusy(int rc, const std::string& path, const std::string& what) {
    const int primary = rc & 0xff;
    if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED)
        throw StoreBusyError("database '" + path +
                             "' is locked (busy): another process is using it; " + what +
                             " waited 5 s, try again when it is done");
}

SqliteConnection::SqliteConnection(const std::string& path, int flags) : path_(path) {
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
        sqlite3_close(db_);
        db_ = nullptr;
        throw StoreError("cannot open database '" + path + "': " + msg);
    }
    sqlite3_extended_result_codes(db_, 1);
}

SqliteConnection::~SqliteConnection() { sqlite3_close(db_); }

SqliteConnection::SqliteConnection(SqliteConnection&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(std::move(other.path_)) {}

SqliteConnection& SqliteConnection::operator=(SqliteConnection&& other) noexcept {
    if (this != &other) {
        sqlite3_close(db_);
        db_ = std::exchange(other.db_, nullptr);
        path_ = std::move(other.path_);
    }
    return *this;
}

void SqliteConnection::exec(const std::string& sql) {
    char* err = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
    if (rc != SQLITE_OK) {
        const std::string msg = err ? err : sqlite3_errstr(rc);
        sqlite3_free(err);
        throwIfBusy(sqlite3_extended_errcode(db_), path_, "'" + sql + "'");
        throw StoreError("database '" + path_ + "': '" + sql + "' failed: " + msg);
    }
}

SqliteStatement SqliteConnection::prepare(const std::string& sql) {
    return SqliteStatement(db_, sql, path_);
}

long long SqliteConnection::queryInt(const std::string& sql) {
    SqliteStatement s = prepare(sql);
    if (!s.step()) throw StoreError("database '" + path_ + "': '" + sql + "' returned no row");
    return s.columnInt(0);
}

long long SqliteConnection::lastInsertRowid() const { return sqlite3_last_insert_rowid(db_); }

int SqliteConnection::changes() const { return sqlite3_changes(db_); }

}  // namespace visguide
