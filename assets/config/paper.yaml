# The paper's run configuration ("Learning to Save Lives"), every field of engine/config/config.h
# with its built-in default; `sar` reads this file unless --config names another. Every key is
# optional: a file that leaves one out gets the default below. SI units, angles as noted.

robot:                        # TurtleBot 2 / Kobuki base (docs/architecture.md §5)
  radius: 0.176               # m, base cylinder (Kobuki datasheet)
  base_height: 0.11           # m, base cylinder height
  mass: 6.0                   # kg, base with the Kinect and plates
  forward_speed: 0.3          # m/s while executing an action (docs/architecture.md §5)
  turn_rate: 1.0              # rad/s while executing an action (docs/architecture.md §5)

kinect:                       # Kinect v1 RGB-D camera (docs/architecture.md §5, Kinect datasheet)
  width: 640                  # px, image width
  height: 480                 # px, image height
  horizontal_fov_deg: 57.0    # deg; fx = (width / 2) / tan(hfov / 2) = 589.4 (datasheet)
  mount_x: -0.087             # m, optical centre ahead of the base centre (negative = behind)
  mount_y: 0.0                # m, optical centre left of the base centre
  mount_z: 0.297              # m, optical centre above the floor
  depth_min: 0.45             # m, nearer depth is invalid (datasheet)
  depth_max: 5.0              # m, farther depth is invalid (the paper's 5 m range)
  noise: false                # axial noise sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 m (Nguyen et al. 2012)
  rgb:                        # the RGB as a camera makes it (docs/architecture.md §5, engine/sensors/camera_effects.h)
    level: clean              # clean | low | medium | high: a preset of the effects below; clean = flat, noise-free
    shading: -1               # 0 or 1: a lamp at the camera, light falling off with distance and angle (-1: the level's)
    read_noise: -1            # DN of 255, Gaussian per pixel (-1: the level's)
    shot_noise: -1            # DN per photo-electron: variance shot_noise x signal (-1: the level's)
    exposure_time: -1         # s, motion blur from the base's motion during it (-1: the level's)
    exposure_jitter: -1       # standard deviation of the frame's log exposure gain (-1: the level's)

scan:                         # depthimage_to_laserscan and the learner's sectors (docs/architecture.md §5)
  scan_height: 10             # px, image rows centred on cy that make one scan
  range_min: 0.45             # m, shorter returns are dropped
  range_max: 5.0              # m, longer returns are dropped; also the sector scaling (docs/architecture.md §6)
  sectors: 11                 # equal angular sectors of the FOV, state inputs 3-13 (paper §III.III)

detector:                     # AprilTag detector (docs/architecture.md §5)
  family: tag36h11            # the only family the tags are printed in
  decimate: 2.0               # quad_decimate, image downsampling before quad detection
  sigma: 0.0                  # quad_sigma, Gaussian blur in px (0 = none)
  threads: 1                  # detector worker threads
  refine_edges: true          # refine quad edges on the full-resolution image
  regions: true               # search only around the tags that can be in view (false: the whole frame)

detection:                    # faults of tag detection in both backends (docs/architecture.md §5)
  miss_rate: 0.0              # each detected tag is dropped with this probability
  false_positive_rate: 0.0    # per frame, the chance of one false detection at a random image position
  false_positive_ids: world   # world: a tag id of the world; any: any of tag36h11's 587 ids
  misclassification_rate: 0.0 # each detected tag is reported as another world tag
  dropout_rate: 0.0           # per frame outside a dropout, the chance one starts
  dropout_frames: 3           # frames a dropout lasts, nothing detected
  confirm_frames: 1           # a pair counts as in view from its N-th consecutive frame (the remedy: 2)
  rate_table: ""              # measured detection rates for the geometric backend ("": assets/calibration/detector_rates.csv)

learning:                     # Q-learning with a neural network (paper §II, §III.III, §IV.II)
  hidden: [26]                # hidden layer sizes: MLP 44-26-8, sigmoid (paper §III.III)
  alpha_nn: 0.3               # back-propagation learning rate alpha_NN (paper §IV.II)
  beta_nn: 0.1                # back-propagation momentum beta_NN (paper §IV.II)
  alpha_rl: 0.1               # Q-update learning rate alpha_RL (paper §IV.II)
  gamma: 0.15                 # discount factor gamma_RL (paper §IV.II)
  tau_max: 0.8                # Boltzmann temperature at the start of training (paper §IV.II)
  tau_min: 0.01               # ... at the end of training and in evaluation (paper §IV.II)
  forward_weight: 3.0         # Boltzmann weight of the forward action, turns weigh 1 (docs/architecture.md §8)
  replay: 8                   # NOT the paper's: after each online update, 8 more on transitions drawn from a
                              #   replay buffer (Lin 1992); 0 = the paper's update, which learns to spin in place
  replay_capacity: 5000       # transitions the replay buffer keeps, the oldest overwritten first
  tabular_proximity: 2.5      # m, tabular learner: sector mean closer than this sets a flag (paper §III.III)
  tag_inputs: onehot          # NOT the paper's: the tag inputs are 10 pair slots (52 inputs), 1 for the nearest pair
                              #   in view; index = the paper's two inputs (pair + 1) / n per role, from which the
                              #   victim output did not learn the valid pairs (docs/architecture.md §11); none = blind
  frontier_cue: false         # the paper's state; true adds 3 inputs, the way to the nearest frontier (departure 10)

