# Golden scene: KHR_texture_transform (assimp-testmodels' glTF2/textureTransform, Khronos'
# TextureTransformTest) seen head-on. Top row: offset u, v, uv, each shows a tick on its colour
# when the offset is right. Bottom row: rotation, scale and all three; each arrow must point at
# the green "correct" marker (red means wrong, yellow "not supported").
render: {width: 400, height: 260, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  position: [0, 0, 3.4]
  orientation: {look_at: [0, 0, 0]}
lights:
  - {type: directional, direction: [0, 0, -1], color: '#ffffff', intensity: 2.5}
  - {type: ambient, color: '#ffffff', intensity: 0.2}
objects:
  - name: test
    model: /usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf
