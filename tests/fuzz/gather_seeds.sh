#!/usr/bin/env bash
# The fuzz targets' seed corpora, from the repository's own files, into OUT/<target>/:
#   scenario     scenarios/**/*.yaml (sweep files aside) and results/**/*.resolved.yaml
#   overrides    the same, each also with the README's --set examples and one --set per sweep axis
#   sweep        scenarios/sweeps/*.yaml
#   import_urdf  models/ur5e_nominal.urdf and the URDF fixtures of tests/robot_import/
# Usage: gather_seeds.sh SOURCE_DIR FUZZ_URDF_SEEDS_BINARY OUT
set -euo pipefail
src=$(realpath "$1") urdf_seeds=$2 out=$3
rm -rf "$out"
mkdir -p "$out"/{scenario,overrides,sweep,import_urdf}

name() { realpath --relative-to="$src" "$1" | tr / _; }  # a file's path as one name

mapfile -t scenarios < <(find "$src/scenarios" -name '*.yaml' -not -path '*/sweeps/*'
                         find "$src/results" -name '*.resolved.yaml')
mapfile -t sets < <(grep -ho -- '--set [a-z_.]*=[^ ]*' "$src/README.md" | sort -u
                    grep -ho 'key: [A-Za-z0-9_.]*' "$src"/scenarios/sweeps/*.yaml |
                      sed 's/key: \(.*\)/--set \1=1/' | sort -u)
for f in "${scenarios[@]}"; do
  cp "$f" "$out/scenario/$(name "$f")"
  cp "$f" "$out/overrides/$(name "$f")"
  { cat "$f"; printf '%s\n' "${sets[@]}"; } > "$out/overrides/$(name "$f").set"
done
for f in "$src"/scenarios/sweeps/*.yaml; do cp "$f" "$out/sweep/$(name "$f")"; done
cp "$src/models/ur5e_nominal.urdf" "$out/import_urdf/"
"$urdf_seeds" "$out/import_urdf"
for t in scenario overrides sweep import_urdf; do
  echo "seeds of $t: $(find "$out/$t" -type f | wc -l) files, $(cat "$out/$t"/* | wc -c) bytes"
done
