# Hydra entry point for `dvc exp run -S profile=smoke|default|paper -S key=value`.
# DVC composes this into params.yaml (params.yaml itself is the default profile).
defaults:
  - profile: default
  - _self_
