# Golden scene: glTF's alpha modes on one RGBA texture (an orange disc fading to transparent at
# its rim; alpha_modes.gltf, written by make_gltf_assets.py) in front of a striped backdrop.
# Left OPAQUE: the whole square, alpha ignored; middle MASK (cutoff 0.5): a sharp disc of half
# the radius; right BLEND: the disc fading into the stripes.
render: {width: 360, height: 160, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 30
  position: [0, 0, 4.6]
  orientation: {look_at: [0, 0, 0]}
lights:
  - {type: directional, direction: [0.3, -0.3, -1], color: '#ffffff', intensity: 2.5}
  - {type: ambient, color: '#ffffff', intensity: 0.3}
objects:
  - {name: quads, model: alpha_modes.gltf}
