#include "experiments/episode_run.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "experiments/solve_json.h"
#include "solvers/solver_registry.h"

namespace hipbot::experiments {
namespace {

// Forwards to a hipbot blender and writes each plan's OT problem (cold: no warm start, which
// depends on the solver that made it) as one `hipbot solve` line.
class RecordingBlender final : public blending::Blender {
 public:
  RecordingBlender(std::unique_ptr<blending::Blender> inner, const std::string& path,
                   std::string solver)
      : inner_(std::move(inner)), out_(path), solver_(std::move(solver)) {
    if (!out_) throw std::invalid_argument("record_costs: cannot write '" + path + "'");
  }
  Eigen::MatrixXd plan(const blending::PlanningProblem& planning, const Eigen::MatrixXd& current) override {
    Eigen::MatrixXd beta = inner_->plan(planning, current);
    const auto& ot = dynamic_cast<const blending::OtBlender&>(*inner_);
    solvers::OtProblem problem = ot.last_problem();
    problem.warm_start.reset();
    out_ << problem_to_json(problem, solver_) << '\n';
    return beta;
  }
  const blending::PlanReport& last_report() const override { return inner_->last_report(); }

 private:
  std::unique_ptr<blending::Blender> inner_;
  std::ofstream out_;
  std::string solver_;
};

std::unique_ptr<blending::Blender> make_spec_blender(const RunSpec& spec) {
  if (spec.method == "hipbot" && solvers::SolverRegistry::instance().find(spec.solver) == nullptr) {
    throw std::invalid_argument("solver: unknown or unavailable solver '" + spec.solver + "'");
  }
  blending::BlenderOptions options = spec.blender;
  options.solver = spec.solver;
  options.seed = spec.seed;
  std::unique_ptr<blending::Blender> blender = blending::make_blender(spec.method, options);
  if (!spec.record_costs_jsonl.empty()) {
    if (dynamic_cast<const blending::OtBlender*>(blender.get()) == nullptr) {
      throw std::invalid_argument("record_costs: only the hipbot method solves OT problems (got " +
                                  spec.method + ")");
    }
    blender = std::make_unique<RecordingBlender>(std::move(blender), spec.record_costs_jsonl,
                                                 spec.solver);
  }
  return blender;
}

std::ofstream open_trajectory(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::invalid_argument("trajectory: cannot write '" + path + "'");
  out.precision(10);
  return out;
}

void write_planar_trajectory(const envs::EpisodeResult& result, const std::string& path) {
  std::ofstream out = open_trajectory(path);
  // The world, as comment lines that scripts/plot_trajectory.py reads.
  out << "# start " << result.start.x() << ' ' << result.start.y() << '\n'
      << "# goal " << result.goal.x() << ' ' << result.goal.y() << '\n'
      << "# robot_radius " << result.robot_radius << '\n';
  for (const auto& o : result.initial_obstacles) {
    if (o.shape == envs::PlanarObstacle::Shape::kCircle) {
      out << "# obstacle circle " << o.radius << '\n';
    } else {
      out << "# obstacle box " << 2 * o.half_size.x() << ' ' << 2 * o.half_size.y() << '\n';
    }
  }
  out << "step,time,x,y,vx,vy,obstacles\n";
  for (const auto& p : result.trajectory) {
    out << p.step << ',' << p.time << ',' << p.q.x() << ',' << p.q.y() << ',' << p.qdot.x() << ','
        << p.qdot.y() << ',';
    for (size_t k = 0; k < p.obstacle_centres.size(); ++k) {
      out << (k ? ";" : "") << p.obstacle_centres[k].x() << ' ' << p.obstacle_centres[k].y();
    }
    out << '\n';
  }
}

void write_panda_trajectory(const envs::PandaEpisodeResult& result, const std::string& path) {
  std::ofstream out = open_trajectory(path);
  out << "# target " << result.target.transpose() << '\n';
  out << "step,q1,q2,q3,q4,q5,q6,q7,tcp_x,tcp_y,tcp_z,obstacles\n";
  for (const auto& p : result.trajectory) {
    out << p.step;
    for (int k = 0; k < envs::kPandaDof; ++k) out << ',' << p.q[k];
    out << ',' << p.tcp.x() << ',' << p.tcp.y() << ',' << p.tcp.z() << ',';
    for (size_t k = 0; k < p.obstacle_centres.size(); ++k) {
      out << (k ? ";" : "") << p.obstacle_centres[k].transpose();
    }
    out << '\n';
  }
}

blending::EpisodeMetrics run_planar(const RunSpec& spec, blending::Blender& blender) {
  envs::PlanarWorld world = [&] {
    if (spec.env == "box") {
      envs::BoxWorldConfig config = spec.box;
      config.world = spec.world;
      config.box_speed = spec.dynamic ? spec.obstacle_speed : 0.0;
      return envs::make_box_world(config, spec.seed);
    }
    envs::MazeWorldConfig config = spec.maze;
    config.world = spec.world;
    config.obstacle_speed = spec.dynamic ? spec.obstacle_speed : 0.0;
    config.world.obstacle_accel_noise = spec.dynamic ? spec.obstacle_accel : 0.0;
    return envs::make_maze_world(config, spec.seed);
  }();
  const envs::PlanarExpertBank bank(spec.experts);
  const envs::PlanarRolloutEvaluator evaluator(bank, world.config(), spec.cost);
  blending::EpisodeOptions options = spec.episode;
  options.record_trajectory = !spec.trajectory_csv.empty();
  const envs::EpisodeResult result = envs::run_episode(world, bank, evaluator, blender, options);
  if (options.record_trajectory) write_planar_trajectory(result, spec.trajectory_csv);
  return result.metrics;
}

blending::EpisodeMetrics run_panda(const RunSpec& spec, blending::Blender& blender) {
  envs::PandaWorldConfig config = spec.panda;
  config.motion = spec.dynamic ? spec.panda_dynamic_motion : envs::ObstacleMotion::kStatic;
  const envs::PandaWorld world = envs::make_panda_box_world(envs::default_panda_model(), config, spec.seed);
  const envs::PandaExpertBank bank(spec.panda_experts);
  envs::PandaCostParams cost = spec.panda_cost;
  cost.horizon = spec.cost.horizon;
  const envs::PandaRolloutEvaluator evaluator(bank, cost);
  blending::EpisodeOptions options = spec.episode;
  options.record_trajectory = !spec.trajectory_csv.empty();
  const envs::PandaEpisodeResult result =
      envs::run_panda_episode(world, bank, evaluator, blender, options);
  if (options.record_trajectory) write_panda_trajectory(result, spec.trajectory_csv);
  return result.metrics;
}

void write_mema_trajectory(const envs::MemaEpisodeResult& result, const std::string& path) {
  std::ofstream out = open_trajectory(path);
  out << "time,tracking_error_left,tracking_error_right,torso,collision\n";
  for (const auto& p : result.trajectory) {
    out << p.time << ',' << p.tracking_error[0] << ',' << p.tracking_error[1] << ',' << p.torso << ','
        << (p.collision ? 1 : 0) << '\n';
  }
}

blending::EpisodeMetrics run_mema(const RunSpec& spec, blending::Blender& blender) {
  const envs::MemaWorld world(envs::DualArmModel{envs::default_panda_model()}, spec.mema, spec.seed);
  const envs::MemaExpertBank bank;
  envs::MemaCostParams cost = spec.mema_cost;
  cost.horizon = spec.cost.horizon;
  const envs::MemaRolloutEvaluator evaluator(bank, cost);
  blending::EpisodeOptions options = spec.episode;
  options.record_trajectory = !spec.trajectory_csv.empty();
  const envs::MemaEpisodeResult result = envs::run_mema_episode(world, bank, evaluator, blender, options);
  if (options.record_trajectory) write_mema_trajectory(result, spec.trajectory_csv);
  return result.metrics;
}

}  // namespace

blending::EpisodeMetrics run_spec_episode(const RunSpec& spec) {
  if (spec.env != "box" && spec.env != "maze" && spec.env != "panda" && spec.env != "mema") {
    throw std::invalid_argument("env: unknown world '" + spec.env + "' (known: box, maze, panda, mema)");
  }
  const std::unique_ptr<blending::Blender> blender = make_spec_blender(spec);
  if (spec.env == "panda") return run_panda(spec, *blender);
  if (spec.env == "mema") return run_mema(spec, *blender);
  return run_planar(spec, *blender);
}

std::string metrics_json(const RunSpec& spec, const blending::EpisodeMetrics& m) {
  const bool planned = spec.method != "rmpflow";
  nlohmann::json j{{"env", spec.env},
                   {"dynamic", spec.dynamic},
                   {"mode", std::string(blending::to_string(spec.episode.mode))},
                   {"method", spec.method},
                   {"solver", spec.method == "hipbot" ? nlohmann::json(spec.solver) : nlohmann::json()},
                   {"horizon", planned ? nlohmann::json(spec.cost.horizon) : nlohmann::json()},
                   {"seed", spec.seed},
                   {"obstacles", spec.env == "panda" ? nlohmann::json(spec.panda.obstacles) : nlohmann::json()},
                   {"combination", spec.env == "mema" ? nlohmann::json(std::string(blending::to_string(
                                                            spec.mema_cost.combination)))
                                                      : nlohmann::json()},
                   {"tracking_error", m.tracking_error.empty() ? nlohmann::json() : nlohmann::json(m.tracking_error)},
                   {"success", m.success},
                   {"reached", m.reached},
                   {"safe", m.safe},
                   {"collisions", m.collisions},
                   {"d2g", m.d2g},
                   {"steps", m.steps},
                   {"planning_hz", m.planning_hz},
                   {"latency_mean_ms", m.latency_mean_ms},
                   {"latency_p95_ms", m.latency_p95_ms},
                   {"resolve_clamps", m.resolve_clamps},
                   {"plans", m.plans},
                   {"plans_limited", m.plans_limited},
                   {"plan_fallbacks", m.plan_fallbacks}};
  return j.dump();
}

void print_metrics(const RunSpec& spec, const blending::EpisodeMetrics& m, std::ostream& out) {
  const bool metres = spec.env == "panda" || spec.env == "mema";
  const char* unit = metres ? "m" : "px";
  out << spec.env;
  if (spec.env != "mema") out << (spec.dynamic ? " (dynamic)" : " (static)");  // MEMA's obstacle always moves
  if (spec.env == "panda") out << ", " << spec.panda.obstacles << " obstacles";
  out << ", " << spec.method;
  if (spec.method == "hipbot") out << " [" << spec.solver << "]";
  if (spec.method != "rmpflow") out << ", h = " << spec.cost.horizon;
  out << ", seed " << spec.seed << ", " << blending::to_string(spec.episode.mode) << '\n'
      << "  SUC " << (m.success ? "yes" : "no") << "  reached " << (m.reached ? "yes" : "no")
      << "  SAFE " << (m.safe ? "yes" : "no") << " (" << m.collisions << " collision steps)\n"
      << (spec.env == "mema" ? "  mean tracking error " : "  D2G ") << m.d2g << ' ' << unit;
  if (m.tracking_error.size() == 2) {
    out << " (left " << m.tracking_error[0] << ", right " << m.tracking_error[1] << ")";
  }
  out << "  TS " << m.steps << " steps\n"
      << "  planning: " << m.plans << " plans, " << m.planning_hz << " Hz, latency mean "
      << m.latency_mean_ms << " ms, p95 " << m.latency_p95_ms << " ms\n"
      << "  pseudo-inverse: " << m.resolve_clamps << " clamped singular values, "
      << m.plans_limited << " plans cut short (iteration/time limit), " << m.plan_fallbacks
      << " plans fell back to the previous beta\n";
}

}  // namespace hipbot::experiments
