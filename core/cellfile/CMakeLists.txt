# cellfile: the cell description (samples/cell/cell.json) as one type and one reader, and the
# built-in sample cell compiled from that file's text.
set(VISGUIDE_SAMPLE_CELL_FILE ${PROJECT_SOURCE_DIR}/samples/cell/cell.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VISGUIDE_SAMPLE_CELL_FILE})
file(READ ${VISGUIDE_SAMPLE_CELL_FILE} VISGUIDE_SAMPLE_CELL_JSON)
configure_file(SampleCellText.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/SampleCellText.cpp @ONLY)
visguide_add_core_module(cellfile
  SOURCES CellDescription.cpp CellFile.cpp SampleCellDescription.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/SampleCellText.cpp
  DEPENDS visguide::geometry visguide::robot visguide::camera visguide::scene visguide::limits
          nlohmann_json::nlohmann_json Eigen3::Eigen)
