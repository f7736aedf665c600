cmake_minimum_required(VERSION 3.16)
project(droplet_sph C CXX)

# The numeric core never depends on ROS. With DROPLET_SPH_WITH_ROS=OFF (or when
# catkin is not installed) only the core, the CLI runner and the core tests are built.
option(DROPLET_SPH_WITH_ROS "Build the ROS layer (needs catkin/roscpp)" ON)
option(DROPLET_SPH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DROPLET_SPH_BUILD_BENCH "Build the benchmarks in bench/" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Nothing here reads errno after a math call: without this each std::sqrt carries a branch to
# the library for errno, and the loops over pairs cannot be vectorised. The same bits.
add_compile_options(-fno-math-errno)
# AVX2 (4 doubles a vector instead of SSE2's 2) where the build machine has it: "auto" (the
# default) asks the CPU, ON / OFF force it. -mavx2 without -mfma: the compiler fuses no
# multiply-add, so the results are the same bits as without (bench/RESULTS.md).
set(DROPLET_SPH_AVX2 auto CACHE STRING "Build for AVX2: auto (when this machine has it), ON, OFF")
if(DROPLET_SPH_AVX2 STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" DROPLET_SPH_HOST_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  set(DROPLET_SPH_USE_AVX2 ${DROPLET_SPH_HOST_AVX2})
else()
  set(DROPLET_SPH_USE_AVX2 ${DROPLET_SPH_AVX2})
endif()
if(DROPLET_SPH_USE_AVX2)
  add_compile_options(-mavx2)
endif()
message(STATUS "droplet_sph: AVX2 ${DROPLET_SPH_USE_AVX2}")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)

if(DROPLET_SPH_WITH_ROS)
  find_package(catkin QUIET COMPONENTS roscpp std_msgs sensor_msgs message_generation rostest rosbag
                                     dynamic_reconfigure visualization_msgs tf2_ros std_srvs rosgraph_msgs
                                     diagnostic_msgs)
  if(NOT catkin_FOUND)
    message(WARNING "catkin/roscpp not found: building the ROS-free core only")
    set(DROPLET_SPH_WITH_ROS OFF)
  endif()
endif()

if(DROPLET_SPH_WITH_ROS)
  add_message_files(DIRECTORY msg FILES ContactAngle.msg SpreadFactor.msg SolverStatus.msg)
  add_service_files(DIRECTORY srv FILES SetContactAngle.srv Control.srv LoadScene.srv SaveSnapshot.srv
                    LoadCheckpoint.srv)
  generate_messages(DEPENDENCIES std_msgs)
  generate_dynamic_reconfigure_options(cfg/DropletSph.cfg)  # live tuning (the node's DropletSphConfig)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES droplet_sph_core
    CATKIN_DEPENDS roscpp std_msgs sensor_msgs message_runtime dynamic_reconfigure visualization_msgs tf2_ros
                   std_srvs rosgraph_msgs diagnostic_msgs)
endif()

# Executables land in the devel space's lib/droplet_sph in both modes (where catkin, rosrun
# and roslaunch look for them), so scripts have one path. scripts/build.sh puts the devel
# space at the repository's devel/ (CATKIN_DEVEL_PREFIX): rosrun ignores everything below a
# package's own build/ folder.
if(NOT DEFINED CATKIN_DEVEL_PREFIX)
  set(CATKIN_DEVEL_PREFIX ${CMAKE_BINARY_DIR}/devel)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})

# ---------------------------------------------------------------- core (no ROS)
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(droplet_sph_core ${CORE_SOURCES})
target_include_directories(droplet_sph_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${HDF5_INCLUDE_DIRS})
target_link_libraries(droplet_sph_core PUBLIC Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES} OpenMP::OpenMP_CXX)

add_executable(droplet_sph_run src/droplet_sph_run.cpp)
target_link_libraries(droplet_sph_run droplet_sph_core)

