# The paper's grid at a tiny budget: every learner and a sampling and an
# optimising planner on every paper scene, one seed. Run by the README's main
# command and by the integration test; about a minute on two idle cores. Numbers
# from it say that the pipeline works, not how good a method is (that is
# suites/paper.yaml).
name: smoke
scenes: [env1, env2, env2a, env2b]
seeds: [1]
learners:
  - {agent: sac, episodes: 6}
  - {agent: ddpg, episodes: 6}
  - {agent: sacher, episodes: 6}
planners:
  - {planner: ompl-sst, time_limit: 1}
  - {planner: nlopt-slsqp, time_limit: 2}
