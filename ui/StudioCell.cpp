#include "StudioCell.h"

namespace visguide::ui {

StudioCell::StudioCell(const CellDescription& d)
    : description(d),
      camera(d.cameraModel()),
      render(d.render),
      scene(std::make_shared<Scene>()),
      robot(std::make_unique<SimulatedController>(d.robot(), d.gripper.parallelGripper())) {
    scene->table_z = d.tableZ();
    robot->setTool(d.X_flange_tool);
    robot->move(safeLocation());
}

StudioCell::StudioCell(const StudioCell& o)
    : description(o.description),
      camera(o.camera),
      render(o.render),
      scene(std::make_shared<Scene>(*o.scene)),
      robot(std::make_unique<SimulatedController>(*o.robot)) {}

cv::Mat StudioCell::grab() const {
    // The fingers are not drawn: the clear-grip test reads the image the camera took before the
    // gripper came into view, and draws the fingerprints over it.
    Scene table = *scene;
    table.fingers.clear();
    return SceneRenderer(camera, render).render(table);
}

}  // namespace visguide::ui
