# The whole command-line chain on the sample cell (samples/cell): render, operator-here,
# calibrate, train, teach-grasp, locate --json, models. Each test runs the built `visguide`.
# CliKillFaultTest: writers killed at random moments (issue 12).
# CalibratedImageTest: images meeting calibrations (unknown image size, region of interest, lens).
foreach(t Table1Test ChainLocateTest ModelsRoundTripTest CliBadInputTest CliHostileInputTest CalibratedImageTest
    CliKillFaultTest RunCellFileTest RunWorldErrorsTest)
  visguide_add_cli_test(${t} SOURCES ${t}.cpp LABELS chain)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE nlohmann_json::nlohmann_json)
  if(t STREQUAL "CalibratedImageTest")
    target_link_libraries(${t} PRIVATE visguide::calib opencv_imgcodecs opencv_imgproc)
  endif()
endforeach()
target_link_libraries(ChainLocateTest PRIVATE ${OpenCV_LIBS})
# CliHostileInputTest edits databases behind VisGuide's back and holds a lock on one.
target_link_libraries(CliHostileInputTest PRIVATE SQLite::SQLite3)
# ExportRobotTest: models export-robot's numbers against the sample database's grips.
visguide_add_cli_test(ExportRobotTest SOURCES ExportRobotTest.cpp LABELS chain
  LIBS visguide::store visguide::grasp visguide::calib)
target_include_directories(ExportRobotTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# CliKillFaultTest checks the integrity of databases whose writer it killed.
target_link_libraries(CliKillFaultTest PRIVATE SQLite::SQLite3)
