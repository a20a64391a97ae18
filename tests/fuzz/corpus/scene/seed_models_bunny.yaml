# Golden scene: the Stanford bunny from Debian's glmark2-data (69666 triangles, no normals in
# the file: assimp computes smooth ones) under two explicit lights.
render: {width: 320, height: 240, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 35
  position: [0.0, 0.6, 4.0]
  orientation: {look_at: [0, 0, 0]}
objects:
  - name: bunny
    primitive: cube
    material: {color: '#d9b38c', roughness: 0.45}
lights:
  - {type: directional, direction: [-1, -1.5, -1], color: '#ffffff', intensity: 3.0}
  - {type: point, position: [2, 1, 2], color: '#a0c0ff', intensity: 6.0}
  - {type: ambient, color: '#ffffff', intensity: 0.05}
