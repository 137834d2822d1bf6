#!/usr/bin/env bash
# Install.ConsumerBuildsAndRuns (tests/install/CMakeLists.txt):
#   install_test.sh BUILD_DIR SOURCE_DIR TEST_DIR CMAKE CXX "codrive_core codrive_track ..."
# The prefix is not the configured CMAKE_INSTALL_PREFIX, so the package must be relocatable.
set -euo pipefail
build=$1 source=$2 dir=$3 cmake=$4 cxx=$5 libraries=$6
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$dir"
mkdir -p "$dir"
trap 'rm -rf "$dir"' EXIT
prefix=$dir/prefix

"$cmake" --install "$build" --prefix "$prefix" >"$dir/install.log" 2>&1 || { cat "$dir/install.log"; fail install; }
for lib in $libraries; do
  [ -n "$(find "$prefix" -name "lib$lib.a")" ] || fail "$lib is not installed"
done
# every header of src/, at its path there
headers() { (cd "$1" && find . -name '*.hpp' | sort); }
diff <(headers "$source/src") <(headers "$prefix/include/codrive") || fail "include/codrive is not src/'s headers"
for f in bin/codrive share/codrive/config/vehicle.yaml share/codrive/data/tracks/default_circuit.csv; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done

# the example, configured and built against the prefix alone, with this build's compiler
"$cmake" -S "$source/examples/consumer" -B "$dir/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" >"$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; fail "configure"; }
grep -qx "codrive_DIR:PATH=$prefix/.*/cmake/codrive" "$dir/build/CMakeCache.txt" || fail "codrive found elsewhere"
"$cmake" --build "$dir/build" >"$dir/build.log" 2>&1 || { cat "$dir/build.log"; fail "build"; }
out=$("$dir/build/track_info") || fail "track_info exited $?"
echo "$out"
length=$(sed -n 's/^track default_circuit: length \([0-9.]*\) m, max curvature 0\.[0-9]* 1\/m .*/\1/p' <<<"$out")
[ -n "$length" ] || fail "track_info printed no length and curvature"
grep -q "^model at 10 m/s" <<<"$out" || fail "track_info printed no model evaluation"

# every installed header on its own include path, through the umbrella target, linked
mkdir "$dir/every"
{ echo '#include <cstdio>'; headers "$prefix/include/codrive" | sed 's|^\./\(.*\)|#include "\1"|'; } \
  >"$dir/every/every.cpp"
echo 'int main() { std::puts(codrive::control::defaultLlcConfigPath().c_str()); }' >>"$dir/every/every.cpp"
cat >"$dir/every/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(every LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(codrive REQUIRED)
add_executable(every every.cpp)
target_link_libraries(every PRIVATE codrive::codrive)
CMAKE
"$cmake" -S "$dir/every" -B "$dir/every/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  >"$dir/every.log" 2>&1 && "$cmake" --build "$dir/every/build" >>"$dir/every.log" 2>&1 \
  || { cat "$dir/every.log"; fail "the headers with codrive::codrive"; }
[ "$("$dir/every/build/every")" = "$prefix/share/codrive/config/llc.yaml" ] || fail "the headers name other data"

# the installed program reads the installed data (not the source tree's) and agrees on the length
tracks=$(env -u CODRIVE_DATA_DIR "$prefix/bin/codrive" tracks) || fail "codrive tracks exited $?"
grep -qF "files in $prefix/share/codrive/data/tracks)" <<<"$tracks" || fail "codrive reads no installed data: $tracks"
grep -qE "^default_circuit +centre line +$length m" <<<"$tracks" || fail "codrive tracks: another length than $length m"
echo "installed, built and run against $prefix"
