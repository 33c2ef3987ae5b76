uavbench_add_test(rl_nn_test
  SOURCES mlp_test.cpp adam_test.cpp squashed_gaussian_test.cpp agent_gradient_test.cpp
  LIBS uavbench_rl)
