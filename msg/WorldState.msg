# Everything a renderer needs to draw the world at header.stamp (sim time).
Header header
RobotState[] robots
MarkerPlate[] plates
