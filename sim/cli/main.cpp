// malt-sim: the DEM simulator of the paper's penetration experiments.
//   malt-sim run SCENE.toml [--out DIR] [--lcm-url URL] [--threads N] [--force]
//   malt-sim run --resume DIR/checkpoint.bin     (writes into DIR again unless --out)
//   malt-sim run --resume DIR --engine liggghts  (a LIGGGHTS run from its newest complete restart file)
//   malt-sim run SCENE.toml --engine liggghts --ranks N [--hostfile F] [--mpirun-arg=ARG]... [--allow-substitutes]
//                           [--bed DIR/bed.bin]   (our settled bed, read by LIGGGHTS)
//       the scene's deck under mpirun, the same outputs (docs/simulator.md, "LIGGGHTS")
//   malt-sim prepare SCENE.toml --out DIR        (then: malt-sim run OTHER.toml --bed DIR/bed.bin)
//   malt-sim repose SCENE.toml [--out DIR] | --resume DIR/checkpoint.bin   (a sand pile: φ)
//   malt-sim calibrate --target-phi DEG SCENE.toml [--seeds 1,2,3]       (χ for a target φ)
//   malt-sim import-liggghts SCENE.toml force.dat --packing P --surface H   (a LIGGGHTS run, same outputs)
//   malt-sim study STUDY.toml [--out DIR] [--jobs N] [--threads-per-job N] [--select key=v1,v2]...
//                             [--lcm-url URL] [--dry-run] [--quiet]
//                             [--engine liggghts | --liggghts-select key=v1,v2...] [--ranks N] [--hostfile F]
//                             [--mpirun-arg=ARG]... [--allow-substitutes]
//                             [--batch slurm [--cpus-per-bed N] [--time-limit HH:MM:SS] [--partition P]]
//       every selected condition of a study file (the paper's 280 by default) as its own process,
//       one prepared bed per type, cohesion and seed; the same command resumes; OUT/study.lcm holds
//       every finished run (docs/simulator.md, "Studies: malt-sim study"); on LIGGGHTS, or as a
//       cluster's batch jobs (--batch): docs/study-cluster.md
#include <CLI/CLI.hpp>

#include "cli/exit_codes.hpp"
#include "cli/import_liggghts.hpp"
#include "cli/liggghts_runner.hpp"
#include "cli/repose_runner.hpp"
#include "cli/sim_runner.hpp"
#include "cli/study_runner.hpp"

using malt::sim::ExitCode;

