visguide_add_test(VisionTest SOURCES VisionTest.cpp
  LIBS visguide::vision visguide::camera visguide::scene ${OpenCV_LIBS}
  LABELS vision)
visguide_add_test(SegmenterTest SOURCES SegmenterTest.cpp LIBS visguide::vision ${OpenCV_LIBS}
  LABELS vision)
visguide_add_test(GreyImageTest SOURCES GreyImageTest.cpp LIBS visguide::vision ${OpenCV_LIBS}
  LABELS vision)
visguide_add_test(RealPhotoTest SOURCES RealPhotoTest.cpp LIBS visguide::vision visguide::calib ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json LABELS vision)
target_compile_definitions(RealPhotoTest PRIVATE VISGUIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
visguide_add_test(ShapeModelJsonTest SOURCES ShapeModelJsonTest.cpp LIBS visguide::vision ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json LABELS vision)
visguide_add_test(NearSymmetryTest SOURCES NearSymmetryTest.cpp LIBS visguide::vision ${OpenCV_LIBS}
  LABELS vision)
visguide_add_test(BeltRegionTest SOURCES BeltRegionTest.cpp LIBS visguide::vision ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json LABELS vision)
target_compile_definitions(BeltRegionTest PRIVATE VISGUIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
visguide_add_test(EdgeSharpnessTest SOURCES EdgeSharpnessTest.cpp LIBS visguide::vision ${OpenCV_LIBS}
  LABELS vision)
