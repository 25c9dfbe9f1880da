# A* on the inflated grid + OMPL smoothing (paper V-C).
occupied_threshold: 50    # cells >= this are blocked
unknown_is_free: true     # unseen cells may be planned through (the map fills in as the chair turns)
unknown_cost_factor: 1.5  # ... at a cost, so seen free space is preferred
bspline: true
waypoint_spacing: 0.5     # m between the controller's waypoints at most
map_frame: map
base_frame: base_link
tf_timeout: 0.2
