# quatcam's bundled demo: the Stanford bunny (from Debian's glmark2-data package, installed by
# scripts/setup.sh) among the built-in primitives, each posed with another orientation notation.
render: {width: 640, height: 480, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  near: 0.1
  far: 50
  position: [3.0, 2.1, 4.4]
  orientation: {look_at: [0, 0.6, 0], up: [0, 1, 0]}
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
  - name: cube
    primitive: cube
    position: [-1.7, 0.35, -0.6]
    orientation: {w: 0.9659258262890683, x: 0, y: 0.25881904510252074, z: 0}  # 30° about +Y
    scale: 0.7
    material: {color: '#3b82f6', roughness: 0.35}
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
