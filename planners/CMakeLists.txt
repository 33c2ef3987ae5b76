add_library(uavbench_planners
  planner.cpp
  planner_registry.cpp)
target_include_directories(uavbench_planners PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(uavbench_planners PUBLIC uavbench_env)
