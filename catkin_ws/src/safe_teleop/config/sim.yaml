# The pybullet twin (sim_node, `safe-teleop replay`, `safe-teleop bench pilot`).
twin:
  rate_hz: 50.0                  # control / step rate of the twin, Hz
  enforce_velocity_limits: true  # clamp each step's joint motion to the URDF velocity limit (bool)
  clearance_query_m: 0.30        # distances beyond this are reported as this value, m
  attach_grasped: true           # a closing hand picks up the nearest small object (bool)
  attach_distance_m: 0.12        # ... whose centre is within this of the grasp frame, m
camera:                          # the head xtion (TIAGo: 640 x 480, ~58 deg horizontal FOV)
  width: 320                     # image width, px
  height: 240                    # image height, px
  hfov_deg: 58.0                 # horizontal field of view, degrees
  near_m: 0.05                   # near clip plane, m
  far_m: 5.0                     # far clip plane, m
  cull_links: true               # hide robot links outside the view while rendering (same image, faster) (bool)
  cull_margin_m: 0.10            # the culling bounding spheres are grown by this, m
replay:
  settle_s: 0.5                  # time simulated after the operator's last waypoint, s
  controller: auto               # auto (core when built) | core | ik_baseline
  rate_hz: 500.0                 # control rate of replays and the bench: the bridge's, Hz
  record_every: 5                # measure clearance/contacts every n-th control step (-): 100 Hz
  support_surface: true          # with avoidance, the table plane from the head cloud is an obstacle (bool)
  furniture: true                # ... and a shelf's board / back panel over and behind it (support_board, support_back; bool)
  bystanders: true               # with avoidance, every segmented object (named or not) is an obstacle bystander_<k> (bool)
  bystander_d_safety_m: 0.01     # ... with this own safety distance, m
  bystander_exclude: []          # ... for every capsule but these (fnmatch); the object a hand reaches for is released for it (docs/sim.md)
  away_settle_s: 1.0             # bench pilot "away from obstacles": time since the last tight
                                 # velocity-damping constraint, s (5 / K_C, K_C = 5 1/s)
node:
  camera_rate_hz: 8.0            # head camera topics (image, camera_info, points, segmentation), Hz
  joint_state_rate_hz: 50.0      # /joint_states and /tf, Hz
  contacts_rate_hz: 10.0         # /sim/contacts, Hz
  command_timeout_s: 0.5         # a base twist older than this is dropped (stop), s