# ---------------------------------------------------------------- ROS node (thin shell)
if(DROPLET_SPH_WITH_ROS)
  add_library(droplet_sph_ros src/ros/DropletSphNode.cpp src/ros/RosConversions.cpp)
  target_include_directories(droplet_sph_ros PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(droplet_sph_ros droplet_sph_core ${catkin_LIBRARIES})
  add_dependencies(droplet_sph_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  add_executable(droplet_sph_node src/droplet_sph_node.cpp)
  target_link_libraries(droplet_sph_node droplet_sph_ros)

  # The install space (catkin's layout): `cmake --install build --prefix DIR`, then
  # `source DIR/setup.bash`, and rosrun / roslaunch work from there.
  install(TARGETS droplet_sph_node droplet_sph_run
          RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(TARGETS droplet_sph_core droplet_sph_ros
          ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(DIRECTORY include/droplet_sph/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
  install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  catkin_install_python(PROGRAMS scripts/plot_bag.py scripts/run_to_rest.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# ---------------------------------------------------------------- tests
if(DROPLET_SPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # unit.*: fast checks of each piece; validation.*: the physics cases against exact
  # references (method.md 5), seconds to minutes each.
  foreach(suite core validation)
    file(GLOB SUITE_SOURCES CONFIGURE_DEPENDS test/${suite}/*.cpp)
    add_executable(${suite}_tests ${SUITE_SOURCES})
    target_link_libraries(${suite}_tests droplet_sph_core GTest::gtest GTest::gtest_main)
    target_compile_definitions(${suite}_tests PRIVATE DROPLET_SPH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  gtest_discover_tests(core_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
  gtest_discover_tests(validation_tests TEST_PREFIX "validation." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 1500)
  # The CLI end to end: default scene (short), and a bad scene must fail cleanly.
  add_test(NAME unit.cli_default_scene_short
    COMMAND droplet_sph_run ${CMAKE_CURRENT_SOURCE_DIR}/config/scenes/default.yaml
            --out ${CMAKE_CURRENT_BINARY_DIR}/cli_test_out --end-time 0.02)
  add_test(NAME unit.cli_rejects_bad_key
    COMMAND droplet_sph_run ${CMAKE_CURRENT_SOURCE_DIR}/config/scenes/default.yaml
            --out ${CMAKE_CURRENT_BINARY_DIR}/cli_test_bad --set resolution.dx=-1)
  set_tests_properties(unit.cli_rejects_bad_key PROPERTIES WILL_FAIL TRUE)
  add_test(NAME unit.cli_notes_an_angle_outside_the_reached_range
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/check_angle_note.sh $<TARGET_FILE:droplet_sph_run>
            ${CMAKE_CURRENT_SOURCE_DIR}/config/scenes/default.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_test_note)
  if(DROPLET_SPH_WITH_ROS)
    # The real node under a real master (rostest starts its own on a free port).
    add_rostest_gtest(ros_node_test test/ros/node.test test/ros/test_node.cpp test/ros/test_conversions.cpp)
    target_link_libraries(ros_node_test droplet_sph_ros ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(ros_node_test droplet_sph_node)
    target_compile_definitions(ros_node_test PRIVATE DROPLET_SPH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    # Two nodes with different scenes under one master, in their own namespaces.
    add_rostest_gtest(ros_two_nodes_test test/ros/two_nodes.test test/ros/test_two_nodes.cpp)
    target_link_libraries(ros_two_nodes_test ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(ros_two_nodes_test droplet_sph_node droplet_sph_generate_messages_cpp)
    target_include_directories(ros_two_nodes_test PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
    # The node as a simulator: /clock and sim time, std_srvs and the state table, /diagnostics.
    add_rostest_gtest(ros_conventions_test test/ros/conventions.test test/ros/test_conventions.cpp)
    target_link_libraries(ros_conventions_test ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(ros_conventions_test droplet_sph_node droplet_sph_generate_messages_cpp droplet_sph_gencfg)
    target_include_directories(ros_conventions_test PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
    target_compile_definitions(ros_conventions_test PRIVATE DROPLET_SPH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_custom_target(ros_tests_all ALL DEPENDS ros_node_test ros_two_nodes_test ros_conventions_test)
    # The node from the shell: rosrun from the devel space, rostopic, plot_bag,
    # rosbag reindex, ~load_checkpoint, a master restart; rosrun and roslaunch from the
    # install space.
    add_test(NAME ros.rosrun_bags_checkpoint_master_restart_install_space
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/check_rosrun.sh ${CMAKE_CURRENT_SOURCE_DIR}
              ${CMAKE_BINARY_DIR} ${CATKIN_DEVEL_PREFIX} ${CMAKE_BINARY_DIR}/check_rosrun)
    set_tests_properties(ros.rosrun_bags_checkpoint_master_restart_install_space PROPERTIES TIMEOUT 600)
    # From the shell: a parameter of the wrong type, SIGINT / SIGTERM / a launch shutdown end a
    # run as a stop, rostopic hz and rosbag under use_sim_time, a replayed /tf_static, rosrun
    # plot_bag.py.
    add_test(NAME ros.signals_stop_sim_time_bags_rosrun_plot_bag
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/check_sim_conventions.sh ${CMAKE_CURRENT_SOURCE_DIR}
              ${CATKIN_DEVEL_PREFIX} ${CMAKE_BINARY_DIR}/check_sim_conventions)
    set_tests_properties(ros.signals_stop_sim_time_bags_rosrun_plot_bag PROPERTIES TIMEOUT 300)
  endif()
  add_test(NAME unit.cli_stopped_by_a_signal_writes_its_files
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/check_stop.sh $<TARGET_FILE:droplet_sph_run>
            ${CMAKE_CURRENT_SOURCE_DIR}/config/scenes/default.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_test_stop)
  add_test(NAME unit.cli_blowup_exits_3_and_keeps_output
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/check_blowup.sh $<TARGET_FILE:droplet_sph_run>
            ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/blowup.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_test_blowup)
  add_test(NAME unit.cli_restart_after_sigkill_is_bit_identical
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/check_restart.sh $<TARGET_FILE:droplet_sph_run>
            ${CMAKE_CURRENT_SOURCE_DIR}/config/scenes/impact_water.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_test_restart)
  # The same with contact-angle hysteresis: the lines' pinning anchors survive the restart.
  add_test(NAME unit.cli_restart_with_hysteresis_is_bit_identical
    COMMAND ${CMAKE_COMMAND} -E env CHECKPOINT_EVERY=0.1
            bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/check_restart.sh $<TARGET_FILE:droplet_sph_run>
            ${CMAKE_CURRENT_SOURCE_DIR}/config/scenes/cap_hysteresis.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_test_restart_hysteresis
            --set resolution.dx=0.5/30 --set output.frame_interval=0.05 --end-time 0.3)
endif()

# ---------------------------------------------------------------- benchmarks
if(DROPLET_SPH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_throughput bench/bench_throughput.cpp)
    target_link_libraries(bench_throughput droplet_sph_core benchmark::benchmark)
    add_executable(micro_bench bench/micro_bench.cpp)
    target_link_libraries(micro_bench droplet_sph_core benchmark::benchmark)
    target_compile_definitions(micro_bench PRIVATE DROPLET_SPH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()
