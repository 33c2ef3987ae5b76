add_library(uavbench_planners
  planner.cpp
  planner_registry.cpp
  # OMPL control and geometric (Dubins) planners
  ompl_state_space.cpp
  ompl_solve.cpp
  ompl_control_planner.cpp
  dubins_planner.cpp
  plan_bench.cpp
  zero_torque_planner.cpp
  # NLopt trajectory optimisation (direct shooting)
  torque_knots.cpp
  shooting_problem.cpp
  trajectory_optimizer.cpp)
target_include_directories(uavbench_planners PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(uavbench_planners PUBLIC uavbench_env)
# NLopt trajectory optimisation
find_package(NLopt REQUIRED)
target_link_libraries(uavbench_planners PRIVATE NLopt::nlopt)
# OMPL control and geometric (Dubins) planners; its headers appear in ours
find_package(ompl REQUIRED)
target_include_directories(uavbench_planners SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(uavbench_planners PUBLIC ${OMPL_LIBRARIES})
