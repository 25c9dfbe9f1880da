# One registration of the ICP odometry (paper III-B): the motion of the base frame between the
# previous registered cloud and this one, moved from the camera frame by the extrinsic (eq. 4).
Header header                          # stamp: this cloud's stamp; frame_id: the base frame
time previous_stamp                    # the previous registered cloud's stamp
geometry_msgs/Transform increment      # base(previous_stamp) -> base(stamp), from ICP (eq. 3, 4)
geometry_msgs/Transform prior          # the same from the encoders, the registration's seed (eq. 2)
float64[36] covariance                 # of the increment (x y z roll pitch yaw), from the registration's Hessian
float64[36] information                # the Hessian itself (same order); its small eigenvalues mark degenerate directions
float64 fitness                        # mean squared inlier residual [m^2]
float64 inlier_ratio                   # inlier correspondences / source points
int32 iterations
bool converged
int32 source_points
int32 target_points
float64 processing_ms                  # preprocessing + registration
