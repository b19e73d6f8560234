#!/bin/bash
# The bridge from the 13 start poses of the issue-6/issue-17 notes: one line per start with the
# outcome, sim time, falls, collisions, replans and how many plans the optimiser produced vs how
# many kept the A* path (with the optimiser's status).
# Usage: tests/bench/bridge_starts.sh PTNAV OUTDIR [extra ptnav args, e.g. --set narrow_terrain.heading_hold=true]
set -u
BIN=$1; OUT=$2; shift 2
mkdir -p "$OUT"
SC="$(dirname "$0")/../../config/scenarios/bridge.yaml"
for st in "-6.0, -2.0, 0.0" "-7.0, 0.0, 0.3" "-5.0, -4.0, 0.3" "-6.0, -2.0, 0.3" "-6.0, 2.0, 0.3" "-6.5, 3.5, 0.3" \
          "-6.0, 0.0, 0.0" "-7.0, -3.0, 1.0" "-4.0, -1.5, 0.6" "-6.0, 4.0, -0.3" "-4.5, 1.0, -1.0" "-7.5, -5.0, 0.0" \
          "-5.0, 3.0, -0.5"; do
  tag=$(echo "$st" | tr -d ' ' | tr ',' '_')
  sed "s/start: \[-6.0, -2.0, 0.0\]/start: [$st]/; s/^name: bridge/name: bridge$tag/" "$SC" > "$OUT/v$tag.yaml"
  "$BIN" run "$OUT/v$tag.yaml" --headless --fast --report "$OUT/r$tag.json" "$@" > "$OUT/log$tag.txt" 2>&1
  python3 - "$OUT/r$tag.json" "$st" <<'PY'
import collections, json, sys
try:
    j = json.load(open(sys.argv[1]))
except Exception as e:
    print(f"({sys.argv[2]}): no report ({e})")
    sys.exit()
ev = j.get("events", [])
kept = [e for e in ev if "A* path kept" in e]
opt = sum(1 for e in ev if "optimised" in e and "A* path kept" not in e)
why = collections.Counter(e.split("optimiser: ")[1].split(")")[0] for e in kept)
print(f"({sys.argv[2]}): {j['outcome']}, sim {j['sim_time_s']:.1f} s, falls {j['falls']}, collisions {j['collisions']}, "
      f"replans {j['replans']}, optimised {opt}, A* kept {len(kept)} {dict(why)}")
PY
done
