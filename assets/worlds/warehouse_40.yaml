# A 40 x 40 m warehouse for the scale tests: the cost-map spans 800 x 800 cells at
# 0.05 m. Outer walls 0.2 m thick with their outer faces at x = ±20 m and y = ±20 m (inner faces
# at ±19.8 m). Two cross walls with 1.5 m doorways split it into a north band, a middle aisle of
# shelves and a south band; short walls at x = -7 (north) and x = 7 (south) split each band into
# two rooms, each with a 1.5 m door. A crate stands in the north-east room, a pallet in the
# south-west one. 10 pairs, 5 valid, spread over the rooms. Format: see paper_room.yaml.
name: warehouse_40
walls:
  - {name: north, center: [0.0, 19.9], size: [40.0, 0.2], height: 1.0}
  - {name: south, center: [0.0, -19.9], size: [40.0, 0.2], height: 1.0}
  - {name: east, center: [19.9, 0.0], size: [0.2, 39.6], height: 1.0}
  - {name: west, center: [-19.9, 0.0], size: [0.2, 39.6], height: 1.0}
  # The north cross wall at y = 6, doors at x in [-16, -14.5], [-5, -3.5], [4, 5.5], [14, 15.5].
  - {name: north_1, center: [-17.9, 6.0], size: [3.8, 0.2], height: 1.0}
  - {name: north_2, center: [-9.75, 6.0], size: [9.5, 0.2], height: 1.0}
  - {name: north_3, center: [0.25, 6.0], size: [7.5, 0.2], height: 1.0}
  - {name: north_4, center: [9.75, 6.0], size: [8.5, 0.2], height: 1.0}
  - {name: north_5, center: [17.65, 6.0], size: [4.3, 0.2], height: 1.0}
  # The south cross wall at y = -6, doors at x in [-11, -9.5], [0, 1.5], [9.5, 11].
  - {name: south_1, center: [-15.4, -6.0], size: [8.8, 0.2], height: 1.0}
  - {name: south_2, center: [-4.75, -6.0], size: [9.5, 0.2], height: 1.0}
  - {name: south_3, center: [5.5, -6.0], size: [8.0, 0.2], height: 1.0}
  - {name: south_4, center: [15.4, -6.0], size: [8.8, 0.2], height: 1.0}
  # x = -7 between the north cross wall and the north wall, door at y in [12, 13.5].
  - {name: split_n_1, center: [-7.0, 9.0], size: [0.2, 6.0], height: 1.0}
  - {name: split_n_2, center: [-7.0, 16.65], size: [0.2, 6.3], height: 1.0}
  # x = 7 between the south wall and the south cross wall, door at y in [-14, -12.5].
  - {name: split_s_1, center: [7.0, -16.9], size: [0.2, 5.8], height: 1.0}
  - {name: split_s_2, center: [7.0, -9.25], size: [0.2, 6.5], height: 1.0}
boxes:
  - {name: shelf_w, center: [-12.0, 0.0], size: [4.0, 1.2], height: 1.0, color: [0.45, 0.45, 0.50]}
  - {name: shelf_c, center: [0.0, 0.0], size: [4.0, 1.2], height: 1.0, color: [0.45, 0.45, 0.50]}
  - {name: shelf_e, center: [12.0, 0.0], size: [4.0, 1.2], height: 1.0, color: [0.45, 0.45, 0.50]}
  - {name: crate_ne, center: [14.0, 13.0], size: [1.5, 1.5], height: 1.0, color: [0.62, 0.45, 0.30]}
  - {name: pallet_sw, center: [-12.0, -13.0], size: [2.0, 2.0], height: 1.0, color: [0.62, 0.45, 0.30]}
tag_size: 0.5
tag_z: 0.35
tags:
  - {id: 0, on: west, face: +x, offset: -12.0}
  - {id: 1, on: west, face: +x, offset: -11.4}
  - {id: 2, on: north, face: -y, offset: 10.0}
  - {id: 3, on: north, face: -y, offset: 10.6}
  - {id: 4, on: south, face: +y, offset: 5.0}
  - {id: 5, on: south, face: +y, offset: 5.6}
  - {id: 6, on: east, face: -x, offset: 3.0}
  - {id: 7, on: east, face: -x, offset: 3.6}
  - {id: 8, on: north_3, face: -y, offset: -1.0}
  - {id: 9, on: north_3, face: -y, offset: -0.4}
  - {id: 10, on: split_n_2, face: +x, offset: 0.0}
  - {id: 11, on: split_n_2, face: +x, offset: 0.6}
  - {id: 12, on: shelf_c, face: +y, offset: -0.3}
  - {id: 13, on: shelf_c, face: +y, offset: 0.3}
  - {id: 14, on: split_s_2, face: -x, offset: 0.0}
  - {id: 15, on: split_s_2, face: -x, offset: 0.6}
  - {id: 16, on: crate_ne, face: -x, offset: -0.3}
  - {id: 17, on: crate_ne, face: -x, offset: 0.3}
  - {id: 18, on: south_1, face: -y, offset: 1.0}
  - {id: 19, on: south_1, face: -y, offset: 1.6}
pairs:
  - {feature: 0, target: 1, valid: true}
  - {feature: 2, target: 3, valid: false}
  - {feature: 4, target: 5, valid: true}
  - {feature: 6, target: 7, valid: false}
  - {feature: 8, target: 9, valid: true}
  - {feature: 10, target: 11, valid: false}
  - {feature: 12, target: 13, valid: true}
  - {feature: 14, target: 15, valid: false}
  - {feature: 16, target: 17, valid: true}
  - {feature: 18, target: 19, valid: false}
# The south-west room, facing north-east.
start: {x: -17.0, y: -17.0, yaw: 0.785398}
