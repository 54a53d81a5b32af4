#!/bin/sh
# Runs every row of a bad-input table (tests/cli/bad_inputs.tsv): the command must exit 2, name the
# row's phrase on stderr and leave its working folder empty. Prints each failing row; exits 1 if any.
#   bad_input_table.sh EXOGUARD TABLE WALK DEVICE CONFIG
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") table=$2 walk=$3 device=$4 config=$5
fails=0 rows=0
logs=$(mktemp -d)
while IFS="$(printf '\t')" read -r phrase args; do
    case "$phrase" in ''|'#'*) continue ;; esac
    rows=$((rows + 1))
    args=$(printf '%s' "$args" | sed "s|@WALK@|$walk|g; s|@DEVICE@|$device|g; s|@CONFIG@|$config|g")
    work=$(mktemp -d)
    # shellcheck disable=SC2086  # the arguments are split on spaces, as a user types them
    (cd "$work" && "$exe" $args > "$logs/out" 2> "$logs/err"); rc=$?
    if [ "$rc" -ne 2 ]; then echo "exit $rc, expected 2: exoguard $args"; fails=$((fails + 1));
    elif ! grep -qF -- "$phrase" "$logs/err"; then echo "no '$phrase' in the message of: exoguard $args"; cat "$logs/err"; fails=$((fails + 1));
    elif [ -n "$(ls -A "$work")" ]; then echo "wrote $(ls -A "$work"): exoguard $args"; fails=$((fails + 1)); fi
    rm -rf "$work"
done < "$table"
rm -rf "$logs"
echo "$rows bad inputs, $fails failed"
[ "$rows" -gt 0 ] && [ "$fails" -eq 0 ]
