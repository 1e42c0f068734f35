#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checks README.md and docs/**/*.md: every command of a ```sh, ```bash or ```console block either
# runs (exit code 0 within 60 s) or is listed in docs/commands-checked-by-hand.txt, and every
# relative Markdown link or image resolves to an existing file (and a #fragment into a Markdown page
# to one of its headings).
#   check_docs.sh <source-dir> <build-dir>
# Commands: trailing "# comments" are stripped, "\" continuations joined, blank and comment-only
# lines skipped, whitespace collapsed; in console blocks only "$ " lines are commands. The commands
# of one Markdown file run in order in one scratch copy of the source tree (without .git, build*,
# runs, results), so a later command may use an earlier one's output and nothing is written into
# the source tree; "build/" and "build-ci/" at the start of a word become <build-dir>/.
# CHECK_DOCS_LIST=1 prints every normalised command with its status instead of running anything.
set -u

if [ $# -ne 2 ]; then
    echo "usage: check_docs.sh <source-dir> <build-dir>" >&2
    exit 2
fi
src=$(cd "$1" && pwd) || { echo "check_docs: no source directory $1" >&2; exit 2; }
build=$(cd "$2" && pwd) || { echo "check_docs: no build directory $2" >&2; exit 2; }
handList=$src/docs/commands-checked-by-hand.txt
readonly timeoutSeconds=60   # per command; the fast examples take well under a second

work=$(mktemp -d "${TMPDIR:-/tmp}/check_docs.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
ran=0
listed=0
links=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "PASS: $*"; }

normalise() {  # stdin -> stdout: whitespace runs collapsed to one space, ends trimmed
    sed -E 's/[[:space:]]+/ /g; s/^ //; s/ $//'
}

# commandsOf FILE: the normalised command lines of its sh/bash/console fences, one per line.
commandsOf() {
    awk '
        function stripComment(line,    i, c, q, out, prev) {
            # a "#" at the start or after whitespace, outside quotes, starts a comment
            q = ""; out = ""; prev = " "
            for (i = 1; i <= length(line); ++i) {
                c = substr(line, i, 1)
                if (q == "") {
                    if (c == "#" && (prev == " " || prev == "\t")) break
                    if (c == "\"" || c == "'"'"'") q = c
                } else if (c == q) q = ""
                out = out c; prev = c
            }
            return out
        }
        /^[[:space:]]*```/ {
            if (!inBlock) {
                kind = $0; sub(/^[[:space:]]*```[[:space:]]*/, "", kind); sub(/[[:space:]].*$/, "", kind)
                inBlock = 1; wanted = (kind == "sh" || kind == "bash" || kind == "console"); console = (kind == "console")
                pending = ""
            } else {
                if (wanted && pending != "") print pending
                inBlock = 0; wanted = 0; pending = ""
            }
            next
        }
        inBlock && wanted {
            line = $0
            if (console && pending == "") {
                if (line !~ /^[[:space:]]*\$ /) next
                sub(/^[[:space:]]*\$ /, "", line)
            }
            if (line ~ /\\[[:space:]]*$/) { sub(/\\[[:space:]]*$/, " ", line); pending = pending line; next }
            line = stripComment(pending line); pending = ""
            if (line ~ /^[[:space:]]*$/) next
            print line
        }
    ' "$1" | normalise_lines
}
normalise_lines() { while IFS= read -r l; do printf '%s\n' "$l" | normalise; done; }

# The hand-checked commands, normalised.
declare -A byHand=()
if [ -f "$handList" ]; then
    while IFS= read -r l; do
        case "$l" in ''|'#'*) continue ;; esac
        byHand["$(printf '%s\n' "$l" | normalise)"]=0
    done < "$handList"
else
    fail "no list of hand-checked commands: $handList"
fi

