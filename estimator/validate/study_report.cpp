#include "validate/study_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "paper/conditions.hpp"

namespace malt::validate {
namespace {

std::string num(const char* f, double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string stat_text(const Stat& s) {
  if (s.n == 0) return "no groups";
  return num("%.3f", s.mean) + " ± " + num("%.3f", s.std) + " (" + std::to_string(s.n) + ")";
}

std::string csv_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const StudyGroup* find_group(const Study& study, const paper::GroupKey& key) {
  for (const StudyGroup& g : study.groups)
    if (g.group == key) return &g;
  return nullptr;
}

std::string row_label(const paper::TableRow& r) {
  return std::string(r.shape == Shape::cone ? "Cone" : r.shape == Shape::square_pyramid ? "SP" : "TP") + " (μ_og = " +
         num("%.1f", r.interface_friction) + ")";
}

std::string our_cell(const Study& study, const StudyGroup* g, std::size_t vi) {
  if (g == nullptr) return "not run";
  const Fit& f = g->pooled[vi];
  if (!f.ok) return "no complete run";
  // † : some of the group's runs came from an engine's substitutes for Eq. 2/3.
  bool substituted = false;
  for (std::size_t i : g->runs) substituted = substituted || !study.runs[i].result[vi].substitutes.empty();
  return num("%.2f", f.k) + " (" + num("%.2f", f.r_squared) + ")" + (substituted ? " †" : "");
}

/// The runs whose engine ran substitutes for Eq. 2/3, one line each, or "".
std::string substitutes_note(const Study& study) {
  std::string note;
  for (const StudyRun& r : study.runs)
    if (!r.result[0].substitutes.empty())
      note += "- " + r.result[0].run_id + ": " + r.result[0].substitutes + "\n";
  if (note.empty()) return "";
  return "**† Runs from an engine that ran substitutes, not the paper's Eq. 2/3** (docs/simulator.md, \"What "
         "LIGGGHTS does instead of Eq. 2 and Eq. 3\"); every cell marked † pools at least one of them:\n\n" +
         note + "\n";
}

void paper_layout_table(std::ostringstream& md, const Study& study, Variant v) {
  const std::size_t vi = variant_index(v);
  md << "Cells: ours `k (R²)` / paper `k (R²)`; ours pools every Θ and seed of the group.\n\n";
  md << "| condition | C/μ_gg [kPa] | type A | type B | type C | type D |\n|---|---|---|---|---|---|\n";
  for (const paper::TableRow& row : paper::paper_table_rows()) {
    for (bool cohesive : {false, true}) {
      md << "| " << (cohesive ? "" : row_label(row)) << " | " << (cohesive ? 1 : 0) << " |";
      for (const char* type : {"A", "B", "C", "D"}) {
        const paper::GroupKey key{row.shape, row.interface_friction, cohesive, type};
        const paper::PaperCell* p = paper::find_paper_cell(key);
        const double pk = v == Variant::unmodified ? p->k_unmodified : p->k_modified;
        const double pr = v == Variant::unmodified ? p->r2_unmodified : p->r2_modified;
        md << " " << our_cell(study, find_group(study, key), vi) << " / " << num("%.2f", pk) << " (" << num("%.2f", pr)
           << ") |";
      }
      md << "\n";
    }
  }
  bool custom = false;
  for (const StudyGroup& g : study.groups) {
    if (g.paper != nullptr) continue;
    if (!custom) md << "\nGroups outside the paper's tables (custom conditions):\n\n| group | k (R²) |\n|---|---|\n";
    custom = true;
    md << "| " << paper::group_label(g.group) << " | " << our_cell(study, &g, vi) << " |\n";
  }
  md << "\n";
}

/// Table 6's row of one of the paper's terms, by our term name; nullptr for other terms.
const paper::AnovaRow* paper_row(const std::string& term) {
  static const char* const kNames[] = {"shape", "cohesion", "type", "friction", "type:friction"};
  for (std::size_t k = 0; k < 5; ++k)
    if (term == kNames[k]) return &paper::paper_table6()[k];
  return nullptr;
}

std::vector<GroupResponse> paper_responses(Variant v) {
  return v == Variant::unmodified ? paper_table4_responses() : paper_table5_responses();
}

void summary_table(std::ostringstream& md, const Study& study) {
  md << "|k − 1| per group, mean ± sample standard deviation (number of groups); the paper's columns are computed\n"
        "from its Tables 4 and 5 by the same code (it quotes 0.486 ± 0.521 and 0.208 ± 0.155 overall, and 0.165 ±\n"
        "0.151, 0.182 ± 0.157, 0.199 ± 0.125 for cone, SP, TP at μ_og = 0.3).\n\n";
  md << "| over | level | ours unmodified | paper unmodified (Table 4) | ours modified | paper modified (Table 5) |\n"
        "|---|---|---|---|---|---|\n";
  const auto ours_u = breakdown(group_responses(study, Variant::unmodified));
  const auto ours_m = breakdown(group_responses(study, Variant::modified));
  const auto paper_u = breakdown(paper_responses(Variant::unmodified));
  const auto paper_m = breakdown(paper_responses(Variant::modified));
  auto find = [](const std::vector<LevelStat>& v, const LevelStat& key) -> std::string {
    for (const LevelStat& s : v)
      if (s.factor == key.factor && s.level == key.level) return stat_text(s.stat);
    return "not run";
  };
  // Rows: every level the paper or our study has, the paper's first.
  std::vector<LevelStat> rows = paper_m;
  for (const auto* extra : {&ours_u, &ours_m})
    for (const LevelStat& s : *extra)
      if (find(rows, s) == "not run") rows.push_back(s);
  for (const LevelStat& r : rows)
    md << "| " << r.factor << " | " << r.level << " | " << find(ours_u, r) << " | " << find(paper_u, r) << " | "
       << find(ours_m, r) << " | " << find(paper_m, r) << " |\n";
  md << "\n";
}

void anova_table(std::ostringstream& md, const Study& study, const StudyReportOptions& options) {
  md << "Sums of squares: " << sums_of_squares_name(options.sums) << "; terms: "
     << (options.all_pairwise ? "every main effect and every estimable pairwise interaction"
                              : "the paper's (shape + cohesion + type + friction + type:friction)")
     << ". The paper's Table 6 is reproduced from its Table 5 with type II sums of squares (docs/validation.md).\n\n";
  for (Variant v : kVariants) {
    const AnovaResult r = study_anova(study, v, options);
    md << "### " << variant_name(v) << " model\n\n";
    if (!r.ok) {
      md << "Not estimable on this study: " << r.error << " (" << group_responses(study, v).size() << " groups).\n\n";
      continue;
    }
    const bool beside = v == Variant::modified;
    md << "| term | Sum Sq | df | F | p | η_p² |" << (beside ? " paper Sum Sq | df | F | p | η_p² |" : "") << "\n|---|---|---|---|---|---|"
       << (beside ? "---|---|---|---|---|" : "") << "\n";
    const auto& t6 = paper::paper_table6();
    for (std::size_t i = 0; i < r.terms.size(); ++i) {
      const AnovaTermResult& t = r.terms[i];
      md << "| " << t.name << (t.df > 0 ? "" : " (not estimable here)") << " | " << num("%.6f", t.sum_sq) << " | "
         << num("%.0f", t.df) << " | "
         << num("%.4f", t.f_value) << " | " << num("%.6f", t.p_value) << " | " << num("%.4f", t.eta_p2) << " |";
      if (beside) {
        const paper::AnovaRow* p = paper_row(t.name);
        if (p != nullptr)
          md << " " << num("%.6f", p->sum_sq) << " | " << num("%.0f", p->df) << " | " << num("%.6f", p->f_value)
             << " | " << num("%.6f", p->p_value) << " | " << num("%.4f", p->eta_p2) << " |";
        else
          md << " | | | | |";
      }
      md << "\n";
    }
    md << "| Residual | " << num("%.6f", r.residual_sum_sq) << " | " << num("%.0f", r.residual_df) << " | | | |";
    if (beside) md << " " << num("%.6f", t6[5].sum_sq) << " | " << num("%.0f", t6[5].df) << " | | | |";
    md << "\n\nWhole model: R² = " << num("%.3f", r.r_squared) << ", p = " << num("%.3g", r.model_p) << " over "
       << r.observations << " groups" << (beside ? " (paper: R² = 0.708, p = 0.000423 over 56)" : "") << ".\n\n";
  }
}

void seed_table(std::ostringstream& md, const Study& study) {
  bool any = false;
  for (const StudyGroup& g : study.groups) {
    for (Variant v : kVariants) {
      const auto& seeds = g.per_seed[variant_index(v)];
      if (seeds.size() < 2) continue;
      if (!any) md << "| group | model | seeds | k per seed | k mean ± std |\n|---|---|---|---|---|\n";
      any = true;
      std::vector<double> ks;
      std::string list;
      for (const auto& s : seeds) {
        if (!s.second.ok) continue;
        ks.push_back(s.second.k);
        list += (list.empty() ? "" : ", ") + (s.first.empty() ? std::string("(none)") : s.first) + ": " +
                num("%.3f", s.second.k);
      }
      const Stat st = stat_of(ks);
      md << "| " << paper::group_label(g.group) << " | " << variant_name(v) << " | " << seeds.size() << " | " << list
         << " | " << num("%.3f", st.mean) << " ± " << num("%.3f", st.std) << " |\n";
    }
  }
  if (!any) md << "No group has runs of two or more seeds (run ids ending in -seedN).\n";
  md << "\n";
}

}  // namespace

AnovaResult study_anova(const Study& study, Variant variant, const StudyReportOptions& options) {
  const AnovaData data = study_anova_data(group_responses(study, variant));
  return anova(data, options.all_pairwise ? all_estimable_pairwise_terms(data) : paper_anova_terms(), options.sums);
}

std::string study_markdown(const Study& study, const Diagnostics& diagnostics, const StudyReportOptions& options) {
  std::ostringstream md;
  md << "# Study: extended MALT against DEM, read like the paper's Tables 4-6\n\n";
  md << study.runs.size() << " runs (" << study.complete_runs() << " complete) in " << study.groups.size()
     << " condition groups. A group is (shape, μ_og, C/μ_gg, type); its k is one Eq. 10 fit through the origin\n"
        "over the samples of all its complete runs (every Θ and seed), as one cell of the paper's tables.\n\n";
  md << substitutes_note(study);
  md << "## Table 4: unmodified model (C' = C, general failure, no Eq. 15)\n\n";
  paper_layout_table(md, study, Variant::unmodified);
  md << "## Table 5: modified model (Table 7)\n\n";
  paper_layout_table(md, study, Variant::modified);
  md << "## |k − 1| over groups\n\n";
  summary_table(md, study);
  md << "## Table 6: ANOVA of |k − 1|\n\n";
  anova_table(md, study, options);
  md << "## Seed spread\n\n";
  seed_table(md, study);
  md << "## Input diagnostics\n\n";
  if (diagnostics.total() == 0) {
    md << "None: every message decoded and every sample was used.\n";
  } else {
    md << "| problem | count |\n|---|---|\n";
    for (const auto& kv : diagnostics.counts()) md << "| " << kv.first << " | " << kv.second << " |\n";
  }
  return md.str();
}

std::string study_groups_csv(const Study& study) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "group,shape,mu_og,cohesive,type,in_paper,variant,runs,runs_pooled,tip_angles_deg,samples,k,r_squared,"
         "abs_k_minus_1,paper_k,paper_r_squared,seeds,k_seed_mean,k_seed_std\n";
  for (const StudyGroup& g : study.groups) {
    for (Variant v : kVariants) {
      const std::size_t vi = variant_index(v);
      std::string thetas;
      for (double t : g.tip_angles_deg) thetas += (thetas.empty() ? "" : " ") + num("%g", t);
      std::vector<double> ks;
      for (const auto& s : g.per_seed[vi])
        if (s.second.ok) ks.push_back(s.second.k);
      const Stat st = stat_of(ks);
      const Fit& f = g.pooled[vi];
      csv << csv_text(paper::group_label(g.group)) << ',' << paper::shape_name(g.group.shape) << ','
          << g.group.interface_friction << ',' << (g.group.cohesive ? 1 : 0) << ',' << csv_text(g.group.type) << ','
          << (g.paper != nullptr ? 1 : 0) << ',' << variant_name(v) << ',' << g.runs.size() << ',' << g.runs_pooled[vi]
          << ',' << thetas << ',' << f.samples << ',';
      if (f.ok) csv << f.k << ',' << f.r_squared << ',' << std::fabs(f.k - 1.0);
      else csv << ",,";
      csv << ',';
      if (g.paper != nullptr)
        csv << (v == Variant::unmodified ? g.paper->k_unmodified : g.paper->k_modified) << ','
            << (v == Variant::unmodified ? g.paper->r2_unmodified : g.paper->r2_modified);
      else
        csv << ',';
      csv << ',' << g.per_seed[vi].size() << ',';
      if (st.n >= 2) csv << st.mean << ',' << st.std;
      else csv << ',';
      csv << '\n';
    }
  }
  return csv.str();
}

std::string study_runs_csv(const Study& study) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "run_id,group,seed,variant,theta_deg,k,r_squared,abs_k_minus_1,samples,status,message,substitutes\n";
  for (const StudyRun& r : study.runs)
    for (const RunResult& x : r.result)
      csv << csv_text(x.run_id) << ',' << csv_text(paper::group_label(r.group)) << ',' << r.seed << ','
          << variant_name(x.variant) << ',' << x.tip_half_angle_deg << ',' << x.fit.k << ',' << x.fit.r_squared << ','
          << std::fabs(x.fit.k - 1.0) << ',' << x.fit.samples << ',' << (x.ok ? "ok" : "rejected") << ','
          << csv_text(x.message) << ',' << csv_text(x.substitutes) << '\n';
  return csv.str();
}

