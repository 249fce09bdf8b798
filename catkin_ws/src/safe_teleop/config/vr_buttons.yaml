# Button mapping of the VR controllers (both hands alike). The input names are also the column
# names of recorded STREAM.csv files. kind: button (0/1) or axis (trigger 0..1, trackpad -1..1).
# openvr: where the OpenVR backend reads it (trigger, grip, menu, trackpad, trackpad_touch,
# trackpad_x, trackpad_y, a_button).
inputs:
  trigger:    {kind: axis, openvr: trigger}        # analog trigger, 0 (free) .. 1 (pulled)
  grip:       {kind: button, openvr: grip}         # side grip buttons
  menu:       {kind: button, openvr: menu}         # application menu button (above the trackpad)
  trackpad:   {kind: button, openvr: trackpad}     # trackpad click
  trackpad_x: {kind: axis, openvr: trackpad_x}     # trackpad finger position, -1 (left) .. 1
  trackpad_y: {kind: axis, openvr: trackpad_y}     # trackpad finger position, -1 (down) .. 1
actions:
  clutch:  {input: grip, mode: hold}                    # hold: engaged while held (dead man); toggle: press/press
  gripper: {input: trigger, press: 0.8, release: 0.4}   # each press toggles the hand open/closed (input units)
  ptt:     {input: menu, devices: [left, right]}        # push-to-talk: /safe_teleop/ptt true while held
