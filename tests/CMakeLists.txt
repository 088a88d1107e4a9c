find_package(GTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
include(GoogleTest)

# One folder per module of the library (space/, scene/, engines/, mdp/, ...), one binary.
add_executable(cmdp_tests
  baselines/sarsa.cpp
  baselines/waypoint.cpp
  cli/cli.cpp
  cluster/ledger.cpp
  core/noise.cpp
  core/parameters.cpp
  core/rng.cpp
  engines/box2d_simulator.cpp
  engines/bullet_simulator.cpp
  engines/engine_properties.cpp
  engines/world.cpp
  eval/noise_free_search.cpp
  eval/perturbation.cpp
  golden/golden.cpp
  golden/shared_plans.cpp
  io/artifact.cpp
  mdp/composite.cpp
  mdp/defaults.cpp
  mdp/full_mdp.cpp
  mdp/refinement.cpp
  mdp/se3_pipeline.cpp
  mdp/value_iteration.cpp
  nn/kdtree.cpp
  policy/localization.cpp
  policy/runtime.cpp
  scene/mesh.cpp
  scene/scene.cpp
  space/geometry.cpp
  space/point_robot.cpp
  space/se3_space.cpp
  space/space.cpp
  viz/plots.cpp
  viz/views3d.cpp
)
target_link_libraries(cmdp_tests PRIVATE cmdp::cmdp GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  box2d::box2d Eigen3::Eigen PkgConfig::CAIRO PkgConfig::HDF5 GIF::GIF)
target_compile_options(cmdp_tests PRIVATE -Wall -Wextra -Wpedantic)
# The Box2D engine tests reach its private header (src/engines/box2d), and Box2D itself.
target_include_directories(cmdp_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cmdp_tests PRIVATE
  CMDP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CMDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CMDP_EXE="$<TARGET_FILE:cmdp_cli>"
  CMDP_ACT_EXE="$<TARGET_FILE:cmdp_act>"
  CMDP_SHARED_PLAN_DIR="${CMAKE_CURRENT_BINARY_DIR}/shared_plans")
add_dependencies(cmdp_tests cmdp_cli cmdp_act)

# Labels: `ctest -L unit` runs in seconds (no end-to-end planning), `-L e2e` plans small problems
# end to end, `-L slow` holds the full-size studies. The slow tests that evaluate the same plans
# share them (tests/shared_plans.hpp): the fixture SharedPlans.* builds them first.
set(CMDP_SLOW_TESTS "Refinement.*:CompositeMdp.NarrowCorridorPrefersTheAngledSide:\
CompositeMdp.EndToEndBeatsTheWaypointControllerOnTheSameTrials:CompositeMdp.BlockIntoOpeningBeatsTheWaypointController:\
RobustPlanning.*:Se3Pipeline.CompositePlans*")
set(CMDP_SHARED_PLAN_TESTS "NoiseFreeSearch.CorridorPolicyIsNearTheBestNoiseFreePaths:\
CompositeMdp.NoiseFreeCorridorBluntFirstDoesNotJam")
set(CMDP_E2E_TESTS "Runtime.*:LocalizingExecutor.*:World.RobustPlans*:Artifact.*:Cli.*:*GoldenDigest*:FullMdp.*:CompositeMdp.*:NoiseFreeSearch.*:*Plots*:*EveryScene*:\
Scene.CliExitsWithCode2OnEveryBadScene")
gtest_discover_tests(cmdp_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "*-${CMDP_E2E_TESTS}:${CMDP_SLOW_TESTS}:${CMDP_SHARED_PLAN_TESTS}:SharedPlans.*"
  PROPERTIES LABELS unit)
gtest_discover_tests(cmdp_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "${CMDP_E2E_TESTS}-${CMDP_SLOW_TESTS}:${CMDP_SHARED_PLAN_TESTS}"
  PROPERTIES LABELS e2e)
gtest_discover_tests(cmdp_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${CMDP_SLOW_TESTS}" PROPERTIES LABELS slow)
gtest_discover_tests(cmdp_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${CMDP_SHARED_PLAN_TESTS}"
  PROPERTIES LABELS slow FIXTURES_REQUIRED shared_plans)
add_test(NAME SharedPlans.NoiseFreeCorridor COMMAND cmdp_tests --gtest_filter=SharedPlans.NoiseFreeCorridor)
set_tests_properties(SharedPlans.NoiseFreeCorridor PROPERTIES LABELS slow FIXTURES_SETUP shared_plans)

# Plan files from the command line: a small plan (fixture), read by h5py, and interrupted builds.
set(CMDP_SMALL_PLAN ${CMAKE_CURRENT_BINARY_DIR}/small_plan.h5)
add_test(NAME PlanFile.WriteSmallPlan
  COMMAND cmdp_cli plan --scene peg_in_hole --method composite --samples 600 --sims 4 --quiet -o ${CMDP_SMALL_PLAN})
set_tests_properties(PlanFile.WriteSmallPlan PROPERTIES FIXTURES_SETUP small_plan LABELS e2e)
add_test(NAME PlanFile.ReadableWithH5py COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/read_with_h5py.py
  ${CMDP_SMALL_PLAN})
set_tests_properties(PlanFile.ReadableWithH5py PROPERTIES FIXTURES_REQUIRED small_plan SKIP_RETURN_CODE 77 LABELS e2e)
add_test(NAME PlanFile.InterruptedBuildsResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/interrupt_resume.sh $<TARGET_FILE:cmdp_cli>)
set_tests_properties(PlanFile.InterruptedBuildsResume PROPERTIES RUN_SERIAL TRUE LABELS slow)

# Distributed builds under mpirun (two ranks on this machine) against one process.
if(CMDP_MPI)
  find_program(CMDP_MPIRUN NAMES mpirun mpiexec REQUIRED)
  add_test(NAME Cluster.TwoRanksMatchOneProcess
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/mpi_build.sh $<TARGET_FILE:cmdp_cli> ${CMDP_MPIRUN})
  set_tests_properties(Cluster.TwoRanksMatchOneProcess PROPERTIES RUN_SERIAL TRUE LABELS slow)
endif()

# The Python module's tests (tests/python, pytest), against the CLI beside it.
if(TARGET cmdp_python)
  add_test(NAME Python.Module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.Module PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS e2e
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;CMDP_CLI=$<TARGET_FILE:cmdp_cli>")
endif()
