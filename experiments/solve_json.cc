#include "experiments/solve_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <optional>
#include <vector>
#include <sstream>

#include "experiments/config_tree.h"
#include "experiments/registry_listing.h"
#include "solvers/solver_registry.h"

namespace hipbot::experiments {
namespace {

using nlohmann::json;
using solvers::kInf;

[[noreturn]] void fail(const std::string& field, const std::string& reason) {
  throw core::ConfigError(field + ": " + reason);
}

double read_number(const json& value, const std::string& field) {
  if (!value.is_number()) fail(field, "must be a number (got " + core::value_text(value) + ")");
  return value.get<double>();
}

// A number, or "inf" (also YAML's ".inf").
double read_number_or_inf(const json& value, const std::string& field) {
  double x;
  if (!core::config_number(value, x))
    fail(field, "must be a number or \"inf\" (got " + core::value_text(value) + ")");
  return x;
}

Eigen::VectorXd read_vector(const json& value, const std::string& field, bool allow_minus_inf) {
  if (!value.is_array()) fail(field, "must be an array of numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(value.size()));
  for (size_t k = 0; k < value.size(); ++k) {
    const std::string entry = field + "[" + std::to_string(k) + "]";
    // Potentials of zero-mass entries are -inf; result_to_json prints them as null.
    if (allow_minus_inf && (value[k].is_null() || value[k] == "-inf")) {
      v[static_cast<Eigen::Index>(k)] = -kInf;
    } else {
      v[static_cast<Eigen::Index>(k)] = read_number(value[k], entry);
    }
  }
  return v;
}

Eigen::MatrixXd read_matrix(const json& value, const std::string& field) {
  if (!value.is_array() || value.empty()) fail(field, "must be a non-empty array of rows");
  const size_t rows = value.size();
  if (!value[0].is_array()) fail(field, "row 0 must be an array of numbers");
  const size_t cols = value[0].size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (size_t i = 0; i < rows; ++i) {
    const json& row = value[i];
    if (!row.is_array()) fail(field, "row " + std::to_string(i) + " must be an array of numbers");
    if (row.size() != cols) {
      fail(field, "row " + std::to_string(i) + " has " + std::to_string(row.size()) + " entries, row 0 has " +
                      std::to_string(cols));
    }
    for (size_t j = 0; j < cols; ++j) {
      if (!row[j].is_number()) {
        fail(field, "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") must be a number");
      }
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j].get<double>();
    }
  }
  return M;
}

json vector_json(const Eigen::VectorXd& v) {
  if (v.size() == 0) return nullptr;
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The format's keys, each stated once. The problem's values (signs, finiteness, sizes against C,
// masses) are OtProblem::validate's to refuse, the options' the solver schemas' (Solver::solve).
const core::Schema<SolveRequest>& solve_request_schema() {
  using R = SolveRequest;
  static const core::Schema<R> schema = [] {
    core::Schema<R> s;
    s.value<Eigen::MatrixXd>(
        "C", [](R& r) -> Eigen::MatrixXd& { return r.problem.C; }, "matrix", "n rows of m numbers",
        "required: the cost matrix (n experts x m agents)", read_matrix,
        [](const Eigen::MatrixXd&) { return json(nullptr); });
    s.value<Eigen::VectorXd>(
        "a", [](R& r) -> Eigen::VectorXd& { return r.problem.a; }, "array", "n numbers >= 0",
        "required: the row (expert) priors",
        [](const json& v, const std::string& where) { return read_vector(v, where, false); }, vector_json);
    s.value<Eigen::VectorXd>(
        "b", [](R& r) -> Eigen::VectorXd& { return r.problem.b; }, "array", "m numbers >= 0",
        "required: the column (agent) priors",
        [](const json& v, const std::string& where) { return read_vector(v, where, false); }, vector_json);
    s.value<double>(
        "reg", [](R& r) -> double& { return r.problem.reg; }, "number", "[0, inf)",
        "entropic regularisation in units of C; 0: the exact LP", read_number,
        [](const double& x) { return json(x); });
    s.custom(
        "reg_m", "number or pair", "(0, inf] or [a_side, b_side]",
        "marginal relaxation (KL weight) of both sides, or of each; \"inf\": balanced",
        [](R& r, const json& v, const std::string& where) {
          if (v.is_array()) {
            if (v.size() != 2) fail(where, "a pair must have exactly 2 entries [a_side, b_side]");
            r.problem.reg_m_a = read_number_or_inf(v[0], where + "[0]");
            r.problem.reg_m_b = read_number_or_inf(v[1], where + "[1]");
          } else {
            r.problem.reg_m_a = r.problem.reg_m_b = read_number_or_inf(v, where);
          }
        },
        [](const R& r) { return core::config_value(r.problem.reg_m_a); });
    s.text(
        "solver", [](R& r) -> std::string& { return r.solver; }, "a name of `hipbot solvers`",
        "the solver; auto picks a backend and says which");
    s.value<solvers::SolverOptions>(
        "options", [](R& r) -> solvers::SolverOptions& { return r.options; }, "mapping",
        "options of `hipbot solvers`", "every solver's options and the solver's own",
        [](const json& v, const std::string&) { return solvers::read_solver_options(v); },
        [](const solvers::SolverOptions&) { return json::object(); });
    s.value<std::optional<solvers::Potentials>>(
        "warm_start", [](R& r) -> std::optional<solvers::Potentials>& { return r.problem.warm_start; },
        "mapping", "{f: n numbers, g: m numbers}",
        "potentials to start from (a result's `potentials`); null or \"-inf\" on zero-mass entries",
        [](const json& warm, const std::string& where) {
          if (!warm.is_object() || !warm.contains("f") || !warm.contains("g") || warm.size() != 2) {
            fail(where, "must be an object {\"f\": [...], \"g\": [...]}");
          }
          return std::optional<solvers::Potentials>(solvers::Potentials{
              read_vector(warm["f"], where + ".f", true), read_vector(warm["g"], where + ".g", true)});
        },
        [](const std::optional<solvers::Potentials>&) { return json(nullptr); });
    s.check([](const R& r) -> std::string {
      if (r.problem.C.size() == 0) return "C: missing";
      if (r.problem.a.size() == 0) return "a: missing or empty";
      if (r.problem.b.size() == 0) return "b: missing or empty";
      return {};
    });
    return s;
  }();
  return schema;
}

// 17 significant digits; non-finite as null.
void write_number(std::ostream& out, double x) {
  if (!std::isfinite(x)) {
    out << "null";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  out << buffer;
}

void write_vector(std::ostream& out, const Eigen::VectorXd& v) {
  out << '[';
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    if (k > 0) out << ',';
    write_number(out, v[k]);
  }
  out << ']';
}

}  // namespace

SolveRequest parse_solve_request(std::string_view json_text) {
  try {
    const json document = parse_json_document(json_text, "json");
    if (!document.is_object()) fail("json", "the problem must be a JSON object");
    return solve_request_schema().parse(document, "");
  } catch (const core::ConfigError& error) {
    throw InputError(error.what());
  }
}

std::string solve_format_markdown() { return keys_markdown(keys_json(solve_request_schema()), "key"); }

std::string problem_to_json(const solvers::OtProblem& problem, const std::string& solver) {
  std::ostringstream out;
  out << "{\"C\":[";
  for (Eigen::Index i = 0; i < problem.rows(); ++i) {
    if (i > 0) out << ',';
    write_vector(out, problem.C.row(i).transpose());
  }
  out << "],\"a\":";
  write_vector(out, problem.a);
  out << ",\"b\":";
  write_vector(out, problem.b);
  out << ",\"reg\":";
  write_number(out, problem.reg);
  auto side = [&](double reg_m) {
    if (std::isfinite(reg_m)) {
      write_number(out, reg_m);
    } else {
      out << "\"inf\"";
    }
  };
  out << ",\"reg_m\":[";
  side(problem.reg_m_a);
  out << ',';
  side(problem.reg_m_b);
  out << "],\"solver\":" << json(solver).dump() << '}';
  return out.str();
}

std::string result_to_json(const solvers::OtResult& result) {
  std::ostringstream out;
  const auto evaluation = result.evaluation.value_or(solvers::PlanEvaluation{});
  const double undefined = std::nan("");
  const bool evaluated = result.evaluation.has_value();
  out << "{\"solver\":" << json(result.solver).dump()
      << ",\"status\":" << json(std::string(to_string(result.status))).dump()
      << ",\"message\":" << json(result.message).dump() << ",\"iterations\":" << result.iterations
      << ",\"plan\":[";
  for (Eigen::Index i = 0; i < result.plan.rows(); ++i) {
    if (i > 0) out << ',';
    write_vector(out, result.plan.row(i).transpose());
  }
  out << "],\"transport_cost\":";
  write_number(out, evaluated ? evaluation.transport_cost : undefined);
  out << ",\"objective\":";
  write_number(out, evaluated ? evaluation.objective : undefined);
  out << ",\"optimality_residual\":";
  write_number(out, evaluation.optimality_residual.value_or(undefined));
  out << ",\"marginal_residual\":";
  write_number(out, evaluated ? evaluation.marginal_residual : undefined);
  out << ",\"duality_gap\":";
  write_number(out, evaluation.duality_gap.value_or(undefined));
  out << ",\"gap_allowance\":";
  write_number(out, evaluation.duality_gap ? evaluation.gap_allowance : undefined);
  out << ",\"rounding_l1\":";
  write_number(out, evaluation.rounding_l1.value_or(undefined));
  out << ",\"time_s\":";
  write_number(out, result.time_s);
  out << ",\"potentials\":{\"f\":";
  write_vector(out, result.potentials.f);
  out << ",\"g\":";
  write_vector(out, result.potentials.g);
  out << '}';
  if (!result.trace.empty()) {  // options.trace: one row per check of the stopping test
    out << ",\"trace\":[";
    for (size_t k = 0; k < result.trace.size(); ++k) {
      const solvers::TraceRow& row = result.trace[k];
      out << (k > 0 ? "," : "") << "{\"iteration\":" << row.iteration << ",\"residual\":";
      write_number(out, row.residual);
      out << ",\"time_s\":";
      write_number(out, row.time_s);
      out << '}';
    }
    out << ']';
  }
  out << '}';
  return out.str();
}

std::string read_capped(std::istream& in, long long max_bytes, const std::string& field) {
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize n = in.gcount();
    if (static_cast<long long>(text.size()) + n > max_bytes) {
      throw InputError(field + ": the input exceeds " + std::to_string(max_bytes) +
                       " bytes (--max-input-bytes raises the cap)");
    }
    text.append(buffer, static_cast<size_t>(n));
  }
  if (in.bad()) throw InputError(field + ": cannot read the input");
  return text;
}

int run_solve(std::istream& in, std::ostream& out, std::ostream& err, int repeat, long long max_bytes) {
  SolveRequest request;
  try {
    request = parse_solve_request(read_capped(in, max_bytes, "file"));
  } catch (const InputError& error) {
    err << error.what() << '\n';
    return 2;
  }
  const auto& registry = solvers::SolverRegistry::instance();
  solvers::OtResult result = registry.solve(request.solver, request.problem, request.options);
  double fastest = result.time_s;
  for (int k = 1; k < repeat; ++k) {
    result = registry.solve(request.solver, request.problem, request.options);
    fastest = std::min(fastest, result.time_s);
  }
  result.time_s = fastest;
  if (result.status == solvers::Status::kInvalidInput) {
    err << result.message << '\n';
    return 2;
  }
  out << result_to_json(result) << '\n';
  return 0;
}

}  // namespace hipbot::experiments
