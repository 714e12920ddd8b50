# A narrow room with a closed hall behind one 1.0 m door: a doorway the frontier baseline must
# take (same schema as paper_room.yaml, whose header explains the tag fields). The robot starts
# in the side room beside the door, facing past it: what it sees of the hall is a thin strip
# through the doorway, a frontier it cannot drive to, and an explorer that only pursues
# reachable frontier goals stops after 13 steps at 30 % coverage.
# World frame: origin at the hall's centre, x east, y north, z up; metres and radians.
#
#   y = 5  +---------------------------+-----------+
#          |                           |           |
#          |          +----+           |  side     |
#          |   hall   |box |           |  room     |
#   y = 1  |  7 x 10  +----+           +  start    |
#          |                             2.9 x 10  |   door: y from 0 to 1 m in the wall at x = 2
#   y = 0  |                           +           |
#          |                           |           |
#   y = -5 +---------------------------+-----------+
#         x = -5                       2           5
#
# Inner wall faces at x = ±5 m and y = ±5 m; the dividing wall is 0.2 m thick (x from 1.9 to
# 2.1 m) with a 1.0 m gap. Walls are 1 m high.
name: side_room
walls:
  - {name: north, center: [0.0, 5.1], size: [10.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -5.1], size: [10.4, 0.2], height: 1.0}
  - {name: east, center: [5.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: west, center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: divider_south, center: [2.0, -2.5], size: [0.2, 5.0], height: 1.0}
  - {name: divider_north, center: [2.0, 3.0], size: [0.2, 4.0], height: 1.0}
boxes:
  - {name: hall_box, center: [-1.5, 1.5], size: [1.2, 1.2], height: 1.0, color: [0.62, 0.45, 0.30]}
tag_size: 0.5
tag_z: 0.35
tags:
  # Hall: west wall (facing east) and the box's south face.
  - {id: 0, on: west, face: +x, offset: -0.3}
  - {id: 1, on: west, face: +x, offset: 0.3}
  - {id: 2, on: hall_box, face: -y, offset: -0.3}
  - {id: 3, on: hall_box, face: -y, offset: 0.3}
  # Side room: east wall (facing west), north and south.
  - {id: 4, on: east, face: -x, offset: -3.0}
  - {id: 5, on: east, face: -x, offset: -2.4}
  - {id: 6, on: east, face: -x, offset: 2.4}
  - {id: 7, on: east, face: -x, offset: 3.0}
pairs:
  - {feature: 0, target: 1, valid: true}
  - {feature: 2, target: 3, valid: false}
  - {feature: 4, target: 5, valid: true}
  - {feature: 6, target: 7, valid: true}
# In the side room, 1 m east of the door's middle, facing north-west along the dividing wall.
start: {x: 3.0, y: 1.0, yaw: 2.0}
