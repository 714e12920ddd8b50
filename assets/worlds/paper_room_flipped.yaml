# The paper's room with the valid set flipped: pairs 1, 2, 5, 6, 9 are the victims, 0, 3, 4, 7, 8
# are not. Same walls, box, tags and start; for checking that a learning change learns the pairs
# rather than the paper room's layout. Format: see paper_room.yaml.
name: paper_room_flipped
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
  - {feature: 0, target: 1, valid: false}
  - {feature: 2, target: 3, valid: true}
  - {feature: 4, target: 5, valid: true}
  - {feature: 6, target: 7, valid: false}
  - {feature: 8, target: 9, valid: false}
  - {feature: 10, target: 11, valid: true}
  - {feature: 12, target: 13, valid: true}
  - {feature: 14, target: 15, valid: false}
  - {feature: 16, target: 17, valid: false}
  - {feature: 18, target: 19, valid: true}
start: {x: -4.0, y: -4.0, yaw: 0.785398}
