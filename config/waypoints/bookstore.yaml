# A tour drawn by: random_tour --world config/worlds/bookstore.yaml --rooms 5 --seed 1
room1:
  position: {x: -1.875, y: 6.025, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 0.3128, w: 0.9498}
room2:
  position: {x: 2.875, y: -6.125, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 0.8352, w: 0.55}
room3:
  position: {x: -5.125, y: -2.425, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: -0.8718, w: 0.4899}
room4:
  position: {x: 2.425, y: -2.675, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: -0.2285, w: 0.9736}
room5:
  position: {x: 5.325, y: 1.125, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: -0.3144, w: 0.9493}
