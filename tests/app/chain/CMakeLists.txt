# The whole command-line chain on the sample cell (samples/cell): render, operator-here,
# calibrate, train, teach-grasp, locate --json, models. Each test runs the built `visguide`.
foreach(t Table1Test ChainLocateTest ModelsRoundTripTest CliBadInputTest CliHostileInputTest)
  visguide_add_cli_test(${t} SOURCES ${t}.cpp LABELS chain)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE nlohmann_json::nlohmann_json)
endforeach()
target_link_libraries(ChainLocateTest PRIVATE ${OpenCV_LIBS})
# CliHostileInputTest edits databases behind VisGuide's back and holds a lock on one.
target_link_libraries(CliHostileInputTest PRIVATE SQLite::SQLite3)
