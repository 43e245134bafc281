# visguide: the command line. Every app/cli/*.cpp is one subcommand (or the shared parser).
file(GLOB VISGUIDE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(visguide ${VISGUIDE_CLI_SOURCES})
target_link_libraries(visguide PRIVATE opencv_core)
target_include_directories(visguide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Link every core module that exists; the linker keeps what the subcommands use.
foreach(module limits geometry robot scene camera calib vision grasp store picking cell)
  if(TARGET visguide_${module})
    target_link_libraries(visguide PRIVATE visguide::${module})
  endif()
endforeach()

if(VISGUIDE_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
