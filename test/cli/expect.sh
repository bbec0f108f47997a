#!/usr/bin/env bash
# usage: expect.sh success|failure REGEX COMMAND [ARGS...]
# Runs COMMAND; passes when its exit status is as wanted (failure: non-zero, but
# not a crash by a signal) and its standard output and error together match the
# extended regular expression REGEX.
want=$1 regex=$2
shift 2
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output" | head -c 4000
echo "[exit status $status]"
if [ "$want" = success ] && [ $status -ne 0 ]; then echo "FAIL: expected success"; exit 1; fi
if [ "$want" = failure ] && [ $status -eq 0 ]; then echo "FAIL: expected a failure"; exit 1; fi
if [ $status -ge 128 ]; then echo "FAIL: killed by a signal (crash)"; exit 1; fi
if ! printf '%s\n' "$output" | grep -Pzq -- "$regex"; then echo "FAIL: output does not match /$regex/"; exit 1; fi
exit 0