std::string study_anova_csv(const Study& study, const StudyReportOptions& options) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "source,variant,sums_of_squares,term,sum_sq,df,f_value,p_value,eta_p2\n";
  for (Variant v : kVariants) {
    const AnovaResult r = study_anova(study, v, options);
    if (!r.ok) continue;
    for (const AnovaTermResult& t : r.terms)
      csv << "ours," << variant_name(v) << ',' << csv_text(sums_of_squares_name(r.sums)) << ',' << t.name << ','
          << t.sum_sq << ',' << t.df << ',' << t.f_value << ',' << t.p_value << ',' << t.eta_p2 << '\n';
    csv << "ours," << variant_name(v) << ',' << csv_text(sums_of_squares_name(r.sums)) << ",residual,"
        << r.residual_sum_sq << ',' << r.residual_df << ",,,\n";
  }
  for (const paper::AnovaRow& p : paper::paper_table6()) {
    csv << "paper,modified," << csv_text(sums_of_squares_name(kPaperSumsOfSquares)) << ',' << csv_text(p.factor) << ','
        << p.sum_sq << ',' << p.df << ',';
    if (std::isfinite(p.f_value)) csv << p.f_value << ',' << p.p_value << ',' << p.eta_p2;
    else csv << ",,";
    csv << '\n';
  }
  return csv.str();
}

std::string study_curves_csv(const Study& study) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "run_id,group,seed,theta_deg,z_m,F_DEM_N,F_model_unmodified_N,F_model_modified_N\n";
  for (const StudyRun& r : study.runs) {
    const ForcePairs u = force_pairs(*r.run, Variant::unmodified, nullptr);
    const ForcePairs m = force_pairs(*r.run, Variant::modified, nullptr);
    if (!u.ok || !m.ok) continue;
    for (std::size_t i = 0; i < u.dem.size() && i < m.dem.size(); ++i)
      csv << csv_text(r.run->header.run_id) << ',' << csv_text(paper::group_label(r.group)) << ',' << r.seed << ','
          << r.result[0].tip_half_angle_deg << ',' << u.depth[i] << ',' << u.dem[i] << ',' << u.model[i] << ','
          << m.model[i] << '\n';
  }
  return csv.str();
}

}  // namespace malt::validate
