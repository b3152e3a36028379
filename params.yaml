# Default profile. The pipeline issue adds Hydra profiles (smoke / default / paper) on top.
envs:
  fr9:
    layout: 9x9
    reward: standard
    slip: 0.0
convergence:
  seed: 0
  max_episodes:
    fr9: 10000
  eval_every:
    fr9: 50
wvf:
  levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
  seeds: [0, 1, 2, 3, 4]
