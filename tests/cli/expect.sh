#!/usr/bin/env bash
# expect.sh EXIT_CODE REGEX COMMAND...: runs COMMAND, passes when it exits with EXIT_CODE and its
# combined output matches the extended REGEX (grep -E).
set -u
want="$1"; pattern="$2"; shift 2
out=$("$@" 2>&1); code=$?
printf '%s\n' "$out"
if [ "$code" -ne "$want" ]; then echo "expect.sh: exit code $code, wanted $want" >&2; exit 1; fi
if ! printf '%s\n' "$out" | grep -Eq -- "$pattern"; then echo "expect.sh: output does not match: $pattern" >&2; exit 1; fi
