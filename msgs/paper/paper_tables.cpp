#include "paper/paper_tables.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "paper/conditions.hpp"

namespace malt::paper {
namespace {
// μ_og values are read from files as doubles; two that agree to 1e-9 are the same level.
int friction_rank(double mu) { return static_cast<int>(std::lround(mu * 1e6)); }
}  // namespace

bool operator<(const GroupKey& a, const GroupKey& b) {
  return std::make_tuple(static_cast<int>(a.shape), friction_rank(a.interface_friction), a.cohesive, a.type) <
         std::make_tuple(static_cast<int>(b.shape), friction_rank(b.interface_friction), b.cohesive, b.type);
}
bool operator==(const GroupKey& a, const GroupKey& b) { return !(a < b) && !(b < a); }

std::string group_label(const GroupKey& g) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "%s mu%g %s %s", shape_name(g.shape), g.interface_friction,
                g.cohesive ? "cohesive" : "dry", g.type.c_str());
  return buf;
}

const std::vector<TableRow>& paper_table_rows() {
  static const std::vector<TableRow> rows = {{Shape::cone, 0.0},           {Shape::cone, 0.1},
                                             {Shape::cone, 0.3},           {Shape::square_pyramid, 0.3},
                                             {Shape::triangular_prism, 0.3}, {Shape::cone, 0.5},
                                             {Shape::cone, 0.7}};
  return rows;
}

