# State of the rotate-then-translate base controller, published on every change and at 1 Hz.
Header header
string phase              # idle | rotating | translating | final_rotation | done | stopped
string reason             # why it stopped, if it did (stale pose, cancelled, ...)
uint32 goal_id            # number of goals accepted so far (the current goal's id)
uint32 waypoint_index
uint32 waypoint_count
bool pose_stale
time path_stamp           # header.stamp of the last path taken or refused: the path's id (0: none yet,
                          # or an unstamped path, which is refused)
