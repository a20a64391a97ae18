# Golden scene: the bundled sky (assets/environments/sky.hdr) drawn behind the scene
# (environment.background) and reflected by a mirror sphere (glTF, metallic 1, roughness 0) in
# the middle, beside a rough metal one (roughness 0.6) on the right; no other light. The camera,
# low, looks up along -Z, away from the sun (up at +X+Z): the spheres stand against the sky, the
# mirror shows the ground below its equator and the sun up to its right.
render: {width: 160, height: 120, samples: 4}
camera:
  fov_y_deg: 50
  position: [0, -0.45, 3.2]
  orientation: {look_at: [0.3, 0.45, 0]}
environment: {file: ../../environments/sky.hdr, background: true}
objects:
  - {name: mirror, primitive: sphere, position: [0, 0, 0],
     material: {brdf: gltf, color: '#ffffff', metallic: 1, roughness: 0}}
  - {name: rough, primitive: sphere, position: [1.2, 0.0, 0], scale: 0.6,
     material: {brdf: gltf, color: '#e0c080', metallic: 1, roughness: 0.6}}
