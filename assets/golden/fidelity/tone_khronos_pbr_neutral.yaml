# Golden scene (issue 12): exposure and the khronos_pbr_neutral tone curve on glTF spheres lit far beyond 1
# (highlights that clip without a curve), plus a white unlit sphere of exactly 1.
render: {width: 160, height: 120, samples: 4, background: '#1a1a20', exposure: 0.5, tone_mapping: khronos_pbr_neutral}
camera: {fov_y_deg: 30, position: [0, 0, 7], orientation: {look_at: [0, 0, 0]}}
lights:
  - {type: directional, direction: [-1, -1, -2], color: '#ffffff', intensity: 9.0}
  - {type: ambient, color: '#ffffff', intensity: 0.2}
objects:
  - {name: red, primitive: sphere, position: [-1.2, 0.6, 0], material: {brdf: gltf, color: '#e03020', roughness: 0.3}}
  - {name: green, primitive: sphere, position: [0, 0.6, 0], material: {brdf: gltf, color: '#30c040', roughness: 0.5}}
  - {name: blue, primitive: sphere, position: [1.2, 0.6, 0], material: {brdf: gltf, color: '#3050e0', roughness: 0.2, metallic: 1}}
  - {name: white, primitive: sphere, position: [0, -0.7, 0], material: {color: '#ffffff', unlit: true}}
