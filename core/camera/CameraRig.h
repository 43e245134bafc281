#pragma once
// CameraRig: the cell's cameras by name, the paper's cam index in to.cam[cam]. Each entry holds
// an image source and the camera's model (for a simulated camera its true model; for a real one
// the nominal one). The calibration to.cam[cam] = X_base_vis belongs to calib/, keyed by the
// same names.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "camera/CameraModel.h"
#include "camera/ImageSource.h"

namespace visguide {

class CameraRig {
  public:
    // Throws std::invalid_argument for an empty name, a null source or a name already used.
    void add(const std::string& name, std::shared_ptr<ImageSource> source, CameraModel model);
    bool contains(const std::string& name) const { return cams_.count(name) > 0; }
    // Throw std::out_of_range naming the cameras there are.
    ImageSource& source(const std::string& name) const;
    std::shared_ptr<ImageSource> sourcePtr(const std::string& name) const;
    const CameraModel& model(const std::string& name) const;
    std::vector<std::string> names() const;
    size_t size() const { return cams_.size(); }

    // A cell's rig is made from its description: CellDescription::cameraRig (cellfile/).

  private:
    struct Entry {
        std::shared_ptr<ImageSource> source;
        CameraModel model;
    };
    const Entry& entry(const std::string& name) const;
    std::map<std::string, Entry> cams_;
};

}  // namespace visguide
