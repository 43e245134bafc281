#pragma once
// RAII ownership of one prepared sqlite3 statement. Bind indices are 1-based, columns 0-based,
// as in SQLite's C API.
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace visguide {

class SqliteStatement {
  public:
    SqliteStatement(sqlite3* db, const std::string& sql, const std::string& dbPath);
    ~SqliteStatement();
    SqliteStatement(SqliteStatement&& other) noexcept;
    SqliteStatement& operator=(SqliteStatement&& other) noexcept;
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    SqliteStatement& bind(int index, double value);
    SqliteStatement& bind(int index, long long value);
    SqliteStatement& bind(int index, int value) {
        return bind(index, static_cast<long long>(value));
    }
    SqliteStatement& bind(int index, const std::string& value);

    // One step: true while a row is available, false when done. Throws StoreError on failure
    // (constraint violations included).
    bool step();
    // Steps a statement that returns no rows, then resets it for another use.
    void run();
    void reset();

    double columnDouble(int column) const;
    long long columnInt(int column) const;
    std::string columnText(int column) const;
    bool columnIsNull(int column) const;
    // True for an INTEGER or REAL value (a REAL column may still hold text: SQLite keeps text
    // that does not look like a number as text, and columnDouble() would read it as 0).
    bool columnIsNumber(int column) const;

  private:
    void check(int rc, const char* what) const;

    sqlite3* db_ = nullptr;
    sqlite3_stmt* stmt_ = nullptr;
    std::string sql_;
    std::string dbPath_;
};

}  // namespace visguide
