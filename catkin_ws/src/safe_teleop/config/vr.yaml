# vr_node / vr_calibrate parameters (safe_teleop.vr.params.VrParams). Frames: the VR tracking
# frame (OpenVR standing universe: y up, metres) is rotated into the robot world frame.
rate_hz: 100.0                 # Hz, reference publishing rate of the fixed-rate loop (>= 90)
# world_frame: unset here: the shared /safe_teleop/world_frame (world in the twin, odom on the
#              robot: config/robot.yaml) names the frame of the published references
tool_frames:                   # tf frames of the end effectors (re-engagement starts from them);
                               # the frames the bridge tracks (bridge.yaml left_ee_link/right_ee_link)
  left: hand_left_grasping_frame
  right: hand_right_grasping_frame
position_scale: 0.7            # robot metres per controller metre (dimensionless, 0.5 .. 1.0)
q_world_vr: [0.5, -0.5, -0.5, 0.5]  # rotation VR frame -> world (quaternion x y z w): the operator
                               # facing the robot's +x: VR -z -> world +x, VR +x -> world -y, VR +y -> world +z
home:                          # references before the first engagement when tf gives no pose
  left:  [0.55, 0.25, 0.85, 0.0, 0.0, 0.0, 1.0]   # world frame: x y z (m), qx qy qz qw
  right: [0.55, -0.25, 0.85, 0.0, 0.0, 0.0, 1.0]  # world frame: x y z (m), qx qy qz qw
backend: openvr                # openvr (Vive controllers) | replay (CSV/bag) | scripted (twin)
mapping: ""                    # buttons YAML path ("" = this package's config/vr_buttons.yaml)
workspace: ""                  # workspace box YAML from vr_calibrate ("" = no clamping, no haptics)
wait_for_tf_s: 5.0             # s, wait this long at start for the tool frames on tf
filter:                        # One-Euro filters of the controller pose
  position:
    min_cutoff_hz: 3.0         # Hz, cutoff at rest (lag <= 1/(2 pi min_cutoff) = 0.053 s)
    beta: 10.0                 # Hz per m/s, cutoff increase with hand speed
    d_cutoff_hz: 5.0           # Hz, cutoff of the velocity estimate (the feedforward)
  orientation:
    min_cutoff_hz: 3.0         # Hz, cutoff at rest
    beta: 1.0                  # Hz per rad/s, cutoff increase with turning speed
    d_cutoff_hz: 5.0           # Hz, cutoff of the angular velocity estimate
  max_lag_s: 0.06              # s, the filters must not lag more (checked against min_cutoff_hz)
tracking:                      # tracking loss: disengage, vibrate, log; a fresh clutch press resumes
  max_jump_m: 0.10             # m, position change between two samples that counts as a glitch
  max_jump_rad: 0.8            # rad, orientation change between two samples that counts as a glitch
  timeout_s: 0.2               # s, no sample for this long = lost
  recover_samples: 5           # samples, consecutive good ones before tracking counts as back
haptics:
  margin_m: 0.08               # m, workspace pulses start this far inside a face, full at the face
  rate_hz: 20.0                # Hz, pulses per second per controller
  max_pulse_us: 3000           # us, pulse length at intensity 1 (OpenVR allows <= 3999)
  loss_vibrate_s: 0.5          # s, how long a tracking loss vibrates
replay:                        # backend: replay
  file: ""                     # path of a STREAM.csv (docs/architecture.md) or a .bag
  speed: 1.0                   # playback speed (1 = real time)
  loop: false                  # start again at the end (true/false)
scripted:                      # backend: scripted (the twin's synthetic operator)
  scenario: sweep              # sweep | clutch_cycles | tracking_loss | idle
  amplitude_m: 0.10            # m, controller motion amplitude
  period_s: 4.0                # s, motion period
  duration_s: 20.0             # s, length of the script (it repeats)
