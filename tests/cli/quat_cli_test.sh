#!/usr/bin/env bash
# Command-line tests of `quatcam quat`, the quaternion calculator. Usage: quat_cli_test.sh QUATCAM [more arguments, unused]
# Runs every case below against the real executable; prints "ok: ..." per check and exits 1 on the
# first failure.
set -uo pipefail
QUATCAM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")  # absolute: the cases run in a temporary folder
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # enter_temp_dir, fail, run, expect_error
enter_temp_dir

# expect_ok TEXT...: exit 0, nothing on stderr, stdout contains every TEXT (fixed strings).
expect_ok() {
  [ "$rc" -eq 0 ] || fail "exit code $rc, expected 0; stderr: $(cat err.txt)"
  [ ! -s err.txt ] || fail "stderr should be empty, got: $(cat err.txt)"
  for part in "$@"; do
    grep -qF -- "$part" out.txt || fail "stdout lacks '$part': $(cat out.txt)"
  done
  echo "ok: $(head -n 1 out.txt | cut -c1-100)"
}

# json_number KEY: the first number after "KEY": in out.txt (one JSON object).
json_number() { grep -o "\"$1\":[-0-9.eE+]*" out.txt | head -n 1 | cut -d: -f2; }

# expect_near ACTUAL EXPECTED TOLERANCE
expect_near() {
  awk -v a="$1" -v e="$2" -v t="$3" 'BEGIN { d = a - e; if (d < 0) d = -d; exit !(a != "" && d <= t) }' ||
    fail "value '$1' is not within $3 of $2; stdout: $(cat out.txt)"
}

# ---- the written form and show ----------------------------------------------------------------
run quat show 0.7071+0.7071k
expect_ok "quaternion   0.7071 + 0i + 0j + 0.7071k" "wxyz         [0.7071, 0, 0, 0.7071]" \
  "xyzw         [0, 0, 0.7071, 0.7071]" "axis-angle   90 deg about [0, 0, 1]" \
  "euler ZYX    [90, 0, 0] deg" "M(q)         [0.7071, 0, 0, -0.7071]"
# Within 1e-3 of unit length q is normalised silently; beyond, show says it turns by q/|q|.
grep -qF "rotation     of q/|q|" out.txt && fail "0.7071+0.7071k is unit to 1e-3: $(cat out.txt)"
run quat show 0.7+0.7k
expect_ok "rotation     of q/|q| (|q| = 0.98994949" "is not within 1e-3 of 1)"

# The IMU reading of the course (ROS order x, y, z, w): roll 77.859°, pitch −3.3225°, yaw 0.2748°.
run quat show 'xyzw:[-0.628151834011, 0.0210457909852, -0.0200814530253, -0.777546823025]' --json
expect_ok '"unit":true' '"order":"ZYX"' '"gimbal_lock":false' '"angles_deg":[0.2748316302380'
expect_near "$(json_number angle_deg)" 77.92697775465 1e-9
grep -qF -- '-3.32252925537735' out.txt || fail "pitch missing: $(cat out.txt)"
grep -qF -- '77.858999646155' out.txt || fail "roll missing: $(cat out.txt)"

run quat show '{w: 1, x: 0, y: 0, z: 0}' --euler zxz --rad
expect_ok "euler zxz    [0, 0, 0] rad  (gimbal lock" "axis-angle   0 rad about [1, 0, 0]"

# ---- algebra --------------------------------------------------------------------------------
run quat mul i j
expect_ok "0 + 0i + 0j + 1k" "norm: 1"
run quat mul i j k
expect_ok "-1 + 0i + 0j + 0k"
run quat mul j i --json
expect_ok '{"result":{"w":0.0,"x":0.0,"y":0.0,"z":-1.0},"norm":1.0}'
run quat conj -0.5+0.5i-0.5j+0.5k
expect_ok "-0.5 - 0.5i + 0.5j - 0.5k"
run quat inv 2 --json
expect_ok '"w":0.5'
run quat exp '{w: 0, x: 3.141592653589793, y: 0, z: 0}' --json
expect_near "$(json_number w)" -1 1e-15
run quat log -1 --json
expect_ok '"x":3.141592653589793'
run quat pow k 0.5 --json
expect_near "$(json_number w)" 0.7071067811865476 1e-15
expect_near "$(json_number z)" 0.7071067811865476 1e-15

# JSON output reads back as input.
run quat conj 'wxyz:[0.5, 0.5, 0.5, 0.5]' --json
json=$(grep -o '{"w":[^}]*}' out.txt)
run quat show "$json"
expect_ok "quaternion   0.5 - 0.5i - 0.5j - 0.5k" "norm         1 (unit)"