const std::vector<PaperCell>& paper_cells() {
  // {group}, Table 4 k, R², Table 5 k, R²; copied cell by cell from the
  // paper's Tables 4 and 5 (two decimals, as printed).
  static const std::vector<PaperCell> cells = {
      // cone mu_og 0.0, C/mu_gg 0 kPa
      {{Shape::cone, 0.0, false, "A"}, 1.91, 0.99, 0.66, 0.99},
      {{Shape::cone, 0.0, false, "B"}, 2.90, 0.99, 0.78, 0.99},
      {{Shape::cone, 0.0, false, "C"}, 3.35, 0.98, 1.67, 0.98},
      {{Shape::cone, 0.0, false, "D"}, 2.77, 0.94, 1.38, 0.94},
      // cone mu_og 0.0, C/mu_gg 1 kPa
      {{Shape::cone, 0.0, true, "A"}, 0.88, 0.99, 0.98, 0.99},
      {{Shape::cone, 0.0, true, "B"}, 1.41, 0.99, 0.78, 0.99},
      {{Shape::cone, 0.0, true, "C"}, 2.93, 0.98, 1.46, 0.99},
      {{Shape::cone, 0.0, true, "D"}, 2.56, 0.98, 1.28, 0.98},
      // cone mu_og 0.1, C/mu_gg 0 kPa
      {{Shape::cone, 0.1, false, "A"}, 1.54, 0.99, 0.80, 0.99},
      {{Shape::cone, 0.1, false, "B"}, 2.18, 1.00, 0.81, 1.00},
      {{Shape::cone, 0.1, false, "C"}, 2.17, 0.99, 1.37, 0.99},
      {{Shape::cone, 0.1, false, "D"}, 1.61, 0.97, 1.00, 0.97},
      // cone mu_og 0.1, C/mu_gg 1 kPa
      {{Shape::cone, 0.1, true, "A"}, 0.71, 0.99, 1.23, 0.99},
      {{Shape::cone, 0.1, true, "B"}, 1.08, 1.00, 0.84, 1.00},
      {{Shape::cone, 0.1, true, "C"}, 1.96, 0.99, 1.24, 0.99},
      {{Shape::cone, 0.1, true, "D"}, 1.66, 0.98, 1.03, 0.99},
      // cone mu_og 0.3, C/mu_gg 0 kPa
      {{Shape::cone, 0.3, false, "A"}, 1.37, 0.99, 0.93, 0.99},
      {{Shape::cone, 0.3, false, "B"}, 1.58, 1.00, 0.85, 1.00},
      {{Shape::cone, 0.3, false, "C"}, 1.21, 0.99, 1.01, 0.99},
      {{Shape::cone, 0.3, false, "D"}, 0.79, 0.97, 0.64, 0.97},
      // cone mu_og 0.3, C/mu_gg 1 kPa
      {{Shape::cone, 0.3, true, "A"}, 0.62, 0.99, 1.40, 0.99},
      {{Shape::cone, 0.3, true, "B"}, 0.82, 1.00, 0.91, 1.00},
      {{Shape::cone, 0.3, true, "C"}, 1.19, 0.99, 0.99, 0.99},
      {{Shape::cone, 0.3, true, "D"}, 0.95, 0.99, 0.77, 0.99},
      // square_pyramid mu_og 0.3, C/mu_gg 0 kPa
      {{Shape::square_pyramid, 0.3, false, "A"}, 1.32, 0.99, 0.89, 0.99},
      {{Shape::square_pyramid, 0.3, false, "B"}, 1.48, 0.99, 0.79, 0.99},
      {{Shape::square_pyramid, 0.3, false, "C"}, 1.14, 0.98, 0.95, 0.98},
      {{Shape::square_pyramid, 0.3, false, "D"}, 0.74, 0.98, 0.60, 0.98},
      // square_pyramid mu_og 0.3, C/mu_gg 1 kPa
      {{Shape::square_pyramid, 0.3, true, "A"}, 0.60, 0.99, 1.42, 0.99},
      {{Shape::square_pyramid, 0.3, true, "B"}, 0.83, 0.99, 0.93, 0.99},
      {{Shape::square_pyramid, 0.3, true, "C"}, 1.20, 0.99, 1.00, 0.99},
      {{Shape::square_pyramid, 0.3, true, "D"}, 0.99, 0.99, 0.80, 0.99},
      // triangular_prism mu_og 0.3, C/mu_gg 0 kPa
      {{Shape::triangular_prism, 0.3, false, "A"}, 1.32, 0.99, 0.89, 0.99},
      {{Shape::triangular_prism, 0.3, false, "B"}, 1.47, 0.99, 0.79, 0.99},
      {{Shape::triangular_prism, 0.3, false, "C"}, 1.16, 0.98, 0.96, 0.98},
      {{Shape::triangular_prism, 0.3, false, "D"}, 0.72, 0.92, 0.58, 0.92},
      // triangular_prism mu_og 0.3, C/mu_gg 1 kPa
      {{Shape::triangular_prism, 0.3, true, "A"}, 0.59, 0.99, 1.25, 0.99},
      {{Shape::triangular_prism, 0.3, true, "B"}, 0.77, 0.99, 0.82, 0.99},
      {{Shape::triangular_prism, 0.3, true, "C"}, 1.10, 0.98, 0.92, 0.99},
      {{Shape::triangular_prism, 0.3, true, "D"}, 0.87, 0.98, 0.70, 0.98},
      // cone mu_og 0.5, C/mu_gg 0 kPa
      {{Shape::cone, 0.5, false, "A"}, 1.37, 0.99, 0.92, 0.99},
      {{Shape::cone, 0.5, false, "B"}, 1.54, 0.99, 0.82, 0.99},
      {{Shape::cone, 0.5, false, "C"}, 0.99, 0.99, 0.95, 0.99},
      {{Shape::cone, 0.5, false, "D"}, 0.58, 0.95, 0.54, 0.95},
      // cone mu_og 0.5, C/mu_gg 1 kPa
      {{Shape::cone, 0.5, true, "A"}, 0.62, 0.99, 1.39, 0.99},
      {{Shape::cone, 0.5, true, "B"}, 0.80, 1.00, 0.89, 1.00},
      {{Shape::cone, 0.5, true, "C"}, 0.97, 0.99, 0.92, 0.99},
      {{Shape::cone, 0.5, true, "D"}, 0.72, 0.99, 0.67, 0.99},
      // cone mu_og 0.7, C/mu_gg 0 kPa
      {{Shape::cone, 0.7, false, "A"}, 1.37, 0.99, 0.92, 0.99},
      {{Shape::cone, 0.7, false, "B"}, 1.53, 1.00, 0.82, 1.00},
      {{Shape::cone, 0.7, false, "C"}, 1.00, 0.99, 1.00, 0.99},
      {{Shape::cone, 0.7, false, "D"}, 0.56, 0.95, 0.56, 0.95},
      // cone mu_og 0.7, C/mu_gg 1 kPa
      {{Shape::cone, 0.7, true, "A"}, 0.62, 0.99, 1.39, 0.99},
      {{Shape::cone, 0.7, true, "B"}, 0.79, 1.00, 0.88, 1.00},
      {{Shape::cone, 0.7, true, "C"}, 0.94, 0.99, 0.94, 0.99},
      {{Shape::cone, 0.7, true, "D"}, 0.67, 0.99, 0.67, 0.99},
  };
  return cells;
}

const PaperCell* find_paper_cell(const GroupKey& g) {
  for (const PaperCell& c : paper_cells())
    if (c.group == g) return &c;
  return nullptr;
}

const std::vector<AnovaRow>& paper_table6() {
  constexpr double na = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<AnovaRow> rows = {
      {"Intruder Shape", 0.004558, 2, 0.195505, 0.823365, 0.0117},
      {"Cohesion", 0.001716, 1, 0.147203, 0.703683, 0.0044},
      {"Granular Type", 0.190434, 3, 5.445086, 0.003737, 0.3311},
      {"Interface Friction", 0.125140, 4, 2.683600, 0.048437, 0.2454},
      {"Granular Type : Interface Friction", 0.605229, 12, 4.326332, 0.000404, 0.6114},
      {"Residual", 0.384709, 33, na, na, na},
  };
  return rows;
}

}  // namespace malt::paper
