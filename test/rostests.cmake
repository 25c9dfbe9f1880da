# Behaviour tests (rostest): wheelchair_rostest(<feature> [ARGS name:=value ...]); each
# test/<feature>.test launches the shared simulator fixture (test/sim_fixture.launch) with
# what the behaviour needs and runs test/<feature>_test.cpp (or .py).
wheelchair_rostest(encoder_drift ARGS direction:=ccw)
wheelchair_rostest(encoder_drift ARGS direction:=cw)
wheelchair_rostest(encoder_faults ARGS fault:=wrap16)
wheelchair_rostest(encoder_faults ARGS fault:=wrap32)
wheelchair_rostest(encoder_faults ARGS fault:=glitch)
wheelchair_rostest(odometry_time_jump)
wheelchair_rostest(depth_pipeline ARGS lockstep:=false rate:=1.0)
wheelchair_rostest(depth_pipeline ARGS lockstep:=true rate:=0)
wheelchair_rostest(controller_stale_pose)
wheelchair_rostest(fallback_featureless_wall)
wheelchair_rostest(fused_control)
wheelchair_rostest(planner_goals)
wheelchair_rostest(obstacle_stop)
wheelchair_rostest(replay)
wheelchair_rostest(rviz_screenshot)
wheelchair_rostest(self_calibration)
