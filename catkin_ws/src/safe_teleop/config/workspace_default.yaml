# Default workspace box (replace it with one from vr_calibrate). Axis-aligned, world frame.
frame: world               # frame of the box (must be the references' world_frame)
min: [0.25, -0.65, 0.45]   # m, lower corner x y z: in front of the TIAGo++ torso
max: [0.95, 0.65, 1.35]    # m, upper corner x y z
samples: 0                 # positions it was fitted from (0: written by hand)
hull_volume_m3: 0.0        # m^3, volume of the swept hull (0: written by hand)
