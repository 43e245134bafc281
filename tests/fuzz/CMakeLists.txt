# libFuzzer targets (issue 12), built with -DVISGUIDE_FUZZ=ON and clang: one per reader of
# untrusted input, each with a seed corpus in corpus/<target>/ (small files, in the repository).
# Every library of the build is compiled with -fsanitize=fuzzer-no-link and ASan + UBSan (the
# top-level CMakeLists), so the fuzzers see coverage inside the core and stop on any finding.
#
#   build-fuzz/tests/fuzz/fuzz_class_import -max_total_time=600 NEW_DIR tests/fuzz/corpus/fuzz_class_import
#
# Each target is also a CTest test that runs its seed corpus once (fuzz_corpus_<target>).
add_library(visguide_fuzz_support STATIC FuzzSupport.cpp)
target_include_directories(visguide_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(visguide_fuzz_support PRIVATE VISGUIDE_SAMPLES_DIR="${VISGUIDE_SAMPLES_DIR}")
target_link_libraries(visguide_fuzz_support PUBLIC visguide::calib visguide::camera visguide::store)

set(VISGUIDE_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(VISGUIDE_FUZZ_TARGETS "" CACHE INTERNAL "")

# visguide_add_fuzzer(NAME SOURCE LIBS libs...)
function(visguide_add_fuzzer name source)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE visguide_fuzz_support ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE VISGUIDE_SAMPLES_DIR="${VISGUIDE_SAMPLES_DIR}")
  add_test(NAME fuzz_corpus_${name}
           COMMAND ${name} -runs=0 ${VISGUIDE_FUZZ_CORPUS_DIR}/${name})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  set(VISGUIDE_FUZZ_TARGETS ${VISGUIDE_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

visguide_add_fuzzer(fuzz_class_import FuzzClassImport.cpp LIBS visguide::store visguide::vision)
visguide_add_fuzzer(fuzz_scene_file FuzzSceneFile.cpp LIBS visguide::camera)
visguide_add_fuzzer(fuzz_calibration_yaml FuzzCalibrationYaml.cpp LIBS visguide::calib)
visguide_add_fuzzer(fuzz_pairs_csv FuzzPairsCsv.cpp LIBS visguide::calib)
visguide_add_fuzzer(fuzz_lens_yaml FuzzLensYaml.cpp LIBS visguide::camera)
visguide_add_fuzzer(fuzz_locate_image FuzzLocateImage.cpp LIBS visguide::picking)
visguide_add_fuzzer(fuzz_locate_model FuzzLocateModel.cpp LIBS visguide::picking)
visguide_add_fuzzer(fuzz_database_row FuzzDatabaseRow.cpp LIBS visguide::store visguide::picking)

# All of them, for `cmake --build build-fuzz --target visguide_fuzzers`.
add_custom_target(visguide_fuzzers DEPENDS ${VISGUIDE_FUZZ_TARGETS})
