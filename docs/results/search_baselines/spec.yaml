# The two frontier baselines on the held-out seeds of the search sets (geometric, agent seed 1):
# exploration at 5 m against the exhaustive search of frontier-search.
#   sar experiment run docs/results/search_baselines/spec.yaml --out DIR
name: search_baselines
config: ../../../assets/config/paper.yaml
sensors: geometric
seeds: [1]
max_steps: 4000
arms:
  - {name: frontier, policy: frontier}
  - {name: frontier-search, policy: frontier-search}
worlds:
  - {generate: search_small, seeds: [2000, 2019]}
  - {generate: search_medium, seeds: [2000, 2019]}
  - {generate: search_control_medium, seeds: [2000, 2019]}
figures: []
