visguide_add_test(CalibrationFitTest SOURCES CalibrationFitTest.cpp LIBS visguide::calib LABELS calib)
visguide_add_test(CalibrationTest SOURCES CalibrationTest.cpp LIBS visguide::calib LABELS calib)
visguide_add_test(CalibrationProcedureTest SOURCES CalibrationProcedureTest.cpp
  LIBS visguide::calib visguide::camera visguide::robot LABELS calib)
visguide_add_test(CalibPairsSampleTest SOURCES CalibPairsSampleTest.cpp LIBS visguide::calib visguide::camera LABELS calib)

# The generator of samples/cell/calib_pairs.csv (not a test: run it to regenerate the sample).
add_executable(calib_pairs_generator CalibPairsGenerator.cpp)
target_link_libraries(calib_pairs_generator PRIVATE visguide::calib visguide::camera)
target_compile_definitions(calib_pairs_generator PRIVATE VISGUIDE_SAMPLES_DIR="${VISGUIDE_SAMPLES_DIR}")
visguide_add_test(LensCalibrationTest SOURCES LensCalibrationTest.cpp LIBS visguide::calib opencv_imgcodecs LABELS calib)
visguide_add_test(CalibratedImagesTest SOURCES CalibratedImagesTest.cpp LIBS visguide::calib LABELS calib)
visguide_add_test(RectifiedViewTest SOURCES RectifiedViewTest.cpp
  LIBS visguide::calib visguide::camera visguide::scene visguide::vision opencv_imgcodecs LABELS calib)
