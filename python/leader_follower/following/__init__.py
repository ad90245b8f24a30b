"""The follower's logic, plain Python (no rospy; time comes in as an argument):

types (modes, parameters, inputs, commands), tracker (filtered leader pose and velocity
from detections), trail (the leader's breadcrumbs and the goal along them), viewing
(keeping the marker in the camera's field of view), clearance (room to turn and back off,
from the laser), machine (the state machine). nodes/follower_node.py is the ROS edge.
"""
