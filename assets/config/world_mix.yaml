# The generalisation experiment's config (sar experiment generalise, docs/results.md "Beyond the
# paper's room"): the paper's config (paper.yaml) with training episodes cut at 400 steps, so
# that a world mix moves on to its next world even where exploration is slow. Everything not
# given here is the paper's default.
episode:
  train_max_steps: 400        # a training episode ends when exploration completes or after 400 steps
