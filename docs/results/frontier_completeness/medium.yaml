name: frontier_medium
config: ../../../assets/config/paper.yaml
sensors: geometric
seeds: [1]
max_steps: 2000
arms:
  - {name: frontier, policy: frontier}
worlds:
  - {generate: medium, seeds: [1, 200]}
figures: []
