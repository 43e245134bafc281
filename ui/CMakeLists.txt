# VisGuide Studio widgets (Qt 5), a thin view over the core engine.
#   ui/*.cpp           the widget-free controller layer (StudioSession, ImageConvert, ...)
#   ui/commands/*.cpp  one QUndoCommand per file, acting on the session, never on widgets
#   ui/models/*.cpp    Qt item models over the engine's plain structs
#   ui/widgets/*.cpp   the views
file(GLOB VISGUIDE_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
if(VISGUIDE_UI_SOURCES)
  add_library(visguide_ui STATIC ${VISGUIDE_UI_SOURCES})
  set_target_properties(visguide_ui PROPERTIES AUTOMOC ON)
  target_include_directories(visguide_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(visguide_ui PUBLIC Qt5::Widgets Qt5::Concurrent opencv_core opencv_imgproc
                        visguide::geometry)
  foreach(module robot scene camera cellfile calib vision grasp store cell picking)
    if(TARGET visguide_${module})
      target_link_libraries(visguide_ui PUBLIC visguide::${module})
    endif()
  endforeach()
  # Its own precompiled header (the shared one holds no Qt): the Qt Widgets module and the
  # third-party headers of the shared one, for the Studio's ~40 files.
  if(VISGUIDE_PCH)
    target_precompile_headers(visguide_ui PRIVATE <QtWidgets> ${VISGUIDE_PCH_HEADERS})
  endif()
endif()
