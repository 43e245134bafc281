#include "store/SqliteStatement.h"

#include <sqlite3.h>

#include <utility>

#include "store/StoreError.h"

namespace visguide {

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& sql, const std::string& dbPath)
    : db_(db), sql_(sql), dbPath_(dbPath) {
    const int rc =
        sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size() + 1), &stmt_, nullptr);
    if (rc != SQLITE_OK) {
        const std::string msg = sqlite3_errmsg(db_);
        sqlite3_finalize(stmt_);
        stmt_ = nullptr;
        throwIfBusy(rc, dbPath_, "reading its schema");
        throw StoreError("database '" + dbPath_ + "': cannot prepare '" + sql_ + "': " + msg);
    }
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_),
      stmt_(std::exchange(other.stmt_, nullptr)),
      sql_(std::move(other.sql_)),
      dbPath_(std::move(other.dbPath_)) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
    if (this != &other) {
        sqlite3_finalize(stmt_);
        db_ = other.db_;
        stmt_ = std::exchange(other.stmt_, nullptr);
        sql_ = std::move(other.sql_);
        dbPath_ = std::move(other.dbPath_);
    }
    return *this;
}

void SqliteStatement::check(int rc, const char* what) const {
    if (rc != SQLITE_OK)
        throw StoreError("database '" + dbPath_ + "': " + what + " failed in '" + sql_ +
                         "': " + sqlite3_errmsg(db_));
}

SqliteStatement& SqliteStatement::bind(int index, double value) {
    check(sqlite3_bind_double(stmt_, index, value), "bind");
    return *this;
}

SqliteStatement& SqliteStatement::bind(int index, long long value) {
    check(sqlite3_bind_int64(stmt_, index, value), "bind");
    return *this;
}

SqliteStatement& SqliteStatement::bind(int index, const std::string& value) {
    check(sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                            SQLITE_TRANSIENT),
          "bind");
    return *this;
}

bool SqliteStatement::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    // The statement must be reset before the connection can roll back cleanly.
    const std::string msg = sqlite3_errmsg(db_);
    sqlite3_reset(stmt_);
    throwIfBusy(rc, dbPath_, "'" + sql_ + "'");
    throw StoreError("database '" + dbPath_ + "': '" + sql_ + "' failed: " + msg);
}

void SqliteStatement::run() {
    while (step()) {
    }
    reset();
}

void SqliteStatement::reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

double SqliteStatement::columnDouble(int column) const {
    return sqlite3_column_double(stmt_, column);
}

long long SqliteStatement::columnInt(int column) const {
    return sqlite3_column_int64(stmt_, column);
}

std::string SqliteStatement::columnText(int column) const {
    const auto* text = sqlite3_column_text(stmt_, column);
    const int bytes = sqlite3_column_bytes(stmt_, column);
    return text ? std::string(reinterpret_cast<const char*>(text), static_cast<size_t>(bytes))
                : std::string();
}

bool SqliteStatement::columnIsNumber(int column) const {
    const int type = sqlite3_column_type(stmt_, column);
    return type == SQLITE_INTEGER || type == SQLITE_FLOAT;
}

bool SqliteStatement::columnIsNull(int column) const {
    return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

}  // namespace visguide
