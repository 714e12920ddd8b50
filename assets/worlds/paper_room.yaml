# The paper's room ("Learning to Save Lives", §IV.I): 10 x 10 m, a 2 x 2 m box in the middle,
# 10 AprilTag pairs (feature, target) on the walls and the box, 5 of them valid (victims).
# World frame: origin at the room's centre, x east, y north, z up; metres and radians.
# Inner wall faces are at x = ±5 m and y = ±5 m. Walls are 0.2 m thick and 1 m high.
#
# A tag sits on one face of an obstacle, named by the face's outward normal in the obstacle's
# frame (+x, -x, +y, -y). `offset` runs along the face to the right as seen from the front,
# measured from the face's middle; `z` is the height of the tag's centre. `size` is the printed
# square with its white ring (tag36h11: 10 cells; the black square is 8/10 of it).
name: paper_room
walls:
  - {name: north, center: [0.0, 5.1], size: [10.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -5.1], size: [10.4, 0.2], height: 1.0}
  - {name: east, center: [5.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: west, center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}
boxes:
  - {name: centre_box, center: [0.0, 0.0], size: [2.0, 2.0], height: 1.0, color: [0.62, 0.45, 0.30]}
tag_size: 0.5
tag_z: 0.35
tags:
  # North wall, facing south (-y).
  - {id: 0, on: north, face: -y, offset: -2.3}
  - {id: 1, on: north, face: -y, offset: -1.7}
  - {id: 2, on: north, face: -y, offset: 1.7}
  - {id: 3, on: north, face: -y, offset: 2.3}
  # East wall, facing west (-x).
  - {id: 4, on: east, face: -x, offset: -2.3}
  - {id: 5, on: east, face: -x, offset: -1.7}
  - {id: 6, on: east, face: -x, offset: 1.7}
  - {id: 7, on: east, face: -x, offset: 2.3}
  # South wall, facing north (+y).
  - {id: 8, on: south, face: +y, offset: -2.3}
  - {id: 9, on: south, face: +y, offset: -1.7}
  - {id: 10, on: south, face: +y, offset: 1.7}
  - {id: 11, on: south, face: +y, offset: 2.3}
  # West wall, facing east (+x).
  - {id: 12, on: west, face: +x, offset: -2.3}
  - {id: 13, on: west, face: +x, offset: -1.7}
  - {id: 14, on: west, face: +x, offset: 1.7}
  - {id: 15, on: west, face: +x, offset: 2.3}
  # The centre box, east and west faces.
  - {id: 16, on: centre_box, face: +x, offset: -0.3}
  - {id: 17, on: centre_box, face: +x, offset: 0.3}
  - {id: 18, on: centre_box, face: -x, offset: -0.3}
  - {id: 19, on: centre_box, face: -x, offset: 0.3}
pairs:
  - {feature: 0, target: 1, valid: true}
  - {feature: 2, target: 3, valid: false}
  - {feature: 4, target: 5, valid: false}
  - {feature: 6, target: 7, valid: true}
  - {feature: 8, target: 9, valid: true}
  - {feature: 10, target: 11, valid: false}
  - {feature: 12, target: 13, valid: false}
  - {feature: 14, target: 15, valid: true}
  - {feature: 16, target: 17, valid: true}
  - {feature: 18, target: 19, valid: false}
# South-west corner, facing into the room (north-east).
start: {x: -4.0, y: -4.0, yaw: 0.785398}
