#!/usr/bin/env bash
# The main job on the built-in default: install, build, run scenarios/hold.yaml into out/hold.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/mmbench run scenarios/hold.yaml --out out/hold "$@"
