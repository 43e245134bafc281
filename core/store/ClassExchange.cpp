#include "store/ClassExchange.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "limits/TextInput.h"
#include "store/AtomicFile.h"
#include "store/GripJson.h"
#include "store/StoreValidation.h"

namespace visguide {

using nlohmann::json;

namespace {

const char* const kFormat = "visguide-class";

const json& requireField(const json& doc, const char* key, const std::string& source) {
    const auto it = doc.find(key);
    if (it == doc.end()) throw StoreError(source + ": \"" + key + "\" is missing");
    return *it;
}

std::string requireString(const json& doc, const char* key, const std::string& source) {
    const json& v = requireField(doc, key, source);
    if (!v.is_string())
        throw StoreError(source + ": \"" + key + "\" is not a string (found " + v.type_name() +
                         ")");
    return v.get<std::string>();
}

}  // namespace

json ClassExchange::toJson(const PartClassRecord& r) {
    json grips = json::array();
    for (const Grip& g : r.grips) grips.push_back(gripToJson(g));
    // Embedded as JSON when it is JSON, so that the exported file stays readable.
    json model = json::parse(r.model_json, nullptr, false);
    if (model.is_discarded()) model = r.model_json;
    return {{"format", kFormat}, {"version", kVersion}, {"name", r.name},
            {"notes", r.notes},  {"model", model},      {"grips", grips}};
}

PartClassRecord ClassExchange::fromJson(const json& doc, const std::string& source) {
    if (!doc.is_object())
        throw StoreError(source + ": expected a JSON object, found " +
                         std::string(doc.type_name()));
    const std::string format = requireString(doc, "format", source);
    if (format != kFormat)
        throw StoreError(source + ": format is '" + format + "', expected '" + kFormat + "'");
    const json& version = requireField(doc, "version", source);
    if (!version.is_number_integer())
        throw StoreError(source + ": \"version\" is not an integer (found " + version.type_name() +
                         ")");
    if (version.get<long long>() != kVersion)
        throw StoreError(source + ": version " + version.dump() +
                         " is not supported (this build reads " + "version " +
                         std::to_string(kVersion) + ")");
    PartClassRecord r;
    r.name = requireString(doc, "name", source);
    validateName(r.name, source + ": class name");
    if (const auto it = doc.find("notes"); it != doc.end()) {
        if (!it->is_string())
            throw StoreError(source + ": \"notes\" is not a string (found " + it->type_name() +
                             ")");
        r.notes = it->get<std::string>();
    }
    const json& model = requireField(doc, "model", source);
    if (model.is_string()) {
        r.model_json = model.get<std::string>();
    } else if (model.is_object() || model.is_array()) {
        r.model_json = model.dump();
    } else {
        throw StoreError(source + ": \"model\" is neither a JSON object nor a string (found " +
                         model.type_name() + ")");
    }
    if (r.model_json.empty()) throw StoreError(source + ": \"model\" is empty");
    const json& grips = requireField(doc, "grips", source);
    if (!grips.is_array())
        throw StoreError(source + ": \"grips\" is not an array (found " + grips.type_name() + ")");
    for (std::size_t i = 0; i < grips.size(); ++i)
        r.grips.push_back(gripFromJson(grips[i], source + ": grips[" + std::to_string(i) + "]"));
    return r;
}

void ClassExchange::exportClass(const ModelDatabase& db, const std::string& className,
                                const std::string& path) {
    const auto record = db.loadClass(className);
    if (!record) throw StoreError("database '" + db.path() + "' has no class '" + className + "'");
    writeFileAtomically(path, toJson(*record).dump(2) + "\n");
}

PartClassRecord ClassExchange::readClassFile(const std::string& path,
                                             const ModelCheck& checkModel) {
    const std::string source = "'" + path + "'";
    std::string text;
    try {
        text = readTextFileBounded(path, "cannot read " + source);
        requireJsonNesting(text, source);
    } catch (const InputLimitError& e) {
        throw StoreError(e.what());
    }
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
        throw StoreError(source + " is not valid JSON: " + e.what());
    }
    PartClassRecord record = fromJson(doc, source);
    if (checkModel) {
        try {
            checkModel(record.model_json);
        } catch (const std::exception& e) {
            throw StoreError(source + ": \"model\" is not a usable recognition model: " + e.what());
        }
    }
    return record;
}

std::string ClassExchange::importClass(ModelDatabase& db, const std::string& path,
                                       ImportPolicy policy,
                                       const std::optional<std::string>& newName,
                                       const ModelCheck& checkModel) {
    PartClassRecord record = readClassFile(path, checkModel);
    if (newName) {
        validateName(*newName, "new class name");
        record.name = *newName;  // writeClass names the model after it too
    }
    db.writeClass(record, policy == ImportPolicy::Replace ? IfExists::Replace : IfExists::Fail);
    return record.name;
}

}  // namespace visguide
