# The paper's evaluation (§IV.III) as a spec: what `sar experiment paper` runs, by default.
#   sar experiment run assets/experiments/paper.yaml --out results/paper
# Each run trains (rl arms) and is evaluated in the paper's room with the same seed, so its
# result equals `sar experiment paper`'s run of that arm and seed (tests/cli/experiment_spec.sh
# checks this). rl-1000-blind is the ablation the paper never ran: no tag inputs, no victim
# reward. Relative paths are taken from this file's directory.
name: paper
config: ../config/paper.yaml
sensors: rendered
seeds: {first: 1, count: 10}
max_steps: 1000
arms:
  - {name: rl-250, policy: rl, train_steps: 250}
  - {name: rl-500, policy: rl, train_steps: 500}
  - {name: rl-1000, policy: rl, train_steps: 1000}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
  - {name: rl-1000-blind, policy: rl, train_steps: 1000,
     overrides: {learning.tag_inputs: none, rewards.victim: 0}}
worlds:
  - ../worlds/paper_room.yaml
figures: [exploration, victims]
