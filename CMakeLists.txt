cmake_minimum_required(VERSION 3.22)
project(landsite VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LANDSITE_BUILD_TESTS "Build the GoogleTest tests" ON)
option(LANDSITE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(LANDSITE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(LANDSITE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(LANDSITE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat QUIET)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

# The installed layout (cmake --install, and the Debian package of cmake/Packaging.cmake):
# BINDIR/landsite, the V4L2 camera module in LIBDIR/landsite (private to landsite, so not on the
# loader's path), the README and docs in DOCDIR. The shaders are compiled in (src/render).
include(GNUInstallDirs)
set(LANDSITE_INSTALL_MODULEDIR "${CMAKE_INSTALL_LIBDIR}/landsite")
# Installing and packaging take what the last build made, as `cmake --install` always does:
# otherwise cpack would first build every test and benchmark. Build `landsite` first
# (scripts/package-check.sh does).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(LANDSITE_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# One static library per layer of docs/architecture.md; each layer's folder says what it links.
set(LANDSITE_LAYERS core io analysis synth report stereo capture evaluation render headless app)
foreach(layer IN LISTS LANDSITE_LAYERS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt")
    add_subdirectory(src/${layer})
  endif()
endforeach()
add_subdirectory(src/cli)

if(LANDSITE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # landsite_add_test(NAME SOURCES ... LIBS ...): a GoogleTest executable whose tests ctest lists
  # one by one. Tests find shared data through LANDSITE_SHARED_DATA (../shared/data by default).
  function(landsite_add_test name)
    # RUN_UNDER: a program ctest puts before the test binary (umockdev-wrapper); PROPERTIES: more
    # test properties for every test of the binary (RESOURCE_LOCK xvfb for the real-window ones).
    cmake_parse_arguments(T "" "RUN_UNDER" "SOURCES;LIBS;PROPERTIES" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    if(T_RUN_UNDER)
      set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR ${T_RUN_UNDER})
    endif()
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    # Shared test helpers are included as "common/....h".
    target_include_directories(${name} PRIVATE ${LANDSITE_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE
      LANDSITE_SOURCE_DIR="${LANDSITE_SOURCE_DIR}"
      LANDSITE_BINARY_DIR="${CMAKE_BINARY_DIR}")
    # A test that skips (a tool this machine lacks) is reported as skipped, not as passed.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" ${T_PROPERTIES})
  endfunction()
  foreach(layer IN ITEMS core io analysis synth report stereo capture evaluation render headless app cli)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/${layer}/CMakeLists.txt")
      add_subdirectory(tests/${layer})
    endif()
  endforeach()
endif()

if(LANDSITE_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/bench/CMakeLists.txt")
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()

if(LANDSITE_BUILD_FUZZERS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt")
  add_subdirectory(tests/fuzz)
endif()

install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# Under docs/ as in the source tree, so that the README's references still lead somewhere.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
include(cmake/Packaging.cmake)
