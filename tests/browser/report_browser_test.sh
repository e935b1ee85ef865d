#!/usr/bin/env bash
# The browser test of `sssp report` (ctest report_browser_test): runs the
# shipped payload, T/W x Isp grid, derivatives and LHS studies and the
# mission's four-variable grid (payload x liftoff T/W x orbiter Isp x staging
# q, 5 x 4 x 4 x 5, about the Convair 40 klb deck) into one database, writes
# the report with a constraint and a Pareto front, and checks it in headless
# Chromium with check_report.mjs (console errors, offline, every figure an
# SVG with marks, histogram bars standing on the axis, brushing the parallel
# coordinates changing the selection), writing a screenshot of each figure
# into SHOTS_DIR.
#   report_browser_test.sh SSSP SOURCE_DIR SHOTS_DIR
set -euo pipefail
sssp="$1" src="$2" shots="$3"
modules="$src/tests/browser/node_modules/puppeteer-core"
if [ ! -d "$modules" ]; then
  echo "FAIL $modules is missing: scripts/setup installs it (npm ci in tests/browser)" >&2
  exit 1
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
db="$work/report.sqlite"
for study in payload-sweep tw-isp-grid baseline-derivatives baseline-lhs; do
  file="$src/studies/$study.json"
  [ -f "$file" ] || { echo "FAIL $file is missing" >&2; exit 1; }
  rc=0
  "$sssp" study run "$file" --db "$db" --threads 2 > /dev/null || rc=$?
  # 3: some case did not converge, which the report shows; anything else fails.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then
    echo "FAIL sssp study run $file exited $rc" >&2
    exit 1
  fi
done
cat > "$work/mission-grid.json" <<EOF
{
  "name": "mission_grid",
  "base": "$src/studies/decks/convair-1970-40klb.deck",
  "mode": "synthesis",
  "variables": [
    {"name": "payload_lb", "parameter": "orbiter.C(103)", "range": {"from": 20000, "to": 60000, "count": 5}},
    {"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.2, "to": 1.5, "count": 4}},
    {"alias": "orbiter_isp_vac_s", "range": {"from": 440, "to": 470, "count": 4}},
    {"alias": "staging_q_psf", "range": {"from": 5, "to": 30, "count": 5, "scale": "log"}}
  ],
  "design": {"type": "grid"}
}
EOF
rc=0
"$sssp" study run "$work/mission-grid.json" --db "$db" --threads 2 > /dev/null || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then
  echo "FAIL sssp study run mission-grid.json exited $rc" >&2
  exit 1
fi
"$sssp" report --db "$db" -o "$work/report.html" --constraint 'max_q_psf<=900' \
  --pareto glow_lb,orbiter_landing_lb
figures=()
for study in payload-sweep tw-isp-grid baseline-derivatives baseline-lhs mission-grid; do
  for kind in hist-passes hist-rhs hist-wall history ground-track parallel pareto; do
    figures+=("$study-$kind")
  done
done
figures+=(payload-sweep-line-glow-lb payload-sweep-line-orbiter-gross-lb
  tw-isp-grid-carpet-glow-lb tw-isp-grid-heatmap-glow-lb tw-isp-grid-carpet-orbiter-gross-lb
  baseline-derivatives-tornado-glow-lb baseline-derivatives-tornado-booster-gross-lb
  baseline-lhs-scatter baseline-lhs-correlations
  payload-sweep-failure-map tw-isp-grid-failure-map baseline-derivatives-failure-map
  baseline-lhs-failure-map)
# The four-variable grid: main effects and interactions per metric, the
# carpet of the first two variables, and per pair a faceted family of
# curves and failure map.
for metric in glow-lb booster-gross-lb; do
  figures+=("mission-grid-main-effects-$metric" "mission-grid-interactions-$metric"
    "mission-grid-carpet-payload-lb-liftoff-tw-$metric")
done
variables=(payload-lb liftoff-tw orbiter-isp-vac-s staging-q-psf)
for ((i = 0; i < 4; i++)); do
  for ((j = i + 1; j < 4; j++)); do
    figures+=("mission-grid-family-${variables[i]}-${variables[j]}"
      "mission-grid-failure-map-${variables[i]}-${variables[j]}")
  done
done
rm -rf "$shots"
node "$src/tests/browser/check_report.mjs" "$work/report.html" "$shots" "${figures[@]}"
