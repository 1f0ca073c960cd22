#include "validate/study_anova.hpp"

#include <cmath>
#include <cstdio>

#include "paper/conditions.hpp"

namespace malt::validate {

AnovaData study_anova_data(const std::vector<GroupResponse>& groups) {
  AnovaData d;
  d.factor_names = {"shape", "cohesion", "type", "friction"};
  d.levels.resize(4);
  for (const GroupResponse& g : groups) {
    char mu[32];
    std::snprintf(mu, sizeof mu, "%g", g.group.interface_friction);
    d.levels[kShapeFactor].push_back(paper::shape_name(g.group.shape));
    d.levels[kCohesionFactor].push_back(g.group.cohesive ? "cohesive" : "dry");
    d.levels[kTypeFactor].push_back(g.group.type);
    d.levels[kFrictionFactor].push_back(mu);
    d.response.push_back(g.abs_k_minus_1);
  }
  return d;
}

std::vector<AnovaTerm> paper_anova_terms() {
  return {AnovaTerm{{kShapeFactor}}, AnovaTerm{{kCohesionFactor}}, AnovaTerm{{kTypeFactor}},
          AnovaTerm{{kFrictionFactor}}, AnovaTerm{{kTypeFactor, kFrictionFactor}}};
}

std::vector<GroupResponse> paper_table5_responses() {
  std::vector<GroupResponse> out;
  for (const paper::PaperCell& c : paper::paper_cells()) out.push_back({c.group, std::fabs(c.k_modified - 1.0)});
  return out;
}

std::vector<GroupResponse> paper_table4_responses() {
  std::vector<GroupResponse> out;
  for (const paper::PaperCell& c : paper::paper_cells()) out.push_back({c.group, std::fabs(c.k_unmodified - 1.0)});
  return out;
}

}  // namespace malt::validate
