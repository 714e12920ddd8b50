name: tag_regions_check
config: ../../../assets/config/paper.yaml
sensors: rendered
seeds: {first: 611, count: 2}
max_steps: 300
arms:
  - {name: rl-250, policy: rl, train_steps: 250}
  - {name: rl-250-whole, policy: rl, train_steps: 250, overrides: {detector.regions: false}}
  - {name: random, policy: random}
  - {name: random-whole, policy: random, overrides: {detector.regions: false}}
  - {name: frontier, policy: frontier}
  - {name: frontier-whole, policy: frontier, overrides: {detector.regions: false}}
worlds:
  - ../../../assets/worlds/paper_room.yaml
  - ../../../assets/worlds/two_rooms.yaml
  - {generate: small, seeds: [2007, 2007]}
