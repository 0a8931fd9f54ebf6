# sideswipe: a C++20 rig for analysing low-speed sideswipe collisions.
# Top-level build: finds every dependency of docs/toolchain.md, builds one library per source folder from
# whatever .cpp files it holds (file(GLOB CONFIGURE_DEPENDS), so adding a file needs no CMake edit),
# the `sideswipe` executable, one GoogleTest executable per tests/ folder and one Google Benchmark
# executable per bench/*.cpp.
cmake_minimum_required(VERSION 3.25)
project(sideswipe VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SIDESWIPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIDESWIPE_BUILD_TESTS "Build the GoogleTest executables" ON)
option(SIDESWIPE_BUILD_BENCH "Build the Google Benchmark executables" ON)
# The Python module `sideswipe` (python/, docs/python.md); the sanitizer presets turn it off (an
# ASan-built module cannot load into a plain interpreter).
option(SIDESWIPE_BUILD_PYTHON "Build the Python module (pybind11)" ON)
# Every static library is linked into a shared object as well (the Python module, the GL module),
# so all code is position-independent; -fno-semantic-interposition (below) keeps the inlining of
# a non-PIC build.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# --- Dependencies (docs/toolchain.md). All found now, even those only later folders use. -------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PNG REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet via pkg-config: CMake's FindBullet and Debian's BulletConfig are unusable.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# Never link libGL next to OSMesa (GL calls would silently do nothing).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# --- Version recorded in every output's provenance. -------------------------------------------
set(SIDESWIPE_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _git_commit OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _git_result ERROR_QUIET)
  if(_git_result EQUAL 0)
    set(SIDESWIPE_GIT_COMMIT "${_git_commit}")
  endif()
endif()
set(SIDESWIPE_VERSION_STRING "${PROJECT_VERSION}+${SIDESWIPE_GIT_COMMIT}")

