#!/usr/bin/env bash
# A study on MPI ranks gives the single process's outputs byte for byte, for
# 1 and 3 ranks, and a run killed on its ranks resumes at another rank count.
# Usage: mpi_check.sh CONIECTURA_BIN SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi=(mpirun --oversubscribe --allow-run-as-root --mca btl self,vader --bind-to none)

cat > "$work/s.toml" <<TOML
[study]
name = "ranks"
rules = "$src/rules/paper/listing3.cga"
seed = 3
n = 3000
chunk = 256
[shapes]
mass = "20x12x15"
[evidence]
require = "winH < 1.7"
[render]
thumbnails = 3
size = 16
spp = 1
TOML

# Every output but provenance and the report's provenance, chunk files aside.
same() {
    local a=$1 b=$2 bad=0
    while IFS= read -r f; do
        case "$f" in ./provenance.json | ./report.html | ./.chunks/*) continue ;; esac
        if ! cmp -s "$a/$f" "$b/$f"; then
            echo "mpi_check: $f differs between $a and $b" >&2
            bad=1
        fi
    done < <(cd "$a" && find . -type f | sort)
    [ "$(cd "$a" && find . -type f -not -path './.chunks/*' | wc -l)" = \
      "$(cd "$b" && find . -type f -not -path './.chunks/*' | wc -l)" ] || {
        echo "mpi_check: $a and $b hold different files" >&2
        bad=1
    }
    return $bad
}

"$bin" study run "$work/s.toml" --quiet -o "$work/plain"
"${mpi[@]}" -n 1 "$bin" study run "$work/s.toml" --quiet -o "$work/one"
same "$work/plain" "$work/one"
"${mpi[@]}" -n 3 "$bin" study run "$work/s.toml" --quiet -o "$work/three"
same "$work/plain" "$work/three"
grep -q '"resumed_chunks": 0' "$work/three/provenance.json" && {
    echo "mpi_check: rank 0 resumed no chunk: the ranks did not share the work" >&2
    exit 1
}

# Killed while the ranks sample, resumed on another number of ranks.
"${mpi[@]}" -n 2 "$bin" study run "$work/s.toml" --quiet -o "$work/cut" &
pid=$!
for _ in $(seq 1 4000); do
    [ -e "$work/cut/.chunks/chunk-00000002.json" ] && break
    sleep 0.005
done
kill -9 $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
pkill -9 -f "study run $work/s.toml --quiet -o $work/cut" 2>/dev/null || true
[ ! -e "$work/cut/report.html" ] || echo "mpi_check: note: the run finished before the kill" >&2
"${mpi[@]}" -n 3 "$bin" study run "$work/s.toml" --quiet --resume -o "$work/cut"
same "$work/plain" "$work/cut"
echo "mpi_check: 1 and 3 ranks and a resumed 2-to-3-rank run match the single process"
