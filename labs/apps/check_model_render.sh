#!/bin/sh
# check_model_render.sh RENDERER MODEL OUT.png [rendered|refused]
# One real glTF model through rasterlab_render (ctest apps.assimp.*). Passes when
#   either the render succeeds (exit 0) with a non-empty picture (fragments > 0)
#          and no NaN/Inf in it (counter "non-finite values in the picture" = 0),
#   or     the renderer refuses the file (exit 1) with exactly one line on stderr
#          that names the file ("rasterlab_render: MODEL: reason").
# Anything else fails: a crash or signal, a hang (ctest's TIMEOUT), another exit
# status, an empty picture, NaN, or an error that does not name the file. With the
# fourth argument, only that outcome passes (the CMake list pins each model's).
renderer=$1 model=$2 out=$3 expect=${4:-any}
[ -f "$model" ] || { echo "missing: $model"; exit 1; }
err=$(mktemp) || exit 1
trap 'rm -f "$err"' EXIT
stats=$("$renderer" "$model" --width 64 --height 48 --stats -o "$out" 2>"$err")
code=$?
printf '%s\n' "$stats" | grep -E '^  (fragments|non-finite|triangles in) '
cat "$err"
case $code in
  0)
    frags=$(printf '%s\n' "$stats" | awk '$1 == "fragments" && NF == 2 {print $2}')
    bad=$(printf '%s\n' "$stats" | awk '/^  non-finite values in the picture/ {print $NF}')
    [ -n "$frags" ] && [ "$frags" -gt 0 ] || { echo "FAIL: empty picture (fragments: ${frags:-none})"; exit 1; }
    [ "$bad" = 0 ] || { echo "FAIL: ${bad:-?} non-finite values in the picture"; exit 1; }
    [ -s "$out" ] || { echo "FAIL: no picture written"; exit 1; }
    [ "$expect" != refused ] || { echo "FAIL: rendered, but this model is expected to be refused"; exit 1; }
    echo "ok: rendered"
    ;;
  1)
    lines=$(wc -l <"$err")
    [ "$lines" -eq 1 ] || { echo "FAIL: the error is $lines lines, not one"; exit 1; }
    grep -qF "rasterlab_render: $model: " "$err" || { echo "FAIL: the error does not name the file"; exit 1; }
    [ "$expect" != rendered ] || { echo "FAIL: refused, but this model is expected to render"; exit 1; }
    echo "ok: refused with a clear error"
    ;;
  *)
    echo "FAIL: exit status $code (a crash, a signal or an unexpected error)"
    exit 1
    ;;
esac
