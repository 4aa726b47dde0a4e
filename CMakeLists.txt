cmake_minimum_required(VERSION 3.25)
# CXX must be enabled before the find_package calls below (multiarch config paths).
project(synopsis VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SYNOPSIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SYNOPSIS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer (leak checks on) for everything built here, and
# tinyobjloader compiled from its header so that its parsing is checked too.
option(SYNOPSIS_SANITIZE "Build with ASan + UBSan" OFF)
# ThreadSanitizer instead (not with SYNOPSIS_SANITIZE).
option(SYNOPSIS_TSAN "Build with ThreadSanitizer" OFF)
# libFuzzer targets for every reader (fuzz/); needs clang. Instruments the libraries for coverage.
option(SYNOPSIS_FUZZ "Build the libFuzzer targets (clang)" OFF)

if(SYNOPSIS_SANITIZE AND SYNOPSIS_TSAN)
  message(FATAL_ERROR "SYNOPSIS_SANITIZE and SYNOPSIS_TSAN exclude each other")
endif()
if(SYNOPSIS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/tests/sanitizers/ubsan_ignorelist.txt)
  endif()
endif()
if(SYNOPSIS_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Every program of a sanitizer build carries the sanitizers' defaults (stop at the first report,
# third-party caches not counted as leaks), so no environment is needed to run one.
if(SYNOPSIS_SANITIZE OR SYNOPSIS_TSAN)
  set(SYNOPSIS_SANITIZER_SOURCES ${CMAKE_SOURCE_DIR}/tests/sanitizers/sanitizer_defaults.cpp)
endif()
if(SYNOPSIS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SYNOPSIS_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenImageIO REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
find_package(tinyobjloader REQUIRED)  # no version: Debian's is "2rc10"

# Debian's OpenImageIO target names /usr/include/opencv4 as an include dir even when
# OpenCV is not installed, which fails at generate time. Drop paths that do not exist.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    set(kept "")
    foreach(d IN LISTS dirs)
      if(EXISTS "${d}")
        list(APPEND kept "${d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
  endif()
endforeach()

set(SYNOPSIS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# The Python module (src/python/), on by default where pybind11 is found. Not in the sanitizer
# and fuzz trees: an instrumented extension would need its runtime preloaded into Python.
set(SYNOPSIS_PYTHON_DEFAULT OFF)
if(NOT (SYNOPSIS_SANITIZE OR SYNOPSIS_TSAN OR SYNOPSIS_FUZZ))
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
    set(SYNOPSIS_PYTHON_DEFAULT ${pybind11_FOUND})
  endif()
endif()
option(SYNOPSIS_PYTHON "Build the Python module (pybind11)" ${SYNOPSIS_PYTHON_DEFAULT})
if(SYNOPSIS_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  set(SYNOPSIS_PYTHON_INSTALL_DIR "${Python3_SITEARCH}" CACHE PATH
      "Where cmake --install puts the Python module (default: the interpreter's platlib)")
endif()

if(SYNOPSIS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# One static library per pipeline stage (src/<stage>/*.cpp), linked only to the stages before it,
# so the one-way flow of data is also a one-way flow of dependencies. Each stage's tests
# (tests/<stage>/*_test.cpp) build into their own <stage>_tests program.
function(synopsis_stage stage)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${stage}/*.cpp)
  add_library(synopsis_${stage} STATIC ${sources})
  target_include_directories(synopsis_${stage} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(synopsis_${stage} PRIVATE ${SYNOPSIS_WARNINGS})
  target_compile_definitions(synopsis_${stage} PUBLIC SYNOPSIS_VERSION="${PROJECT_VERSION}")
  target_link_libraries(synopsis_${stage} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  if(SYNOPSIS_PYTHON)
    set_target_properties(synopsis_${stage} PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the module
  endif()
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${stage}/*_test.cpp)
  if(SYNOPSIS_BUILD_TESTS AND tests)
    add_executable(${stage}_tests ${tests} ${CMAKE_SOURCE_DIR}/tests/test_paths.h ${SYNOPSIS_SANITIZER_SOURCES})
    target_include_directories(${stage}_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_compile_options(${stage}_tests PRIVATE ${SYNOPSIS_WARNINGS})
    target_link_libraries(${stage}_tests PRIVATE synopsis_${stage} GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json)
    target_compile_definitions(${stage}_tests PRIVATE SYNOPSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    gtest_discover_tests(${stage}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

synopsis_stage(util PUBLIC Threads::Threads Eigen3::Eigen nlohmann_json::nlohmann_json)
synopsis_stage(motion PUBLIC synopsis_util Eigen3::Eigen)
synopsis_stage(aspects PUBLIC synopsis_motion)
synopsis_stage(affinity PUBLIC synopsis_aspects)
synopsis_stage(embedding PUBLIC synopsis_affinity)
synopsis_stage(selection PUBLIC synopsis_util Eigen3::Eigen)

synopsis_stage(pipeline PUBLIC synopsis_embedding synopsis_selection)
# Sanitizer builds compile tinyobjloader's parser from its header, instrumented like the rest,
# instead of linking Debian's shared library; the rig library then carries it.
if(SYNOPSIS_SANITIZE OR SYNOPSIS_TSAN)
  set(SYNOPSIS_TINYOBJ "")
else()
  set(SYNOPSIS_TINYOBJ tinyobjloader::tinyobjloader)
endif()
synopsis_stage(rig PUBLIC synopsis_motion PRIVATE ${SYNOPSIS_TINYOBJ})
if(SYNOPSIS_SANITIZE OR SYNOPSIS_TSAN)
  target_sources(synopsis_rig PRIVATE ${CMAKE_SOURCE_DIR}/fuzz/tinyobjloader_implementation.cpp)
  target_include_directories(synopsis_rig SYSTEM PUBLIC $<TARGET_PROPERTY:tinyobjloader::tinyobjloader,INTERFACE_INCLUDE_DIRECTORIES>)
endif()
synopsis_stage(render PUBLIC synopsis_rig PRIVATE embree)
synopsis_stage(scene PUBLIC synopsis_util)
# The built-in materials are materials/default.txt itself, compiled in. An edit to it re-runs the
# configure step, so a build can never test a stale copy.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/materials/default.txt)
file(READ ${CMAKE_SOURCE_DIR}/materials/default.txt SYNOPSIS_DEFAULT_MATERIALS)
configure_file(${CMAKE_SOURCE_DIR}/src/scene/default_materials.inc.in ${CMAKE_BINARY_DIR}/generated/default_materials.inc @ONLY)
target_include_directories(synopsis_scene PRIVATE ${CMAKE_BINARY_DIR}/generated)
synopsis_stage(illustrate PUBLIC synopsis_pipeline synopsis_render synopsis_scene)
# Layout templates named without a path ("grid-2x2") are the repository's layout/ files.
target_compile_definitions(synopsis_illustrate PRIVATE SYNOPSIS_LAYOUT_DIR="${CMAKE_SOURCE_DIR}/layout")
synopsis_stage(io PUBLIC synopsis_render PRIVATE OpenImageIO::OpenImageIO PkgConfig::CAIRO)
if(TARGET io_tests)
  # The tests read what they wrote back: PNG and EXR through OpenImageIO, OBJ through tinyobjloader.
  target_link_libraries(io_tests PRIVATE OpenImageIO::OpenImageIO PkgConfig::CAIRO ${SYNOPSIS_TINYOBJ})
endif()
# Figures about a clip and its selection (heatmaps, plots, pose sheets, contact sheets), drawn by
# cairo and written through io; selection_figure.h turns the pipeline's result into them.
synopsis_stage(figures PUBLIC synopsis_io synopsis_pipeline PRIVATE PkgConfig::CAIRO)
if(TARGET figures_tests)
  target_link_libraries(figures_tests PRIVATE OpenImageIO::OpenImageIO)
endif()
# A library illustrated clip by clip: pictures, manifest, contact sheet (what `synopsis batch` runs).
synopsis_stage(batch PUBLIC synopsis_illustrate synopsis_figures)
if(TARGET batch_tests)
  target_link_libraries(batch_tests PRIVATE OpenImageIO::OpenImageIO)
endif()
if(TARGET illustrate_tests)
  target_link_libraries(illustrate_tests PRIVATE synopsis_io OpenImageIO::OpenImageIO)  # golden images
endif()

# The thin front: argument parsing and printing only.
file(GLOB SYNOPSIS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(synopsis ${SYNOPSIS_CLI_SOURCES} ${SYNOPSIS_SANITIZER_SOURCES})
target_compile_options(synopsis PRIVATE ${SYNOPSIS_WARNINGS})
target_link_libraries(synopsis PRIVATE synopsis_batch CLI11::CLI11 nlohmann_json::nlohmann_json)
if(SYNOPSIS_BUILD_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/tests/cli)
  file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cli/*_test.cpp)
  if(cli_tests)
    add_executable(cli_tests ${cli_tests} ${SYNOPSIS_SANITIZER_SOURCES})
    target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_link_libraries(cli_tests PRIVATE synopsis_batch GTest::gtest_main nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
    target_compile_definitions(cli_tests PRIVATE SYNOPSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      SYNOPSIS_BINARY="$<TARGET_FILE:synopsis>")
    add_dependencies(cli_tests synopsis)
    gtest_discover_tests(cli_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endif()

# The Python module, a second thin front: build/python/synopsis*.so, importable from there.
if(SYNOPSIS_PYTHON)
  file(GLOB SYNOPSIS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp)
  # NO_EXTRAS: no link-time optimisation of a layer that only converts arguments (and no
  # lto-wrapper warnings in the build).
  pybind11_add_module(synopsis_module MODULE NO_EXTRAS ${SYNOPSIS_PYTHON_SOURCES})
  set_target_properties(synopsis_module PROPERTIES OUTPUT_NAME synopsis LIBRARY_OUTPUT_DIRECTORY
                                                   ${CMAKE_BINARY_DIR}/python)
  target_compile_options(synopsis_module PRIVATE ${SYNOPSIS_WARNINGS})
  target_link_libraries(synopsis_module PRIVATE synopsis_illustrate synopsis_io nlohmann_json::nlohmann_json)
  install(TARGETS synopsis_module LIBRARY DESTINATION ${SYNOPSIS_PYTHON_INSTALL_DIR})
  if(SYNOPSIS_BUILD_TESTS)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE SYNOPSIS_PYTHON_MISSING
                    OUTPUT_QUIET ERROR_QUIET)
    if(SYNOPSIS_PYTHON_MISSING)
      message(WARNING "${Python3_EXECUTABLE} lacks numpy or pytest, so the Python.module test will fail: configure "
                      "with -DPython3_EXECUTABLE=/usr/bin/python3 (Debian's, with python3-numpy and python3-pytest)")
    endif()
    # pytest over tests/python, writing nothing into the source tree (no caches, no bytecode).
    add_test(NAME Python.module
             COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(Python.module PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SYNOPSIS_BINARY=$<TARGET_FILE:synopsis>;SYNOPSIS_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  endif()
endif()

# Fuzz targets (fuzz/README.md): replayed over their corpora by the test suite, and libFuzzer
# programs with SYNOPSIS_FUZZ.
if(SYNOPSIS_BUILD_TESTS OR SYNOPSIS_FUZZ)
  add_subdirectory(fuzz)
endif()

# The tool that derives the evaluation's annotated key moments (tests/annotations).
if(SYNOPSIS_BUILD_TESTS)
  add_executable(find_moments ${CMAKE_SOURCE_DIR}/tests/annotations/find_moments.cpp ${SYNOPSIS_SANITIZER_SOURCES})
  target_compile_options(find_moments PRIVATE ${SYNOPSIS_WARNINGS})
  target_link_libraries(find_moments PRIVATE synopsis_motion nlohmann_json::nlohmann_json)
  target_compile_definitions(find_moments PRIVATE SYNOPSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

if(SYNOPSIS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB SYNOPSIS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bench/*_bench.cpp)
  foreach(src IN LISTS SYNOPSIS_BENCH_SOURCES)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} ${SYNOPSIS_SANITIZER_SOURCES})
    target_compile_options(${name} PRIVATE ${SYNOPSIS_WARNINGS})
    target_link_libraries(${name} PRIVATE synopsis_embedding synopsis_io benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE SYNOPSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
  if(TARGET render_bench)
    target_link_libraries(render_bench PRIVATE synopsis_render embree)  # also times raw Embree loops
  endif()
endif()
