name: frontier_small
config: ../../../assets/config/paper.yaml
sensors: geometric
seeds: [1]
max_steps: 1000
arms:
  - {name: frontier, policy: frontier}
worlds:
  - {generate: small, seeds: [1, 200]}
figures: []
