# Install rules for wheelchair_nav (catkin_make install; CMakeLists.txt includes this after the
# executables' foreach, whose NODE_SOURCES it reuses). The installed package finds its data as
# $(find wheelchair_nav) = share/wheelchair_nav: the nodelets' and tools' defaults are resolved at
# start-up through ROS_PACKAGE_PATH (wheelchair_nav/ros/common/package_directory.hpp), never from the
# source tree. test/install_space_check.py installs to a temporary prefix and runs the stack from it.
#
# Handled by catkin itself, nothing to add here: package.xml (catkin_package), the generated
# message headers and Python modules (add_message_files / generate_messages), the
# dynamic_reconfigure headers and Python modules (generate_dynamic_reconfigure_options), and the
# Python library src/wheelchair_nav (catkin_python_setup, setup.py).

# Libraries: the core, the nodelet library and the Kinect driver's (nodelet_plugins.xml names
# lib/libwheelchair_nav_nodelets and lib/libwheelchair_nav_kinect, relative to the package's prefix,
# which CATKIN_PACKAGE_LIB_DESTINATION is).
install(TARGETS wheelchair_nav_core wheelchair_nav_nodelets wheelchair_nav_kinect
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})

# Plain nodes (src/nodes: square_driver, avoid_driver) and command-line tools (src/tools:
# calibrate_from_bag, bench_icp, bench_map, bench_plan, bench_render), where `rosrun` and the
# launch files' pkg="wheelchair_nav" type="..." find them: lib/wheelchair_nav/.
set(wheelchair_nav_programs)
foreach(_src ${NODE_SOURCES})
  get_filename_component(_name ${_src} NAME_WE)
  list(APPEND wheelchair_nav_programs ${_name})
endforeach()
install(TARGETS ${wheelchair_nav_programs}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Headers (include/wheelchair_nav/<capability>, include/wheelchair_nav/ros/<capability>): catkin_package exports
# INCLUDE_DIRS include, so dependants compile against them.
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")

# The nodelet plugin description (package.xml's <export><nodelet plugin="${prefix}/nodelet_plugins.xml"/>).
install(FILES nodelet_plugins.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# What the launch files reach through $(find wheelchair_nav): launch/, config/ (with chairs/),
# worlds/, urdf/, rviz/; cfg/ for reference (the generated code is installed by catkin).
install(DIRECTORY launch config worlds urdf rviz cfg
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Python scripts with a shebang, to lib/wheelchair_nav/ (rosrun wheelchair_nav <script>.py).
# They import the package's Python library, src/wheelchair_nav (installed by catkin_python_setup
# with the generated wheelchair_nav.msg to lib/python3/dist-packages/wheelchair_nav), and
# demo_paper (a module, no shebang), bench_square and bench_avoid from their own directory, so
# demo_paper goes beside them; they read the package's data through rospkg
# (wheelchair_nav.launch.package_root) and run its executables where roslib finds them.
catkin_install_python(PROGRAMS
  scripts/bench_avoid.py
  scripts/bench_faults.py
  scripts/bench_matrix.py
  scripts/bench_selfcal.py
  scripts/bench_soak.py
  scripts/bench_square.py
  scripts/chair_urdf.py
  scripts/crash_node.py
  scripts/demo.py
  scripts/plot_avoid.py
  scripts/plot_trajectories.py
  scripts/test_summary.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/demo_paper.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# launch/rviz.launch runs "/usr/bin/python3 $(find wheelchair_nav)/scripts/chair_urdf.py": in an
# install space $(find) is share/wheelchair_nav, so the script is needed there too.
install(PROGRAMS scripts/chair_urdf.py
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)

# Not installed: test/ (the gtests and rostests run from the devel space), doc/, results/.
