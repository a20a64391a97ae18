# Golden scene (issue 12): the six `shading:` modes on one icosphere each (80 triangles,
# ../pbr/icosphere.gltf from make_gltf_assets.py), under the default lights.
# Top row: smooth, flat, unlit; bottom row: normals, wireframe, edges.
render: {width: 240, height: 160, samples: 4, background: '#1a1a20'}
camera: {fov_y_deg: 30, position: [0, 0, 8.5], orientation: {look_at: [0, 0, 0]}}
objects:
  - {name: smooth, model: ../pbr/icosphere.gltf, scale: 1.2, position: [-1.3, 0.65, 0], material: {color: '#d9a040'}}
  - {name: flat, model: ../pbr/icosphere.gltf, scale: 1.2, position: [0, 0.65, 0], shading: flat, material: {color: '#d9a040'}}
  - {name: unlit, model: ../pbr/icosphere.gltf, scale: 1.2, position: [1.3, 0.65, 0], shading: unlit, material: {color: '#d9a040'}}
  - {name: normals, model: ../pbr/icosphere.gltf, scale: 1.2, position: [-1.3, -0.65, 0], shading: normals}
  - {name: wireframe, model: ../pbr/icosphere.gltf, scale: 1.2, position: [0, -0.65, 0], shading: wireframe,
     material: {color: '#60c0ff'}}
  - {name: edges, model: ../pbr/icosphere.gltf, scale: 1.2, position: [1.3, -0.65, 0], shading: edges, line_width: 1.5,
     material: {color: '#d9a040'}}
