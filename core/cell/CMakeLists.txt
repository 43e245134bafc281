# cell: the conveyor run time (issue 6) on top of the whole engine.
visguide_add_core_module(cell
  SOURCES
    Conveyor.cpp
    FingerCollisionCheck.cpp
    InterceptionPlanner.cpp
    LocalCellVision.cpp
    LookAndMoveServo.cpp
    PartArrivalGenerator.cpp
    PartTracker.cpp
    PickingCell.cpp
    SampleCell.cpp
    PolygonGeometry.cpp
    WorldErrors.cpp
  DEPENDS visguide::geometry visguide::scene visguide::robot visguide::camera visguide::cellfile
          visguide::calib
          visguide::vision visguide::grasp visguide::picking Eigen3::Eigen ${OpenCV_LIBS})
