# A world set without test_seeds: sar experiment generalise must refuse it (tests/CMakeLists.txt).
name: small
size: [10, 10]
rooms: [1, 3]
min_room_size: 3.0
boxes_per_room: [0, 1]
box_size: [0.8, 1.6]
box_clearance: 0.8
pairs: 10
valid_pairs: 5
door_width: [1.0, 1.6]
wall_thickness: 0.2
wall_height: 1.0
tag_size: 0.5
tag_z: 0.35
train_seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007]
