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
#
# Backends (docs/backends.md). Where both are built, every test renders its frame with OSMesa and
# with EGL and fails unless the two PNGs are the same bytes (llvmpipe behind both), then compares
# the OSMesa one with the golden: so the EGL backend meets every golden without a second suite
# (label golden-egl). A build with EGL only renders through EGL (label golden-egl too).
# QUATCAM_BACKEND=egl ctest -L golden renders once, with that backend: the run for a GPU, whose
# pixels differ within the tolerances below.
if(QUATCAM_WITH_OSMESA AND QUATCAM_WITH_EGL)
  set(QUATCAM_GOLDEN_BACKENDS "osmesa,egl")
elseif(QUATCAM_WITH_EGL)
  set(QUATCAM_GOLDEN_EGL ON)
endif()
set(assets "${PROJECT_SOURCE_DIR}/assets")
set(goldens "${PROJECT_SOURCE_DIR}/golden_images")

# The demo fly-through: its first, middle and last frames (a keyframed camera and a turning cube).
foreach(frame 0 48 95)
  quatcam_add_golden_test(demo.frame_${frame} SCENE "${assets}/demo/demo.yaml" FRAME ${frame}
                          GOLDEN "${goldens}/demo/frame_${frame}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)
endforeach()

# Shadows (docs/lighting.md "Shadows"): a cube and a sphere on a floor under a casting sun and
# spot, and the same scene with render.shadows false. Soft shadow edges: 0.5 %.
foreach(case on off)
  quatcam_add_golden_test(shadows.shadows_${case} SCENE "${assets}/golden/shadows/shadows_${case}.yaml"
                          GOLDEN "${goldens}/shadows/shadows_${case}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
endforeach()

# The demo's ground truth at its middle frame (docs/ground-truth.md), each output on its own so
# the frame's one PNG is that picture: 16-bit depth (mm), the normal picture, 16-bit instance ids.
foreach(output depth normal instance)
  quatcam_add_golden_test(demo.${output}_48 SCENE "${assets}/demo/demo.yaml" FRAME 48
                          GOLDEN "${goldens}/demo/frame_48.${output}.png" ARGS --outputs ${output}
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

# The teaching figures of assets/figures/ (README "Figures"): two single scenes rendered with
# `quatcam render` and the figure files composed by `quatcam figure`. Thin lines and text make
# more edge pixels than the solid models above: 1 % may differ beyond 8 levels.
foreach(figure rodrigues convention_card)
  quatcam_add_golden_test(figures.${figure} SCENE "${assets}/figures/${figure}.yaml"
                          GOLDEN "${goldens}/figures/${figure}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.01)
endforeach()
foreach(figure gimbal_lock slerp noncommutativity axis_angle)
  quatcam_add_golden_test(figures.${figure} FIGURE "${assets}/figures/${figure}.figure.yaml"
                          GOLDEN "${goldens}/figures/${figure}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.01)
endforeach()
# Figure 5, the camera fly-through (diagram/shapes.h: frustum ghosts at the keyframes, the
# path as a trace): the dense bunny's edges plus thin frustum bars and text, so 1.5 % may differ.
quatcam_add_golden_test(figures.flythrough SCENE "${assets}/figures/flythrough.yaml"
                        GOLDEN "${goldens}/figures/flythrough.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)

# A model file rendered directly (`quatcam render MODEL`, scene/model_scene.h): the spider of
# assimp-testmodels (200 units across, off the origin) auto-framed, and frame 3 of an 8-frame
# turntable around the coloured cubes (1282 units across). Thin legs make many edge pixels in
# the spider: 1.5 % may differ; the cubes' flat faces: 0.5 %.
set(testmodels "${QUATCAM_ASSIMP_MODELS_DIR}")
quatcam_add_golden_test(model_render.auto_framed_spider SCENE "${testmodels}/OBJ/spider.obj"
                        GOLDEN "${goldens}/model_render/auto_framed_spider.png"
                        ARGS --width 320 --height 240
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.015)
quatcam_add_golden_test(model_render.turntable_cubes_frame_3 SCENE "${testmodels}/3DS/cubes_with_alpha.3DS"
                        FRAME 3 GOLDEN "${goldens}/model_render/turntable_cubes_frame_3.png"
                        ARGS --width 320 --height 240 --turntable 8
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)

# Model animations (model/node_animation.h). The Collada chain of 64 nested boxes at t = 0,
# 1.5 and 3 s: each box is a child of the one before, so a child that did not follow its parent
# or a wrong key time would move dozens of boxes. The boxes cover only ~1 % of the image, so
# the share that may differ is smaller than elsewhere: 0.3 % (their anti-aliased edges).
foreach(frame 0 36 72)
  quatcam_add_golden_test(animation.nested_boxes_frame_${frame}
                          SCENE "${assets}/golden/animation/nested_boxes.yaml" FRAME ${frame}
                          GOLDEN "${goldens}/animation/nested_boxes_frame_${frame}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.003)
endforeach()
# Our glTF seen through its own animated camera at t = 1 s (fov, camera placement and the
# LINEAR/STEP/CUBICSPLINE rotations all show). Large flat triangles: 0.5 %.
quatcam_add_golden_test(animation.gltf_camera_frame_24 SCENE "${assets}/golden/animation/gltf_camera.yaml"
                        FRAME 24 GOLDEN "${goldens}/animation/gltf_camera_frame_24.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)

# Textures and the glTF metallic-roughness BRDF (docs/materials.md). The textured box of
# assimp-testmodels in its three forms: external PNG, .glb and data URIs (the .gltf's sampler
# mirrors u and clamps v, the .glb's repeats, so their top faces differ); auto-framed. Flat
# faces with a texture's edges: 0.5 %.
foreach(variant gltf glb embedded)
  if(variant STREQUAL "gltf")
    set(box "${testmodels}/glTF2/BoxTextured-glTF/BoxTextured.gltf")
  elseif(variant STREQUAL "glb")
    set(box "${testmodels}/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb")
  else()
    set(box "${testmodels}/glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf")
  endif()
  quatcam_add_golden_test(pbr.box_textured_${variant} SCENE "${box}"
                          GOLDEN "${goldens}/pbr/box_textured_${variant}.png"
                          ARGS --width 320 --height 240
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
endforeach()
# Spheres of roughness 0 … 1 by metallic 0, 0.5, 1; highlights are small and bright, so their
# rims differ most across CPUs: 0.5 %.
# KHR_texture_transform (Khronos' TextureTransformTest): every arrow points at its green marker.
# Alpha modes OPAQUE, MASK and BLEND of one texture over stripes. A normal-mapped plane under a
# grazing light. A texture file that is missing: the magenta and black checker.
foreach(case metallic_roughness_grid texture_transform alpha_modes normal_map_plane)
  quatcam_add_golden_test(pbr.${case} SCENE "${assets}/golden/pbr/${case}.yaml"
                          GOLDEN "${goldens}/pbr/${case}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
endforeach()
quatcam_add_golden_test(pbr.missing_texture SCENE "${assets}/golden/pbr/missing_texture.gltf"
                        GOLDEN "${goldens}/pbr/missing_texture.png"
                        ARGS --width 320 --height 240
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)

# Issue 12, points, lines, shading modes and tone curves (docs/materials.md). Points, lines and
# triangles of one glTF; the six shading modes; one lit scene under each tone curve; a PLY of
# 4000 coloured points and no faces (assets/golden/fidelity/scan.ply, make_scan.py) auto-framed.
# Thin lines and splats make many edge pixels: 1 %.
foreach(case points_and_lines shading_modes tone_aces tone_khronos_pbr_neutral)
  quatcam_add_golden_test(fidelity.${case} SCENE "${assets}/golden/fidelity/${case}.yaml"
                          GOLDEN "${goldens}/fidelity/${case}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.01)
endforeach()
quatcam_add_golden_test(fidelity.point_cloud_ply SCENE "${assets}/golden/fidelity/scan.ply"
                        GOLDEN "${goldens}/fidelity/point_cloud_ply.png"
                        ARGS --width 160 --height 120
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.01)

# Lights (docs/lighting.md): a spot light's inner and outer cones and a point light's range on a
# floor; the KHR_lights_punctual lights of a glTF file (a spot and a point light that the model's
# animation moves) at 0 s and 0.75 s.
quatcam_add_golden_test(lights.spot_cone SCENE "${assets}/golden/lights/spot_cone.yaml"
                        GOLDEN "${goldens}/lights/spot_cone.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
foreach(frame 0 3)
  quatcam_add_golden_test(lights.model_lights_${frame} SCENE "${assets}/golden/lights/model_lights.yaml" FRAME ${frame}
                          GOLDEN "${goldens}/lights/model_lights_${frame}.png"
                          THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
endforeach()

# Environment light (docs/lighting.md "Environment light"): a metallic x roughness grid of spheres
# under the bundled sky (assets/environments/sky.hdr) and no other light.
quatcam_add_golden_test(environment.sphere_grid SCENE "${assets}/golden/environment/sphere_grid.yaml"
                        GOLDEN "${goldens}/environment/sphere_grid.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
# The environment behind the scene (environment.background) and its prefiltered reflection on a
# mirror sphere and a rough one.
quatcam_add_golden_test(environment.background_mirror SCENE "${assets}/golden/environment/background_mirror.yaml"
                        GOLDEN "${goldens}/environment/background_mirror.png"
                        THRESHOLD 8 MAX_DIFFERING_FRACTION 0.005)
