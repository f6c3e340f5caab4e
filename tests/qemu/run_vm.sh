#!/usr/bin/env bash
# The SocketCAN VM test's host side: fetch Debian's kernel (cached in WORK_DIR/cache), build the
# initramfs, boot it under qemu-system-x86_64 with software emulation (TCG, no KVM, no network
# device) and write the serial console to SERIAL_LOG. The evaluation (qemu_socketcan_vm_test)
# reads that log.
#
# usage: run_vm.sh WORK_DIR LIFTSIM SCENARIO SERIAL_LOG [TIMEOUT_S]
# environment: LIFTSIM_VM_ENV="KEY=VALUE ..." is passed to the guest's init (and so drive.sh)
# on the kernel command line, e.g. LIFTSIM_VM_ENV="DRIVE_WITH=cansend LIFTSIM_RATE=500".
set -euo pipefail
work=${1:?usage: run_vm.sh WORK_DIR LIFTSIM SCENARIO SERIAL_LOG [TIMEOUT_S]}
liftsim=${2:?}
scenario=${3:?}
serial=${4:?}
timeout_s=${5:-420}
here=$(cd "$(dirname "$0")" && pwd)

say() { printf 'run_vm: %s\n' "$*" >&2; }
fail() { printf 'run_vm: FAILED: %s\n' "$*" >&2; exit 1; }

command -v qemu-system-x86_64 >/dev/null || fail "qemu-system-x86_64 not found (Debian package qemu-system-x86; scripts/setup installs it)"
mkdir -p "$work"

t0=$(date +%s)
kernel_dir=$("$here/fetch_kernel.sh" "$work/cache")
vmlinuz=$(ls -1 "$kernel_dir"/boot/vmlinuz-* | head -n 1)
say "kernel $(basename "$vmlinuz") ($(( $(date +%s) - t0 )) s)"

t1=$(date +%s)
initrd=$("$here/build_initramfs.sh" "$kernel_dir" "$liftsim" "$scenario" "$work/initramfs.cpio.gz")
say "initramfs $(du -h "$initrd" | cut -f1) ($(( $(date +%s) - t1 )) s)"

rm -f "$serial"
t2=$(date +%s)
status=0
# -nodefaults: no VGA, NIC, floppy or CD-ROM; -nic none: no network at all (the network rule);
# the serial console goes to a file. -smp 2 runs the guest on two TCG threads. tsc=reliable
# gives the guest the TSC clock source (clock_gettime without an emulated HPET read) and
# mitigations=off spares the emulated page-table switches on every system call: a throwaway
# guest without a network, and the loop keeps real time more easily.
timeout --kill-after=10 "$timeout_s" qemu-system-x86_64 \
  -accel tcg -machine pc -cpu max -smp 2 -m 1024 \
  -nodefaults -no-user-config -nographic -monitor none -nic none -no-reboot \
  -serial "file:$serial" \
  -kernel "$vmlinuz" -initrd "$initrd" \
  -append "console=ttyS0 panic=-1 quiet tsc=reliable mitigations=off ${LIFTSIM_VM_ENV:-}" </dev/null >&2 || status=$?
say "qemu exited with $status after $(( $(date +%s) - t2 )) s"
[ "$status" -ne 124 ] || fail "the VM did not power off within $timeout_s s"
exit "$status"
