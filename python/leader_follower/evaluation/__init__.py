"""Evaluation of a leader/follower run: metrics, end of run, bag export, trials.

The modules here, except those named *_node, bag_* and trials_runner, import no rospy
and no message classes: they work on plain time series (RunLog).
"""
