#include "blending/agent_blend.h"

namespace hipbot::blending {

std::string_view to_string(AgentCombination combination) {
  return combination == AgentCombination::kArgmin ? "argmin" : "paper_sum";
}

experts::ConfigVector combine_agents(const std::vector<experts::ConfigRmp>& agents,
                                     AgentCombination combination, double relative_cutoff) {
  const int dof = agents.empty() ? 0 : static_cast<int>(agents.front().f.size());
  if (combination == AgentCombination::kPaperSum) {
    experts::ConfigVector a = experts::ConfigVector::Zero(dof);
    for (const experts::ConfigRmp& agent : agents) a += experts::resolve(agent, relative_cutoff);
    return a;
  }
  experts::ConfigRmp total(dof);
  for (const experts::ConfigRmp& agent : agents) {
    total.f += agent.f;
    total.M += agent.M;
  }
  return experts::resolve(total, relative_cutoff);
}

}  // namespace hipbot::blending