mapfile -t docs < <(cd "$src" && { [ -f README.md ] && echo README.md; find docs -name '*.md' 2> /dev/null | sort; })
[ ${#docs[@]} -gt 0 ] || fail "no Markdown files under $src"

# A scratch copy of the source tree (small: sources, data, docs), copied again for each file.
base=$work/base
mkdir -p "$base"
tar -C "$src" --exclude=./.git --exclude='./build*' --exclude=./runs --exclude=./results --exclude=./.snakemake \
    -cf - . | tar -C "$base" -xf - || fail "could not copy the source tree"

slugsOf() {  # FILE -> the GitHub anchors of its headings (lower case, punctuation dropped, spaces to -)
    awk '/^[[:space:]]*```/ { inBlock = !inBlock; next } !inBlock && /^#+[[:space:]]/' "$1" \
        | LC_ALL=C.UTF-8 sed -E 's/^#+[[:space:]]+//; s/[[:space:]]+$//; s/.*/\L&/; s/[^[:alnum:] _-]//g; s/ /-/g'
}

rewrite() {  # build/ and build-ci/ at the start of a word -> the build directory
    sed -E "s#(^|[[:space:]=\"'(;|&])(build|build-ci)/#\\1${build//#/\\#}/#g"
}

for doc in "${docs[@]}"; do
    # --- commands
    mapfile -t cmds < <(commandsOf "$src/$doc")
    dir=""
    n=0
    for cmd in "${cmds[@]}"; do
        n=$((n + 1))
        if [ -n "${byHand[$cmd]+x}" ]; then
            byHand["$cmd"]=1
            listed=$((listed + 1))
            [ "${CHECK_DOCS_LIST:-0}" = 1 ] && printf 'by hand\t%s\t%s\n' "$doc" "$cmd"
            continue
        fi
        if [ "${CHECK_DOCS_LIST:-0}" = 1 ]; then printf 'run\t%s\t%s\n' "$doc" "$cmd"; continue; fi
        if [ -z "$dir" ]; then
            dir=$work/run/$(printf '%s' "$doc" | tr '/' '_')
            mkdir -p "$dir" && cp -a "$base/." "$dir/"
        fi
        run=$(printf '%s\n' "$cmd" | rewrite)
        log=$work/log
        start=$(date +%s.%N)
        (cd "$dir" && timeout "$timeoutSeconds" bash -c "$run") > "$log" 2>&1 < /dev/null
        rc=$?
        seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
        ran=$((ran + 1))
        if [ $rc -eq 0 ]; then
            pass "$doc: $cmd (${seconds} s)"
        else
            [ $rc -eq 124 ] && why="timed out after $timeoutSeconds s" || why="exit code $rc"
            fail "$doc: $cmd: $why; neither runnable nor in docs/commands-checked-by-hand.txt; its output ends:"
            tail -n 5 "$log" | sed 's/^/      /'
        fi
    done
    # --- links: [text](path) and ![alt](path) outside fenced blocks and inline code
    [ "${CHECK_DOCS_LIST:-0}" = 1 ] && continue
    docDir=$(dirname "$src/$doc")
    while IFS= read -r target; do
        links=$((links + 1))
        case "$target" in
        http:*|https:*|mailto:*|'#'*) continue ;;
        esac
        path=${target%%#*}
        path=${path%%\?*}
        if [ -e "$docDir/$path" ]; then
            # a #fragment into a Markdown page must name one of its headings (GitHub's slugs)
            fragment=${target#*#}
            if [ "$fragment" != "$target" ] && [ -n "$fragment" ] && [[ "$path" == *.md ]] \
                && ! slugsOf "$docDir/$path" | grep -qxF -- "$fragment"; then
                fail "$doc: link to $target: no heading with anchor #$fragment in $(realpath -m --relative-to="$src" "$docDir/$path")"
            fi
        else
            fail "$doc: link to $target: no file $(realpath -m --relative-to="$src" "$docDir/$path")"
        fi
    done < <(awk '/^[[:space:]]*```/ { inBlock = !inBlock; next } !inBlock' "$src/$doc" \
        | sed -E 's/`[^`]*`//g' \
        | grep -oE '\]\([^)[:space:]]+([[:space:]]+"[^"]*")?\)' \
        | sed -E 's/^\]\(//; s/[[:space:]]+"[^"]*"\)$//; s/\)$//')
done

if [ "${CHECK_DOCS_LIST:-0}" = 1 ]; then exit 0; fi
for cmd in "${!byHand[@]}"; do
    [ "${byHand[$cmd]}" = 1 ] || echo "NOTE: docs/commands-checked-by-hand.txt lists a command no page has: $cmd"
done
[ $failures -eq 0 ] && pass "${#docs[@]} pages: $ran commands ran, $listed checked by hand, $links links resolve"
echo "check_docs: ${#docs[@]} pages, $ran commands run, $listed checked by hand, $links links, $failures failures"
[ $failures -eq 0 ]
