# The whole command-line chain on the sample cell (samples/cell): render, operator-here,
# calibrate, train, teach-grasp, locate --json, models. Each test runs the built `visguide`.
foreach(t Table1Test ChainLocateTest ModelsRoundTripTest CliBadInputTest)
  visguide_add_cli_test(${t} SOURCES ${t}.cpp LABELS chain)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE nlohmann_json::nlohmann_json)
endforeach()

# Images meeting calibrations: unknown image size, region of interest, lens undistortion.
visguide_add_cli_test(CalibratedImageTest SOURCES CalibratedImageTest.cpp
  LIBS visguide::calib opencv_imgcodecs opencv_imgproc LABELS chain)
target_include_directories(CalibratedImageTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CalibratedImageTest PRIVATE nlohmann_json::nlohmann_json)
