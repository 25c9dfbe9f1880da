# One EKF correction step (paper eqs. 5-8): the encoder prediction, the ICP measurement and the
# fused increment of the base frame between two registered clouds.
Header header                          # stamp: the cloud's stamp; frame_id: the base frame
time previous_stamp
geometry_msgs/Transform encoder_increment      # the prediction: the odometry's increment on the learned geometry (self-calibration)
geometry_msgs/Transform icp_increment
geometry_msgs/Transform fused_increment
string motion                          # translation | rotation: which W and V were used
bool icp_converged                     # the registration converged (used or not)
bool icp_used                          # false: the encoder increment stood (the paper's worst case)
string rejection                       # why the ICP increment was not used, if it was not
float64 mahalanobis2                   # squared Mahalanobis distance of the innovation
int32 constrained_directions           # directions the registration constrained (6 = all)
bool encoders_suspect                  # the encoders kept disagreeing with good registrations: ICP corrected them
