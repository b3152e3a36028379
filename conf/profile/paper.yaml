# @package _global_
# Paper profile: the thesis' sizes (NEAT 3000 x 300 x 25 in Four Rooms, 800 x 80 x 15 in
# Boxman; fitness curve 1500 x 150 x 15). Only what differs from base.yaml.
profile_name: paper
neat: {population: 300, generations: 3000}
experiments:
  boxman:
    neat: {generations: 800}
  # F15 at the paper's scale: the curve moves up to the thesis' budget (3000 x 300)
  budget_small:
    neat: {population: 150, generations: 300}
  budget_medium:
    neat: {generations: 1000}
  budget_large:
    neat: {population: 300, generations: 3000}
  budget_small_plateau:
    neat: {population: 150, generations: 300}
  budget_medium_plateau:
    neat: {generations: 1000}
  budget_large_plateau:
    neat: {population: 300, generations: 3000}
fitness_curve: {generations: 1500}
boxman:
  # Multi-head layout (base.yaml): measured to converge in 22k shared steps where one network
  # per task (the thesis' layout, multitask: false) needs 8k-19k steps each and one of five
  # collapsed again at 30k (docs/choices.md, README).
  convergence: {max_steps: 60000}
transfer:
  boxman_neat: {generations: 800}
  finetune_neat: {generations: 400}
