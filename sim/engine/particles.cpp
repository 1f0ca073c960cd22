#include "engine/particles.hpp"

#include <cmath>

namespace malt::sim {

void Particles::add(const Vec3& position, double radius, double density) {
  const double mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  x.push_back(position);
  v.push_back(Vec3::Zero());
  w.push_back(Vec3::Zero());
  f.push_back(Vec3::Zero());
  t.push_back(Vec3::Zero());
  r.push_back(radius);
  m.push_back(mass);
  inv_m.push_back(1.0 / mass);
  inv_i.push_back(1.0 / (0.4 * mass * radius * radius));
  id.push_back(static_cast<std::uint32_t>(id.size()));
}

namespace {
template <typename T>
void apply(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  apply(x, order);
  apply(v, order);
  apply(w, order);
  apply(f, order);
  apply(t, order);
  apply(r, order);
  apply(m, order);
  apply(inv_m, order);
  apply(inv_i, order);
  apply(id, order);
}

}  // namespace malt::sim
