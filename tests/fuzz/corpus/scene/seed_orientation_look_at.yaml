# Golden scene: the bunny turned by one rotation, written in look_at: its -Z points at [2, 1, -1.5]. Every scene of
# assets/golden/orientation/ gives the same pose and is compared with the same golden image.
render: {width: 320, height: 240, samples: 4, background: "#1a1a20"}
camera:
  fov_y_deg: 40
  position: [0, 0.4, 4.2]
  orientation: {look_at: [0, 0, 0]}
objects:
  - name: bunny
    primitive: cube
    material: {color: "#d9b38c", roughness: 0.45}
    orientation: {look_at: [2.0, 1.0, -1.5], up: [0, 1, 0]}
