# World set "large": 40 x 40 m inside the outer walls, 12-20 rooms, 10 tag pairs of which 5 valid
# (the agent's tag input has 10 slots, so no set has more pairs). Generator parameters for
# `sar world generate --set large --seed S --out W.yaml` (engine/world/world_generator.h); all
# lengths in metres. Seeds: train on 1000-1007, test on the held-out 2000-2009.
name: large
size: [40, 40]
rooms: [12, 20]
min_room_size: 4.0
boxes_per_room: [0, 2]
box_size: [0.8, 2.0]
box_clearance: 0.8
pairs: 10
valid_pairs: 5
door_width: [1.0, 2.0]
wall_thickness: 0.2
wall_height: 1.0
tag_size: 0.5
tag_z: 0.35
train_seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007]
test_seeds: [2000, 2001, 2002, 2003, 2004, 2005, 2006, 2007, 2008, 2009]
