#!/usr/bin/env bash
# Whole-process timing of `rotorsweep plot` (issue 14 target: a 10,000-point study with
# 4 figures in at most 2 s): a 100 x 100 study of the test-only job kind is run once
# (untimed), then plotted N times (default 5) as PNG, each figure drawing all 10,000 points.
# Usage: bench/plot_bench.sh [BUILD_DIR] [N] [FORMAT]
set -euo pipefail
build=${1:-build}
exe="$build/app/rotorsweep"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/study.json" <<'JSON'
{"schema":"rotorsweep.study/1","name":"plot10k",
 "base":{"schema":"rotorsweep.testjob/1"},
 "axes":[{"path":"/k","range":{"start":0,"stop":0.99,"num":100}},
         {"path":"/x","range":{"start":0,"stop":3,"num":100}}],
 "outputs":{"value":"/value","m1_sigma":"/modes/label=m1/sigma"},
 "figures":[
   {"name":"value_by_k","x":"x","y":"value","series":"k"},
   {"name":"sigma_by_k","x":"x","y":"m1_sigma","series":"k"},
   {"name":"value_vs_k","x":"k","y":["value","m1_sigma"],"series":"x"},
   {"name":"sigma_vs_value","x":"value","y":"m1_sigma"}]}
JSON
"$exe" run "$dir/study.json" --db "$dir/s.sqlite" --progress none > /dev/null
for _ in $(seq "${2:-5}"); do
  /usr/bin/time -f "%e s wall, %U s user, %S s system (children included)" \
    "$exe" plot "$dir/study.json" --db "$dir/s.sqlite" --format "${3:-png}" -o "$dir/fig" > /dev/null
done
ls -la "$dir/fig" | awk 'NR > 1 {print "  " $5, $9}'
