#!/bin/sh
# Usage: expect_invalid.sh MINTIME PROBLEM OUT_DIR PATTERN
# `mintime solve PROBLEM` must exit 1 (invalid input), print an error matching PATTERN (an
# extended regular expression: file:line:column: field: expected ...) and write nothing.
mintime=$1 problem=$2 out=$3 pattern=$4
rm -rf "$out" "$out.json"
err=$("$mintime" solve "$problem" --out "$out" --json "$out.json" 2>&1)
code=$?
printf '%s\n' "$err"
[ "$code" -eq 1 ] || { echo "exit code $code, expected 1"; exit 1; }
[ ! -e "$out" ] && [ ! -e "$out.json" ] || { echo "files written for an invalid problem"; exit 1; }
printf '%s' "$err" | grep -Eq "$pattern" || { echo "message does not match: $pattern"; exit 1; }
