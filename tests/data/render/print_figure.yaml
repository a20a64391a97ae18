# A small lecture figure for the print-output tests (tests/render/renderer_test.cpp and
# tests/cli): orthographic view, translucent objects, labels with sub- and superscripts.
render: {width: 200, height: 120, samples: 4, background: '#f4f4f0'}
camera:
  projection: orthographic
  ortho_height: 3
  position: [2, 1.5, 4]
  orientation: {look_at: [0, 0, 0]}
objects:
  - {name: body, primitive: cube, material: {color: '#e07020'},
     label: {text: 'q^{-1} v q', size: 12, at: [0, 0.5, 0], offset: [0, 10], align: bottom}}
  - {name: glass, primitive: sphere, position: [1.1, 0, 0], material: {color: '#3070ff', opacity: 0.4},
     label: {text: 'θ_1 × v_rot', size: 12, align: top, offset: [0, -24]}}
  - {name: shadow, primitive: cube, position: [-1.2, 0, -0.5], scale: [0.5, 0.5, 0.5],
     material: {color: '#208040', opacity: 0.25}}
