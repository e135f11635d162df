# Helpers of the simulator system tests (sim_*.sh): run a launch file to its end, read probe CSVs.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# Robot weight [N]: URDF mass 43.75 kg (asserted by walk_sim's standing test) times 9.81.
SIM_WEIGHT_N=429.1875

# run_launch LOG FILE [walk_launch args...]: runs to the end (the sim is required and exits at
# max_sim_time_s); fails unless the sim itself exited with code 0.
run_launch() {
  local log="$1"; shift
  walk_launch "$@" >"$log" 2>&1
  grep -q "sim exited with code 0" "$log" || { cat "$log" >&2; fail "the sim did not finish with exit code 0"; }
}
# run_probe NAME LAUNCH DURATION_S: runs LAUNCH to its end with its probe writing $csv = $dir/NAME.csv
# ($dir: a temporary folder, removed at exit) and prints the probe's summary.
run_probe() {
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  csv="$dir/$1.csv"
  run_launch "$dir/launch.log" "$2" --duration "$3" --set probe.csv="$csv"
  cat "$csv.summary"
}
# csv_awk FILE PROGRAM: awk over a probe CSV with c["column"] giving the field index of a column.
csv_awk() {
  awk -F, -v W="$SIM_WEIGHT_N" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } '"$2" "$1"
}
summary_value() { awk -F= -v k="$2" '$1 == k { print $2 }' "$1.summary"; }
rtf_of() { grep -o 'real-time factor [0-9.]*' "$1" | awk '{print $3}'; }
