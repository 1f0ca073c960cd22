#!/usr/bin/env bash
# Run a shell script inside a throw-away qemu guest that has real SocketCAN
# (a vcan0 interface), and bring its output, exit code and /results back.
#
# Why a VM: the host kernel has no AF_CAN (socket(PF_CAN, ...) fails with
# EAFNOSUPPORT and vcan links are refused), so tests that need a CAN socket
# run under a stock Debian kernel in qemu. See docs/socketcan-vm.md.
#
# Usage:
#   run_in_guest.sh --guest-script FILE [--binary PATH]... [--file SRC:DEST]...
#                   [--module NAME]... [--results-dir DIR] [--timeout SECONDS]
#                   [--verbose]
#
# Exit status: the guest script's exit status; 124 when the guest script or
# the VM ran past --timeout; 125 for harness errors (bad arguments, missing
# tools, no exit marker from the guest).
#
# Environment:
#   CANVM_CACHE_DIR  cache folder (default: <repo>/build/canvm)
#   CANVM_KERNEL     bzImage to boot (default: newest /boot/vmlinuz-*)
#   CANVM_BOOT       pvh (default, falls back to bzimage) or bzimage
#   CANVM_APPEND     extra kernel command line words (e.g. loglevel=7)
#   CANVM_KEEP       the per-run work dir (console log, raw results) is kept
#                    when the run fails; CANVM_KEEP=1 keeps it always, =0 never
#   CANVM_VERBOSE=1  same as --verbose
#   CANVM_MEMORY     guest RAM (default 768M): the initramfs is unpacked into
#                    it, and a sanitizer build's programs are ~90 MB each
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
cache=${CANVM_CACHE_DIR:-$repo/build/canvm}

# Exit codes reserved by the harness (see the header).
readonly RC_TIMEOUT=124 RC_HARNESS=125

t0=$(date +%s.%N)  # for --verbose timings
die() { echo "run_in_guest: error: $*" >&2; exit "$RC_HARNESS"; }
log() { if [[ $verbose == 1 ]]; then echo "run_in_guest: $*" >&2; fi; }

usage() {  # usage [RC] - print the Usage block of this header
  sed -n '/^# Usage:/,/^# Exit status/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//' >&2
  exit "${1:-$RC_HARNESS}"
}

# ---------------------------------------------------------------- arguments
guest_script="" results_dir="" timeout_s=120 verbose=${CANVM_VERBOSE:-0}
binaries=() files=() extra_modules=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --guest-script) guest_script=${2:?}; shift 2 ;;
    --binary) binaries+=("${2:?}"); shift 2 ;;
    --file) files+=("${2:?}"); shift 2 ;;
    --module) extra_modules+=("${2:?}"); shift 2 ;;
    --results-dir) results_dir=${2:?}; shift 2 ;;
    --timeout) timeout_s=${2:?}; shift 2 ;;
    -v|--verbose) verbose=1; shift ;;
    -h|--help) usage 0 ;;
    *) echo "run_in_guest: unknown argument: $1" >&2; usage ;;
  esac
done
[[ -n $guest_script ]] || { echo "run_in_guest: --guest-script is required" >&2; usage; }
[[ -f $guest_script ]] || die "guest script not found: $guest_script"
[[ $timeout_s =~ ^[0-9]+$ && $timeout_s -ge 5 ]] || die "--timeout must be an integer >= 5 (got '$timeout_s')"

for tool in qemu-system-x86_64 busybox python3 timeout ldd base64 gzip \
            cansend candump canplayer cangen; do
  command -v "$tool" > /dev/null || die "'$tool' not found; run scripts/setup.sh (qemu-system-x86, busybox-static, can-utils)"
done

# ------------------------------------------------------------------ kernel
if [[ -n ${CANVM_KERNEL:-} ]]; then
  bzimage=$CANVM_KERNEL
else
  # shellcheck disable=SC2012  # kernel file names are plain
  bzimage=$(ls /boot/vmlinuz-* 2> /dev/null | sort -V | tail -n 1 || true)
