#pragma once
// The product of experts-agents (HiPBOT paper, Definition mema): agent j's configuration RMP is
// f_j = sum_i beta_ij f_ij, M_j = sum_i beta_ij M_ij (pulled back, see experts/rmp.h). The
// action that minimises sum_ij beta_ij E_ij over the whole configuration is
//   a* = (sum_j M_j)^+ (sum_j f_j)                       (kArgmin, the default)
// The paper's eq. agent_optimal_a writes sum_j M_j^+ f_j (kPaperSum); the two agree exactly when
// the agents act on disjoint joints, and differ when they share one (a torso joint, say).

#include <string_view>
#include <vector>

#include "blending/parameters.h"
#include "experts/rmp.h"

namespace hipbot::blending {

enum class AgentCombination { kArgmin, kPaperSum };
extern const NameTable<AgentCombination> kAgentCombinationNames;
inline std::string_view to_string(AgentCombination combination) { return name_of(kAgentCombinationNames, combination); }

experts::ConfigVector combine_agents(const experts::ConfigRmp* agents, int count,
                                     AgentCombination combination, double relative_cutoff = 1e-9);
inline experts::ConfigVector combine_agents(const std::vector<experts::ConfigRmp>& agents,
                                            AgentCombination combination, double relative_cutoff = 1e-9) {
  return combine_agents(agents.data(), static_cast<int>(agents.size()), combination, relative_cutoff);
}

}  // namespace hipbot::blending
