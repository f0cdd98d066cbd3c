#!/usr/bin/env bash
# expect_failure.sh REGEX -- COMMAND...
# Passes when COMMAND exits with status 1 (an expected failure: not 0, not a crash or signal)
# and its stderr matches REGEX (the message must name the cause).
set -u
regex=$1; shift
[ "$1" = "--" ] && shift
err=$(mktemp)
"$@" >/dev/null 2>"$err"
status=$?
message=$(cat "$err"); rm -f "$err"
if [ $status -ne 1 ]; then
  echo "expected exit status 1, got $status; stderr: $message"; exit 1
fi
if ! grep -Eq "$regex" <<<"$message"; then
  echo "stderr does not match /$regex/: $message"; exit 1
fi
echo "ok: $message"