# ---- rotations ---------------------------------------------------------------------------------
run quat rotate '{axis: [0, 0, 1], angle_deg: 90}' 1 0 0 --json
expect_ok '"vector":['
expect_near "$(grep -o '\[[^]]*\]' out.txt | cut -d, -f2)" 1 1e-15
run quat rotate 0.7071+0.7071k 1 0 0 --normalize --json
expect_ok '"vector":['
expect_near "$(grep -o '\[[^]]*\]' out.txt | cut -d, -f2)" 1 1e-15
run quat slerp 1 k 0.5 --json
expect_near "$(json_number w)" 0.7071067811865476 1e-15
expect_near "$(json_number z)" 0.7071067811865476 1e-15
# −q of the 90° turn about z: the same rotation, so the shorter arc gives +45° about z.
run quat slerp 1 'wxyz:[-0.7071067811865476, 0, 0, -0.7071067811865476]' 0.5 --json
expect_near "$(json_number w)" 0.9238795325112867 1e-15
expect_near "$(json_number z)" 0.3826834323650898 1e-15
run quat squad 1 1 k k 0.5 --json
expect_near "$(json_number z)" 0.7071067811865476 1e-12
run quat dist i -i
expect_ok "0 deg"
run quat dist 1 '{axis: [1, 1, 0], angle_deg: 120}'
expect_ok "deg"
expect_near "$(cut -d' ' -f1 out.txt)" 120 1e-12

# ---- conversions ------------------------------------------------------------------------------
run quat from-euler ZYX 90 0 0 --json
expect_near "$(json_number z)" 0.7071067811865476 1e-15
run quat from-euler ZYX 10 90 5
expect_ok "(gimbal lock: the first and third axes coincide" "euler ZYX    [5"
run quat from-euler zyx 45 60 30 --json   # SciPy's documentation example: xyzw 0.39190384 0.36042341 0.43967974 0.72331741
expect_near "$(json_number x)" 0.39190384 1e-8
expect_near "$(json_number w)" 0.72331741 1e-8
run quat from-axis-angle 0 0 5 1.5707963267948966 --rad --json
expect_near "$(json_number z)" 0.7071067811865476 1e-15
run quat from-matrix '[[1, 0, 0], [0, 0, -1], [0, 1, 0]]' --json
expect_near "$(json_number x)" 0.7071067811865476 1e-15
run quat from-matrix -1 0 0 0 -1 0 0 0 1 --json   # 180° about z: w = 0, z = 1
expect_near "$(json_number z)" 1 1e-15

# ---- bad input: one line, exit 2 --------------------------------------------------------------
run quat rotate 0.7+0.7k 1 0 0
expect_error 2 "" "argument Q: quaternion wxyz(0.7, 0, 0, 0.7) has norm 0.98994949"
grep -qF -- "pass --normalize" err.txt || fail "stderr lacks 'pass --normalize': $(cat err.txt)"
# CONVENTIONS: within 1e-3 of unit length a rotation is normalised (0.7071 typed for sqrt(1/2)).
run quat rotate 0.7071+0.7071k 1 0 0 --json
[ "$rc" -eq 0 ] || fail "rotate 0.7071+0.7071k: $(cat err.txt)"
expect_near "$(grep -o '\[[^]]*\]' out.txt | cut -d, -f2)" 1 1e-15
# Algebra stays exact on the numbers given: no normalisation in mul.
run quat mul 0.7071 1 --json
expect_near "$(json_number w)" 0.7071 0
run quat show 0.5+x
expect_error 2 "" "argument Q: cannot read quaternion '0.5+x': expected a number, or i, j, k (column 5)"
run quat rotate 0 1 0 0
expect_error 2 "" "argument Q: quaternion wxyz(0, 0, 0, 0) is zero"
run quat dist 1 0 --normalize
expect_error 2 "" "argument Q2: quaternion wxyz(0, 0, 0, 0) is zero"
run quat pow 1 abc
expect_error 2 "" "argument T: cannot read number 'abc'"
run quat pow 0 -1
expect_error 2 "" "argument Q: quaternion wxyz(0, 0, 0, 0) is zero; 0^-1 is undefined"
run quat inv 0
expect_error 2 "" "has no inverse"
run quat log 0
expect_error 2 "" "log 0 is undefined"
run quat slerp 1 -1 0.5 --long-way
expect_error 2 "" "--long-way from q to -q has no defined arc"
run quat from-matrix '[[1, 0, 0], [0, 1, 0], [0, 0, -1]]'
expect_error 2 "" "the matrix is not a rotation"
grep -qF -- "determinant +1" err.txt || fail "stderr lacks 'determinant +1': $(cat err.txt)"
run quat from-euler ZZY 1 2 3
expect_error 2 "" "argument ORDER: cannot read Euler order 'ZZY'"
run quat from-axis-angle 0 0 0 90
expect_error 2 "" "the axis (0, 0, 0) is zero"
run quat show '{w: 1, x: 0, y: 0}'
expect_error 2 "" "'z' is missing"
run quat rotate 1 1 0
expect_error 2 "" "quat rotate Q VX VY VZ takes 4 arguments, got 3"
run quat mul i
expect_error 2 "" "at least 2 quaternions"
run quat show
expect_error 2 "" "quat show needs Q"
run quat show 1 --euler XYZW
expect_error 2 "" "argument --euler: cannot read Euler order 'XYZW'"
run quat frobnicate
[ "$rc" -eq 2 ] || fail "unknown subcommand: exit code $rc, expected 2"
echo "ok: unknown subcommand exits 2"

echo "all quat CLI checks passed"
