#!/bin/sh
# test_install.sh BUILD_DIR SOURCE_DIR - install into a scratch prefix, then
# build the example against it with pkg-config and with find_package.
set -eu
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -x "$tmp/prefix/bin/arwalloc"
test -f "$tmp/prefix/include/arwalloc/arwalloc.h"
libdir=$(ls -d "$tmp"/prefix/lib* | head -n 1)
pc=$(find "$tmp/prefix" -name arwalloc.pc)
test -n "$pc"
# pkg-config consumer
PKG_CONFIG_PATH=$(dirname "$pc") ; export PKG_CONFIG_PATH
# relocatable: installed elsewhere than the configured prefix, as it is
grep -q "^prefix=\${pcfiledir}" "$pc"
cc -std=c11 -Wall -Wextra -Werror "$src/examples/predict_example.c" \
   $(pkg-config --cflags --libs arwalloc) -lm -o "$tmp/ex_pc"
LD_LIBRARY_PATH=$(dirname "$(find "$tmp/prefix" -name 'libarwalloc.so*' | head -n 1)") "$tmp/ex_pc" >/dev/null
# the report of a profile through the library, as the installed CLI writes it
mkdir -p "$tmp/rep_lib" "$tmp/rep_cli"
cc -std=c11 -Wall -Wextra -Werror "$src/examples/report_example.c" \
   $(pkg-config --cflags --libs arwalloc) -o "$tmp/report_pc"
profile="$tmp/prefix/share/arwalloc/mission_profiles/default.json"
(cd "$tmp/rep_lib" && LD_LIBRARY_PATH=$(dirname "$(find "$tmp/prefix" -name 'libarwalloc.so*' | head -n 1)") \
    "$tmp/report_pc" "$profile" >/dev/null)
(cd "$tmp/rep_cli" && "$tmp/prefix/bin/arwalloc" allocate "$profile" --output-dir out >/dev/null)
for f in report.html report.md sigma.csv result.json; do
    cmp "$tmp/rep_lib/$f" "$tmp/rep_cli/out/$f"
done
# CMake consumer
mkdir -p "$tmp/consumer"
cat > "$tmp/consumer/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.18)
project(consumer C)
find_package(arwalloc REQUIRED)
add_executable(ex "$src/examples/predict_example.c")
target_link_libraries(ex PRIVATE arwalloc::arwalloc m)
CM
cmake -S "$tmp/consumer" -B "$tmp/consumer/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer/build" >/dev/null
"$tmp/consumer/build/ex" >/dev/null
# the man page, completion, profiles (they load from there) and docs
test -f "$tmp/prefix/share/man/man1/arwalloc.1"
test -f "$tmp/prefix/share/bash-completion/completions/arwalloc"
test -f "$tmp/prefix/share/arwalloc/mission_profiles/schema.json"
test -f "$tmp/prefix/share/doc/arwalloc/derivations.md"
test -f "$tmp/prefix/share/doc/arwalloc/README.md"
for p in "$tmp"/prefix/share/arwalloc/mission_profiles/*.json; do
    case $p in */schema.json) continue ;; esac
    "$tmp/prefix/bin/arwalloc" allocate "$p" >/dev/null || [ $? -eq 3 ]
done
# installed headers expose no internal header
! grep -rq model_internal "$tmp/prefix/include"
echo "install test: 1 passed, 0 failed"
