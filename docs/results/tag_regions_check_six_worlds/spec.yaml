name: tag_tag_regions_check_six_worlds
config: ../../../assets/config/paper.yaml
sensors: rendered
seeds: {first: 701, count: 4}
max_steps: 300
arms:
  - {name: rl-250, policy: rl, train_steps: 250}
  - {name: rl-250-whole, policy: rl, train_steps: 250, overrides: {detector.regions: false}}
  - {name: frontier, policy: frontier}
  - {name: frontier-whole, policy: frontier, overrides: {detector.regions: false}}
worlds:
  - ../../../assets/worlds/paper_room.yaml
  - ../../../assets/worlds/two_rooms.yaml
  - ../../../assets/worlds/office.yaml
  - {generate: small, seeds: [2007, 2007]}
  - {generate: small, seeds: [3011, 3011]}
  - {generate: medium, seeds: [4001, 4001]}
