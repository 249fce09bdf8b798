"""The pybullet twin of the robot: ``robot`` (the TIAGo++ in pybullet: joints, base, contacts,
link poses), ``camera`` (the head RGB-D camera and its segmentation) and ``ik_baseline`` (the
pinocchio kinematics and the damped-least-squares baseline without avoidance).

May import the core packages and ``sim.scenes.scene`` (the scene file it builds); never
``sim.evaluation``, a node or a command."""
