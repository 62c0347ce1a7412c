#!/usr/bin/env bash
# The whole record -> track -> train -> evaluate loop on the simulated rig,
# headless, as an operator would run it with real hardware:
#   each of the script's sentences recorded five times (a new random order each
#   repetition, §4) from the two virtual cameras and the simulated speaker's
#   microphone, every take tracked into a corpus (markers -> 3D -> v1..v4), and
#   the corpus evaluated with one repetition held out at a time (Table 2).
#
#   tests/loop/sim_loop.sh SPEECHFACE_BINARY OUT_DIR      (./run.sh loop does this)
#
# Takes about six minutes (the rig runs in real time) and 7 GB of disk: 25
# takes of lossless video from two cameras.
set -euo pipefail
sf="$1"
out="$2"
script="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/assets/scripts/paper_timit5.txt"
mapfile -t sentences < <(grep -v '^\s*\(#\|$\)' "$script")
rm -rf "$out/takes" "$out/corpus"
mkdir -p "$out/takes"
free_gb=$(df -Pk "$out" | awk 'NR == 2 { print int($4 / 1048576) }')
if (( free_gb < 8 )); then
  echo "sim_loop: $out has $free_gb GB free; the 25 takes need about 7 GB. Free some, or give another DIR." >&2
  exit 1
fi
for r in 1 2 3 4 5; do
  for i in $(seq 1 ${#sentences[@]} | shuf --random-source=<(yes "$r")); do
    take="$out/takes/s${i}_r${r}"
    echo "repetition $r, sentence $i: ${sentences[$((i - 1))]}"
    "$sf" record --camera virtual:0 --camera virtual:1 --mic virtual \
      --sentence "${sentences[$((i - 1))]}" --repetition "$r" --seconds 4.5 --out "$take" >/dev/null
    "$sf" track "$take" --out "$out/corpus" | head -1
  done
done
"$sf" evaluate "$out/corpus" --compare --json "$out/evaluation.json" --plot "$out/fig3.png"
