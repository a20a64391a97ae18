# Golden scene: a Wavefront OBJ model from Debian's assimp-testmodels (WusonOBJ.obj, 3732
# triangles with normals; its texture is not sampled yet, so its material colour shows).
render: {width: 320, height: 240, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  position: [3.4, 1.8, 2.6]
  orientation: {look_at: [0, 0.7, 0]}
objects:
  - name: wuson
    model: /usr/share/assimp/models/OBJ/WusonOBJ.obj
    material: {color: '#b0b8c8', roughness: 0.5}
