# Errors of one pose estimate against motion-capture ground truth (see core/trajectory_metrics.hpp).
Header header
string estimate            # name of the estimate, e.g. "encoder" or "fused"
float64 distance_m         # ground-truth path length
float64 rotation_deg       # ground-truth total absolute rotation
float64 final_pos_err_m
float64 pos_err_pct
float64 max_pos_err_m
float64 heading_err_deg
float64 heading_err_pct
float64 max_heading_err_deg
float64 ate_rmse_m
float64 rpe_trans_per_m
float64 rpe_rot_deg_per_m
int32 samples
