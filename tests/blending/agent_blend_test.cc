// The two ways of combining agents: equal for disjoint agents, different with a shared joint.
#include <gtest/gtest.h>

#include <random>

#include "blending/agent_blend.h"

namespace hipbot::blending {
namespace {

experts::ConfigRmp random_agent(int dof, const std::vector<int>& joints, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  experts::ConfigRmp agent(dof);
  Eigen::MatrixXd A(joints.size(), joints.size());
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    for (Eigen::Index c = 0; c < A.cols(); ++c) A(r, c) = normal(rng);
  }
  const Eigen::MatrixXd M = A * A.transpose() + Eigen::MatrixXd::Identity(A.rows(), A.rows());
  for (size_t r = 0; r < joints.size(); ++r) {
    agent.f[joints[r]] = normal(rng);
    for (size_t c = 0; c < joints.size(); ++c) agent.M(joints[r], joints[c]) = M(r, c);
  }
  return agent;
}

TEST(AgentBlend, DisjointAgentsAgreeSharedJointsDiffer) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 10; ++trial) {
    // Two arms of two joints each, no shared joint.
    const std::vector<experts::ConfigRmp> disjoint{random_agent(4, {0, 1}, rng),
                                                   random_agent(4, {2, 3}, rng)};
    const experts::ConfigVector argmin = combine_agents(disjoint, AgentCombination::kArgmin);
    const experts::ConfigVector paper = combine_agents(disjoint, AgentCombination::kPaperSum);
    EXPECT_LT((argmin - paper).norm(), 1e-10 * argmin.norm());
    // A torso joint (0) shared by both arms: the paper's sum applies the torso twice.
    const std::vector<experts::ConfigRmp> shared{random_agent(5, {0, 1, 2}, rng),
                                                 random_agent(5, {0, 3, 4}, rng)};
    const experts::ConfigVector a = combine_agents(shared, AgentCombination::kArgmin);
    const experts::ConfigVector b = combine_agents(shared, AgentCombination::kPaperSum);
    EXPECT_GT((a - b).norm(), 1e-3 * a.norm());
    // The argmin is the stationary point of sum_j 1/2 a^T M_j a - f_j^T a.
    experts::ConfigRmp total(5);
    for (const auto& agent : shared) {
      total.f += agent.f;
      total.M += agent.M;
    }
    EXPECT_LT((total.M * a - total.f).norm(), 1e-9 * total.f.norm());
  }
}

}  // namespace
}  // namespace hipbot::blending