fi
[[ -n $bzimage && -r $bzimage ]] || die "no readable kernel (/boot/vmlinuz-*); install linux-image-amd64"
kver=${bzimage##*/vmlinuz-}
moddir=/lib/modules/$kver
[[ -f $moddir/modules.dep ]] || die "no $moddir/modules.dep for kernel $bzimage"

mkdir -p "$cache"
work=$(mktemp -d "${TMPDIR:-/tmp}/canvm.XXXXXX")
keep_work=${CANVM_KEEP:-}
cleanup() {  # the EXIT trap
  # shellcheck disable=SC2317  # only called through the trap
  if [[ $keep_work == 1 ]]; then echo "run_in_guest: work dir kept: $work" >&2; else rm -rf "$work"; fi
}
trap cleanup EXIT
# qemu splits -serial/-initrd arguments at commas.
[[ $work != *,* && $cache != *,* ]] || die "paths with commas confuse qemu: $work / $cache"

# Boot the extracted ELF vmlinux via PVH when possible: it skips the in-guest
# xz decompression, which under emulation is about half the boot time.
kernel=$bzimage
if [[ ${CANVM_BOOT:-pvh} == pvh ]]; then
  bz_sum=$(sha256sum "$bzimage" | cut -c1-12)
  vmlinux=$cache/vmlinux-$kver-$bz_sum
  if [[ ! -f $vmlinux && ! -f $vmlinux.failed ]]; then
    log "extracting $vmlinux"
    if ! python3 "$here/extract_vmlinux.py" "$bzimage" "$vmlinux" 2> "$work/extract.err"; then
      echo "run_in_guest: warning: cannot extract vmlinux ($(cat "$work/extract.err")); booting the bzImage" >&2
      : > "$vmlinux.failed"  # remember, so later runs do not retry
    fi
  fi
  [[ -f $vmlinux ]] && kernel=$vmlinux
fi

# ------------------------------------------------------ initramfs spec files
# Two layers, concatenated (the kernel unpacks each gzip'd cpio in turn):
#  base:    busybox, kernel modules, can-utils, /init - changes rarely;
#  payload: guest script, --binary, --file - changes on every rebuild.
# Each layer is cached under its own key, so a new test binary does not
# recompress busybox and libc.
spec=""  # the spec file add_* write to
libdirs=()

add() {  # add KIND PATH ARGS... - one spec line; paths must not contain whitespace
  local arg
  for arg in "$@"; do
    [[ $arg != *[[:space:]]* && -n $arg ]] || die "path with whitespace or empty: '$arg'"
  done
  echo "$*" >> "$spec"
}

declare -A lib_seen=()  # libraries already in some layer (libc: once)
elfs=()                  # programs of the current layer, for add_libs
add_elf() {  # add_elf GUEST_PATH HOST_PATH - the program now, libraries later
  add file "$1" 0755 "$(readlink -f "$2")"
  elfs+=("$2")
}
add_libs() {  # add_libs - the shared libraries and loader ldd lists for $elfs
  # One ldd call for all programs: each call costs a fork of a shell script.
  [[ ${#elfs[@]} -gt 0 ]] || return 0
  local line path current=${elfs[0]}
  while read -r line; do
    case $line in
      /*:) current=${line%:}; continue ;;  # "FILE:" header (several files)
      *"not found"*) die "$current needs a library the host lacks: $line" ;;
      *"=> /"*" (0x"*) path=${line#*=> }; path=${path%% (0x*} ;;
      /*" (0x"*) path=${line%% (0x*} ;;  # the dynamic loader
      *) continue ;;  # linux-vdso, "not a dynamic executable"
    esac
    [[ -z ${lib_seen[$path]:-} ]] || continue
    lib_seen[$path]=1
    # Same path in the guest as ldd found on the host, with symlinks
    # resolved (the host's /lib is a symlink, the guest's is a directory).
    add file "$path" 0755 "$(readlink -f "$path")"
    libdirs+=("${path%/*}")
  done < <(ldd "${elfs[@]}" 2> /dev/null || true)
  elfs=()
}

# -- base layer
spec=$work/base.spec
: > "$spec"
busybox=$(command -v busybox)
add_elf /bin/busybox "$busybox"
while read -r applet; do
  [[ $applet == bin/busybox ]] || add slink "/$applet" /bin/busybox
done < <("$busybox" --list-full)
add nod /dev/console 0600 c 5 1  # init has no stdio without it
for d in /proc /sys /dev /tmp /results /root /canvm; do add dir "$d" 0755; done
for tool in cansend candump canplayer cangen; do
  add_elf "/usr/bin/$tool" "$(command -v "$tool")"
done
add_libs
add file /init 0755 "$here/init.sh"

# Kernel modules, following modules.dep so each lands after its dependencies
# (vcan needs can-dev, can-raw needs can). Compressed modules are unpacked on
# the host because busybox insmod only takes plain .ko files.
declare -A mod_seen=()
mod_order=()
find_module() {  # find_module NAME - modules.dep path of NAME ('-' == '_')
  awk -F: -v n="${1//-/_}" '{
    b = $1; sub(/.*\//, "", b); sub(/\.ko(\.(xz|zst|gz))?$/, "", b); gsub(/-/, "_", b)
    if (b == n) { print $1; exit } }' "$moddir/modules.dep"
}
visit_module() {  # visit_module RELPATH - depth-first, dependencies first
  local rel=$1 dep
  [[ -z ${mod_seen[$rel]:-} ]] || return 0
  mod_seen[$rel]=1
  # shellcheck disable=SC2013  # the dependencies are one space-separated line
  for dep in $(awk -F: -v m="$rel" '$1 == m { print $2; exit }' "$moddir/modules.dep"); do
    visit_module "$dep"
  done
  mod_order+=("$rel")
}
for name in vcan can-raw "${extra_modules[@]}"; do
  rel=$(find_module "$name")
  [[ -n $rel ]] || die "kernel module '$name' not in $moddir/modules.dep"
  visit_module "$rel"
done
mkdir -p "$work/mod"
guest_modules=()
for rel in "${mod_order[@]}"; do
  src=$moddir/$rel base=${rel##*/}
  case $base in
    *.ko.xz) base=${base%.xz}; xz -dc "$src" > "$work/mod/$base"; src=$work/mod/$base ;;
    *.ko.zst) base=${base%.zst}; zstd -qdc "$src" > "$work/mod/$base"; src=$work/mod/$base ;;
    *.ko.gz) base=${base%.gz}; gzip -dc "$src" > "$work/mod/$base"; src=$work/mod/$base ;;
  esac
  add file "/lib/modules/$base" 0644 "$src"
  guest_modules+=("$base")
done
echo "CANVM_MODULES='${guest_modules[*]}'" > "$work/base.env"
add file /canvm/base.env 0644 "$work/base.env"

# -- payload layer
spec=$work/payload.spec
: > "$spec"
add file /canvm/guest.sh 0755 "$(readlink -f "$guest_script")"
for bin in "${binaries[@]}"; do
  [[ -f $bin && -x $bin ]] || die "--binary is not an executable file: $bin"
  add_elf "/usr/local/bin/${bin##*/}" "$bin"
done
add_libs
for spec_arg in "${files[@]}"; do
  [[ $spec_arg == *:/* ]] || die "--file wants SRC:/ABSOLUTE/DEST, got '$spec_arg'"
  src=${spec_arg%%:/*} dest=/${spec_arg#*:/}
  [[ $src == / ]] || src=${src%/}
  if [[ -d $src ]]; then  # a directory: copy its tree under DEST
    while IFS= read -r -d '' f; do
      add file "$dest/${f#"$src"/}" "$(stat -c %a "$f")" "$(readlink -f "$f")"
    done < <(find "$src" -type f -print0)
  elif [[ -f $src ]]; then
    [[ $dest == */ ]] && dest=$dest${src##*/}
    add file "$dest" "$(stat -c %a "$src")" "$(readlink -f "$src")"
  else
    die "--file source not found: $src"
  fi
done
# No ld.so.cache in the guest, so list every directory a library came from.
ld_path=$(printf '%s\n' "${libdirs[@]}" | awk '!seen[$0]++' | paste -sd: -)
echo "export LD_LIBRARY_PATH='$ld_path'" > "$work/payload.env"
add file /canvm/env 0644 "$work/payload.env"

# --------------------------------------------------------- build or reuse
layer_key() {  # layer_key SPEC - hash of the spec with each source path
  # replaced by its content hash (generated files live in a fresh temp dir
  # each run), plus the archive writer itself.
  { sha256sum < "$here/mkinitramfs.py"
    awk '{ if ($1 == "file") $4 = ""; print }' "$1"
    awk '$1 == "file" { print $4 }' "$1" | xargs -r -d '\n' sha256sum | cut -d' ' -f1
  } | sha256sum | cut -c1-20
}
build_layer() {  # build_layer NAME SPEC - prints the archive path
  local out
  out=$cache/$1-$(layer_key "$2").cpio.gz
  if [[ -f $out ]]; then
    log "cache hit: $out"
    touch "$out"  # most recently used, for pruning
  else
    log "building $out"
    python3 "$here/mkinitramfs.py" "$2" "$out"
  fi
  echo "$out"
}
base_img=$(build_layer base "$work/base.spec")
payload_img=$(build_layer payload "$work/payload.spec")
initrd=$cache/initrd-$(basename "$base_img" .cpio.gz | cut -d- -f2)-$(basename "$payload_img" .cpio.gz | cut -d- -f2).img
if [[ ! -f $initrd ]]; then
  cat "$base_img" "$payload_img" > "$initrd.tmp.$$"
  mv -f "$initrd.tmp.$$" "$initrd"
fi
touch "$initrd"
# Payloads and initrds pile up with every new test binary: keep the newest.
prune() {  # prune GLOB KEEP
  # shellcheck disable=SC2012,SC2086  # our own plain names; GLOB must expand
  ls -t "$cache"/$1 2> /dev/null | tail -n +$(($2 + 1)) | xargs -r rm -f
}
prune 'payload-*.cpio.gz' 32
prune 'initrd-*.img' 32
prune 'base-*.cpio.gz' 4
t1=$(date +%s.%N)
log "kernel and initramfs ready after $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }') s: $initrd ($(stat -c %s "$initrd") bytes)"

# ------------------------------------------------------------------- boot
# The guest script gets a shorter limit than qemu so that a hanging script
# still returns its output; the difference covers boot and result transfer.
margin=$((timeout_s / 2 < 20 ? timeout_s / 2 : 20))
guest_timeout=$((timeout_s - margin))
log "booting $kernel (guest script limit ${guest_timeout}s, VM limit ${timeout_s}s)"
qemu_rc=0
timeout --kill-after=5 "$timeout_s" \
  qemu-system-x86_64 -accel tcg -machine q35 -m "${CANVM_MEMORY:-768M}" -smp 1 \
    -nodefaults -nographic -no-reboot -net none \
    -kernel "$kernel" -initrd "$initrd" \
    -append "console=ttyS0 panic=-1 quiet canvm_timeout=$guest_timeout ${CANVM_APPEND:-}" \
    -serial "file:$work/console.log" -serial "file:$work/results.raw" \
    < /dev/null > "$work/qemu.out" 2>&1 || qemu_rc=$?
t2=$(date +%s.%N)
log "qemu exited with $qemu_rc after $(awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.2f", b - a }') s"

show_console() {
  echo "---- last 40 lines of the guest console ($work/console.log) ----" >&2
  # Strip the terminal escapes SeaBIOS prints, they garble a CI log.
  tail -n 40 "$work/console.log" 2> /dev/null | sed 's/\x1b\[[0-9;?]*[a-zA-Z]//g; s/\x1bc//g' >&2 || true
  if [[ -s $work/qemu.out ]]; then
    echo "---- qemu output ----" >&2
    cat "$work/qemu.out" >&2
  fi
  echo "----" >&2
}
fail() {  # fail RC MESSAGE - report, keep the work dir, exit
  echo "run_in_guest: $2" >&2
  [[ $keep_work == 0 ]] || keep_work=1  # CANVM_KEEP=0: expected failures
  show_console
  exit "$1"
}

if [[ $qemu_rc == 124 || $qemu_rc == 137 ]]; then
  fail "$RC_TIMEOUT" "timeout: the VM did not power off within ${timeout_s}s (guest hung, or boot too slow for --timeout)"
elif [[ $qemu_rc != 0 ]]; then
  fail "$RC_HARNESS" "qemu failed with exit code $qemu_rc"
fi
# The kernel goes on without the payload when it cannot unpack it; the guest
# script then fails for want of its programs, which would hide the cause.
if grep -q "Initramfs unpacking failed" "$work/console.log" 2> /dev/null; then
  fail "$RC_HARNESS" "the guest could not unpack its initramfs ($(du -h "$initrd" | cut -f1) compressed): give it more RAM than ${CANVM_MEMORY:-768M} (CANVM_MEMORY)"
fi
[[ $verbose == 1 ]] && show_console

# ----------------------------------------------------------- unpack results
# Split the framed ttyS1 stream (see init.sh) into numbered base64 files.
frames=$work/frames
mkdir -p "$frames"
touch "$work/results.raw"
awk -v out="$frames" '
  { sub(/\r$/, "") }
  /^===CANVM-BEGIN .*===$/ {
    n++; f = out "/" n ".b64"; printf "" > f
    print substr($0, 16, length($0) - 18) > (out "/" n ".tag"); close(out "/" n ".tag")
    inblock = 1; next }
  /^===CANVM-END===$/ { close(f); inblock = 0; next }
  /^===CANVM-EXIT .*===$/ { print substr($0, 15, length($0) - 17) > (out "/exit"); next }
  inblock { print > f }
' "$work/results.raw"

[[ -f $frames/exit ]] || fail "$RC_HARNESS" "no exit marker from the guest (kernel panic, /init failure, or lost serial output)"
read -r guest_rc guest_note < "$frames/exit" || true
[[ $guest_rc =~ ^[0-9]+$ ]] || fail "$RC_HARNESS" "garbled exit marker: $(cat "$frames/exit")"

decode() {  # decode B64FILE - the block's original bytes on stdout
  base64 -d "$1" | gzip -dc || fail "$RC_HARNESS" "corrupt block from the guest: $1"
}
[[ -n $results_dir ]] && mkdir -p "$results_dir"
for ((i = 1; ; i++)); do  # blocks in the order the guest sent them
  [[ -e $frames/$i.tag ]] || break
  tag=$(< "$frames/$i.tag")
  b64=$frames/$i.b64
  case $tag in
    stdout) decode "$b64" ;;
    stderr) decode "$b64" >&2 ;;
    "file "*)
      rel=${tag#file }
      # The guest is ours, but never let a name escape --results-dir.
      if [[ $rel == /* || /$rel/ == */../* ]]; then
        echo "run_in_guest: warning: ignored result file with unsafe name: $rel" >&2
      elif [[ -n $results_dir ]]; then
        mkdir -p "$(dirname "$results_dir/$rel")"
        decode "$b64" > "$results_dir/$rel"
      fi ;;
    *) echo "run_in_guest: warning: unknown block '$tag' from the guest" >&2 ;;
  esac
done

case $guest_note in
  "") exit "$guest_rc" ;;
  timeout) fail "$RC_TIMEOUT" "the guest script ran past its ${guest_timeout}s limit inside the guest (killed, exit $guest_rc); output above" ;;
  *) fail "$guest_rc" "guest reports: $guest_note" ;;
esac
