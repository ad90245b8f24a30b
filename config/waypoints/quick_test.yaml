east:
  position: {x: 4.8, y: 1.0, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 0.7071, w: 0.7071}
northwest:
  position: {x: 1.5, y: 3.0, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 1.0, w: 0.0}
