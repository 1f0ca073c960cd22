#!/bin/sh
# /init of the canvm guest (busybox sh, PID 1). Copied into the initramfs by
# run_in_guest.sh. It sets up a minimal system with a vcan0 interface, runs
# /canvm/guest.sh, sends everything back over the second serial port and
# powers off.
#
# Protocol on ttyS1, parsed by run_in_guest.sh. Each block is gzip'd (the
# emulated UART moves only ~200 KB/s, and logs compress 5-10x) and base64'd
# (so binary data survives the line):
#   ===CANVM-BEGIN stdout===        guest script's stdout
#   ===CANVM-BEGIN stderr===        guest script's stderr
#   ===CANVM-BEGIN file REL===      /results/REL
#   ===CANVM-END===                 closes each block above
#   ===CANVM-EXIT RC===             last line; "RC timeout" if the guest
#                                   script ran past canvm_timeout
# ttyS0 (the console) only gets progress lines and kernel messages.

export PATH=/usr/local/bin:/usr/local/sbin:/usr/bin:/usr/sbin:/bin:/sbin
export HOME=/root TMPDIR=/tmp

say() { echo "canvm: $*"; }

# If anything below goes wrong, still power off: a hung guest would only be
# noticed when the host's timeout fires.
die() { say "FATAL: $*"; echo "===CANVM-EXIT 255 setup-failed: $*===" > /dev/ttyS1; poweroff -f; }

# The kernel does not mount anything for an initramfs /init.
mount -t proc proc /proc || die "mount /proc"
mount -t sysfs sysfs /sys || die "mount /sys"
mount -t devtmpfs devtmpfs /dev || die "mount /dev"
mkdir -p /dev/pts /dev/shm /tmp /results /root
mount -t devpts devpts /dev/pts
mount -t tmpfs tmpfs /dev/shm  # shm_open()/sem_open() need it

# Settings generated on the host: CANVM_MODULES (in dependency order) in
# base.env, LD_LIBRARY_PATH in env. canvm_timeout comes from the kernel
# command line, which hands unknown name=value words to init as environment
# variables.
# shellcheck source=/dev/null
. /canvm/base.env
# shellcheck source=/dev/null
. /canvm/env
guest_timeout=${canvm_timeout:-60}

for m in $CANVM_MODULES; do
  insmod "/lib/modules/$m" || die "insmod $m"
done

ip link set lo up  # loopback, e.g. for UDP multicast transports
ip link add dev vcan0 type vcan || die "ip link add vcan0"
ip link set up vcan0 || die "ip link set up vcan0"

# Raw mode: no \n -> \r\n translation or echo on the results line.
exec 3> /dev/ttyS1 || die "open ttyS1"
stty -F /dev/ttyS1 raw -echo 115200

say "running guest script (limit ${guest_timeout}s)"
mkdir -p /tmp/canvm
cd /root || die "cd /root"
sh /canvm/guest.sh > /tmp/canvm/stdout 2> /tmp/canvm/stderr < /dev/null &
script_pid=$!
# Guest-side watchdog, shorter than the host's qemu timeout: when the script
# hangs we still get its output and /results back, not just a dead VM.
( sleep "$guest_timeout"; : > /tmp/canvm/timed_out; kill -TERM "$script_pid"
  sleep 2; kill -KILL "$script_pid" ) 2> /dev/null &
watchdog_pid=$!
wait "$script_pid"
rc=$?
kill "$watchdog_pid" 2> /dev/null
status=$rc
[ -e /tmp/canvm/timed_out ] && status="$rc timeout"
say "guest script finished: $status"

emit() {  # emit TAG FILE
  echo "===CANVM-BEGIN $1==="
  gzip -c "$2" | base64
  echo "===CANVM-END==="
}
# Names with whitespace would break the framing: skip them, and say so on
# the guest script's stderr, where the person running the test will look.
(cd /results && find . -type f) | sed 's|^\./||' > /tmp/canvm/results.list
grep '[[:space:]]' /tmp/canvm/results.list |
  sed 's|^|canvm: not returned (whitespace in name): /results/|' >> /tmp/canvm/stderr
{
  emit stdout /tmp/canvm/stdout
  emit stderr /tmp/canvm/stderr
  grep -v '[[:space:]]' /tmp/canvm/results.list | while read -r rel; do
    emit "file $rel" "/results/$rel"
  done
  echo "===CANVM-EXIT $status==="
} >&3
# Closing the last descriptor of the tty waits until the UART has sent
# everything; powering off before that could lose the end of the results.
exec 3>&-
say "powering off"
poweroff -f
