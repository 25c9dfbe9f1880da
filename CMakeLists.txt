cmake_minimum_required(VERSION 3.13)
project(wheelchair_nav)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizer build of the tests: -DWHEELCHAIR_NAV_SANITIZE=ON (address + undefined behaviour).
option(WHEELCHAIR_NAV_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(WHEELCHAIR_NAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(ROS_COMPONENTS
  roscpp nodelet pluginlib tf2 tf2_ros tf2_eigen tf2_geometry_msgs
  geometry_msgs nav_msgs sensor_msgs std_msgs std_srvs rosgraph_msgs topic_tools
  rosbag tf2_msgs visualization_msgs message_filters diagnostic_updater diagnostic_msgs dynamic_reconfigure
  actionlib actionlib_msgs move_base_msgs roslib)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS} message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PCL 1.10 REQUIRED COMPONENTS common io filters features registration kdtree search)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(octomap REQUIRED)  # OCTOMAP_INCLUDE_DIRS, OCTOMAP_LIBRARIES
find_package(ompl REQUIRED)     # OMPL_INCLUDE_DIRS, OMPL_LIBRARIES (Debian's omplConfig.cmake)
find_package(Boost REQUIRED)    # header-only: Boost.Preprocessor (common/same_named_members.hpp)

# The Python library the scripts and the Python tests share (setup.py: src/wheelchair_nav), first:
# the generated wheelchair_nav.msg, .srv and .cfg modules then join it (catkin's order).
catkin_python_setup()

