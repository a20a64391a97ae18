# Golden scene: the bunny turned by one rotation, written in intrinsic Euler angles ZYX. Every scene of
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
    orientation: {euler_deg: [0, -53.13010235415599, 21.80140948635181], order: ZYX}
