# Golden scene: the bunny turned by one rotation, written in explicit order xyzw (ROS, glTF). Every scene of
# assets/golden/orientation/ gives the same pose and is compared with the same golden image.
render: {width: 320, height: 240, samples: 4, background: "#1a1a20"}
camera:
  fov_y_deg: 40
  position: [0, 0.4, 4.2]
  orientation: {look_at: [0, 0, 0]}
objects:
  - name: bunny
    model: /usr/share/glmark2/models/bunny.obj
    material: {color: "#d9b38c", roughness: 0.45}
    orientation: {xyzw: [0.16914290894358025, -0.4391442463343064, 0.08457145447179013, 0.8782884926686126]}