add_message_files(FILES WheelEncoders.msg TrajectoryEvaluation.msg ControllerState.msg IcpIncrement.msg IncrementFusion.msg)
add_service_files(FILES SaveMap.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
# Live-tunable parameters (rqt_reconfigure): the ICP thresholds and the controller's gains.
generate_dynamic_reconfigure_options(cfg/IcpOdometry.cfg cfg/BaseController.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES wheelchair_nav_core wheelchair_nav_nodelets
  CATKIN_DEPENDS ${ROS_COMPONENTS} message_runtime
  DEPENDS EIGEN3 PCL OCTOMAP OMPL Boost)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
include_directories(SYSTEM ${Boost_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
add_definitions(${PCL_DEFINITIONS})

# ROS-free core: algorithms only (Eigen, yaml-cpp, PCL, OpenCV, OctoMap, OMPL), time as seconds.
# Folders by capability (common, sensors, localization/{encoder,icp,fusion}, mapping, planning,
# control, simulation, evaluation); src/ros mirrors them with the ROS layer.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "/src/(ros|tools|nodes|sensors/kinect)/")
add_library(wheelchair_nav_core ${CORE_SOURCES})
target_link_libraries(wheelchair_nav_core yaml-cpp ${PCL_LIBRARIES} ${OpenCV_LIBRARIES} ${OCTOMAP_LIBRARIES} ${OMPL_LIBRARIES})

# Thin ROS wrappers around the core, one nodelet per file, and ROS helpers (src/ros/<capability>).
file(GLOB_RECURSE NODELET_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
list(FILTER NODELET_SOURCES EXCLUDE REGEX "/kinect_driver_nodelet\\.cpp$")
add_library(wheelchair_nav_nodelets ${NODELET_SOURCES})
add_dependencies(wheelchair_nav_nodelets ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
target_link_libraries(wheelchair_nav_nodelets wheelchair_nav_core ${catkin_LIBRARIES})

# The Kinect v1 driver over Debian's libfreenect, in a library of its own: the other nodelets
# never load libfreenect, and the fakenect rostest puts fakenect's libfreenect (which replays a
# recording through the same API) in front of this library only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FREENECT REQUIRED libfreenect)
pkg_get_variable(FREENECT_LIBDIR libfreenect libdir)
set(FAKENECT_LIBRARY_DIR ${FREENECT_LIBDIR}/fakenect)
file(GLOB KINECT_SOURCES CONFIGURE_DEPENDS src/sensors/kinect/*.cpp src/ros/sensors/kinect_driver_nodelet.cpp)
add_library(wheelchair_nav_kinect ${KINECT_SOURCES})
add_dependencies(wheelchair_nav_kinect ${catkin_EXPORTED_TARGETS})
target_include_directories(wheelchair_nav_kinect SYSTEM PRIVATE ${FREENECT_INCLUDE_DIRS})
target_link_libraries(wheelchair_nav_kinect wheelchair_nav_core ${catkin_LIBRARIES} ${FREENECT_LINK_LIBRARIES})

# Plain nodes (drivers of experiments) and command-line tools (benchmarks).
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS src/nodes/*.cpp src/tools/*.cpp)
foreach(src ${NODE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
  target_link_libraries(${name} wheelchair_nav_nodelets wheelchair_nav_core ${catkin_LIBRARIES})
endforeach()

# catkin_make install (sets wheelchair_nav_programs, the executables above).
include(cmake/install_rules.cmake)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Unit tests of the core: test/<capability>/test_<unit>.cpp; of the ROS helpers (no master):
  # test/ros/<capability>/test_ros_<unit>.cpp (the layout of src/). Shared fixtures stay in test/.
  file(GLOB_RECURSE UNIT_TESTS CONFIGURE_DEPENDS test/test_*.cpp)
  foreach(src ${UNIT_TESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
    # The gtests read fixtures (config/, worlds/, test/data/) from the source tree; nothing installed does.
    target_compile_definitions(${name} PRIVATE WHEELCHAIR_NAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(name MATCHES "^test_ros_")
      add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp)
      target_link_libraries(${name} wheelchair_nav_nodelets wheelchair_nav_core ${catkin_LIBRARIES})
    else()
      target_link_libraries(${name} wheelchair_nav_core)
    endif()
  endforeach()

  # Behaviour tests: test/<feature>.test launches the shared simulator fixture plus
  # <feature>_test.cpp (or <feature>_test.py).  Variants of one behaviour differ by launch ARGS.
  function(wheelchair_rostest feature)
    if(EXISTS ${PROJECT_SOURCE_DIR}/test/${feature}_test.py)
      # A Python test node (orchestration: e.g. a second roslaunch): nothing to build.
      add_rostest(test/${feature}.test ${ARGN})
      return()
    endif()
    if(NOT TARGET ${feature}_test)
      add_executable(${feature}_test EXCLUDE_FROM_ALL test/${feature}_test.cpp)
      target_include_directories(${feature}_test PRIVATE ${GTEST_INCLUDE_DIRS})
      add_dependencies(${feature}_test ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
      target_link_libraries(${feature}_test wheelchair_nav_nodelets wheelchair_nav_core
        ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
      if(TARGET tests)
        add_dependencies(tests ${feature}_test)
      endif()
    endif()
    add_rostest(test/${feature}.test ${ARGN} DEPENDENCIES ${feature}_test)
  endfunction()
  include(test/rostests.cmake)
  # Every launch file parses and resolves with its default args (roslaunch-check).
  find_package(roslaunch REQUIRED)
  # The script's "#!/usr/bin/env python3" may find an interpreter without the ROS modules.
  set(roslaunch_check_script "${PYTHON_EXECUTABLE} ${roslaunch_check_script}")
  roslaunch_add_file_check(launch)
  roslaunch_add_file_check(launch/wheelchair_nav.launch sim:=false scheme:=encoder record:=true)
  roslaunch_add_file_check(launch/wheelchair_nav.launch rviz:=true use_nodelets:=false)
  roslaunch_add_file_check(launch/bench_square.launch scheme:=fused mode:=offline)
  # The package as installed: the install rules to a scratch prefix, the simulated stack run from
  # there alone (test/install_space_check.py writes the JUnit file).
  set(install_space_results ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/installspace-check.xml)
  catkin_run_tests_target(installspace check installspace-check.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/install_space_check.py --build-dir ${CMAKE_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR} --devel-dir ${CATKIN_DEVEL_PREFIX} --results ${install_space_results}"
    DEPENDENCIES wheelchair_nav_core wheelchair_nav_nodelets ${wheelchair_nav_programs}
      ${PROJECT_NAME}_generate_messages ${PROJECT_NAME}_gencfg)
  # Unit tests of the Python library (src/wheelchair_nav): test/python/test_<module>.py, plain
  # unittest (no ROS master), its JUnit XML written through rosunit as the gtests write theirs.
  file(GLOB PYTHON_UNIT_TESTS CONFIGURE_DEPENDS test/python/test_*.py)
  foreach(src ${PYTHON_UNIT_TESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_run_tests_target(python ${name} python-${name}.xml
      COMMAND "${PYTHON_EXECUTABLE} ${src} --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/python-${name}.xml")
  endforeach()
endif()