episode:                      # episode protocol (docs/architecture.md §9)
  coverage_complete: 0.98     # coverage fraction at which exploration counts as complete
  eval_max_steps: 1000        # steps per evaluation episode (paper §IV.III)
  train_max_steps: 0          # a training episode ends when exploration completes (paper); N > 0: also after N steps
  learn_during_eval: true     # the paper's agent keeps learning online during evaluation

mapping:                      # cost map and exploration grid (paper §III.IV, docs/architecture.md §6)
  resolution: 0.05            # m per cost-map cell
  grid_cells: 5               # exploration grid is 5 x 5 cells centred on the robot
  grid_cell_size: 2.0         # m, side of one exploration grid cell (5 x 2 m = 10 m)

sim:                          # Simbody and the action controller (docs/architecture.md §5, §14)
  accuracy: 0.001             # integrator accuracy (RK3; 1e-3 was robust and cheap, docs/architecture.md §14)
  max_step: 0.02              # s, largest integrator step (one per control period; error control shortens it in contact)
  control_period: 0.02        # s of sim time between updates of the action controller
  sensor_period: 0.6          # s of sim time between Kinect frames during an action (and one at its end)
  forward_distance: 0.5       # m, the forward action (paper §III.III)
  timeout_factor: 3.0         # an action gives up after 3 x its nominal duration + 1 s
  bump_force: 2.0             # N, contact force on a bumper arc (left/front/right) that presses it
  contact_stiffness: 200000.0 # N/m^1.5, Hunt-Crossley stiffness between the base and obstacles
  contact_dissipation: 1.0    # s/m, Hunt-Crossley dissipation
  contact_friction: 0.3       # Coulomb friction coefficient between the base and obstacles
  traction: 0.6               # wheel-floor friction coefficient: the drive force is at most 0.6 m g
  integrator: rk3             # Simbody's integrator: rk3, rkm, rkf, rk2 or euler2 (sar calibrate physics measures them)

rewards:                      # reward terms (paper §III.III-§III.V give their shape, not their sizes)
  bump: -1.0                  # collision: a bumper pressed during the step
  proximity_distance: 1.0     # m: forward with the nearest sector mean closer than this is penalised ...
  proximity_penalty: -0.5     # ... by this much at 0 m, linearly less up to proximity_distance
  forward: 0.2                # forward otherwise: small positive, so the policy does not just spin (with 0.05
                              #   3 of 10 seeds stall; docs/results.md "Where the learning stands" has the numbers)
  exploration: 1.0            # per grid cell (4 m2) of unexplored cleared nearby + gained in the sensing ring
  victim: 1.0                 # a valid pair discovered for the first time in the episode
  frontier_progress: 0.0      # the paper's rewards; > 0 with learning.frontier_cue: paid for nearing a frontier (departure 10)

frontier:                     # frontier exploration baseline (Yamauchi 1997, docs/architecture.md §9; ours, not the paper's)
  # Target rule: the reachable, non-blacklisted cluster with the least
  # A* path cost - size_weight x (cells x resolution); size_weight 0 = the nearest by path cost.
  min_cluster_size: 4         # cells: 8-connected frontier clusters (free cells 4-adjacent to unknown) smaller than this are ignored
  size_weight: 0.0            # m of path cost traded per m of frontier length (0 = nearest, as frontier_exploration)
  inflation_margin: 0.08      # m added to robot.radius: cells nearer an obstacle are not traversable (covers the grid's half-cell error)
  clearance_distance: 0.3     # m beyond the inflated radius over which a path pays for being near an obstacle
  clearance_cost: 2.0         # extra cost per m of path at the inflated radius, falling linearly to 0 at clearance_distance
  lookahead: 1.0              # m along the path: the farthest waypoint in clear sight within this is the heading target
  heading_tolerance: 0.2      # rad: a larger heading error turns by the nearest of 15/30/60 deg, a smaller goes forward
  target_radius: 0.15         # m: the target is kept while a frontier cell lies this near its goal
  no_progress_steps: 8        # steps in a row without the path to the target getting shorter: blacklist it
  bump_limit: 2               # bumps while pursuing one target: blacklist it
  blacklist_radius: 0.3       # m: a frontier whose goal lies this near a blacklisted goal is never chosen again
  search_range: 1.5           # m: frontier-search's searched area is what the scans saw within this (a victim tag's decode range)
