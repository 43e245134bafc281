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

# visguide_add_core_module(NAME SOURCES... DEPENDS deps...)
# One static library per core/ folder (ViSP style); DEPENDS states what it may use.
function(visguide_add_core_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(visguide_${name} STATIC ${M_SOURCES})
  add_library(visguide::${name} ALIAS visguide_${name})
  target_include_directories(visguide_${name} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(visguide_${name} PUBLIC ${M_DEPENDS})
  set_target_properties(visguide_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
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
