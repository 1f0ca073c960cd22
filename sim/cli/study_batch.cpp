#include "cli/study_batch.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "atomic_file.hpp"
#include "output_directory.hpp"

namespace malt::sim {
namespace {

/// One word for bash, whatever it holds: as it is when every character is
/// plain (so the scripts read as commands), else '...' with each ' as '\''.
std::string quoted(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    plain = plain &&
            (std::isalnum(static_cast<unsigned char>(c)) || std::string("_./=:,+@%-").find(c) != std::string::npos);
  if (plain) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string words(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += " " + quoted(a);
  return line;
}

/// A SLURM job name from the study's name: sbatch takes anything, but a
/// name with spaces or quotes is a nuisance in squeue and in #SBATCH lines.
std::string job_name(const std::string& study, const std::string& stage) {
  std::string n;
  for (char c : study) n += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  return n + "-" + stage;
}

bool is_time_limit(const std::string& t) {
  // [D-]HH:MM:SS, the form sbatch --time documents for days and hours.
  std::size_t at = t.find('-');
  if (at != std::string::npos) {
    if (at == 0) return false;
    for (std::size_t i = 0; i < at; ++i)
      if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
    ++at;
  } else {
    at = 0;
  }
  const std::string hms = t.substr(at);
  const std::size_t c1 = hms.find(':'), c2 = hms.rfind(':');
  if (c1 == std::string::npos || c1 == c2 || c1 == 0 || c2 - c1 != 3 || hms.size() - c2 != 3) return false;
  for (std::size_t i = 0; i < hms.size(); ++i)
    if (i != c1 && i != c2 && !std::isdigit(static_cast<unsigned char>(hms[i]))) return false;
  return hms[c1 + 1] < '6' && hms[c2 + 1] < '6';
}

/// The #SBATCH lines every script shares, then the stage's own.
std::string header(const StudyOptions& opt, const StudyBatch& b, const std::string& stage,
                   const std::vector<std::string>& own, const std::string& output) {
  std::string h = "#SBATCH --job-name=" + job_name(b.study_name, stage) + "\n";
  for (const std::string& line : own) h += "#SBATCH " + line + "\n";
  if (!opt.time_limit.empty()) h += "#SBATCH --time=" + opt.time_limit + "\n";
  if (!opt.partition.empty()) h += "#SBATCH --partition=" + opt.partition + "\n";
  // SLURM does not create this folder; write_study_batch does.
  return h + "#SBATCH --output=" + b.out_dir + "/batch/logs/" + output + "\n";
}

/// The array task's line of an index file, or an exit naming the file.
std::string read_line(const std::string& file) {
  return ": \"${SLURM_ARRAY_TASK_ID:?not an array task: submit it with sbatch, or set SLURM_ARRAY_TASK_ID}\"\n"
         "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$OUT/batch/" + file + "\")\n"
         "[ -n \"$line\" ] || { echo \"" + file + " has no line for task $SLURM_ARRAY_TASK_ID\" >&2; exit 1; }\n";
}

std::string beds_script(const StudyOptions& opt, const StudyBatch& b, const std::string& sim) {
  return "#!/bin/bash\n"
         "# The beds of study " + b.study_name + ": one SLURM array task per line of beds.txt\n"
         "# (task i: line i+1), each `malt-sim prepare` of OUT/beds/<bed>/scene.toml on the\n"
         "# task's CPUs (OpenMP threads; our engine prepares every bed, LIGGGHTS reads it\n"
         "# through --bed). A bed already prepared (bed.bin) exits 0 at once, so the\n"
         "# array can be submitted again after a failure. Written by malt-sim study --batch\n"
         "# slurm (docs/study-cluster.md); submit.sh submits it.\n" +
         header(opt, b, "beds",
                {"--array=0-" + std::to_string(b.beds.size() - 1), "--ntasks=1",
                 "--cpus-per-task=" + std::to_string(opt.cpus_per_bed)},
                "beds-%A_%a.out") +
         "set -euo pipefail\n"
         "SIM=" + quoted(sim) + "\n"
         "OUT=" + quoted(b.out_dir) + "\n" + read_line("beds.txt") +
         "bed=$line\n"
         "dir=\"$OUT/beds/$bed\"\n"
         "if [ -f \"$dir/bed.bin\" ]; then echo \"bed $bed: prepared already\"; exit 0; fi\n"
         "echo \"bed $bed: preparing on ${SLURM_CPUS_PER_TASK:-" + std::to_string(opt.cpus_per_bed) +
         "} threads; its log: $dir/log.txt\"\n"
         "rc=0\n"
         "\"$SIM\" prepare \"$dir/scene.toml\" --out \"$dir\" --quiet --threads \"${SLURM_CPUS_PER_TASK:-" +
         std::to_string(opt.cpus_per_bed) + "}\" >> \"$dir/log.txt\" 2>&1 || rc=$?\n"
         "echo \"bed $bed: malt-sim prepare exit $rc\"\n"
         "exit $rc\n";
}

std::string runs_script(const StudyOptions& opt, const StudyBatch& b, const std::string& sim, std::size_t count) {
  return "#!/bin/bash\n"
         "# The LIGGGHTS conditions of study " + b.study_name + ": one SLURM array task per line\n"
         "# of runs.txt (task i: line i+1, \"<condition> <bed>\"), each `malt-sim run --engine\n"
         "# liggghts` on --ntasks MPI ranks, on the bed beds.sbatch prepared. A condition\n"
         "# whose run.json says complete exits 0 at once (malt-sim run writes run.json last,\n"
         "# after run.lcm, and removes it when it starts); one an earlier task left with\n"
         "# restart files resumes from them (run --resume), falling back to its scene if\n"
         "# that fails; any other starts from its scene. Written by malt-sim study --batch\n"
         "# slurm (docs/study-cluster.md); submit.sh submits it after the beds.\n" +
         header(opt, b, "runs",
                {"--array=0-" + std::to_string(count - 1), "--ntasks=" + std::to_string(opt.ranks),
                 "--cpus-per-task=1"},
                "runs-%A_%a.out") +
         "set -euo pipefail\n"
         "SIM=" + quoted(sim) + "\n"
         "OUT=" + quoted(b.out_dir) + "\n" + read_line("runs.txt") +
         "read -r label bed <<< \"$line\"\n"
         "dir=\"$OUT/runs/$label\"\n"
         "if grep -qs '\"status\": \"complete\"' \"$dir/run.json\"; then\n"
         "  echo \"$label: complete already\"\n"
         "  exit 0\n"
         "fi\n"
         "[ -f \"$OUT/beds/$bed/bed.bin\" ] || { echo \"$label: its bed $bed is not prepared (beds.sbatch)\" >&2; "
         "exit 1; }\n"
         "echo \"$label: LIGGGHTS on ${SLURM_NTASKS:-" + std::to_string(opt.ranks) +
         "} ranks; its log: $dir/log.txt\"\n"
         "# malt-sim starts mpirun itself (from PATH): inside the allocation Open MPI's\n"
         "# mpirun takes the nodes and slots from SLURM's environment, so no hostfile is\n"
         "# needed. Sites that launch MPI programs with srun only (srun --mpi=pmix\n"
         "# liggghts ...) run the deck by hand instead: malt-sim-deck, srun, then malt-sim\n"
         "# import-liggghts (docs/simulator.md, \"The manual path\").\n"
         "ranks=${SLURM_NTASKS:-" + std::to_string(opt.ranks) + "}\n"
         "rc=1\n"
         "if ls \"$dir\"/restart.* > /dev/null 2>&1; then\n"
         "  rc=0\n"
         "  \"$SIM\" run --resume \"$dir\" --quiet --ranks \"$ranks\"" + words(liggghts_run_arguments(opt)) +
         " >> \"$dir/log.txt\" 2>&1 || rc=$?\n"
         "fi\n"
         "# 1: no restart file, or the resume failed (an interrupted one, 3, is left for the next task).\n"
         "if [ \"$rc\" = 1 ]; then\n"
         "  rc=0\n"
         "  \"$SIM\" run \"$dir/scene.toml\" --bed \"$OUT/beds/$bed/bed.bin\" --out \"$dir\" --quiet --ranks \"$ranks\"" +
         words(liggghts_run_arguments(opt)) + " >> \"$dir/log.txt\" 2>&1 || rc=$?\n"
         "fi\n"
         "echo \"$label: malt-sim run --engine liggghts exit $rc\"\n"
         "exit $rc\n";
}

/// The study command itself, as given but for --batch and its options: on
/// a folder whose LIGGGHTS conditions are complete it runs what is left
/// (the conditions on our engine) and rebuilds study.lcm.
std::vector<std::string> study_command(const StudyOptions& opt, const StudyBatch& b, const std::string& sim) {
  std::vector<std::string> a = {sim, "study", absolute_directory(opt.study_path), "--out", b.out_dir};
  for (const std::string& s : opt.selects) a.insert(a.end(), {"--select", s});
  for (const std::string& s : opt.liggghts_selects) a.insert(a.end(), {"--liggghts-select", s});
  if (opt.liggghts_selects.empty()) a.insert(a.end(), {"--engine", "liggghts"});
  a.insert(a.end(), {"--ranks", std::to_string(opt.ranks)});
  if (opt.threads_per_job != 1) a.insert(a.end(), {"--threads-per-job", std::to_string(opt.threads_per_job)});
  const std::vector<std::string> pass = liggghts_run_arguments(opt);
  a.insert(a.end(), pass.begin() + 2, pass.end());  // without its --engine liggghts
  return a;
}

std::string merge_script(const StudyOptions& opt, const StudyBatch& b, const std::string& sim, bool ours) {
  const int cpus = ours ? opt.cpus_per_bed : 1;
  return "#!/bin/bash\n"
         "# The end of study " + b.study_name + ": the study command again, on the same folder.\n"
         "# Every LIGGGHTS condition is complete by now (submit.sh starts this job after\n"
         "# every runs.sbatch task succeeded), so it skips them" +
         (ours ? ", runs the conditions left\n# on our engine here, on this job's CPUs,"
               : ",") +
         " and rebuilds study.lcm,\n"
         "# study.json and conditions.csv from the finished runs. Written by malt-sim study\n"
         "# --batch slurm (docs/study-cluster.md).\n" +
         header(opt, b, "merge", {"--ntasks=1", "--cpus-per-task=" + std::to_string(cpus)}, "merge-%j.out") +
         "set -euo pipefail\n"
         "exec" + words(study_command(opt, b, sim)) + " --jobs \"${SLURM_CPUS_PER_TASK:-" + std::to_string(cpus) +
         "}\" --quiet\n";
}

std::string submit_script(const StudyBatch& b) {
  return "#!/bin/bash\n"
         "# Submits study " + b.study_name + " to SLURM: the beds, the LIGGGHTS conditions once\n"
         "# every bed task succeeded, the merge once every condition did (afterok; a\n"
         "# failure cancels what waits on it). Run it on a login node, from anywhere:\n"
         "# every path is absolute. Submitting again after a failure redoes only what is\n"
         "# not finished (each task of a finished bed or condition exits 0 at once).\n"
         "# Written by malt-sim study --batch slurm (docs/study-cluster.md).\n"
         "set -euo pipefail\n"
         "OUT=" + quoted(b.out_dir) + "\n"
         "B=\"$OUT/batch\"\n"
         "# sbatch --parsable prints \"jobid[;cluster]\".\n"
         "submit() { local id; id=$(sbatch --parsable \"$@\"); echo \"${id%%;*}\"; }\n"
         "beds=$(submit \"$B/beds.sbatch\")\n"
         "runs=$(submit --dependency=afterok:\"$beds\" --kill-on-invalid-dep=yes \"$B/runs.sbatch\")\n"
         "merge=$(submit --dependency=afterok:\"$runs\" --kill-on-invalid-dep=yes \"$B/merge.sbatch\")\n"
         "echo \"submitted study " + b.study_name + ": beds job $beds, runs job $runs, merge job $merge\"\n"
         "cat <<EOF\n"
         "each task's output: $B/logs/; each bed's and condition's own log: log.txt in its folder.\n"
         "When the merge job has ended, $OUT/study.lcm holds every run and conditions.csv\n"
         "each condition's status and engine. After a failure (the jobs after it are cancelled),\n"
         "read the failed task's log, then run this script again.\n"
         "EOF\n";
}

}  // namespace

std::string batch_option_error(const StudyOptions& opt) {
  if (opt.batch != "slurm") return "--batch must be slurm (got " + opt.batch + ")";
  if (opt.cpus_per_bed < 1) return "--cpus-per-bed must be at least 1";
  if (!opt.time_limit.empty() && !is_time_limit(opt.time_limit))
    return "--time-limit " + opt.time_limit + ": must be HH:MM:SS or D-HH:MM:SS";
  for (char c : opt.partition)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' && c != ',')
      return "--partition " + opt.partition + ": a partition name (letters, digits, - _ . and , between names)";
  return "";
}

bool write_study_batch(const StudyOptions& opt, const StudyBatch& b, std::string& error) {
  std::string beds_txt, runs_txt;
  for (const std::string& bed : b.beds) beds_txt += bed + "\n";
  std::size_t ours = 0, count = 0, liggghts = 0;
  for (const BatchCondition& r : b.runs) {
    liggghts += r.liggghts ? 1 : 0;
    // A complete run is never handed to an array task: one our engine
    // finished has no run.json, and the task's check would miss it.
    if (r.complete) continue;
    if (!r.liggghts) {
      ++ours;
      continue;
    }
    runs_txt += r.label + " " + r.bed + "\n";
    ++count;
  }
  if (count == 0) {
    error = liggghts == 0 ? "--batch: no condition goes to LIGGGHTS (the batch's array job would be empty)"
                          : "--batch: every LIGGGHTS condition in " + b.out_dir + " is complete already; run the "
                            "same malt-sim study command without --batch to run the rest and merge";
    return false;
  }
  // The scripts are run on other machines: this binary by its real path,
  // not a symlink or a build folder's relative name.
  std::error_code ec;
  const std::string sim = std::filesystem::canonical("/proc/self/exe", ec).string();
  if (ec) {
    error = "/proc/self/exe: " + ec.message();
    return false;
  }
  const std::string dir = b.out_dir + "/batch";
  const bool ok = ensure_directory(dir + "/logs", error) && write_file_atomically(dir + "/beds.txt", beds_txt, error) &&
                  write_file_atomically(dir + "/runs.txt", runs_txt, error) &&
                  write_file_atomically(dir + "/beds.sbatch", beds_script(opt, b, sim), error) &&
                  write_file_atomically(dir + "/runs.sbatch", runs_script(opt, b, sim, count), error) &&
                  write_file_atomically(dir + "/merge.sbatch", merge_script(opt, b, sim, ours > 0), error) &&
                  write_file_atomically(dir + "/submit.sh", submit_script(b), error);
  if (!ok) return false;
  namespace fs = std::filesystem;
  fs::permissions(dir + "/submit.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  std::printf("wrote %s/: beds.sbatch (%zu bed tasks), runs.sbatch (%zu LIGGGHTS conditions on %d rank(s) each), "
              "merge.sbatch%s, beds.txt, runs.txt\nsubmit them with: bash %s/submit.sh\n",
              dir.c_str(), b.beds.size(), count, opt.ranks,
              ours > 0 ? (" (which also runs the " + std::to_string(ours) + " condition(s) on malt-sim)").c_str() : "",
              dir.c_str());
  return true;
}

}  // namespace malt::sim
