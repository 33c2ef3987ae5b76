# Networks and their optimiser: the tensor types, activations, dense and
# layer-norm layers, the MLP, Adam, the squashed Gaussian, the binary file
# format of weights and states, the seeded random streams and the math
# backend's settings. Knows only core: nothing of agents, replay or any
# environment.

# The part of this room an agent's update() runs (rl/CMakeLists.txt).
set(UAVBENCH_RL_NN_UPDATE_SOURCES
  activation.cpp
  dense_layer.cpp
  layer_norm.cpp
  mlp.cpp
  adam.cpp
  squashed_gaussian.cpp
  binary_io.cpp
  random.cpp)
add_library(uavbench_rl_nn
  ${UAVBENCH_RL_NN_UPDATE_SOURCES}
  math_backend.cpp)
list(TRANSFORM UAVBENCH_RL_NN_UPDATE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(UAVBENCH_RL_NN_UPDATE_SOURCES ${UAVBENCH_RL_NN_UPDATE_SOURCES} PARENT_SCOPE)
target_include_directories(uavbench_rl_nn PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_rl_nn PUBLIC uavbench_core Eigen3::Eigen)
uavbench_rl_configure_backend(uavbench_rl_nn)

# GCC 12 warns falsely inside its own AVX-512 intrinsics once Eigen's float
# products are inlined (-Wmaybe-uninitialized on _mm512_undefined_*, GCC bug
# 105593, fixed in GCC 13). Public: every unit that instantiates the rl
# products (the rooms above, tests, benchmarks) meets it. Only for the
# affected compilers.
target_compile_options(uavbench_rl_nn PUBLIC
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-maybe-uninitialized>)
# The same false positive, as -Wuninitialized, in the sanitizer build's
# AVX-512 code (_mm512_min_ps under Eigen's fast tanh in rl/agents/sac.cpp).
if(UAVBENCH_SANITIZE)
  target_compile_options(uavbench_rl_nn PUBLIC
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-uninitialized>)
endif()
add_library(uavbench::rl_nn ALIAS uavbench_rl_nn)
uavbench_install_target(uavbench_rl_nn rl_nn)
