# The follower's state machine mode and why it was entered.
Header header
string mode               # detect_follow, rotate_search, explore, stopped
string reason
