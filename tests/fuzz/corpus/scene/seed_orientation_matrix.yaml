# Golden scene: the bunny turned by one rotation, written in a rotation matrix (rows). Every scene of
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
    orientation: {matrix: [[0.6, -0.297112541083283, -0.7427813527082074], [0.0, 0.9284766908852593, -0.3713906763541037], [0.8, 0.22283440581246222, 0.5570860145311556]]}
