"""VR operator interface: the pure-Python core shared by every input backend (no rospy).

Pipeline per arm (``core.VrCore``): controller sample (VR tracking frame) -> tracking check
(``tracking``) -> One-Euro filter (``filters``) -> clutch mapping into the robot world frame
(``clutch``) -> workspace clamp and haptics (``workspace``) -> a ``data.Reference``.
Buttons (clutch, gripper toggle, push-to-talk) are mapped by ``buttons``; parameters live in
``params``. Backends (``backends.openvr_backend``, ``replay_backend``, ``scripted_backend``)
only produce ``data.ControllerSample`` objects and take haptic pulses.
"""
