#pragma once
#include <stdexcept>
#include <string>

namespace visguide {

// Every failure of the model database and of class export/import: the message names the file,
// the class or the field that is wrong, and how.
class StoreError : public std::runtime_error {
  public:
    explicit StoreError(const std::string& what) : std::runtime_error(what) {}
};

// The database is locked by another connection (a writer, or a reader holding it) for longer
// than the busy timeout: nothing is wrong with the file, try again later.
class StoreBusyError : public StoreError {
  public:
    using StoreError::StoreError;
};

// Throws StoreBusyError when `rc` (an extended SQLite result code) is SQLITE_BUSY or
// SQLITE_LOCKED; `path` and `what` make its message.
void throwIfBusy(int rc, const std::string& path, const std::string& what);

}  // namespace visguide
