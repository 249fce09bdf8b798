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
uint8 HALT_TRACKING_DIVERGED=7  # |q_command - q_measured| > ~node/max_tracking_error: holding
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
string[] limiting_pairs           # the subset of active_pairs whose row is tight at the QP solution:
                                 # these constraints are what holds or slows the motion now
string[] limiting_joints          # joints held at a position limit at the QP solution

# Closed loop on /joint_states (docs/controller.md, "Closed loop").
float64 tracking_error           # max |q_integration - q_measured| over the active dofs (rad or m)
float64 joint_state_age_s        # age of the last complete /joint_states (s)

# Certified command (docs/controller.md, "Certified command").
float64 command_scale            # qdot was scaled by this so that q + qdot*lead passed the check (1: not)
float64 min_command_margin_m     # smallest distance minus required distance at the published point (m)

# Coverage and degraded states.
uint32 dropped_pairs             # pairs closer than d_i left out of the QP (beyond max_pairs, the farthest)
string[] rejected_obstacles      # "<id>: why" of the collision objects dropped in the last 10 s

# Real time: wake-up lateness of the control thread over its last 2500 cycles (microseconds).
float64 loop_period_error_p50_us
float64 loop_period_error_p99_us
float64 loop_period_error_max_us

# Real time: who made the loop late (docs/controller.md, "Real time"). Counts since the loop
# started (a test compares two statuses); a cycle is its wake-up to its hand-over (wall time).
uint64 loop_cycles               # control cycles run
uint64 loop_overruns             # the node's own: cycles whose own time (CPU time, plus the time
                                 # blocked on a lock or I/O) exceeded the period
uint64 loop_preempted_cycles     # cycles longer than the period whose own time did not: they
                                 # waited for a CPU or the host paused the VM (not the node)
uint64 loop_late_wakeups         # wake-ups more than one period late although the cycle before
                                 # had ended in time (the scheduler or the host)
uint64 loop_catchup_cycles       # samples more than one period late because the cycle before
                                 # ended after their slot (after a late wake-up or a long cycle)
float64 loop_cycle_cpu_p99_us    # CPU time of the control thread per cycle, last 2500 cycles
float64 loop_cycle_cpu_max_us
float64 loop_cycle_wall_max_us   # longest cycle (wall) since start, the shutdown cycle excluded
float64 host_steal_ms            # CPU time the host took from this VM (all CPUs, /proc/stat
                                 # steal) over the last 2500 cycles' time; NaN where not known
