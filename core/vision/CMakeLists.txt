visguide_add_core_module(vision
  SOURCES GreyImage.cpp BeltRegion.cpp Segmenter.cpp BlobAnalyzer.cpp EdgeExtractor.cpp ShapeModel.cpp ModelFootprint.cpp
          CandidateArbiter.cpp EdgeSharpness.cpp NearSymmetry.cpp PoseRefiner.cpp SpreadResponse.cpp CoarseSearch.cpp ObjectFinder.cpp
  DEPENDS visguide::geometry visguide::limits ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
