# The course's small house (AWS RoboMaker small house, mapped with gmapping), the default
# world. Schema: config/worlds/README.md.
map: ../../maps/small_house.yaml
unknown_is_solid: true
physics:
  rate: 100
  cmd_vel_timeout: 0.5
robots:
  - name: leader
    model: waffle
    pose: {x: 5.0, y: 1.0, yaw: 0.0}
  - name: follower
    model: waffle
    pose: {x: 4.0, y: 1.0, yaw: 0.0}
    sensors:
      camera: {enabled: true}  # hfov, width, height, rate: the R200 defaults
