# linear-dpg beside DDPG on env1, one seed, a few episodes: the pipeline
# (train, eval, tracking, report) with an agent from outside the tree, in
# well under a minute. Learning takes the paper's 2000 episodes.
#
#   build/uavbench-linear-dpg suite suite.yaml --out out/linear-dpg
name: linear-dpg
scenes: [env1]
seeds: [1]
learners:
  - {agent: linear-dpg, episodes: 4, set: {warmup_steps: 200}}
  - {agent: ddpg, episodes: 4, set: {warmup_steps: 200}}
