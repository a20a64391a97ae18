# Figure 1: the rotation of v about the unit axis u by θ, and Rodrigues' decomposition
#   v_rot = v∥ + v⊥ cos θ + (u × v) sin θ.
# Change axis, v or angle_deg: every arrow, the circle and the arc follow (computed by quatcam).
render: {width: 800, height: 600, samples: 4, background: '#ffffff', shadows: false}
camera:
  fov_y_deg: 24
  position: [3.52, 2.67, 2.43]
  orientation: {look_at: [0, 0, 0.82], up: [0, 0, 1]}
lights:
  - {type: directional, direction: [-1, -1.5, -2], intensity: 2.6}
  - {type: directional, direction: [1, 0.5, -0.5], intensity: 0.8}
  - {type: ambient, intensity: 0.5}
diagrams:
  - rodrigues: {axis: [0, 0, 1], v: [1, 0, 0.6], angle_deg: 70}
