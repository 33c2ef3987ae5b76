#!/usr/bin/env bash
# Issue 14's diagnostics of how the learners land and collapse, from committed
# files: results/obstacles/diagnostics/{landing-lines,recipe6-env2-seed2/passes}.txt.
#   bash scripts/obstacles-diagnostics.sh [UAVBENCH]   (default build/uavbench)
set -euo pipefail
cd "$(dirname "$0")/.."
uavbench=${1:-build/uavbench}
out=results/obstacles/diagnostics
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for scene in env2 env2b; do "$uavbench" scene show "$scene" > "$tmp/$scene.yaml"; done

# Where every finished cell's final path enters the landing square.
{
  for scene in env2 env2b; do
    python3 scripts/landing_lines.py landing "$tmp/$scene.yaml" results/obstacles/cells/*/"$scene"/seed-*/train/path.csv
  done
} > "$tmp/landing-lines.txt"
mv "$tmp/landing-lines.txt" "$out/landing-lines.txt"

# Recipe 6 on env2 seed 2: its best policy against its policy of episode 1396
# (the checkpoint the cell was stopped at), flown deterministically.
d=$out/recipe6-env2-seed2
for policy in best episode-1396; do
  "$uavbench" eval --policy "$d/$policy" --out "$tmp/$policy" > /dev/null
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(f\"{sys.argv[2]}: return {s['return']:.3f}, steps {s['steps']}, landed {s.get('landed', s.get('success'))}\")" \
    "$tmp/$policy/summary.json" "$policy"
  python3 scripts/landing_lines.py passes "$tmp/env2.yaml" "$tmp/$policy/tracking.csv" | sed "s|$tmp/||"
done > "$tmp/passes.txt"
mv "$tmp/passes.txt" "$d/passes.txt"
echo "wrote $out/landing-lines.txt and $d/passes.txt"
