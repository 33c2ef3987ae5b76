# Many queries (start, goal pairs of a randomised scene) answered by a policy
# or a planner and scored alike: replay, hexarotor tracking, answer times
# (docs/generalisation.md). Knows paths and the tracker, nothing of how an
# answer was made.
add_library(uavbench_queries query_scoring.cpp demonstration_library.cpp)
target_include_directories(uavbench_queries PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_queries PUBLIC uavbench_tracking uavbench_env uavbench_core PRIVATE nlohmann_json::nlohmann_json)
add_library(uavbench::queries ALIAS uavbench_queries)
uavbench_install_target(uavbench_queries queries)
