# OMPL control and Dubins planners, the benchmark log, the plan commands.
uavbench_add_test(ompl_planners_test
  SOURCES
    ompl_state_space_test.cpp
    ompl_control_planner_test.cpp
    dubins_planner_test.cpp
    guarded_dubins_space_test.cpp
    plan_bench_test.cpp
    plan_command_test.cpp
    zero_torque_planner_test.cpp
  LIBS uavbench_planners uavbench_env)
