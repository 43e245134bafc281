# Benchmarks: each *Bench.cpp here is its own executable (not a CTest test: timing belongs in a
# benchmark that prints its figures, with a baseline run beside it in the same process).
file(GLOB VISGUIDE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Bench.cpp)
foreach(src ${VISGUIDE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  foreach(module geometry robot scene camera cellfile calib vision grasp store picking cell)
    if(TARGET visguide_${module})
      target_link_libraries(${name} PRIVATE visguide::${module})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE VISGUIDE_SAMPLES_DIR="${VISGUIDE_SAMPLES_DIR}")
endforeach()
# ServerBench drives the real `visguide serve` through the project's client.
if(TARGET ServerBench)
  target_link_libraries(ServerBench PRIVATE visguide_server Qt5::Core Qt5::Network)
  target_compile_definitions(ServerBench PRIVATE VISGUIDE_CLI="$<TARGET_FILE:visguide>")
  add_dependencies(ServerBench visguide)
endif()
