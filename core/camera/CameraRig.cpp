#include "camera/CameraRig.h"

#include <stdexcept>

namespace visguide {

void CameraRig::add(const std::string& name, std::shared_ptr<ImageSource> source,
                    CameraModel model) {
    if (name.empty()) throw std::invalid_argument("CameraRig::add: empty camera name");
    if (!source) throw std::invalid_argument("CameraRig::add: camera '" + name + "' has no source");
    if (contains(name))
        throw std::invalid_argument("CameraRig::add: a camera named '" + name + "' exists already");
    cams_.emplace(name, Entry{std::move(source), std::move(model)});
}

const CameraRig::Entry& CameraRig::entry(const std::string& name) const {
    const auto it = cams_.find(name);
    if (it == cams_.end()) {
        std::string known;
        for (const auto& [n, e] : cams_) known += (known.empty() ? "" : ", ") + n;
        throw std::out_of_range("CameraRig: no camera named '" + name + "' (cameras: " +
                                (known.empty() ? std::string("none") : known) + ")");
    }
    return it->second;
}

ImageSource& CameraRig::source(const std::string& name) const { return *entry(name).source; }
std::shared_ptr<ImageSource> CameraRig::sourcePtr(const std::string& name) const {
    return entry(name).source;
}
const CameraModel& CameraRig::model(const std::string& name) const { return entry(name).model; }

std::vector<std::string> CameraRig::names() const {
    std::vector<std::string> out;
    for (const auto& [n, e] : cams_) out.push_back(n);
    return out;
}

}  // namespace visguide
