# Hydra entry point for `dvc exp run -S profile=smoke|default|paper -S key=value`.
# base.yaml holds every param at its default; a profile states only what it changes;
# DVC composes the result into params.yaml.
defaults:
  - base
  - profile: default
  - _self_
