# visguide_server: the vision server's network end and the project's client (Qt Network), for
# `visguide serve`, the tests and the benchmarks. The engine (core/) stays free of Qt.
add_library(visguide_server STATIC
  server/ServerProtocol.cpp server/ShutdownSignals.cpp server/VisionClient.cpp
  server/VisionServer.cpp
  server/ServerProtocol.h server/ShutdownSignals.h server/VisionClient.h server/VisionServer.h
  server/RequestHandler.h)
set_target_properties(visguide_server PROPERTIES AUTOMOC ON)
target_include_directories(visguide_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visguide_server PUBLIC Qt5::Core Qt5::Network nlohmann_json::nlohmann_json
  visguide::limits)
visguide_use_pch(visguide_server)

# visguide: the command line. Every app/cli/*.cpp is one subcommand (or the shared parser).
file(GLOB VISGUIDE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(visguide ${VISGUIDE_CLI_SOURCES})
target_link_libraries(visguide PRIVATE opencv_core visguide_server)
target_include_directories(visguide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
visguide_use_pch(visguide)
# Link every core module that exists; the linker keeps what the subcommands use.
foreach(module limits geometry robot scene camera cellfile calib vision grasp store picking cell)
  if(TARGET visguide_${module})
    target_link_libraries(visguide PRIVATE visguide::${module})
  endif()
endforeach()

if(VISGUIDE_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
