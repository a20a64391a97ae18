# quatcam's bundled demo: a four-second camera fly-through (Catmull-Rom positions, squad
# orientations) around the Stanford bunny (from Debian's glmark2-data package, installed by
# scripts/setup.sh) among the built-in primitives, each posed in another orientation notation,
# and the textured glTF box of assimp-testmodels (installed by scripts/setup.sh), under a sun
# whose shadows (docs/lighting.md "Shadows") fall on the floor.
# Every frame's exact camera pose is written beside the frames in poses.json.
render: {width: 640, height: 480, samples: 4, background: '#1a1a20', fps: 24, duration: 4}
camera:
  fov_y_deg: 40
  near: 0.1
  far: 50
  interpolation: {position: cubic, orientation: squad}
  keyframes:
    - {t: 0.0, position: [3.0, 2.1, 4.4], orientation: {look_at: [0, 0.6, 0]}}
    - {t: 1.5, position: [-0.6, 1.3, 4.0], orientation: {look_at: [0, 0.7, 0]}}
    - {t: 3.0, position: [-3.9, 2.2, 1.6], orientation: {look_at: [-0.3, 0.5, 0]}}
    - {t: 4.0, position: [-3.6, 3.4, -2.0], orientation: {look_at: [0, 0.3, 0]}, ease: out}
objects:
  - name: floor
    primitive: plane
    scale: [10, 1, 10]
    material: {color: '#4b5563', roughness: 0.9}
  - name: bunny
    model: /usr/share/glmark2/models/bunny.obj
    position: [0, 0.62, 0]
    orientation: {axis: [0, 1, 0], angle_deg: 20}
    scale: 0.8
    material: {color: '#d9b38c', roughness: 0.45}
  - name: crate
    model: /usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf
    position: [0.35, 0.3, 1.45]
    orientation: {axis: [0, 1, 0], angle_deg: -25}
    scale: 0.6
  - name: cube
    primitive: cube
    position: [-1.7, 0.35, -0.6]
    scale: 0.7
    material: {color: '#3b82f6', roughness: 0.35}
    keyframes:                     # one full turn about +Y: three slerp segments of 120°
      - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
      - {t: 1.333, orientation: {axis: [0, 1, 0], angle_deg: 120}}
      - {t: 2.667, orientation: {axis: [0, 1, 0], angle_deg: 240}}
      - {t: 4, orientation: {w: 1, x: 0, y: 0, z: 0}}
  - name: sphere
    primitive: sphere
    position: [1.6, 0.4, -0.9]
    scale: 0.8
    material: {color: '#e5e7eb', roughness: 0.25}
  - name: cone
    primitive: cone
    position: [1.5, 0.4, 1.0]
    orientation: {euler_deg: [15, 0, 0], order: ZYX}  # leaning 15° about +Z
    scale: 0.7
    material: {color: '#ef4444', roughness: 0.5}
  - name: cylinder
    primitive: cylinder
    position: [-1.2, 0.3, 1.3]
    orientation: {xyzw: [0.6532814824381882, 0.2705980500730985, -0.27059805007309845, 0.6532814824381883]}  # on its side
    scale: [0.6, 0.6, 0.6]
    material: {color: '#22c55e', roughness: 0.6}
lights:
  - {type: directional, direction: [0.75, -0.8, 0.35], intensity: 2.6}   # the sun, low from behind: casts the shadows
  - {type: directional, direction: [-0.5, -0.4, -0.6], intensity: 0.6, shadows: false}  # fill from the front
  - {type: ambient, intensity: 0.12}
