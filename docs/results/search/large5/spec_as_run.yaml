# Targeted search (docs/results/search.md): does a searcher that reads the features find the
# victims sooner than the exhaustive search, and as soon as a heuristic told which features
# predict victims?
#   sar experiment run assets/experiments/search.yaml --out results/search
# searcher and searcher-blind (the same with every feature and classifier input held at 0) train
# in the training worlds of the small and medium informative sets (episodes cycling through
# them); rl-cue is the paper's agent with the frontier cue, trained the same way. Every arm is
# evaluated in the held-out worlds of the three informative sets, of the control set (features
# that say nothing: a searcher trained where they do is misled there) and in the paper's room.
# Each learning arm trains once; its runs share the agent (DIR/agents).
name: search
config: ../config/paper.yaml
sensors: geometric
seeds: {first: 1, count: 1}
max_steps: 4000
arms:
  - {name: searcher, policy: searcher, train_steps: 12000,
     overrides: {episode.train_max_steps: 1500},
     train_worlds: [{generate: search_small, seeds: [1000, 1015]},
                    {generate: search_medium, seeds: [1000, 1015]}]}
  - {name: searcher-blind, policy: searcher, train_steps: 12000,
     overrides: {episode.train_max_steps: 1500, searcher.blind: true},
     train_worlds: [{generate: search_small, seeds: [1000, 1015]},
                    {generate: search_medium, seeds: [1000, 1015]}]}
  - {name: frontier, policy: frontier}
  - {name: frontier-search, policy: frontier-search}
  - {name: frontier-features, policy: frontier-features}
worlds:
  - {generate: search_large, seeds: [2000, 2004]}
figures: []
