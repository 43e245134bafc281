visguide_add_core_module(store
  SOURCES
    AtomicFile.cpp
    ClassExchange.cpp
    GripJson.cpp
    ModelDatabase.cpp
    SqliteConnection.cpp
    SqliteStatement.cpp
    SqliteTransaction.cpp
    StoreSchema.cpp
    StoreValidation.cpp
  DEPENDS visguide::geometry visguide::limits SQLite::SQLite3 nlohmann_json::nlohmann_json)
