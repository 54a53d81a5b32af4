#!/usr/bin/env bash
# Append the complete rollouts that a growing fall dataset (exoguard dataset falls) has gained
# since the last call to DIR as a new gzip part, so that a long run is committed as it lands
# without storing the same lines twice. `zcat DIR/part*.csv.gz` gives the file back, a prefix of
# the dataset that `dataset falls --out` resumes from.
#   tools/pack_fall_data.sh DATASET.csv DIR [OBSERVATIONS_PER_PUSH=4]
set -euo pipefail
csv=$1
dir=$2
k=${3:-4}
header_lines=3
[[ -f $csv ]] || { echo "pack_fall_data: $csv: no such file" >&2; exit 2; }
mkdir -p "$dir"
shopt -s nullglob
parts=("$dir"/part*.csv.gz)
have=0
if ((${#parts[@]})); then
    have=$(zcat "${parts[@]}" | wc -l)
    # The parts must be the dataset's prefix, or they belong to another run.
    if ! cmp -s <(zcat "${parts[@]}") <(head -n "$have" "$csv"); then
        echo "pack_fall_data: $dir does not hold a prefix of $csv" >&2
        exit 1
    fi
fi
total=$(wc -l <"$csv") # newline-terminated lines only: a line being written is not counted
keep=$(((total - header_lines) / k * k + header_lines))
if ((keep <= have)); then
    echo "pack_fall_data: nothing new ($((have - header_lines)) samples packed)"
    exit 0
fi
out=$(printf '%s/part%03d.csv.gz' "$dir" "${#parts[@]}")
sed -n "$((have + 1)),${keep}p" "$csv" | gzip -9n >"$out.tmp"
mv "$out.tmp" "$out"
echo "pack_fall_data: $out: samples $((have > 0 ? have - header_lines : 0))..$((keep - header_lines - 1))"
