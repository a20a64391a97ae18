# A downstream project that uses an installed quatcam: find_package(quatcam) and one golden test.
# tests/package/package_test.cmake configures it against a temporary install prefix.
cmake_minimum_required(VERSION 3.25)
project(quatcam_downstream LANGUAGES NONE)
enable_testing()

find_package(quatcam 0.1 REQUIRED)

# THRESHOLD 8 / 0.5 %: the golden is rendered by the same installed quatcam on the same machine,
# so it matches exactly; the tolerance is the one quatcam's own goldens use across CPUs.
quatcam_add_golden_test(cube SCENE "${CMAKE_CURRENT_SOURCE_DIR}/cube.yaml"
                        GOLDEN "${CMAKE_CURRENT_SOURCE_DIR}/golden/cube.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
