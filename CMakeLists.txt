cmake_minimum_required(VERSION 3.25)
project(VisGuide VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(VISGUIDE_BUILD_UI "Build the Qt Studio (ui/ and visguide-studio)" ON)
option(VISGUIDE_BUILD_TESTS "Build the Qt Test executables" ON)
option(VISGUIDE_BUILD_BENCHMARKS "Build the benchmark executables" ON)
# Hostile input (issue 12). VISGUIDE_SANITIZE builds everything with AddressSanitizer and
# UndefinedBehaviorSanitizer, every finding fatal (no recovery), so a test that meets one fails.
# VISGUIDE_FUZZ adds the libFuzzer targets of tests/fuzz/ (clang only); it implies the
# sanitizers and compiles every library with libFuzzer's coverage instrumentation, so the tests
# of the same build dir run sanitized too.
option(VISGUIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VISGUIDE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies VISGUIDE_SANITIZE)" OFF)
if(VISGUIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VISGUIDE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(VISGUIDE_SANITIZE OR VISGUIDE_FUZZ)
  # -g1: file and line in the sanitizers' stack traces, at a fraction of full -g's build time.
  set(VISGUIDE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer -g1)
  add_compile_options(${VISGUIDE_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Qt Core and Network for `visguide serve` (app/server); the engine in core/ uses no Qt.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Network)
if(VISGUIDE_BUILD_UI OR VISGUIDE_BUILD_TESTS)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test Concurrent)
endif()

# Where tests find the bundled sample cell and the data they generate.
set(VISGUIDE_SAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/samples")

# One precompiled header of the third-party headers most files include (OpenCV, Eigen,
# nlohmann/json, the standard library; 2-4 s of parsing each, per file), compiled once and
# reused by every core module, command line and test target: CI builds the tree twice on two
# cores. No Qt and no project header in it: Qt's headers depend on macros that differ between
# targets (QT_WIDGETS_LIB decides what QTEST_MAIN starts), and the project's change every day.
# Every target that reuses it has the same compile flags (-fPIC included).
option(VISGUIDE_PCH "Precompile the common third-party headers once for all targets" ON)
set(VISGUIDE_PCH_HEADERS
  <algorithm> <cmath> <cstdint> <functional> <map> <memory> <optional> <sstream>
  <stdexcept> <string> <vector>
  <opencv2/core.hpp> <opencv2/imgproc.hpp> <Eigen/Core> <nlohmann/json.hpp>)
if(VISGUIDE_PCH)
  add_library(visguide_pch STATIC resources/pch/ThirdPartyPch.cpp)
  set_target_properties(visguide_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(visguide_pch PRIVATE opencv_core opencv_imgproc Eigen3::Eigen
                        nlohmann_json::nlohmann_json)
  target_precompile_headers(visguide_pch PRIVATE ${VISGUIDE_PCH_HEADERS})
endif()
# visguide_use_pch(TARGET [HOST]): TARGET compiles with the shared precompiled header (or that
# of HOST, one of the test hosts below).
function(visguide_use_pch target)
  set(host visguide_pch)
  if(ARGC GREATER 1)
    set(host ${ARGV1})
  endif()
  if(VISGUIDE_PCH)
    target_precompile_headers(${target} REUSE_FROM ${host})
  endif()
endfunction()
# The Qt Test executables add Qt Test to it, in one host per Qt flavour the tests link (Qt's
# headers read QT_WIDGETS_LIB and QT_NETWORK_LIB): plain, with Qt Network (the server's tests),
# with Qt Widgets (the Studio's). Test code compiles at -O1 (the engine under test keeps -O3):
# the optimiser was a fifth of a test file's build time.
set(VISGUIDE_TEST_OPTIMIZE $<$<CONFIG:Release>:-O1>)
if(VISGUIDE_PCH AND VISGUIDE_BUILD_TESTS)
  set(flavours core network)
  if(VISGUIDE_BUILD_UI)
    list(APPEND flavours widgets)
  endif()
  foreach(flavour ${flavours})
    set(host visguide_test_pch_${flavour})
    add_library(${host} STATIC resources/pch/ThirdPartyPch.cpp)
    set_target_properties(${host} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${host} PRIVATE ${VISGUIDE_TEST_OPTIMIZE})
    target_link_libraries(${host} PRIVATE Qt5::Test Qt5::Core opencv_core opencv_imgproc
                          Eigen3::Eigen nlohmann_json::nlohmann_json)
    set(extra "")
    if(flavour STREQUAL "network")
      target_link_libraries(${host} PRIVATE Qt5::Network)
    elseif(flavour STREQUAL "widgets")
      target_link_libraries(${host} PRIVATE Qt5::Widgets)
      set(extra <QtWidgets>)
    endif()
    target_precompile_headers(${host} PRIVATE <QtTest> ${extra} ${VISGUIDE_PCH_HEADERS})
  endforeach()
endif()

# visguide_moc_without_pch(TARGET): AUTOMOC's mocs_compilation.cpp of TARGET compiles without the
# precompiled header. It is empty for a test whose moc its .cpp includes, and loading the header
# cost 2-6 s per such empty file (80 of them: a tenth of a clean build); a moc output that is not
# empty includes the headers it needs itself.
function(visguide_moc_without_pch target)
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${target}_autogen/mocs_compilation.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endfunction()

# visguide_add_core_module(NAME SOURCES... DEPENDS deps...)
# One static library per core/ folder (ViSP style); DEPENDS states what it may use.
function(visguide_add_core_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(visguide_${name} STATIC ${M_SOURCES})
  add_library(visguide::${name} ALIAS visguide_${name})
  target_include_directories(visguide_${name} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(visguide_${name} PUBLIC ${M_DEPENDS})
  set_target_properties(visguide_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  visguide_use_pch(visguide_${name})
endfunction()

# visguide_add_test(NAME SOURCES... LIBS libs... [LABELS labels])
# A Qt Test executable registered with CTest, headless.
function(visguide_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE Qt5::Test Qt5::Core ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    VISGUIDE_SAMPLES_DIR="${VISGUIDE_SAMPLES_DIR}"
    VISGUIDE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(VISGUIDE_SANITIZE OR VISGUIDE_FUZZ)
    # A test that holds a time to a target skips that check (instrumented code runs 2-3x slower).
    target_compile_definitions(${name} PRIVATE VISGUIDE_SANITIZED=1)
  endif()
  target_compile_options(${name} PRIVATE ${VISGUIDE_TEST_OPTIMIZE})
  if("visguide_ui" IN_LIST T_LIBS)
    visguide_use_pch(${name} visguide_test_pch_widgets)
  elseif("visguide_server" IN_LIST T_LIBS)
    visguide_use_pch(${name} visguide_test_pch_network)
  else()
    visguide_use_pch(${name} visguide_test_pch_core)
  endif()
  visguide_moc_without_pch(${name})
  add_test(NAME ${name} COMMAND ${name})
  # Qt Test's own watchdog (300 s per test function by default) would end a long data-driven
  # function on a loaded machine before CTest's limit: one limit, CTest's.
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=590000"
    TIMEOUT 600
    LABELS "${T_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(VISGUIDE_BUILD_UI)
  add_subdirectory(ui)
endif()
if(VISGUIDE_BUILD_TESTS OR VISGUIDE_FUZZ)
  enable_testing()
endif()
if(VISGUIDE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VISGUIDE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
