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
