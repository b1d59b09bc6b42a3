#!/usr/bin/env bash
# The size of the code, for a clean-up's before and after: lines per layer (src/<layer> with its
# public headers in include/landsite/<layer>, then tests and shaders) and the longest functions.
# Usage: scripts/code-metrics.sh [REV] [N]   (REV: a commit, read from git without a checkout;
# N: how many functions, 10 by default). Needs Universal Ctags (Debian's universal-ctags).
set -euo pipefail
cd "$(dirname "$0")/.."
rev=${1:-HEAD}
most=${2:-10}
command -v ctags >/dev/null || { echo "code-metrics: needs ctags (apt-get install universal-ctags)" >&2; exit 1; }
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
git archive "$rev" src include tests shaders | tar -x -C "$tree"
cd "$tree"

echo "lines per layer at $(git -C "$OLDPWD" rev-parse --short "$rev"):"
for layer in $(ls src); do
    [ -d "src/$layer" ] || continue
    dirs=("src/$layer")
    [ -d "include/landsite/$layer" ] && dirs+=("include/landsite/$layer")
    lines=$(find "${dirs[@]}" -type f \( -name '*.cpp' -o -name '*.h' \) | xargs -r cat | wc -l)
    printf '  %-12s %6d\n' "$layer" "$lines"
done
printf '  %-12s %6d\n' tests "$(find tests -type f \( -name '*.cpp' -o -name '*.h' \) | xargs -r cat | wc -l)"
printf '  %-12s %6d\n' shaders "$(find shaders -type f | xargs -r cat | wc -l)"

echo "the $most longest functions in src (lines, name, where):"
ctags -R --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat='%{end} %{line} %N %F' src 2>/dev/null |
    awk '$1 != "-" { printf "  %4d %s %s:%d\n", $1 - $2 + 1, $3, $4, $2 }' | sort -rn | head -n "$most"
