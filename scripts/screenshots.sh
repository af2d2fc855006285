#!/usr/bin/env bash
# Regenerates the README's sketch screenshots headless (docs/images/<sketch>.png).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ambient specular shininess emissive >/dev/null
shot() { build/bin/"$1" --headless --frames 1 --mouse "$2" --out "docs/images/$1.png" 2>/dev/null; echo "docs/images/$1.png"; }
shot ambient 300,100
shot specular 250,150
shot shininess 120,150
shot emissive 280,150
