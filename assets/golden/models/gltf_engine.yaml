# Golden scene: a glTF 2 binary model from Debian's assimp-testmodels (2CylinderEngine.glb,
# 34 meshes placed by a node hierarchy, glTF PBR base colours).
render: {width: 320, height: 240, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  position: [2.6, 2.0, 4.2]
  orientation: {look_at: [0, -0.2, 0]}
objects:
  - name: engine
    model: /usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
    scale: 0.006
