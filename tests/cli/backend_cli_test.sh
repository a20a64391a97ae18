#!/usr/bin/env bash
# Command-line tests of the GL backends (docs/backends.md): --backend and QUATCAM_BACKEND pick
# the context, `info --gl` reports it, and what is missing is one line with the package to
# install. A libEGL without its driver is made real by pointing GLVND at no vendor
# (__EGL_VENDOR_LIBRARY_FILENAMES), as on a machine without libegl1-mesa.
# Usage: backend_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, expect_absent
begin_case "$1" "$2"
CUBE=$3/golden/primitives/cube.yaml

# built BACKEND: whether `info --gl` says this quatcam was built with BACKEND.
built() {
  "$QUATCAM" info --gl --json | grep -q "\"built_backends\": \"[a-z, ]*$1"
}

case_info_gl_reports_the_egl_context() {
  built egl || exit 77
  run info --gl --backend egl
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  grep -q '^  backend: egl surfaceless (built: ' out.txt || fail "no backend line: $(cat out.txt)"
  for key in GL_VENDOR GL_RENDERER GL_VERSION; do
    grep -q "^  $key: ." out.txt || fail "no $key line: $(cat out.txt)"
  done
  grep -q '^  GL_VERSION: .*Core Profile' out.txt || fail "no core profile: $(cat out.txt)"
  grep -q '^    0: ' out.txt || fail "EGL device 0 not listed: $(cat out.txt)"
  run info --gl --device 0 --json
  [ "$rc" -eq 0 ] || fail "--device 0 --json: exit $rc: $(cat err.txt)"
  grep -q '"backend": "egl device 0 (' out.txt || fail "--device 0 not used: $(cat out.txt)"
  echo "ok: $(grep -c . out.txt) lines of JSON, $(grep -o '"backend": "[^"]*"' out.txt)"
}

case_environment_picks_the_backend_and_the_option_beats_it() {
  built egl || exit 77
  QUATCAM_BACKEND=egl run render "$CUBE" -o env --width 64 --height 48 --verbose
  [ "$rc" -eq 0 ] || fail "QUATCAM_BACKEND=egl: exit $rc: $(cat err.txt)"
  grep -q '^quatcam: GL backend egl surfaceless$' err.txt || fail "QUATCAM_BACKEND=egl not used: $(cat err.txt)"
  if built osmesa; then
    QUATCAM_BACKEND=egl run render "$CUBE" -o option --width 64 --height 48 --verbose --backend osmesa
    [ "$rc" -eq 0 ] || fail "--backend osmesa: exit $rc: $(cat err.txt)"
    grep -q '^quatcam: GL backend osmesa$' err.txt || fail "--backend did not beat QUATCAM_BACKEND: $(cat err.txt)"
    cmp -s env/frame_0000.png option/frame_0000.png || fail "osmesa and egl frames differ"
  fi
  QUATCAM_BACKEND=vulkan run render "$CUBE" -o bad --width 64 --height 48
  expect_error 2 "" "QUATCAM_BACKEND 'vulkan': expected osmesa, egl or auto" bad
  expect_absent bad
}

case_egl_without_its_driver_names_the_package() {
  built egl || exit 77
  export __EGL_VENDOR_LIBRARY_FILENAMES=$TMP/no-vendor.json
  run render "$CUBE" -o out --width 64 --height 48 --backend egl
  expect_error 2 "" "--backend egl: no EGL surfaceless platform (install libegl1-mesa)" out
  expect_absent out
  run info --gl --device 0
  expect_error 2 "" "--device: no EGL device platform (EGL_EXT_platform_device; install libegl1-mesa"
  if built osmesa; then
    # auto needs no EGL where OSMesa works; info --gl says why no devices are listed.
    run info --gl
    [ "$rc" -eq 0 ] || fail "auto without an EGL driver: exit $rc: $(cat err.txt)"
    grep -q '^  backend: osmesa' out.txt || fail "auto did not take OSMesa: $(cat out.txt)"
    grep -q '^  EGL devices: none listed (--device: libEGL cannot enumerate devices' out.txt ||
      fail "no reason for the missing devices: $(cat out.txt)"
  fi
}

case_only_a_render_loads_osmesa() {
  built osmesa || exit 77
  # libOSMesa (and LLVM with it) is opened when a context is made, not at start-up: the
  # dynamic loader's own log (LD_DEBUG=files) names every library a process opens.
  LD_DEBUG=files run quat mul 0.7071+0.7071k 0.7071+0.7071i
  [ "$rc" -eq 0 ] || fail "quat mul: exit $rc: $(tail -3 err.txt)"
  grep -q 'file=libOSMesa' err.txt && fail "quat mul loaded libOSMesa: $(grep 'file=libOSMesa' err.txt)"
  LD_DEBUG=files run render "$CUBE" -o out --width 64 --height 48 --backend osmesa
  [ "$rc" -eq 0 ] || fail "render: exit $rc: $(tail -3 err.txt)"
  grep -q 'file=libOSMesa.so.8 .*dynamically loaded by' err.txt ||
    fail "render did not open libOSMesa.so.8 with dlopen: $(grep -m3 'file=lib[OL]' err.txt)"
  echo "ok: $(grep -c 'file=' err.txt) libraries opened by the render"
}

case_device_that_is_not_there_is_refused() {
  built egl || exit 77
  run render "$CUBE" -o out --width 64 --height 48 --device 99
  expect_error 2 "" "--device 99: no such EGL device (expected an index or a DRM node of: 0: " out
  expect_absent out
  run figure --card "$CUBE" -o card.png --device /dev/dri/renderD999
  expect_error 2 "" "--device /dev/dri/renderD999: no such EGL device" card.png
}

run_case
