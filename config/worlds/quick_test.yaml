# A 6 m x 4 m walled room with one 0.5 m box at (4.25, 2.75): small and fast, for tests.
# Schema: config/worlds/README.md.
map: ../../maps/quick_test.yaml
robots:
  - name: leader
    model: waffle
    pose: {x: 2.0, y: 1.0, yaw: 0.0}
  - name: follower
    model: waffle
    pose: {x: 1.0, y: 1.0, yaw: 0.0}
    sensors:
      camera: {}
