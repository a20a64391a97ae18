# The downstream project's scene: the built-in cube, small so the package test stays fast.
render: {width: 64, height: 48, samples: 1, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  position: [1.5, 1.2, 2.1]
  orientation: {look_at: [0, 0, 0]}
objects:
  - name: cube
    primitive: cube
    position: [0, 0, 0]
    material: {color: '#c8a070', roughness: 0.4}
