name: frontier_large
config: ../../../assets/config/paper.yaml
sensors: geometric
seeds: [1]
max_steps: 4000
arms:
  - {name: frontier, policy: frontier}
worlds:
  - {generate: large, seeds: [1, 200]}
figures: []
