# The robustness sweep (`sar experiment noise`) as a spec: every arm trains under the
# clean camera and perfect detection (the base config), then is evaluated under each condition:
# the camera levels, and one detection fault at a time.
#   sar experiment run assets/experiments/noise.yaml --out results/noise
# Under mpirun the runs spread over the ranks:
#   mpirun -n 8 sar experiment run assets/experiments/noise.yaml --out results/noise
name: noise
config: ../config/paper.yaml
sensors: geometric
seeds: {first: 1, count: 10}
max_steps: 1000
arms:
  - {name: rl-1000, policy: rl, train_steps: 1000}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
worlds:
  - ../worlds/paper_room.yaml
  - ../worlds/two_rooms.yaml
  - {generate: small, seeds: [1000, 1000]}
conditions:
  - {name: clean}
  - {name: level_low, overrides: {kinect.rgb.level: low}}
  - {name: level_medium, overrides: {kinect.rgb.level: medium}}
  - {name: level_high, overrides: {kinect.rgb.level: high}}
  - {name: misclassification_0.1, overrides: {detection.misclassification_rate: 0.1}}
  - {name: misclassification_0.2, overrides: {detection.misclassification_rate: 0.2}}
  - {name: misclassification_0.3, overrides: {detection.misclassification_rate: 0.3}}
  - {name: misses_0.25, overrides: {detection.miss_rate: 0.25}}
  - {name: misses_0.5, overrides: {detection.miss_rate: 0.5}}
  - {name: false_positives_0.05, overrides: {detection.false_positive_rate: 0.05}}
  - {name: false_positives_0.1, overrides: {detection.false_positive_rate: 0.1}}
figures: [exploration, victims]
