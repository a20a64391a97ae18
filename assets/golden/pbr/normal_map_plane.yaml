# Golden scene: a normal map (4 x 4 round bumps, normal_map_plane.gltf written by
# make_gltf_assets.py) on a flat grey plane under a grazing light from the left: each bump is
# lit on its left side and dark on its right, although the geometry is one flat quad.
render: {width: 320, height: 240, samples: 4, background: '#1a1a20'}
camera:
  fov_y_deg: 40
  position: [0, -1.2, 2.6]
  orientation: {look_at: [0, 0, 0]}
lights:
  - {type: directional, direction: [1, 0, -0.15], color: '#ffffff', intensity: 4.0}
  - {type: ambient, color: '#ffffff', intensity: 0.05}
objects:
  - {name: plane, model: normal_map_plane.gltf}
