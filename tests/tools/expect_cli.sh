#!/usr/bin/env bash
# expect_cli.sh STATUS REGEX COMMAND...: runs COMMAND and passes when it exits with STATUS and its
# output (stdout and stderr together, as one text) matches the extended regular expression REGEX.
# ctest's PASS_REGULAR_EXPRESSION alone would pass a command that printed the right error and
# then exited 0, or crashed.
set -u
want=$1 regex=$2
shift 2
out=$("$@" 2>&1)
got=$?
printf '%s\n' "$out"
if [ "$got" != "$want" ]; then
  echo "expect_cli: exit status $got, expected $want" >&2
  exit 1
fi
if ! printf '%s' "$out" | grep -Ezq -- "$regex"; then
  echo "expect_cli: the output does not match: $regex" >&2
  exit 1
fi
