# The AWS RoboMaker bookstore (maps/bookstore.pgm, a SLAM map made with a TurtleBot3 Waffle
# Pi; MIT-0, maps/LICENSE.bookstore): shelves, tables and a curved wall, aisles about 1 m
# wide; the shelves' insides are unknown cells. Schema: config/worlds/README.md.
map: ../../maps/bookstore.yaml
unknown_is_solid: true
robots:
  - name: leader
    model: waffle
    pose: {x: -3.0, y: -3.0, yaw: 0.0}
  - name: follower
    model: waffle
    pose: {x: -4.0, y: -3.0, yaw: 0.0}
    sensors:
      camera: {enabled: true}  # hfov, width, height, rate: the R200 defaults
