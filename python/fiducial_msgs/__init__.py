"""Upstream's fiducial_msgs names for code written against aruco_detect.

Debian ships no fiducial_msgs, so leader_follower defines the messages with upstream's
field layout (same MD5 sums) and this package re-exports them under upstream's names.
"""
