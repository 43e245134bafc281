# Fitting, the Calibration object and its files need only geometry; the procedure in the cell
# also drives the robot (RobotController), the camera (ImageSource) and the scene's target.
visguide_add_core_module(calib
  SOURCES Calibration.cpp CalibrationFit.cpp CalibrationPairsCsv.cpp TargetLocator.cpp
          LensCalibration.cpp CalibratedImages.cpp RectifiedView.cpp
          CalibrationProcedure.cpp
  DEPENDS visguide::geometry visguide::limits visguide::camera visguide::robot visguide::scene Eigen3::Eigen
          opencv_core opencv_imgproc opencv_calib3d)
