#!/usr/bin/env bash
# Runs the README's five-minute tour as a new user would: every command line of the code blocks
# between <!-- tour:begin --> and <!-- tour:end -->, in order, in a fresh folder, with the built
# tool first on the PATH. Then checks what the tour promises: exact plans on the built-in scene and on
# the real scan, a flight without contact and its picture, viewer pages, a benchmark database.
# Usage: run_readme_tour.sh README.md BUILD_BIN_DIR WORK_DIR
set -euo pipefail
readme=$1 bin=$2 work=$3
rm -rf "$work" && mkdir -p "$work/build" && ln -s "$bin" "$work/build/bin"
cd "$work"

# The tour's commands: lines inside ``` fences of the tour section (not the fence lines themselves).
commands=$(awk '/<!-- tour:begin -->/{on=1; next} /<!-- tour:end -->/{on=0} on && /^```/{fence=!fence; next} on && fence' "$readme")
[ -n "$commands" ] || { echo "no tour commands found in $readme"; exit 1; }
echo "$commands" > tour_commands.sh
echo "== the README tour ($(wc -l < tour_commands.sh) lines)"
bash -euo pipefail -x tour_commands.sh

fail() { echo "readme_tour: $*"; exit 1; }
for r in tour/forest/result.json tour/scan/result.json; do
  grep -q '"status": "exact"' "$r" || fail "$r is not an exact plan"
done
grep -q '"contact": false' tour/forest/flight/summary.json || fail "the forest flight touched an obstacle"
for page in tour/forest/view.html tour/scan/view.html; do [ -s "$page" ] || fail "no $page"; done
ls tour/bench/*.log > /dev/null || fail "no benchmark logs in tour/bench"
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  [ -s tour/forest/flight.png ] || fail "no tour/forest/flight.png (fly --plot)"
else
  echo "readme_tour: /usr/bin/python3 has no matplotlib: the flight picture is not checked"
fi
echo "readme_tour: passed"
