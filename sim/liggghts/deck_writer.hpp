// The scene as a LIGGGHTS 3.8 (PUBLIC) input deck, to run the same
// penetration experiment in the code the paper used and compare forces and
// speed with our engine. The deck says in its own comments where LIGGGHTS
// cannot do what our engine does (rolling and twisting of Eq. 2, cohesion of
// Eq. 3, the bed's random realisation) and what it does instead.
//
// Files written into `dir` (created if missing):
//   in.penetration  the input script (run: liggghts -in in.penetration, from dir);
//                   in its penetration it writes restart.STEP files
//   in.resume       the penetration resumed from one of them (needs -var
//                   restart_file, psi0 and zsurf0; malt-sim run --resume)
//   intruder.stl    the intruder mesh (geometry/intruder_mesh.hpp), apex at
//                   the centre of the box floor; the deck lifts it above the
//                   settled surface when it loads it
// and, when LIGGGHTS runs it, force.dat (see read_liggghts_forces).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "engine/particles.hpp"
#include "scene/scene.hpp"

namespace malt::sim {

/// Steps and sizes the deck was written with (also in its comments); the
/// bench and the tests read them from here instead of parsing the script.
struct LiggghtsDeckPlan {
  long settle_chunk_steps{0};  ///< steps between two settle checks
  long settle_min_chunks{0};   ///< the column's fall time, in chunks
  long settle_max_chunks{0};   ///< settle_time_max, in chunks
  long relax_steps{0};
  long penetration_steps{0};
  long sample_every{0};        ///< steps per force sample (sample_dz of travel)
  long restart_every{0};       ///< penetration steps per restart file, a multiple of sample_every
  double box_top{0};           ///< [m]
};

/// Restart files over a penetration: about this many, each on a sample
/// boundary (LiggghtsDeckPlan::restart_every).
constexpr long kRestartsPerPenetration = 10;
/// The deck that resumes the penetration from a restart file (written with
/// in.penetration; malt-sim run --engine liggghts --resume runs it).
constexpr const char* kLiggghtsResumeDeck = "in.resume";

/// One place where the deck does something else than the paper's model: the
/// scene key that asks for it, and what LIGGGHTS 3.8 PUBLIC does instead.
/// `malt-sim run --engine liggghts` refuses a scene with any of these unless
/// --allow-substitutes, and then names each in the run header and run.json.
struct LiggghtsSubstitute {
  std::string key;         ///< "effects.rolling", "effects.twisting", "effects.cohesion"
  std::string where;       ///< "file:line: " of the key ("file: " when left at its default)
  std::string paper;       ///< what the scene asks for ("Eq. 2 rolling resistance")
  std::string model;       ///< LIGGGHTS's model in a word: "epsd2", "sjkr", "none"
  std::string substitute;  ///< what the deck does ("rolling_friction epsd2, mu_r = 0.105")
};

/// The substitutes the scene's deck makes, in the order of the keys above;
/// empty for a dry Hertz + history scene (what LIGGGHTS does as ours).
std::vector<LiggghtsSubstitute> liggghts_substitutes(const Scene& s);

/// One sample of force.dat: the mean force of the grains on the intruder
/// over the sample window (F_z positive: pushing it up) at a tip depth.
struct LiggghtsForce {
  double depth{0};          ///< [m]
  double fx{0}, fy{0}, fz{0};  ///< [N]
  long step{0};                ///< LIGGGHTS's step of the sample (penetration steps from 0)
};

/// Parses one line of force.dat ("step depth fx fy fz ztip"): false with
/// `error` = "path:line: why" for a bad line; comments and blank lines give
/// true with `is_sample` false.
bool parse_liggghts_force_line(const std::string& line, const std::string& path, long number, bool& is_sample,
                               LiggghtsForce& sample, std::string& error);

/// A settled bed of ours (malt-sim prepare's bed.bin) for the deck to read
/// instead of raining its own: written as bed.data (a LIGGGHTS data file,
/// atom_style granular: diameter, density, position, velocity, angular
/// velocity of every grain), read with read_data; the deck then skips the
/// rain, the settling and the relaxation, and takes the bed's packing and
/// surface as ours measured them. Contacts start without tangential history.
struct LiggghtsBed {
  const Particles* grains{nullptr};
  double packing{0};  ///< ψ of the bed [-]
  double surface{0};  ///< its surface height [m]
};

/// Writes in.penetration and intruder.stl into `dir`. Fails (with a reason)
/// for scenes LIGGGHTS cannot represent, e.g. an intruder wider than the box.
bool write_liggghts_deck(const Scene& s, const std::string& dir, std::string& error);
bool write_liggghts_deck(const Scene& s, const std::string& dir, LiggghtsDeckPlan& plan, std::string& error,
                         const LiggghtsBed* bed = nullptr);

/// The plan write_liggghts_deck gives for a scene without a bed of ours
/// (its step counts; box_top and the settle chunks are the rain deck's).
LiggghtsDeckPlan liggghts_deck_plan(const Scene& s);

/// Reads the force.dat the deck writes: per line "step depth fx fy fz ztip",
/// '#' lines are comments. Errors name the file and line.
bool read_liggghts_forces(const std::string& log_or_dat_path, std::vector<LiggghtsForce>& samples,
                          std::string& error);

}  // namespace malt::sim
