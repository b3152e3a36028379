# @package _global_
# Default profile: base.yaml as it is (every figure with real statistics in about an hour on
# 2 cores).
