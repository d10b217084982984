#!/usr/bin/env bash
# Checks that every relative link in README.md and docs/*.md points to a file that exists.
# Usage: check_links.sh SOURCE_DIR
# Links are markdown links [text](target) and image links ![alt](target). Skipped: http:,
# https: and mailto: links and pure #anchor links; a #fragment is stripped from the rest, and the
# path is resolved relative to the file that holds the link. Text in fenced code blocks and in
# `code spans` is not a link. Exits 1 naming each broken link with its file, else 0.
set -euo pipefail

src="${1:?usage: check_links.sh SOURCE_DIR}"
cd "$src"

files=()
[ -f README.md ] && files+=(README.md)
for f in docs/*.md; do
  [ -f "$f" ] && files+=("$f")
done
if [ ${#files[@]} -eq 0 ]; then
  echo "check_links: no README.md or docs/*.md in $src" >&2
  exit 1
fi

checked=0
broken=0
for file in "${files[@]}"; do
  dir="$(dirname "$file")"
  # One target per line: outside fenced code blocks, code spans removed, then every "](target)".
  # A target ends at the first space (a link title may follow) or closing parenthesis.
  while IFS= read -r target; do
    [ -n "$target" ] || continue
    target="${target#<}"
    target="${target%>}"
    case "$target" in
      http:* | https:* | mailto:* | '#'*) continue ;;
    esac
    path="${target%%#*}"
    [ -n "$path" ] || continue
    checked=$((checked + 1))
    if [ ! -e "$dir/$path" ]; then
      echo "check_links: $file: broken link '$target' ($dir/$path does not exist)" >&2
      broken=$((broken + 1))
    fi
  done < <(awk '
      /^[ \t]*(```|~~~)/ { fenced = !fenced; next }
      fenced { next }
      {
        line = $0
        gsub(/`[^`]*`/, "", line)
        while (match(line, /\]\([^) \t]+/)) {
          print substr(line, RSTART + 2, RLENGTH - 2)
          line = substr(line, RSTART + RLENGTH)
        }
      }' "$file")
done

if [ "$broken" -gt 0 ]; then
  echo "check_links: $broken broken link(s) of $checked checked in ${#files[@]} files" >&2
  exit 1
fi
echo "check_links: $checked links checked in ${#files[@]} files, none broken"
