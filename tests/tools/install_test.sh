#!/usr/bin/env bash
# cmake --install gives a relocatable tree: installed, then moved elsewhere, the binary finds its
# model (share/ruda/models) and, when built, the DART module (lib/ruda) relative to itself.
set -euo pipefail
build=$1; out=$2; dart=$3  # dart: ON when the DART part is built
rm -rf "$out"; mkdir -p "$out"
cmake --install "$build" --prefix "$out/first" > "$out/install.log"
mv "$out/first" "$out/moved"  # nothing may point at the install prefix
ruda="$out/moved/bin/ruda"
[ -x "$ruda" ] || { echo "no bin/ruda"; exit 1; }
[ -f "$out/moved/share/ruda/models/hexapod.xml" ] || { echo "no model installed"; exit 1; }
cd "$out"  # not the source tree: the model must come from the installed tree
env -u RUDA_DART_MODULE "$ruda" eval --random 2 --threads 1 --summary > eval.json
grep -q '"valid": 2' eval.json || { echo "eval failed:"; cat eval.json; exit 1; }
"$ruda" --version | grep -q "x86-64\|native" || { echo "--version names no ISA"; exit 1; }
if [ "$dart" = ON ]; then
  [ -f "$out/moved/lib/ruda/libruda_dart.so" ] || { echo "no DART module installed"; exit 1; }
  env -u RUDA_DART_MODULE "$ruda" compare --random 2 --threads 1 --out "$out/compare" > compare.log
  [ -s "$out/compare/compare.json" ] || { echo "compare failed:"; cat compare.log; exit 1; }
fi
echo "installed tree relocated and working"
