#pragma once
// Export and import of one part class as a readable JSON file, to move a trained class between
// cells:
//   {"format": "visguide-class", "version": 1, "name": ..., "notes": ..., "model": <the
//    recognition model as JSON, or a string when it is not JSON>, "grips": [gripToJson...]}
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "store/ModelDatabase.h"

namespace visguide {

enum class ImportPolicy { FailIfExists, Replace };

class ClassExchange {
  public:
    static constexpr int kVersion = 1;

    static nlohmann::json toJson(const PartClassRecord& record);
    // Validates the whole document; `source` names it in messages. Throws StoreError.
    static PartClassRecord fromJson(const nlohmann::json& doc, const std::string& source);

    // Writes the file atomically (the old file, if any, stays whole until the new one is).
    static void exportClass(const ModelDatabase& db, const std::string& className,
                            const std::string& path);
    // Checks the recognition model's text, throwing (any std::exception) to refuse it: the
    // vision module's ShapeModel::fromJson, passed in by the caller so that the store does not
    // depend on the vision module.
    using ModelCheck = std::function<void(const std::string& model_json)>;

    // Reads (within limits/InputLimits.h: size, nesting) and validates the whole file, the
    // model through `checkModel` when given; writes nothing. Throws StoreError.
    static PartClassRecord readClassFile(const std::string& path,
                                         const ModelCheck& checkModel = {});
    // readClassFile, then the class and its grips in one transaction, under `newName` when
    // given (its model renamed too). Returns the name the class was stored under.
    static std::string importClass(ModelDatabase& db, const std::string& path, ImportPolicy policy,
                                   const std::optional<std::string>& newName = std::nullopt,
                                   const ModelCheck& checkModel = {});
};

}  // namespace visguide
