# Golden scene: `background: transparent` gives an RGBA PNG, alpha 0 where nothing is drawn and
# partial alpha on anti-aliased edges (straight, not premultiplied).
render: {width: 320, height: 240, samples: 4, background: transparent}
camera:
  fov_y_deg: 40
  position: [0, 0.8, 3.0]
  orientation: {look_at: [0, 0, 0]}
objects:
  - name: sphere
    primitive: sphere
    position: [-0.45, 0, 0]
    material: {color: '#3b82f6', roughness: 0.3}
  - name: cube
    primitive: cube
    position: [0.55, 0, 0]
    orientation: {axis: [1, 1, 0], angle_deg: 35}
    scale: 0.7
    material: {color: [0.9, 0.5, 0.1], roughness: 0.6}
