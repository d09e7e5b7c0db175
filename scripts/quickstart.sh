#!/usr/bin/env bash
# `make run`: runs studies/quickstart.json into results/quickstart.sqlite, prints a summary
# table, writes results/quickstart.csv and, when gnuplot is installed, results/quickstart.png.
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

if command -v gnuplot > /dev/null 2>&1; then
  gnuplot -e "dir='$OUT'" - <<'GNUPLOT'
set terminal pngcairo size 1000,420 noenhanced font ",10"
set output dir."/quickstart.png"
set datafile separator ","
set key autotitle columnhead bottom left
set multiplot layout 1,2 title "Seed 000 soft-in-plane blade (rigid equivalent), quasi-steady aero, uniform inflow, CT = 0.005"
set xlabel "advance ratio mu"
set ylabel "lag mode sigma (1/rev)"
set grid
plot dir."/quickstart.csv" using (column("mu")):(strcol("apparent_mass") eq "false" ? column("lag1_sigma") : 1/0) with linespoints title "lag1, no apparent mass", \
     "" using (column("mu")):(strcol("apparent_mass") eq "true" ? column("lag1_sigma") : 1/0) with linespoints title "lag1, apparent mass"
set ylabel "torsion and flap sigma (1/rev)"
set key center right
plot dir."/quickstart.csv" using (column("mu")):(strcol("apparent_mass") eq "false" ? column("torsion1_sigma") : 1/0) with linespoints title "torsion1, no apparent mass", \
     "" using (column("mu")):(strcol("apparent_mass") eq "true" ? column("torsion1_sigma") : 1/0) with linespoints title "torsion1, apparent mass", \
     "" using (column("mu")):(strcol("apparent_mass") eq "false" ? column("flap1_sigma") : 1/0) with linespoints title "flap1, no apparent mass", \
     "" using (column("mu")):(strcol("apparent_mass") eq "true" ? column("flap1_sigma") : 1/0) with linespoints title "flap1, apparent mass"
unset multiplot
GNUPLOT
  echo "wrote $OUT/quickstart.png"
else
  echo "(gnuplot not installed: no plot)"
fi
exit "$rc"
