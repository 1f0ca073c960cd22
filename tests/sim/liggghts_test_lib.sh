# Sourced by the LIGGGHTS test scripts (tests/sim/liggghts_*.sh,
# study_batch_cli.sh): a scratch folder removed at exit, fail(), the skip
# (exit 77) when a program is missing, and mpirun's arguments here.

fail() { echo "FAIL: $*" >&2; exit 1; }

# skip_unless PROGRAM...: exit 77 (ctest's SKIP_RETURN_CODE) if one is missing.
skip_unless() {
  local p
  for p in "$@"; do
    command -v "$p" >/dev/null 2>&1 || { echo "$p not installed (apt-get install liggghts openmpi-bin): skipped"; exit 77; }
  done
}

# scratch NAME: T, a fresh folder (removed at exit), made the working one;
# mpi_args, the --mpirun-arg options this machine needs (Open MPI refuses
# root without --allow-run-as-root; --oversubscribe: more ranks than cores).
scratch() {
  T=$(mktemp -d "${TMPDIR:-/tmp}/malt-$1.XXXXXX")
  trap 'rm -rf "$T"' EXIT
  cd "$T"
  mpi_args=(--mpirun-arg=--oversubscribe)
  [ "$(id -u)" != 0 ] || mpi_args+=(--mpirun-arg=--allow-run-as-root)
}
