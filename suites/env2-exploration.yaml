# An experiment beyond the paper: why SACHER does not find the landing on
# env2 (Environment II) with the paper's settings, and what exploration
# changes do. With them, seed 1 circles outside the obstacle grid (return
# about -130): every way towards the goal crosses a -10-per-step obstacle
# margin before it pays. Each variant changes one thing against the paper
# suite's SACHER (averaged readout, policy_average_tau = 1e-4):
#   ent0       target_entropy 0 instead of -dim(A) = -1: more exploration
#   future     HER goals from the rest of the episode (the HER paper's best)
#              instead of the paper's "episode" strategy
#   future-ent0  both
#   explore50  half the training episodes from a random obstacle-free start
#              (exploring_starts, docs/learners.md)
#
#   uavbench suite suites/env2-exploration.yaml --out results/env2-exploration --jobs 2 [--resume]
#
# progress_every only sets how often the trainer prints; it was part of the
# runs' command lines (they were first run by hand with `uavbench train`,
# then moved into the cells), so it stays part of their recorded settings.
name: env2-exploration
scenes: [env2]
seeds: [1]
learners:
  - {agent: sacher, label: sacher-ent0, episodes: 2000, set: {policy_average_tau: 1e-4, target_entropy: 0, progress_every: 50}}
  - {agent: sacher, label: sacher-future, episodes: 2000, set: {policy_average_tau: 1e-4, her: future, progress_every: 50}}
  - {agent: sacher, label: sacher-future-ent0, episodes: 2000, set: {policy_average_tau: 1e-4, her: future, target_entropy: 0, progress_every: 50}}
  - {agent: sacher, label: sacher-explore50, episodes: 800, set: {policy_average_tau: 1e-4, exploring_starts: 0.5, progress_every: 50}}
