#!/usr/bin/env bash
# The README's main command: build the tools, make the synthetic data, rebuild Tables I and II
# and the grasp run, and write results/report.md. Resumable: a finished step is skipped
# (FORCE=1 redoes all). Parallel: make -j over the independent parts.
#   scripts/reproduce.sh                      synthetic data (the embedded default)
#   SCALE=small scripts/reproduce.sh          a tenth of the data, for a quick look
#   SLURM=1 scripts/reproduce.sh              the tables as Slurm jobs (docs/scale-out.md), same results
#   WRGBD=DIR scripts/reproduce.sh            Table I on the real Washington data in DIR, point clouds or images
#                                             (make -f Makefile.datasets wrgbd-table1 makes DIR=data/wrgbd,
#                                             wrgbd-table1-crops the cropped release in DIR=data/wrgbd-crops)
set -euo pipefail
cd "$(dirname "$0")/.."
echo "reproduce: building the tools" >&2
SECONDS=0  # bash's own clock: the elapsed times below say where a run's minutes go
scripts/install-deps.sh
echo "reproduce: packages ready after ${SECONDS} s" >&2
source scripts/lib/cmake_generator.sh
# shellcheck disable=SC2046  # the generator is two words or none
cmake -S . -B build $(cmake_generator build) -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ccvfh-segment ccvfh-describe ccvfh-train ccvfh-eval ccvfh-grasp ccvfh-synth ccvfh-dataset \
  2>&1 | grep --line-buffered -E '(Built target|Linking)|error' >&2 || true
for t in ccvfh-segment ccvfh-describe ccvfh-train ccvfh-eval ccvfh-grasp ccvfh-synth ccvfh-dataset; do
  [[ -x build/bin/$t ]] || { echo "reproduce: build/bin/$t was not built" >&2; exit 1; }
done
echo "reproduce: tools built after ${SECONDS} s" >&2
# One make slot more than cores: with one per core, the long Table II recipe held a slot while
# Table I waited for the other, and each core idled for half a minute in all (a CPU sampler over
# the run, docs/scenes.md "Size"); the steps' outputs do not depend on it.
make -f scripts/reproduce.mk -j"$(( $(nproc) + 1 ))" SCALE="${SCALE:-full}" SLURM="${SLURM:-}" WRGBD="${WRGBD:-}" RESULTS="${RESULTS:-results}" DATA="${DATA:-data}"
echo "reproduce: done after ${SECONDS} s — see ${RESULTS:-results}/report.md" >&2
