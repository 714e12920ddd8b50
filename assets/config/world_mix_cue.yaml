# world_mix.yaml with the frontier cue (learning.frontier_cue, departure 10): three more state
# inputs, the way through the known free space to the nearest frontier and how far it is.
# Everything not given here is the paper's default.
learning:
  frontier_cue: true          # 55 inputs: the paper's 52 and the cue's 3
episode:
  train_max_steps: 400        # a training episode ends when exploration completes or after 400 steps
rewards:
  frontier_progress: 0.3      # up to 0.3 more for a step that shortens the way to the nearest frontier
