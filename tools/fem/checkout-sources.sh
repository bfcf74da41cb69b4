#!/bin/sh
# Check out the committed tree of a (bare) git repository into a folder, file
# by file, skipping blobs the mirror does not hold (some mirrors lack a few
# large files).  Lists the skipped paths on stderr and in DEST/.missing-blobs.
#   tools/fem/checkout-sources.sh GIT_DIR DEST [REV]
set -eu
[ $# -ge 2 ] || { echo "usage: $0 GIT_DIR DEST [REV]" >&2; exit 2; }
gd=$1; dest=$2; rev=${3:-HEAD}
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git --git-dir="$gd" ls-tree -r --full-tree "$rev" > "$tmp/tree"
# "<sha> missing" for blobs not in the object store
awk '$2=="blob"{print $3}' "$tmp/tree" | git --git-dir="$gd" cat-file --batch-check \
    | awk '$2=="missing"{print $1}' > "$tmp/missing"
: > "$dest/.missing-blobs"
export GIT_INDEX_FILE="$tmp/index"
git --git-dir="$gd" read-tree "$rev"
# remove the missing entries from the temporary index, check out the rest
while read -r sha; do
    awk -v s="$sha" '$3==s{sub(/^[^\t]*\t/,""); print}' "$tmp/tree" | while IFS= read -r p; do
        echo "$p" >> "$dest/.missing-blobs"
        git --git-dir="$gd" update-index --force-remove -- "$p"
    done
done < "$tmp/missing"
git --git-dir="$gd" checkout-index -a -f --prefix="$dest/"
git --git-dir="$gd" rev-parse "$rev" > "$dest/.source-commit"
n=$(wc -l < "$dest/.missing-blobs")
echo "checked out $(git --git-dir="$gd" rev-parse "$rev") into $dest ($n blob(s) missing, see $dest/.missing-blobs)" >&2
[ "$n" -eq 0 ] || sed 's/^/  missing: /' "$dest/.missing-blobs" >&2
