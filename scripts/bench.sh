#!/usr/bin/env bash
# `make bench`: every benchmark, each writing JSON (and PNG) into one folder.
set -euo pipefail
kgrasp=${1:-build/kgrasp}
out=${2:-out/bench}
mkdir -p "$out"
