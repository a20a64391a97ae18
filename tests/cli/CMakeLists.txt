# Command-line tests: each case of cli_test.sh runs the real quatcam executable.
set(cli_cases
  help usage_errors render_writes_frame_and_prints_its_path render_is_byte_identical_across_runs
  render_overrides_size_and_samples render_numbers_every_frame
  verbose_reports_gl_version_and_quiet_is_silent transparent_background_writes_rgba
  missing_scene_file malformed_yaml unknown_key_suggests_nearest wrong_type zero_size
  size_beyond_limit framebuffer_beyond_memory_limit samples_beyond_gl_max non_unit_quaternion
  zero_quaternion nan_quaternion look_at_target_equals_position look_at_up_parallel_to_view
  missing_model_file unsupported_model_format model_rejected_by_assimp
  output_folder_not_writable info_describes_a_model demo_scene_renders
  render_writes_poses_json_beside_the_frames frames_range_renders_a_subset_with_global_numbers
  poses_json_and_tum_go_to_stdout_or_a_file poses_nerf_and_colmap_write_folders
  keyframes_out_of_order readme_pose_example readme_quat_examples
  compare_ignore_antialiasing_and_side_by_side compare_directories compare_pose_files
  compare_report)
foreach(case IN LISTS cli_cases)
  add_test(NAME cli.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" "$<TARGET_FILE:quatcam>" ${case}
                   "${PROJECT_SOURCE_DIR}/assets")
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()

# The quaternion calculator (`quatcam quat ...`).
add_test(NAME cli.quat COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/quat_cli_test.sh" "$<TARGET_FILE:quatcam>")
set_tests_properties(cli.quat PROPERTIES LABELS cli)

# Diagram shapes, labels and ghosts (scene/diagram.h): located errors and a render of each shape.
foreach(case IN ITEMS errors shapes_render flythrough_figure_renders)
  add_test(NAME cli.diagram.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/diagram_cli_test.sh" "$<TARGET_FILE:quatcam>" ${case}
                   "${PROJECT_SOURCE_DIR}/assets")
  set_tests_properties(cli.diagram.${case} PROPERTIES LABELS cli)
endforeach()

# Recorded trajectories in (`trajectory:`) and `quatcam poses --format kitti`: round trips.
foreach(case IN ITEMS tum_round_trip kitti_round_trip colmap_round_trip malformed_trajectory_line)
  add_test(NAME cli.trajectory.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/trajectory_cli_test.sh" "$<TARGET_FILE:quatcam>" ${case})
  set_tests_properties(cli.trajectory.${case} PROPERTIES LABELS cli)
endforeach()

# `render --video` (ffmpeg, checked with ffprobe) and `render MODEL` (auto-framing, turntable,
# the model's camera and animation).
foreach(case IN ITEMS render_video_readable_by_ffprobe render_no_frames_leaves_no_pngs
                      render_video_without_ffmpeg_says_how_to_install_it
                      render_video_refuses_bad_names_and_sizes render_model_auto_frames_it
                      render_model_turntable render_model_camera_and_animation
                      render_model_options_refused_for_scene_files)
  add_test(NAME cli.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/render_video_model_cli_test.sh" "$<TARGET_FILE:quatcam>"
                   ${case} "${QUATCAM_ASSIMP_MODELS_DIR}" "${QUATCAM_GLMARK2_MODELS_DIR}"
                   "${PROJECT_SOURCE_DIR}/tests/data")
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()

# Figures (`quatcam figure`): grid composition, the convention card, located errors.
foreach(case IN ITEMS composes_views_in_a_grid card_of_scene_and_pose_files errors_are_located)
  add_test(NAME cli.figure.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/figure_cli_test.sh" "$<TARGET_FILE:quatcam>" ${case}
                   "${PROJECT_SOURCE_DIR}/assets")
  set_tests_properties(cli.figure.${case} PROPERTIES LABELS cli)
endforeach()

# Print output (`render --scale`, render.scale / render.dpi, the PNG's pHYs chunk).
foreach(case IN ITEMS scale_renders_the_same_framing_bigger dpi_sets_scale_and_phys scale_errors)
  add_test(NAME cli.print.${case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/print_cli_test.sh" "$<TARGET_FILE:quatcam>" ${case}
                   "${PROJECT_SOURCE_DIR}/tests/data")
  set_tests_properties(cli.print.${case} PROPERTIES LABELS cli)
endforeach()
