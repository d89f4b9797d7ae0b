// The MEMA world's blend: with a shared joint the argmin of the summed energy differs from the
// paper's sum of the agents' natural accelerations, and agrees with it when the joints are
// disjoint; the n x 2 cost matrix feeds every blender.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "blending/blender_registry.h"
#include "envs/mema/episode.h"

namespace hipbot::envs {
using namespace hipbot::blending;
namespace {

using envs::DualArmVector;

struct RandomState {
  DualArmVector q, qd;
};

RandomState random_state(const envs::DualArmModel& model, std::mt19937_64& rng) {
  RandomState s;
  const DualArmVector low = model.q_min(), high = model.q_max();
  for (int k = 0; k < envs::kDualArmDof; ++k) {
    // Near the ready pose: far-off random configurations put the arms inside each other.
    s.q[k] = std::clamp(model.ready()[k] + std::normal_distribution<double>(0.0, 0.3)(rng), low[k], high[k]);
    s.qd[k] = std::normal_distribution<double>(0.0, 0.3)(rng);
  }
  return s;
}

// Sum over agents of 1/2 (a - M_j^+ f_j)^T M_j (a - M_j^+ f_j): the energy the argmin minimises.
double summed_energy(const std::array<experts::ConfigRmp, 2>& agents, const experts::ConfigVector& a) {
  double energy = 0.0;
  for (const auto& agent : agents) {
    const experts::ConfigVector natural = experts::resolve(agent);
    energy += 0.5 * (a - natural).dot(agent.M * (a - natural));
  }
  return energy;
}

TEST(Mema, ArgminAndThePaperSumDifferWhenTheAgentsShareJoints) {
  const envs::DualArmModel model{envs::default_panda_model()};
  envs::DualArmKinematics kinematics(model);
  const envs::MemaWorld world(model, {}, 2);
  const MemaExpertBank bank;
  const Eigen::MatrixXd beta = Eigen::MatrixXd::Ones(kMemaExperts, 2);
  std::mt19937_64 rng(9);
  double largest_relative_gap = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const RandomState s = random_state(model, rng);
    kinematics.evaluate(s.q, s.qd);
    const MemaScene scene = scene_of(world);
    std::array<experts::ConfigRmp, 2> agents{bank.agent_rmp(beta.col(0), 0, kinematics, s.q, s.qd, scene),
                                             bank.agent_rmp(beta.col(1), 1, kinematics, s.q, s.qd, scene)};
    const experts::ConfigVector argmin = combine_agents(agents.data(), 2, AgentCombination::kArgmin);
    const experts::ConfigVector paper = combine_agents(agents.data(), 2, AgentCombination::kPaperSum);
    // The argmin is stationary for the summed energy: (sum M) a = sum f.
    const experts::ConfigMatrix M = agents[0].M + agents[1].M;
    const experts::ConfigVector f = agents[0].f + agents[1].f;
    ASSERT_LT((M * argmin - f).norm(), 1e-8 * (1.0 + f.norm())) << "trial " << trial;
    EXPECT_LE(summed_energy(agents, argmin), summed_energy(agents, paper) * (1.0 + 1e-12));
    largest_relative_gap = std::max(largest_relative_gap, (argmin - paper).norm() / argmin.norm());

    // Disjoint joints: each agent restricted to its own arm (the lift, and the other arm that
    // the arm-to-arm expert also moves, left out): the two combinations agree.
    for (int arm = 0; arm < 2; ++arm) {
      experts::ConfigRmp& agent = agents[arm];
      for (int j = 0; j < envs::kDualArmDof; ++j) {
        const bool own = j >= envs::arm_offset(arm) && j < envs::arm_offset(arm) + envs::kPandaDof;
        if (own) continue;
        agent.M.row(j).setZero();
        agent.M.col(j).setZero();
        agent.f[j] = 0.0;
      }
    }
    const experts::ConfigVector argmin_disjoint = combine_agents(agents.data(), 2, AgentCombination::kArgmin);
    const experts::ConfigVector paper_disjoint = combine_agents(agents.data(), 2, AgentCombination::kPaperSum);
    EXPECT_LT((argmin_disjoint - paper_disjoint).norm(), 1e-9 * (1.0 + argmin_disjoint.norm())) << "trial " << trial;
  }
  // On this robot the paper's sum departs from the argmin by this much (relative, worst of 20).
  RecordProperty("largest_relative_gap", std::to_string(largest_relative_gap));
  std::cout << "paper sum vs argmin: largest relative difference " << largest_relative_gap << '\n';
  EXPECT_GT(largest_relative_gap, 1e-2);
}

TEST(Mema, CostMatrixHasOneColumnPerAgentAndEveryBlenderPlansOnIt) {
  const envs::MemaWorld world(envs::DualArmModel{envs::default_panda_model()}, {}, 3);
  const MemaExpertBank bank;
  const MemaRolloutEvaluator evaluator(bank, {});
  const MemaPlanningProblem problem(evaluator, world);
  const Eigen::MatrixXd current = Eigen::MatrixXd::Ones(kMemaExperts, 2);
  const Eigen::MatrixXd C = problem.cost_matrix(current, solvers::SolveClock(solvers::kInf));
  ASSERT_EQ(C.rows(), kMemaExperts);
  ASSERT_EQ(C.cols(), 2);
  EXPECT_TRUE(C.allFinite());
  EXPECT_GE(C.minCoeff(), 0.0);
  // Tracking alone moves each hand towards its reference faster than the damper alone.
  EXPECT_LT(C(static_cast<int>(MemaExpert::kTracking), 0), C(static_cast<int>(MemaExpert::kDamper), 0));
  EXPECT_LT(C(static_cast<int>(MemaExpert::kTracking), 1), C(static_cast<int>(MemaExpert::kDamper), 1));
  for (const char* method : {"hipbot", "hipbi"}) {
    SCOPED_TRACE(method);
    const nlohmann::json options = std::string(method) == "hipbi"
                                       ? nlohmann::json{{"population", 8}, {"elites", 6}, {"iterations", 1}}
                                       : nlohmann::json::object();
    auto blender = BlenderRegistry::instance().get(method).make(options, {});
    const PlanResult plan = blender->plan(problem, current);
    const Eigen::MatrixXd& beta = plan.beta;
    EXPECT_EQ(plan.outcome, PlanOutcome::kOk) << plan.message;
    ASSERT_EQ(beta.rows(), kMemaExperts);
    ASSERT_EQ(beta.cols(), 2);
    EXPECT_TRUE(beta.allFinite());
    EXPECT_TRUE((beta.array() >= 0.0).all());
    EXPECT_GT(beta.col(0).sum(), 0.0);
    EXPECT_GT(beta.col(1).sum(), 0.0);
  }
}

TEST(Mema, ThreadedRolloutsGiveTheSameCostMatrix) {
  const envs::MemaWorld world(envs::DualArmModel{envs::default_panda_model()}, {}, 4);
  const MemaExpertBank bank;
  MemaCostParams threaded_params;
  threaded_params.threads = 2;
  const MemaRolloutEvaluator serial(bank, {}), threaded(bank, threaded_params);
  // Unequal temperatures: entry (i, j) keeps the other agent's blend, so the two columns differ
  // from the all-ones case and from each other.
  Eigen::MatrixXd current = Eigen::MatrixXd::Ones(kMemaExperts, 2);
  current(0, 0) = 5.0;
  current(1, 1) = 0.2;
  const Eigen::MatrixXd C = serial.cost_matrix(world, current);
  ASSERT_EQ(C.rows(), kMemaExperts);
  ASSERT_EQ(C.cols(), 2);
  EXPECT_NE(C, serial.cost_matrix(world, Eigen::MatrixXd::Ones(kMemaExperts, 2)));
  for (int repeat = 0; repeat < 3; ++repeat) ASSERT_EQ(threaded.cost_matrix(world, current), C);
  const solvers::SolveClock expired(0.0);
  EXPECT_EQ(threaded.cost_matrix(world, current, &expired).size(), 0);
}

TEST(Mema, AnEpisodeReportsBothAgentsTrackingErrors) {
  envs::MemaWorldConfig config;
  config.max_steps = 60;
  const envs::MemaWorld world(envs::DualArmModel{envs::default_panda_model()}, config, 1);
  const MemaExpertBank bank;
  const MemaRolloutEvaluator evaluator(bank, {});
  auto blender = BlenderRegistry::instance().get("hipbot").make(nlohmann::json::object(), {});
  EpisodeOptions options;
  options.replan_every = 5;
  options.record_trajectory = true;
  const MemaEpisodeResult result = run_mema_episode(world, bank, evaluator, *blender, options);
  EXPECT_EQ(result.metrics.plans, 12);
  EXPECT_EQ(result.metrics.steps, 60);
  ASSERT_EQ(result.metrics.tracking_error.size(), 2u);
  EXPECT_EQ(result.trajectory.size(), 61u);
  // The hands start far from the references and close in.
  for (int arm = 0; arm < 2; ++arm) {
    EXPECT_LT(result.trajectory.back().tracking_error[arm], result.trajectory.front().tracking_error[arm]);
  }
  EXPECT_NEAR(result.metrics.d2g, 0.5 * (result.metrics.tracking_error[0] + result.metrics.tracking_error[1]), 1e-15);
}

}  // namespace
}  // namespace hipbot::envs
