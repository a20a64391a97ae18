# Figure 6: the unit quaternion of an axis–angle, q = (cos θ/2, sin θ/2 u). Left: the turn by
# θ about u (the faint frame before, x' y' z' after). Right: q on the unit circle of the
# (w, |v|) plane at the angle θ/2, and −q, the same rotation. Change axis or angle_deg.
figure:
  title: 'Axis–angle and the unit quaternion q = (cos θ/2, sin θ/2 u)'
  columns: 2
definitions:
  turn: &turn {axis: [1, 1, 0.4], angle_deg: 100}
views:
  - caption: 'The turn by θ about the unit axis u (right-hand rule)'
    scene:
      render: {width: 600, height: 560, samples: 4, background: '#ffffff', shadows: false}
      camera:
        fov_y_deg: 38
        position: [3.2, 1.7, 4.0]
        orientation: {look_at: [0, -0.15, 0]}
      lights:
        - {type: directional, direction: [-1, -2, -1.5], intensity: 2.6}
        - {type: directional, direction: [1, 0.5, -0.5], intensity: 0.8}
        - {type: ambient, intensity: 0.5}
      diagrams: [{axis_angle: *turn}]
  - caption: 'q on the unit circle at the half angle: w = cos θ/2, |v| = sin θ/2'
    scene:
      render: {width: 600, height: 560, samples: 4, background: '#ffffff', shadows: false}
      camera:
        fov_y_deg: 20
        position: [0, 0, 9]
        orientation: {look_at: [0, 0, 0]}
      lights:
        - {type: directional, direction: [0, 0, -1], intensity: 2.5}
        - {type: ambient, intensity: 0.6}
      diagrams: [{quaternion_circle: {angle_deg: 100}}]
