# The generalisation experiment (`sar experiment generalise --set small`) as a spec:
# does a learned agent explore worlds it was not trained in?
#   sar experiment run assets/experiments/generalise.yaml --out results/generalise
# rl-paper trains in the paper's room only, rl-mix in the small set's eight training worlds
# (episodes cycling through them); every arm is evaluated in the ten held-out worlds and in the
# two shipped ones. Each rl arm trains once (in its train_worlds) and its runs share the agent
# (DIR/agents).
name: generalise
config: ../config/paper.yaml
sensors: geometric
seeds: {first: 1, count: 5}
max_steps: 1000
arms:
  - {name: rl-paper, policy: rl, train_steps: 3000, train_worlds: [../worlds/paper_room.yaml]}
  - {name: rl-mix, policy: rl, train_steps: 3000,
     train_worlds: [{generate: small, seeds: [1000, 1007]}]}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
worlds:
  - {generate: small, seeds: [2000, 2009]}
  - ../worlds/paper_room.yaml
  - ../worlds/two_rooms.yaml
figures: [exploration, victims]
