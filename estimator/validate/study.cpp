#include "validate/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "paper/conditions.hpp"

namespace malt::validate {
namespace {

paper::GroupKey group_of(const RunResult& r) {
  paper::GroupKey g;
  g.shape = r.shape;
  g.interface_friction = r.interface_friction;
  g.cohesive = r.cohesive;
  g.type = r.bed_type;
  return g;
}

std::string friction_text(double mu) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", mu);
  return buf;
}

}  // namespace

std::string seed_of(const std::string& run_id) {
  const std::size_t at = run_id.rfind("-seed");
  if (at == std::string::npos) return "";
  const std::string tail = run_id.substr(at + 5);
  if (tail.empty() || !std::all_of(tail.begin(), tail.end(), [](char c) { return c >= '0' && c <= '9'; })) return "";
  return tail;
}

std::size_t Study::complete_runs() const {
  std::size_t n = 0;
  for (const StudyRun& r : runs) n += (r.result[0].ok || r.result[1].ok) ? 1 : 0;
  return n;
}

Study build_study(const std::vector<const Run*>& runs, Diagnostics& diagnostics) {
  Study study;
  std::map<paper::GroupKey, std::size_t> index;
  for (const Run* run : runs) {
    StudyRun sr;
    sr.run = run;
    sr.seed = seed_of(run->header.run_id);
    const std::vector<RunResult> results = validate_run(*run, diagnostics);
    for (const RunResult& r : results) sr.result[variant_index(r.variant)] = r;
    // A rejected header yields one result (unmodified); the other variant is rejected alike.
    if (results.size() == 1) {
      sr.result[1] = results.front();
      sr.result[1].variant = Variant::modified;
    }
    sr.group = group_of(results.front());
    index.emplace(sr.group, index.size());
    study.runs.push_back(sr);
  }
  study.groups.resize(index.size());
  for (const auto& kv : index) {
    StudyGroup& g = study.groups[kv.second];
    g.group = kv.first;
    g.paper = paper::find_paper_cell(kv.first);
  }
  for (std::size_t i = 0; i < study.runs.size(); ++i) study.groups[index.at(study.runs[i].group)].runs.push_back(i);
  for (StudyGroup& g : study.groups) {
    std::set<double> thetas;
    for (Variant v : kVariants) {
      const std::size_t vi = variant_index(v);
      ForcePairs all;
      std::map<std::string, ForcePairs> by_seed;
      for (std::size_t i : g.runs) {
        const StudyRun& sr = study.runs[i];
        if (!sr.result[vi].ok) continue;  // incomplete or rejected runs cover an unknown part of z
        const ForcePairs p = force_pairs(*sr.run, v, nullptr);
        all.dem.insert(all.dem.end(), p.dem.begin(), p.dem.end());
        all.model.insert(all.model.end(), p.model.begin(), p.model.end());
        ForcePairs& s = by_seed[sr.seed];
        s.dem.insert(s.dem.end(), p.dem.begin(), p.dem.end());
        s.model.insert(s.model.end(), p.model.begin(), p.model.end());
        ++g.runs_pooled[vi];
        thetas.insert(sr.result[vi].tip_half_angle_deg);
      }
      g.pooled[vi] = fit_through_origin(all.dem, all.model);
      if (by_seed.size() >= 2)
        for (const auto& s : by_seed) g.per_seed[vi][s.first] = fit_through_origin(s.second.dem, s.second.model);
    }
    g.tip_angles_deg.assign(thetas.begin(), thetas.end());
  }
  std::sort(study.groups.begin(), study.groups.end(),
            [](const StudyGroup& a, const StudyGroup& b) { return a.group < b.group; });
  return study;
}

Stat stat_of(const std::vector<double>& values) {
  Stat s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) {
    s.std = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / static_cast<double>(s.n - 1));
  return s;
}

std::vector<GroupResponse> group_responses(const Study& study, Variant variant) {
  std::vector<GroupResponse> out;
  const std::size_t vi = variant_index(variant);
  for (const StudyGroup& g : study.groups)
    if (g.pooled[vi].ok) out.push_back({g.group, std::fabs(g.pooled[vi].k - 1.0)});
  return out;
}

std::vector<LevelStat> breakdown(const std::vector<GroupResponse>& groups) {
  std::vector<LevelStat> out;
  auto add = [&](const std::string& factor, auto level_of, auto keep) {
    std::map<std::string, std::vector<double>> by_level;
    for (const GroupResponse& g : groups)
      if (keep(g)) by_level[level_of(g)].push_back(g.abs_k_minus_1);
    for (const auto& kv : by_level) out.push_back({factor, kv.first, stat_of(kv.second)});
  };
  auto all = [](const GroupResponse&) { return true; };
  add("all", [](const GroupResponse&) { return std::string("all groups"); }, all);
  add("type", [](const GroupResponse& g) { return g.group.type; }, all);
  add("shape", [](const GroupResponse& g) { return std::string(paper::shape_name(g.group.shape)); }, all);
  add("cohesion", [](const GroupResponse& g) { return std::string(g.group.cohesive ? "cohesive" : "dry"); }, all);
  add("mu_og", [](const GroupResponse& g) { return friction_text(g.group.interface_friction); }, all);
  add("shape at mu_og 0.3", [](const GroupResponse& g) { return std::string(paper::shape_name(g.group.shape)); },
      [](const GroupResponse& g) { return std::fabs(g.group.interface_friction - 0.3) < 1e-9; });
  return out;
}

}  // namespace malt::validate
