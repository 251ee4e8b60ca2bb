#!/usr/bin/env bash
# Regenerates the key tables of docs/case-file.md (everything after "## Keys") from the schema.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/trackdyn}
head=$(sed -n '1,/^## Keys/p' docs/case-file.md)
{ printf '%s\n' "$head"; "$bin" keys --markdown; } > docs/case-file.md.tmp
mv docs/case-file.md.tmp docs/case-file.md
