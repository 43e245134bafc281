# Run-time pick planning for one image: vision + grasp + robot reach (paper, section 5).
visguide_add_core_module(picking
  SOURCES PickPlanner.cpp GripTeacher.cpp ClearGripWindow.cpp
  DEPENDS visguide::vision visguide::grasp visguide::calib visguide::robot visguide::store)