int main(int argc, char** argv) {
  CLI::App app{"malt-sim: DEM penetration runs (Iikawa & Katsuragi 2025) for the MALT-RT validator"};
  app.require_subcommand(1);
  malt::sim::RunnerOptions opt;
  CLI::App* run = app.add_subcommand("run", "Prepare the bed, penetrate it, write run.lcm and samples.csv");
  run->add_option("scene", opt.scene_path, "Scene file (TOML)");
  run->add_option("--resume", opt.resume_path,
                  "Continue from this checkpoint instead (the scene is inside it; it writes into the folder the "
                  "checkpoint's run wrote into, unless --out)");
  run->add_option("--bed", opt.bed_path, "Penetrate this prepared bed (malt-sim prepare) instead of making one");
  CLI::Option* run_out = run->add_option("--out", opt.out_dir, "Output folder (overrides output.directory)");
  run->add_option("--lcm-url", opt.lcm_url, "Also publish live on this LCM URL");
  run->add_option("--threads", opt.threads, "OpenMP threads (default: the scene's, 0 = all cores)");
  run->add_flag("--quiet", opt.quiet, "No progress line");
  run->add_flag("--force", opt.force, "Write the VTK snapshots the scene asks for even beyond the bound on their number");
  run->add_option("--stop-after-steps", opt.stop_after_steps, "Act as if interrupted after N steps (tests)");
  std::string engine = "malt-sim";
  malt::sim::LiggghtsRunOptions lig;
  run->add_option("--engine", engine, "malt-sim (ours, default) or liggghts (the scene's deck under mpirun)")
      ->check(CLI::IsMember({"malt-sim", "liggghts"}));
  run->add_option("--ranks", lig.ranks, "liggghts: MPI ranks (mpirun -np, default 1)");
  run->add_option("--hostfile", lig.hostfile, "liggghts: mpirun's --hostfile");
  run->add_option("--mpirun-arg", lig.mpirun_args,
                  "liggghts: one more argument for mpirun, repeatable (--mpirun-arg=--oversubscribe)")
      ->allow_extra_args(false);
  run->add_flag("--allow-substitutes", lig.allow_substitutes,
                "liggghts: run Eq. 2/3 effects on LIGGGHTS's substitutes (epsd2, sjkr, no twisting), named in the "
                "run header and run.json");
  ExitCode rc = ExitCode::done;
  run->callback([&] {
    opt.out_given = run_out->count() > 0;
    if (opt.scene_path.empty() == opt.resume_path.empty()) {
      std::fprintf(stderr, "malt-sim run: give a scene file or --resume CHECKPOINT (one of them)\n");
      rc = ExitCode::bad_input;
      return;
    }
    if (engine == "liggghts") {
      rc = malt::sim::run_liggghts(opt, lig);
      return;
    }
    if (lig.ranks != 1 || !lig.hostfile.empty() || !lig.mpirun_args.empty() || lig.allow_substitutes) {
      std::fprintf(stderr, "malt-sim run: --ranks, --hostfile, --mpirun-arg and --allow-substitutes are for "
                           "--engine liggghts\n");
      rc = ExitCode::bad_input;
      return;
    }
    rc = malt::sim::run_scene(opt);
  });
  malt::sim::RunnerOptions prep;
  CLI::App* prepare = app.add_subcommand("prepare", "Rain, settle and relax the bed only; write <out>/bed.bin");
  prepare->add_option("scene", prep.scene_path, "Scene file (TOML)")->required();
  CLI::Option* prepare_out = prepare->add_option("--out", prep.out_dir, "Output folder (overrides output.directory)");
  prepare->add_option("--threads", prep.threads, "OpenMP threads");
  prepare->add_flag("--quiet", prep.quiet, "No progress line");
  prepare->callback([&] {
    prep.prepare_only = true;
    prep.out_given = prepare_out->count() > 0;
    rc = malt::sim::run_scene(prep);
  });
  malt::sim::ImportOptions imp;
  CLI::App* import = app.add_subcommand("import-liggghts",
                                        "Turn a LIGGGHTS run of a scene (malt-sim-deck) into run.lcm and samples.csv");
  import->add_option("scene", imp.scene_path, "The scene file the deck was written from")->required();
  import->add_option("forces", imp.forces_path, "force.dat written by the deck")->required();
  import->add_option("--packing", imp.packing, "Packing fraction the LIGGGHTS bed reached (its log prints it)")->required();
  import->add_option("--surface", imp.surface, "Surface height of that bed [m] (its log prints it)")->required();
  CLI::Option* import_out =
      import->add_option("--out", imp.out_dir, "Output folder (default: output.directory + -liggghts)");
  import->callback([&] {
    imp.out_given = import_out->count() > 0;
    rc = malt::sim::import_liggghts(imp);
  });
  malt::sim::RunnerOptions pile;
  CLI::App* repose = app.add_subcommand("repose", "A sand pile (Sec. 2.1.2): rain, relax, lift the cylinder, fit phi");
  repose->add_option("scene", pile.scene_path, "Scene file (TOML) with a [repose] section");
  repose->add_option("--resume", pile.resume_path, "Continue from this sand-pile checkpoint instead");
  CLI::Option* repose_out = repose->add_option("--out", pile.out_dir, "Output folder (overrides output.directory)");
  repose->add_option("--lcm-url", pile.lcm_url, "Also publish the result live on this LCM URL");
  repose->add_option("--threads", pile.threads, "OpenMP threads (default: the scene's, 0 = all cores)");
  repose->add_flag("--quiet", pile.quiet, "No progress line");
  repose->add_option("--stop-after-steps", pile.stop_after_steps, "Act as if interrupted after N steps (tests)");
  repose->callback([&] {
    pile.out_given = repose_out->count() > 0;
    if (pile.scene_path.empty() == pile.resume_path.empty()) {
      std::fprintf(stderr, "malt-sim repose: give a scene file or --resume CHECKPOINT (one of them)\n");
      rc = ExitCode::bad_input;
      return;
    }
    rc = malt::sim::run_repose(pile);
  });
  malt::sim::CalibrateOptions cal;
  CLI::App* calibrate = app.add_subcommand("calibrate", "Find chi (at the scene's mu_gg) that gives a target phi");
  calibrate->add_option("scene", cal.scene_path, "Scene file (TOML) with a [repose] section")->required();
  calibrate->add_option("--target-phi", cal.target_phi_deg, "Target angle of repose [deg]")->required();
  calibrate->add_option("--chi-min", cal.chi_min, "Lower end of the bracket [chi_min, chi_max] (default 0)");
  calibrate->add_option("--chi-max", cal.chi_max, "Upper end of the bracket [chi_min, chi_max] (default 1.5)");
  calibrate->add_option("--iterations", cal.iterations, "Bisection steps after the two ends (default 6)");
  calibrate->add_option("--tolerance", cal.tolerance_deg, "Stop when a midpoint is this close to the target [deg]");
  calibrate->add_option("--seeds", cal.seeds, "Seeds to run at each chi (default: the scene's)")->delimiter(',');
  calibrate->add_option("--out", cal.out_dir, "Study folder (default: output.directory + -calibrate)");
  calibrate->add_option("--threads", cal.threads, "OpenMP threads");
  calibrate->add_flag("--quiet", cal.quiet, "No progress lines");
  calibrate->callback([&] { rc = malt::sim::calibrate(cal); });
  malt::sim::StudyOptions st;
  CLI::App* study = app.add_subcommand("study", "Run a study file's conditions, resumably, several at a time");
  study->add_option("study", st.study_path, "Study file (TOML)")->required();
  study->add_option("--out", st.out_dir, "Study folder (default out/study/<study.name>)");
  study->add_option("--jobs", st.jobs, "Runs at a time (default: one per core / --threads-per-job)");
  study->add_option("--threads-per-job", st.threads_per_job, "Each run's --threads (default 1)");
  study->add_option("--select", st.selects, "key=v1,v2: keep these values of a factor (type, cohesion, shape, "
                                            "theta, mu_og, seed); replaces the file's [select] of that key");
  study->add_option("--lcm-url", st.lcm_url, "Every run also publishes live on this LCM URL");
  study->add_flag("--dry-run", st.dry_run, "Print the conditions' beds and the estimated cost; run nothing");
  study->add_flag("--quiet", st.quiet, "No progress line");
  study->add_option("--stop-one-after-steps", st.stop_one_after_steps,
                    "Tests: the first run started afresh acts as if interrupted after N steps");
  study->add_option("--engine", st.engine, "malt-sim (ours, the default) or liggghts for every selected condition "
                                          "(--batch: liggghts)")
      ->check(CLI::IsMember({"malt-sim", "liggghts"}));
  study->add_option("--liggghts-select", st.liggghts_selects,
                    "key=v1,v2 (as --select): only the conditions this also keeps go to LIGGGHTS, the rest to ours");
  study->add_option("--ranks", st.ranks, "LIGGGHTS: each condition's MPI ranks (--batch: each array task's --ntasks)");
  study->add_option("--hostfile", st.hostfile, "LIGGGHTS: mpirun's --hostfile, for each condition");
  study->add_option("--mpirun-arg", st.mpirun_args,
                    "LIGGGHTS: one more argument for mpirun, repeatable (--mpirun-arg=--oversubscribe)")
      ->allow_extra_args(false);
  study->add_flag("--allow-substitutes", st.allow_substitutes,
                  "LIGGGHTS: run Eq. 2/3 effects on LIGGGHTS's substitutes (malt-sim run --allow-substitutes)");
  study->add_option("--batch", st.batch, "Write the scenes and a scheduler's batch scripts into OUT/batch/, run "
                                         "nothing (docs/study-cluster.md)")
      ->check(CLI::IsMember({"slurm"}));
  study->add_option("--cpus-per-bed", st.cpus_per_bed, "--batch: each bed task's CPUs and threads (default 1)");
  study->add_option("--time-limit", st.time_limit, "--batch: every job's --time, [D-]HH:MM:SS");
  study->add_option("--partition", st.partition, "--batch: every job's --partition");
  study->callback([&] { rc = malt::sim::run_study(st); });
  CLI11_PARSE(app, argc, argv);  // a bad command line: CLI11's own status and message
  return malt::sim::exit_status(rc);
}
