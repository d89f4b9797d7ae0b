#include "solvers/ot_problem.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace hipbot::solvers {
namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// "field: reason" for the first bad entry of a prior vector, or empty.
std::string check_prior(const Eigen::VectorXd& w, std::string_view field,
                        std::string_view length_name, Eigen::Index expected) {
  std::ostringstream error;
  if (w.size() != expected) {
    error << field << ": has " << w.size() << " entries but C has " << expected << ' '
          << length_name;
    return error.str();
  }
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k])) {
      error << field << ": entry " << k << " is not finite (" << format_number(w[k]) << ')';
      return error.str();
    }
    if (w[k] < 0.0) {
      error << field << ": entry " << k << " is negative (" << format_number(w[k])
            << "); masses must be >= 0";
      return error.str();
    }
  }
  if (w.sum() <= 0.0) {
    error << field << ": total mass is 0; at least one entry must be positive";
    return error.str();
  }
  return {};
}

std::string check_potential(const Eigen::VectorXd& p, std::string_view field,
                            Eigen::Index expected) {
  std::ostringstream error;
  if (p.size() != expected) {
    error << field << ": has " << p.size() << " entries, expected " << expected;
    return error.str();
  }
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    if (std::isnan(p[k]) || p[k] == kInf) {
      error << field << ": entry " << k << " is " << format_number(p[k])
            << " (finite values, or -inf on a zero-mass entry)";
      return error.str();
    }
  }
  return {};
}

}  // namespace

std::string_view to_string(ProblemClass problem_class) {
  switch (problem_class) {
    case ProblemClass::kUnbalancedEntropic: return "unbalanced entropic";
    case ProblemClass::kBalancedEntropic: return "balanced entropic";
    case ProblemClass::kBalancedExact: return "balanced exact (LP)";
  }
  return "unknown";
}

bool OtProblem::balanced() const { return reg_m_a == kInf && reg_m_b == kInf; }

std::string OtProblem::validate() const {
  std::ostringstream error;
  if (C.rows() == 0 || C.cols() == 0) {
    error << "C: is empty (" << C.rows() << " x " << C.cols() << "); need at least 1 x 1";
    return error.str();
  }
  for (Eigen::Index j = 0; j < C.cols(); ++j) {
    for (Eigen::Index i = 0; i < C.rows(); ++i) {
      if (!std::isfinite(C(i, j))) {
        error << "C: entry (" << i << ", " << j << ") is not finite (" << format_number(C(i, j))
              << ')';
        return error.str();
      }
    }
  }
  if (auto e = check_prior(a, "a", "rows", C.rows()); !e.empty()) return e;
  if (auto e = check_prior(b, "b", "columns", C.cols()); !e.empty()) return e;
  if (!std::isfinite(reg) || reg < 0.0) {
    error << "reg: must be finite and >= 0 (got " << format_number(reg) << ')';
    return error.str();
  }
  for (double reg_m : {reg_m_a, reg_m_b}) {
    if (std::isnan(reg_m) || reg_m <= 0.0) {
      error << "reg_m: must be > 0 or inf (got " << format_number(reg_m) << ')';
      return error.str();
    }
  }
  if (warm_start) {
    if (auto e = check_potential(warm_start->f, "warm_start.f", C.rows()); !e.empty()) return e;
    if (auto e = check_potential(warm_start->g, "warm_start.g", C.cols()); !e.empty()) return e;
  }
  return {};
}

std::optional<ProblemClass> OtProblem::classify(std::string* error) const {
  const bool a_side_finite = std::isfinite(reg_m_a);
  const bool b_side_finite = std::isfinite(reg_m_b);
  if (a_side_finite != b_side_finite) {
    *error = "reg_m: one side finite and the other infinite (semi-balanced) is not supported; "
             "give both sides finite, or \"inf\"";
    return std::nullopt;
  }
  if (!a_side_finite) {
    const double mass_a = a.sum();
    const double mass_b = b.sum();
    if (std::abs(mass_a - mass_b) > kMassTolerance * std::max(mass_a, mass_b)) {
      *error = "b: total mass " + format_number(mass_b) + " differs from a's total mass " +
               format_number(mass_a) +
               "; the balanced problem needs equal masses (use a finite reg_m for unequal ones)";
      return std::nullopt;
    }
    return reg > 0.0 ? ProblemClass::kBalancedEntropic : ProblemClass::kBalancedExact;
  }
  if (reg == 0.0) {
    *error = "reg: must be > 0 for an unbalanced problem (finite reg_m); got 0";
    return std::nullopt;
  }
  return ProblemClass::kUnbalancedEntropic;
}

OtProblem make_unbalanced_problem(Eigen::MatrixXd C, Eigen::VectorXd a, Eigen::VectorXd b,
                                  double reg, double reg_m) {
  OtProblem problem;
  problem.C = std::move(C);
  problem.a = std::move(a);
  problem.b = std::move(b);
  problem.reg = reg;
  problem.reg_m_a = reg_m;
  problem.reg_m_b = reg_m;
  return problem;
}

OtProblem make_balanced_problem(Eigen::MatrixXd C, Eigen::VectorXd a, Eigen::VectorXd b,
                                double reg) {
  return make_unbalanced_problem(std::move(C), std::move(a), std::move(b), reg, kInf);
}

OtProblem make_exact_problem(Eigen::MatrixXd C, Eigen::VectorXd a, Eigen::VectorXd b) {
  return make_unbalanced_problem(std::move(C), std::move(a), std::move(b), 0.0, kInf);
}

}  // namespace hipbot::solvers
