# Golden scene: the built-in cube, turned so three sides show, under the default light rig.
render: {width: 320, height: 240, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  position: [1.5, 1.2, 2.1]
  orientation: {look_at: [0, 0, 0]}
objects:
  - name: cube
    primitive: cube
    orientation: {euler_deg: [-12, 0, 0], order: YXZ}
    material: {color: '#c8a070', roughness: 0.4}
