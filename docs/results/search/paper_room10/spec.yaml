# The paper room with ten agents (docs/results/search.md, "The paper room, ten agents"): the
# search spec's searcher arm, trained as there, once per seed 2000-2009 (the training worlds and
# steps are the search spec's; only the seed differs), against the three frontier arms.
#   sar experiment run docs/results/search/paper_room10/spec.yaml --out DIR
name: search_paper_room
config: ../../../../assets/config/paper.yaml
sensors: geometric
seeds: {first: 2000, count: 10}
max_steps: 4000
arms:
  - {name: searcher, policy: searcher, train_steps: 12000,
     overrides: {episode.train_max_steps: 1500},
     train_worlds: [{generate: search_small, seeds: [1000, 1015]},
                    {generate: search_medium, seeds: [1000, 1015]}]}
  - {name: frontier, policy: frontier}
  - {name: frontier-search, policy: frontier-search}
  - {name: frontier-features, policy: frontier-features}
worlds:
  - ../../../../assets/worlds/paper_room.yaml
figures: [victims]
