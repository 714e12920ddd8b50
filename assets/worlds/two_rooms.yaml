# Two rooms joined by a corridor: a differently shaped second world for the frontier baseline
# and the learners (same schema as paper_room.yaml, whose header explains the tag fields).
# World frame: origin at the corridor's middle, x east, y north, z up; metres and radians.
#
#   y = 3  +-----------------+=======+-----------------+
#          |                 | block |                 |
#   y = 2.2|  west room      +-------+   east room     |
#          |  5 x 6 m         corridor   5 x 6 m       |
#   y = 0.8|                 +-------+        +--+     |
#          |                 |       |        |box     |
#          |  start          | block |        +--+     |
#   y = -3 +-----------------+-------+-----------------+
#         x = -6          -1       1                 6
#
# Inner wall faces at x = ±6 m and y = ±3 m; the block between the rooms spans x = ±1 m and leaves
# a corridor 1.4 m wide and 2 m long (y from 0.8 to 2.2 m), with its doorways at x = ±1 m.
# Walls are 0.2 m thick and 1 m high.
name: two_rooms
walls:
  - {name: north, center: [0.0, 3.1], size: [12.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -3.1], size: [12.4, 0.2], height: 1.0}
  - {name: east, center: [6.1, 0.0], size: [0.2, 6.4], height: 1.0}
  - {name: west, center: [-6.1, 0.0], size: [0.2, 6.4], height: 1.0}
  - {name: block_south, center: [0.0, -1.1], size: [2.0, 3.8], height: 1.0}
  - {name: block_north, center: [0.0, 2.6], size: [2.0, 0.8], height: 1.0}
boxes:
  - {name: east_box, center: [3.5, -1.0], size: [1.2, 1.2], height: 1.0, color: [0.62, 0.45, 0.30]}
tag_size: 0.5
tag_z: 0.35
tags:
  # West room: west wall (facing east) and north wall (facing south).
  - {id: 0, on: west, face: +x, offset: -0.3}
  - {id: 1, on: west, face: +x, offset: 0.3}
  - {id: 2, on: north, face: -y, offset: -3.8}
  - {id: 3, on: north, face: -y, offset: -3.2}
  # East room: east wall (facing west) and the box's west face.
  - {id: 4, on: east, face: -x, offset: -0.3}
  - {id: 5, on: east, face: -x, offset: 0.3}
  - {id: 6, on: east_box, face: -x, offset: -0.3}
  - {id: 7, on: east_box, face: -x, offset: 0.3}
pairs:
  - {feature: 0, target: 1, valid: true}
  - {feature: 2, target: 3, valid: false}
  - {feature: 4, target: 5, valid: true}
  - {feature: 6, target: 7, valid: false}
# South-west part of the west room, facing north-east.
start: {x: -4.5, y: -1.5, yaw: 0.6}
