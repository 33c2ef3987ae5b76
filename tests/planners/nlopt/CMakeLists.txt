# NLopt trajectory optimisation: knots, shooting problem (gradient checks),
# the planner on the built-in scenes.
uavbench_add_test(uavbench_nlopt_tests
  SOURCES torque_knots_test.cpp shooting_problem_test.cpp trajectory_optimizer_test.cpp
  LIBS uavbench_planners)
