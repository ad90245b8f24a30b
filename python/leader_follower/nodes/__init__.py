"""The rospy edge of the mission: one class per node; the logic lives in plain modules."""
