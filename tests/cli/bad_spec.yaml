# A spec with an arm of an unknown policy (tests/CMakeLists.txt: Cli.ExperimentRunLocatesASpecError).
name: bad
seeds: [1]
arms:
  - {name: greedy, policy: greedy}
worlds: [../../assets/worlds/paper_room.yaml]
