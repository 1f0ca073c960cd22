#include "liggghts/deck_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "atomic_file.hpp"
#include "input_file.hpp"
#include "number_text.hpp"
#include "geometry/intruder_mesh.hpp"

namespace malt::sim {

namespace {

// 10 significant digits: the deck is read back by people and by the tests;
// every scene value has far fewer.
std::string num(double x) { return number_text(x, 10); }

// LIGGGHTS wants its random seeds to be primes above 10000. The bed is a
// different random realisation from our engine's whatever the seed, so the
// scene seed only picks one of a few primes (different seeds: different beds).
long prime_seed(unsigned seed, int which) {
  static const long primes[] = {15485863, 32452843, 49979687, 67867967, 86028121, 104395301,
                                122949823, 141650939, 160481183, 179424673, 198491317, 217645177};
  constexpr int n = static_cast<int>(sizeof primes / sizeof primes[0]);
  return primes[(static_cast<int>(seed % 4U) * 3 + which) % n];
}

// Derived sizes of the scene, computed once for the deck and the plan.
struct Sizes {
  std::vector<double> radius, weight;  ///< per size class; weight: number fraction
  double r_max{0}, r_mean{0};
  double grain_volume{0};     ///< expected total [m³]
  double nominal_height{0};   ///< bed at ψ = 0.6, as bed_analysis.cpp [m]
  double rain_top{0};         ///< top of the insertion region [m]
  double box_top{0};
  double cx{0}, cy{0};        ///< intruder axis
};

Sizes sizes_of(const Scene& s) {
  Sizes z;
  double wsum = 0;
  for (double w : s.bed.number_ratio) wsum += w;
  double v_mean = 0;
  for (std::size_t k = 0; k < s.bed.diameters.size(); ++k) {
    const double r = 0.5 * s.bed.diameters[k] * s.bed.diameter_scale;
    const double w = s.bed.number_ratio[k] / wsum;
    z.radius.push_back(r);
    z.weight.push_back(w);
    z.r_max = std::max(z.r_max, r);
    z.r_mean += w * r;
    v_mean += w * 4.0 / 3.0 * M_PI * r * r * r;
  }
  const double area = s.bed.size_x * s.bed.size_y;
  z.grain_volume = v_mean * static_cast<double>(s.bed.particles);
  z.nominal_height = z.grain_volume / (0.6 * area);
  // Random sequential insertion fills a region to ψ ≈ 0.3 at best; a cloud
  // at ψ = 0.25 is inserted without failures and falls as a loose rain.
  z.rain_top = z.r_max + std::max(z.grain_volume / (0.25 * area), 6.0 * z.r_max);
  // The box holds the cloud and the intruder lifted above a bed that may end
  // up looser than ψ = 0.6 (LIGGGHTS loses grains that leave a fixed boundary,
  // and a mesh element outside the box is an error).
  const IntruderGeometry& g = s.penetration.intruder;
  z.box_top = std::max(z.rain_top, 1.3 * z.nominal_height + s.penetration.start_gap + g.height()) + 4.0 * z.r_max;
  z.cx = 0.5 * s.bed.size_x;
  z.cy = 0.5 * s.bed.size_y;
  return z;
}

LiggghtsDeckPlan plan_of(const Scene& s, const Sizes& z) {
  LiggghtsDeckPlan p;
  const WorldSettings& w = s.world;
  const double dt = w.timestep;
  // Settled-ness is checked every 0.01 s of simulated time (our engine: every
  // 200 steps); each check is one LIGGGHTS `run`, which costs a re-setup.
  p.settle_chunk_steps = std::max(1L, std::lround(0.01 / dt));
  const double chunk_t = static_cast<double>(p.settle_chunk_steps) * dt;
  // At least 1.5 free-fall times of the column's top, as penetration_run.cpp.
  const double fall = w.gravity > 0 ? 1.5 * std::sqrt(2.0 * z.rain_top / w.gravity) : 0.0;
  p.settle_min_chunks = static_cast<long>(std::ceil(fall / chunk_t));
  p.settle_max_chunks =
      std::max(p.settle_min_chunks, static_cast<long>(std::ceil(s.preparation.settle_time_max / chunk_t)));
  p.relax_steps = std::lround(s.preparation.relax_time / dt);
  const PenetrationSpec& pen = s.penetration;
  p.penetration_steps = static_cast<long>(std::ceil((pen.start_gap + pen.target_depth) / (pen.velocity * dt)));
  p.sample_every = std::max(1L, std::lround(pen.sample_dz / (pen.velocity * dt)));
  // About kRestartsPerPenetration restart files over the penetration, each
  // on a sample boundary, so that a resumed run's first window starts on it.
  const long samples = std::max(1L, p.penetration_steps / p.sample_every);
  p.restart_every = p.sample_every * std::max(1L, samples / kRestartsPerPenetration);
  p.box_top = z.box_top;
  return p;
}

// A 2 × 2 per-type-pair table: type 1 grains (and the floor), type 2 the intruder.
std::string pair_table(double grain_grain, double grain_intruder) {
  return "2 " + num(grain_grain) + " " + num(grain_intruder) + " " + num(grain_intruder) + " " + num(grain_intruder);
}

// What the scene's contact law becomes in LIGGGHTS's terms, computed once
// for the sections that name it.
struct DeckLaw {
  bool damping{false}, tangential{false}, rolling{false}, twisting{false};
  bool cohesion_effect{false};  ///< the scene names cohesion (said in the header)
  bool cohesion{false};         ///< ... with C > 0: the deck has sjkr
  double restitution{1};
  double roll_mu{0}, rain_roll_mu{0};  ///< epsd2's mu_r: bed type, rain
  bool grain_rolling_radius{false};    ///< r* = 2 r_i r_j/(r_i+r_j) between grains (mu_r doubled)
  double friction{0}, rain_friction{0}, intruder_friction{0};
  double k_cohesion{0}, f_c{0}, delta_c{0};  ///< sjkr k [J/m³]; Eq. 3's F_c [N]; its Hertz overlap [m]
  std::string models;       ///< the walls' model keywords
  std::string pair_models;  ///< the grains' (with cohesion and rolling)
};

DeckLaw law_of(const Scene& s, const Sizes& z) {
  const WorldSettings& w = s.world;
  const Material& mat = w.material;
  const GrainInteraction& gi = w.grains;
  DeckLaw l;
  l.damping = (w.effects & kDamping) != 0;
  l.tangential = (w.effects & kTangential) != 0;
  l.rolling = (w.effects & kRolling) != 0;
  l.twisting = (w.effects & kTwisting) != 0;
  l.cohesion_effect = (w.effects & kCohesion) != 0;
  l.cohesion = l.cohesion_effect && gi.cohesion > 0;
  l.restitution = l.damping ? mat.restitution : 1.0;
  // Eq. 2 caps M_r at 0.525 |F_n| χ r*; epsd2 caps it at μ_r |F_n| R*, R*
  // the reduced radius: r* = 2 R* ("grain", contact_law.hpp) doubles μ_r.
  const double r_factor = gi.rolling_radius == RollingRadius::grain ? 2.0 : 1.0;
  l.grain_rolling_radius = gi.rolling_radius == RollingRadius::grain;
  l.roll_mu = 0.525 * r_factor * gi.rolling_shape;
  l.rain_roll_mu = 0.525 * r_factor * s.preparation.rain_rolling_shape;
  l.friction = l.tangential ? gi.friction : 0.0;
  l.rain_friction = l.tangential ? s.preparation.rain_friction : 0.0;
  l.intruder_friction = l.tangential ? gi.intruder_friction : 0.0;
  // SJKR: F = k A, A the area of the spheres' intersection circle. Eq. 3 is a
  // constant (C/μ)(r_i+r_j)² in contact. k is set so that the two agree for
  // two mean-size grains held together by the cohesive force alone: the Hertz
  // overlap δ_c where (4/3) E* √R* δ_c^{3/2} = F_c, A(δ_c) = π (r δ_c - δ_c²/4).
  if (l.cohesion) {
    const double r = z.r_mean, r_star = 0.5 * r;
    const double e_star = LawConstants::of(mat).e_star;
    l.f_c = gi.cohesion / gi.friction * 4.0 * r * r;
    l.delta_c = std::pow(l.f_c / (4.0 / 3.0 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
    l.k_cohesion = l.f_c / (M_PI * (r * l.delta_c - 0.25 * l.delta_c * l.delta_c));
  }
  l.models = std::string("model hertz tangential ") + (l.tangential ? "history" : "no_history");
  // LIGGGHTS parses the model keywords in a fixed order: cohesion before rolling_friction.
  l.pair_models = l.models + (l.cohesion ? " cohesion sjkr" : "") + (l.rolling ? " rolling_friction epsd2" : "");
  return l;
}

// The deck's sections, in the order LIGGGHTS runs them.

// What the deck is, how to run it, and where it is not our engine.
void write_header(std::ostream& o, const Scene& s, const DeckLaw& l) {
  o << "# LIGGGHTS 3.8 (PUBLIC) deck for MALT-RT scene \"" << s.name << "\"";
  if (!s.source.empty()) o << " (" << s.source << ")";
  o << "\n# written by malt-sim-deck (sim/liggghts/deck_writer.cpp); run from this directory:\n"
       "#   mpirun -np N liggghts -in in.penetration\n"
       "# Output: force.dat, one line per sample_dz of intruder travel:\n"
       "#   step depth[m] fx fy fz[N] (mean over the window, grains on intruder) ztip_reported[m]\n"
       "#\n"
       "# The same experiment as our engine (sim/protocols/penetration_run.cpp): rain, settle until the\n"
       "# fastest grain is slower than settle_speed, switch to the bed type's grain parameters and relax,\n"
       "# then drive the intruder down at constant velocity from start_gap above the surface.\n"
       "# What is NOT the same as our engine:\n"
       "#  - the bed: LIGGGHTS's own random stream and insertion (fix insert/pack into a loose cloud at\n"
       "#    psi ~ 0.25) instead of our jittered lattice. Same count, diameters and number ratio, a\n"
       "#    different realisation. Insertion may fall short of the count: check the log.\n"
       "#  - Hertz-Mindlin: the same k_n, k_t, gamma_n, gamma_t (sim/engine/contact_law.hpp follows\n"
       "#    LIGGGHTS); how the tangential spring is turned into the new tangent plane and truncated\n"
       "#    at Coulomb differs in detail.\n";
  if (!l.damping)
    o << "#  - damping is off in the scene: restitution 1 here (LIGGGHTS hertz always has the dashpot).\n";
  if (!l.tangential)
    o << "#  - tangential is off in the scene: tangential no_history with friction 0 (no tangential force).\n";
  if (l.rolling)
    o << "#  - rolling: LIGGGHTS's rolling models are NOT Eq. 2. epsd2 is an elastic-plastic spring with\n"
         "#    the same kind of cap (mu_r = 0.525 chi gives Eq. 2's 0.525 |F_n| chi r*), but its stiffness\n"
         "#    is k_t r*^2, not 0.25 (chi r*)^2 k_n, and it has no viscous term (Eq. 2 has gamma_n omega_r).\n";
  if (l.rolling && l.grain_rolling_radius)
    o << "#    grains.rolling_radius = \"grain\": r* = 2 r_i r_j/(r_i+r_j), twice LIGGGHTS's reduced radius,\n"
         "#    so mu_r = 1.05 chi here.\n";
  if (l.twisting)
    o << "#  - twisting (M_s of Eq. 2): no LIGGGHTS 3.8 PUBLIC model; LEFT OUT.\n";
  if (l.cohesion_effect)
    o << "#  - cohesion: LIGGGHTS 3.8 has sjkr (F = k A, A the overlap circle's area), NOT Eq. 3 (a constant\n"
         "#    (C/mu_gg)(r_i+r_j)^2 in contact plus a tail of length 0.1 (r_i+r_j) after separation). k is\n"
         "#    set to match Eq. 3 for two mean-size grains held by cohesion alone (Hertz overlap "
      << num(l.delta_c) << " m,\n#    F_c = " << num(l.f_c)
      << " N); sjkr is stronger at larger overlaps, weaker at smaller ones and has no tail.\n";
  o << "#  - the intruder: a triangle mesh ("
    << (s.penetration.intruder.shape == Shape::cone ? "64-facet inscribed cone, volume -0.16 %" : "exact faces")
    << ") instead of our exact analytic surface.\n"
       "#  - the floor and the intruder: Hertz-Mindlin only here; ours adds Eq. 2's rolling and twisting\n"
       "#    moments there when the scene has them (r* = the grain's radius); LEFT OUT here.\n"
       "#  - settling is checked every settle_chunk steps (ours: every 200 steps).\n"
       "# The same: surface height from the packing of a slab (sim/protocols/bed_analysis.cpp), depth\n"
       "# zero there, force samples as window means, periodic x y, fixed floor at z = 0.\n\n";
}

// The plan's step counts as index variables, so that -var can override them.
void write_step_counts(std::ostream& o, const Scene& s, const LiggghtsDeckPlan& p) {
  o << "# Step counts; any can be overridden with -var NAME VALUE (index variables).\n"
    << "variable settle_chunk index " << p.settle_chunk_steps << "   # steps between settle checks\n"
    << "variable settle_min index " << p.settle_min_chunks << "   # chunks at least (1.5 fall times)\n"
    << "variable settle_max index " << p.settle_max_chunks << "   # chunks at most (settle_time_max "
    << num(s.preparation.settle_time_max) << " s)\n"
    << "variable settle_speed index " << num(s.preparation.settle_speed) << "   # [m/s]\n"
    << "variable relax_steps index " << p.relax_steps << "   # relax_time " << num(s.preparation.relax_time)
    << " s\n"
    << "variable pen_steps index " << p.penetration_steps << "   # (start_gap + target_depth) / (v dt)\n"
    << "variable sample_every index " << p.sample_every << "   # sample_dz / (v dt)\n"
    << "variable restart_every index " << p.restart_every
    << "   # penetration steps between restart files (malt-sim run --resume)\n\n";
}

// Units, the periodic box and the neighbour skin.
void write_box(std::ostream& o, const Scene& s, const Sizes& z, bool bed) {
  const WorldSettings& w = s.world;
  const Material& mat = w.material;
  o << "atom_style granular\natom_modify map array\nboundary p p f\nnewton off\ncommunicate single vel yes\n"
       "units si\n";
  if (mat.youngs_modulus > 1e9) o << "hard_particles yes   # LIGGGHTS refuses E > 1e9 Pa otherwise\n";
  if (mat.youngs_modulus < 5e6) o << "soft_particles yes   # LIGGGHTS refuses E < 5e6 Pa otherwise\n";
  o << "# Split the box in x and y only: the empty space above the bed would leave ranks idle.\n"
       "processors * * 1\n";
  if (bed)
    o << "# Our settled bed (malt-sim prepare); the file sets the box.\n"
         "read_data bed.data\n";
  else
    o << "region box block 0 " << num(s.bed.size_x) << " 0 " << num(s.bed.size_y) << " " << num(-z.r_max) << " "
      << num(z.box_top) << " units box\n"
      << "create_box 2 box   # type 1: grains and floor, type 2: intruder\n";
  o << "neighbor " << num(w.skin_fraction * 2.0 * z.r_max) << " bin   # skin_fraction x largest diameter\n"
    << "neigh_modify delay 0\n";
  if (bed) o << "# The grains as LIGGGHTS read them (the tests compare them with bed.data).\n"
                "write_dump all custom bed_as_read.txt id radius x y z modify format \"%d %.10g %.10g %.10g %.10g\"\n";
  o << "\n";
}

// The materials with the rain's values, the pair style, gravity and the floor.
void write_contact_model(std::ostream& o, const Scene& s, const DeckLaw& l) {
  const WorldSettings& w = s.world;
  const Material& mat = w.material;
  o << "# Materials (rain values first; the bed type's values are set after settling).\n"
    << "fix m1 all property/global youngsModulus peratomtype " << num(mat.youngs_modulus) << " "
    << num(mat.youngs_modulus) << "\n"
    << "fix m2 all property/global poissonsRatio peratomtype " << num(mat.poisson_ratio) << " "
    << num(mat.poisson_ratio) << "\n"
    << "fix m3 all property/global coefficientRestitution peratomtypepair " << pair_table(l.restitution, l.restitution)
    << "\n"
    << "fix m4 all property/global coefficientFriction peratomtypepair "
    << pair_table(l.rain_friction, l.intruder_friction) << "   # mu_gg (rain), mu_og\n";
  if (l.rolling)
    o << "fix m5 all property/global coefficientRollingFriction peratomtypepair " << pair_table(l.rain_roll_mu, 0.0)
      << "   # 0.525 chi (rain)\n";
  if (l.cohesion)
    o << "fix m6 all property/global cohesionEnergyDensity peratomtypepair " << pair_table(0.0, 0.0)
      << "   # no cohesion while raining, as ours\n";
  o << "\npair_style gran " << l.pair_models << "\npair_coeff * *\n"
    << "timestep " << num(w.timestep) << "\n"
    << "fix gravi all gravity " << num(w.gravity) << " vector 0.0 0.0 -1.0\n"
    << "fix floor all wall/gran " << l.models << " primitive type 1 zplane 0.0\n\n";
}

// The grains: one template per size class, inserted once into a loose cloud.
void write_rain(std::ostream& o, const Scene& s, const Sizes& z) {
  o << "# Rain: a loose cloud of the scene's grains, number ratio ";
  for (std::size_t k = 0; k < z.weight.size(); ++k) o << (k ? ":" : "") << num(s.bed.number_ratio[k]);
  o << " (numberbased).\n";
  std::string dist;
  for (std::size_t k = 0; k < z.radius.size(); ++k) {
    const std::string id = "pts" + std::to_string(k + 1);
    o << "fix " << id << " all particletemplate/sphere " << prime_seed(s.seed, static_cast<int>(k) + 3)
      << " atom_type 1 density constant " << num(s.world.material.density) << " radius constant "
      << num(z.radius[k]) << "\n";
    dist += " " + id + " " + num(z.weight[k]);
  }
  o << "fix pdd all particledistribution/discrete/numberbased " << prime_seed(s.seed, 1) << " " << z.radius.size()
    << dist << "\n"
    << "region rain block 0 " << num(s.bed.size_x) << " 0 " << num(s.bed.size_y) << " " << num(z.r_max) << " "
    << num(z.rain_top) << " units box\n"
    << "fix ins all insert/pack seed " << prime_seed(s.seed, 2)
    << " distributiontemplate pdd maxattempt 500 insert_every once overlapcheck yes all_in yes"
       " vel constant 0.0 0.0 0.0 region rain particles_in_region "
    << s.bed.particles << "\n"
    << "fix integr all nve/sphere\n\n";
}

// The bed's packing and surface height, and the fastest grain, as thermo output.
void write_bed_measures(std::ostream& o, const Scene& s, const Sizes& z, const LiggghtsBed* bed) {
  const double density = s.world.material.density;
  const double area = s.bed.size_x * s.bed.size_y;
  const double hi = 0.7 * z.nominal_height, lo = 3.0 * z.r_max;
  o << "# Bed measures, as sim/protocols/bed_analysis.cpp: psi in the slab [3 r_max, 0.7 nominal height),\n"
       "# surface where a flat bed of the same grain volume at that psi would end.\n"
    << "region slab block 0 " << num(s.bed.size_x) << " 0 " << num(s.bed.size_y) << " " << num(lo) << " "
    << num(std::max(hi, lo)) << " units box\n"
    << "variable vgrain atom mass/" << num(density) << "\n"
    << "variable vslab atom rmask(slab)*mass/" << num(density) << "\n"
    << "variable speed atom sqrt(vx*vx+vy*vy+vz*vz)\n"
    << "compute vtot all reduce sum v_vgrain\n"
    << "compute vslab all reduce sum v_vslab\n"
    << "compute vmax all reduce max v_speed\n"
    << "variable vmax equal c_vmax\n";
  if (bed)
    o << "# Our bed's measures (sim/protocols/bed_analysis.cpp), as malt-sim prepare left them.\n"
      << "variable psi equal " << num(bed->packing) << "\n"
      << "variable zsurf equal " << num(bed->surface) << "\n";
  else
    o << "variable psi equal c_vslab/" << num(area * std::max(hi - lo, 1e-300)) << "\n"
      << "# Below psi = 0.05 (a bed still falling, or too thin for the slab) the nominal psi = 0.6, as ours at 0.\n"
      << "variable zsurf equal c_vtot/((v_psi+(v_psi<=0.05)*(0.6-v_psi))*" << num(area) << ")\n";
  o
    << "# The measures are in thermo so that they are current at the end of every run.\n"
       "thermo_style custom step atoms ke c_vmax c_vtot c_vslab\n"
       "# flush: malt-sim run --engine liggghts reads the log as it grows (progress, errors).\n"
       "thermo 1000\nthermo_modify lost ignore norm no flush yes\n\n";
}

// Phase settle: run in chunks until the fastest grain is slow enough.
void write_settle(std::ostream& o) {
  o << "print \"MALT phase settle\"\n"
       "# insert/pack inserts on the step after it is defined; drop it then: left defined it slows\n"
       "# every later step (on 2 ranks the settle ran 1.8x slower than the same bed without it).\n"
       "run 1\n"
       "unfix ins\n"
       "variable chunk loop ${settle_max}\n"
       "label settle_loop\n"
       "run ${settle_chunk}\n"
       "if \"${chunk} >= ${settle_min} && ${vmax} < ${settle_speed}\" then \"jump SELF settled\"\n"
       "next chunk\n"
       "jump SELF settle_loop\n"
       "label settled\n"
       "# (Not ${chunk} here: the loop variable is gone once the loop ran out.)\n"
       "variable settle_end equal step\n"
       "print \"MALT settle ended at step ${settle_end}: vmax = ${vmax} m/s (settled if below ${settle_speed})\"\n\n";
}

// Phase relax: the bed type's friction, rolling and cohesion.
void write_bed_type_materials(std::ostream& o, const Scene& s, const DeckLaw& l) {
  o << "fix m4 all property/global coefficientFriction peratomtypepair " << pair_table(l.friction, l.intruder_friction)
    << "   # mu_gg of the bed type\n";
  if (l.rolling)
    o << "fix m5 all property/global coefficientRollingFriction peratomtypepair " << pair_table(l.roll_mu, 0.0)
      << "   # 0.525 chi\n";
  if (l.cohesion)
    o << "fix m6 all property/global cohesionEnergyDensity peratomtypepair " << pair_table(l.k_cohesion, 0.0)
      << "   # sjkr k [J/m^3] for C = " << num(s.world.grains.cohesion) << " Pa\n";
}

void write_relax(std::ostream& o, const Scene& s, const DeckLaw& l) {
  o << "print \"MALT phase relax\"\n";
  write_bed_type_materials(o, s, l);
  o << "run ${relax_steps}\n\n";
}

// Phase penetrate: the intruder mesh lifted to the start, driven down at
// constant speed, its force averaged per sample into force.dat, a restart
// file every restart_every steps. Resumed (in.resume): the step count, the
// grains and their contacts come from the restart file, the mesh is placed
// where the drive had taken it, and force.dat is appended to.
void write_penetration(std::ostream& o, const Scene& s, const Sizes& z, const DeckLaw& l, bool resume) {
  const PenetrationSpec& pen = s.penetration;
  const double v = pen.velocity, dt = s.world.timestep;
  o << "print \"MALT phase penetrate\"\n";
  if (!resume)
    o << "# Freeze the measures now (immediate substitution), then count steps from 0.\n"
         "variable psi0 equal ${psi}\n"
         "variable zsurf0 equal ${zsurf}\n";
  o << "variable ztip0 equal ${zsurf0}+" << num(pen.start_gap) << "\n"
    << "print \"MALT bed: psi = ${psi0}, surface = ${zsurf0} m, tip starts at ${ztip0} m\"\n";
  if (!resume) o << "reset_timestep 0\n";
  // Where the mesh goes when it is loaded: the start, or (resumed) where the drive is at this step.
  std::string place = "${ztip0}";
  if (resume) {
    o << "variable ztip_now equal ${ztip0}-" << num(v * dt) << "*step\n"
      << "variable ztip_at equal ${ztip_now}\n";
    place = "${ztip_at}";
  }
  o << "# The mesh's apex is at (" << num(z.cx) << ", " << num(z.cy)
    << ", 0) in intruder.stl; lift it into place. Its force and the\n"
       "# reference point (the apex; given in the moved frame) are the stress module's global vector.\n"
    << "fix cad all mesh/surface/stress file intruder.stl type 2 move 0.0 0.0 " << place
    << " stress on reference_point " << num(z.cx) << " " << num(z.cy) << " " << place << "\n"
    << "fix intruder_wall all wall/gran " << l.models << " mesh n_meshes 1 meshes cad\n"
    << "fix drive all move/mesh mesh cad linear 0.0 0.0 " << num(-v) << "\n"
    << "# Depth of the tip from the time (the drive is exact): -start_gap + v dt step.\n"
    << "variable depth equal " << num(-pen.start_gap) << "+" << num(v * dt) << "*step\n"
    << "fix favg all ave/time 1 ${sample_every} ${sample_every} f_cad[1] f_cad[2] f_cad[3]\n"
       "variable fx equal f_favg[1]\nvariable fy equal f_favg[2]\nvariable fz equal f_favg[3]\n"
       "variable zref equal f_cad[9]\n"
       "variable nstep equal step\n";
  if (resume)
    o << "fix out all print ${sample_every} \"${nstep} ${depth} ${fx} ${fy} ${fz} ${zref}\" append force.dat"
         " screen no\n";
  else
    o << "fix out all print ${sample_every} \"${nstep} ${depth} ${fx} ${fy} ${fz} ${zref}\" file force.dat"
         " screen no title \"# step depth_m fx_N fy_N fz_N ztip_reported_m\"\n";
  o << "thermo_style custom step atoms ke c_vmax f_cad[3]\n"
       "thermo_modify lost ignore norm no flush yes\n"
       "# restart.STEP files (malt-sim run deletes the older ones as newer ones are complete);\n"
       "# -var restart_every 0: none (the benchmark's runs).\n"
       "if \"${restart_every} > 0\" then \"restart ${restart_every} restart.*\"\n"
    << (resume ? "run ${pen_steps} upto\n" : "run ${pen_steps}\n") << "print \"MALT done\"\n";
}

// in.resume: the penetration from a restart file, with the bed's measures
// of the first run (-var restart_file FILE -var psi0 PSI -var zsurf0 Z).
void write_resume_deck(std::ostream& o, const Scene& s, const Sizes& z, const LiggghtsDeckPlan& p) {
  const DeckLaw l = law_of(s, z);
  const Material& mat = s.world.material;
  o << "# LIGGGHTS 3.8 (PUBLIC) deck for MALT-RT scene \"" << s.name << "\": the penetration of in.penetration\n"
       "# resumed from one of its restart files. Written with it by sim/liggghts/deck_writer.cpp; run by\n"
       "#   malt-sim run --engine liggghts --resume DIR\n"
       "# which gives -var restart_file restart.STEP -var psi0 PSI -var zsurf0 Z (the bed's measures from the\n"
       "# first run's log) and keeps force.dat up to STEP. The grains, the step count and the contact\n"
       "# histories LIGGGHTS keeps in restart files come from the file; the rest is set as in.penetration.\n\n";
  write_step_counts(o, s, p);
  o << "atom_modify map array\nnewton off\n";
  if (mat.youngs_modulus > 1e9) o << "hard_particles yes\n";
  if (mat.youngs_modulus < 5e6) o << "soft_particles yes\n";
  o << "processors * * 1\n"
       "read_restart ${restart_file}\n"
       "communicate single vel yes\n"
    << "neighbor " << num(s.world.skin_fraction * 2.0 * z.r_max) << " bin\n"
    << "neigh_modify delay 0\n\n";
  write_contact_model(o, s, l);
  write_bed_type_materials(o, s, l);
  o << "fix integr all nve/sphere\n"
       "variable speed atom sqrt(vx*vx+vy*vy+vz*vz)\n"
       "compute vmax all reduce max v_speed\n"
       "thermo 1000\n\n";
  write_penetration(o, s, z, l, true);
}

void write_deck(std::ostream& o, const Scene& s, const Sizes& z, const LiggghtsDeckPlan& p, const LiggghtsBed* bed) {
  const DeckLaw l = law_of(s, z);
  write_header(o, s, l);
  if (bed)
    o << "# THE BED IS OURS: bed.data (malt-sim prepare), read with read_data; no rain, settling or\n"
         "# relaxation here, and its contacts start without tangential history.\n\n";
  write_step_counts(o, s, p);
  write_box(o, s, z, bed != nullptr);
  write_contact_model(o, s, l);
  if (bed)
    o << "fix integr all nve/sphere\n\n";
  else
    write_rain(o, s, z);
  write_bed_measures(o, s, z, bed);
  if (!bed) write_settle(o);
  write_relax(o, s, l);
  write_penetration(o, s, z, l, false);
}

// bed.data: LIGGGHTS's data file for atom_style granular (diameter and
// density per grain), x and y wrapped into the periodic box as LIGGGHTS
// wants them, the box's z as the deck's own.
bool write_bed_data(const Scene& s, const Sizes& z, const LiggghtsBed& bed, const std::string& path,
                    std::string& error) {
  const Particles& p = *bed.grains;
  return write_file_atomically(
      path,
      [&](std::ostream& o, std::string&) {
        o << "LIGGGHTS data file: the settled bed of MALT-RT scene " << s.name << " (malt-sim prepare)\n\n"
          << p.size() << " atoms\n2 atom types\n\n"
          << "0 " << num(s.bed.size_x) << " xlo xhi\n0 " << num(s.bed.size_y) << " ylo yhi\n"
          << num(-z.r_max) << " " << num(z.box_top) << " zlo zhi\n\nAtoms\n\n";
        const double density = s.world.material.density;
        auto wrap = [](double x, double l) {
          const double w = std::fmod(x, l);
          return w < 0 ? w + l : w;
        };
        for (std::size_t i = 0; i < p.size(); ++i)
          o << i + 1 << " 1 " << num(2.0 * p.r[i]) << " " << num(density) << " " << num(wrap(p.x[i].x(), s.bed.size_x))
            << " " << num(wrap(p.x[i].y(), s.bed.size_y)) << " " << num(p.x[i].z()) << "\n";
        o << "\nVelocities\n\n";
        for (std::size_t i = 0; i < p.size(); ++i)
          o << i + 1 << " " << num(p.v[i].x()) << " " << num(p.v[i].y()) << " " << num(p.v[i].z()) << " "
            << num(p.w[i].x()) << " " << num(p.w[i].y()) << " " << num(p.w[i].z()) << "\n";
        return static_cast<bool>(o);
      },
      error);
}

}  // namespace

LiggghtsDeckPlan liggghts_deck_plan(const Scene& s) { return plan_of(s, sizes_of(s)); }

bool write_liggghts_deck(const Scene& s, const std::string& dir, std::string& error) {
  LiggghtsDeckPlan plan;
  return write_liggghts_deck(s, dir, plan, error);
}

bool write_liggghts_deck(const Scene& s, const std::string& dir, LiggghtsDeckPlan& plan, std::string& error,
                         const LiggghtsBed* bed) {
  const IntruderGeometry& g = s.penetration.intruder;
  const IntruderSurface surface(g);
  const Vec3 half = surface.half_extent();
  // A LIGGGHTS mesh does not wrap around periodic boundaries: it must fit.
  if (2.0 * half.x() >= s.bed.size_x || 2.0 * half.y() >= s.bed.size_y) {
    error = (s.source.empty() ? s.name : s.source) +
            ": the intruder is as wide as the periodic box or wider; a LIGGGHTS mesh cannot cross the box edge";
    return false;
  }
  if (s.bed.diameters.size() != s.bed.number_ratio.size() || s.bed.diameters.empty()) {
    error = s.name + ": bed.diameters and bed.number_ratio must have one entry each per size class";
    return false;
  }
  Sizes z = sizes_of(s);
  if (bed) {
    // The box holds the bed's highest grain and the intruder lifted above its surface.
    double top = 0;
    for (const Vec3& x : bed->grains->x) top = std::max(top, x.z());
    z.box_top = std::max({z.box_top, top + 4.0 * z.r_max,
                          bed->surface + s.penetration.start_gap + g.height() + 4.0 * z.r_max});
  }
  plan = plan_of(s, z);
  if (bed) plan.relax_steps = 0;  // our bed was relaxed before it was saved
  if (!ensure_directory(dir, error)) return false;  // usually new, and so may its parent be
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  if (!write_stl_ascii(intruder_mesh(g, 64), Vec3(z.cx, z.cy, 0.0), base + "intruder.stl", error)) return false;
  if (bed && !write_bed_data(s, z, *bed, base + "bed.data", error)) return false;
  return write_file_atomically(
             base + "in.penetration",
             [&](std::ostream& out, std::string&) {
               write_deck(out, s, z, plan, bed);
               return true;
             },
             error) &&
         write_file_atomically(
             base + kLiggghtsResumeDeck,
             [&](std::ostream& out, std::string&) {
               write_resume_deck(out, s, z, plan);
               return true;
             },
             error);
}

std::vector<LiggghtsSubstitute> liggghts_substitutes(const Scene& s) {
  std::vector<LiggghtsSubstitute> out;
  if (s.bed.diameters.empty() || s.bed.diameters.size() != s.bed.number_ratio.size()) return out;
  const DeckLaw l = law_of(s, sizes_of(s));
  const Scene::EffectKeyLines& at = s.effect_lines;
  if (l.rolling)
    out.push_back({"effects.rolling", at.rolling, "Eq. 2 rolling resistance", "epsd2",
                   "rolling_friction epsd2 between grains, mu_r = " + num(l.roll_mu) +
                       " (same cap, other stiffness, no viscous term); none at the floor and the intruder"});
  if (l.twisting)
    out.push_back({"effects.twisting", at.twisting, "Eq. 2 twisting resistance", "none",
                   "none: LIGGGHTS 3.8 PUBLIC has no twisting model"});
  if (l.cohesion)
    out.push_back({"effects.cohesion", at.cohesion, "Eq. 3 cohesion", "sjkr",
                   "cohesion sjkr, k = " + num(l.k_cohesion) + " J/m^3 (matches Eq. 3 for two mean grains; no tail)"});
  return out;
}

bool parse_liggghts_force_line(const std::string& line, const std::string& path, long number, bool& is_sample,
                               LiggghtsForce& sample, std::string& error) {
  is_sample = false;
  const std::size_t first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return true;
  std::istringstream words(line);
  double v[6];
  int n = 0;
  while (n < 6 && words >> v[n]) ++n;
  std::string rest;
  const bool trailing = n == 6 && (words >> rest);
  if (n < 6 || trailing || !words.eof()) {
    error = path + ":" + std::to_string(number) + ": expected 6 numbers (step depth fx fy fz ztip), got \"" + line +
            "\"";
    return false;
  }
  if (!std::isfinite(v[1]) || !std::isfinite(v[4])) {
    error = path + ":" + std::to_string(number) + ": depth or force is not finite: \"" + line + "\"";
    return false;
  }
  sample = {v[1], v[2], v[3], v[4], std::lround(v[0])};
  is_sample = true;
  return true;
}

bool read_liggghts_forces(const std::string& path, std::vector<LiggghtsForce>& samples, std::string& error) {
  // Read once, line by line: a FIFO will do.
  if (!check_input_file(path, "LIGGGHTS force file", InputKind::file_or_fifo, error)) return false;
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open the LIGGGHTS force file";
    return false;
  }
  std::vector<LiggghtsForce> out;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    bool is_sample = false;
    LiggghtsForce f;
    if (!parse_liggghts_force_line(line, path, ++number, is_sample, f, error)) return false;
    if (is_sample) out.push_back(f);
  }
  samples = std::move(out);
  return true;
}

}  // namespace malt::sim
