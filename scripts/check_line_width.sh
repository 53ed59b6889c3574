#!/usr/bin/env bash
# Line-width gate: no line of a tracked Rust source (*.rs) is wider than 100 columns
# (rustfmt.toml's max_width). rustfmt enforces that for code it can reformat, but it leaves long
# string literals, macro bodies (println!/format!/assert!, macro_rules!, proptest!), comments and
# attributes alone; this gate catches those. Wrap a long literal with a `\` line continuation (the
# newline and the next line's leading whitespace are skipped, so keep the separating space before
# the `\`) or `concat!`, so the produced string stays byte-identical.
#
# Columns are counted as rustfmt counts them: one per character, none for combining marks
# (the dot of γ̇, the hat of δ̂), two for East Asian wide characters. Bytes do not matter, so a
# line of 100 columns with Greek letters passes (and rustfmt would re-join it if it were wrapped).
#
# Exceptions: files that are generated (wrap the generator instead) or tables the parameter
# registry emits. One entry per file, "path|reason"; the reason is printed when the file is skipped.
# There are none today: no tracked *.rs file is generated.
EXCEPTIONS=(
    # "crates/example/src/generated.rs|written by build.rs from the registry; regenerate, don't edit"
)
set -euo pipefail
cd "$(dirname "$0")/.."

MAX=100
skip=()
for entry in "${EXCEPTIONS[@]+"${EXCEPTIONS[@]}"}"; do
    path="${entry%%|*}"
    reason="${entry#*|}"
    if [ -z "$(git ls-files -- "$path")" ]; then
        echo "check_line_width: stale exception, $path is not a tracked file" >&2
        exit 1
    fi
    echo "check_line_width: skipping $path ($reason)"
    skip+=("$path")
done

git ls-files -z -- '*.rs' | python3 -c '
import sys, unicodedata

limit = int(sys.argv[1])
skip = set(sys.argv[2:])

def columns(line):
    w = 0
    for c in line:
        if unicodedata.combining(c) or unicodedata.category(c) in ("Mn", "Me"):
            continue
        w += 2 if unicodedata.east_asian_width(c) in ("W", "F") else 1
    return w

bad = 0
for path in sys.stdin.read().split("\0"):
    if not path or path in skip:
        continue
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            w = columns(line.rstrip("\r\n"))
            if w > limit:
                print(f"{path}:{n}: {w} columns")
                bad += 1
if bad:
    print(f"check_line_width: {bad} line(s) over {limit} columns in tracked *.rs files "
          "(wrap them; see scripts/check_line_width.sh)", file=sys.stderr)
    sys.exit(1)
' "$MAX" "${skip[@]+"${skip[@]}"}"
