name: fresh_check
config: ../../../assets/config/paper.yaml
sensors: rendered
seeds: {first: 811, count: 2}
max_steps: 300
arms:
  - {name: rl-250, policy: rl, train_steps: 250}
  - {name: frontier, policy: frontier}
worlds:
  - ../../../assets/worlds/office.yaml
  - {generate: medium, seeds: [5003, 5003]}
  - {generate: small, seeds: [6007, 6007]}
