find_package(GTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
include(GoogleTest)

add_executable(cmdp_tests
  test_geometry.cpp
  test_rng.cpp
  test_scene.cpp
  test_box2d_simulator.cpp
  test_cli.cpp
  test_kdtree.cpp
  test_actions.cpp
  test_value_iteration.cpp
  test_full_mdp.cpp
  test_composite.cpp
  test_sarsa.cpp
  test_value_plot.cpp
)
target_link_libraries(cmdp_tests PRIVATE cmdp::cmdp GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  Eigen3::Eigen PkgConfig::CAIRO)
target_compile_options(cmdp_tests PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(cmdp_tests PRIVATE
  CMDP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CMDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CMDP_EXE="$<TARGET_FILE:cmdp_cli>")
add_dependencies(cmdp_tests cmdp_cli)
gtest_discover_tests(cmdp_tests DISCOVERY_TIMEOUT 60)
