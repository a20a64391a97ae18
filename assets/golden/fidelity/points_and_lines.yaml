# Golden scene (issue 12): points and lines drawn, not dropped. One glTF (../pbr/
# points_and_lines.gltf, written by make_gltf_assets.py) holds a LINE_STRIP helix and a LINE_LOOP
# circle with vertex colours, POINTS on a sphere coloured by direction, and a square of triangles.
render: {width: 160, height: 120, samples: 4, background: '#1a1a20'}
camera: {fov_y_deg: 40, position: [0, 1.6, 5.2], orientation: {look_at: [0, 0, 0]}}
objects:
  - {name: mix, model: ../pbr/points_and_lines.gltf, point_size_m: 0.06, line_width: 2}
