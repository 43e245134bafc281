# The vision server (issue 14): the real `visguide serve` on a free port, driven by the
# project's client (app/server/VisionClient), on the sample cell built by the chain's script.
visguide_add_cli_test(ServeCommandTest SOURCES ServeCommandTest.cpp
  LIBS visguide_server nlohmann_json::nlohmann_json opencv_imgcodecs opencv_videoio LABELS server)
target_include_directories(ServeCommandTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../chain)

# `visguide run --server`: the conveyor run through a real server, against the in-process run.
visguide_add_cli_test(RunServerCommandTest SOURCES RunServerCommandTest.cpp
  LIBS visguide_server nlohmann_json::nlohmann_json LABELS server)
target_include_directories(RunServerCommandTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../chain)
