#pragma once

// Draws for the reset noise that give the same numbers with any C++
// standard library. std::mt19937_64's output is fixed by the standard, but
// std::uniform_real_distribution and std::normal_distribution are not: each
// library turns the same bits into different doubles, so a seed would give
// another episode after a change of compiler. These take the raw 64-bit
// output and convert it in a way written down here (docs/mujoco.md,
// "Reset noise and seeds").

#include <random>

namespace uavbench::mujoco {

// Uniform in [low, high): the top 53 bits of one draw as a double in [0, 1),
// scaled. Exact on every platform.
double uniform_draw(std::mt19937_64& random, double low, double high);

// Standard normal by Box-Muller from two uniform draws (the cosine branch;
// the sine branch is dropped, so each call uses exactly two draws and holds
// no state). The arithmetic is exact; std::log and std::cos come from the C
// math library, which glibc rounds correctly and another may round in the
// last bit.
double standard_normal_draw(std::mt19937_64& random);

}  // namespace uavbench::mujoco
