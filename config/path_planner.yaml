# A* on the inflated grid + OMPL smoothing (paper V-C).
occupied_threshold: 50    # cells >= this are blocked
unknown_is_free: true     # unseen cells may be planned through (the map fills in as the chair turns)
unknown_cost_factor: 1.5  # ... at a cost, so seen free space is preferred
bspline: true
waypoint_spacing: 0.5     # m between the controller's waypoints at most
map_frame: map
base_frame: base_link
tf_timeout: 0.2
# The move_base action (move_base_msgs/MoveBaseAction) beside move_base_simple/goal.
action_name: move_base    # its namespace: move_base/goal, move_base/feedback, move_base/result, ...
goal_tolerance: 0.25      # m: SUCCEEDED only with the controller done this near the goal (by the pose in map_frame)
controller_timeout: 2.0   # s: a path the base controller has not taken by then (controller_state): ABORTED
stopped_timeout: 20.0     # s: the controller stopped this long (obstacle held, stale pose) without a replan: ABORTED
# The planner plans from a pose up to pose_timeout old and stamps the path with it; the controller
# refuses a path older than its max_path_age (2.0 s, base_controller.yaml) on arrival: 1.0 s leaves
# 1.0 s for planning and transport (A* + smoothing: 1.8 ms at p95, docs/results.md), and a pose
# 1 s old has stopped the chair already (the controller's pose_timeout: 0.5 s).
# test_planner_path_age_margin checks pose_timeout + 0.5 s <= max_path_age.
pose_timeout: 1.0         # s without the chair's pose (map_frame -> base_frame): ABORTED; older: not planned from
feedback_rate: 5.0        # Hz: feedback (the chair's pose) and the checks of the timeouts above
# The grid may grow or roll between messages (obstacle_mapper's grid_mode): a goal beyond it is
# planned through unknown cells (with unknown_is_free) on the grid grown to reach it.
off_map_margin: 1.0       # m of unknown cells beyond an off-map start, goal or path point
max_grid_cells: 4000000   # ... within this many cells (A* keeps 16 bytes per cell); beyond: goal_invalid
# A goal given in another frame (a move_base goal in map, the planner on odom) placed again at
# each feedback tick: moved this far from where its path leads (initialpose moved map -> odom),
# the chair stops and the path is planned again to where the goal now is.
goal_jump_distance: 0.10  # m
goal_jump_angle: 0.10     # rad
