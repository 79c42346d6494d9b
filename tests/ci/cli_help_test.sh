#!/usr/bin/env bash
# ctest `ci/cli_help`: `vireloc --version` and `vireloc COMMAND --help` for every command
# exit 0 with their usage; an unknown command and a malformed number exit 2.
#   tests/ci/cli_help_test.sh VIRELOC_CLI
set -euo pipefail
cli="$1"
fail() { echo "cli_help: FAIL: $*" >&2; exit 1; }
"$cli" --version | grep -q "^vireloc [0-9]*\.[0-9]*\.[0-9]*$" || fail "--version"
commands=$("$cli" --help 2>&1 | awk '/^commands:/ {on = 1; next} on && NF {print $1}')
[ -n "$commands" ] || fail "vireloc --help lists no command"
for command in $commands; do
  out=$("$cli" "$command" --help 2>&1) || fail "$command --help exits $?"
  echo "$out" | grep -qi "usage: vireloc $command" || fail "$command --help prints no usage"
done
status=0; "$cli" no-such-command > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "an unknown command exits $status, not 2"
status=0; "$cli" map --poses p --out o --camera c --images x --camera-id 1x > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "map --camera-id 1x exits $status, not 2"
echo "cli_help: $(echo "$commands" | wc -w) commands answer --help"
