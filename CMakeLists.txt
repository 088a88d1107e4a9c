cmake_minimum_required(VERSION 3.20)
project(cmdp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CMDP_TOP_LEVEL ON)
else()
  set(CMDP_TOP_LEVEL OFF)
endif()
option(CMDP_BUILD_TESTS "Build the GoogleTest suite" ${CMDP_TOP_LEVEL})
option(CMDP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${CMDP_TOP_LEVEL})
# Sanitizer builds (scripts/sanitize.sh): "address,undefined" or "thread". Any report aborts the
# program, so a test that triggers one fails.
set(CMDP_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined | thread | (empty)")
# libFuzzer targets (scripts/fuzz.sh; needs clang): the library is instrumented for coverage too.
option(CMDP_FUZZ "Build the libFuzzer targets in fuzz/ (configure with CXX=clang++-14)" OFF)
if(CMDP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CMDP_SANITIZE)
  add_compile_options(-fsanitize=${CMDP_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CMDP_SANITIZE})
endif()

include(GNUInstallDirs)
find_package(box2d 2.4.1 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(GIF REQUIRED)  # Debian's serial HDF5 (its FindHDF5 needs a C compiler)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# Built-in scenes are compiled into the library so that `--scene NAME` works from any directory.
set(CMDP_SCENES peg_in_hole narrow_corridor block_opening peg_in_hole_3d round_peg_3d)
set(CMDP_SCENE_ENTRIES "")
foreach(scene IN LISTS CMDP_SCENES)
  set(scene_file ${PROJECT_SOURCE_DIR}/scenes/${scene}.yaml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scene_file})
  file(READ ${scene_file} scene_text)
  string(APPEND CMDP_SCENE_ENTRIES
    "    {\"${scene}\", \"scenes/${scene}.yaml\", R\"cmdp_scene(${scene_text})cmdp_scene\"},\n")
endforeach()
configure_file(cmake/builtin_scenes.cpp.in ${PROJECT_BINARY_DIR}/generated/builtin_scenes.cpp @ONLY)

# The library in four targets (docs/architecture.md): the pipeline over the engine interface (core:
# no Box2D, HDF5 or Cairo), the Box2D engine, plan files, pictures; cmdp::cmdp is all four.
add_library(cmdp_core STATIC
  src/error.cpp
  src/geometry.cpp
  src/method.cpp
  src/parameters.cpp
  src/scene/scene.cpp
  src/scene/spaces.cpp
  src/scene/planar_parts.cpp
  src/scene/solid_parts.cpp
  src/scene/plan_block.cpp
  src/mesh.cpp
  src/space/state_space.cpp
  src/space/se2.cpp
  src/space/se3.cpp
  src/noise.cpp
  src/engine/world.cpp
  src/nn/kdtree.cpp
  src/mdp/actions.cpp
  src/mdp/mdp.cpp
  src/mdp/sampler.cpp
  src/mdp/transitions.cpp
  src/mdp/value_iteration.cpp
  src/mdp/contact_sampler.cpp
  src/mdp/reachable.cpp
  src/mdp/goal_reach.cpp
  src/mdp/feedback_option.cpp
  src/mdp/composite_transitions.cpp
  src/mdp/row_builder.cpp
  src/mdp/entry_states.cpp
  src/mdp/refinement.cpp
  src/mdp/sizing.cpp
  src/mdp/persistence.cpp
  src/policy/composite_executor.cpp
  src/policy/localizing_executor.cpp
  src/policy/mdp_policy.cpp
  src/policy/supervisor.cpp
  src/policy/robot_frames.cpp
  src/policy/robot_loop.cpp
  src/baselines/waypoint.cpp
  src/baselines/sarsa.cpp
  src/eval/evaluate.cpp
  src/eval/perturbation.cpp
  src/eval/noise_free_search.cpp
  src/planner.cpp
  src/progress.cpp
  src/interrupt.cpp
  src/cluster/row_codec.cpp
  src/cluster/ledger.cpp
  ${PROJECT_BINARY_DIR}/generated/builtin_scenes.cpp
)
target_link_libraries(cmdp_core PUBLIC Threads::Threads PRIVATE yaml-cpp $<BUILD_INTERFACE:nanoflann::nanoflann>)
target_include_directories(cmdp_core SYSTEM PUBLIC ${RANDOM123_INCLUDE_DIR})
# Compiled in unity batches of 8 files (the tool's build on 2 cores is the README's main job).
set_target_properties(cmdp_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# Files whose file-local names clash with another of the batch, or whose type reaches nanoflann's
# anonymous namespace, compile alone.
set_source_files_properties(src/space/se3.cpp src/mdp/contact_sampler.cpp src/nn/kdtree.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Box2D behind the engine interface, linked privately: no Box2D type in a public header.
add_library(cmdp_box2d STATIC src/engines/box2d/box2d_simulator.cpp)
target_link_libraries(cmdp_box2d PUBLIC cmdp_core PRIVATE box2d::box2d)

# Bullet (double precision) behind the engine interface for SE3, linked privately.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
add_library(cmdp_bullet STATIC src/engines/bullet/bullet_simulator.cpp)
target_link_libraries(cmdp_bullet PUBLIC cmdp_core PRIVATE PkgConfig::BULLET)

# MuJoCo 2.2.2 for SE3 too (issue 33), linked privately. Debian's mujocoConfig.cmake names a qhull
# include directory the package does not install: the library and header are found directly.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(cmdp_mujoco STATIC src/engines/mujoco/mujoco_simulator.cpp)
target_link_libraries(cmdp_mujoco PUBLIC cmdp_core PRIVATE cmdp_bullet ${MUJOCO_LIBRARY})
target_include_directories(cmdp_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})

# DART 6.12 for SE3 too (issue 33), linked privately.
find_package(DART 6.12 REQUIRED CONFIG)
add_library(cmdp_dart STATIC src/engines/dart/dart_simulator.cpp)
target_link_libraries(cmdp_dart PUBLIC cmdp_core PRIVATE cmdp_bullet dart)

# The engine for a scene's space (engines/engines.hpp).
add_library(cmdp_engines STATIC src/engines/engines.cpp src/engines/mixed/mixed_engine.cpp)
target_link_libraries(cmdp_engines PUBLIC cmdp_box2d cmdp_bullet cmdp_mujoco cmdp_dart)

add_library(cmdp_io STATIC src/io/plan_reader.cpp src/io/plan_writer.cpp src/io/chunk_directory.cpp src/io/hdf5_file.cpp)
target_link_libraries(cmdp_io PUBLIC cmdp_core PRIVATE PkgConfig::HDF5 OpenSSL::Crypto)

# What a robot's control loop links (include/cmdp/runtime.hpp): no pictures.
add_library(cmdp_runtime STATIC src/runtime.cpp src/act_lines.cpp)
target_link_libraries(cmdp_runtime PUBLIC cmdp_core cmdp_engines cmdp_io)

add_library(cmdp_viz STATIC
  src/viz/canvas.cpp
  src/viz/value_plot.cpp
  src/viz/views3d.cpp
  src/viz/rollout_plot.cpp
  src/viz/options_plot.cpp
  src/viz/animation.cpp
  src/viz/sweep_plot.cpp
  src/viz/learning_plot.cpp
  src/viz/success_curves_plot.cpp
)
target_link_libraries(cmdp_viz PUBLIC cmdp_core PRIVATE PkgConfig::CAIRO GIF::GIF)

add_library(cmdp INTERFACE)
target_link_libraries(cmdp INTERFACE cmdp_core cmdp_box2d cmdp_bullet cmdp_mujoco cmdp_dart cmdp_engines cmdp_io cmdp_runtime cmdp_viz)
add_library(cmdp::cmdp ALIAS cmdp)
foreach(t cmdp_core cmdp_box2d cmdp_bullet cmdp_mujoco cmdp_dart cmdp_engines cmdp_io cmdp_runtime cmdp_viz)
  add_library(cmdp::${t} ALIAS ${t})
  target_include_directories(${t}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

# The revision at configure time (re-run cmake to refresh it); recorded in plan files.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE CMDP_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR CMDP_GIT_REVISION STREQUAL "")
  set(CMDP_GIT_REVISION unknown)
endif()

# The library's verbs for front ends (include/cmdp/api: plan to a file and resume, evaluate,
# describe, resolve, reports as JSON): the CLI and the Python module call them alike.
add_library(cmdp_api STATIC src/api/report.cpp src/api/plan_files.cpp src/api/evaluation.cpp src/api/describe.cpp
  src/api/view.cpp src/api/viewer_script.cpp)
target_link_libraries(cmdp_api PUBLIC cmdp nlohmann_json::nlohmann_json)
# cmdp view's page script: viewer/src bundled with three.js (npm, pinned in viewer/package-lock.json)
# by esbuild into one file, embedded in the library. Without viewer/node_modules (scripts/setup.sh
# installs it) the library builds without it and `cmdp view` says how to get it.
set(CMDP_VIEWER_ESBUILD ${PROJECT_SOURCE_DIR}/viewer/node_modules/.bin/esbuild)
find_program(CMDP_NODE node)
if(EXISTS ${CMDP_VIEWER_ESBUILD} AND EXISTS ${PROJECT_SOURCE_DIR}/viewer/node_modules/three/package.json AND CMDP_NODE)
  file(GLOB CMDP_VIEWER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/src/*.js)
  set(CMDP_VIEWER_BUNDLE ${PROJECT_BINARY_DIR}/viewer/viewer.js)
  add_custom_command(OUTPUT ${CMDP_VIEWER_BUNDLE}
    COMMAND ${CMDP_VIEWER_ESBUILD} ${PROJECT_SOURCE_DIR}/viewer/src/main.js --bundle --minify --format=iife
            --target=es2020 --log-level=warning --outfile=${CMDP_VIEWER_BUNDLE}
    DEPENDS ${CMDP_VIEWER_SOURCES} ${PROJECT_SOURCE_DIR}/viewer/package-lock.json
    COMMENT "Bundling the viewer's script (three.js) for cmdp view")
  add_custom_target(cmdp_viewer_bundle DEPENDS ${CMDP_VIEWER_BUNDLE})
  add_dependencies(cmdp_api cmdp_viewer_bundle)
  set_source_files_properties(src/api/viewer_script.cpp PROPERTIES
    COMPILE_DEFINITIONS CMDP_VIEWER_SCRIPT="${CMDP_VIEWER_BUNDLE}" OBJECT_DEPENDS ${CMDP_VIEWER_BUNDLE})
  message(STATUS "cmdp view: on (three.js from viewer/node_modules)")
else()
  message(STATUS "cmdp view: off (no viewer/node_modules: bash scripts/setup.sh installs three.js and esbuild)")
endif()
target_include_directories(cmdp_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(cmdp_api PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(cmdp_api PRIVATE CMDP_VERSION="${PROJECT_VERSION}" CMDP_GIT_REVISION="${CMDP_GIT_REVISION}")
set_target_properties(cmdp_api PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(cmdp::cmdp_api ALIAS cmdp_api)

# The command line's layer (apps/: flags, commands, summaries, experiments), used by the CLI and
# its fuzzer.
add_library(cmdp_app STATIC
  apps/cli.cpp
  apps/parameter_flags.cpp
  apps/summary.cpp
  apps/run_method.cpp
  apps/plan_commands.cpp
  apps/plot_commands.cpp
  apps/scene_commands.cpp
  apps/experiments/output.cpp
  apps/experiments/table.cpp
  apps/experiments/sweep.cpp
  apps/experiments/scaling.cpp
  apps/experiments/corridor.cpp
  apps/experiments/tune_waypoint.cpp
  apps/experiments/robustness.cpp)
target_link_libraries(cmdp_app PUBLIC cmdp_api CLI11::CLI11)
target_compile_definitions(cmdp_app PRIVATE CMDP_VERSION="${PROJECT_VERSION}")
target_include_directories(cmdp_app PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_compile_options(cmdp_app PRIVATE -Wall -Wextra -Wpedantic)
# Compiled in two unity batches: its files share CLI11's and nlohmann/json's headers, whose
# parsing and per-file static objects were most of the tool's build time on 2 cores.
set_target_properties(cmdp_app PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)

# examples/: a control loop's interface to a plan, linking only the runtime.
add_executable(cmdp_act examples/act_from_stdin.cpp)
target_link_libraries(cmdp_act PRIVATE cmdp_runtime)
target_compile_options(cmdp_act PRIVATE -Wall -Wextra -Wpedantic)
add_executable(cmdp_closed_loop examples/closed_loop.cpp)
target_link_libraries(cmdp_closed_loop PRIVATE cmdp_runtime)
target_compile_options(cmdp_closed_loop PRIVATE -Wall -Wextra -Wpedantic)

# Distributed transition builds over MPI (docs/cluster.md): Debian's Open MPI. Only the CLI links
# it, and it initialises MPI only when an MPI launcher started it.
find_package(MPI COMPONENTS CXX QUIET)
option(CMDP_MPI "Spread cmdp plan's transition builds over MPI ranks" ${MPI_CXX_FOUND})
if(CMDP_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "CMDP_MPI needs MPI (apt-get install libopenmpi-dev openmpi-bin)")
  endif()
  add_library(cmdp_mpi STATIC src/cluster/mpi_cluster.cpp src/cluster/dealing.cpp src/cluster/transport.cpp)
  target_link_libraries(cmdp_mpi PUBLIC cmdp_core PRIVATE MPI::MPI_CXX)
  target_include_directories(cmdp_mpi PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(cmdp_mpi PRIVATE -Wall -Wextra -Wpedantic)
endif()

add_executable(cmdp_cli apps/cmdp.cpp)
set_target_properties(cmdp_cli PROPERTIES OUTPUT_NAME cmdp)
target_link_libraries(cmdp_cli PRIVATE cmdp_app)
if(CMDP_MPI)
  target_link_libraries(cmdp_cli PRIVATE cmdp_mpi)
  target_compile_definitions(cmdp_cli PRIVATE CMDP_WITH_MPI)
endif()
target_compile_options(cmdp_cli PRIVATE -Wall -Wextra -Wpedantic)

# The Python module (python/, docs/python.md), when pybind11 and Python's headers are found. Built
# for Debian's interpreter, whose numpy, pytest and matplotlib apt installs, unless another is named
# with -DPython3_EXECUTABLE=...
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
option(CMDP_BUILD_PYTHON "Build the cmdp Python module" ${pybind11_FOUND})
if(CMDP_BUILD_PYTHON)
  if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
    message(FATAL_ERROR "CMDP_BUILD_PYTHON needs pybind11 and Python's headers (apt-get install pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

if(CMDP_FUZZ)
  foreach(target fuzz_scene fuzz_scene_plan fuzz_plan_file fuzz_cli fuzz_mesh fuzz_act)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE cmdp::cmdp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(fuzz_cli PRIVATE cmdp_app)
endif()
# cmdp_act's fuzz target replayed over its corpus by ctest in the ordinary build (the libFuzzer
# build explores further: scripts/fuzz.sh).
if(CMDP_BUILD_TESTS AND NOT CMDP_FUZZ)
  add_executable(fuzz_act_replay fuzz/fuzz_act.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_act_replay PRIVATE cmdp_runtime)
endif()

if(CMDP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CMDP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Install + exported package: find_package(cmdp CONFIG) gives cmdp::cmdp.
include(CMakePackageConfigHelpers)
install(TARGETS cmdp cmdp_core cmdp_box2d cmdp_bullet cmdp_mujoco cmdp_dart cmdp_engines cmdp_io cmdp_runtime cmdp_viz cmdp_api EXPORT cmdpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS cmdp_cli cmdp_act cmdp_closed_loop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/cmdp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cmdp/scenes)
install(EXPORT cmdpTargets NAMESPACE cmdp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cmdp)
configure_package_config_file(cmake/cmdpConfig.cmake.in ${PROJECT_BINARY_DIR}/cmdpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cmdp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmdpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmdpConfig.cmake ${PROJECT_BINARY_DIR}/cmdpConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cmdp)
