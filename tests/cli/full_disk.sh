#!/usr/bin/env bash
# full_disk.sh EVMC SOURCE_DIR WORK TXEMU: every kind of file the command line writes, on a full and then
# on a read-only file system (a small tmpfs mounted here; as root in CI, else in a user namespace).
# Each must exit 3 with the reason in its message, leave the old file byte-identical and leave no
# temporary file behind. Exit 77 (skipped) where no tmpfs can be mounted: the unit test
# AtomicFile.InjectedFullDeviceLeavesTheOldFileIdentical covers the writer there.
set -u
evmc=$1 src=$2 work=$3 txemu=$4
if [ "$(id -u)" -ne 0 ]; then
  if [ -z "${EVMC_FULL_DISK_NS:-}" ] && unshare -rm true 2>/dev/null; then
    EVMC_FULL_DISK_NS=1 exec unshare -rm "$0" "$@"
  fi
fi
rm -rf "$work"; mkdir -p "$work/mnt" "$work/scratch"
mnt=$work/mnt
if ! mount -t tmpfs -o size=256k tmpfs "$mnt" 2>"$work/mount.err"; then
  echo "full_disk.sh: cannot mount a tmpfs: $(cat "$work/mount.err")"; exit 77
fi
trap 'umount -l "$mnt" 2>/dev/null' EXIT

res=$src/resources
measured=$res/measurements/synthetic-force-measurements.csv
cat > "$work/pivot-end.json" <<'JSON'
{"format": "evmc-shape", "version": 1, "cubes": [{"id": 1, "cell": [0, 0, 0]}, {"id": 2, "cell": [0, 1, 0]}]}
JSON

# name | file | arguments (@OUT@ is the output file)
cases=(
  "plan|plan.json|plan --from $res/scripts/pivot.json --to $work/pivot-end.json --time 2 --out @OUT@"
  "sweep csv|sweep.csv|forces sweep --gap 0.5:2:0.5 --current 1.2 --out @OUT@"
  "sweep plot|sweep.png|forces sweep --gap 0.5:2:0.5 --current 1.2 --plot @OUT@"
  "fit json|fit.json|forces calibrate $measured --degree 1 --out @OUT@"
  "fit plot|fit.pdf|forces calibrate $measured --degree 1 --plot @OUT@"
  "force table|table.csv|forces table --gap 0.5:2:0.5 --current 0:1.2:0.6 --out @OUT@"
  "synthetic measurements|synthetic.csv|forces synthesize --out @OUT@"
  "phase-sweep csv|phase.csv|forces phase-sweep --steps 4 --out @OUT@"
  "phase-sweep plot|phase.png|forces phase-sweep --steps 4 --plot @OUT@"
  "C header|schedule.h|export-commands $res/scripts/pivot.json --format c-header --output @OUT@"
  "schedule csv|schedule.csv|export-commands $res/scripts/pivot.json --format csv --output @OUT@"
  "telemetry|telemetry.csv|simulate $res/scripts/pivot.json --out @OUT@"
  "angle plot|angle.png|simulate $res/scripts/pivot.json --plot @OUT@"
  # Written while the run goes: the old log stays until the new one is complete.
  "stream log|link.log|stream --port $work/tx --script $res/scripts/pivot.json --trigger --log @OUT@"
)
if [ -n "${DISPLAY:-}" ]; then
  cases+=("rendered image|view.png|render $res/scripts/pivot.json --size 64x64 --out @OUT@")
elif [ "${CI:-}" = true ]; then
  echo "full_disk.sh: no DISPLAY for 'evmc render' (the test run is under xvfb-run in CI)"; exit 1
fi

failed=0
fail() { echo "FAIL: $*"; failed=1; }

# run NAME FILE ARGS WANT_CODE WANT_REGEX
run() {
  local name=$1 file=$2 args=${3//@OUT@/$4} code=$5 regex=$6 out emu=
  if [[ $args == stream* ]]; then # a fresh emulated transmitter for each run
    rm -f "$work/tx"
    "$txemu" --pty --link "$work/tx" --watchdog-ms 5000 >/dev/null 2>"$work/txemu.err" & emu=$!
    for _ in $(seq 100); do [ -e "$work/tx" ] && break; sleep 0.05; done
  fi
  # shellcheck disable=SC2086
  out=$("$evmc" $args 2>&1); local got=$?
  if [ -n "$emu" ]; then kill "$emu" 2>/dev/null; wait "$emu" 2>/dev/null; fi
  if [ "$got" -ne "$code" ]; then fail "$name: exit $got, wanted $code"; printf '%s\n' "$out" | tail -5; return; fi
  if [ -n "$regex" ] && ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then fail "$name: output lacks /$regex/"; printf '%s\n' "$out" | tail -5; fi
}

# Each command works where there is room: the failures below come from the file system alone.
for c in "${cases[@]}"; do
  IFS='|' read -r name file args <<<"$c"
  run "$name (room)" "$file" "$args" "$work/scratch/$file" 0 ""
  [ -s "$work/scratch/$file" ] || fail "$name: wrote nothing with room to spare"
done

# The old file byte-identical, and nothing in the folder but the old files and the filler.
check_old() {
  local name=$1 file=$2
  cmp -s "$mnt/$file" "$work/$file.old" || fail "$name: the old $file changed"
  local left
  left=$(ls -A "$mnt" | grep -v -x -F -f "$work/expected-files" | tr '\n' ' ')
  [ -z "$left" ] || fail "$name: left behind: $left"
}

echo filler > "$work/expected-files"
for c in "${cases[@]}"; do
  IFS='|' read -r name file args <<<"$c"
  printf 'the old %s\n' "$name" > "$mnt/$file"
  cp "$mnt/$file" "$work/$file.old"
  echo "$file" >> "$work/expected-files"
done
cat /dev/zero > "$mnt/filler" 2>/dev/null
for c in "${cases[@]}"; do
  IFS='|' read -r name file args <<<"$c"
  run "$name (full)" "$file" "$args" "$mnt/$file" 3 "$file: cannot write the file: no space left on the device"
  check_old "$name (full)" "$file"
done
rm -f "$mnt/filler"
mount -o remount,ro "$mnt" || { echo "full_disk.sh: cannot remount read-only"; exit 1; }
for c in "${cases[@]}"; do
  IFS='|' read -r name file args <<<"$c"
  run "$name (read-only)" "$file" "$args" "$mnt/$file" 3 "$file: cannot write the file: the file system is read-only"
  check_old "$name (read-only)" "$file"
done
[ "$failed" -eq 0 ] && echo "full_disk.sh: ${#cases[@]} kinds of output, full and read-only: all refused, old files intact"
exit "$failed"