# --- Warnings and sanitizers for our own targets only. -----------------------------------------
add_library(sideswipe_options INTERFACE)
target_compile_options(sideswipe_options INTERFACE -Wall -Wextra -Werror -fno-semantic-interposition)
# GCC 12 reports false -Wrestrict errors inside libstdc++ for `"literal" + std::string` at -O2/-O3
# (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sideswipe_options INTERFACE -Wno-restrict)
endif()
target_include_directories(sideswipe_options INTERFACE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
if(SIDESWIPE_SANITIZE)
  target_compile_options(sideswipe_options INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sideswipe_options INTERFACE -fsanitize=address,undefined)
endif()

# Every library target of ours, in dependency order; tests and benchmarks link all of them.
set(SIDESWIPE_LIBRARIES "")

# sideswipe_<name>: a static library of the .cpp files in <dir>; skipped (with a notice) while the
# folder has none. Remaining arguments are the libraries it links (PUBLIC).
function(sideswipe_add_library name dir)
  file(GLOB _sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _sources)
    message(STATUS "sideswipe: ${dir}/ has no .cpp files yet, sideswipe_${name} not built")
    return()
  endif()
  add_library(sideswipe_${name} STATIC ${_sources})
  target_link_libraries(sideswipe_${name} PUBLIC sideswipe_options ${ARGN})
  set(SIDESWIPE_LIBRARIES ${SIDESWIPE_LIBRARIES} sideswipe_${name} PARENT_SCOPE)
endfunction()

# --- Libraries. --------------------------------------------------------------------------------
sideswipe_add_library(core src/core Eigen3::Eigen)
# toml++ and nlohmann-json stay private to sideswipe_core (toml_file.h is its one TOML reader).
target_link_libraries(sideswipe_core PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

sideswipe_add_library(analytic analytic sideswipe_core)
# Later folders (docs/architecture.md): each is built once it holds a .cpp file.
sideswipe_add_library(scenes scenes sideswipe_analytic PkgConfig::BULLET)
sideswipe_add_library(render render sideswipe_core PNG::PNG ${CMAKE_DL_LIBS})
# The renderer's OpenGL part (render/gl/): a module opened at run time by the first FrameRenderer,
# so only the commands that draw load libOSMesa and with it libLLVM (about 80 ms and 50 MB at
# start-up otherwise). Every executable that links the renderer depends on it being built.
file(GLOB _gl_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/render/gl/*.cpp)
add_library(sideswipe_gl MODULE ${_gl_sources})
target_link_libraries(sideswipe_gl PRIVATE sideswipe_render PkgConfig::OSMESA)
set_target_properties(sideswipe_gl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(sideswipe_render PRIVATE
                           SIDESWIPE_GL_MODULE_PATH="$<TARGET_FILE:sideswipe_gl>")
# The one entry point that runs a model (src/models/): the only caller of the planar integrator
# and of the Bullet scene outside analytic/ and scenes/.
sideswipe_add_library(models src/models sideswipe_analytic sideswipe_scenes)
sideswipe_add_library(studies src/studies sideswipe_models NLopt::nlopt)
sideswipe_add_library(diagnose src/diagnose sideswipe_models sideswipe_studies NLopt::nlopt)
# Markdown, CSV and plots from the results values of studies/ and diagnose/; runs no model.
sideswipe_add_library(report src/report sideswipe_studies sideswipe_diagnose)
target_link_libraries(sideswipe_report PRIVATE nlohmann_json::nlohmann_json)

# --- The `sideswipe` executable (needs the planar model). --------------------------------------
file(GLOB SIDESWIPE_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
# Built once analytic/planar_model.cpp (SimulatePlanar) exists; the glob above re-runs configure
# when it appears.
if(TARGET sideswipe_analytic AND SIDESWIPE_CLI_SOURCES
   AND EXISTS ${PROJECT_SOURCE_DIR}/analytic/planar_model.cpp)
  add_executable(sideswipe ${SIDESWIPE_CLI_SOURCES})
  target_link_libraries(sideswipe PRIVATE ${SIDESWIPE_LIBRARIES} CLI11::CLI11
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(sideswipe PRIVATE
                             SIDESWIPE_VERSION="${SIDESWIPE_VERSION_STRING}")
  set_target_properties(sideswipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  add_dependencies(sideswipe sideswipe_gl)
else()
  message(WARNING "sideswipe: analytic/planar_model.cpp or src/cli/ sources missing; the sideswipe "
                  "executable and tests/cli are not built")
endif()

# --- Tests: one GoogleTest executable per tests/<folder>. --------------------------------------
# Files named *_slow_test.cpp go into a second executable tests_<folder>_slow with ctest label
# `slow`; all others get label `fast` (`ctest -L fast` runs the quick set).
if(SIDESWIPE_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test-tmp)
  file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*)
  foreach(_dir ${_test_dirs})
    if(NOT IS_DIRECTORY ${_dir})
      continue()
    endif()
    get_filename_component(_folder ${_dir} NAME)
    file(GLOB _all CONFIGURE_DEPENDS ${_dir}/*_test.cpp)
    file(GLOB _slow CONFIGURE_DEPENDS ${_dir}/*_slow_test.cpp)
    set(_fast ${_all})
    if(_slow)
      list(REMOVE_ITEM _fast ${_slow})
    endif()
    # A folder's tests need its library; tests/cli needs the executable.
    if(_folder STREQUAL "cli" AND NOT TARGET sideswipe)
      message(STATUS "sideswipe: tests/cli skipped (no sideswipe executable)")
      continue()
    endif()
    if(NOT _folder STREQUAL "cli" AND NOT _folder STREQUAL "core"
       AND NOT TARGET sideswipe_${_folder})
      message(STATUS "sideswipe: tests/${_folder} skipped (no sideswipe_${_folder} library)")
      continue()
    endif()
    foreach(_kind fast slow)
      if(NOT _${_kind})
        continue()
      endif()
      set(_exe tests_${_folder})
      if(_kind STREQUAL "slow")
        set(_exe tests_${_folder}_slow)
      endif()
      add_executable(${_exe} ${_${_kind}})
      target_link_libraries(${_exe} PRIVATE ${SIDESWIPE_LIBRARIES} GTest::gtest GTest::gtest_main
                            nlohmann_json::nlohmann_json)
      target_compile_definitions(${_exe} PRIVATE
                                 SIDESWIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      add_dependencies(${_exe} sideswipe_gl)
      if(TARGET sideswipe)
        target_compile_definitions(${_exe} PRIVATE SIDESWIPE_BINARY="$<TARGET_FILE:sideswipe>")
        add_dependencies(${_exe} sideswipe)
      endif()
      # Scratch files go under this build folder (TMPDIR), so two checkouts testing at once never
      # share a scratch folder.
      gtest_discover_tests(${_exe} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                           DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                           PROPERTIES LABELS ${_kind}
                           ENVIRONMENT "TMPDIR=${PROJECT_BINARY_DIR}/test-tmp")
    endforeach()
  endforeach()
endif()

# --- The Python module (python/): after the tests, which it adds to. ---------------------------
if(SIDESWIPE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# --- Benchmarks: one executable per bench/*.cpp, never run by ctest. ---------------------------
if(SIDESWIPE_BUILD_BENCH)
  file(GLOB _benches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(_bench ${_benches})
    get_filename_component(_name ${_bench} NAME_WE)
    add_executable(bench_${_name} ${_bench})
    target_link_libraries(bench_${_name} PRIVATE ${SIDESWIPE_LIBRARIES}
                          benchmark::benchmark benchmark::benchmark_main)
    add_dependencies(bench_${_name} sideswipe_gl)
  endforeach()
endif()

# --- Fuzzers (issue "Hardening"): libFuzzer targets, fuzz/*_fuzz.cpp, built with clang. -----------
# Configure with the `fuzz` preset (clang, ASan + UBSan, libFuzzer instrumentation of our code).
option(SIDESWIPE_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(SIDESWIPE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "sideswipe: SIDESWIPE_BUILD_FUZZ needs clang (libFuzzer); use the fuzz preset")
  endif()
  target_compile_options(sideswipe_options INTERFACE -fsanitize=fuzzer-no-link)
  file(GLOB _fuzzers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
  foreach(_fuzzer ${_fuzzers})
    get_filename_component(_name ${_fuzzer} NAME_WE)
    add_executable(${_name} ${_fuzzer})
    target_link_libraries(${_name} PRIVATE ${SIDESWIPE_LIBRARIES})
    target_compile_options(${_name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${_name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${_name} PRIVATE SIDESWIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
