visguide_add_core_module(camera
  SOURCES CameraModel.cpp CoverageRasterizer.cpp RenderSettings.cpp SceneRenderer.cpp
          FileImageSource.cpp SimulatedCamera.cpp CameraRig.cpp SceneFile.cpp
          ImageFile.cpp ImageListSource.cpp VideoCaptureSource.cpp RegionOfInterest.cpp
          LensModel.cpp LensUndistorter.cpp FileStorageInput.cpp
  DEPENDS visguide::scene visguide::geometry visguide::limits visguide::vision ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
