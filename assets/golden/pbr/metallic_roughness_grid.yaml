# Golden scene: the glTF metallic-roughness BRDF (render::Brdf::gltf) on built-in spheres,
# roughness 0, 0.25, 0.5, 0.75, 1 from left to right, metallic 0, 0.5, 1 from bottom to top, under
# one key light, one fill light and a little ambient light.
render: {width: 400, height: 240, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 30
  position: [0, 0, 9]
  orientation: {look_at: [0, 0, 0]}
lights:
  - {type: directional, direction: [-1, -1, -2], color: '#ffffff', intensity: 3.0}
  - {type: directional, direction: [1, 0.3, -1], color: '#ffffff', intensity: 0.8}
  - {type: ambient, color: '#ffffff', intensity: 0.15}
objects:
  - {name: m0_r0, primitive: sphere, position: [-2.4, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0}}
  - {name: m0_r1, primitive: sphere, position: [-1.2, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0.25}}
  - {name: m0_r2, primitive: sphere, position: [0, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0.5}}
  - {name: m0_r3, primitive: sphere, position: [1.2, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0.75}}
  - {name: m0_r4, primitive: sphere, position: [2.4, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 1}}
  - {name: m1_r0, primitive: sphere, position: [-2.4, 0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0}}
  - {name: m1_r1, primitive: sphere, position: [-1.2, 0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0.25}}
  - {name: m1_r2, primitive: sphere, position: [0, 0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0.5}}
  - {name: m1_r3, primitive: sphere, position: [1.2, 0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0.75}}
  - {name: m1_r4, primitive: sphere, position: [2.4, 0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 1}}
  - {name: m2_r0, primitive: sphere, position: [-2.4, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0}}
  - {name: m2_r1, primitive: sphere, position: [-1.2, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0.25}}
  - {name: m2_r2, primitive: sphere, position: [0, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0.5}}
  - {name: m2_r3, primitive: sphere, position: [1.2, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0.75}}
  - {name: m2_r4, primitive: sphere, position: [2.4, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 1}}
