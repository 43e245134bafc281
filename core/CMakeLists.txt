# The engine: one static library per folder, dependencies pointing one way
# (geometry <- robot, scene <- camera <- calib, vision <- grasp <- store <- cell). No Qt here.
# cellfile (the cell description and its reader) uses geometry, robot, scene and camera; cell
# builds its simulated cell from it.
# limits (InputLimits.h, bounded reading) sits below them all and depends on nothing.
add_subdirectory(limits)
add_subdirectory(geometry)
foreach(module robot scene camera cellfile calib vision grasp store picking cell)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
