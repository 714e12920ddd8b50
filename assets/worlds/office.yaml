# An office of three rooms, 12 x 8 m, for judging learning changes away from the paper's room:
# the west room opens to the middle one by a 2 m door in the north, the middle one to the east
# room by a 3 m gap in the south; a crate stands in the east room. 8 pairs, 4 valid, spread over
# the three rooms. Format: see paper_room.yaml.
name: office
walls:
  - {name: north, center: [0.0, 4.1], size: [12.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -4.1], size: [12.4, 0.2], height: 1.0}
  - {name: east, center: [6.1, 0.0], size: [0.2, 8.4], height: 1.0}
  - {name: west, center: [-6.1, 0.0], size: [0.2, 8.4], height: 1.0}
  - {name: div_w_s, center: [-2.0, -1.5], size: [0.2, 5.0], height: 1.0}
  - {name: div_w_n, center: [-2.0, 3.5], size: [0.2, 1.0], height: 1.0}
  - {name: div_e, center: [2.5, 1.5], size: [0.2, 5.0], height: 1.0}
boxes:
  - {name: crate, center: [4.3, 1.8], size: [1.4, 1.4], height: 1.0, color: [0.62, 0.45, 0.30]}
tag_size: 0.5
tag_z: 0.35
tags:
  - {id: 0, on: west, face: +x, offset: -2.0}
  - {id: 1, on: west, face: +x, offset: -1.4}
  - {id: 2, on: north, face: -y, offset: -4.5}
  - {id: 3, on: north, face: -y, offset: -3.9}
  - {id: 4, on: south, face: +y, offset: 0.0}
  - {id: 5, on: south, face: +y, offset: 0.6}
  - {id: 6, on: div_e, face: -x, offset: 0.5}
  - {id: 7, on: div_e, face: -x, offset: 1.1}
  - {id: 8, on: east, face: -x, offset: -2.5}
  - {id: 9, on: east, face: -x, offset: -1.9}
  - {id: 10, on: crate, face: -x, offset: -0.3}
  - {id: 11, on: crate, face: -x, offset: 0.3}
  - {id: 12, on: north, face: -y, offset: 4.0}
  - {id: 13, on: north, face: -y, offset: 4.6}
  - {id: 14, on: div_w_s, face: +x, offset: -1.0}
  - {id: 15, on: div_w_s, face: +x, offset: -0.4}
pairs:
  - {feature: 0, target: 1, valid: true}
  - {feature: 2, target: 3, valid: false}
  - {feature: 4, target: 5, valid: true}
  - {feature: 6, target: 7, valid: false}
  - {feature: 8, target: 9, valid: false}
  - {feature: 10, target: 11, valid: true}
  - {feature: 12, target: 13, valid: true}
  - {feature: 14, target: 15, valid: false}
start: {x: -4.5, y: -3.0, yaw: 0.9}
