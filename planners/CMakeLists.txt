add_library(uavbench_planners
  planner.cpp
  planner_registry.cpp
  # OMPL control and geometric (Dubins) planners
  ompl_state_space.cpp
  ompl_solve.cpp
  ompl_control_planner.cpp
  guarded_dubins_space.cpp
  dubins_planner.cpp
  plan_bench.cpp
  zero_torque_planner.cpp
  # NLopt trajectory optimisation (direct shooting)
  torque_knots.cpp
  shooting_problem.cpp
  trajectory_optimizer.cpp)
target_include_directories(uavbench_planners PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_planners PUBLIC uavbench_env)
# NLopt trajectory optimisation
find_package(NLopt REQUIRED)
target_link_libraries(uavbench_planners PRIVATE NLopt::nlopt)
# OMPL control and geometric (Dubins) planners; its headers appear in ours.
# ompl::ompl wraps Debian's OMPL 1.5 variables in a target (cmake/UavbenchOmpl.cmake),
# so that an installed uavbench names it instead of this machine's paths.
find_package(ompl REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/UavbenchOmpl.cmake)
target_link_libraries(uavbench_planners PUBLIC ompl::ompl)
add_library(uavbench::planners ALIAS uavbench_planners)
uavbench_install_target(uavbench_planners planners)
