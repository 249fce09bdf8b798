"""The rospy nodes: thin shells that convert messages, call the core and publish.

Each node module has a ``main()``; the executables in the catkin package's ``scripts/`` only
import it and call it.
"""
