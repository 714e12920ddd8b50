# World set "search_small": 10 x 10 m inside the outer walls, 1-3 rooms; a search world with 3
# victim tags and feature tags of four classes whose ids mean the same in every world
# (engine/world/world.h, kFeatureClasses): blood 100-139 and clothing 140-179 predict a victim
# within the radius, paint 180-219 and rubble 220-259 are decoys; victims are 300-399.
# Informative: a victim lies near a predictive feature with p = 0.9, and every predictive
# feature has a victim near it (keep_lone_features: false). Victim tags are 0.1 m at z
# 0.12 m, decoded to about 2.5 m head-on and 1.5 m at 60 deg; features are 0.5 m, decoded to the
# detector's 5 m (docs/architecture.md §5, "Search worlds"). Generator parameters for `sar world
# generate --set search_small --seed S --out W.yaml` (engine/world/world_generator.h); all lengths
# in metres. Seeds: train on 1000-1015, report on the held-out 2000-2019; seeds from 3000 on are
# for tuning and are never reported.
name: search_small
size: [10, 10]
rooms: [1, 3]
min_room_size: 3.0
boxes_per_room: [0, 1]
box_size: [0.8, 1.6]
box_clearance: 0.8
pairs: 0
valid_pairs: 0
door_width: [1.0, 1.6]
wall_thickness: 0.2
wall_height: 1.0
tag_size: 0.5
tag_z: 0.35
search:
  victims: 3
  features: [2, 2, 2, 2]  # per class: blood, clothing, paint, rubble
  radius: 2.0             # m: "near", tag centre to tag centre on the floor
  probability: 0.9        # of a victim lying near a predictive feature of its own
  victim_tag_size: 0.1
  victim_tag_z: 0.12
  victim_view_far: 1.5    # m: the farthest view point the generator accepts for a victim tag
  keep_lone_features: false  # every predictive feature has a victim within the radius
train_seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007,
              1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015]
test_seeds: [2000, 2001, 2002, 2003, 2004, 2005, 2006, 2007, 2008, 2009,
             2010, 2011, 2012, 2013, 2014, 2015, 2016, 2017, 2018, 2019]
