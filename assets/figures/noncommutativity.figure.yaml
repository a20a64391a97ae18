# Figure 4: rotations do not commute. The same two turns q1 (90° about x) and q2 (90° about z)
# applied in both orders; "q1, then q2" is the product q2 q1. Change the two rotations in
# `definitions`: the poses and the products are computed by quatcam.
figure:
  title: 'Rotations do not commute: q_2 q_1 ≠ q_1 q_2'
  columns: 1
definitions:
  q1: &q1 {axis: [1, 0, 0], angle_deg: 90}
  q2: &q2 {axis: [0, 0, 1], angle_deg: 90}
  view: &view
    render: {width: 1040, height: 400, samples: 4, background: '#ffffff', shadows: false}
    camera:
      fov_y_deg: 30
      position: [1.2, 2.4, 9.6]
      orientation: {look_at: [0, 0.05, 0]}
    lights:
      - {type: directional, direction: [-1, -2, -1.5], intensity: 2.6}
      - {type: directional, direction: [1, 0.5, -0.5], intensity: 0.8}
      - {type: ambient, intensity: 0.5}
views:
  - caption: 'q_1 (90° about x), then q_2 (90° about z)'
    scene:
      <<: *view
      diagrams: [{composition: {rotations: [*q1, *q2], names: [q_1, q_2]}}]
  - caption: 'q_2 (90° about z), then q_1 (90° about x): another final attitude'
    scene:
      <<: *view
      diagrams: [{composition: {rotations: [*q2, *q1], names: [q_2, q_1]}}]
