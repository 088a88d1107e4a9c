find_package(GTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
include(GoogleTest)

# One binary per folder (a folder per module of the library, and slow/ for the full-size studies),
# each test labelled with its folder: `ctest -L mdp`; `ctest -LE slow` skips the studies and the
# long command-line runs (labelled slow too).
set(CMDP_TEST_FOLDERS space scene engines core nn mdp policy baselines eval io viz cli golden cluster slow)
foreach(folder IN LISTS CMDP_TEST_FOLDERS)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(target cmdp_tests_${folder})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE cmdp::cmdp GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
    box2d::box2d Eigen3::Eigen PkgConfig::CAIRO PkgConfig::HDF5 GIF::GIF yaml-cpp)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # The Box2D engine tests reach its private header (src/engines/box2d), and Box2D itself.
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    CMDP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    CMDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CMDP_EXE="$<TARGET_FILE:cmdp_cli>"
    CMDP_ACT_EXE="$<TARGET_FILE:cmdp_act>"
    CMDP_CLOSED_LOOP_EXE="$<TARGET_FILE:cmdp_closed_loop>"
    CMDP_SHARED_PLAN_DIR="${CMAKE_CURRENT_BINARY_DIR}/shared_plans")
  add_dependencies(${target} cmdp_cli cmdp_act cmdp_closed_loop)
  if(NOT folder STREQUAL slow)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
  endif()
endforeach()

# The noise-free corridor's two plans are built once, by their fixture test, for the study that
# evaluates them (slow/shared_plans.hpp).
gtest_discover_tests(cmdp_tests_slow DISCOVERY_TIMEOUT 60 TEST_FILTER "-NoiseFreeCorridor*" PROPERTIES LABELS slow)
gtest_discover_tests(cmdp_tests_slow DISCOVERY_TIMEOUT 60 TEST_FILTER "NoiseFreeCorridor.*"
  PROPERTIES LABELS slow FIXTURES_REQUIRED noise_free_corridor)
add_test(NAME NoiseFreeCorridorPlans.Build COMMAND cmdp_tests_slow --gtest_filter=NoiseFreeCorridorPlans.Build)
set_tests_properties(NoiseFreeCorridorPlans.Build PROPERTIES LABELS slow FIXTURES_SETUP noise_free_corridor)

# Plan files from the command line: a small plan (fixture), read by h5py, and interrupted builds.
set(CMDP_SMALL_PLAN ${CMAKE_CURRENT_BINARY_DIR}/small_plan.h5)
add_test(NAME PlanFile.WriteSmallPlan
  COMMAND cmdp_cli plan --scene peg_in_hole --method composite --samples 600 --sims 4 --quiet -o ${CMDP_SMALL_PLAN})
set_tests_properties(PlanFile.WriteSmallPlan PROPERTIES FIXTURES_SETUP small_plan LABELS io)
add_test(NAME PlanFile.ReadableWithH5py COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/read_with_h5py.py
  ${CMDP_SMALL_PLAN})
set_tests_properties(PlanFile.ReadableWithH5py PROPERTIES FIXTURES_REQUIRED small_plan SKIP_RETURN_CODE 77 LABELS io)
add_test(NAME PlanFile.InterruptedBuildsResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/interrupt_resume.sh $<TARGET_FILE:cmdp_cli>)
set_tests_properties(PlanFile.InterruptedBuildsResume PROPERTIES RUN_SERIAL TRUE LABELS "io;slow")

# The scenes the defaults are judged on (bench/suite.py) load and can be done.
add_test(NAME Bench.SuiteScenesLoad COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/suite_scenes.sh $<TARGET_FILE:cmdp_cli>)
set_tests_properties(Bench.SuiteScenesLoad PROPERTIES LABELS scene)

# cmdp view's pages in headless Chromium (viewer/test, playwright-core from viewer/node_modules).
add_test(NAME Viewer.PagesInChromium COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/view.sh $<TARGET_FILE:cmdp_cli>
  ${PROJECT_SOURCE_DIR}/viewer)
set_tests_properties(Viewer.PagesInChromium PROPERTIES LABELS viewer)

# Distributed builds under mpirun (two ranks on this machine) against one process.
if(CMDP_MPI)
  find_program(CMDP_MPIRUN NAMES mpirun mpiexec REQUIRED)
  add_test(NAME Cluster.TwoRanksMatchOneProcess
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_build.sh $<TARGET_FILE:cmdp_cli> ${CMDP_MPIRUN})
  set_tests_properties(Cluster.TwoRanksMatchOneProcess PROPERTIES RUN_SERIAL TRUE LABELS "cluster;slow")
endif()

# The Python module's tests (tests/python, pytest), against the CLI beside it.
if(TARGET cmdp_python)
  add_test(NAME Python.Module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.Module PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;CMDP_CLI=$<TARGET_FILE:cmdp_cli>")
endif()

# cmdp_act's fuzz target over its seed corpus (fuzz/corpus/act), in this build: the replaying
# program, or in a libFuzzer build (CMDP_FUZZ) the fuzzer itself, which runs the files it is given once.
file(GLOB CMDP_ACT_SEEDS ${PROJECT_SOURCE_DIR}/fuzz/corpus/act/*)
if(TARGET fuzz_act_replay)
  add_test(NAME Fuzz.ActCorpusReplays COMMAND fuzz_act_replay ${CMDP_ACT_SEEDS})
elseif(TARGET fuzz_act)
  add_test(NAME Fuzz.ActCorpusReplays COMMAND fuzz_act ${CMDP_ACT_SEEDS})
endif()
if(TEST Fuzz.ActCorpusReplays)
  set_tests_properties(Fuzz.ActCorpusReplays PROPERTIES LABELS policy)
endif()
