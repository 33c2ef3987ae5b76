# An experiment beyond the paper: SACHER whose deterministic policy is a
# Polyak average of its actor (policy_average_tau, docs/learners.md), next to
# the paper's SACHER, on env1. The question: does averaging stop the final
# deterministic path from flipping between landing and missing?
#
#   uavbench suite suites/policy-average.yaml --out results/policy-average --jobs 2 [--resume]
#
# Training is bit for bit the same in both (exploration uses the current
# actor); only the deterministic policy differs. The plain cell was made by
# the paper suite (results/paper) before it switched averaging on, and moved
# here: same command, same seed.
name: policy-average
scenes: [env1]
seeds: [1]
learners:
  - {agent: sacher, label: sacher-avg, episodes: 2000, set: {policy_average_tau: 1e-4}}
  - {agent: sacher, episodes: 2000}
