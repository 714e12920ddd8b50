# Every key of every section, each set to a value other than its default (detector.family,
# whose only accepted value is the default, excepted): config_fields_test loads it to check that
# the loader reads every field of the table, config_hash_test pins its hash.
robot:
  radius: 0.2
  base_height: 0.12
  mass: 7.5
  forward_speed: 0.25
  turn_rate: 0.9
kinect:
  width: 320
  height: 240
  horizontal_fov_deg: 60.5
  mount_x: -0.05
  mount_y: 0.01
  mount_z: 0.3
  depth_min: 0.5
  depth_max: 4.5
  noise: true
  rgb:
    level: low
    shading: 1
    read_noise: 2.5
    shot_noise: 0.1
    exposure_time: 0.01
    exposure_jitter: 0.1
scan:
  scan_height: 8
  range_min: 0.5
  range_max: 4.5
  sectors: 9
detector:
  family: tag36h11
  decimate: 1.5
  sigma: 0.8
  threads: 4
  refine_edges: false
  regions: false
detection:
  miss_rate: 0.1
  false_positive_rate: 0.05
  false_positive_ids: any
  misclassification_rate: 0.1
  dropout_rate: 0.02
  dropout_frames: 4
  confirm_frames: 2
  rate_table: /tmp/rates.csv
learning:
  hidden: [64, 32]
  alpha_nn: 0.25
  beta_nn: 0.2
  alpha_rl: 0.15
  gamma: 0.3
  tau_max: 0.9
  tau_min: 0.02
  forward_weight: 2.5
  replay: 4
  replay_capacity: 2000
  tabular_proximity: 2.0
  tag_inputs: index
  frontier_cue: true
episode:
  coverage_complete: 0.95
  eval_max_steps: 500
  train_max_steps: 300
  learn_during_eval: false
  victims: unknown
mapping:
  resolution: 0.1
  grid_cells: 5
  grid_cell_size: 1.5
sim:
  accuracy: 1.0e-4
  max_step: 0.01
  control_period: 0.025
  sensor_period: 0.5
  forward_distance: 0.4
  timeout_factor: 4.0
  bump_force: 3.0
  contact_stiffness: 1.0e6
  contact_dissipation: 0.5
  contact_friction: 0.4
  traction: 0.7
  integrator: euler2
rewards:
  bump: -2.0
  proximity_distance: 0.8
  proximity_penalty: -0.25
  forward: 0.1
  exploration: 1.5
  victim: 2.0
  frontier_progress: 0.25
frontier:
  min_cluster_size: 6
  size_weight: 0.5
  inflation_margin: 0.1
  clearance_distance: 0.4
  clearance_cost: 1.5
  lookahead: 0.8
  heading_tolerance: 0.3
  target_radius: 0.2
  no_progress_steps: 10
  bump_limit: 3
  blacklist_radius: 0.4
  search_range: 1.2
searcher:
  hidden: [12, 6]
  alpha: 0.03
  momentum: 0.4
  gamma: 0.99
  victim_reward: 2.0
  step_cost: 0.01
  tau_scale: 0.5
  replay: 8
  replay_capacity: 2000
  max_candidates: 10
  option_steps: 60
  classifier_rate: 0.1
  blind: true
