"""Evaluation of a leader/follower run: metrics, end of run, bag export, trials.

Plain modules (no rospy, no messages): config, runlog, tracking, metrics, end_condition,
summary, synthetic, plots, video, trials. ROS at the edge: evaluator_node and
rviz_markers (rospy, messages), bag_reader (rosbag), synthetic_msgs (messages),
export and trials_runner (command lines; trials_runner starts roslaunch).
"""
