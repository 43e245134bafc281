# Studio tests: the controller layer without windows, and the real widgets driven with QTest
# under the offscreen platform. Each *Test.cpp is its own executable.
if(TARGET visguide_ui)
  file(GLOB VISGUIDE_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
  foreach(src ${VISGUIDE_UI_TESTS})
    get_filename_component(name ${src} NAME_WE)
    visguide_add_test(${name} SOURCES ${src} LIBS visguide_ui Qt5::Widgets LABELS ui)
  endforeach()
endif()

# The README's screenshot: visguide-studio renders its main window offscreen and exits 0;
# a bad option exits 2.
if(TARGET visguide-studio)
  add_test(NAME StudioScreenshotCli
           COMMAND visguide-studio --db ${CMAKE_CURRENT_BINARY_DIR}/screenshot-models.db
                   --screenshot ${PROJECT_BINARY_DIR}/screenshots/visguide-studio.png)
  add_test(NAME StudioBadOptionCli COMMAND visguide-studio --no-such-option)
  # The conveyor page's screenshot (resources/screenshots/conveyor-live.png): a short live run.
  add_test(NAME StudioConveyorScreenshotCli
           COMMAND visguide-studio --db ${CMAKE_CURRENT_BINARY_DIR}/screenshot-conveyor.db
                   --screenshot ${PROJECT_BINARY_DIR}/screenshots/conveyor-live.png --page conveyor)
  add_test(NAME StudioBadPageCli COMMAND visguide-studio --screenshot x.png --page no-such-page)
  set_tests_properties(StudioScreenshotCli StudioBadOptionCli StudioConveyorScreenshotCli
    StudioBadPageCli PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS ui TIMEOUT 120)
  set_tests_properties(StudioBadOptionCli StudioBadPageCli PROPERTIES WILL_FAIL TRUE)
endif()
