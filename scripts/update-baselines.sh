#!/usr/bin/env bash
# Regenerates the regression baselines of tests/verification/baselines/ from
# `rotoraero paper` (all items, no plots): Table 1 and its what-if table, Fig. 1, the
# Fig. 4-12 families with the paper's basis and the converged one (exponents, trim and
# iterations per point, tip response at the figures' advance ratio), Figs. 4 and 8 under
# the rigid and the coupled trim (fig04-coupled.csv, fig08-coupled.csv) and SUMMARY.md, the
# summary table the README links to. Compared by `ctest -L verification`.
#
#   bash scripts/update-baselines.sh            # uses build/apps/rotoraero (builds it)
#   ROTORAERO=/path/to/rotoraero bash scripts/update-baselines.sh
#
# Refuses to write anything if an analysis fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${ROTORAERO:-build/apps/rotoraero}
if [ -z "${ROTORAERO:-}" ]; then
  cmake --build build --target rotoraero >/dev/null
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if ! "$bin" paper --no-plots -o "$out"; then
  echo "update-baselines: rotoraero paper failed (see above); baselines unchanged" >&2
  exit 1
fi
dest=tests/verification/baselines
mkdir -p "$dest"
cp "$out/table1.csv" "$out/table1_whatif.csv" "$out/fig01.csv" "$out/SUMMARY.md" "$dest/"
# Figs. 4 and 8 under the rigid and the coupled trim.
cp "$out/fig04-coupled.csv" "$out/fig08-coupled.csv" "$dest/"
for family in stiff-x_I stiff-x_A soft-x_I soft-x_A; do
  # The tip responses of the figures: mu = 0.3 (stiff, Figs. 5 and 7), 0.4 (soft, 9, 12).
  case $family in stiff-*) tip_mu=0.3 ;; *) tip_mu=0.4 ;; esac
  for stem in "$family" "${family}_converged"; do
    cp "$out/$stem.csv" "$out/${stem}_points.csv" "$dest/"
    awk -F, -v mu="$tip_mu" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "mu") c = i; print; next }
                             $c == mu' "$out/${stem}_tip.csv" > "$dest/${stem}_tip.csv"
  done
done
echo "update-baselines: wrote $(ls "$dest" | wc -l) files in $dest"
