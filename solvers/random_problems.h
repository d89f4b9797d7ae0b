#pragma once
// Seeded random problems shared by the tests, the benchmarks and `hipbot compare`.

#include <cstdint>

#include "solvers/ot_problem.h"

namespace hipbot::solvers {

// C uniform in [0, 1]; a, b uniform in [0.1, 1] scaled to the given masses.
OtProblem random_uniform_problem(Eigen::Index n, Eigen::Index m, double reg, double reg_m,
                                 std::uint64_t seed, double mass_a = 1.0, double mass_b = 1.0);

// C_ij = |x_i - y_j|^2 / max, x and y uniform in [0, 1]^2; a, b as above.
OtProblem random_points_problem(Eigen::Index n, Eigen::Index m, double reg, double reg_m,
                                std::uint64_t seed, double mass_a = 1.0, double mass_b = 1.0);

}  // namespace hipbot::solvers
