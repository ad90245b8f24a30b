livingroom:
  position: {x: 6.5, y: -2.5, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: -0.7071, w: 0.7071}
recreationroom:
  position: {x: 0.5, y: 2.0, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 0.7071, w: 0.7071}
kitchen:
  position: {x: -1.7, y: -2.2, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 1.0, w: 0.0}
bedroom:
  position: {x: -6.0, y: -0.3, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 1.0, w: 0.0}
