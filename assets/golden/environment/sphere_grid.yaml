# Golden scene: the glTF metallic-roughness BRDF on built-in spheres under the bundled sky
# (assets/environments/sky.hdr: blue sky, a sun up to the right in front, a dark ground) and no
# other light: roughness 0.1, 0.5, 0.9 from left to right, metallic 0, 0.5, 1 from bottom to top.
render: {width: 160, height: 120, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 30
  position: [0, 0, 7.5]
  orientation: {look_at: [0, 0, 0]}
environment: {file: ../../environments/sky.hdr, intensity: 1.0}
objects:
  - {name: m0_r0, primitive: sphere, position: [-1.2, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0.1}}
  - {name: m0_r1, primitive: sphere, position: [0.0, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0.5}}
  - {name: m0_r2, primitive: sphere, position: [1.2, -1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0, roughness: 0.9}}
  - {name: m1_r0, primitive: sphere, position: [-1.2, 0.0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0.1}}
  - {name: m1_r1, primitive: sphere, position: [0.0, 0.0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0.5}}
  - {name: m1_r2, primitive: sphere, position: [1.2, 0.0, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 0.5, roughness: 0.9}}
  - {name: m2_r0, primitive: sphere, position: [-1.2, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0.1}}
  - {name: m2_r1, primitive: sphere, position: [0.0, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0.5}}
  - {name: m2_r2, primitive: sphere, position: [1.2, 1.2, 0],
     material: {brdf: gltf, color: '#d9a040', metallic: 1, roughness: 0.9}}
