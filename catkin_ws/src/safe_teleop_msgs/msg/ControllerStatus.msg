# Status of the whole-body controller, published by safe_teleop_bridge.
Header header

# Controller state.
uint8 RUNNING=0           # solving and commanding
uint8 IDLE=1              # no arm engaged: holding position
uint8 WAITING_FOR_STATE=2 # no /joint_states yet
uint8 HALT_STALE_REFERENCE=3
uint8 HALT_STALE_JOINT_STATE=4
uint8 HALT_QP_FAILURE=5
uint8 HALT_BAD_INPUT=6    # NaN or out-of-range input
uint8 state
string message

# QP solve: wall time (microseconds) and the solver's status string.
float64 solve_time_us
string qp_status

# Collision avoidance.
bool avoidance_enabled
uint32 obstacle_count
float64 min_self_distance_m      # smallest capsule-capsule distance (m)
float64 min_obstacle_distance_m  # smallest link-obstacle distance (m); inf when no obstacle
uint32 active_constraint_count
string[] active_pairs            # "link_a|link_b" or "link|obstacle_id" of constraints in the QP
