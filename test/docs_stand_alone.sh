#!/usr/bin/env bash
# The repository's docs, plugin descriptions and comments must stand alone:
# fail, listing the offending lines, when one points outside the repository
# (../shared, /work/shared, a shared design or domains file) or cites
# "domains.md" other than as docs/domains.md or a relative link to it.
# Usage: docs_stand_alone.sh SOURCE_DIR
set -u
cd "${1:?usage: docs_stand_alone.sh SOURCE_DIR}" || exit 2
pattern='\.\./shared|/work/shared|shared/(design|domains)\.md|(?<!docs/)(?<!\]\()(?<!\]\(\.\./)domains\.md'
dirs=()
for d in docs plugins sdk core host experiments test tools bench cmake README.md CMakeLists.txt; do
  [ -e "$d" ] && dirs+=("$d")
done
hits=$(grep -rnIP --exclude=docs_stand_alone.sh -e "$pattern" "${dirs[@]}")
status=$?
if [ "$status" -gt 1 ]; then
  echo "docs_stand_alone.sh: grep failed (status $status)" >&2
  exit 2
fi
if [ -n "$hits" ]; then
  echo "References outside the repository (cite docs/domains/<env>.md or docs/domains.md instead):"
  echo "$hits"
  exit 1
fi
echo "no references outside the repository in: ${dirs[*]}"
