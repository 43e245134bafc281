#include "cellfile/CellDescription.h"

#include <stdexcept>

#include "camera/SimulatedCamera.h"
#include "scene/Scene.h"

namespace visguide {

ParallelGripper GripperDescription::parallelGripper() const {
    return ParallelGripper(max_stroke_mm, finger_width_mm, finger_height_mm);
}

CameraRig CellDescription::cameraRig(std::shared_ptr<const Scene> scene) const {
    if (!scene) throw std::invalid_argument("CellDescription::cameraRig: the scene is null");
    CameraRig rig;
    const CameraModel cam1 = cameraModel();
    rig.add("cam1", std::make_shared<SimulatedCamera>("cam1", cam1, scene, render), cam1);
    return rig;
}

}  // namespace visguide
