# The scaling measurement of docs/experiments.md "Measured": 48 geometric runs, timed on 1 and 2
# MPI ranks of one 2-core machine (docs/results/mpi/README.md has the commands and numbers).
name: scaling
config: ../../../assets/config/paper.yaml
sensors: geometric
seeds: {first: 501, count: 4}
max_steps: 1000
arms:
  - {name: rl-1000, policy: rl, train_steps: 1000}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
worlds:
  - ../../../assets/worlds/paper_room.yaml
  - ../../../assets/worlds/two_rooms.yaml
conditions:
  - {name: clean}
  - {name: misses_0.5, overrides: {detection.miss_rate: 0.5}}
