# An experiment beyond the paper: SACHER whose deterministic policy is a
# Polyak average of its actor (policy_average_tau, docs/learners.md), next to
# the paper's SACHER, on env1. The question: does averaging stop the final
# deterministic path from flipping between landing and missing?
#
#   uavbench suite suites/policy-average.yaml --out results/policy-average --jobs 1 [--resume]
name: policy-average
scenes: [env1]
seeds: [1]
learners:
  - {agent: sacher, label: sacher-avg, episodes: 2000, set: {policy_average_tau: 1e-4}}
