# Golden-image tests: render a scene with the real quatcam and compare frame 0 with its golden.
#
# Tolerances. llvmpipe is deterministic on one machine, so on the machine that made a golden
# the render matches it exactly. Across CPUs (different SIMD widths) and Mesa versions, shading
# differs by a few levels and anti-aliased edges by more on a few pixels. So each test allows
#   THRESHOLD 8               per-channel delta (of 255) still counted equal: shading rounding;
#   MAX_DIFFERING_FRACTION    share of pixels beyond that: edge pixels, 0.5 % of the image
#                             (1.5 % for the dense bunny and engine, whose edges are everywhere).
# A wrong pose, colour, light or projection changes far more than that: a rotation off by one
# degree moves whole silhouettes (thousands of pixels).
set(assets "${PROJECT_SOURCE_DIR}/assets")
set(goldens "${PROJECT_SOURCE_DIR}/golden_images")

# The demo fly-through: its first, middle and last frames (a keyframed camera and a turning cube).
foreach(frame 0 48 95)
  quatcam_add_golden_test(demo.frame_${frame} SCENE "${assets}/demo/demo.yaml" FRAME ${frame}
                          GOLDEN "${goldens}/demo/frame_${frame}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)
endforeach()

foreach(primitive cube sphere cylinder cone plane)
  quatcam_add_golden_test(primitives.${primitive} SCENE "${assets}/golden/primitives/${primitive}.yaml"
                          GOLDEN "${goldens}/primitives/${primitive}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
endforeach()

# Every orientation notation of the conventions gives one pose: nine scenes, ONE golden.
foreach(notation parts wxyz xyzw axis_angle axis_angle_rad euler euler_extrinsic look_at matrix)
  quatcam_add_golden_test(orientation.${notation} SCENE "${assets}/golden/orientation/${notation}.yaml"
                          GOLDEN "${goldens}/orientation/bunny_pose.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)
endforeach()

quatcam_add_golden_test(models.gltf_engine SCENE "${assets}/golden/models/gltf_engine.yaml"
                        GOLDEN "${goldens}/models/gltf_engine.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)
quatcam_add_golden_test(models.obj_wuson SCENE "${assets}/golden/models/obj_wuson.yaml"
                        GOLDEN "${goldens}/models/obj_wuson.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
quatcam_add_golden_test(models.bunny SCENE "${assets}/golden/models/bunny.yaml"
                        GOLDEN "${goldens}/models/bunny.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)
quatcam_add_golden_test(transparent.rgba SCENE "${assets}/golden/transparent/rgba.yaml"
                        GOLDEN "${goldens}/transparent/rgba.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
