# Networks and their optimiser: the tensor types, activations, dense and
# layer-norm layers, the MLP, Adam, the squashed Gaussian, the binary file
# format of weights and states, the seeded random streams and the math
# backend's settings. Knows only core: nothing of agents, replay or any
# environment.
uavbench_rl_room(nn
  UPDATE_SOURCES
    activation.cpp
    dense_layer.cpp
    layer_norm.cpp
    mlp.cpp
    adam.cpp
    squashed_gaussian.cpp
    binary_io.cpp
    random.cpp
  SOURCES math_backend.cpp
  LINKS uavbench_core Eigen3::Eigen)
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
