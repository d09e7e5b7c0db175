#!/usr/bin/env bash
# `make run`: runs studies/quickstart.json into results/quickstart.sqlite, prints a summary
# table, writes results/quickstart.csv and, when gnuplot is installed, the study's figures
# (results/quickstart.png and two more, each with its .dat and .gp).
# Usage: scripts/quickstart.sh [BUILD_DIR]   (default: build); RS_RESULTS=DIR writes there
# instead of results/ (the tests do).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
RS="$BUILD/app/rotorsweep"
OUT="${RS_RESULTS:-results}"
DB="$OUT/quickstart.sqlite"
if [ ! -x "$RS" ]; then
  echo "quickstart: $RS is not built (run: make build)" >&2
  exit 2
fi
mkdir -p "$OUT"

# Exit code 1 means some points failed: the others are stored, so go on and tabulate them.
rc=0
"$RS" run studies/quickstart.json --db "$DB" --progress auto || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then
  echo "quickstart: rotorsweep run failed (exit $rc)" >&2
  exit "$rc"
fi

echo
echo "Lag, flap and torsion damping (sigma, 1/rev; negative = stable) and collective vs advance ratio:"
"$RS" query --db "$DB" --sql "
  SELECT CASE apparent_mass WHEN 1 THEN 'yes' ELSE 'no' END AS apparent_mass,
         printf('%.2f', mu) AS mu,
         printf('%.5f', lag1_sigma) AS lag1_sigma,
         printf('%.4f', lag1_frequency) AS lag1_freq_per_rev,
         printf('%.4f', flap1_sigma) AS flap1_sigma,
         printf('%.4f', torsion1_sigma) AS torsion1_sigma,
         printf('%.3f', theta0_deg) AS theta0_deg,
         status
  FROM study_quickstart ORDER BY apparent_mass, mu"

"$RS" export --db "$DB" --study quickstart --format csv -o "$OUT/quickstart.csv"
echo
echo "wrote $OUT/quickstart.csv ($(($(wc -l < "$OUT/quickstart.csv") - 1)) points), database $DB"

# The plots are the study's figures (studies/quickstart.json "figures"): rotorsweep plot writes
# each image with the data file and gnuplot script that made it (docs/figures.md).
if command -v gnuplot > /dev/null 2>&1; then
  "$RS" plot studies/quickstart.json --db "$DB" -o "$OUT"
else
  echo "(gnuplot not installed: no plot)"
fi
exit "$rc"
